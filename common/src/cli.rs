//! Chapter 1: the command line every chapter shares, and writing its image safely.
//!
//! A user's mistake is one line on stderr naming the flag, the value and what is allowed, and
//! exit status 2. Files are written to a temporary name beside the target and renamed into place,
//! so a failed render never leaves half an image or clobbers a good one.

use crate::image::{Format, Gamma, Image};
use crate::render::{RenderSettings, Sampling};
use clap::Parser;
use std::fmt;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The largest width or height accepted.
pub const MAX_SIDE: u32 = 65_536;
/// The most pixels accepted in one image: 2²⁶, whose linear buffer is 1.5 GiB.
pub const MAX_PIXELS: u64 = 1 << 26;
/// The most samples per pixel accepted.
pub const MAX_SAMPLES: u32 = 1 << 24;

/// The flags of every chapter: where the image goes, its size, and the threads.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ImageArgs {
    /// Write the image here instead of stdout; .ppm (the book's P3), .png, or .pfm (linear floats).
    #[arg(short, long, value_name = "PATH")]
    pub output: Option<PathBuf>,
    /// Image width in pixels [default: the chapter's].
    #[arg(long, value_parser = parse_side, allow_negative_numbers = true)]
    pub width: Option<u32>,
    /// Image height in pixels [default: the chapter's].
    #[arg(long, value_parser = parse_side, allow_negative_numbers = true)]
    pub height: Option<u32>,
    /// Worker threads; 0 uses every core. The image is the same whatever the count.
    #[arg(long, default_value_t = 0, value_parser = parse_threads, allow_negative_numbers = true)]
    pub threads: usize,
}

/// The flags of chapters that sample: how many samples, and the seed of their noise.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct SamplingArgs {
    /// Samples per pixel [default: the chapter's].
    #[arg(short, long, value_parser = parse_samples, allow_negative_numbers = true)]
    pub samples: Option<u32>,
    /// Seed of the sampling noise; the same seed gives the same image.
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
}

fn parse_bounded(s: &str, lo: u64, hi: u64) -> Result<u64, String> {
    match s.trim().parse::<u64>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(format!("expected a whole number from {lo} to {hi}")),
    }
}

fn parse_side(s: &str) -> Result<u32, String> {
    parse_bounded(s, 1, MAX_SIDE.into()).map(|n| n as u32)
}

fn parse_samples(s: &str) -> Result<u32, String> {
    parse_bounded(s, 1, MAX_SAMPLES.into()).map(|n| n as u32)
}

fn parse_threads(s: &str) -> Result<usize, String> {
    parse_bounded(s, 0, 1024).map(|n| n as usize)
}

/// Parses a seed: any whole number that fits in 64 bits.
pub fn parse_seed(s: &str) -> Result<u64, String> {
    parse_bounded(s, 0, u64::MAX)
}

/// Why a chapter could not do what it was asked.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// The user asked for something not allowed: exit status 2.
    Usage(String),
    /// The work itself failed (a write error, say): exit status 1.
    Failed(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) | Error::Failed(m) => write!(f, "error: {m}"),
        }
    }
}

impl std::error::Error for Error {}

/// Parses the command line into `A`; on a mistake prints one line and exits with status 2.
#[must_use]
pub fn parse<A: Parser>() -> A {
    parse_from(std::env::args_os())
}

/// [`parse`] over given arguments (the first is the program's name).
#[must_use]
pub fn parse_from<A, I, T>(args: I) -> A
where
    A: Parser,
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    match A::try_parse_from(args) {
        Ok(a) => a,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version: print, exit 0
        Err(e) => {
            let rendered = e.render().to_string();
            let line = rendered.lines().next().unwrap_or("error: bad arguments");
            eprintln!("{line}");
            std::process::exit(2);
        }
    }
}

/// Turns a chapter's result into its exit status, printing the error line if there is one.
pub fn exit(result: Result<(), Error>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(match e {
                Error::Usage(_) => 2,
                Error::Failed(_) => 1,
            })
        }
    }
}

impl ImageArgs {
    /// The render settings at the given size, or the chapter's own when no flag says otherwise.
    pub fn settings(&self, width: u32, height: u32) -> Result<RenderSettings, Error> {
        let (w, h) = (self.width.unwrap_or(width), self.height.unwrap_or(height));
        let pixels = u64::from(w) * u64::from(h);
        if pixels > MAX_PIXELS {
            return Err(Error::Usage(format!(
                "--width {w} --height {h}: {pixels} pixels would not fit in memory; \
                 at most {MAX_PIXELS} are allowed"
            )));
        }
        let mut settings = RenderSettings::new(w, h).threads(self.threads);
        settings.report = true;
        Ok(settings)
    }

    /// Checks the output path before any work is done, and reserves a temporary file beside it.
    pub fn output(&self) -> Result<Output, Error> {
        let Some(path) = &self.output else {
            return Ok(Output::Stdout);
        };
        let bad = |why: String| Error::Usage(format!("--output {}: {why}", path.display()));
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
                "is not a directory"
            } else {
                "does not exist"
            };
            return Err(bad(format!("directory {} {what}", dir.display())));
        }
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        let prefix = format!(".{name}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".tmp");
        // tempfile makes private files (0600); a rendered image is an ordinary file.
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644));
        let temp = builder
            .tempfile_in(dir)
            .map_err(|e| bad(format!("cannot write in {}: {e}", dir.display())))?;
        Ok(Output::File {
            path: path.clone(),
            format,
            temp,
        })
    }
}

impl SamplingArgs {
    /// Jittered sampling with the flag's sample count, or the chapter's own.
    #[must_use]
    pub fn sampling(&self, samples: u32) -> Sampling {
        Sampling::Jittered {
            samples: self.samples.unwrap_or(samples),
        }
    }

    /// `settings` with this sampling and seed.
    #[must_use]
    pub fn apply(&self, mut settings: RenderSettings, samples: u32) -> RenderSettings {
        settings.sampling = self.sampling(samples);
        settings.seed = self.seed;
        settings
    }
}

/// Where a finished image goes.
#[derive(Debug)]
pub enum Output {
    /// The book's P3 text on stdout.
    Stdout,
    /// A file, written first to `temp` beside it and renamed into place.
    File {
        /// The final path.
        path: PathBuf,
        /// The format its extension names.
        format: Format,
        /// The temporary file, deleted if it is dropped before the rename.
        temp: tempfile::NamedTempFile,
    },
}

impl Output {
    /// Writes the image; a file appears at its path complete or not at all.
    pub fn write(self, image: &Image, gamma: Gamma) -> Result<(), Error> {
        match self {
            Output::Stdout => {
                let stdout = io::stdout().lock();
                match image.write_ppm(stdout, gamma) {
                    // A reader that stopped early (`| head`) is not a failure of ours.
                    Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(()),
                    r => r.map_err(|e| Error::Failed(format!("writing to stdout: {e}"))),
                }
            }
            Output::File {
                path,
                format,
                mut temp,
            } => {
                let failed =
                    |e: io::Error| Error::Failed(format!("writing {}: {e}", path.display()));
                image.write(&mut temp, format, gamma).map_err(failed)?;
                temp.flush().map_err(failed)?;
                temp.persist(&path).map_err(|e| failed(e.error))?;
                Ok(())
            }
        }
    }
}
