//! Chapter 4's program: `cargo run -p ch04-sphere > image.ppm`.

use ch04_sphere::{SIZE, render_sphere};
use common::book::image::Gamma;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// A red sphere against the sky.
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
        let rendered = render_sphere(&job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
