//! Chapter 5's program: `cargo run -p ch05-normals > image.ppm`.

use ch05_normals::{SIZE, Scene, render_normals};
use common::book::image::Gamma;
use common::plumbing::cli::{self, ImageArgs};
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
    cli::main(|args: &Args| {
        let job = args.image.open(SIZE)?;
        let rendered = render_normals(args.scene, &job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
