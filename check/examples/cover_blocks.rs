//! Where the 2016 cover's false alarms fall, and why: correct covers at 300 × 200 and 10 spp,
//! checked as chapter 12's at 10 spp, each block's z-score kept over the seeds. A block whose
//! z averages away from 0 over many pictures carries an offset that is the same for every
//! picture: the check's own render's noise, not the picture's.
//!
//! `cargo run --release -p check --example cover_blocks -- SEEDS ours|cpp|author=DIR [FIRST]`
//! (`ours`: `ch12-cover`; `cpp`: the 32-bit stand-in `tests/reference/book_ch07_11.cc`, compiled
//! with the system's C++ compiler; `author=DIR`: the author's own 2016 program, DIR a checkout of
//! `petershirley/raytracinginoneweekend` at aa4e58f, its `main.cc` built with g++ -O3
//! -march=native after three edits: 300 × 200, and its noise seeded with `srand48(seed)` after
//! the layout, which stays the book's; seeds from FIRST, 5000 unless given). It prints each
//! picture's verdict and worst block, then the root mean square of the blocks' mean z against
//! what independent noise would give, and the blocks farthest off. With a fourth argument N,
//! it then counts, over every noisy 4 × 4 block-channel of the first N pictures, how many lie
//! beyond ±3, 4, 4.5 and 5 by the normal z and by the closer look's deviate (`check::close`),
//! beside a normal's count: the tails the closer look exists for.

use ch12_cover::Accel;
use ch12_cover::scene::{Layout, world};
use check::judge::block_z;
use check::{Request, Scene};
use common::book::image::Gamma;
use common::plumbing::render::RenderSettings;
use std::path::Path;
use std::process::Command;

/// The size and samples of the measurement: the book's cover, a quarter of it a side.
const SIZE: (u32, u32) = (300, 200);
const SAMPLES: u32 = 10;
/// The side of the blocks the offsets are kept for (the check's smaller blocks).
const SIDE: u32 = 4;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seeds: u64 = args.first().and_then(|s| s.parse().ok()).expect("SEEDS");
    let program = match args.get(1).map(String::as_str) {
        Some("cpp") => Program::StandIn,
        Some("ours") => Program::Ours,
        Some(a) if a.starts_with("author=") => Program::Author,
        _ => panic!("ours, cpp or author=DIR"),
    };
    let cpp = program != Program::Ours;
    let first: u64 = args
        .get(2)
        .map_or(5000, |s| s.parse().expect("FIRST: a seed"));
    let tails: usize = args.get(3).map_or(0, |s| s.parse().expect("N: a count"));
    let mut kept = Vec::new();
    let dir = tempfile::tempdir().expect("a scratch directory");
    let exe = dir.path().join("book_ch07_11");
    if program == Program::Author {
        let checkout = args[1].trim_start_matches("author=");
        build_author(Path::new(checkout), dir.path(), &exe);
    } else if cpp {
        let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/book_ch07_11.cc");
        let status = Command::new("c++")
            .args(["-O2", "-ffp-contract=off", "-DIMAGE", "-o"])
            .arg(&exe)
            .arg(src)
            .status()
            .expect("a C++ compiler");
        assert!(status.success());
    }
    let cover = world(Layout::Book);
    let (mut sums, mut squares): (Vec<[f64; 3]>, Vec<[f64; 3]>) = (Vec::new(), Vec::new());
    let mut width_in_blocks = 0;
    let (mut alarms, mut n) = (0, 0.0);
    for seed in first..first + seeds {
        let bytes = if cpp {
            let size = [SIZE.0, SIZE.1, SAMPLES].map(|v| v.to_string());
            let mut run = Command::new(&exe);
            if program == Program::StandIn {
                run.arg("12").args(size);
            }
            run.arg(seed.to_string())
                .output()
                .expect("the C++ program runs")
                .stdout
        } else {
            let settings = RenderSettings::new(SIZE.0, SIZE.1)
                .jittered(SAMPLES)
                .seed(seed);
            let mut ppm = Vec::new();
            let image = ch12_cover::render_with(cover.clone(), Accel::Bvh, &settings).image;
            image.write_ppm(&mut ppm, Gamma::Two).expect("in memory");
            ppm
        };
        let picture = check::decode(&bytes).expect("a PPM");
        if kept.len() < tails {
            kept.push(picture.clone());
        }
        let request = Request {
            scene: Some(Scene::Ch12),
            samples: Some(SAMPLES),
            ..Request::default()
        };
        let o = check::check(&picture, &request);
        let (bw, _, z) = block_z(&picture, &o.expected, SIDE);
        if sums.is_empty() {
            sums = vec![[0.0; 3]; z.len()];
            squares = sums.clone();
        }
        for (i, b) in z.iter().enumerate() {
            for k in 0..3 {
                sums[i][k] += b[k];
                squares[i][k] += b[k] * b[k];
            }
        }
        width_in_blocks = bw as usize;
        n += 1.0;
        alarms += u32::from(!o.matches);
        let w = &o.book.worst;
        println!(
            "seed {seed}: {} | worst x {}..{} y {}..{} channel {} z {:.2}",
            o.book.figure, w.x0, w.x1, w.y0, w.y1, w.channel, w.z
        );
    }
    let mut blocks: Vec<(f64, f64, usize, usize)> = Vec::new();
    for (i, (s, q)) in sums.iter().zip(&squares).enumerate() {
        for k in 0..3 {
            let mean = s[k] / n;
            blocks.push((mean, (q[k] / n - mean * mean).max(0.0).sqrt(), i, k));
        }
    }
    let rms = (blocks.iter().map(|b| b.0 * b.0).sum::<f64>() / blocks.len() as f64).sqrt();
    println!(
        "{alarms} of {n} called different; the blocks' mean z over the seeds: root mean square \
         {rms:.3} (independent noise alone: {:.3})",
        1.0 / n.sqrt()
    );
    blocks.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    for (mean, sd, i, k) in blocks.iter().take(10) {
        let (x, y) = (i % width_in_blocks, i / width_in_blocks);
        println!(
            "block x {} y {} channel {k}: mean z {mean:.2}, spread {sd:.2}",
            SIDE as usize * x,
            SIDE as usize * y
        );
    }
    if !kept.is_empty() {
        print_tails(&kept);
    }
}

