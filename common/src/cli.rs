//! Chapter 1: the command line every chapter shares.
//!
//! A user's mistake is one line on stderr naming the flag, the value and what is allowed, and
//! exit status 2, before any work is done. SIGINT or SIGTERM stop a render cleanly (status 130
//! or 143); see `interrupt` and `output`.

use crate::interrupt::{self, signal_name};
pub use crate::output::Output;
use crate::render::{RenderSettings, Sampling};
use crate::shard::Shard;
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{ArgAction, ArgMatches, Parser};
use std::ffi::OsString;
use std::fmt;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::OnceLock;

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
    /// Render shard K of N (e.g. 3/8) to a .pfm with its own random stream; `merge` averages them.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse, allow_negative_numbers = true)]
    pub shard: Option<Shard>,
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
    /// A signal stopped the work, and `what` says what was left undone: exit status 128 + signal.
    Interrupted {
        /// The signal's number.
        signal: i32,
        /// What was not written, in a few words.
        what: String,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) | Error::Failed(m) => write!(f, "error: {m}"),
            Error::Interrupted { signal, what } => {
                write!(f, "interrupted by {}: {what}", signal_name(*signal))
            }
        }
    }
}

impl std::error::Error for Error {}

/// Flags that do not change the picture, or that a merge checks itself: left out of the scene.
const NOT_SCENE: [&str; 7] = [
    "output", "width", "height", "threads", "samples", "seed", "shard",
];

static SCENE: OnceLock<String> = OnceLock::new();

/// What this process renders, as recorded beside its shards: the program, its version and the
/// flags that change the picture (`ch05-normals 0.1.0 --scene world`). Set by [`parse`].
#[must_use]
pub fn scene() -> String {
    SCENE.get().cloned().unwrap_or_else(|| "unnamed".into())
}

/// Parses the command line into `A`; on a mistake prints one line and exits with status 2.
///
/// It also makes SIGINT and SIGTERM stop the render cleanly, and records the [`scene`].
#[must_use]
pub fn parse<A: Parser>() -> A {
    interrupt::install();
    let (args, scene) = parse_or_exit(std::env::args_os());
    let _ = SCENE.set(scene);
    args
}

/// [`parse`] over given arguments (the first is the program's name), without the signals.
#[must_use]
pub fn parse_from<A, I, T>(args: I) -> A
where
    A: Parser,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    parse_or_exit(args).0
}

fn parse_or_exit<A, I, T>(args: I) -> (A, String)
where
    A: Parser,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    match try_parse_from(args) {
        Ok(parsed) => parsed,
        Err(line) => {
            eprintln!("{line}");
            std::process::exit(2);
        }
    }
}

/// Parses arguments into `A` and its [`scene`], or the one error line to print.
/// `--help` and `--version` print and exit 0 here.
pub fn try_parse_from<A, I, T>(args: I) -> Result<(A, String), String>
where
    A: Parser,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let mut cmd = A::command();
    let parsed = cmd.try_get_matches_from_mut(args).and_then(|m| {
        // Read before `from_arg_matches` takes the values out.
        let checked = check_conflicts(&m).map(|()| scene_of(&cmd, &m));
        A::from_arg_matches(&m).map(|a| checked.map(|scene| (a, scene)))
    });
    match parsed {
        Ok(checked) => checked,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version: print, exit 0
        Err(e) => Err(one_line(&e.format(&mut cmd))),
    }
}

/// Clap's first line, with what its later lines add (the allowed values, a likely spelling).
fn one_line(e: &clap::Error) -> String {
    let rendered = e.render().to_string();
    let mut line = rendered
        .lines()
        .next()
        .unwrap_or("error: bad arguments")
        .trim_end()
        .to_owned();
    if let Some(ContextValue::Strings(values)) = e.get(ContextKind::ValidValue)
        && !values.is_empty()
    {
        line += &format!("; allowed: {}", values.join(", "));
    }
    if let Some(ContextValue::String(arg)) = e.get(ContextKind::SuggestedArg) {
        line += &format!("; did you mean '{arg}'?");
    }
    match e.kind() {
        ErrorKind::MissingRequiredArgument => {
            if let Some(ContextValue::Strings(missing)) = e.get(ContextKind::InvalidArg) {
                line += &format!(" {}", missing.join(", "));
            }
        }
        ErrorKind::UnknownArgument if e.get(ContextKind::SuggestedArg).is_none() => {
            line += "; --help lists the flags this program takes";
        }
        ErrorKind::ArgumentConflict => line += "; give each flag once",
        _ => {}
    }
    line
}

/// Flags that are each fine but not together.
fn check_conflicts(m: &ArgMatches) -> Result<(), String> {
    let Ok(Some(shard)) = m.try_get_one::<Shard>("shard") else {
        return Ok(());
    };
    let output = m.try_get_one::<PathBuf>("output").ok().flatten();
    let is_pfm = output
        .and_then(|p| p.extension())
        .is_some_and(|e| e.eq_ignore_ascii_case("pfm"));
    if is_pfm {
        return Ok(());
    }
    let given = output.map_or("stdout".to_owned(), |p| format!("'{}'", p.display()));
    Err(format!(
        "error: --shard {shard} writes the linear colour for `merge`: it needs --output \
         ending in .pfm, not {given}"
    ))
}

/// The program, its version and each flag that changes the picture, with its value.
fn scene_of(cmd: &clap::Command, m: &ArgMatches) -> String {
    let mut scene = cmd.get_name().to_owned();
    if let Some(version) = cmd.get_version() {
        scene += &format!(" {version}");
    }
    for arg in cmd.get_arguments() {
        let id = arg.get_id().as_str();
        let counts = matches!(arg.get_action(), ArgAction::Set | ArgAction::Append)
            || matches!(arg.get_action(), ArgAction::SetTrue | ArgAction::SetFalse);
        if NOT_SCENE.contains(&id) || !counts {
            continue;
        }
        if let Ok(Some(raw)) = m.try_get_raw(id) {
            let values: Vec<String> = raw.map(|v| v.to_string_lossy().into_owned()).collect();
            let name = arg.get_long().unwrap_or(id);
            scene += &format!(" --{name} {}", values.join(","));
        }
    }
    scene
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
                // The shell's convention for a death by signal, so scripts see the same status.
                Error::Interrupted { signal, .. } => u8::try_from(128 + signal).unwrap_or(1),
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
        settings.interrupt = interrupt::installed();
        Ok(settings)
    }

    /// Checks the output path before any work is done, and reserves a temporary file beside it.
    pub fn output(&self) -> Result<Output, Error> {
        Output::reserve(self.output.as_deref(), "--output")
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
        settings.shard = self.shard;
        settings
    }
}
