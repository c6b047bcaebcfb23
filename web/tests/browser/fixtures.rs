//! The check page's inputs: pictures a learner's program would write, made by the independent
//! C++ program of `tests/reference` with its mistakes switched on at compile time.

use crate::native::root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The book's program for chapters 7 to 12 compiled into `programs` with `-DIMAGE` and `defines`
/// (`LEARNER_ACNE`), so it prints the P3 file a learner's program writes.
fn program(programs: &Path, defines: &[&str]) -> PathBuf {
    let name = std::iter::once("book_ch07_11".to_owned())
        .chain(defines.iter().map(|d| d.to_ascii_lowercase()))
        .collect::<Vec<_>>()
        .join("-");
    let exe = programs.join(name);
    if exe.is_file() {
        return exe;
    }
    let source = root().join("tests/reference/book_ch07_11.cc");
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    // No fused multiply-adds: the same rounding as the check's tests build it with.
    let status = Command::new(&cxx)
        .args(["-O2", "-ffp-contract=off", "-DIMAGE", "-o"])
        .arg(&exe)
        .args(defines.iter().map(|d| format!("-D{d}")))
        .arg(&source)
        .status()
        .unwrap_or_else(|e| panic!("the check page's fixtures need a C++ compiler ({cxx}): {e}"));
    assert!(status.success(), "compiling {}", source.display());
    exe
}

/// The book program's picture of `scene` (`7`, `10-zoom`) at `width`x`height`, `samples` and
/// `seed`, with `defines` switched on, written to `fixtures/name`; the program is compiled into
/// `programs` (once for each set of `defines`).
pub fn book_image(
    (programs, fixtures): (&Path, &Path),
    name: &str,
    scene: &str,
    (width, height, samples, seed): (u32, u32, u32, u64),
    defines: &[&str],
) -> PathBuf {
    let out = Command::new(program(programs, defines))
        .args([scene.to_owned(), width.to_string(), height.to_string()])
        .args([samples.to_string(), seed.to_string()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the reference program's scene {scene}"
    );
    let file = fixtures.join(name);
    std::fs::write(&file, &out.stdout).unwrap();
    file
}
