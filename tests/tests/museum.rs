//! The bug museum: each classic mistake rendered beside its fix on the scene of the chapter that
//! teaches it, both pinned by snapshots, with the error the mistake makes measured.
//!
//! Figures are at 100 × 50 pixels and 32 samples per pixel, seed 1 for both sides; the noise
//! floor is the RMSE between the fix at seeds 1 and 2 (what sampling noise alone gives). Each is
//! also given on 10 × 10 block means (10 × 5 blocks), where noise falls about tenfold and a
//! systematic shift stays: the subtle mistakes are below the noise per pixel but not there.

use common::Color;
use common::bug::{Bug, Exhibit};
use common::render::{RenderSettings, Rendered};
use common::trace::Tracer;
use insta::assert_snapshot;
use weekend_tests::scenes::{
    Scene, ch07, ch08, ch09, ch11, downsample, mean_color, render_scene, rmse,
};
use weekend_tests::summary;

fn scene(bug: Bug) -> Scene {
    match bug {
        Bug::Acne | Bug::NoGamma | Bug::Cos3Diffuse => ch07(),
        Bug::FuzzAbsorbed => ch08(),
        Bug::GlassAttenuation | Bug::NeverReflects | Bug::LeavingSchlick => ch09(),
        Bug::DefocusFromCentre => ch11(),
    }
}

fn settings(seed: u64) -> RenderSettings {
    RenderSettings::new(100, 50).jittered(32).seed(seed)
}

fn show(scene: &Scene, exhibit: Exhibit, seed: u64) -> Rendered {
    let tracer = Tracer {
        acne: exhibit.acne_guard(),
        exhibit: Some(exhibit),
        ..Tracer::BOOK
    };
    render_scene(scene, &tracer, Some(exhibit), &settings(seed))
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
    let scene = scene(bug);
    let (shown, fixed) = (bug.shown(), bug.fixed());
    let b = show(&scene, shown, 1);
    let f = show(&scene, fixed, 1);
    let f2 = show(&scene, fixed, 2);
    let name = format!("{bug:?}");
    assert_snapshot!(
        format!("{name}_bug"),
        summary(&settings(1), &b.image, shown.gamma())
    );
    assert_snapshot!(
        format!("{name}_fix"),
        summary(&settings(1), &f.image, fixed.gamma())
    );
    let error = rmse(&b.image, shown.gamma(), &f.image, fixed.gamma());
    let floor = rmse(&f2.image, fixed.gamma(), &f.image, fixed.gamma());
    let bias = mean_color(&b.image) - mean_color(&f.image);
    let (bb, fb, f2b) = (
        downsample(&b.image, 10),
        downsample(&f.image, 10),
        downsample(&f2.image, 10),
    );
    let block_error = rmse(&bb, shown.gamma(), &fb, fixed.gamma());
    let block_floor = rmse(&f2b, fixed.gamma(), &fb, fixed.gamma());
    eprintln!(
        "{name:>18}: RMSE {error:.4} (noise {floor:.4}); blocks {block_error:.4} (noise \
         {block_floor:.4}); mean bug − fix ({:+.4}, {:+.4}, {:+.4})",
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
    // Only rays leaving glass near its critical angle differ: a small change, measured here
    // and asserted only to be a change.
    assert!(m.error > 0.0);
}

#[test]
fn defocus_from_centre() {
    let m = measure(Bug::DefocusFromCentre);
    assert!(m.error > m.floor && m.block_error > m.block_floor);
}
