//! The bug museum: each classic mistake rendered by the chapter that teaches it, exactly as its
//! program does with `--bug NAME`, beside the same chapter with `--fix NAME`; both are pinned by
//! snapshots and the error the mistake makes is measured.
//!
//! Figures are at 100 × 50 pixels and 32 samples per pixel. Both sides are pinned at seed 1; the
//! error is measured between renders with independent random numbers, the bug at seed 1 against
//! the fix at seed 2, and the noise floor the same way, the fix at seed 1 against the fix at
//! seed 2 (what sampling noise alone gives). Comparing bug and fix at one seed would share their
//! random numbers, cancel part of the noise and set the difference against a floor measured
//! without that help. Each is also given on 10 × 10 block means (10 × 5 blocks), where noise
//! falls about tenfold and a systematic shift stays: the subtle mistakes are below the noise per
//! pixel but not there. RMSE is taken on the displayed (gamma-encoded) values, the bias on the
//! linear ones.

use clap::ValueEnum;
use clap::{Args, Command, FromArgMatches};
use common::Color;
use common::book::diffuse::Diffuse;
use common::book::image::{Gamma, Image};
use common::museum::bug::Bug;
use common::museum::flag::BugArgs;
use common::plumbing::render::RenderSettings;
use insta::assert_snapshot;
use weekend_tests::scenes::{downsample, mean_color, rmse};
use weekend_tests::summary;

fn settings(seed: u64) -> RenderSettings {
    RenderSettings::new(100, 50).jittered(32).seed(seed)
}

/// The bug-museum flags as chapter `C`'s program parses them from `args`.
fn flags<const C: u32>(args: &[String]) -> BugArgs<C> {
    let cmd = BugArgs::<C>::augment_args(Command::new("chapter"));
    let matches = cmd
        .try_get_matches_from(std::iter::once("chapter".to_owned()).chain(args.iter().cloned()))
        .unwrap_or_else(|e| panic!("chapter {C} refuses {args:?}: {e}"));
    BugArgs::from_arg_matches(&matches).expect("flags")
}

/// What the program of the chapter that teaches `bug` renders with the flags `args` (none,
/// `--bug NAME` or `--fix NAME`), and the gamma it writes the file with: the calls its `main`
/// makes.
fn chapter(bug: Bug, args: &[String], s: &RenderSettings) -> (Image, Gamma) {
    match bug.chapter() {
        7 => {
            let f = flags::<7>(args);
            let r = ch07_diffuse::render_diffuse(Diffuse::InBall, s, f.exhibit);
            (r.image, f.gamma())
        }
        8 => {
            let f = flags::<8>(args);
            (ch08_metal::render_metal(s, f.exhibit).image, f.gamma())
        }
        9 => {
            let f = flags::<9>(args);
            (
                ch09_dielectric::render_dielectric(s, f.exhibit).image,
                f.gamma(),
            )
        }
        11 => {
            let f = flags::<11>(args);
            (ch11_defocus::render_defocus(s, f.exhibit).image, f.gamma())
        }
        c => unreachable!("no exhibit in chapter {c}"),
    }
}

/// The flag `--bug` or `--fix` naming `bug`, as typed on the command line.
fn flag(which: &str, bug: Bug) -> Vec<String> {
    let name = bug
        .to_possible_value()
        .expect("named")
        .get_name()
        .to_owned();
    vec![format!("--{which}"), name]
}

/// What an exhibit measured.
struct Measured {
    /// RMSE of the bug at seed 1 against the fix at seed 2, per pixel (displayed values).
    error: f64,
    /// RMSE of the fix at seed 1 against the fix at seed 2: independent renders, like `error`.
    floor: f64,
    /// Both on 10 × 10 block means.
    block_error: f64,
    block_floor: f64,
    /// Mean linear colour of the bug minus the fix.
    bias: Color,
    /// The standard error of `bias`, from the pixels' differences (each pixel draws its own
    /// stream, so the pixels are independent).
    bias_se: Color,
}

