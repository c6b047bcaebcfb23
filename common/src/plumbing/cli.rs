//! Beyond the book: the command line every chapter shares.
//!
//! A user's mistake is one line on stderr in one pattern, `error: --flag VALUE: what is allowed`,
//! and exit status 2, before any work is done. SIGINT or SIGTERM stop a render cleanly (status 130
//! or 143); see `interrupt` and `output`.

use crate::book::image::Gamma;
use crate::book::sampling::Sampling;
use crate::plumbing::error::Error;
use crate::plumbing::format::Format;
use crate::plumbing::interrupt;
use crate::plumbing::output::Output;
use crate::plumbing::render::{RenderSettings, Rendered, stats_line};
use crate::shards::shard::{Record, Shard};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Arg, ArgAction, ArgMatches, Command, Parser, value_parser};
use clap_complete::Shell;
use std::ffi::OsString;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::OnceLock;

/// The largest width or height accepted.
pub const MAX_SIDE: u32 = 65_536;
/// The most pixels accepted in one image: 2²⁶, whose linear buffer is 1.5 GiB.
pub const MAX_PIXELS: u64 = 1 << 26;
/// The most samples per pixel accepted.
pub const MAX_SAMPLES: u32 = 1 << 24;

/// The flags of every chapter: where the image goes, its size, the threads and the reports; `W`
/// × `H` is the chapter's size, which `--help` shows.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ImageArgs<const W: u32, const H: u32> {
    /// Write the image here: .ppm (the book's P3), .png, .pfm (linear floats), or - for stdout.
    #[arg(short, long, value_name = "PATH")]
    pub output: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(long, value_name = "PIXELS", value_parser = parse_side, allow_negative_numbers = true,
          help = format!("Image width in pixels [default: {W}; with --height alone, the width \
                          that keeps the {W}x{H} shape]"))]
    pub width: Option<u32>,
    /// Image height in pixels.
    #[arg(long, value_name = "PIXELS", value_parser = parse_side, allow_negative_numbers = true,
          help = format!("Image height in pixels [default: {H}; with --width alone, the height \
                          that keeps the {W}x{H} shape]"))]
    pub height: Option<u32>,
    /// Worker threads; 0 uses every core. The image is the same whatever the count.
    #[arg(long, default_value_t = 0, value_parser = parse_threads, allow_negative_numbers = true)]
    pub threads: usize,
    /// Print nothing but errors: no progress bar, no statistics line.
    #[arg(short, long)]
    pub quiet: bool,
}

/// The flags of chapters that sample: how many samples, and the seed of their noise; `S` is the
/// chapter's samples per pixel, which `--help` shows.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct NoiseArgs<const S: u32> {
    /// Samples per pixel.
    #[arg(short, long, value_parser = parse_samples, allow_negative_numbers = true,
          help = format!("Samples per pixel [default: {S}]"))]
    pub samples: Option<u32>,
    /// Seed of the sampling noise; the same seed gives the same image.
    #[arg(long, default_value_t = 0, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// Render shard K of N (e.g. 3/8) to a .pfm with its own random stream; `merge` averages them.
    #[arg(long, value_name = "K/N", value_parser = Shard::parse, allow_negative_numbers = true)]
    pub shard: Option<Shard>,
    /// Where a pixel's samples, its lens points and its first diffuse bounces fall: the book's
    /// independent random points, or (beyond the book) jittered strata, or Owen-scrambled Sobol
    /// points [default: random].
    // Not a clap default: a flag left out is not recorded in a shard's command.
    #[arg(long, value_enum)]
    pub sampler: Option<SamplerArg>,
}

/// The `--sampler` choices.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SamplerArg {
    /// Independent uniform points, as the book draws them.
    #[default]
    Random,
    /// One jittered point in each cell of a grid over the pixel, the lens and the first bounce.
    Stratified,
    /// Owen-scrambled Sobol points, each pixel scrambling its own.
    Sobol,
}

impl SamplerArg {
    /// The sampling for `samples` a pixel.
    #[must_use]
    pub fn sampling(self, samples: u32) -> Sampling {
        match self {
            SamplerArg::Random => Sampling::Jittered { samples },
            SamplerArg::Stratified => Sampling::Stratified { samples },
            SamplerArg::Sobol => Sampling::Sobol { samples },
        }
    }

    /// Its name on the command line (`sobol`).
    #[must_use]
    pub fn name(self) -> String {
        clap::ValueEnum::to_possible_value(&self)
            .map_or_else(String::new, |v| v.get_name().to_owned())
    }
}

