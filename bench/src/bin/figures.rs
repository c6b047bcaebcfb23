//! `cargo run --release -p weekend-bench --bin figures`: the closing figures. The cover at the
//! book's settings (wall and CPU time, rays, Mrays/s), the speed-up from 1 to 2 threads and the
//! cost of ten times the spheres, each pair measured side by side, interleaved, five times, with
//! each side's least CPU time (two threads spending more of it on the same rays is a host whose
//! cores slow while both are busy, not work split unevenly).
//! First, in the same run, the book's algorithm in C++ on the same cover
//! (`tests/reference/book_ch07_11.cc`, one thread, compiled here with `$CXX -O3 -march=native`
//! as the book's program was measured), so the ratio to it is measured, not quoted. With
//! `AUTHOR_PROGRAM` set to the `main.cc` of the author's own 2016 program (his repository's first
//! commit of code), that program is compiled the same way and timed in three rounds in turn with
//! the stand-in and our `ch12-cover` binary on 2 threads and 1, whole processes (the governing
//! figure; build `ch12-cover` first), and the ratios below use its mean time; otherwise they use
//! the 1.65x that the stand-in's time is scaled by (timed in pairs on another machine).
//!
//! Then the floor under any search (`weekend_bench::oracle`): at 300x200, in rounds that take
//! turns with the C++ program, the render through the BVH, through an oracle that tests only
//! the sphere each ray hits, and through an oracle that hands every hit over. The last two are
//! the most any acceleration structure could buy; their shares of the BVH render's time are the
//! split of where it goes. Then accuracy for the time: RMSE·√time of the cover at 300x200,
//! 64 spp, ours and the C++ program's, against a converged render of ours (cached in
//! target/weekend-bench/); and with `AUTHOR_PROGRAM`, the same against the author's program
//! and his converged picture, with each of our samplers (`weekend_bench::efficiency`).

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, SAMPLES, SIZE, render_cover, render_with};
use common::plumbing::render::{RenderSettings, Rendered};
use common::{Color, Image};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;
use weekend_bench::author::AuthorProgram;
use weekend_bench::cxx::{compile, process_seconds};
use weekend_bench::measure::{cpu_seconds, machine, rmse};
use weekend_bench::oracle::Recorder;
use weekend_bench::{cache, efficiency};

/// The C++ program of the book's algorithm, compiled into the temporary directory (and removed
/// when dropped).
struct BookProgram(PathBuf);

impl BookProgram {
    /// Compiles it, or says why it could not.
    fn build() -> Result<BookProgram, String> {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/book_ch07_11.cc");
        compile(&src, "weekend-book-cover", None).map(BookProgram)
    }

    /// The wall seconds it takes for the cover at `width` x `height` and the book's samples.
    fn seconds(&self, width: u32, height: u32) -> Result<f64, String> {
        // It prints every pixel's mean and variance; that text is not wanted here.
        let (w, h, s) = (width.to_string(), height.to_string(), SAMPLES.to_string());
        process_seconds(&self.0, &["12", &w, &h, &s, "0"])
    }

    /// Its linear image of the cover at `width` x `height`, `samples` spp, `seed`, and the
    /// wall seconds it took.
    fn image(
        &self,
        width: u32,
        height: u32,
        samples: u32,
        seed: u64,
    ) -> Result<(Image, f64), String> {
        let start = Instant::now();
        let out = Command::new(&self.0)
            .args(["12", &width.to_string(), &height.to_string()])
            .args([&samples.to_string(), &seed.to_string()])
            .stderr(Stdio::inherit())
            .output()
            .map_err(|e| e.to_string())?;
        let seconds = start.elapsed().as_secs_f64();
        if !out.status.success() {
            return Err(format!("the reference program exited with {}", out.status));
        }
        // One line a pixel, top row first as our images are: "r g b var_r var_g var_b".
        let text = String::from_utf8_lossy(&out.stdout);
        let pixels: Vec<Color> = text
            .lines()
            .map(|l| {
                let v: Vec<f64> = l
                    .split_whitespace()
                    .filter_map(|x| x.parse().ok())
                    .collect();
                Color::new(v[0], v[1], v[2])
            })
            .collect();
        if pixels.len() != (width * height) as usize {
            return Err(format!(
                "{} pixels from the reference program",
                pixels.len()
            ));
        }
        Ok((Image::from_pixels(width, height, pixels), seconds))
    }
}

