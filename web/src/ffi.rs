//! Beyond the book: the functions the page's worker calls, as plain WebAssembly exports.
//!
//! Plain exports rather than wasm-bindgen: the interface is a few numbers and byte buffers, so
//! the `.wasm` needs no generated glue and building the book installs nothing but the target.
//! The worker writes its input into [`input`]'s buffer, calls [`render`], [`controls`] or
//! [`check`], and reads the answer (JSON) and the picture (RGBA) from the buffers they fill.
// Exporting under a fixed name and importing the page's clock are what `unsafe` marks here;
// nothing else in this crate uses it.
#![allow(unsafe_code)]

use crate::json::{object, string, strings};
use crate::live::{Live, MAX_SAMPLES, MAX_SIDE, MAX_WORK, name};
use crate::{chapter, fnv, judge};
use check::Asked;
use check::scene::Scene;
use common::editions::Edition;
use common::museum::bug::Bug;
use common::plumbing::passes::Watch;
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

/// The shortest wait between two frames shown, in milliseconds: often enough to watch, rarely
/// enough that copying the picture costs nothing.
const FRAME_MS: f64 = 100.0;

thread_local! {
    static INPUT: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
    static TEXT: RefCell<String> = const { RefCell::new(String::new()) };
    static PIXELS: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
}

#[cfg(target_family = "wasm")]
#[link(wasm_import_module = "weekend")]
unsafe extern "C" {
    /// Milliseconds on the page's clock (`performance.now()`).
    safe fn now() -> f64;
    /// Shows the RGBA picture at `rgba`, `width` × `height`, after `samples` of `total`
    /// samples a pixel and `rows` rows more; the page copies it before returning.
    safe fn frame(rgba: *const u8, width: u32, height: u32, samples: u32, rows: u32, total: u32);
}

// Natively there is no page: no clock to read and no canvas to show.
#[cfg(not(target_family = "wasm"))]
fn now() -> f64 {
    0.0
}

#[cfg(not(target_family = "wasm"))]
fn frame(_: *const u8, _: u32, _: u32, _: u32, _: u32, _: u32) {}

/// Makes the input buffer `len` bytes long and returns where the page writes into it.
#[unsafe(no_mangle)]
pub extern "C" fn input(len: usize) -> *mut u8 {
    INPUT.with_borrow_mut(|b| {
        b.clear();
        b.resize(len, 0);
        b.as_mut_ptr()
    })
}

/// Where the last answer's JSON starts.
#[unsafe(no_mangle)]
pub extern "C" fn text_ptr() -> *const u8 {
    TEXT.with_borrow(|t| t.as_ptr())
}

/// How long the last answer's JSON is, in bytes.
#[unsafe(no_mangle)]
pub extern "C" fn text_len() -> usize {
    TEXT.with_borrow(String::len)
}

/// Where the last picture's RGBA bytes start.
#[unsafe(no_mangle)]
pub extern "C" fn pixels_ptr() -> *const u8 {
    PIXELS.with_borrow(|p| p.as_ptr())
}

/// How many RGBA bytes the last picture has.
#[unsafe(no_mangle)]
pub extern "C" fn pixels_len() -> usize {
    PIXELS.with_borrow(Vec::len)
}

fn answer(json: String, rgb: Option<&[u8]>) {
    TEXT.set(json);
    PIXELS.set(rgb.map(rgba).unwrap_or_default());
}

fn input_text() -> String {
    INPUT.with_borrow(|b| String::from_utf8_lossy(b).into_owned())
}

/// The canvas's bytes: the picture's RGB with an opaque alpha.
fn rgba(rgb: &[u8]) -> Vec<u8> {
    rgb.chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect()
}

fn error(message: &str) -> u32 {
    answer(object(&[("error", string(message))]), None);
    1
}

/// What the page's controls offer for the chapter page named in the input (`ch07-diffuse`):
/// its scenes, whether it samples, its book settings, its mistakes and the limits. Returns 0, or
/// 1 with `{"error": …}`.
#[unsafe(no_mangle)]
pub extern "C" fn controls() -> u32 {
    let page = input_text();
    let Some(first) = Scene::ALL.into_iter().find(|s| s.package() == page) else {
        return error(&format!("no chapter is called {page}"));
    };
    let chapter = first.chapter();
    let book = Live::book(first);
    let scenes: Vec<Scene> = Scene::ALL
        .into_iter()
        .filter(|s| s.chapter() == chapter)
        .collect();
    let default = Scene::of_chapter(chapter, None)
        .ok()
        .and_then(Scene::scene_name);
    let bugs: Vec<String> = Bug::ALL
        .into_iter()
        .filter(|b| b.chapter() == chapter)
        .map(name)
        .collect();
    answer(
        object(&[
            ("chapter", chapter.to_string()),
            (
                "scenes",
                strings(scenes.iter().filter_map(|s| s.scene_name())),
            ),
            ("scene", default.map_or("null".into(), string)),
            ("sampled", first.book_samples().is_some().to_string()),
            ("width", book.width.to_string()),
            ("height", book.height.to_string()),
            ("samples", book.samples.to_string()),
            ("diffuse", (chapter == 7).to_string()),
            ("bugs", strings(bugs.iter().map(String::as_str))),
            ("max_side", MAX_SIDE.to_string()),
            ("max_samples", MAX_SAMPLES.to_string()),
            ("max_work", MAX_WORK.to_string()),
        ]),
        None,
    );
    0
}

