//! Chapter 8's program: `cargo run --release -p ch08-metal -- -o image.png`.

use ch08_metal::{SAMPLES, SIZE, render_metal};
use common::bug_flag::BugArgs;
use common::cli::{self, ImageArgs, SamplingArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold metal sphere and a sharper silver one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    #[command(flatten)]
    bug: BugArgs<8>,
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
    let rendered = render_metal(&settings, args.bug.exhibit);
    output.write(&rendered.image, args.bug.gamma())
}
// ANCHOR_END: main
