//! The house a newcomer reads: the book's core imports none of the plumbing, shards, museum or
//! acceleration; no two modules of `common` import each other; and chapter N uses only what
//! chapters up to N introduce (each core module's first line names its chapter).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every `.rs` file below `dir`.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut dirs = vec![dir.to_owned()];
    while let Some(d) = dirs.pop() {
        for entry in fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The module a file of `common/src` is, as `folder::module` (a submodule file counts as its
/// parent: `accel/bvh/build.rs` is `accel::bvh`); `None` for lib.rs, mod.rs and the binary.
fn module_of(file: &Path) -> Option<String> {
    let rel = file.strip_prefix(root().join("common/src")).ok()?;
    let parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_owned())
        .collect();
    match parts.as_slice() {
        [folder, module, ..] if folder != "bin" && module != "mod" => {
            Some(format!("{folder}::{module}"))
        }
        _ => None,
    }
}

/// The `folder::module`s a text names after `prefix` (`crate::` or `common::`).
fn named_modules(text: &str, prefix: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    for (at, _) in text.match_indices(prefix) {
        let rest = &text[at + prefix.len()..];
        let path: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
            .collect();
        let segs: Vec<&str> = path.split("::").filter(|s| !s.is_empty()).collect();
        if let [folder, module, ..] = segs.as_slice()
            && module.chars().next().is_some_and(char::is_lowercase)
        {
            found.insert(format!("{folder}::{module}"));
        }
    }
    found
}

/// Each module of `common` and the modules it names.
fn imports() -> BTreeMap<String, BTreeSet<String>> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in rust_files(&root().join("common/src")) {
        let Some(module) = module_of(&file) else {
            continue;
        };
        let text = fs::read_to_string(&file).unwrap();
        let uses = graph.entry(module.clone()).or_default();
        uses.extend(named_modules(&text, "crate::"));
        uses.remove(&module);
    }
    graph
}

#[test]
fn the_core_imports_only_the_core() {
    let graph = imports();
    let core: Vec<_> = graph.keys().filter(|m| m.starts_with("book::")).collect();
    assert!(core.len() >= 10, "only {} core modules found", core.len());
    for (module, uses) in &graph {
        if !module.starts_with("book::") {
            continue;
        }
        for used in uses {
            assert!(used.starts_with("book::"), "{module} imports {used}");
        }
    }
}

#[test]
fn no_two_modules_import_each_other() {
    let graph = imports();
    let edges: usize = graph.values().map(BTreeSet::len).sum();
    assert!(edges >= 20, "only {edges} imports found");
    for (a, uses) in &graph {
        for b in uses {
            assert!(
                !graph.get(b).is_some_and(|u| u.contains(a)),
                "{a} and {b} import each other"
            );
        }
    }
}

/// The chapter a core module's first line names (`//! Chapter 7: …`).
fn chapter_of(module: &str) -> u32 {
    let (folder, name) = module.split_once("::").unwrap();
    let file = root().join(format!("common/src/{folder}/{name}.rs"));
    let text = fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let first = text.lines().next().unwrap_or("");
    let number = first
        .strip_prefix("//! Chapter ")
        .and_then(|r| r.split(|c: char| !c.is_ascii_digit()).next())
        .and_then(|n| n.parse().ok());
    number.unwrap_or_else(|| panic!("{module}'s first line names no chapter: {first}"))
}

#[test]
fn every_module_says_its_chapter_or_that_it_is_beyond_the_book() {
    for file in rust_files(&root().join("common/src")) {
        let text = fs::read_to_string(&file).unwrap();
        let first = text.lines().next().unwrap_or("");
        let core = file.components().any(|c| c.as_os_str() == "book");
        let ok = if core && !file.ends_with("mod.rs") {
            first.starts_with("//! Chapter ")
        } else {
            first.contains("eyond the book")
                || first.starts_with("//! The ")
                || first.starts_with("//! `")
        };
        assert!(ok, "{}: {first}", file.display());
    }
}

#[test]
fn a_chapter_uses_nothing_a_later_chapter_introduces() {
    let mut checked = 0;
    for dir in fs::read_dir(root().join("chapters")).unwrap() {
        let dir = dir.unwrap().path();
        let name = dir.file_name().unwrap().to_string_lossy().into_owned();
        let n: u32 = name[2..4].parse().unwrap();
        for file in rust_files(&dir.join("src")) {
            let text = fs::read_to_string(&file).unwrap();
            for module in named_modules(&text, "common::") {
                if module.starts_with("book::") {
                    let k = chapter_of(&module);
                    assert!(k <= n, "{name} uses common::{module}, chapter {k}'s");
                    checked += 1;
                }
            }
            // A chapter crate: its own, or an earlier one.
            for (at, _) in text.match_indices("use ch") {
                let k: u32 = text[at + 6..at + 8].parse().unwrap();
                assert!(k <= n, "{name} uses chapter {k}'s crate");
            }
        }
    }
    assert!(checked >= 30, "only {checked} uses of the core checked");
}

#[test]
fn the_checks_can_fail() {
    let text = "use crate::museum::bug::Exhibit;\nlet x = crate::book::random::uniform(r);";
    let found = named_modules(text, "crate::");
    assert!(found.contains("museum::bug") && found.contains("book::random"));
    assert_eq!(chapter_of("book::trace"), 8);
    assert_eq!(chapter_of("book::vec3"), 2);
}

/// Whether Rust source `text` holds a test that `cargo test` would run: a `#[test]`, a test
/// module, or a doc example.
fn holds_tests(text: &str) -> bool {
    text.lines().any(|line| {
        let line = line.trim_start();
        line.starts_with("#[test]")
            || line.starts_with("#[cfg(test)]")
            || (line.starts_with("///") || line.starts_with("//!"))
                && line.trim_start_matches('/').trim_start_matches('!').trim() == "```"
    })
}

#[test]
fn no_test_is_written_where_it_would_not_run() {
    // The chapters' crates turn their own tests off (their `Cargo.toml`): they are tested from
    // `tests/`. A test written there would compile and never run.
    let mut crates = 0;
    for entry in fs::read_dir(root().join("chapters")).unwrap() {
        let dir = entry.unwrap().path();
        let manifest = fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        if !manifest.contains("test = false") {
            continue;
        }
        crates += 1;
        for file in rust_files(&dir.join("src")) {
            let text = fs::read_to_string(&file).unwrap();
            assert!(
                !holds_tests(&text),
                "{} holds a test, which its crate's `test = false` would never run",
                file.display()
            );
        }
    }
    assert_eq!(crates, 12, "every chapter's crate turns its own tests off");
    // And the check sees each kind of test.
    assert!(holds_tests("#[test]\nfn f() {}"));
    assert!(holds_tests("#[cfg(test)]\nmod tests {}"));
    assert!(holds_tests("/// ```\n/// let x = 1;\n/// ```"));
    assert!(!holds_tests("/// A doc line naming `code`.\nfn f() {}"));
}
