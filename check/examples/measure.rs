//! Measures the check: its false-alarm rate on correct pictures from the independent C++
//! program at the book's settings, its power against each mistake, and its time.
//!
//! `cargo run --release -p check --example measure -- [SEEDS_PER_SCENE] [SEEDS_PER_MISTAKE]`
//! (defaults 25 and 10). It compiles `tests/reference/book_ch07_11.cc` with the system's C++
//! compiler, once per set of switches, into a temporary directory.

use check::chapters::{self, Variant};
use check::{Request, Scene};
use common::book::image::Gamma;
use common::museum::bug::Bug;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

fn program(dir: &Path, defines: &[&str]) -> PathBuf {
    let exe = dir.join(defines.join("-"));
    if !exe.exists() {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/book_ch07_11.cc");
        let status = Command::new("c++")
            .args(["-O2", "-ffp-contract=off", "-o"])
            .arg(&exe)
            .args(defines.iter().map(|d| format!("-D{d}")))
            .arg(src)
            .status()
            .expect("a C++ compiler");
        assert!(status.success());
    }
    exe
}

fn cpp(
    dir: &Path,
    defines: &[&str],
    scene: &str,
    size: (u32, u32),
    spp: u32,
    seed: u64,
) -> Vec<u8> {
    let mut all = vec!["IMAGE"];
    all.extend_from_slice(defines);
    let out = Command::new(program(dir, &all))
        .args([scene.to_owned(), size.0.to_string(), size.1.to_string()])
        .args([spp.to_string(), seed.to_string()])
        .output()
        .unwrap();
    out.stdout
}

fn judge(bytes: &[u8], scene: Option<Scene>) -> check::Outcome {
    let picture = check::decode(bytes).unwrap();
    check::check(
        &picture,
        &Request {
            scene,
            among: None,
            samples: None,
            progress: false,
        },
    )
}

fn exhibit_image(scene: Scene, bug: Bug, fixed: bool, seed: u64) -> Vec<u8> {
    let e = if fixed { bug.fixed() } else { bug.shown() };
    let s = chapters::settings(scene, 200, 100, 100, seed);
    let m = chapters::moments(
        scene,
        Variant {
            exhibit: Some(e),
            ..Variant::default()
        },
        &s,
    );
    let pixels = m
        .mean
        .iter()
        .map(|c| common::Color::new(c[0], c[1], c[2]))
        .collect();
    let image = common::Image::from_pixels(200, 100, pixels);
    let mut out = Vec::new();
    image.write_ppm(&mut out, e.gamma()).unwrap();
    out
}

