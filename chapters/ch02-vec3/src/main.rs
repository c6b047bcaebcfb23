//! Chapter 2's program: `cargo run -p ch02-vec3 > image.ppm`.

use ch02_vec3::{SIZE, render_gradient};
use common::cli::{self, ImageArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// The gradient of chapter 1, computed with Vec3.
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
