//! Chapter 1's program: `cargo run -p ch01-output-image > image.ppm`.

use ch01_output_image::{SIZE, render_gradient};
use common::cli::{self, ImageArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// A red-green gradient, written as a PPM image (or PNG, or PFM).
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
}

// ANCHOR: main
fn main() -> ExitCode {
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args.image.settings(SIZE.0, SIZE.1)?;
    let output = args.image.output()?;
    let rendered = render_gradient(&settings);
    output.write(&rendered.image, Gamma::Linear)
}
// ANCHOR_END: main
