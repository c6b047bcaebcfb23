//! Chapter 3's program: `cargo run -p ch03-rays-background > image.ppm`.

use ch03_rays_background::{SIZE, render_sky};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// The sky: a blend from white to blue, seen through the book's fixed camera.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs<{ SIZE.0 }, { SIZE.1 }>,
    #[command(flatten)]
    edition: EditionArgs<3>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_image(&args.image)? {
            return later.run();
        }
        let job = args.image.open()?;
        let rendered = render_sky(&job.settings);
        job.write(&rendered, Gamma::Linear)
    })
}
// ANCHOR_END: main
