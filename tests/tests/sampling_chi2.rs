//! χ² goodness of fit of every sampler the chapters use, in the manner of Mitsuba 3 and pbrt-v4:
//! equal-solid-angle (or equal-area, equal-volume) cells, expected counts integrated exactly per
//! cell, sparse cells pooled.
//!
//! The level is the file's, not one test's: a right sampler fails any of the fifteen χ² tests
//! below with probability at most [`FAMILY`] (0.1 %, Šidák across them), at any seed and so
//! under any change of random streams. Each test draws 500 000 samples, enough at that level to
//! reject a sampler that loses a tenth of one octant at every seed
//! (`the_test_rejects_a_slightly_wrong_sampler`). The long runs (10 million samples per test,
//! and the short tests at 100 seeds each) are
//! `cargo test --release -p weekend-tests --test all -- sampling_chi2 --ignored`.

use common::Vec3;
use common::book::diffuse::Diffuse;
use common::book::random::{
    PixelRng, pixel_rng, random_in_unit_disk, random_in_unit_sphere, random_unit_vector, uniform,
};
use common::book::sampling::{Sampler, Sampling};
use std::f64::consts::PI;
use weekend_tests::bins::{SphereBins, mass};
use weekend_tests::stats::{Chi2, chi2_test, ks_uniform, sidak};

/// The chance that a right sampler fails any of this file's short χ² tests, whatever the seed.
const FAMILY: f64 = 0.001;
/// The short χ² tests: unit vector, ball, disk, four normals each for the exact Lambertian
/// and the in-ball bounce against its own density, and the spread samplers' six.
const CHI2_TESTS: u32 = 17;
const N_MU: usize = 21;
const N_PHI: usize = 40;
const SAMPLES: u64 = 500_000;
const LONG: u64 = 10_000_000;
/// The seed every short test draws with.
const SEED: u64 = 0xC41;
/// How many seeds the test of the tests runs the short tests at.
const SEEDS: u64 = 100;

/// One short χ² test's level: [`FAMILY`] shared among the [`CHI2_TESTS`] by Šidák.
fn level() -> f64 {
    sidak(FAMILY, CHI2_TESTS)
}

/// The normals the diffuse samplers are tested about: the axes and two oblique directions.
fn normals() -> [Vec3; 4] {
    [
        Vec3::new(0.0, 0.0, 1.0),
        Vec3::new(-1.0, 0.0, 0.0),
        Vec3::new(1.0, 2.0, 3.0).normalize(),
        Vec3::new(-0.3, -0.9, 0.1).normalize(),
    ]
}

fn rng(k: u64) -> PixelRng {
    pixel_rng(SEED, k)
}

/// χ² of `diffuse` directions about `normal` against the band mass `mass`.
fn diffuse_chi2(diffuse: Diffuse, normal: Vec3, n: u64, mass: fn(f64, f64) -> f64) -> Chi2 {
    diffuse_chi2_at(SEED, diffuse, normal, n, mass)
}

/// [`diffuse_chi2`] drawing with `seed`.
fn diffuse_chi2_at(
    seed: u64,
    diffuse: Diffuse,
    normal: Vec3,
    n: u64,
    mass: fn(f64, f64) -> f64,
) -> Chi2 {
    let mut rng = pixel_rng(seed, normal.x.to_bits() ^ n);
    let mut bins = SphereBins::new(normal, N_MU, N_PHI);
    for _ in 0..n {
        bins.add(diffuse.direction(normal, &mut rng));
    }
    chi2_test(&bins.counts, &bins.expected(mass))
}

fn unit_vector_chi2(n: u64) -> Chi2 {
    let mut rng = rng(1);
    let mut bins = SphereBins::new(Vec3::new(0.0, 0.0, 1.0), N_MU, N_PHI);
    for _ in 0..n {
        bins.add(random_unit_vector(&mut rng));
    }
    chi2_test(&bins.counts, &bins.expected(mass::uniform))
}

/// The unit ball in cells of equal volume: 10 shells of equal r³ times the sphere's cells.
fn ball_chi2(n: u64) -> Chi2 {
    let mut rng = rng(2);
    ball_cells_chi2((0..n).map(|_| random_in_unit_sphere(&mut rng)))
}

