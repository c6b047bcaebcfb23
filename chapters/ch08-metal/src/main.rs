//! Chapter 8's program: `cargo run --release -p ch08-metal -- -o image.png`.

use ch08_metal::{SAMPLES, SIZE, render_metal};
use common::editions::flag::EditionArgs;
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// A matte sphere between a fuzzy gold metal sphere and a sharper silver one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<8>,
    #[command(flatten)]
    bug: BugArgs<8>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_metal(&job.settings, args.bug.exhibit);
        job.write(&rendered, args.bug.gamma())
    })
}
// ANCHOR_END: main
