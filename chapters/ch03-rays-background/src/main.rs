//! Chapter 3's program: `cargo run -p ch03-rays-background > image.ppm`.

use ch03_rays_background::{SIZE, render_sky};
use common::book::image::Gamma;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// The sky: a blend from white to blue, seen through the book's fixed camera.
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
        let rendered = render_sky(&job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