/// χ² of `points` against the uniform law in the unit ball, in cells of equal volume: 10 shells
/// of equal r³ times the sphere's 11 × 20 cells. A point outside lands in an extra cell that
/// expects nothing.
fn ball_cells_chi2(points: impl Iterator<Item = Vec3>) -> Chi2 {
    const SHELLS: usize = 10;
    let shape = SphereBins::new(Vec3::new(0.0, 0.0, 1.0), 11, 20);
    let cells = SHELLS * shape.counts.len();
    let mut counts = vec![0u64; cells + 1];
    let mut n = 0u64;
    for p in points {
        let r3 = p.length_squared().powf(1.5);
        let shell = ((r3 * SHELLS as f64) as usize).min(SHELLS - 1);
        // The centre has no direction: count it in any cell of its (innermost) shell.
        let cell = if p == Vec3::ZERO { 0 } else { shape.cell(p) };
        counts[if r3 >= 1.0 {
            cells
        } else {
            shell * shape.counts.len() + cell
        }] += 1;
        n += 1;
    }
    let mut expected = vec![n as f64 / cells as f64; cells];
    expected.push(0.0);
    chi2_test(&counts, &expected)
}

/// The unit disk in cells of equal area: 10 rings of equal r² times 24 sectors. A point off the
/// z = 0 plane lands in an extra cell that expects nothing.
fn disk_chi2(n: u64) -> Chi2 {
    let mut rng = rng(3);
    disk_cells_chi2((0..n).map(|_| random_in_unit_disk(&mut rng)))
}

/// χ² of `points` against the uniform law on the unit disk (z = 0), in cells of equal area:
/// 10 rings of equal r² times 24 sectors. A point off the disk lands in an extra cell that
/// expects nothing.
fn disk_cells_chi2(points: impl Iterator<Item = Vec3>) -> Chi2 {
    const RINGS: usize = 10;
    const SECTORS: usize = 24;
    let mut counts = vec![0u64; RINGS * SECTORS + 1];
    let mut n = 0u64;
    for p in points {
        let r2 = p.length_squared();
        let cell = if p.z != 0.0 || r2 >= 1.0 {
            RINGS * SECTORS
        } else {
            let ring = ((r2 * RINGS as f64) as usize).min(RINGS - 1);
            let phi = p.y.atan2(p.x) + PI;
            let sector = ((phi / (2.0 * PI) * SECTORS as f64) as usize).min(SECTORS - 1);
            ring * SECTORS + sector
        };
        counts[cell] += 1;
        n += 1;
    }
    let mut expected = vec![n as f64 / (RINGS * SECTORS) as f64; RINGS * SECTORS];
    expected.push(0.0);
    chi2_test(&counts, &expected)
}

/// χ² of `points` against the uniform law on [0, 1)², in 16 × 16 cells.
fn square_cells_chi2(points: impl Iterator<Item = (f64, f64)>) -> Chi2 {
    const SIDE: usize = 16;
    let mut counts = vec![0u64; SIDE * SIDE];
    let mut n = 0u64;
    for (x, y) in points {
        let cell = |t: f64| ((t * SIDE as f64) as usize).min(SIDE - 1);
        counts[cell(y) * SIDE + cell(x)] += 1;
        n += 1;
    }
    chi2_test(&counts, &vec![n as f64 / (SIDE * SIDE) as f64; SIDE * SIDE])
}

fn assert_fits(what: &str, r: &Chi2, level: f64) {
    eprintln!(
        "{what}: χ² = {:.1} on {} dof, p = {:.3e}",
        r.statistic, r.dof, r.p_value
    );
    assert_eq!(r.impossible, 0, "{what}: samples where the density is 0");
    assert!(
        r.p_value > level,
        "{what}: rejected at level {level:.2e}: {r:?}"
    );
}

#[test]
fn random_unit_vector_is_uniform_on_the_sphere() {
    assert_fits("unit vector", &unit_vector_chi2(SAMPLES), level());
}

#[test]
fn random_in_unit_sphere_is_uniform_in_the_ball() {
    assert_fits("unit ball", &ball_chi2(SAMPLES), level());
}

#[test]
fn random_in_unit_disk_is_uniform_in_the_disk() {
    assert_fits("unit disk", &disk_chi2(SAMPLES), level());
}

#[test]
fn exact_lambertian_follows_cos_theta_over_pi() {
    for n in normals() {
        let r = diffuse_chi2(Diffuse::Lambertian, n, SAMPLES, mass::cosine);
        assert_fits(&format!("Lambertian about {n:?}"), &r, level());
    }
}

#[test]
fn books_in_ball_diffuse_is_not_lambertian_but_follows_cos_cubed() {
    let level = level();
    for n in normals() {
        // Against Lambert's law it fails, overwhelmingly (the known failure of the book).
        let wrong = diffuse_chi2(Diffuse::InBall, n, SAMPLES, mass::cosine);
        eprintln!(
            "in-ball vs cos θ/π about {n:?}: χ² = {:.0} on {} dof, p = {:.1e}",
            wrong.statistic, wrong.dof, wrong.p_value
        );
        assert!(
            wrong.p_value < level,
            "in-ball passed as Lambertian: {wrong:?}"
        );
        // Against its own density, (2/π)cos³θ, it passes.
        let own = diffuse_chi2(Diffuse::InBall, n, SAMPLES, mass::cos_cubed);
        assert_fits(&format!("in-ball vs (2/π)cos³θ about {n:?}"), &own, level);
    }
}

