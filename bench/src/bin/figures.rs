//! `cargo run --release -p weekend-bench --bin figures`: the closing figures. The cover at the
//! book's settings (wall and CPU time, rays, Mrays/s), the speed-up from 1 to 2 threads and the
//! cost of ten times the spheres, each pair measured side by side, interleaved, five times.
//! First, in the same run, the book's algorithm in C++ on the same cover
//! (`tests/reference/book_ch07_11.cc`, one thread, compiled here with `$CXX -O3 -march=native`
//! as the book's program was measured), so the ratio to it is measured, not quoted.
//!
//! Then the floor under any search (`weekend_bench::oracle`): at 300x200, in rounds that take
//! turns with the C++ program, the render through the BVH, through an oracle that tests only
//! the sphere each ray hits, and through an oracle that hands every hit over. The last two are
//! the most any acceleration structure could buy.

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, SAMPLES, SIZE, render_cover, render_with};
use common::plumbing::render::{RenderSettings, Rendered};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;
use weekend_bench::measure::{cpu_seconds, machine};
use weekend_bench::oracle::Recorder;

/// The C++ program of the book's algorithm, compiled into the temporary directory (and removed
/// when dropped).
struct BookProgram(PathBuf);

impl BookProgram {
    /// Compiles it with `$CXX` (default `c++`) `-O3 -march=native`, or says why it could not.
    fn build() -> Result<BookProgram, String> {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/book_ch07_11.cc");
        let exe = std::env::temp_dir().join(format!("weekend-book-cover-{}", std::process::id()));
        let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
        let built = Command::new(&cxx)
            .args(["-O3", "-march=native", "-o"])
            .arg(&exe)
            .arg(&src)
            .status()
            .map_err(|e| format!("{cxx}: {e}"))?;
        if !built.success() {
            return Err(format!("{cxx} failed on {}", src.display()));
        }
        Ok(BookProgram(exe))
    }

    /// The wall seconds it takes for the cover at `width` x `height` and the book's samples.
    fn seconds(&self, width: u32, height: u32) -> Result<f64, String> {
        let start = Instant::now();
        // It prints every pixel's mean and variance; that text is not wanted here.
        let ran = Command::new(&self.0)
            .args(["12", &width.to_string(), &height.to_string()])
            .args([&SAMPLES.to_string(), "0"])
            .stdout(Stdio::null())
            .status();
        let seconds = start.elapsed().as_secs_f64();
        match ran {
            Ok(status) if status.success() => Ok(seconds),
            Ok(status) => Err(format!("the reference program exited with {status}")),
            Err(e) => Err(e.to_string()),
        }
    }
}

