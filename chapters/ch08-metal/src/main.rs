//! Chapter 8's program: `cargo run --release -p ch08-metal -- -o image.png`.

use ch08_metal::{SAMPLES, SIZE, render_metal};
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold metal sphere and a sharper silver one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs,
    #[command(flatten)]
    bug: BugArgs<8>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        let job = args.render.open(SIZE, SAMPLES)?;
        let rendered = render_metal(&job.settings, args.bug.exhibit);
        job.write(&rendered.image, args.bug.gamma())
    })
}
// ANCHOR_END: main
