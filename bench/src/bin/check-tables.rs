//! Beyond the book: how often `check` names a mistake first (its power) and how often it calls
//! a correct picture of the later editions wrong (its false alarms), measured on renders of the
//! independent C++ program `tests/reference/editions.cc`, at seeds no test uses.
//!
//! `cargo run --release -p weekend-bench --features tables --bin check-tables -- WIDTH [HARD
//! OTHERS POWER [IMAGES]]` (IMAGES as `v4:7,v3:8`: only those) renders at WIDTH (each image's edition's height for it) and the edition's
//! samples (the covers at 10). First each mistake switch on an image it changes, at POWER seeds
//! (20 unless given), in double: told its image, as `--edition` and `--image` tell it, the check
//! must name the mistake first. Then every image in double and in float (`-DREAL_FLOAT`, as the
//! authors' programs are), at HARD seeds (200; 0 stops after the power table) for each edition's
//! cover, glass, defocus and fuzzed metal and OTHERS (50) for the rest: checked with `--samples`
//! only, any verdict but a match of its own image (or one drawing the same picture) is a false
//! alarm. It prints both tables in Markdown, each rate with its exact (Clopper–Pearson) 95 %
//! interval. Needs a C++ compiler (`CXX`, else `c++`).

use check::{Outcome, Request, Scene};
use common::editions::Edition;
use common::editions::picture::height_for;
use common::editions::stage::{Picture, Stage, View, World, all, find};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

/// The false alarms' first seed, and the power runs': apart from every test's.
const ALARM_SEEDS: u64 = 20_001;
const POWER_SEEDS: u64 = 30_001;

/// A mistake switch of the C++ program, where it is shown, and the name the check must give.
const MISTAKES: [(&str, Edition, u32); 30] = [
    // On the acne images, whose float version (`in-float`) must not explain a mistake away.
    ("HEMISPHERE_DIFFUSE", Edition::V3, 7),
    ("LAMBERTIAN_DIFFUSE", Edition::V4, 7),
    ("EARLY_GAMMA", Edition::V4, 8),
    ("ACNE", Edition::V3, 9),
    ("ACNE", Edition::V4, 9),
    ("IN_BALL_DIFFUSE", Edition::V3, 9),
    ("IN_BALL_DIFFUSE", Edition::V4, 10),
    ("HEMISPHERE_DIFFUSE", Edition::V3, 9),
    ("HEMISPHERE_DIFFUSE", Edition::V4, 10),
    ("LAMBERTIAN_DIFFUSE", Edition::V3, 10),
    ("FUZZ_UNIT_VECTOR", Edition::V3, 12),
    ("FUZZ_IN_BALL", Edition::V4, 14),
    ("GLASS_ALWAYS_REFRACTS", Edition::V3, 16),
    ("GLASS_ALWAYS_REFRACTS", Edition::V4, 18),
    ("GLASS_WITH_SCHLICK", Edition::V3, 15),
    ("GLASS_WITH_SCHLICK", Edition::V4, 17),
    ("GLASS_WITHOUT_SCHLICK", Edition::V3, 16),
    ("GLASS_WITHOUT_SCHLICK", Edition::V4, 18),
    ("EARLY_GAMMA", Edition::V3, 7),
    ("EARLY_GAMMA", Edition::V4, 10),
    ("NO_GAMMA", Edition::V3, 11),
    ("NO_GAMMA", Edition::V4, 13),
    ("DOUBLE_GAMMA", Edition::V3, 11),
    ("DOUBLE_GAMMA", Edition::V4, 13),
    ("UPSIDE_DOWN", Edition::V4, 18),
    ("MIRRORED", Edition::V4, 18),
    ("CHANNEL_ORDER", Edition::V4, 13),
    ("WRAP", Edition::V4, 13),
    ("WRONG_ASPECT", Edition::V3, 16),
    ("WRONG_ASPECT", Edition::V4, 18),
];

