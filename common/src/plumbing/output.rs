//! Beyond the book: writing a finished image safely, whole or not at all.
//!
//! The path is checked and a temporary file reserved beside it before any work is done; the image
//! is written there and renamed into place. A failed or interrupted render drops the temporary
//! file (which deletes it), so it never leaves half an image or clobbers a good one.

use crate::book::image::{Gamma, Image};
use crate::plumbing::error::Error;
use crate::plumbing::format::Format;
use crate::plumbing::interrupt::{self, Interrupt};
use crate::shards::shard::{Record, record_path};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Where a finished image goes.
#[derive(Debug)]
pub struct Output {
    target: Target,
    /// When raised, nothing is written.
    interrupt: Option<Interrupt>,
}

#[derive(Debug)]
enum Target {
    /// The book's P3 text on stdout.
    Stdout,
    /// A file, written first to `temp` beside it and renamed into place.
    File {
        path: PathBuf,
        format: Format,
        /// Deleted if it is dropped before the rename.
        temp: tempfile::NamedTempFile,
    },
}

/// A temporary file beside `path`, named `.NAME.XXXXXX.tmp` so it is hidden and easy to spot.
fn temp_beside(path: &Path, dir: &Path) -> io::Result<tempfile::NamedTempFile> {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let prefix = format!(".{name}.");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".tmp");
    // tempfile makes private files (0600); a rendered image is an ordinary file.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644));
    builder.tempfile_in(dir)
}

impl Output {
    /// Checks `path` (stdout if none) before any work is done, and reserves a temporary file
    /// beside it; `flag` is the `--output` spelling named in errors.
    pub fn reserve(path: Option<&Path>, flag: &str) -> Result<Output, Error> {
        let interrupt = interrupt::installed();
        let Some(path) = path else {
            return Ok(Output {
                target: Target::Stdout,
                interrupt,
            });
        };
        let bad = |why: String| Error::Usage(format!("{flag} {}: {why}", path.display()));
        let format = path
            .extension()
            .and_then(|e| e.to_str())
            .and_then(Format::from_extension)
            .ok_or_else(|| bad("unknown extension; use .ppm, .png or .pfm".into()))?;
        if path.is_dir() {
            return Err(bad("is a directory; name a file".into()));
        }
        let dir = match path.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        if !dir.is_dir() {
            let what = if dir.exists() {
                "is not a directory; name a file inside a directory"
            } else {
                "does not exist; create it first or name one that exists"
            };
            return Err(bad(format!("directory {} {what}", dir.display())));
        }
        let temp = temp_beside(path, dir).map_err(|e| {
            // tempfile wraps the OS error with the temporary name; the directory is what matters.
            let shown = e.to_string();
            let os = shown.split(" at path ").next().unwrap_or_default();
            bad(format!(
                "cannot write in directory {}: {os}; name a writable directory",
                dir.display()
            ))
        })?;
        Ok(Output {
            target: Target::File {
                path: path.to_owned(),
                format,
                temp,
            },
            interrupt,
        })
    }

    /// Writes the image; a file appears at its path complete or not at all. A `.pfm` gets
    /// `record` beside it, if there is one (a sampled render's, or a merge's).
    pub fn write(self, image: &Image, gamma: Gamma, record: Option<&Record>) -> Result<(), Error> {
        let Output { target, interrupt } = self;
        let (path, format, mut temp) = match target {
            Target::Stdout => {
                stop_if_interrupted(interrupt.as_ref(), None)?;
                let stdout = io::stdout().lock();
                return match image.write_ppm(stdout, gamma) {
                    // A reader that stopped early (`| head`) is not a failure of ours.
                    Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
                    r => r.map_err(|e| Error::Failed(format!("writing to stdout: {e}"))),
                };
            }
            Target::File { path, format, temp } => (path, format, temp),
        };
        stop_if_interrupted(interrupt.as_ref(), Some(&path))?;
        let failed = |e: io::Error| Error::Failed(format!("writing {}: {e}", path.display()));
        image.write(&mut temp, format, gamma).map_err(failed)?;
        temp.flush().map_err(failed)?;
        let record = match (format, record) {
            (Format::Pfm, Some(record)) => {
                let dir = temp.path().parent().unwrap_or(Path::new("."));
                let mut t = temp_beside(&record_path(&path), dir).map_err(failed)?;
                t.write_all(record.to_text().as_bytes()).map_err(failed)?;
                t.flush().map_err(failed)?;
                Some(t)
            }
            _ => None,
        };
        // The last moment to stop: past it, both files are complete and only renames remain.
        stop_if_interrupted(interrupt.as_ref(), Some(&path))?;
        if let Some(t) = record {
            t.persist(record_path(&path)).map_err(|e| failed(e.error))?;
        }
        temp.persist(&path).map_err(|e| failed(e.error))?;
        Ok(())
    }
}

/// The error to report instead of writing to `path` (stdout if none), if a signal has arrived.
fn stop_if_interrupted(interrupt: Option<&Interrupt>, path: Option<&Path>) -> Result<(), Error> {
    let Some(signal) = interrupt.and_then(Interrupt::signal) else {
        return Ok(());
    };
    let what = match path {
        None => "no image written".to_owned(),
        Some(path) => format!(
            "{} not written (a file already there is left as it was)",
            path.display()
        ),
    };
    Err(Error::Interrupted { signal, what })
}
