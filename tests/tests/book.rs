//! The book in `book/src` is kept true: every `{{#include}}` names an existing file and anchor,
//! every anchor in the sources is well formed, every picture exists, is shown, carries the command
//! that made it, and is exactly what its chapter renders at that command's settings, and every
//! test a page cites exists. mdBook itself only logs a missing include, and says nothing about a
//! stale picture.

use common::book::diffuse::Diffuse;
use common::book::image::Gamma;
use common::museum::bug::Bug;
use common::plumbing::render::{RenderSettings, Rendered};
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn book_src() -> PathBuf {
    root().join("book/src")
}

/// Every page of the book: (file name, text), sorted by name.
fn pages() -> Vec<(String, String)> {
    let mut pages: Vec<(String, String)> = fs::read_dir(book_src())
        .expect("book/src")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, fs::read_to_string(&p).unwrap())
        })
        .collect();
    pages.sort();
    assert!(pages.len() >= 8, "only {} pages in book/src", pages.len());
    pages
}

// ---- includes and anchors ----

/// The include directives of a page as (path relative to the page, anchor), or an error naming
/// the first directive that is not of the form `{{#include path:anchor}}`.
fn includes(page: &str) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    let mut rest = page;
    while let Some(at) = rest.find("{{#") {
        let escaped = rest[..at].ends_with('\\');
        let tail = &rest[at..];
        let end = tail
            .find("}}")
            .ok_or_else(|| format!("unclosed directive: {}", first_line(tail)))?;
        let directive = &tail[3..end];
        rest = &tail[end + 2..];
        if escaped {
            continue; // `\{{#...}}` is mdBook's way to show a directive as text.
        }
        let spec = directive
            .strip_prefix("include ")
            .ok_or_else(|| format!("only {{{{#include}}}} is allowed: {{{{#{directive}}}}}"))?;
        let (path, anchor) = spec
            .trim()
            .rsplit_once(':')
            .ok_or_else(|| format!("{{{{#{directive}}}}} names no anchor"))?;
        if !valid_anchor_name(anchor) || anchor.bytes().all(|b| b.is_ascii_digit()) {
            return Err(format!(
                "{{{{#{directive}}}}}: `{anchor}` is not an anchor name (line numbers drift)"
            ));
        }
        out.push((path.to_string(), anchor.to_string()));
    }
    Ok(out)
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or("")
}

fn valid_anchor_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
}

/// The anchors of a source file, each with the number of lines between its markers, or an error
/// naming the first marker that is malformed, repeated, unmatched or empty.
fn anchors(source: &str) -> Result<BTreeMap<String, usize>, String> {
    let mut open: BTreeMap<String, usize> = BTreeMap::new();
    let mut done: BTreeMap<String, usize> = BTreeMap::new();
    for (n, line) in source.lines().enumerate() {
        let n = n + 1;
        if !line.contains("ANCHOR") {
            continue;
        }
        let marker = line.trim();
        let (end, name) = if let Some(name) = marker.strip_prefix("// ANCHOR: ") {
            (false, name)
        } else if let Some(name) = marker.strip_prefix("// ANCHOR_END: ") {
            (true, name)
        } else {
            return Err(format!("line {n}: malformed anchor marker `{marker}`"));
        };
        if !valid_anchor_name(name) {
            return Err(format!("line {n}: bad anchor name `{name}`"));
        }
        if end {
            let start = open
                .remove(name)
                .ok_or_else(|| format!("line {n}: ANCHOR_END: {name} without its ANCHOR"))?;
            let body = source
                .lines()
                .skip(start)
                .take(n - 1 - start)
                .filter(|l| !l.contains("ANCHOR"))
                .count();
            if body == 0 {
                return Err(format!("line {n}: anchor {name} is empty"));
            }
            done.insert(name.to_string(), body);
        } else if open.contains_key(name) || done.contains_key(name) {
            return Err(format!("line {n}: anchor {name} opened twice"));
        } else {
            open.insert(name.to_string(), n);
        }
    }
    match open.into_iter().next() {
        Some((name, n)) => Err(format!("line {n}: anchor {name} is never closed")),
        None => Ok(done),
    }
}

