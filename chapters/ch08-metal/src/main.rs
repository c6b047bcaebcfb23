//! Chapter 8's program: `cargo run --release -p ch08-metal -- -o image.png`.

use ch08_metal::{SAMPLES, SIZE, render_metal};
use common::cli::{self, ImageArgs, SamplingArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold metal sphere and a sharper silver one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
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
    let rendered = render_metal(&settings);
    output.write(&rendered.image, Gamma::Two)
}
// ANCHOR_END: main
