//! Chapter 2's program: `cargo run -p ch02-vec3 > image.ppm`.

use ch02_vec3::{SIZE, render_gradient};
use common::book::image::Gamma;
use common::plumbing::cli::{self, ImageArgs};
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
    cli::main(|args: &Args| {
        let job = args.image.open(SIZE)?;
        let rendered = render_gradient(&job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
