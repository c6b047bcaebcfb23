//! Chapter 10's program: `cargo run --release -p ch10-camera -- -o image.png`.

use ch10_camera::{SAMPLES, SIZE, Scene, render_camera};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 9's spheres through a camera that can be placed, aimed and zoomed.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<10>,
    /// Which of the chapter's images to draw.
    #[arg(long, value_enum, default_value_t = Scene::Zoom)]
    scene: Scene,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_camera(args.scene, &job.settings);
        job.write(&rendered, Gamma::Two)
    })
}
// ANCHOR_END: main
