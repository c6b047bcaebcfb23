//! The workspace's `rust-version` is the release the code needs, so a user on an older Rust gets
//! cargo's one line ("requires rustc 1.88") instead of a compile error.
//!
//! Clippy's `incompatible_msrv` (on in CI through `clippy::all`) flags standard-library APIs
//! newer than `rust-version`; it cannot see language features, and only the current toolchain
//! is installed here, so this test finds the newer language features the sources use by their
//! syntax and checks `rust-version` against the newest of them. A feature not in `FEATURES` is
//! not seen: add it here when the code first uses it.

use std::fs;
use std::path::{Path, PathBuf};

/// A language feature newer than the 2024 edition's 1.85, the release that stabilised it, and
/// whether a line of source uses it (given the line and the one after it).
struct Feature {
    name: &'static str,
    since: (u32, u32),
    used: fn(&str, &str) -> bool,
}

const FEATURES: [Feature; 2] = [
    Feature {
        name: "let chains (`if let … && …`)",
        since: (1, 88),
        used: |line, next| {
            let code = line.split("//").next().unwrap_or("");
            let opens = code.contains("if let ") || code.contains("while let ");
            // The chain may go on in the next line, as rustfmt breaks it.
            opens
                && (code.contains("&&")
                    || !code.contains('{') && next.trim_start().starts_with("&&"))
                || code.trim_start().starts_with("&& let ")
                || code.contains(" && let ")
        },
    },
    Feature {
        name: "safe `#[target_feature]` functions",
        since: (1, 86),
        used: |line, next| {
            line.trim_start().starts_with("#[target_feature")
                && next.contains("fn ")
                && !next.contains("unsafe fn")
        },
    },
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every `.rs` file of the workspace, outside `target/`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() && !name.starts_with('.') && name != "target" {
            sources(&path, out);
        } else if name.ends_with(".rs") {
            out.push(path);
        }
    }
}

/// The workspace's `rust-version`, as (major, minor).
fn rust_version() -> (u32, u32) {
    let manifest = fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let line = manifest
        .lines()
        .find(|l| l.starts_with("rust-version"))
        .expect("a rust-version in the workspace manifest");
    let version = line.split('"').nth(1).unwrap();
    let mut parts = version.split('.').map(|p| p.parse::<u32>().unwrap());
    (parts.next().unwrap(), parts.next().unwrap())
}

/// The newest feature used, with a file and line that use it.
fn newest_used() -> Option<((u32, u32), String)> {
    let mut files = Vec::new();
    sources(&root(), &mut files);
    let mut newest: Option<((u32, u32), String)> = None;
    for file in files {
        // This file names the features in its own code.
        if file.ends_with("tests/tests/msrv.rs") {
            continue;
        }
        let text = fs::read_to_string(&file).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let next = lines.get(i + 1).copied().unwrap_or("");
            for f in &FEATURES {
                if (f.used)(line, next) && newest.as_ref().is_none_or(|(v, _)| f.since > *v) {
                    let at = format!("{} in {}:{}", f.name, file.display(), i + 1);
                    newest = Some((f.since, at));
                }
            }
        }
    }
    newest
}

#[test]
fn rust_version_is_the_release_the_code_needs() {
    let declared = rust_version();
    let Some((needed, at)) = newest_used() else {
        panic!("no feature of FEATURES is used: lower rust-version to 1.85, the 2024 edition's");
    };
    assert!(
        declared >= needed,
        "rust-version {declared:?} is older than {needed:?}, which {at} needs"
    );
    assert_eq!(
        declared, needed,
        "rust-version {declared:?} is newer than the newest feature found ({at})"
    );
}

#[test]
fn the_detectors_see_what_they_look_for() {
    let chains = &FEATURES[0];
    assert!((chains.used)("    if let Some(x) = a && x > 1 {", ""));
    assert!((chains.used)("        && let Some(y) = b", ""));
    assert!(!(chains.used)("    if let Some(x) = a {", ""));
    assert!(!(chains.used)("    if a && b {", ""));
    assert!((chains.used)("    if let Some(x) = a", "        && x > 1"));
    assert!(!(chains.used)(
        "    if let Some(x) = a {",
        "        && x > 1"
    ));
    let safe = &FEATURES[1];
    assert!((safe.used)(
        "#[target_feature(enable = \"avx2\")]",
        "fn f() {}"
    ));
    assert!(!(safe.used)(
        "#[target_feature(enable = \"avx2\")]",
        "unsafe fn f() {}"
    ));
}