/// A parser of whole numbers from `lo` to `hi`, refusing anything else in the words every range
/// flag uses (`expected a whole number from 1 to 1000`).
pub fn whole_number<T: TryFrom<u64>>(
    lo: u64,
    hi: u64,
) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync + 'static {
    move |s| {
        parse_bounded(s, lo, hi)
            .and_then(|n| T::try_from(n).map_err(|_| format!("{n} does not fit")))
    }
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
const NOT_PICTURE: [&str; 10] = [
    "output",
    "width",
    "height",
    "threads",
    "quiet",
    "samples",
    "seed",
    "shard",
    "completions",
    "man",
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
            eprintln!("{}", paint(&line));
            std::process::exit(2);
        }
    }
}

/// `A`'s command with the flags every program has besides its own: `--completions` and `--man`.
fn with_extras<A: Parser>() -> Command {
    A::command()
        .arg(
            Arg::new("completions")
                .long("completions")
                .value_name("SHELL")
                .value_parser(value_parser!(Shell))
                .exclusive(true)
                .help("Print this program's completions for SHELL and exit"),
        )
        .arg(
            Arg::new("man")
                .long("man")
                .action(ArgAction::SetTrue)
                .exclusive(true)
                .help("Print this program's man page (roff) and exit"),
        )
}

/// Parses arguments into `A` and its [`command`], or the one error line to print.
/// `--help`, `--version`, `--completions` and `--man` print and exit 0 here.
pub fn try_parse_from<A, I, T>(args: I) -> Result<(A, String), String>
where
    A: Parser,
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let mut cmd = with_extras::<A>();
    let parsed = cmd.try_get_matches_from_mut(args).and_then(|m| {
        print_extras(&cmd, &m);
        // Read before `from_arg_matches` takes the values out.
        let checked = check_conflicts(&m).map(|()| command_of(&cmd, &m));
        A::from_arg_matches(&m).map(|a| checked.map(|command| (a, command)))
    });
    match parsed {
        Ok(checked) => checked,
        Err(e) if !e.use_stderr() => e.exit(), // --help and --version: print, exit 0
        Err(e) => {
            let e = e.format(&mut cmd);
            Err(one_line(&cmd, &e))
        }
    }
}

/// Prints the completions or the man page and exits 0, if either was asked for.
fn print_extras(cmd: &Command, m: &ArgMatches) {
    let mut out = std::io::stdout().lock();
    let name = cmd.get_name().to_owned();
    let written = if let Ok(Some(shell)) = m.try_get_one::<Shell>("completions") {
        clap_complete::generate(*shell, &mut cmd.clone(), name, &mut out);
        Ok(())
    } else if m.try_get_one::<bool>("man").ok().flatten() == Some(&true) {
        clap_mangen::Man::new(cmd.clone()).render(&mut out)
    } else {
        return;
    };
    let status = match written.and_then(|()| out.flush()) {
        Ok(()) => 0,
        // A reader that stopped early (`| head`) is not a failure of ours.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            eprintln!("{}", paint(&format!("error: writing to stdout: {e}")));
            1
        }
    };
    std::process::exit(status);
}

/// `line` with its leading `error:` in bold red when stderr is a terminal and `NO_COLOR` is not
/// set, as clap's own messages are; plain otherwise.
#[must_use]
pub fn paint(line: &str) -> String {
    let no_color = std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty());
    match line.strip_prefix("error:") {
        Some(rest) if !no_color && std::io::stderr().is_terminal() => {
            format!("\x1b[1;31merror:\x1b[0m{rest}")
        }
        _ => line.to_owned(),
    }
}

/// The flags only chapters that sample take.
const SAMPLING: [&str; 5] = ["--samples", "-s", "--seed", "--shard", "--sampler"];

