//! Chapter 12's program: `cargo run --release -p ch12-cover -- -o cover.png`.

use ch12_cover::scene::{Layout, world};
use ch12_cover::{SAMPLES, SIZE, render_cover};
use common::cli::{self, ImageArgs, SamplingArgs};
use common::image::Gamma;
use std::process::ExitCode;

/// The book's cover: a field of random spheres around three large ones.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    image: ImageArgs,
    #[command(flatten)]
    sampling: SamplingArgs,
    /// Lay the small spheres out from this seed instead of as the book's program does.
    #[arg(long, value_name = "SEED", value_parser = cli::parse_seed, allow_negative_numbers = true)]
    scene_seed: Option<u64>,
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
    let layout = args.scene_seed.map_or(Layout::Book, Layout::Seeded);
    let rendered = render_cover(&world(layout), &settings);
    output.write(&rendered.image, Gamma::Two)
}
// ANCHOR_END: main
