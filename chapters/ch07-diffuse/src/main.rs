//! Chapter 7's program: `cargo run --release -p ch07-diffuse -- -o image.png`.

use ch07_diffuse::{SAMPLES, SIZE, render_diffuse};
use common::book::diffuse::Diffuse;
use common::editions::flag::EditionArgs;
use common::museum::flag::BugArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// Chapter 5's spheres as matte grey surfaces, lit by the sky.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<7>,
    /// How a bounce picks its direction: the book's point in the unit ball, or exact Lambertian
    /// (`--bug cos3-diffuse` and `--fix cos3-diffuse` choose it themselves).
    #[arg(long, value_enum, default_value_t = Diffuse::InBall)]
    diffuse: Diffuse,
    #[command(flatten)]
    bug: BugArgs<7>,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let rendered = render_diffuse(args.diffuse, &job.settings, args.bug.exhibit);
        job.write(&rendered, args.bug.gamma())
    })
}
// ANCHOR_END: main