/// χ² of a uniform sphere sampler that drops the fraction `loss` of the directions in the
/// positive octant, drawing with `seed`.
fn octant_loss_chi2(seed: u64, loss: f64, n: u64) -> Chi2 {
    let mut rng = pixel_rng(seed, 4);
    let mut bins = SphereBins::new(Vec3::new(0.0, 0.0, 1.0), N_MU, N_PHI);
    while bins.total < n {
        let d = random_unit_vector(&mut rng);
        if d.x > 0.0 && d.y > 0.0 && d.z > 0.0 && uniform(&mut rng) < loss {
            continue;
        }
        bins.add(d);
    }
    chi2_test(&bins.counts, &bins.expected(mass::uniform))
}

/// Pixels the spread samplers' tests draw, each scrambling its own points.
const PIXELS: u64 = 50_000;
/// Samples a pixel in those tests, and the one whose points are tested.
const SPREAD: u32 = 16;
const TESTED: u32 = 5;

/// The pixel offset, the lens point and the first bounce's ball point of sample [`TESTED`] of
/// [`SPREAD`] in each of [`PIXELS`] pixels, every pixel its own generator (or, if `shared`, all
/// one pixel's).
fn spread_points(sampling: Sampling, shared: bool) -> Vec<((f64, f64), Vec3, Vec3)> {
    (0..PIXELS)
        .map(|k| {
            let mut sampler = Sampler::new(pixel_rng(SEED, if shared { 0 } else { k }));
            let mut tested = None;
            for s in 0..SPREAD {
                let offset = sampling.offset(s, &mut sampler);
                let lens = sampler.lens_point();
                let along = sampler
                    .first_bounce_direction()
                    .expect("a spread sample's first bounce");
                let ball = Diffuse::InBall.offset_along(along, &mut sampler.rng);
                // Once a sample: later bounces draw from the generator, as the book's do.
                assert_eq!(sampler.first_bounce_direction(), None);
                if s == TESTED {
                    tested = Some((offset, lens, ball));
                }
            }
            tested.expect("drawn")
        })
        .collect()
}

#[test]
fn spread_samplers_are_uniform_over_their_scramblings() {
    // A pixel's spread points are too even to fail a χ² test of their own: what must be
    // uniform is one sample's point over the pixels' independent scramblings. Sobol's point,
    // and either sampler's lens and first-bounce points, over the pixel, the disk and the ball;
    // a stratified sample's point within its own cell of the 4 × 4 strata.
    let (sobol, strata) = (
        spread_points(Sampling::Sobol { samples: SPREAD }, false),
        spread_points(Sampling::Stratified { samples: SPREAD }, false),
    );
    let (col, row) = (f64::from(TESTED % 4), f64::from(TESTED / 4));
    let within = |(x, y): (f64, f64)| (4.0 * x - col, 4.0 * y - row);
    for (what, r) in [
        ("Sobol pixel", square_cells_chi2(sobol.iter().map(|p| p.0))),
        ("Sobol lens", disk_cells_chi2(sobol.iter().map(|p| p.1))),
        ("Sobol bounce", ball_cells_chi2(sobol.iter().map(|p| p.2))),
        (
            "strata pixel",
            square_cells_chi2(strata.iter().map(|p| within(p.0))),
        ),
        ("strata lens", disk_cells_chi2(strata.iter().map(|p| p.1))),
        ("strata bounce", ball_cells_chi2(strata.iter().map(|p| p.2))),
    ] {
        assert_fits(what, &r, level());
    }
    // Its power: every pixel scrambling alike is one point set, rejected at once.
    let alike = spread_points(Sampling::Sobol { samples: SPREAD }, true);
    let r = square_cells_chi2(alike.iter().map(|p| p.0));
    assert!(r.p_value < level(), "one scrambling passed: {r:?}");
    let r = ball_cells_chi2(alike.iter().map(|p| p.2));
    assert!(r.p_value < level(), "one scrambling's bounce passed: {r:?}");
    // The book's sampling has no spread point: its first bounce draws from the generator.
    let mut book = Sampler::new(pixel_rng(SEED, 0));
    let _ = Sampling::Jittered { samples: SPREAD }.offset(0, &mut book);
    assert_eq!(book.first_bounce_direction(), None);
}

/// The seeds the power test draws its wrong sampler at.
const POWER_SEEDS: u64 = 5;