fn measure(bug: Bug) -> Measured {
    let (b, gb) = chapter(bug, &flag("bug", bug), &settings(1));
    let (f, gf) = chapter(bug, &flag("fix", bug), &settings(1));
    let (f2, _) = chapter(bug, &flag("fix", bug), &settings(2));
    // One side of every exhibit is the chapter as the book has it, with no flag at all: the
    // mistake where the book makes it, else the fix.
    let (book, gbook) = chapter(bug, &[], &settings(1));
    let book_side = match bug {
        Bug::Cos3Diffuse | Bug::FuzzAbsorbed | Bug::LeavingSchlick => "bug",
        _ => "fix",
    };
    let (same, other) = if book_side == "bug" {
        (&b, &f)
    } else {
        (&f, &b)
    };
    assert!(
        *same == book && gbook == Gamma::Two,
        "{bug:?}: the {book_side} is not the book"
    );
    assert!(
        *other != book || bug == Bug::NoGamma,
        "{bug:?}: both sides are the book"
    );
    let name = format!("{bug:?}");
    assert_snapshot!(format!("{name}_bug"), summary(&settings(1), &b, gb));
    assert_snapshot!(format!("{name}_fix"), summary(&settings(1), &f, gf));
    // Each pair of renders is independent: the bug and the fix differ in seed as the two fixes do.
    let error = rmse(&b, gb, &f2, gf);
    let floor = rmse(&f, gf, &f2, gf);
    let bias = mean_color(&b) - mean_color(&f);
    let n = b.pixels().len() as f64;
    let spread = b
        .pixels()
        .iter()
        .zip(f.pixels())
        .fold(Color::ZERO, |s, (&x, &y)| {
            let d = x - y - bias;
            s + Color::new(d.x * d.x, d.y * d.y, d.z * d.z)
        });
    let bias_se = Color::new(
        (spread.x / (n - 1.0) / n).sqrt(),
        (spread.y / (n - 1.0) / n).sqrt(),
        (spread.z / (n - 1.0) / n).sqrt(),
    );
    let (bb, fb, f2b) = (downsample(&b, 10), downsample(&f, 10), downsample(&f2, 10));
    let block_error = rmse(&bb, gb, &f2b, gf);
    let block_floor = rmse(&fb, gf, &f2b, gf);
    let m = Measured {
        error,
        floor,
        block_error,
        block_floor,
        bias,
        bias_se,
    };
    eprintln!("{name:>18}: {}; the book is the {book_side}", m.figures());
    m
}

impl Measured {
    /// The figures as the book's pages and the README quote them: a test pins each line, so a
    /// change that moves one fails here before it leaves a page wrong.
    fn figures(&self) -> String {
        let Measured {
            error,
            floor,
            block_error,
            block_floor,
            bias,
            ..
        } = self;
        format!(
            "RMSE {error:.4} (noise {floor:.4}); blocks {block_error:.4} (noise {block_floor:.4}); \
             mean bug − fix ({:+.4}, {:+.4}, {:+.4})",
            bias.x, bias.y, bias.z
        )
    }
}

#[test]
fn acne() {
    let m = measure(Bug::Acne);
    assert_eq!(
        m.figures(),
        "RMSE 0.0419 (noise 0.0169); blocks 0.0345 (noise 0.0016); mean bug − fix (-0.0194, -0.0250, -0.0332)"
    );
    assert!(m.error > m.floor && m.bias.x < 0.0, "self-hits darken");
}

#[test]
fn no_gamma() {
    let m = measure(Bug::NoGamma);
    assert_eq!(
        m.figures(),
        "RMSE 0.1840 (noise 0.0169); blocks 0.1836 (noise 0.0016); mean bug − fix (+0.0000, +0.0000, +0.0000)"
    );
    // The linear values are the same; only the file is darker (√c > c below 1).
    assert!(m.error > 10.0 * m.floor && m.bias == Color::ZERO);
}

