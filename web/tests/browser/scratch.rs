//! Fresh folders for one run of the test: the fixtures, chromium's profiles, the native renders.

use std::path::{Path, PathBuf};

/// An empty folder named `name` under cargo's temporary folder for tests, made anew.
pub fn dir(name: &str) -> PathBuf {
    // The process id keeps two runs at once (a test and a rerun) out of each other's files.
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("browser")
        .join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("making {}: {e}", dir.display()));
    dir
}
