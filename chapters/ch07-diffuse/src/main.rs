//! Chapter 7's program: `cargo run --release -p ch07-diffuse -- -o image.png`.

use ch07_diffuse::{SAMPLES, SIZE, render_diffuse};
use common::bug_flag::BugArgs;
use common::cli::{self, ImageArgs, SamplingArgs};
use common::diffuse::Diffuse;
use std::process::ExitCode;

/// Chapter 5's spheres as matte grey surfaces, lit by the sky.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    /// How a bounce picks its direction: the book's point in the unit ball, or exact Lambertian
    /// (`--bug cos3-diffuse` and `--fix cos3-diffuse` choose it themselves).
    #[arg(long, value_enum, default_value_t = Diffuse::InBall)]
    diffuse: Diffuse,
    #[command(flatten)]
    bug: BugArgs<7>,
}

// ANCHOR: main
fn main() -> ExitCode {
    let args: Args = cli::parse();
    cli::exit(run(&args))
}

fn run(args: &Args) -> Result<(), cli::Error> {
    let settings = args
        .sampling
        .apply(args.image.settings(SIZE.0, SIZE.1)?, SAMPLES);
    let output = args.image.output()?;
    let rendered = render_diffuse(args.diffuse, &settings, args.bug.exhibit);
    output.write(&rendered.image, args.bug.gamma())
}
// ANCHOR_END: main