/// Renders the page and query in the input (`ch07-diffuse?samples=16&seed=3`), showing frames
/// as it converges. Returns 0 with the picture's RGBA and `{"command", "width", "height",
/// "samples", "rays", "fnv1a64"}`, or 1 with `{"error": …}`.
#[unsafe(no_mangle)]
pub extern "C" fn render() -> u32 {
    let text = input_text();
    let (page, query) = text.split_once('?').unwrap_or((&text, ""));
    let live = match Live::parse(page, query) {
        Ok(l) => l,
        Err(e) => return error(&e),
    };
    // Readable from the first frame on, so the page shows the command while it renders.
    answer(object(&[("command", string(&live.command()))]), None);
    let gamma = chapter::draw_gamma(&live);
    let last = AtomicU64::new(f64::NEG_INFINITY.to_bits());
    let mut settings = live.settings();
    settings.watch = Some(Watch::new(move |p| {
        let t = now();
        if !p.finished() && t - f64::from_bits(last.load(Ordering::Relaxed)) < FRAME_MS {
            return;
        }
        last.store(t.to_bits(), Ordering::Relaxed);
        let shown = rgba(&p.image().to_rgb8(gamma));
        frame(
            shown.as_ptr(),
            p.width,
            p.height,
            p.samples,
            p.rows,
            p.total,
        );
    }));
    let (rendered, gamma) = chapter::draw(&live, &settings);
    let rgb = rendered.image.to_rgb8(gamma);
    let json = object(&[
        ("command", string(&live.command())),
        ("width", live.width.to_string()),
        ("height", live.height.to_string()),
        ("samples", settings.sampling.samples().to_string()),
        ("rays", rendered.stats.rays.to_string()),
        ("fnv1a64", string(&format!("{:016x}", fnv::fnv1a64(&rgb)))),
    ]);
    answer(json, Some(&rgb));
    0
}

/// Checks the file in the input: its first `name_len` bytes are its name, the next
/// `scene_len` the scene asked for (if any), the rest the file; `chapter`, `samples`, `edition`
/// (3 or 4) and `image` are 0 when not given. Returns the command's exit status, with
/// `{"status", "lines", "mistakes", "width", "height"}` and the difference picture's RGBA.
#[unsafe(no_mangle)]
pub extern "C" fn check(
    name_len: usize,
    scene_len: usize,
    chapter: u32,
    samples: u32,
    edition: u32,
    image: u32,
) -> u32 {
    let given = |n: u32| (n > 0).then_some(n);
    let judged = INPUT.with_borrow(|b| {
        let (name, rest) = b.split_at(name_len.min(b.len()));
        let (scene, file) = rest.split_at(scene_len.min(rest.len()));
        let name = String::from_utf8_lossy(name);
        let scene = String::from_utf8_lossy(scene);
        let asked = Asked {
            edition: match edition {
                3 => Some(Edition::V3),
                4 => Some(Edition::V4),
                _ => None,
            },
            chapter: given(chapter),
            scene: (!scene.is_empty()).then_some(&*scene),
            image: given(image),
        };
        judge::judge(&name, file, asked, given(samples))
    });
    let (w, h) = judged.diff.as_ref().map_or((0, 0), |d| (d.0, d.1));
    let json = object(&[
        ("status", judged.status.to_string()),
        ("lines", strings(judged.lines.iter().map(String::as_str))),
        (
            "mistakes",
            strings(judged.mistakes.iter().map(String::as_str)),
        ),
        ("width", w.to_string()),
        ("height", h.to_string()),
    ]);
    answer(json, judged.diff.as_ref().map(|d| d.2.as_slice()));
    u32::from(judged.status)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(text: &str) -> (u32, String) {
        let at = input(text.len());
        assert!(!at.is_null());
        INPUT.with_borrow_mut(|b| b.copy_from_slice(text.as_bytes()));
        let status = render();
        (status, TEXT.with_borrow(Clone::clone))
    }

    #[test]
    fn a_render_answers_with_its_command_and_digest_and_an_error_in_words() {
        let (status, json) = run("ch03-rays-background?width=20&height=10");
        assert_eq!(status, 0);
        let live = Live::parse("ch03-rays-background", "width=20&height=10").unwrap();
        let (rendered, gamma) = chapter::draw(&live, &live.settings());
        let digest = format!("{:016x}", fnv::fnv1a64(&rendered.image.to_rgb8(gamma)));
        assert!(
            json.contains(&format!("\"fnv1a64\":\"{digest}\"")),
            "{json}"
        );
        assert!(json.contains("--width 20 --height 10"), "{json}");
        assert_eq!(pixels_len(), 20 * 10 * 4);
        let (status, json) = run("ch03-rays-background?samples=3");
        assert_eq!(
            (status, json.as_str()),
            (1, r#"{"error":"chapter 3's page has no setting samples"}"#)
        );
        assert_eq!(pixels_len(), 0);
    }

    #[test]
    fn controls_name_the_chapters_scenes_and_mistakes() {
        let text = "ch10-camera";
        input(text.len());
        INPUT.with_borrow_mut(|b| b.copy_from_slice(text.as_bytes()));
        assert_eq!(controls(), 0);
        let json = TEXT.with_borrow(Clone::clone);
        assert!(
            json.contains(r#""scenes":["fov","look-at","zoom"],"scene":"zoom""#),
            "{json}"
        );
        let text = "ch09-dielectric";
        input(text.len());
        INPUT.with_borrow_mut(|b| b.copy_from_slice(text.as_bytes()));
        assert_eq!(controls(), 0);
        let json = TEXT.with_borrow(Clone::clone);
        assert!(
            json.contains(r#""bugs":["glass-attenuation","never-reflects","leaving-schlick"]"#),
            "{json}"
        );
    }
}
