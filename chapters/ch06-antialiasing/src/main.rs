//! Chapter 6's program: `cargo run --release -p ch06-antialiasing -- -o image.png`.

use ch06_antialiasing::{SAMPLES, SIZE, render_antialiased};
use common::book::image::Gamma;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 5's spheres with antialiased edges: many jittered samples per pixel.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        let job = args.render.open(SIZE, SAMPLES)?;
        let rendered = render_antialiased(&job.settings);
        job.write(&rendered.image, Gamma::Linear)
    })
}
// ANCHOR_END: main
