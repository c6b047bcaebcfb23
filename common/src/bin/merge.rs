//! `merge`: averages shards rendered with `--shard K/N -o NAME.pfm` into one image.
//!
//! `cargo run --release -p common --bin merge -- -o image.png shard-*.pfm`

use common::plumbing::cli;
use common::plumbing::error::Error;
use common::plumbing::output::Output;
use common::shards::merge::{merge, read_input};
use std::path::PathBuf;
use std::process::ExitCode;

/// Averages shards of one render, each weighed by its samples per pixel.
#[derive(clap::Parser)]
#[command(name = "merge", version)]
struct Args {
    /// Write the merged image here instead of stdout: .ppm, .png, or .pfm (which merges again).
    #[arg(short, long, value_name = "PATH")]
    output: Option<PathBuf>,
    /// The shards: .pfm files, each with the .pfm.meta record written beside it.
    #[arg(value_name = "SHARD.pfm", required = true)]
    shards: Vec<PathBuf>,
}

fn main() -> ExitCode {
    cli::main(run)
}

fn run(args: &Args) -> Result<(), Error> {
    let output = Output::reserve(args.output.as_deref(), "--output")?;
    let inputs = args
        .shards
        .iter()
        .map(|p| read_input(p))
        .collect::<Result<Vec<_>, _>>()
        .map_err(Error::Usage)?;
    let (image, record) = merge(inputs).map_err(Error::Usage)?;
    let s = &record.provenance;
    eprintln!(
        "merged {} shards of {}: {}x{}, {} samples per pixel",
        args.shards.len(),
        record.command,
        image.width(),
        image.height(),
        s.samples
    );
    output.write(&image, record.gamma, Some(&record))
}
