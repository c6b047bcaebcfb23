//! Chapter 12 (beyond the book): the C++ programs ours is timed against, compiled as the
//! author's program was measured (`-O3 -march=native`), and the wall time of a whole process.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// Compiles `src` with `$CXX` (default `c++`) `-O3 -march=native`, its quoted includes also
/// looked for in `headers`, into the temporary directory as `name`; or says why it could not.
pub fn compile(src: &Path, name: &str, headers: Option<&Path>) -> Result<PathBuf, String> {
    let exe = std::env::temp_dir().join(format!("{name}-{}", std::process::id()));
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    let mut command = Command::new(&cxx);
    command.args(["-O3", "-march=native"]);
    if let Some(dir) = headers {
        command.arg("-I").arg(dir);
    }
    let built = command
        .arg("-o")
        .arg(&exe)
        .arg(src)
        .status()
        .map_err(|e| format!("{cxx}: {e}"))?;
    if !built.success() {
        return Err(format!("{cxx} failed on {}", src.display()));
    }
    Ok(exe)
}

/// The wall seconds of a whole process: `exe` with `args`, its standard output discarded.
pub fn process_seconds(exe: &Path, args: &[&str]) -> Result<f64, String> {
    let start = Instant::now();
    let ran = Command::new(exe).args(args).stdout(Stdio::null()).status();
    let seconds = start.elapsed().as_secs_f64();
    match ran {
        Ok(status) if status.success() => Ok(seconds),
        Ok(status) => Err(format!("{} exited with {status}", exe.display())),
        Err(e) => Err(format!("{}: {e}", exe.display())),
    }
}
