//! Chapter 12's program: `cargo run --release -p ch12-cover -- -o cover.png`.

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, SAMPLES, SIZE, render_with};
use common::book::image::Gamma;
use common::editions::flag::EditionArgs;
use common::plumbing::cli::{self, RenderArgs};
use std::process::ExitCode;

/// The book's cover: a field of random spheres around three large ones.
#[derive(clap::Parser)]
#[command(version)]
struct Args {
    #[command(flatten)]
    render: RenderArgs<{ SIZE.0 }, { SIZE.1 }, SAMPLES>,
    #[command(flatten)]
    edition: EditionArgs<12>,
    /// Lay the small spheres out from this seed instead of as the book's program does.
    #[arg(long, value_name = "SEED", value_parser = cli::parse_seed, allow_negative_numbers = true)]
    scene_seed: Option<u64>,
    /// Small spheres on an N × N grid (the book's is 22).
    #[arg(long, value_name = "N", default_value_t = BOOK_GRID,
          value_parser = cli::whole_number::<i32>(1, 1000))]
    grid: i32,
    /// How rays find what they hit; the image is the same either way.
    #[arg(long, value_enum, default_value_t = Accel::Bvh)]
    accel: Accel,
}

// ANCHOR: main
fn main() -> ExitCode {
    cli::main(|args: &Args| {
        // A later edition's picture of this stage instead, if asked for (`--edition`).
        if let Some(later) = args.edition.open_render(&args.render)? {
            return later.run();
        }
        let job = args.render.open()?;
        let layout = args.scene_seed.map_or(Layout::Book, Layout::Seeded);
        let world = world_on_grid(layout, args.grid);
        let rendered = render_with(world, args.accel, &job.settings);
        job.write(&rendered, Gamma::Two)
    })
}
// ANCHOR_END: main
