//! The bug museum: each classic mistake rendered by the chapter that teaches it, exactly as its
//! program does with `--bug NAME`, beside the same chapter with `--fix NAME`; both are pinned by
//! snapshots and the error the mistake makes is measured.
//!
//! Figures are at 100 × 50 pixels and 32 samples per pixel, seed 1 for both sides; the noise
//! floor is the RMSE between the fix at seeds 1 and 2 (what sampling noise alone gives). Each is
//! also given on 10 × 10 block means (10 × 5 blocks), where noise falls about tenfold and a
//! systematic shift stays: the subtle mistakes are below the noise per pixel but not there.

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
    /// RMSE bug vs fix, per pixel (displayed values).
    error: f64,
    /// RMSE of the fix against itself at another seed.
    floor: f64,
    /// Both on 10 × 10 block means.
    block_error: f64,
    block_floor: f64,
    /// Mean linear colour of the bug minus the fix.
    bias: Color,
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
    let error = rmse(&b, gb, &f, gf);
    let floor = rmse(&f2, gf, &f, gf);
    let bias = mean_color(&b) - mean_color(&f);
    let (bb, fb, f2b) = (downsample(&b, 10), downsample(&f, 10), downsample(&f2, 10));
    let block_error = rmse(&bb, gb, &fb, gf);
    let block_floor = rmse(&f2b, gf, &fb, gf);
    eprintln!(
        "{name:>18}: RMSE {error:.4} (noise {floor:.4}); blocks {block_error:.4} (noise \
         {block_floor:.4}); mean bug − fix ({:+.4}, {:+.4}, {:+.4}); the book is the {book_side}",
        bias.x, bias.y, bias.z
    );
    Measured {
        error,
        floor,
        block_error,
        block_floor,
        bias,
    }
}

#[test]
fn acne() {
    let m = measure(Bug::Acne);
    assert!(m.error > m.floor && m.bias.x < 0.0, "self-hits darken");
}

#[test]
fn no_gamma() {
    let m = measure(Bug::NoGamma);
    // The linear values are the same; only the file is darker (√c > c below 1).
    assert!(m.error > 10.0 * m.floor && m.bias == Color::ZERO);
}

#[test]
fn cos3_diffuse() {
    let m = measure(Bug::Cos3Diffuse);
    assert!(m.block_error > m.block_floor);
}

#[test]
fn fuzz_absorbed() {
    let m = measure(Bug::FuzzAbsorbed);
    assert!(m.block_error > m.block_floor);
    assert!(
        m.bias.x < 0.0,
        "absorbing the dipped rays darkens the metal"
    );
}

#[test]
fn glass_attenuation() {
    let m = measure(Bug::GlassAttenuation);
    assert!(m.error > m.floor && m.bias.z < 0.0 && m.bias.x == 0.0);
}

#[test]
fn never_reflects() {
    let m = measure(Bug::NeverReflects);
    assert!(
        m.error > m.floor && m.bias.x < 0.0,
        "what should reflect is absorbed"
    );
}

#[test]
fn leaving_schlick() {
    let m = measure(Bug::LeavingSchlick);
    // Only rays leaving glass near its critical angle differ: a small change, below the noise
    // at this count (`leaving_schlick_at_more_samples` shows it above).
    assert!(m.error > 0.0);
}

#[test]
fn defocus_from_centre() {
    let m = measure(Bug::DefocusFromCentre);
    assert!(m.error > m.floor && m.block_error > m.block_floor);
}

#[test]
fn leaving_schlick_at_more_samples() {
    // At 32 samples the change hides in the noise; at 512 (about 6 s on 2 cores) it stands out
    // per pixel and on block means.
    let bug = Bug::LeavingSchlick;
    let s = |seed| RenderSettings::new(100, 50).jittered(512).seed(seed);
    let (b, g) = chapter(bug, &flag("bug", bug), &s(1));
    let (f, _) = chapter(bug, &flag("fix", bug), &s(1));
    let (f2, _) = chapter(bug, &flag("fix", bug), &s(2));
    let (bb, fb, f2b) = (downsample(&b, 10), downsample(&f, 10), downsample(&f2, 10));
    let (e, n) = (rmse(&bb, g, &fb, g), rmse(&f2b, g, &fb, g));
    let (error, floor) = (rmse(&b, g, &f, g), rmse(&f2, g, &f, g));
    eprintln!(
        "LeavingSchlick at 512 spp: RMSE {error:.4} (noise {floor:.4}); blocks {e:.4} (noise {n:.4})"
    );
    assert!(error > floor && e > n);
}
