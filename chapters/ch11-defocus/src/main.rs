//! Chapter 11's program: `cargo run --release -p ch11-defocus -- -o image.png`.

use ch11_defocus::{SAMPLES, SIZE, render_defocus};
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 9's spheres through a wide lens focused on the centre one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs,
    #[command(flatten)]
    bug: BugArgs<11>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        let job = args.render.open(SIZE, SAMPLES)?;
        let rendered = render_defocus(&job.settings, args.bug.exhibit);
        job.write(&rendered.image, args.bug.gamma())
    })
}
// ANCHOR_END: main
