//! The check page's inputs: pictures a learner's program would write, made by the independent
//! C++ program of `tests/reference` with its mistakes switched on at compile time.

use crate::native::root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The book's program for chapters 7 to 12 compiled into `programs` with `-DIMAGE` and `defines`
/// (`LEARNER_ACNE`), so it prints the P3 file a learner's program writes.
fn program(programs: &Path, defines: &[&str]) -> PathBuf {
    compiled(programs, "book_ch07_11", &[&["IMAGE"], defines].concat())
}

/// The program `tests/reference/{stem}.cc` compiled into `programs` with `defines`, once.
fn compiled(programs: &Path, stem: &str, defines: &[&str]) -> PathBuf {
    let name = std::iter::once(stem.to_owned())
        .chain(defines.iter().map(|d| d.to_ascii_lowercase()))
        .collect::<Vec<_>>()
        .join("-");
    let exe = programs.join(name);
    if exe.is_file() {
        return exe;
    }
    let source = root().join(format!("tests/reference/{stem}.cc"));
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    // No fused multiply-adds: the same rounding as the check's tests build it with.
    let status = Command::new(&cxx)
        .args(["-O2", "-ffp-contract=off", "-o"])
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
    let exe = program(programs, defines);
    let args = [scene.to_owned()]
        .into_iter()
        .chain(numbers(width, height, samples, seed));
    written(&fixtures.join(name), &exe, args)
}

/// The editions' program's picture of `edition`'s (`v4`) Image `image`, as [`book_image`].
pub fn edition_image(
    (programs, fixtures): (&Path, &Path),
    name: &str,
    (edition, image): (&str, u32),
    (width, height, samples, seed): (u32, u32, u32, u64),
    defines: &[&str],
) -> PathBuf {
    let exe = compiled(programs, "editions", defines);
    let args = [edition.to_owned(), image.to_string()]
        .into_iter()
        .chain(numbers(width, height, samples, seed));
    written(&fixtures.join(name), &exe, args)
}

fn numbers(width: u32, height: u32, samples: u32, seed: u64) -> impl Iterator<Item = String> {
    [width, height, samples]
        .map(|n| n.to_string())
        .into_iter()
        .chain([seed.to_string()])
}

/// What `exe` prints given `args`, written to `file`.
fn written(file: &Path, exe: &Path, args: impl Iterator<Item = String>) -> PathBuf {
    let out = Command::new(exe).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{} for {}",
        exe.display(),
        file.display()
    );
    std::fs::write(file, &out.stdout).unwrap();
    file.to_owned()
}