impl Drop for BookProgram {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// Rounds of [`side_by_side`].
const ROUNDS: usize = 3;

/// The governing figure: at the book's settings, whole processes in turn, [`ROUNDS`] rounds of
/// the author's own 2016 program (compiled from `src` as the stand-in is, run at its own
/// settings), the stand-in, and our `ch12-cover` (beside this binary: `cargo build --release
/// -p ch12-cover`) on all threads and on one, writing its picture. Prints each round and returns
/// the author's mean seconds.
fn side_by_side(src: &Path, book: Option<&BookProgram>) -> Result<f64, String> {
    let ours = std::env::current_exe()
        .map_err(|e| e.to_string())?
        .with_file_name("ch12-cover");
    if !ours.exists() {
        return Err(format!(
            "{} is not built: cargo build --release -p ch12-cover",
            ours.display()
        ));
    }
    let author = compile(src, "weekend-author-cover", None)?;
    let picture = std::env::temp_dir().join(format!("weekend-cover-{}.ppm", std::process::id()));
    let picture = picture.to_string_lossy().into_owned();
    println!(
        "
side by side at the book's settings, whole processes in turn, {ROUNDS} rounds \
         (the author's 2016 program, the stand-in, ours on 2 threads and on 1):"
    );
    let mut authors = Vec::new();
    let mut result = Ok(());
    for round in 1..=ROUNDS {
        let times = (|| {
            let a = process_seconds(&author, &[])?;
            let s = book.map_or(Ok(f64::NAN), |b| b.seconds(SIZE.0, SIZE.1))?;
            let two = process_seconds(&ours, &["--quiet", "-o", &picture])?;
            let one = process_seconds(&ours, &["--quiet", "--threads", "1", "-o", &picture])?;
            Ok::<_, String>((a, s, two, one))
        })();
        let (a, s, two, one) = match times {
            Ok(t) => t,
            Err(e) => {
                result = Err(e);
                break;
            }
        };
        authors.push(a);
        println!(
            "  round {round}: the author's {a:.2} s, the stand-in {s:.2} s, ours {two:.3} s and \
             {one:.3} s on 1 thread: {:.1}x wall, {:.1}x per core ({:.1}x and {:.1}x the stand-in's)",
            a / two,
            a / one,
            s / two,
            s / one
        );
    }
    let _ = std::fs::remove_file(&author);
    let _ = std::fs::remove_file(&picture);
    result.map(|()| authors.iter().sum::<f64>() / authors.len() as f64)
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
    // How much longer the author's program takes than the stand-in: measured if it is given.
    let mut author_factor = (1.65, "timed in pairs elsewhere; AUTHOR_PROGRAM measures it");
    if let Some(src) = std::env::var_os("AUTHOR_PROGRAM") {
        match (
            side_by_side(Path::new(&src), program.as_ref().ok()),
            &reference,
        ) {
            (Ok(a), Ok(s)) => author_factor = (a / s, "its rounds' time measured above"),
            (Ok(_), Err(_)) => {}
            (Err(e), _) => println!("the author's 2016 program: not run ({e})"),
        }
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
    let (one, cpu) = timed(BOOK_GRID, Accel::Bvh, &book.clone().threads(1));
    let one_wall = one.stats.elapsed.as_secs_f64();
    println!(
        "  1 thread: {one_wall:.3} s wall, {cpu:.2} s CPU, {} rays, {:.2} Mrays/s",
        one.stats.rays,
        one.stats.mrays_per_second()
    );
    if let Ok(s) = reference {
        let (factor, why) = author_factor;
        for (name, wall) in [("2 threads", walls[0]), ("1 thread", one_wall)] {
            println!(
                "  {name}: {:.1}x faster than the C++ program, {:.1}x the author's ({factor:.2}x \
                 the C++ time: {why}; the target is 40x, 24x the C++ program, on 2 threads)",
                s / wall,
                factor * s / wall
            );
        }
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
        // Two threads do about twice one thread's work (measured below; 1.78-2.02x in the lab notes'
        // runs, the low ones where the host slowed both cores).
        println!(
            "  {name:<28} {seconds:.3} s, {:>3.0} % of the BVH's: {:.1}x the C++ program, \
             {:.1}x doubled for 2 threads",
            100.0 * seconds / bvh,
            cxx / seconds,
            2.0 * cxx / seconds
        );
    }

    // Where the BVH render's time goes, from the rounds above.
    println!(
        "  split of the BVH render: non-search {:.0} %, the one sphere test a hit needs {:.0} %, \
         the rest of the search {:.0} %",
        100.0 * free / bvh,
        100.0 * (straight - free) / bvh,
        100.0 * (bvh - straight) / bvh
    );
    // Each oracle does less than the render before it, so rounds out of that order measured the
    // host, not the code.
    if !(free < straight && straight < bvh) {
        println!(
            "  (out of order: each oracle should be faster than the render above it; the host's \
             speed changed between rounds, so this split means nothing: run again)"
        );
    }

    accuracy_for_time(program.as_ref().ok(), author_factor.0);
    // The same measure against the author's own program, at the same settings, with each sampler.
    if let Some(src) = std::env::var_os("AUTHOR_PROGRAM") {
        match AuthorProgram::build(Path::new(&src)).and_then(|p| efficiency::measure(&p)) {
            Ok((scores, noise)) => efficiency::print(&scores, noise),
            Err(e) => {
                println!("\naccuracy for the time against the author's program: not run ({e})")
            }
        }
    }

    let pair = |label: &str, a: (&str, i32, RenderSettings), b: (&str, i32, RenderSettings)| {
        println!("\n{label}:");
        let mut best = [f64::INFINITY; 2];
        let mut least_cpu = [f64::INFINITY; 2];
        for run in 1..=5 {
            for (k, (name, grid, s)) in [&a, &b].into_iter().enumerate() {
                let (r, cpu) = timed(*grid, Accel::Bvh, s);
                let wall = r.stats.elapsed.as_secs_f64();
                best[k] = best[k].min(wall);
                least_cpu[k] = least_cpu[k].min(cpu);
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
        // For the threads: the same rays taking more CPU time on two means each core ran
        // slower while both were busy (the host), not that the work was split unevenly.
        println!(
            "  least CPU time: {:.2} s and {:.2} s, the second {:.2}x the first",
            least_cpu[0],
            least_cpu[1],
            least_cpu[1] / least_cpu[0]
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

/// Samples per pixel of the converged cover the RMSE is measured against.
const REFERENCE_SAMPLES: u32 = 2048;

/// Our converged cover at 300x200 with the book's methods (the C++ program's too), from the
/// cache in target/weekend-bench/ or rendered now (about a minute on 2 cores).
fn converged() -> Image {
    let (w, h) = (300, 200);
    let name = format!("ref-cover-book-{w}x{h}-{REFERENCE_SAMPLES}spp-seed1000003.f64");
    cache::cached(&name, w, h, || {
        eprintln!("rendering the converged cover: {w}x{h}, {REFERENCE_SAMPLES} spp ...");
        let settings = RenderSettings::new(w, h)
            .jittered(REFERENCE_SAMPLES)
            .seed(1_000_003);
        let world = world_on_grid(Layout::Book, BOOK_GRID);
        render_with(world, Accel::Bvh, &settings).image
    })
}

/// RMSE·√time of the cover at 300x200, 64 spp (seed 1), ours on 2 threads and 1 and the C++
/// program's, against the converged cover: the error reached for the time, whose ratio is how
/// much sooner one gets the same accuracy, squared. The author's program would take `factor`
/// times the C++ program's time.
fn accuracy_for_time(book: Option<&BookProgram>, factor: f64) {
    let (w, h, spp) = (300, 200, 64);
    let reference = converged();
    println!(
        "\naccuracy for the time, cover {w}x{h}, {spp} spp, seed 1, against {REFERENCE_SAMPLES} spp \
         of ours (RMSE in linear colour; the fastest of 3 runs):"
    );
    let list = world_on_grid(Layout::Book, BOOK_GRID);
    let mut ours = Vec::new();
    for threads in [0, 1] {
        let settings = RenderSettings::new(w, h)
            .jittered(spp)
            .seed(1)
            .threads(threads);
        let runs: Vec<Rendered> = (0..3)
            .map(|_| render_with(list.clone(), Accel::Bvh, &settings))
            .collect();
        let seconds = runs
            .iter()
            .map(|r| r.stats.elapsed.as_secs_f64())
            .fold(f64::INFINITY, f64::min);
        let e = rmse(&runs[0].image, &reference);
        let name = if threads == 0 {
            "ours, 2 threads"
        } else {
            "ours, 1 thread"
        };
        println!(
            "  {name:<24} RMSE {e:.5}, {seconds:.3} s, RMSE·√s {:.5}",
            e * seconds.sqrt()
        );
        ours.push(e * seconds.sqrt());
    }
    match book.map(|b| b.image(w, h, spp, 1)) {
        Some(Ok((image, seconds))) => {
            let e = rmse(&image, &reference);
            let score = e * seconds.sqrt();
            println!(
                "  {:<24} RMSE {e:.5}, {seconds:.3} s, RMSE·√s {score:.5}: ours is {:.1}x better \
                 on 2 threads, {:.1}x on 1 (about {:.1}x and {:.1}x against the author's, whose \
                 time is {factor:.2}x)",
                "the C++ program",
                score / ours[0],
                score / ours[1],
                factor.sqrt() * score / ours[0],
                factor.sqrt() * score / ours[1]
            );
        }
        Some(Err(e)) => println!("  the C++ program: not run ({e})"),
        None => println!("  the C++ program: not run (see above)"),
    }
}
