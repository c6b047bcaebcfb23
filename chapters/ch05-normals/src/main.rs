//! Chapter 5's program: `cargo run -p ch05-normals > image.ppm`.

use ch05_normals::{SIZE, Scene, render_normals};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// Spheres shaded by their surface normals.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs<{ SIZE.0 }, { SIZE.1 }>,
    #[command(flatten)]
    edition: EditionArgs<5>,
    /// Which of the chapter's images to draw.
    #[arg(long, value_enum, default_value_t = Scene::World)]
    scene: Scene,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_image(&args.image)? {
            return later.run();
        }
        let job = args.image.open()?;
        let rendered = render_normals(args.scene, &job.settings);
        job.write(&rendered, Gamma::Linear)
    })
}
// ANCHOR_END: main
