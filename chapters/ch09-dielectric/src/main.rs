//! Chapter 9's program: `cargo run --release -p ch09-dielectric -- -o image.png`.

use ch09_dielectric::{SAMPLES, SIZE, render_dielectric};
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold one and a hollow glass one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs,
    #[command(flatten)]
    bug: BugArgs<9>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        let job = args.render.open(SIZE, SAMPLES)?;
        let rendered = render_dielectric(&job.settings, args.bug.exhibit);
        job.write(&rendered.image, args.bug.gamma())
    })
}
// ANCHOR_END: main
