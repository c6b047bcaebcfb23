//! Chapter 10's program: `cargo run --release -p ch10-camera -- -o image.png`.

use ch10_camera::{SAMPLES, SIZE, Scene, render_camera};
use common::cli::{self, ImageArgs, SamplingArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// Chapter 9's spheres through a camera that can be placed, aimed and zoomed.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    /// Which of the chapter's images to draw.
    #[arg(long, value_enum, default_value_t = Scene::Zoom)]
    scene: Scene,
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
    let rendered = render_camera(args.scene, &settings);
    output.write(&rendered.image, Gamma::Two)
}
// ANCHOR_END: main
