//! Chapter 5's program: `cargo run -p ch05-normals > image.ppm`.

use ch05_normals::{SIZE, Scene, render_normals};
use common::cli::{self, ImageArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// Spheres shaded by their surface normals.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    /// Which of the chapter's images to draw.
    #[arg(long, value_enum, default_value_t = Scene::World)]
    scene: Scene,
}

// ANCHOR: main
fn main() -> ExitCode {
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args.image.settings(SIZE.0, SIZE.1)?;
    let output = args.image.output()?;
    let rendered = render_normals(args.scene, &settings);
    output.write(&rendered.image, Gamma::Linear)
}
// ANCHOR_END: main
