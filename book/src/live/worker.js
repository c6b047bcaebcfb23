// The live book's worker: runs the chapters' and the check's own code, compiled to WebAssembly
// (web/src/ffi.rs), off the page's thread so the page stays responsive. One job per worker: the
// page ends a job by ending the worker.
"use strict";

let wasm = null;
// Which build was loaded: "simd" (WebAssembly's 128-bit vectors) or "plain".
let build = null;

// A module of one function returning a 128-bit vector constant, written from the binary
// format by hand: an engine that validates it runs the vector build.
const VECTOR_PROBE = new Uint8Array([
  0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00, // "\0asm", version 1
  0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7b, // types: () -> v128
  0x03, 0x02, 0x01, 0x00, // one function of that type
  0x0a, 0x16, 0x01, 0x14, 0x00, 0xfd, 0x0c, // its body: no locals, v128.const
  ...new Array(16).fill(0), 0x0b, // sixteen zero bytes, end
]);

function memory(ptr, len) {
  // Read afresh each time: the memory's buffer is replaced whenever it grows.
  return new Uint8Array(wasm.memory.buffer, ptr, len);
}

// Called by the render as it converges: the picture so far, copied out and handed to the page,
// with the command line the render answers before it starts.
function frame(ptr, width, height, samples, rows, total) {
  const rgba = memory(ptr, width * height * 4).slice();
  const command = answer().command;
  postMessage({ kind: "frame", width, height, samples, rows, total, rgba, command }, [rgba.buffer]);
}

// Loads the vector build where the engine runs it, else the plain one; `asked` "plain" (the
// page's ?build=plain) keeps to the plain one, so both can be tested in one browser.
async function load(asked) {
  if (wasm) return;
  build = asked !== "plain" && WebAssembly.validate(VECTOR_PROBE) ? "simd" : "plain";
  const file = build === "simd" ? "weekend-simd.wasm" : "weekend.wasm";
  const response = await fetch(new URL(file, self.location));
  if (!response.ok) throw new Error(`${file}: ${response.status} ${response.statusText}`);
  const bytes = await response.arrayBuffer();
  const imports = { weekend: { now: () => performance.now(), frame } };
  wasm = (await WebAssembly.instantiate(bytes, imports)).instance.exports;
}

function put(bytes) {
  const at = wasm.input(bytes.length);
  memory(at, bytes.length).set(bytes);
}

function answer() {
  const text = new TextDecoder().decode(memory(wasm.text_ptr(), wasm.text_len()));
  return JSON.parse(text);
}

function pixels() {
  return memory(wasm.pixels_ptr(), wasm.pixels_len()).slice();
}

onmessage = async (event) => {
  const job = event.data;
  try {
    await load(job.build);
    const started = performance.now();
    let status;
    if (job.kind === "controls") {
      put(new TextEncoder().encode(job.page));
      status = wasm.controls();
    } else if (job.kind === "render") {
      put(new TextEncoder().encode(job.page + "?" + job.query));
      status = wasm.render();
    } else if (job.kind === "check") {
      const name = new TextEncoder().encode(job.name);
      const scene = new TextEncoder().encode(job.scene || "");
      const file = new Uint8Array(job.bytes);
      const all = new Uint8Array(name.length + scene.length + file.length);
      all.set(name, 0);
      all.set(scene, name.length);
      all.set(file, name.length + scene.length);
      put(all);
      status = wasm.check(name.length, scene.length, job.chapter || 0, job.samples || 0, job.edition || 0, job.image || 0);
    } else {
      throw new Error(`no such job: ${job.kind}`);
    }
    const ms = performance.now() - started;
    const rgba = pixels();
    postMessage({ kind: "done", status, answer: answer(), ms, rgba, build }, [rgba.buffer]);
  } catch (error) {
    // A trap (a panic in the Rust) or a failed load: say so; the worker is not reused.
    postMessage({ kind: "error", message: String(error && error.message ? error.message : error) });
  }
};
