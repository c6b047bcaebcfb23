//! Chapter 11's program: `cargo run --release -p ch11-defocus -- -o image.png`.

use ch11_defocus::{SAMPLES, SIZE, render_defocus};
use common::editions::flag::EditionArgs;
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 9's spheres through a wide lens focused on the centre one.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<11>,
    #[command(flatten)]
    bug: BugArgs<11>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_defocus(&job.settings, args.bug.exhibit);
        job.write(&rendered, args.bug.gamma())
    })
}
// ANCHOR_END: main
