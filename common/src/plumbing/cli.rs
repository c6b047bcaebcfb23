//! Beyond the book: the command line every chapter shares.
//!
//! A user's mistake is one line on stderr naming the flag, the value and what is allowed, and
//! exit status 2, before any work is done. SIGINT or SIGTERM stop a render cleanly (status 130
//! or 143); see `interrupt` and `output`.

use crate::book::image::{Gamma, Image};
use crate::book::sampling::Sampling;
use crate::plumbing::error::Error;
use crate::plumbing::interrupt;
use crate::plumbing::output::Output;
use crate::plumbing::render::RenderSettings;
use crate::shards::shard::{Record, Shard};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{ArgAction, ArgMatches, Parser};
use std::ffi::OsString;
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
pub struct NoiseArgs {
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

/// Flags that do not change the picture, or that a merge checks itself: left out of the command.
const NOT_PICTURE: [&str; 7] = [
    "output", "width", "height", "threads", "samples", "seed", "shard",
];

static COMMAND: OnceLock<String> = OnceLock::new();

/// What this process renders, as recorded beside its shards: the program, its version and the
/// flags that change the picture (`ch05-normals 0.1.0 --scene world`). Set by [`parse`].
#[must_use]
pub fn command() -> String {
    COMMAND.get().cloned().unwrap_or_else(|| "unnamed".into())
}

/// Parses the command line into `A`; on a mistake prints one line and exits with status 2.
///
/// It also makes SIGINT and SIGTERM stop the render cleanly, and records the [`command`].
#[must_use]
pub fn parse<A: Parser>() -> A {
    interrupt::install();
    let (args, command) = parse_or_exit(std::env::args_os());
    let _ = COMMAND.set(command);
    args
}

/// A program's `main`: parses the command line into `A` (see [`parse`]), runs `run` on it and
/// turns the result into the exit status (see [`exit`]).
pub fn main<A: Parser>(run: impl FnOnce(&A) -> Result<(), Error>) -> ExitCode {
    let args: A = parse();
    exit(run(&args))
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

/// Parses arguments into `A` and its [`command`], or the one error line to print.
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
        let checked = check_conflicts(&m).map(|()| command_of(&cmd, &m));
        A::from_arg_matches(&m).map(|a| checked.map(|command| (a, command)))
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
fn command_of(cmd: &clap::Command, m: &ArgMatches) -> String {
    let mut command = cmd.get_name().to_owned();
    if let Some(version) = cmd.get_version() {
        command += &format!(" {version}");
    }
    for arg in cmd.get_arguments() {
        let id = arg.get_id().as_str();
        let counts = matches!(arg.get_action(), ArgAction::Set | ArgAction::Append)
            || matches!(arg.get_action(), ArgAction::SetTrue | ArgAction::SetFalse);
        if NOT_PICTURE.contains(&id) || !counts {
            continue;
        }
        if let Ok(Some(raw)) = m.try_get_raw(id) {
            let values: Vec<String> = raw.map(|v| v.to_string_lossy().into_owned()).collect();
            let name = arg.get_long().unwrap_or(id);
            command += &format!(" --{name} {}", values.join(","));
        }
    }
    command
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

/// The flags of chapters that sample: the image's, and the noise's.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RenderArgs {
    /// Where the image goes, its size, and the threads.
    #[command(flatten)]
    pub image: ImageArgs,
    /// The samples, the seed and the shard.
    #[command(flatten)]
    pub noise: NoiseArgs,
}

/// A render the flags asked for: its settings, and where its image goes (checked and reserved
/// before any work is done).
#[derive(Debug)]
pub struct Job {
    /// What to render.
    pub settings: RenderSettings,
    output: Output,
}

impl Job {
    /// Writes the image with `gamma`; a `.pfm` of a sampled render gets its [`Record`] beside it,
    /// naming this program and the flags that changed its picture.
    pub fn write(self, image: &Image, gamma: Gamma) -> Result<(), Error> {
        let record = self.settings.provenance().map(|provenance| Record {
            command: command(),
            gamma,
            provenance,
        });
        self.output.write(image, gamma, record.as_ref())
    }
}

impl ImageArgs {
    /// The job these flags ask for, with the chapter's `size` (width, height) unless a flag says
    /// otherwise: one sample at each pixel corner, as chapters 1 to 5 take.
    pub fn open(&self, size: (u32, u32)) -> Result<Job, Error> {
        let settings = self.settings(size.0, size.1)?;
        let output = Output::reserve(self.output.as_deref(), "--output")?;
        Ok(Job { settings, output })
    }

    /// The render settings at the given size, or the chapter's own when no flag says otherwise.
    fn settings(&self, width: u32, height: u32) -> Result<RenderSettings, Error> {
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
}

impl RenderArgs {
    /// The job these flags ask for, with the chapter's `size` and `samples` per pixel unless a
    /// flag says otherwise: jittered samples from `--seed`'s stream (or the shard's).
    pub fn open(&self, size: (u32, u32), samples: u32) -> Result<Job, Error> {
        let mut job = self.image.open(size)?;
        let noise = &self.noise;
        job.settings.sampling = Sampling::Jittered {
            samples: noise.samples.unwrap_or(samples),
        };
        job.settings.seed = noise.seed;
        job.settings.shard = noise.shard;
        Ok(job)
    }
}
