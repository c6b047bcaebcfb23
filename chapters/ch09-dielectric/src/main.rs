//! Chapter 9's program: `cargo run --release -p ch09-dielectric -- -o image.png`.

use ch09_dielectric::{SAMPLES, SIZE, render_dielectric};
use common::bug_flag::BugArgs;
use common::cli::{self, ImageArgs, SamplingArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold one and a hollow glass one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    #[command(flatten)]
    bug: BugArgs<9>,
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
    let rendered = render_dielectric(&settings, args.bug.exhibit);
    output.write(&rendered.image, args.bug.gamma())
}
// ANCHOR_END: main
