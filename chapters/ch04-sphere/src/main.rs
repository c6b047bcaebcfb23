//! Chapter 4's program: `cargo run -p ch04-sphere > image.ppm`.

use ch04_sphere::{SIZE, render_sphere};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, ImageArgs};
use std::process::ExitCode;

/// A red sphere against the sky.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs<{ SIZE.0 }, { SIZE.1 }>,
    #[command(flatten)]
    edition: EditionArgs<4>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_image(&args.image)? {
            return later.run();
        }
        let job = args.image.open()?;
        let rendered = render_sphere(&job.settings);
        job.write(&rendered, Gamma::Linear)
    })
}
// ANCHOR_END: main
