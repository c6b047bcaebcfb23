//! What the check's tests share: the independent C++ programs of `tests/reference`, compiled
//! with a learner's mistakes switched on, and pictures made by the chapters themselves.

#![allow(dead_code)]

use check::{Outcome, Picture, Request, Scene};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex, OnceLock};

/// The reference program `stem` compiled with the given `-D` switches (cached per set). Each
/// program is compiled once, under its own lock: a test waiting for another program's compile
/// would leave a core idle.
pub fn program(stem: &str, defines: &[&str]) -> PathBuf {
    static BUILT: Mutex<Vec<(PathBuf, Arc<OnceLock<()>>)>> = Mutex::new(Vec::new());
    let name = std::iter::once(stem.to_owned())
        .chain(defines.iter().map(|d| d.to_ascii_lowercase()))
        .collect::<Vec<_>>()
        .join("-");
    let exe = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let once = {
        let mut built = BUILT.lock().unwrap();
        match built.iter().find(|(p, _)| *p == exe) {
            Some((_, once)) => Arc::clone(once),
            None => {
                let once = Arc::new(OnceLock::new());
                built.push((exe.clone(), Arc::clone(&once)));
                once
            }
        }
    };
    once.get_or_init(|| {
        let src = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/reference")
            .join(format!("{stem}.cc"));
        let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
        let status = Command::new(&cxx)
            .args(["-O2", "-ffp-contract=off", "-o"])
            .arg(&exe)
            .args(defines.iter().map(|d| format!("-D{d}")))
            .arg(&src)
            .status()
            .unwrap_or_else(|e| panic!("these tests need a C++ compiler ({cxx}): {e}"));
        assert!(status.success(), "compiling {}", src.display());
    });
    exe
}

/// The file the book's program for chapters 7 to 12 (and 6) writes, with `defines` switched on.
pub fn book_image(
    scene: &str,
    nx: u32,
    ny: u32,
    samples: u32,
    seed: u64,
    defines: &[&str],
) -> Vec<u8> {
    let mut all = vec!["IMAGE"];
    all.extend_from_slice(defines);
    let out = Command::new(program("book_ch07_11", &all))
        .args([scene.to_owned(), nx.to_string(), ny.to_string()])
        .args([samples.to_string(), seed.to_string()])
        .output()
        .unwrap();
    assert!(out.status.success(), "reference scene {scene}");
    out.stdout
}

/// The file the book's program for chapters 1 to 5 writes.
pub fn early_image(args: &[&str], defines: &[&str]) -> Vec<u8> {
    let out = Command::new(program("book_ch01_05", defines))
        .args(args)
        .output()
        .unwrap();
    assert!(out.status.success(), "reference chapter {args:?}");
    out.stdout
}

/// The book program's name of a scene of chapter 6 on.
pub fn program_scene(scene: Scene) -> &'static str {
    match scene {
        Scene::Ch06 => "6",
        Scene::Ch07 => "7",
        Scene::Ch08 => "8",
        Scene::Ch09 => "9",
        Scene::Ch10Fov => "10-fov",
        Scene::Ch10LookAt => "10-look-at",
        Scene::Ch10Zoom => "10-zoom",
        Scene::Ch11 => "11",
        Scene::Ch12 => "12",
        _ => panic!("{scene:?} is chapters 1 to 5's program"),
    }
}

/// Checks a file's bytes, as the command does, with or without the chapter.
pub fn check(bytes: &[u8], scene: Option<Scene>, samples: Option<u32>) -> Outcome {
    let picture: Picture = check::decode(bytes).expect("a valid image");
    check::check(
        &picture,
        &Request {
            scene,
            among: None,
            samples,
            progress: false,
        },
    )
}

/// The first mistake named, if any.
pub fn first_mistake(o: &Outcome) -> Option<&'static str> {
    o.explained.first().map(|r| r.mistake.name)
}

/// A one-line account of an outcome, for failure messages.
pub fn account(o: &Outcome) -> String {
    let mut s = check::report::verdict("image", o);
    for line in check::report::explanations(o) {
        s.push_str(" | ");
        s.push_str(&line);
    }
    s
}

/// Runs a correct picture's check at up to three seeds (`run(k)` for k = 0, 1, 2; `Err` with an
/// account when it is called wrong) and passes if two match: at the check's 1 % false alarm per
/// picture a correct picture fails this with probability 3 · 0.01² ≈ 0.0003, whatever the
/// streams. It stops as soon as two have matched.
pub fn two_of_three(mut run: impl FnMut(u64) -> Result<(), String>) {
    let (mut passed, mut failed) = (0, Vec::new());
    for k in 0..3 {
        match run(k) {
            Ok(()) => passed += 1,
            Err(e) => failed.push(e),
        }
        if passed == 2 {
            return;
        }
    }
    panic!("{} of 3 called wrong:\n{}", failed.len(), failed.join("\n"));
}

/// Fails if more than one of `outcomes` (a case, and its account if it failed) failed. A case
/// fails by chance at most at the check's 1 % (a correct picture called wrong, or a mistake's
/// picture not named first: none of 580 in the power table, under 0.5 % at 95 %), so `n` cases
/// fail this by chance with probability at most n(n−1)/2 · 0.01²: 0.34 % for nine, whatever the
/// seeds and streams. A change that breaks what they test fails them all.
pub fn at_most_one_failed(outcomes: Vec<(String, Option<String>)>) {
    let n = outcomes.len();
    let failed: Vec<String> = outcomes
        .into_iter()
        .filter_map(|(case, f)| f.map(|f| format!("{case}: {f}")))
        .collect();
    assert!(
        failed.len() <= 1,
        "{} of {n} failed:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

/// `None` if the check names `name` first for `o` and does not call it a match, else an account.
pub fn unless_named_first(o: &Outcome, name: &str) -> Option<String> {
    (o.matches || first_mistake(o) != Some(name)).then(|| account(o))
}
