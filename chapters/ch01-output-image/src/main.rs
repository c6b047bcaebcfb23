//! Chapter 1's program: `cargo run -p ch01-output-image > image.ppm`.

use ch01_output_image::{SIZE, render_gradient};
use common::book::image::Gamma;
use common::plumbing::cli::{self, ImageArgs};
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
    cli::main(|args: &Args| {
        let job = args.image.open(SIZE)?;
        let rendered = render_gradient(&job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