fn main() {
    let args: Vec<u64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let (per_scene, per_mistake) = (
        args.first().copied().unwrap_or(25),
        args.get(1).copied().unwrap_or(10),
    );
    let dir = tempfile::tempdir().unwrap();
    let dir = dir.path();
    // False alarms.
    let scenes = [
        ("6", Scene::Ch06),
        ("7", Scene::Ch07),
        ("8", Scene::Ch08),
        ("9", Scene::Ch09),
        ("10-fov", Scene::Ch10Fov),
        ("10-look-at", Scene::Ch10LookAt),
        ("10-zoom", Scene::Ch10Zoom),
        ("11", Scene::Ch11),
        ("12", Scene::Ch12),
    ];
    let (mut alarms, mut trials) = (0, 0);
    for (name, scene) in scenes {
        let (size, spp) = if scene == Scene::Ch12 {
            ((300, 200), 10)
        } else {
            ((200, 100), 100)
        };
        let mut here = 0;
        for seed in 0..per_scene {
            let o = judge(&cpp(dir, &[], name, size, spp, 1000 + seed), None);
            if !o.matches || o.scene != scene {
                here += 1;
                eprintln!("false alarm: {}", check::report::verdict(name, &o));
            }
        }
        println!("false alarms, scene {name}: {here}/{per_scene}");
        alarms += here;
        trials += per_scene;
    }
    println!("false alarms, all: {alarms}/{trials}");
    // Power.
    let cpp_mistakes: [(&str, &str, &str); 11] = [
        ("LEARNER_ACNE", "7", "acne"),
        ("LEARNER_NO_GAMMA", "7", "no-gamma"),
        ("LEARNER_LAMBERT", "7", "cos3-diffuse"),
        ("LEARNER_HEMISPHERE", "7", "hemisphere-diffuse"),
        ("LEARNER_RAW_SKY", "8", "sky-without-unit-vector"),
        ("LEARNER_DOUBLE_GAMMA", "9", "double-gamma"),
        ("LEARNER_UPSIDE_DOWN", "9", "upside-down"),
        ("LEARNER_MIRRORED", "9", "mirrored"),
        ("LEARNER_BGR", "8", "channel-order"),
        ("LEARNER_WRAP", "7", "wrap"),
        ("LEARNER_WRAP_TEXT", "9", "wrap"),
    ];
    for (define, scene, name) in cpp_mistakes {
        let (mut differs, mut first) = (0, 0);
        for seed in 0..per_mistake {
            let o = judge(
                &cpp(dir, &[define], scene, (200, 100), 100, 2000 + seed),
                None,
            );
            differs += u32::from(!o.matches);
            first += u32::from(o.explained.first().map(|r| r.mistake.name) == Some(name));
        }
        println!(
            "power, {name} (C++ -D{define}, scene {scene}): differs {differs}/{per_mistake}, named first {first}/{per_mistake}"
        );
    }
    let exhibits = [
        (Scene::Ch08, Bug::FuzzAbsorbed, true, "fuzz-absorbed"),
        (
            Scene::Ch09,
            Bug::GlassAttenuation,
            false,
            "glass-attenuation",
        ),
        (Scene::Ch09, Bug::NeverReflects, false, "never-reflects"),
        (Scene::Ch09, Bug::LeavingSchlick, true, "leaving-schlick"),
        (
            Scene::Ch11,
            Bug::DefocusFromCentre,
            false,
            "defocus-from-centre",
        ),
    ];
    for (scene, bug, fixed, name) in exhibits {
        let (mut differs, mut first) = (0, 0);
        for seed in 0..per_mistake {
            let o = judge(&exhibit_image(scene, bug, fixed, 3000 + seed), Some(scene));
            differs += u32::from(!o.matches);
            first += u32::from(o.explained.first().map(|r| r.mistake.name) == Some(name));
        }
        let side = if fixed { "--fix" } else { "--bug" };
        println!(
            "power, {name} (chapter {} {side}): differs {differs}/{per_mistake}, named first {first}/{per_mistake}",
            scene.chapter()
        );
    }
    let (mut differs, mut first) = (0, 0);
    for seed in 0..per_mistake {
        let o = judge(&cpp(dir, &[], "9", (200, 100), 10, 4000 + seed), None);
        differs += u32::from(!o.matches);
        first += u32::from(o.explained.first().map(|r| r.mistake.name) == Some("fewer-samples"));
    }
    println!(
        "power, fewer-samples (C++ at 10 spp, scene 9): differs {differs}/{per_mistake}, named first {first}/{per_mistake}"
    );
    // Time, one after another, with and without --chapter.
    let _ = Gamma::Two;
    for (label, bytes, scene) in [
        (
            "200x100 ch09, correct, no --chapter",
            cpp(dir, &[], "9", (200, 100), 100, 5),
            None,
        ),
        (
            "200x100 ch09, correct, --chapter 9",
            cpp(dir, &[], "9", (200, 100), 100, 5),
            Some(Scene::Ch09),
        ),
        (
            "200x100 ch09, upside down, no --chapter",
            cpp(dir, &["LEARNER_UPSIDE_DOWN"], "9", (200, 100), 100, 5),
            None,
        ),
        (
            "200x100 ch07, exact Lambertian, --chapter 7",
            cpp(dir, &["LEARNER_LAMBERT"], "7", (200, 100), 100, 5),
            Some(Scene::Ch07),
        ),
        (
            "300x200 cover, correct, no --chapter",
            cpp(dir, &[], "12", (300, 200), 10, 5),
            None,
        ),
        (
            "300x200 cover, acne, --chapter 12",
            cpp(dir, &["LEARNER_ACNE"], "12", (300, 200), 10, 5),
            Some(Scene::Ch12),
        ),
    ] {
        let start = Instant::now();
        let o = judge(&bytes, scene);
        println!(
            "time, {label}: {:.2} s ({})",
            start.elapsed().as_secs_f64(),
            if o.matches { "matches" } else { "differs" }
        );
    }
}