/// Every Rust source of `common` and the chapters.
fn sources() -> Vec<PathBuf> {
    let mut dirs = vec![root().join("common/src")];
    for chapter in fs::read_dir(root().join("chapters")).unwrap() {
        dirs.push(chapter.unwrap().path().join("src"));
    }
    let mut files = Vec::new();
    while let Some(dir) = dirs.pop() {
        for entry in fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

#[test]
fn every_anchor_in_the_sources_is_well_formed() {
    let mut count = 0;
    for file in sources() {
        let text = fs::read_to_string(&file).unwrap();
        match anchors(&text) {
            Ok(a) => count += a.len(),
            Err(e) => panic!("{}: {e}", file.display()),
        }
    }
    assert!(count >= 20, "only {count} anchors in the sources");
}

#[test]
fn every_include_names_an_existing_file_and_anchor() {
    let mut count = 0;
    for (name, text) in pages() {
        let list = includes(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        for (path, anchor) in list {
            let file = book_src().join(&path);
            let source = fs::read_to_string(&file)
                .unwrap_or_else(|e| panic!("{name}: includes {path}, which cannot be read: {e}"));
            let found = anchors(&source).unwrap_or_else(|e| panic!("{path}: {e}"));
            assert!(
                found.contains_key(&anchor),
                "{name}: {path} has no anchor `{anchor}` (it has {:?})",
                found.keys().collect::<Vec<_>>()
            );
            count += 1;
        }
    }
    assert!(count >= 20, "only {count} includes in the book");
}

// ---- cited tests ----

/// The tests a page cites, written as a code span `path/to/file.rs::test_name`.
fn cited_tests(page: &str) -> Vec<(String, String)> {
    page.split('`')
        .skip(1)
        .step_by(2)
        .filter_map(|span| {
            let (path, name) = span.split_once("::")?;
            let is_path = path.contains('/') && path.ends_with(".rs");
            let is_name =
                !name.is_empty() && name.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_');
            (is_path && is_name).then(|| (path.to_string(), name.to_string()))
        })
        .collect()
}

#[test]
fn every_cited_test_exists() {
    let mut count = 0;
    for (page, text) in pages() {
        for (path, name) in cited_tests(&text) {
            let source = fs::read_to_string(root().join(&path))
                .unwrap_or_else(|e| panic!("{page} cites {path}::{name}: {e}"));
            let at = source
                .find(&format!("fn {name}("))
                .unwrap_or_else(|| panic!("{page} cites {path}::{name}, which is not there"));
            let before: Vec<&str> = source[..at].lines().rev().take(3).collect();
            assert!(
                before.iter().any(|l| l.trim() == "#[test]"),
                "{page} cites {path}::{name}, which is not a #[test]"
            );
            count += 1;
        }
    }
    assert!(count >= 15, "only {count} tests cited in the book");
}

// ---- images ----

/// The images a page shows: the targets of `![alt](target)`.
fn shown_images(page: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = page;
    while let Some(at) = rest.find("![") {
        rest = &rest[at + 2..];
        let Some(close) = rest.find("](") else { break };
        rest = &rest[close + 2..];
        let end = rest.find(')').expect("an image link ends with )");
        out.push(rest[..end].to_string());
        rest = &rest[end..];
    }
    out
}

/// A render command a page prints under a picture.
#[derive(Debug)]
struct RenderCommand {
    package: String,
    flags: BTreeMap<String, String>,
    output: String,
}

const PREFIX: &str = "Rendered by `cargo run --release -p ";

/// The render commands a page prints, each on a line of its own starting `Rendered by`, as
/// book/render-images.sh finds them.
fn render_commands(page: &str) -> Result<Vec<RenderCommand>, String> {
    let mut out = Vec::new();
    for line in page.lines().filter(|l| l.starts_with("Rendered by")) {
        let command = line
            .strip_prefix(PREFIX)
            .and_then(|c| c.split_once('`'))
            .map(|(c, _)| c)
            .ok_or_else(|| format!("not a render command: {line}"))?;
        let mut words = command.split_whitespace();
        let package = words.next().ok_or("no package")?.to_string();
        if words.next() != Some("--") {
            return Err(format!("expected `--` after the package: {line}"));
        }
        let mut flags = BTreeMap::new();
        while let Some(flag) = words.next() {
            let value = words.next().ok_or_else(|| format!("{flag} has no value"))?;
            if !flag.starts_with('-') || flags.insert(flag.to_string(), value.to_string()).is_some()
            {
                return Err(format!("bad or repeated flag {flag}: {line}"));
            }
        }
        let output = flags
            .remove("-o")
            .filter(|o| o.starts_with("book/src/images/") && o.ends_with(".png"))
            .ok_or_else(|| format!("must end with -o book/src/images/NAME.png: {line}"))?;
        out.push(RenderCommand {
            package,
            flags,
            output,
        });
    }
    Ok(out)
}

impl RenderCommand {
    fn number(&self, flag: &str) -> Option<u64> {
        self.flags.get(flag).map(|v| {
            v.parse()
                .unwrap_or_else(|_| panic!("{flag} {v}: not a number"))
        })
    }

    /// The settings the chapter's `main` derives from these flags: its own size unless
    /// `--width`/`--height` say otherwise, and for chapters that sample, `samples` jittered
    /// samples and seed 0 unless `--samples`/`--seed` say otherwise.
    fn settings(&self, size: (u32, u32), samples: Option<u32>) -> RenderSettings {
        let known = [
            "--width",
            "--height",
            "--samples",
            "--seed",
            "--scene",
            "--diffuse",
            "--bug",
        ];
        if let Some(flag) = self.flags.keys().find(|f| !known.contains(&f.as_str())) {
            panic!("{}: this test does not know the flag {flag}", self.package);
        }
        let side = |flag, default: u32| self.number(flag).map_or(default, |n| n as u32);
        let s = RenderSettings::new(side("--width", size.0), side("--height", size.1));
        match samples {
            Some(spp) => s
                .jittered(self.number("--samples").map_or(spp, |n| n as u32))
                .seed(self.number("--seed").unwrap_or(0)),
            None => {
                assert!(
                    self.number("--samples").is_none() && self.number("--seed").is_none(),
                    "{} does not sample",
                    self.package
                );
                s
            }
        }
    }

    /// What the chapter renders for this command, and the gamma its `main` writes it with.
    fn render(&self) -> (Rendered, Gamma) {
        let scene = self.flags.get("--scene").map(String::as_str);
        assert!(
            !self.flags.contains_key("--diffuse") || self.package == "ch07-diffuse",
            "{}: --diffuse",
            self.package
        );
        assert!(
            !self.flags.contains_key("--bug") || self.package == "ch07-diffuse",
            "{}: this test renders --bug for ch07-diffuse only",
            self.package
        );
        assert!(
            scene.is_none() || ["ch05-normals", "ch10-camera"].contains(&self.package.as_str()),
            "{}: --scene",
            self.package
        );
        let linear = |r| (r, Gamma::Linear);
        let two = |r| (r, Gamma::Two);
        match self.package.as_str() {
            "ch01-output-image" => linear(ch01_output_image::render_gradient(
                &self.settings(ch01_output_image::SIZE, None),
            )),
            "ch02-vec3" => linear(ch02_vec3::render_gradient(
                &self.settings(ch02_vec3::SIZE, None),
            )),
            "ch03-rays-background" => linear(ch03_rays_background::render_sky(
                &self.settings(ch03_rays_background::SIZE, None),
            )),
            "ch04-sphere" => linear(ch04_sphere::render_sphere(
                &self.settings(ch04_sphere::SIZE, None),
            )),
            "ch05-normals" => {
                let scene = match scene {
                    None | Some("world") => ch05_normals::Scene::World,
                    Some("single") => ch05_normals::Scene::Single,
                    Some(other) => panic!("ch05-normals: unknown --scene {other}"),
                };
                let s = self.settings(ch05_normals::SIZE, None);
                linear(ch05_normals::render_normals(scene, &s))
            }
            "ch06-antialiasing" => linear(ch06_antialiasing::render_antialiased(
                &self.settings(ch06_antialiasing::SIZE, Some(ch06_antialiasing::SAMPLES)),
            )),
            "ch07-diffuse" => {
                let diffuse = match self.flags.get("--diffuse").map(String::as_str) {
                    None | Some("in-ball") => Diffuse::InBall,
                    Some("lambertian") => Diffuse::Lambertian,
                    Some(other) => panic!("ch07-diffuse: unknown --diffuse {other}"),
                };
                // The bug museum's chapter 7 exhibits (the check page shows acne).
                let exhibit = self.flags.get("--bug").map(|name| {
                    let bug = <Bug as clap::ValueEnum>::from_str(name, false)
                        .unwrap_or_else(|_| panic!("ch07-diffuse: unknown --bug {name}"));
                    assert_eq!(bug.chapter(), 7, "ch07-diffuse: --bug {name}");
                    bug.shown()
                });
                let s = self.settings(ch07_diffuse::SIZE, Some(ch07_diffuse::SAMPLES));
                let gamma = exhibit.map_or(Gamma::Two, |e| e.gamma());
                (ch07_diffuse::render_diffuse(diffuse, &s, exhibit), gamma)
            }
            "ch08-metal" => two(ch08_metal::render_metal(
                &self.settings(ch08_metal::SIZE, Some(ch08_metal::SAMPLES)),
                None,
            )),
            "ch09-dielectric" => two(ch09_dielectric::render_dielectric(
                &self.settings(ch09_dielectric::SIZE, Some(ch09_dielectric::SAMPLES)),
                None,
            )),
            "ch10-camera" => {
                let scene = match scene {
                    Some("fov") => ch10_camera::Scene::Fov,
                    Some("look-at") => ch10_camera::Scene::LookAt,
                    None | Some("zoom") => ch10_camera::Scene::Zoom,
                    Some(other) => panic!("ch10-camera: unknown --scene {other}"),
                };
                let s = self.settings(ch10_camera::SIZE, Some(ch10_camera::SAMPLES));
                two(ch10_camera::render_camera(scene, &s))
            }
            "ch11-defocus" => two(ch11_defocus::render_defocus(
                &self.settings(ch11_defocus::SIZE, Some(ch11_defocus::SAMPLES)),
                None,
            )),
            "ch12-cover" => {
                let s = self.settings(ch12_cover::SIZE, Some(ch12_cover::SAMPLES));
                let world = ch12_cover::scene::world(ch12_cover::scene::Layout::Book);
                (ch12_cover::render_cover(&world, &s), Gamma::Two)
            }
            other => panic!("this test does not know how to render {other}: add it here"),
        }
    }
}

#[test]
fn every_image_exists_is_shown_and_has_its_command() {
    let mut shown = BTreeSet::new();
    let mut charts = BTreeSet::new();
    let mut commanded = BTreeSet::new();
    for (page, text) in pages() {
        let images: BTreeSet<String> = shown_images(&text).into_iter().collect();
        for image in &images {
            if let Some(chart) = image.strip_prefix("charts/") {
                // A chart is a copy of what `weekend-bench`'s `chart` binary wrote.
                let copy = fs::read(book_src().join(image))
                    .unwrap_or_else(|e| panic!("{page}: shows {image}: {e}"));
                let made = fs::read(root().join("bench/charts").join(chart))
                    .unwrap_or_else(|e| panic!("{page}: {image} is not in bench/charts: {e}"));
                assert!(
                    copy == made,
                    "{page}: {image} differs from bench/charts/{chart} (run book/render-images.sh)"
                );
                assert!(charts.insert(chart.to_string()), "{image} is shown twice");
                continue;
            }
            let name = image
                .strip_prefix("images/")
                .unwrap_or_else(|| panic!("{page}: {image} is not in images/"));
            assert!(
                book_src().join(image).is_file(),
                "{page}: shows {image}, which does not exist (run book/render-images.sh)"
            );
            assert!(shown.insert(name.to_string()), "{image} is shown twice");
        }
        for c in check_commands(&text).unwrap_or_else(|e| panic!("{page}: {e}")) {
            let name = c.diff.strip_prefix("book/src/images/").unwrap().to_string();
            assert!(
                images.contains(&format!("images/{name}")),
                "{page}: checks into {name} but does not show it"
            );
            assert!(commanded.insert(name.clone()), "{name} is made twice");
        }
        let commands = render_commands(&text).unwrap_or_else(|e| panic!("{page}: {e}"));
        for c in commands {
            let name = c
                .output
                .strip_prefix("book/src/images/")
                .unwrap()
                .to_string();
            assert!(
                images.contains(&format!("images/{name}")),
                "{page}: renders {name} but does not show it"
            );
            assert!(commanded.insert(name.clone()), "{name} is rendered twice");
        }
    }
    assert_eq!(
        shown, commanded,
        "every image shown needs its `Rendered by` line"
    );
    let files: BTreeSet<String> = fs::read_dir(book_src().join("images"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        files, shown,
        "book/src/images/ holds exactly the images the pages show"
    );
    assert!(shown.len() >= 7);
    let chart_files: BTreeSet<String> = fs::read_dir(book_src().join("charts"))
        .map(|dir| {
            dir.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(
        chart_files, charts,
        "book/src/charts/ holds exactly the charts the pages show"
    );
}

#[test]
fn every_image_is_what_its_chapter_renders() {
    let mut count = 0;
    for (page, text) in pages() {
        for c in render_commands(&text).unwrap() {
            let (rendered, gamma) = c.render();
            let path = root().join(&c.output);
            let file = image::open(&path)
                .unwrap_or_else(|e| panic!("{page}: {}: {e}", path.display()))
                .to_rgb8();
            let image = &rendered.image;
            assert_eq!(
                (file.width(), file.height()),
                (image.width(), image.height()),
                "{}: size",
                c.output
            );
            let expected = image.to_rgb8(gamma);
            let differing = file
                .as_raw()
                .iter()
                .zip(&expected)
                .filter(|(a, b)| a != b)
                .count();
            assert_eq!(
                differing, 0,
                "{page}: {} differs from what {} renders in {differing} channels \
                 (run book/render-images.sh)",
                c.output, c.package
            );
            count += 1;
        }
    }
    assert!(count >= 7);
}

// ---- the check tool's --diff pictures ----

/// A `check` command a page prints under a `--diff` picture it shows.
#[derive(Debug)]
struct CheckCommand {
    input: String,
    chapter: Option<u32>,
    scene: Option<String>,
    samples: Option<u32>,
    diff: String,
}

const CHECK_PREFIX: &str = "Checked by `cargo run --release -p check -- ";

/// The check commands a page prints, each on a line of its own starting `Checked by`.
fn check_commands(page: &str) -> Result<Vec<CheckCommand>, String> {
    let mut out = Vec::new();
    for line in page.lines().filter(|l| l.starts_with("Checked by")) {
        let command = line
            .strip_prefix(CHECK_PREFIX)
            .and_then(|c| c.split_once('`'))
            .map(|(c, _)| c)
            .ok_or_else(|| format!("not a check command: {line}"))?;
        let mut words = command.split_whitespace();
        let input = words.next().ok_or("no input")?.to_string();
        let mut flags = BTreeMap::new();
        while let Some(flag) = words.next() {
            let value = words.next().ok_or_else(|| format!("{flag} has no value"))?;
            flags.insert(flag.to_string(), value.to_string());
        }
        let number = |f: &str| flags.get(f).map(|v| v.parse::<u32>().expect("a number"));
        let diff = flags
            .get("--diff")
            .filter(|d| d.starts_with("book/src/images/") && d.ends_with(".png"))
            .ok_or_else(|| format!("must write --diff book/src/images/NAME.png: {line}"))?
            .clone();
        out.push(CheckCommand {
            input,
            chapter: number("--chapter"),
            scene: flags.get("--scene").cloned(),
            samples: number("--samples"),
            diff,
        });
    }
    Ok(out)
}

#[test]
fn every_diff_is_what_check_draws() {
    let mut count = 0;
    for (page, text) in pages() {
        for c in check_commands(&text).unwrap() {
            let bytes = fs::read(root().join(&c.input))
                .unwrap_or_else(|e| panic!("{page}: {}: {e}", c.input));
            let picture = check::decode(&bytes).unwrap();
            let scene = c
                .chapter
                .map(|n| check::Scene::of_chapter(n, c.scene.as_deref()).unwrap());
            let request = check::Request {
                scene,
                among: None,
                samples: c.samples,
                progress: false,
            };
            let outcome = check::check(&picture, &request);
            let (w, h, rgb) = check::diff::render(&picture, &outcome.expected);
            let file = image::open(root().join(&c.diff))
                .unwrap_or_else(|e| panic!("{page}: {}: {e}", c.diff))
                .to_rgb8();
            assert_eq!((file.width(), file.height()), (w, h), "{}: size", c.diff);
            assert!(
                file.as_raw() == &rgb,
                "{page}: {} differs from what check draws (run book/render-images.sh)",
                c.diff
            );
            count += 1;
        }
    }
    assert!(count >= 3);
}

// ---- the checks themselves can fail ----

#[test]
fn the_checks_reject_broken_input() {
    let good = "// ANCHOR: a\nlet x = 1;\n// ANCHOR_END: a\n";
    assert_eq!(anchors(good).unwrap().get("a"), Some(&1));
    for bad in [
        "// ANCHOR: a\nlet x = 1;\n",       // never closed
        "let x = 1;\n// ANCHOR_END: a\n",   // closed, never opened
        "// ANCHOR: a\n// ANCHOR_END: a\n", // empty
        "// ANCHOR: a\nx\n// ANCHOR_END: a\n// ANCHOR: a\ny\n// ANCHOR_END: a\n", // twice
        "// ANCHOR: a b\nx\n// ANCHOR_END: a b\n", // bad name
        "//ANCHOR: a\nx\n//ANCHOR_END: a\n", // malformed marker
    ] {
        assert!(anchors(bad).is_err(), "accepted: {bad:?}");
    }

    let page = "```rust\n{{#include ../../x.rs:a}}\n```\n\\{{#include shown.rs:b}}\n";
    assert_eq!(
        includes(page).unwrap(),
        vec![("../../x.rs".into(), "a".into())]
    );
    for bad in [
        "{{#include ../../x.rs}}",
        "{{#include ../../x.rs:10:20}}",
        "{{#rustdoc_include ../../x.rs:a}}",
        "{{#include ../../x.rs:a",
    ] {
        assert!(includes(bad).is_err(), "accepted: {bad:?}");
    }

    let cited = cited_tests("see `common/src/a.rs::b_c` and `x::y` and `a/b.rs::`");
    assert_eq!(cited, vec![("common/src/a.rs".into(), "b_c".into())]);

    let shown = shown_images("![a](images/x.png)\n[link](y.md) ![b c](images/z.png)");
    assert_eq!(shown, ["images/x.png", "images/z.png"]);

    let ok =
        "Rendered by `cargo run --release -p ch04-sphere -- --width 20 -o book/src/images/a.png`";
    let c = &render_commands(ok).unwrap()[0];
    assert_eq!(
        (c.package.as_str(), c.output.as_str()),
        ("ch04-sphere", "book/src/images/a.png")
    );
    assert_eq!(c.settings((200, 100), None), RenderSettings::new(20, 100));
    for bad in [
        "Rendered by `cargo run -p ch04-sphere -- -o book/src/images/a.png`",
        "Rendered by `cargo run --release -p ch04-sphere -- -o a.png`",
        "Rendered by `cargo run --release -p ch04-sphere -o book/src/images/a.png`",
        "Rendered by `cargo run --release -p ch04-sphere -- --width -o book/src/images/a.png`",
    ] {
        assert!(render_commands(bad).is_err(), "accepted: {bad:?}");
    }
}