#[test]
fn cos3_diffuse() {
    let m = measure(Bug::Cos3Diffuse);
    assert_eq!(
        m.figures(),
        "RMSE 0.0229 (noise 0.0176); blocks 0.0121 (noise 0.0015); mean bug − fix (-0.0054, -0.0033, -0.0000)"
    );
    assert!(m.block_error > m.block_floor);
    // The lobe crowds towards the normal; under this sky, whose blue is 1 everywhere while red
    // and green fall towards the zenith by 1/2 and 3/10 per unit of t, that darkens red and
    // green in about the ratio 5 : 3 and leaves blue nearly alone.
    let ratio = m.bias.x / m.bias.y;
    assert!(
        m.bias.x < 0.0 && (ratio - 5.0 / 3.0).abs() < 0.2,
        "ratio {ratio}"
    );
    // Blue within its noise: a chance failure at 5 standard errors is 6e-7 at any seed.
    assert!(
        m.bias.z.abs() < 5.0 * m.bias_se.z && 5.0 * m.bias_se.z < m.bias.y.abs(),
        "blue {:+.5} ± {:.5}, green {:+.5}",
        m.bias.z,
        m.bias_se.z,
        m.bias.y
    );
}

#[test]
fn fuzz_absorbed() {
    let m = measure(Bug::FuzzAbsorbed);
    assert_eq!(
        m.figures(),
        "RMSE 0.0331 (noise 0.0254); blocks 0.0140 (noise 0.0022); mean bug − fix (-0.0110, -0.0096, -0.0025)"
    );
    assert!(m.block_error > m.block_floor);
    assert!(
        m.bias.x < 0.0,
        "absorbing the dipped rays darkens the metal"
    );
}

#[test]
fn glass_attenuation() {
    let m = measure(Bug::GlassAttenuation);
    assert_eq!(
        m.figures(),
        "RMSE 0.1907 (noise 0.0327); blocks 0.1562 (noise 0.0026); mean bug − fix (+0.0000, +0.0000, -0.1104)"
    );
    assert!(m.error > m.floor && m.bias.z < 0.0 && m.bias.x == 0.0);
}

#[test]
fn never_reflects() {
    let m = measure(Bug::NeverReflects);
    assert_eq!(
        m.figures(),
        "RMSE 0.1242 (noise 0.0327); blocks 0.0521 (noise 0.0026); mean bug − fix (-0.0201, -0.0262, -0.0161)"
    );
    assert!(
        m.error > m.floor && m.bias.x < 0.0,
        "what should reflect is absorbed"
    );
}

#[test]
fn leaving_schlick() {
    let m = measure(Bug::LeavingSchlick);
    assert_eq!(
        m.figures(),
        "RMSE 0.0347 (noise 0.0340); blocks 0.0030 (noise 0.0031); mean bug − fix (+0.0004, +0.0004, +0.0000)"
    );
    // Only rays leaving glass near its critical angle differ: a small change, no more than the
    // noise at this count (`leaving_schlick_at_more_samples` shows it above).
    assert!(m.error > 0.0);
}

#[test]
fn defocus_from_centre() {
    let m = measure(Bug::DefocusFromCentre);
    assert_eq!(
        m.figures(),
        "RMSE 0.1470 (noise 0.0325); blocks 0.1178 (noise 0.0026); mean bug − fix (+0.0061, +0.0118, -0.0112)"
    );
    assert!(m.error > m.floor && m.block_error > m.block_floor);
}

#[test]
fn leaving_schlick_at_more_samples() {
    // At 32 samples the change is lost in the noise; at 512 (about 6 s on 2 cores) it stands out
    // per pixel and on block means.
    let bug = Bug::LeavingSchlick;
    let s = |seed| RenderSettings::new(100, 50).jittered(512).seed(seed);
    let (b, g) = chapter(bug, &flag("bug", bug), &s(1));
    let (f, _) = chapter(bug, &flag("fix", bug), &s(1));
    let (f2, _) = chapter(bug, &flag("fix", bug), &s(2));
    let (bb, fb, f2b) = (downsample(&b, 10), downsample(&f, 10), downsample(&f2, 10));
    let (e, n) = (rmse(&bb, g, &f2b, g), rmse(&fb, g, &f2b, g));
    let (error, floor) = (rmse(&b, g, &f2, g), rmse(&f, g, &f2, g));
    let figures = format!("RMSE {error:.4} (noise {floor:.4}); blocks {e:.4} (noise {n:.4})");
    eprintln!("LeavingSchlick at 512 spp: {figures}");
    assert!(error > floor && e > n);
    assert_eq!(
        figures,
        "RMSE 0.0139 (noise 0.0082); blocks 0.0014 (noise 0.0008)"
    );
}
