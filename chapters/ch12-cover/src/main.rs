//! Chapter 12's program: `cargo run --release -p ch12-cover -- -o cover.png`.

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, SAMPLES, SIZE, render_with};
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
    /// Small spheres on an N × N grid (the book's is 22).
    #[arg(long, value_name = "N", default_value_t = BOOK_GRID,
          value_parser = clap::value_parser!(i32).range(1..=1000))]
    grid: i32,
    /// How rays find what they hit; the image is the same either way.
    #[arg(long, value_enum, default_value_t = Accel::Bvh)]
    accel: Accel,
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
    let rendered = render_with(world_on_grid(layout, args.grid), args.accel, &settings);
    output.write(&rendered.image, Gamma::Two)
}
// ANCHOR_END: main
