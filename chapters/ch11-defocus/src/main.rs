//! Chapter 11's program: `cargo run --release -p ch11-defocus -- -o image.png`.

use ch11_defocus::{SAMPLES, SIZE, render_defocus};
use common::bug_flag::BugArgs;
use common::cli::{self, ImageArgs, SamplingArgs};
use std::process::ExitCode;

/// Chapter 9's spheres through a wide lens focused on the centre one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    #[command(flatten)]
    bug: BugArgs<11>,
}

// ANCHOR: main
fn main() -> ExitCode {
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args
        .sampling
        .apply(args.image.settings(SIZE.0, SIZE.1)?, SAMPLES);
    let output = args.image.output()?;
    let rendered = render_defocus(&settings, args.bug.exhibit);
    output.write(&rendered.image, args.bug.gamma())
}
// ANCHOR_END: main
