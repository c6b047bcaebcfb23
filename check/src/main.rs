//! `check`: does my picture match the book's, and if not, which mistake is it?
//!
//! `cargo run --release -p check -- my-image.ppm [--chapter N [--scene NAME]] [--edition v3|v4
//! [--chapter N | --image N]] [--samples N] [--diff diff.png]`. The first line of stdout is the verdict; exit status 0 for a match, 1
//! for a difference, 2 for bad input (one line on stderr).

use check::{Asked, Request, decode, report};
use clap::Parser;
use common::editions::Edition;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Judges your render of a chapter of Ray Tracing in One Weekend against the book's picture.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Your image: PPM (P3 or P6, any maxval), PNG (8 or 16 bits) or JPEG; `-` reads stdin.
    #[arg(required_unless_present = "list")]
    file: Option<PathBuf>,
    /// The chapter you rendered, 1 to 12 [default: the one the image is closest to]; with
    /// --edition, that edition's own chapter number.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=99))]
    chapter: Option<u32>,
    /// The chapter's scene, where it has several (5: single, world; 10: fov, look-at, zoom).
    #[arg(
        long,
        requires = "chapter",
        conflicts_with = "edition",
        value_name = "NAME"
    )]
    scene: Option<String>,
    /// The edition you follow, v3 or v4 [default: found from the image, 2016 included].
    #[arg(long, value_enum)]
    edition: Option<Edition>,
    /// With --edition: the number of the image in that edition's text.
    #[arg(
        long,
        requires = "edition",
        conflicts_with = "chapter",
        value_name = "N"
    )]
    image: Option<u32>,
    /// The samples per pixel you used [default: the book's, and an estimate from the noise].
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    samples: Option<u32>,
    /// Also write a picture of yours, the expected one and where they differ, as PNG.
    #[arg(long, value_name = "PNG")]
    diff: Option<PathBuf>,
    /// Print the chapters, scenes and mistakes the check knows.
    #[arg(long)]
    list: bool,
}

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(a) => a,
        Err(e) if !e.use_stderr() => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => return fail(e.render().to_string().lines().next().unwrap_or("error")),
    };
    if args.list {
        print!("{}", report::list());
        return ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok(matches) => ExitCode::from(if matches { 0 } else { 1 }),
        Err(e) => fail(&e),
    }
}

fn fail(message: &str) -> ExitCode {
    let message = message.strip_prefix("error: ").unwrap_or(message);
    eprintln!("check: {message}");
    ExitCode::from(2)
}

fn run(args: &Args) -> Result<bool, String> {
    let file = args.file.as_ref().ok_or("no image given")?;
    let (scene, among) = Asked {
        edition: args.edition,
        chapter: args.chapter,
        scene: args.scene.as_deref(),
        image: args.image,
    }
    .scenes()?;
    let png = |d: &PathBuf| {
        d.extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    };
    if let Some(d) = args.diff.as_ref().filter(|d| !png(d)) {
        return Err(format!(
            "--diff {}: the diff is written as PNG; name it .png",
            d.display()
        ));
    }
    let bytes = decode::read_input(file)?;
    let name = file.display().to_string();
    let picture = decode::decode(&bytes).map_err(|e| format!("{name}: {e}"))?;
    let request = Request {
        scene,
        among,
        samples: args.samples,
        progress: true,
    };
    let outcome = check::check(&picture, &request);
    if let Some(d) = &args.diff {
        check::diff::write(d, &picture, &outcome.expected)?;
    }
    let mut text = report::verdict(&name, &outcome);
    for line in report::explanations(&outcome) {
        text.push('\n');
        text.push_str(&line);
    }
    text.push('\n');
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        // Piped into `head -1`: the reader took what they wanted; the status still tells.
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(format!("cannot write the verdict: {e}"))
        }
        _ => Ok(outcome.right()),
    }
}
