//! Chapter 9's program: `cargo run --release -p ch09-dielectric -- -o image.png`.

use ch09_dielectric::{SAMPLES, SIZE, render_dielectric};
use common::editions::flag::EditionArgs;
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold one and a hollow glass one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<9>,
    #[command(flatten)]
    bug: BugArgs<9>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_dielectric(&job.settings, args.bug.exhibit);
        job.write(&rendered, args.bug.gamma())
    })
}
// ANCHOR_END: main
