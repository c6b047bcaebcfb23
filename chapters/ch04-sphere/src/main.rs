//! Chapter 4's program: `cargo run -p ch04-sphere > image.ppm`.

use ch04_sphere::{SIZE, render_sphere};
use common::cli::{self, ImageArgs};
use common::image::Gamma;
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
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args.image.settings(SIZE.0, SIZE.1)?;
    let output = args.image.output()?;
    let rendered = render_sphere(&settings);
    output.write(&rendered.image, Gamma::Linear)
}
// ANCHOR_END: main