fn main() {
    const USAGE: &str = "WIDTH [HARD OTHERS POWER [IMAGES]]";
    let args: Vec<String> = std::env::args().skip(1).collect();
    let count = |k: usize, default: u32| {
        args.get(k).map_or(default, |a| {
            a.parse().expect("WIDTH HARD OTHERS POWER: counts")
        })
    };
    let width = count(0, 0);
    assert!(width > 0, "{USAGE}");
    let (hard, others, power) = (count(1, 200), count(2, 50), count(3, 20));
    // IMAGES, as v4:7,v3:8, limits both tables to those images (a rerun after a change).
    let only: Option<Vec<String>> = args
        .get(4)
        .map(|a| a.split(',').map(str::to_owned).collect());
    let chosen = |stage: &Stage| {
        only.as_ref()
            .is_none_or(|o| o.contains(&format!("{}:{}", stage.edition, stage.image)))
    };
    let dir = tempfile::tempdir().expect("a scratch directory");

    println!("### Power, {width} wide, double, {power} seeds each\n");
    println!("| switch | image | size | named first | power (95 % CI) | otherwise |");
    println!("|---|---|---|---|---|---|");
    for (switch, edition, image) in MISTAKES {
        let stage = find(edition, image).expect("a stage of the table");
        if !chosen(stage) {
            continue;
        }
        let define = format!("LEARNER_{switch}");
        let exe = program(dir.path(), &[&define]);
        let name = switch.to_ascii_lowercase().replace('_', "-");
        // The reader says which image it is, as `--edition` and `--image` do: found by itself,
        // a mistake's picture can be another image's (acne is v4's Images 7 and 8).
        let scene = Some(Scene::of_stage(stage));
        // The camera's aspect is the file's only where the height is rounded (160 x 90 is
        // exactly 16:9): that mistake is shown at the nearest narrower width that rounds.
        let width = if switch == "WRONG_ASPECT" {
            (1..width).rev().find(|w| w * 9 % 16 != 0).expect("a width")
        } else {
            width
        };
        let missed = over_seeds(power, POWER_SEEDS, |seed| {
            let o = judge(&exe, stage, width, stage.samples, seed, scene);
            let first = o.explained.first().map(|r| r.mistake.name);
            (o.matches || first != Some(name.as_str())).then(|| {
                if o.matches {
                    "a match".to_owned()
                } else {
                    first.unwrap_or("unexplained").to_owned()
                }
            })
        });
        let named = power - missed.len() as u32;
        let mut otherwise: Vec<String> = missed.clone();
        otherwise.sort();
        otherwise.dedup();
        println!(
            "| `{define}` | {} | {width}x{} | {named} of {power} | {} | {} |",
            stage.name(),
            height_for(stage, width),
            rate(named, power),
            otherwise.join(", ")
        );
    }
    if hard == 0 {
        return;
    }
    println!("### False alarms, {width} wide\n");
    println!(
        "| image | kind | samples | seeds | double: false alarms | rate (95 % CI) | float: false alarms | rate (95 % CI) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let double = program(dir.path(), &[]);
    let float = program(dir.path(), &["REAL_FLOAT"]);
    let mut totals = [(0, 0); 2];
    for stage in all().iter().filter(|s| s.wrong.is_none() && chosen(s)) {
        let kind = kind(stage);
        let samples = match stage.picture {
            Picture::Traced(World::Cover(_)) => Some(10),
            _ => stage.samples,
        };
        let t0 = std::time::Instant::now();
        // Without sampling the program draws the same picture at every seed.
        let seeds = if !stage.sampled() {
            1
        } else if kind == "other" {
            others
        } else {
            hard
        };
        let mut cells = Vec::new();
        for (k, exe) in [&double, &float].into_iter().enumerate() {
            let verdicts = over_seeds(seeds, ALARM_SEEDS, |seed| {
                let o = judge(exe, stage, width, samples, seed, None);
                (!found_and_right(&o, stage))
                    .then(|| format!("seed {seed}: {}", check::report::verdict("x", &o)))
            });
            let alarms = verdicts.len() as u32;
            totals[k].0 += alarms;
            totals[k].1 += seeds;
            cells.push(format!("{alarms}"));
            cells.push(rate(alarms, seeds));
            for v in &verdicts {
                eprintln!("  {} {}: {v}", stage.name(), ["double", "float"][k]);
            }
        }
        println!(
            "| {} | {kind} | {} | {seeds} | {} |",
            stage.name(),
            samples.map_or_else(|| "exact".into(), |n| n.to_string()),
            cells.join(" | ")
        );
        eprintln!("{}: {:.0} s", stage.name(), t0.elapsed().as_secs_f64());
    }
    println!(
        "| all | | | | {} of {} | | {} of {} | |\n",
        totals[0].0, totals[0].1, totals[1].0, totals[1].1
    );
}

/// The stage's kind for the table: the hard ones get the most seeds.
fn kind(stage: &Stage) -> &'static str {
    let world = match stage.picture {
        Picture::Traced(w) => w,
        _ => return "other",
    };
    match world {
        World::Cover(_) => "cover",
        _ if matches!(stage.view, View::Lens { .. }) => "defocus",
        w if w.has_glass() => "glass",
        w if w.fuzzed() => "fuzzed metal",
        _ => "other",
    }
}

