//! Chapter 3's program: `cargo run -p ch03-rays-background > image.ppm`.

use ch03_rays_background::{SIZE, render_sky};
use common::cli::{self, ImageArgs};
use common::image::Gamma;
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
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args.image.settings(SIZE.0, SIZE.1)?;
    let output = args.image.output()?;
    let rendered = render_sky(&settings);
    output.write(&rendered.image, Gamma::Linear)
}
// ANCHOR_END: main