/// Which program draws the correct covers.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Program {
    Ours,
    StandIn,
    Author,
}

/// Builds the author's 2016 program from `checkout` into `exe`: its files copied to `scratch`,
/// `main.cc` at 300 × 200 and 10 spp, and `srand48(seed)` (the first argument) after
/// `random_scene()`, so the layout is the book's and only the noise differs by seed.
fn build_author(checkout: &Path, scratch: &Path, exe: &Path) {
    for entry in std::fs::read_dir(checkout).expect("the author's checkout") {
        let path = entry.expect("a file of the checkout").path();
        if path.extension().is_some_and(|e| e == "h" || e == "cc") {
            std::fs::copy(&path, scratch.join(path.file_name().expect("a name")))
                .expect("a copy of the author's file");
        }
    }
    let main = scratch.join("main.cc");
    let mut text = std::fs::read_to_string(&main).expect("the author's main.cc");
    for (from, to) in [
        ("int main() {", "int main(int argc, char** argv) {"),
        ("int nx = 1200;", "int nx = 300;"),
        ("int ny = 800;", "int ny = 200;"),
        ("int ns = 10;", "int ns = 10;"),
        (
            "world = random_scene();",
            "world = random_scene();\n    if (argc > 1) srand48(atol(argv[1]));",
        ),
    ] {
        assert!(text.contains(from), "main.cc is not aa4e58f's: no `{from}`");
        text = text.replacen(from, to, 1);
    }
    std::fs::write(&main, text).expect("the edited main.cc");
    let status = Command::new("g++")
        .args(["-O3", "-march=native", "-o"])
        .arg(exe)
        .arg(&main)
        .status()
        .expect("g++");
    assert!(status.success(), "the author's program builds");
}

/// The tails of the 4 × 4 blocks' normal z and of the closer look's deviate over `pictures`,
/// every block-channel whose draws vary, against a normal's.
fn print_tails(pictures: &[check::Picture]) {
    use check::chapters::{self, Grouping, Variant};
    use check::{close, judge, run};
    let (w, h) = SIZE;
    let encoding = run::book_encoding(Scene::Ch12, 255);
    let level = |c: f64| encoding.level(c);
    let e = run::expected_render(Scene::Ch12, Variant::default(), SIZE, SAMPLES, 255);
    let settings = chapters::settings(Scene::Ch12, w, h, 1, run::CLOSER_SEED);
    // Every pixel, drawn as the closer look draws a flagged block's; rows from the bottom.
    let at: Vec<(u32, u32)> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, h - 1 - y)))
        .collect();
    let grouping = Grouping {
        samples: SAMPLES,
        level: &level,
    };
    let draws = chapters::pixel_levels(
        Scene::Ch12,
        Variant::default(),
        &settings,
        &at,
        grouping,
        close::GROUPS,
    );
    let beyond = [3.0, 4.0, 4.5, 5.0];
    // Per threshold: normal z lighter, darker; the closer look's lighter, darker.
    let mut counts = [[0u64; 4]; 4];
    let mut n = 0u64;
    for picture in pictures {
        let (bw, bh, z) = block_z(picture, &e, SIDE);
        for (b, zb) in z.iter().enumerate().take((bw * bh) as usize) {
            let (bx, by) = (b as u32 % bw, b as u32 / bw);
            for k in 0..3 {
                let (mut pixel_draws, mut observed) = (Vec::new(), Vec::new());
                for y in by * SIDE..((by + 1) * SIDE).min(h) {
                    for x in bx * SIDE..((bx + 1) * SIDE).min(w) {
                        let i = (y * w + x) as usize;
                        pixel_draws.push(draws[i][k].as_slice());
                        observed.push(f64::from(picture.levels[3 * i + k]));
                    }
                }
                if pixel_draws.iter().all(|d| d.iter().all(|&v| v == d[0])) {
                    continue;
                }
                n += 1;
                let rounding = judge::ROUNDING_VARIANCE * observed.len() as f64;
                let r = close::deviate(&pixel_draws, &observed, rounding);
                for (c, &x) in counts.iter_mut().zip(&beyond) {
                    for (slot, v) in [(0, zb[k]), (2, r)] {
                        c[slot] += u64::from(v > x);
                        c[slot + 1] += u64::from(v < -x);
                    }
                }
            }
        }
    }
    println!(
        "{n} noisy 4x4 block-channels of {} pictures\n| beyond | a normal's, each side | \
         normal z: lighter | normal z: darker | closer look: lighter | closer look: darker |\n\
         |---|---|---|---|---|---|",
        pictures.len()
    );
    for (c, &x) in counts.iter().zip(&beyond) {
        let normal = n as f64 * check::expect::upper_tail(x);
        println!(
            "| {x} | {normal:.1} | {} | {} | {} | {} |",
            c[0], c[1], c[2], c[3]
        );
    }
}