/// The C++ program compiled with `-D` each of `defines`.
fn program(dir: &Path, defines: &[&str]) -> PathBuf {
    let exe = dir.join(format!("editions-{}", defines.join("-")));
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/reference/editions.cc");
    let cxx = std::env::var("CXX").unwrap_or_else(|_| "c++".into());
    let status = Command::new(&cxx)
        .args(["-O2", "-ffp-contract=off", "-o"])
        .arg(&exe)
        .args(defines.iter().map(|d| format!("-D{d}")))
        .arg(&src)
        .status()
        .unwrap_or_else(|e| panic!("a C++ compiler ({cxx}): {e}"));
    assert!(status.success(), "compiling {}", src.display());
    exe
}

/// The program's picture of `stage` at `seed`, checked as a reader would with `--samples` (and
/// the image, if `scene`).
fn judge(
    exe: &Path,
    stage: &Stage,
    width: u32,
    samples: Option<u32>,
    seed: u64,
    scene: Option<Scene>,
) -> Outcome {
    let edition = match stage.edition {
        Edition::V3 => "v3",
        Edition::V4 => "v4",
    };
    let out = Command::new(exe)
        .args([edition.to_owned(), stage.image.to_string()])
        .args([width, height_for(stage, width), samples.unwrap_or(1)].map(|n| n.to_string()))
        .arg(seed.to_string())
        .output()
        .expect("the C++ program runs");
    assert!(out.status.success(), "{}", stage.name());
    let picture = check::decode(&out.stdout).expect("the program's PPM");
    let request = Request {
        scene,
        samples,
        ..Request::default()
    };
    check::check(&picture, &request)
}

/// Whether the check found this image (or one drawing the same picture) and called it right.
fn found_and_right(o: &Outcome, stage: &Stage) -> bool {
    o.right()
        && o.scene
            .stage()
            .is_some_and(|s| s == stage || check::later::same_picture(stage).contains(&s))
        && o.scene != Scene::Ch01
}

/// `f` at `count` seeds from `first`, on two threads (the C++ program runs on one); what it
/// returned for the seeds it returned something for.
fn over_seeds(count: u32, first: u64, f: impl Fn(u64) -> Option<String> + Sync) -> Vec<String> {
    let next = AtomicU64::new(0);
    let found = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= u64::from(count) {
                        break;
                    }
                    if let Some(v) = f(first + k) {
                        found.lock().expect("not poisoned").push((k, v));
                    }
                }
            });
        }
    });
    let mut found = found.into_inner().expect("not poisoned");
    found.sort();
    found.into_iter().map(|(_, v)| v).collect()
}

/// "x/n, p % (lo–hi %)" with the exact binomial interval.
fn rate(x: u32, n: u32) -> String {
    let (lo, hi) = clopper_pearson(x, n);
    format!(
        "{:.1} % ({:.1}–{:.1} %)",
        100.0 * f64::from(x) / f64::from(n),
        100.0 * lo,
        100.0 * hi
    )
}

/// The exact 95 % interval of a binomial rate from x of n.
fn clopper_pearson(x: u32, n: u32) -> (f64, f64) {
    // P(X <= k) at p.
    let cdf = |k: u32, p: f64| -> f64 {
        let mut term = (1.0 - p).powi(n as i32);
        let mut sum = term;
        for i in 0..k {
            term *= p / (1.0 - p) * f64::from(n - i) / f64::from(i + 1);
            sum += term;
        }
        sum.min(1.0)
    };
    // Where f, rising with p, crosses `target`, by bisection.
    let solve = |f: &dyn Fn(f64) -> f64, target: f64| {
        let (mut a, mut b) = (0.0, 1.0);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if f(m) < target {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    // lo: P(X >= x) reaches 2.5 %; hi: P(X <= x) falls to 2.5 %.
    let lo = if x == 0 {
        0.0
    } else {
        solve(&|p| 1.0 - cdf(x - 1, p), 0.025)
    };
    let hi = if x == n {
        1.0
    } else {
        solve(&|p| 1.0 - cdf(x, p), 0.975)
    };
    (lo, hi)
}