impl Drop for BookProgram {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// Renders and returns the result with the CPU seconds it took (all threads).
fn timed(grid: i32, accel: Accel, settings: &RenderSettings) -> (Rendered, f64) {
    let world = world_on_grid(Layout::Book, grid);
    let before = cpu_seconds().unwrap_or(f64::NAN);
    let r = render_with(world, accel, settings);
    (r, cpu_seconds().unwrap_or(f64::NAN) - before)
}

/// The fastest of five rounds (one thread, 300x200 at the book's samples) of: the C++ program,
/// our render through the BVH, through the oracle testing the one sphere each ray hits, and
/// through the oracle alone, checking each image is the real one. Returns their seconds in that
/// order; the C++ program's is NaN if it could not be run.
fn search_floor(book: Option<&BookProgram>) -> [f64; 4] {
    let settings = RenderSettings::new(300, 200).jittered(SAMPLES).threads(1);
    let list = world_on_grid(Layout::Book, BOOK_GRID);
    let recorder = Recorder::new(&list);
    let recorded = render_cover(&recorder, &settings);
    let mut oracle = recorder.into_oracle();
    let mut best = [f64::INFINITY; 4];
    for _ in 0..5 {
        let cxx = book.map_or(Ok(f64::NAN), |b| b.seconds(settings.width, settings.height));
        // NaN from the first round it could not run in (`f64::min` would drop a NaN).
        best[0] = match cxx {
            Ok(s) if !best[0].is_nan() => best[0].min(s),
            _ => f64::NAN,
        };
        let real = render_with(list.clone(), Accel::Bvh, &settings);
        assert_eq!(real.image.pixels(), recorded.image.pixels());
        best[1] = best[1].min(real.stats.elapsed.as_secs_f64());
        for (k, test) in [(2, true), (3, false)] {
            oracle = oracle.testing(test);
            let replayed = render_cover(&oracle, &settings);
            assert_eq!(
                replayed.image.pixels(),
                real.image.pixels(),
                "the oracle's image differs"
            );
            let (asked, answered) = oracle.progress();
            assert_eq!(asked, answered, "the replay asked other questions");
            best[k] = best[k].min(replayed.stats.elapsed.as_secs_f64());
        }
    }
    best
}

fn main() {
    println!("machine: {machine}", machine = machine());
    let book = RenderSettings::new(SIZE.0, SIZE.1).jittered(SAMPLES);
    let program = BookProgram::build();
    let reference = program
        .as_ref()
        .map_err(Clone::clone)
        .and_then(|p| p.seconds(SIZE.0, SIZE.1));
    match &reference {
        Ok(s) => println!("\nthe book's algorithm in C++, one thread, same cover: {s:.2} s wall"),
        Err(e) => println!("\nthe book's algorithm in C++: not run ({e})"),
    }
    println!(
        "\ncover, book settings ({}x{}, {} spp, seed 0), BVH, all threads:",
        SIZE.0, SIZE.1, SAMPLES
    );
    let mut walls = Vec::new();
    for run in 1..=3 {
        let (r, cpu) = timed(BOOK_GRID, Accel::Bvh, &book);
        let wall = r.stats.elapsed.as_secs_f64();
        walls.push(wall);
        println!(
            "  run {run}: {wall:.3} s wall, {cpu:.2} s CPU, {} rays, {:.2} Mrays/s (wall), {:.2} Mrays/CPU-s",
            r.stats.rays,
            r.stats.mrays_per_second(),
            r.stats.rays as f64 / cpu / 1e6
        );
    }
    walls.sort_by(f64::total_cmp);
    println!("  fastest {:.3} s, median {:.3} s", walls[0], walls[1]);
    if let Ok(s) = reference {
        println!(
            "  {:.1}x faster than the C++ program (the target is 40x)",
            s / walls[0]
        );
    }

    let [cxx, bvh, straight, free] = search_floor(program.as_ref().ok());
    println!(
        "\nfinding hits, cover 300x200, {SAMPLES} spp, one thread each, same image \
         (fastest of 5 rounds of the four, interleaved):"
    );
    if cxx.is_nan() {
        println!("  the C++ program              not run (see above)");
    } else {
        println!("  the C++ program              {cxx:.3} s");
    }
    for (name, seconds) in [
        ("ours, through the BVH", bvh),
        ("testing only the sphere hit", straight),
        ("with every hit handed over", free),
    ] {
        // Two threads do about twice one thread's work (measured below: 1.97-2.02x).
        println!(
            "  {name:<28} {seconds:.3} s, {:>3.0} % of the BVH's: {:.1}x the C++ program, \
             {:.1}x doubled for 2 threads",
            100.0 * seconds / bvh,
            cxx / seconds,
            2.0 * cxx / seconds
        );
    }

    let pair = |label: &str, a: (&str, i32, RenderSettings), b: (&str, i32, RenderSettings)| {
        println!("\n{label}:");
        let mut best = [f64::INFINITY; 2];
        for run in 1..=5 {
            for (k, (name, grid, s)) in [&a, &b].into_iter().enumerate() {
                let (r, cpu) = timed(*grid, Accel::Bvh, s);
                let wall = r.stats.elapsed.as_secs_f64();
                best[k] = best[k].min(wall);
                println!(
                    "  run {run} {name:<22} {wall:.3} s wall, {cpu:.2} s CPU, {} rays",
                    r.stats.rays
                );
            }
        }
        println!(
            "  fastest: {:.3} s and {:.3} s, ratio {:.2}",
            best[0],
            best[1],
            best[0] / best[1]
        );
    };
    let mid = RenderSettings::new(600, 400).jittered(4);
    pair(
        "threads (cover 600x400, 4 spp, BVH)",
        ("1 thread", BOOK_GRID, mid.clone().threads(1)),
        ("2 threads", BOOK_GRID, mid.clone().threads(2)),
    );
    let spheres = |g| world_on_grid(Layout::Book, g).objects.len();
    pair(
        &format!(
            "grid 22 ({} spheres) against grid 70 ({} spheres), cover 600x400, 4 spp, BVH, all threads",
            spheres(22),
            spheres(70)
        ),
        ("grid 70", 70, mid.clone()),
        ("grid 22", BOOK_GRID, mid),
    );
}