/// A clap error as one line in the pattern of every refusal, `error: --flag VALUE: what is
/// allowed`, with a hint where the mistake is a common one.
fn one_line(cmd: &Command, e: &clap::Error) -> String {
    let string = |kind| match e.get(kind) {
        Some(ContextValue::String(s)) => Some(s.clone()),
        _ => None,
    };
    // Clap names a flag as `--width <PIXELS>`: the flag is the first word.
    let flag = string(ContextKind::InvalidArg)
        .map(|a| a.split(' ').next().unwrap_or_default().to_owned())
        .unwrap_or_default();
    let value = string(ContextKind::InvalidValue).unwrap_or_default();
    let shown = if value.is_empty() || value.contains(char::is_whitespace) {
        format!("'{value}'")
    } else {
        value.clone()
    };
    let arg = cmd
        .get_arguments()
        .find(|a| a.get_long().is_some_and(|l| flag == format!("--{l}")));
    let line = match e.kind() {
        ErrorKind::ValueValidation => {
            let why = std::error::Error::source(e).map_or_else(String::new, ToString::to_string);
            format!("{flag} {shown}: {why}")
        }
        ErrorKind::InvalidValue if value.is_empty() => {
            format!(
                "{flag}: needs a value{}",
                arg.map_or_else(String::new, allowed)
            )
        }
        ErrorKind::InvalidValue => {
            let mut line = format!("{flag} {shown}: ");
            match e.get(ContextKind::ValidValue) {
                Some(ContextValue::Strings(values)) => {
                    line += &format!("expected one of {}", values.join(", "));
                }
                _ => line += "not allowed",
            }
            if let Some(ContextValue::String(v)) = e.get(ContextKind::SuggestedValue) {
                line += &format!("; did you mean {v}?");
            }
            line
        }
        ErrorKind::UnknownArgument if SAMPLING.contains(&flag.as_str()) => format!(
            "{flag}: this chapter does not sample (it takes one at each pixel's corner); \
             --samples, --seed, --shard and --sampler are for chapters 6 to 12"
        ),
        ErrorKind::UnknownArgument if !flag.starts_with('-') => {
            let is_image = Path::new(&flag)
                .extension()
                .and_then(|x| x.to_str())
                .and_then(Format::from_extension)
                .is_some();
            if is_image {
                format!("{flag}: unexpected argument; to write the image there, use -o {flag}")
            } else {
                format!("{flag}: unexpected argument; --help lists the flags this program takes")
            }
        }
        ErrorKind::UnknownArgument => match string(ContextKind::SuggestedArg) {
            Some(s) => format!("{flag}: no such flag; did you mean {s}?"),
            None => format!("{flag}: no such flag; --help lists the flags this program takes"),
        },
        ErrorKind::ArgumentConflict => {
            let prior = string(ContextKind::PriorArg)
                .map(|a| a.split(' ').next().unwrap_or_default().to_owned())
                .unwrap_or_default();
            if prior == flag || prior.is_empty() {
                format!("{flag}: given more than once; give each flag once")
            } else {
                format!("{flag}: cannot be used with {prior}; give one of them")
            }
        }
        ErrorKind::MissingRequiredArgument => match e.get(ContextKind::InvalidArg) {
            Some(ContextValue::Strings(missing)) => {
                let names: Vec<&str> = missing
                    .iter()
                    .map(|m| m.trim_matches(['<', '>', '.']))
                    .collect();
                format!("{}: required, and none was given", names.join(", "))
            }
            _ => "a required argument was not given".to_owned(),
        },
        _ => {
            let rendered = e.render().to_string();
            let first = rendered
                .lines()
                .next()
                .unwrap_or("bad arguments")
                .trim_end();
            first.strip_prefix("error: ").unwrap_or(first).to_owned()
        }
    };
    format!("error: {line}")
}

/// What `arg` takes, after a `; `: its possible values, or what its parser says of no value.
fn allowed(arg: &Arg) -> String {
    let values: Vec<String> = arg
        .get_possible_values()
        .iter()
        .map(|v| v.get_name().to_owned())
        .collect();
    if !values.is_empty() {
        return format!("; expected one of {}", values.join(", "));
    }
    // Every parser of ours refuses an empty value by saying what it expects.
    let Some(long) = arg.get_long() else {
        return String::new();
    };
    let probe = Command::new("probe").no_binary_name(true).arg(arg.clone());
    match probe.try_get_matches_from([format!("--{long}=")]) {
        Err(e) => match std::error::Error::source(&e) {
            Some(why) => format!("; {why}"),
            None => String::new(),
        },
        Ok(_) => String::new(),
    }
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
    let given = match output {
        Some(p) if p != Path::new("-") => format!("'{}'", p.display()),
        _ => "stdout".to_owned(),
    };
    Err(format!(
        "error: --shard {shard}: needs --output ending in .pfm (a shard keeps the linear colour \
         for `merge`), not {given}"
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
            eprintln!("{}", paint(&e.to_string()));
            ExitCode::from(match e {
                Error::Usage(_) => 2,
                Error::Failed(_) => 1,
                // The shell's convention for a death by signal, so scripts see the same status.
                Error::Interrupted { signal, .. } => u8::try_from(128 + signal).unwrap_or(1),
            })
        }
    }
}

