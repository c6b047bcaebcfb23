//! Chapter 6's program: `cargo run --release -p ch06-antialiasing -- -o image.png`.

use ch06_antialiasing::{SAMPLES, SIZE, render_antialiased};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 5's spheres with antialiased edges: many jittered samples per pixel.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<6>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_antialiased(&job.settings);
        job.write(&rendered, Gamma::Linear)
    })
}
// ANCHOR_END: main
