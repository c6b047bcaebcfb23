//! Chapter 6's program: `cargo run --release -p ch06-antialiasing -- -o image.png`.

use ch06_antialiasing::{SAMPLES, SIZE, render_antialiased};
use common::cli::{self, ImageArgs, SamplingArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// Chapter 5's spheres with antialiased edges: many jittered samples per pixel.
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
    let rendered = render_antialiased(&settings);
    output.write(&rendered.image, Gamma::Linear)
}
// ANCHOR_END: main