#[test]
fn the_test_rejects_a_slightly_wrong_sampler() {
    // A uniform sphere sampler that loses 10 % of the directions in one octant must fail at the
    // short tests' level at every one of five seeds, so the tests see more than the gross cos³
    // error. Its χ² was 1306 to 1458 on 839 dof, against a limit near 1000, at each of 100 seeds
    // (the test of the tests below): out of reach of chance. A 3 % loss passes the short test at
    // all 100; the test of the tests sees it.
    for k in 0..POWER_SEEDS {
        let r = octant_loss_chi2(SEED + k, 0.1, SAMPLES);
        eprintln!(
            "10% octant loss at seed {}: χ² = {:.1} on {} dof, p = {:.2e}",
            SEED + k,
            r.statistic,
            r.dof,
            r.p_value
        );
        assert!(r.p_value < level(), "missed at seed {}: {r:?}", SEED + k);
    }
    // And a sample below the horizon of a hemisphere density fails at once.
    let mut bins = SphereBins::new(Vec3::new(0.0, 0.0, 1.0), N_MU, N_PHI);
    bins.add(Vec3::new(0.0, 0.0, -1.0));
    let r = chi2_test(&bins.counts, &bins.expected(mass::cosine));
    assert_eq!((r.impossible, r.p_value), (1, 0.0));
}

#[test]
#[ignore = "long: 10 million samples per test (about a minute in release)"]
fn long_run_of_every_sampler() {
    let level = level();
    assert_fits("unit vector", &unit_vector_chi2(LONG), level);
    assert_fits("unit ball", &ball_chi2(LONG), level);
    assert_fits("unit disk", &disk_chi2(LONG), level);
    for n in normals() {
        let r = diffuse_chi2(Diffuse::Lambertian, n, LONG, mass::cosine);
        assert_fits(&format!("Lambertian about {n:?}"), &r, level);
        let r = diffuse_chi2(Diffuse::InBall, n, LONG, mass::cos_cubed);
        assert_fits(&format!("in-ball vs cos³ about {n:?}"), &r, level);
    }
}

/// The Kolmogorov–Smirnov test of `p_values` against the uniform law they follow if every test
/// behind them drew from the density it was tested against.
fn p_values_uniform(what: &str, p_values: &[f64]) -> f64 {
    let (gap, p) = ks_uniform(p_values);
    let below = |x: f64| p_values.iter().filter(|&&v| v < x).count();
    eprintln!(
        "{what}: {} p-values, Kolmogorov–Smirnov D = {gap:.4}, p = {p:.2e}; {} below 0.01, {} below 0.0025",
        p_values.len(),
        below(0.01),
        below(0.0025)
    );
    p
}

#[test]
#[ignore = "long: the short diffuse tests at 100 seeds (about a minute in release)"]
fn the_short_tests_p_values_are_uniform_over_seeds() {
    // One short test at one seed is one draw: at its level it rejects a right sampler now and then
    // (0.1 % across the file's tests), and a change of stream draws anew. Its p-values over many
    // seeds tell a chance rejection from a pattern: uniform for a right sampler, leaning to 0 for
    // a wrong one, even one too slightly wrong for most single short tests to see. The three
    // Kolmogorov–Smirnov tests share the file's level.
    let ks_level = sidak(FAMILY, 3);
    for (diffuse, mass) in [
        (Diffuse::InBall, mass::cos_cubed as fn(f64, f64) -> f64),
        (Diffuse::Lambertian, mass::cosine),
    ] {
        let p_values: Vec<f64> = (0..SEEDS)
            .flat_map(|k| normals().map(move |n| (k, n)))
            .map(|(k, n)| diffuse_chi2_at(SEED + k, diffuse, n, SAMPLES, mass).p_value)
            .collect();
        let p = p_values_uniform(&format!("{diffuse:?}"), &p_values);
        assert!(p > ks_level, "{diffuse:?}: p-values not uniform over seeds");
    }
    // The short test's power over the seeds: a 10 % octant loss rejected at all 100, a 3 % loss
    // at none (when last run), though its p-values lean: the Kolmogorov–Smirnov test sees that.
    let rejected = |loss: f64| {
        let p: Vec<f64> = (0..SEEDS)
            .map(|k| octant_loss_chi2(SEED + k, loss, SAMPLES).p_value)
            .collect();
        let n = p.iter().filter(|&&v| v < level()).count();
        eprintln!("{loss} octant loss: the short test rejects {n} of {SEEDS} seeds");
        (n, p)
    };
    assert_eq!(
        rejected(0.1).0,
        SEEDS as usize,
        "a 10% loss missed at some seed"
    );
    let (_, leaning) = rejected(0.03);
    let p = p_values_uniform("3% octant loss", &leaning);
    assert!(p < ks_level, "the test of the tests missed a 3% loss");
}
