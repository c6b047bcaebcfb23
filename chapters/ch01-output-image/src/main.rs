//! Chapter 1's program: `cargo run -p ch01-output-image > image.ppm`.

use ch01_output_image::{SIZE, render_gradient};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// A red-green gradient, written as a PPM image (or PNG, or PFM).
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs<{ SIZE.0 }, { SIZE.1 }>,
    #[command(flatten)]
    edition: EditionArgs<1>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_image(&args.image)? {
            return later.run();
        }
        let job = args.image.open()?;
        let rendered = render_gradient(&job.settings);
        job.write(&rendered, Gamma::Linear)
    })
}
// ANCHOR_END: main
