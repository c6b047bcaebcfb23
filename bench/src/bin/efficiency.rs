//! `AUTHOR_PROGRAM=path/to/main.cc cargo run --release -p weekend-bench --bin efficiency`:
//! accuracy for the time, ours with each sampler against the author's own 2016 program
//! (`weekend_bench::efficiency`). `main.cc` is his, at aa4e58f, with his headers beside it; his
//! converged pictures are cached in target/weekend-bench/ (the first run renders them, about
//! 5 minutes on 2 cores; each later run about 2 minutes).

use std::path::Path;
use std::process::ExitCode;
use weekend_bench::author::AuthorProgram;
use weekend_bench::efficiency;
use weekend_bench::measure::machine;

fn main() -> ExitCode {
    let Some(src) = std::env::var_os("AUTHOR_PROGRAM") else {
        eprintln!(
            "efficiency: set AUTHOR_PROGRAM to the main.cc of petershirley/raytracinginoneweekend \
             at aa4e58f"
        );
        return ExitCode::FAILURE;
    };
    println!("machine: {}", machine());
    match AuthorProgram::build(Path::new(&src)).and_then(|p| efficiency::measure(&p)) {
        Ok((scores, noise)) => {
            efficiency::print(&scores, noise);
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("efficiency: {e}");
            ExitCode::FAILURE
        }
    }
}