/// The flags of chapters that sample: the image's, and the noise's; the chapter's size is `W`
/// × `H` and its samples per pixel `S`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct RenderArgs<const W: u32, const H: u32, const S: u32> {
    /// Where the image goes, its size, the threads and the reports.
    #[command(flatten)]
    pub image: ImageArgs<W, H>,
    /// The samples, the seed and the shard.
    #[command(flatten)]
    pub noise: NoiseArgs<S>,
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
    /// Writes the rendered image with `gamma`, then (unless `--quiet`) the line saying where it
    /// went and what the render measured. A `.pfm` of a sampled render gets its [`Record`]
    /// beside it, naming this program and the flags that changed its picture.
    pub fn write(self, rendered: &Rendered, gamma: Gamma) -> Result<(), Error> {
        let record = self.settings.provenance().map(|provenance| Record {
            command: command(),
            gamma,
            provenance,
        });
        let wrote = format!(
            "wrote {}: {}",
            self.output.name(),
            stats_line(&self.settings, &rendered.stats)
        );
        self.output.write(&rendered.image, gamma, record.as_ref())?;
        if self.settings.report {
            eprintln!("{wrote}");
        }
        Ok(())
    }
}

impl<const W: u32, const H: u32> ImageArgs<W, H> {
    /// The job these flags ask for, at the chapter's size unless a flag says otherwise: one
    /// sample at each pixel corner, as chapters 1 to 5 take.
    pub fn open(&self) -> Result<Job, Error> {
        self.open_sized(self.size())
    }

    /// The job these flags ask for at `size`, which another default than the chapter's gave
    /// (a later edition's picture: `--edition`).
    pub fn open_sized(&self, size: (u32, u32)) -> Result<Job, Error> {
        let settings = self.settings(size)?;
        let output = Output::reserve(self.output.as_deref(), "--output")?;
        Ok(Job { settings, output })
    }

    /// The size asked for: both sides as given, or the one given and the other keeping the
    /// chapter's shape (`--width 300` on a 1200x800 chapter is 300x200), or the chapter's.
    #[must_use]
    pub fn size(&self) -> (u32, u32) {
        self.size_from((W, H))
    }

    /// The size asked for as [`ImageArgs::size`] gives it, with `(w, h)` the default and the
    /// shape a single side keeps (a later edition's picture: `--edition`).
    #[must_use]
    pub fn size_from(&self, (dw, dh): (u32, u32)) -> (u32, u32) {
        // Rounded to the nearest pixel, and never below one.
        let keep = |given: u32, from: u32, to: u32| {
            let scaled = (u64::from(given) * u64::from(to) + u64::from(from) / 2) / u64::from(from);
            u32::try_from(scaled.max(1)).unwrap_or(u32::MAX)
        };
        match (self.width, self.height) {
            (Some(w), Some(h)) => (w, h),
            (Some(w), None) => (w, keep(w, dw, dh)),
            (None, Some(h)) => (keep(h, dh, dw), h),
            (None, None) => (dw, dh),
        }
    }

    /// The render settings at the size asked for.
    fn settings(&self, (w, h): (u32, u32)) -> Result<RenderSettings, Error> {
        let pixels = u64::from(w) * u64::from(h);
        if pixels > MAX_PIXELS || w > MAX_SIDE || h > MAX_SIDE {
            let given = match (self.width, self.height) {
                (Some(_), Some(_)) => format!("--width {w} --height {h}"),
                (Some(_), None) => format!("--width {w} (so --height {h})"),
                _ => format!("--height {h} (so --width {w})"),
            };
            return Err(Error::Usage(format!(
                "{given}: {pixels} pixels would not fit in memory; at most {MAX_PIXELS} are \
                 allowed, and {MAX_SIDE} a side"
            )));
        }
        let mut settings = RenderSettings::new(w, h).threads(self.threads);
        settings.report = !self.quiet;
        settings.interrupt = interrupt::installed();
        Ok(settings)
    }
}

impl<const W: u32, const H: u32, const S: u32> RenderArgs<W, H, S> {
    /// The job these flags ask for, at the chapter's size and samples per pixel unless a flag
    /// says otherwise: `--sampler`'s samples (the book's jittered ones unless told) from
    /// `--seed`'s stream (or the shard's).
    pub fn open(&self) -> Result<Job, Error> {
        let mut job = self.image.open()?;
        let noise = &self.noise;
        let sampler = noise.sampler.unwrap_or_default();
        job.settings.sampling = sampler.sampling(noise.samples.unwrap_or(S));
        job.settings.seed = noise.seed;
        job.settings.shard = noise.shard;
        Ok(job)
    }
}
