// The live book, on the page's side: a canvas beside each chapter's picture that renders it in a
// worker, pass after pass of samples, with the chapter's own knobs; and the check page, which
// judges a file dropped on it. Everything runs here: nothing is sent anywhere.
"use strict";

(function () {
  const root = typeof path_to_root === "string" ? path_to_root : "";
  const query = new URLSearchParams(location.search);
  const reporting = query.get("report") === "1";

  // Runs one job in a fresh worker; `onFrame` sees the picture as it converges. Returns the
  // worker (to end it early) and a promise of its answer.
  function work(job, onFrame) {
    const worker = new Worker(root + "live/worker.js");
    const done = new Promise((resolve, reject) => {
      worker.onmessage = (event) => {
        const m = event.data;
        if (m.kind === "frame") {
          if (onFrame) onFrame(m);
        } else {
          worker.terminate();
          if (m.kind === "done") resolve(m);
          else reject(new Error(m.message));
        }
      };
      worker.onerror = (event) => {
        worker.terminate();
        reject(new Error(event.message || "the worker failed to start"));
      };
    });
    // ?build=plain: the module without vector instructions, which the page would otherwise
    // load only where the browser lacks them.
    worker.postMessage({ ...job, build: query.get("build") || "" });
    return { worker, done };
  }

  // The test's harness reads results from the DOM; with ?report=1 the page also posts them to
  // the server it came from (the harness's own, on 127.0.0.1).
  function report(body) {
    if (!reporting) return;
    fetch(root + "report", { method: "POST", body: JSON.stringify(body) }).catch(() => {});
  }

  function element(tag, attributes, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) {
      if (k === "text") e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children || []) e.appendChild(c);
    return e;
  }

  function fnv1a64(bytes) {
    let h = 0xcbf29ce484222325n;
    const prime = 0x100000001b3n;
    const mask = 0xffffffffffffffffn;
    for (const b of bytes) h = ((h ^ BigInt(b)) * prime) & mask;
    return h.toString(16).padStart(16, "0");
  }

  // The canvas's RGB bytes, top row first: what data-fnv1a64 digests.
  function rgbOf(canvas) {
    const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
    const rgb = new Uint8Array((data.length / 4) * 3);
    for (let i = 0, j = 0; i < data.length; i += 4) {
      rgb[j++] = data[i];
      rgb[j++] = data[i + 1];
      rgb[j++] = data[i + 2];
    }
    return rgb;
  }

  function paint(canvas, width, height, rgba) {
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
      // Twice the picture's size, a whole number, like the static pictures (CSS caps the width).
      if (canvas.classList.contains("live-canvas")) canvas.style.width = 2 * width + "px";
    }
    canvas.getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), width, height), 0, 0);
  }

  // 25 246 183, as the command line's statistics line groups digits.
  function thousands(n) {
    return String(n).replace(/\B(?=(\d{3})+(?!\d))/g, "\u00a0");
  }

  function seconds(ms) {
    return (ms / 1000).toFixed(ms < 10000 ? 2 : 1) + " s";
  }

  // ---- A chapter's live canvas ----

  const SETTINGS = ["scene", "width", "height", "samples", "seed", "diffuse", "bug", "fix"];

  async function chapter(box) {
    const page = box.dataset.page;
    const status = element("p", { class: "live-status", role: "status", text: "loading the renderer…" });
    box.appendChild(status);
    let controls;
    try {
      const answer = (await work({ kind: "controls", page }).done).answer;
      if (answer.error) throw new Error(answer.error);
      controls = answer;
    } catch (error) {
      status.textContent = "The live canvas could not start: " + error.message;
      report({ page, error: error.message });
      return;
    }
    const settings = {};
    for (const key of SETTINGS) if (query.has(key)) settings[key] = query.get(key);

    const form = element("form", { class: "live-controls" });
    const canvas = element("canvas", { class: "live-canvas", width: controls.width, height: controls.height });
    const command = element("code", { class: "live-command" });
    box.insertBefore(form, status);
    box.insertBefore(canvas, status);
    box.appendChild(element("p", { class: "live-line" }, [document.createTextNode("The same picture: "), command]));

    const field = (label, input) => element("label", {}, [document.createTextNode(label + " "), input]);
    const number = (key, value, max) => {
      const input = element("input", { type: "number", min: key === "seed" ? "0" : "1", max: String(max), name: key, value: settings[key] || String(value) });
      form.appendChild(field(key, input));
    };
    const choice = (key, label, options, chosen) => {
      const select = element("select", { name: key });
      for (const [value, text] of options) {
        const o = element("option", { value, text });
        if (value === chosen) o.selected = true;
        select.appendChild(o);
      }
      form.appendChild(field(label, select));
    };
    if (controls.scenes.length > 1) {
      choice("scene", "scene", controls.scenes.map((s) => [s, s]), settings.scene || controls.scene);
    }
    if (controls.sampled) {
      number("samples", controls.samples, controls.max_samples);
      number("seed", 0, Number.MAX_SAFE_INTEGER);
    }
    number("width", controls.width, controls.max_side);
    number("height", controls.height, controls.max_side);
    if (controls.diffuse) {
      choice("diffuse", "diffuse", [["in-ball", "in-ball (the book's)"], ["lambertian", "lambertian"]], settings.diffuse || "in-ball");
    }
    if (controls.bugs.length > 0) {
      const options = [["", "the book's code"]];
      for (const b of controls.bugs) options.push(["bug:" + b, "bug: " + b], ["fix:" + b, "fix: " + b]);
      const chosen = settings.bug ? "bug:" + settings.bug : settings.fix ? "fix:" + settings.fix : "";
      choice("museum", "museum", options, chosen);
    }

    // The query the settings make: only what differs from the page's defaults, so a link is
    // as short as the command line.
    function read() {
      const q = new URLSearchParams();
      const defaults = { scene: controls.scene, width: String(controls.width), height: String(controls.height), samples: String(controls.samples), seed: "0", diffuse: "in-ball" };
      for (const input of form.elements) {
        if (!input.name || input.name === "museum") continue;
        if (input.value !== "" && input.value !== defaults[input.name]) q.set(input.name, input.value);
      }
      const museum = form.elements.namedItem("museum");
      if (museum && museum.value) {
        const [side, name] = museum.value.split(":");
        q.set(side, name);
      }
      return q;
    }

    let running = null;
    function start(q) {
      if (running) running.worker.terminate();
      canvas.dataset.done = "0";
      delete canvas.dataset.fnv1a64;
      delete canvas.dataset.error;
      const started = performance.now();
      // The longest wait between two frames: the page promises one at least every 200 ms.
      let shown = null;
      let first = 0;
      let gap = 0;
      status.textContent = "starting…";
      running = work({ kind: "render", page, query: q.toString() }, (f) => {
        const now = performance.now();
        if (shown === null) first = now - started;
        else gap = Math.max(gap, now - shown);
        shown = now;
        paint(canvas, f.width, f.height, f.rgba);
        command.textContent = f.command;
        const done = f.samples + (f.rows > 0 ? f.rows / f.height : 0);
        status.textContent = `${done.toFixed(1)} of ${f.total} samples a pixel · ${seconds(performance.now() - started)}`;
      });
      const mine = running;
      mine.done.then((m) => {
        if (running !== mine) return;
        if (m.status !== 0) throw new Error(m.answer.error);
        const a = m.answer;
        paint(canvas, a.width, a.height, m.rgba);
        const digest = fnv1a64(rgbOf(canvas));
        canvas.dataset.ms = m.ms.toFixed(1);
        canvas.dataset.frameGap = gap.toFixed(1);
        canvas.dataset.firstFrame = first.toFixed(1);
        canvas.dataset.command = a.command;
        canvas.dataset.fnv1a64 = digest;
        canvas.dataset.build = m.build;
        canvas.dataset.done = "1";
        command.textContent = a.command;
        const sampling = controls.sampled ? `${a.samples} of ${a.samples} samples a pixel` : "one sample at each pixel's corner";
        const rays = a.rays > 0 ? ` · ${thousands(a.rays)} rays` : "";
        status.textContent = `${sampling} · ${a.width}×${a.height} · ${seconds(m.ms)}${rays}`;
        report({ page, done: true, fnv1a64: digest, ms: m.ms, command: a.command, frame_gap_ms: gap, first_frame_ms: first, build: m.build });
      }).catch((error) => {
        if (running !== mine) return;
        canvas.dataset.error = error.message;
        status.textContent = error.message;
        report({ page, error: error.message });
      });
    }

    form.addEventListener("change", () => {
      const q = read();
      const keep = new URLSearchParams(location.search);
      for (const key of SETTINGS) keep.delete(key);
      for (const [k, v] of q) keep.set(k, v);
      const search = keep.toString();
      history.replaceState(null, "", location.pathname + (search ? "?" + search : "") + location.hash);
      start(q);
    });
    form.addEventListener("submit", (e) => e.preventDefault());
    const first = new URLSearchParams();
    for (const [k, v] of Object.entries(settings)) first.set(k, v);
    start(first);
  }

  // ---- The check page ----

  const MAX_FILE = 64 * 1024 * 1024;

  function checker(box) {
    const file = element("input", { type: "file", accept: ".ppm,.png,.jpg,.jpeg,image/png,image/jpeg,image/x-portable-pixmap" });
    const drop = element("div", { class: "live-drop", tabindex: "0" }, [
      document.createTextNode("Drop your render (PPM, PNG or JPEG) here, or choose it: "), file,
    ]);
    // As the command's --edition: none (the 2016 book's chapters, or any edition's picture
    // found from the image), v3 or v4.
    const edition = element("select", { name: "edition" }, [
      element("option", { value: "", text: "2016, or find it" }),
      element("option", { value: "v3", text: "v3" }),
      element("option", { value: "v4", text: "v4" }),
    ]);
    const chapterSelect = element("select", { name: "chapter" }, [element("option", { value: "", text: "find it" })]);
    // 2016 has 12 chapters, v4 14: an edition's own numbers with an edition.
    for (let n = 1; n <= 14; n++) chapterSelect.appendChild(element("option", { value: String(n), text: String(n) }));
    const image = element("input", { name: "image", type: "number", min: "1", placeholder: "v3, v4", size: "6" });
    const scene = element("input", { name: "scene", placeholder: "5: single, world; 10: fov, look-at, zoom", size: "28" });
    const samples = element("input", { name: "samples", type: "number", min: "1", placeholder: "the book's" });
    const form = element("form", { class: "live-controls" }, [
      element("label", {}, [document.createTextNode("edition "), edition]),
      element("label", {}, [document.createTextNode("chapter "), chapterSelect]),
      element("label", {}, [document.createTextNode("image "), image]),
      element("label", {}, [document.createTextNode("scene "), scene]),
      element("label", {}, [document.createTextNode("samples "), samples]),
    ]);
    const status = element("p", { class: "live-status", role: "status", text: "No file yet." });
    const verdict = element("pre", { class: "live-verdict" });
    const canvas = element("canvas", { class: "live-diff", width: "0", height: "0" });
    for (const e of [drop, form, status, verdict, canvas]) box.appendChild(e);

    let running = null;
    let last = null;
    function judge(name, bytes) {
      last = { name, bytes };
      if (running) running.worker.terminate();
      box.dataset.done = "0";
      verdict.textContent = "";
      const started = performance.now();
      const tick = setInterval(() => { status.textContent = `checking ${name}… ${seconds(performance.now() - started)}`; }, 200);
      const job = {
        kind: "check", name, bytes, chapter: Number(chapterSelect.value) || 0, scene: scene.value.trim(),
        samples: Number(samples.value) || 0, edition: { v3: 3, v4: 4 }[edition.value] || 0, image: Number(image.value) || 0,
      };
      running = work(job);
      const mine = running;
      mine.done.then((m) => {
        if (running !== mine) return;
        const a = m.answer;
        verdict.textContent = a.lines.join("\n");
        verdict.className = "live-verdict status-" + a.status;
        if (a.width > 0) paint(canvas, a.width, a.height, m.rgba);
        canvas.hidden = a.width === 0;
        status.textContent = `checked in ${seconds(m.ms)}; exit status ${a.status} (${["matches", "differs", "bad input"][a.status]})`;
        box.dataset.status = String(a.status);
        box.dataset.build = m.build;
        box.dataset.done = "1";
        report({ page: "check", verdict: a.lines[0], status: a.status, mistakes: a.mistakes, ms: m.ms, build: m.build });
      }).catch((error) => {
        if (running !== mine) return;
        status.textContent = "The check stopped: " + error.message;
        report({ page: "check", error: error.message });
      }).finally(() => clearInterval(tick));
    }

    function take(f) {
      if (!f) return;
      if (f.size > MAX_FILE) {
        status.textContent = `${f.name} is ${(f.size / 1048576).toFixed(0)} MB: the check reads files up to 64 MB (and pictures up to 4 megapixels).`;
        return;
      }
      f.arrayBuffer().then((b) => judge(f.name, b));
    }
    file.addEventListener("change", () => take(file.files[0]));
    drop.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
    drop.addEventListener("dragleave", () => drop.classList.remove("over"));
    drop.addEventListener("drop", (e) => {
      e.preventDefault();
      drop.classList.remove("over");
      take(e.dataTransfer.files[0]);
    });
    form.addEventListener("change", () => { if (last) judge(last.name, last.bytes); });
    form.addEventListener("submit", (e) => e.preventDefault());

    // ?file=URL (same origin) checks that file at once: how the browser test drives the page.
    const given = query.get("file");
    if (given) {
      if (query.get("chapter")) chapterSelect.value = query.get("chapter");
      if (query.get("edition")) edition.value = query.get("edition");
      if (query.get("image")) image.value = query.get("image");
      fetch(given).then((r) => {
        if (!r.ok) throw new Error(`${given}: ${r.status}`);
        return r.arrayBuffer();
      }).then((b) => judge(given.split("/").pop(), b)).catch((error) => {
        status.textContent = error.message;
        report({ page: "check", error: error.message });
      });
    }
  }

  function boot() {
    if (typeof WebAssembly !== "object" || typeof Worker !== "function") return;
    for (const box of document.querySelectorAll("div.live[data-page]")) chapter(box);
    for (const box of document.querySelectorAll("div.live-check")) checker(box);
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", boot);
  else boot();
})();
