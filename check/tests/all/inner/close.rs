use check::close::*;
use check::decode::Picture;
use check::expect::Expected;
use check::judge::{self};

/// The exact upper tail of a binomial count, P(X ≥ k).
fn binomial_at_least(n: u64, p: f64, k: u64) -> f64 {
    let mut term = (1.0 - p).powi(n as i32);
    let mut cdf = 0.0;
    for i in 0..k {
        cdf += term;
        term *= (n - i) as f64 / (i + 1) as f64 * p / (1.0 - p);
    }
    1.0 - cdf
}

/// A block of 16 pixels, each a dark path with chance 1 in 20 and bright otherwise, as
/// sky past glass is: the normal model calls a count of 8 dark far past a block's limit
/// (about 5), the exact tail does not, and the saddlepoint on the drawn levels agrees
/// with the exact tail, not with the normal.
#[test]
fn a_rare_dark_path_is_judged_by_its_tail_not_the_normal() {
    // Each pixel's 200 equally likely levels: 10 at −10 and the rest at 0.
    let pixel: Vec<f64> = (0..200).map(|i| if i < 10 { -10.0 } else { 0.0 }).collect();
    let draws: Vec<&[f64]> = (0..16).map(|_| pixel.as_slice()).collect();
    let dark = 8;
    let observed: Vec<f64> = (0..16)
        .map(|i| if i < dark { -10.0 } else { 0.0 })
        .collect();
    // The normal model's z: the sum's mean −8, its variance 16 · 100 · 0.05 · 0.95.
    let z_normal = (-10.0 * dark as f64 + 8.0) / (16.0 * 100.0 * 0.05 * 0.95f64).sqrt();
    let exact = binomial_at_least(16, 0.05, dark as u64);
    let exact_z = check::judge::sidak(1, 2.0 * exact);
    let r = deviate(&draws, &observed, 1e-9);
    assert!(z_normal < -8.0, "the normal calls it far out: {z_normal}");
    assert!(exact_z < 5.2, "the exact tail does not: {exact_z}");
    // A lattice's sum read as continuous: within half a deviate of the exact.
    assert!(
        (r.abs() - exact_z).abs() < 0.5,
        "r* {r} against exact {exact_z}"
    );
    assert!(r < 0.0, "darker");
}

/// A level beyond every draw (a path rarer than the draws could show) is a chance of one
/// in their count, not an impossibility: one pixel far past its draws is no alarm, while
/// the same distance spread over every pixel (a changed picture) is far past any limit.
#[test]
fn a_path_the_draws_missed_is_rare_not_impossible() {
    let pixel: Vec<f64> = (0..256).map(|i| f64::from(i % 5)).collect();
    let draws: Vec<&[f64]> = (0..16).map(|_| pixel.as_slice()).collect();
    let mut observed = vec![2.0; 16];
    observed[5] = 60.0;
    let missed = deviate(&draws, &observed, 4.0);
    assert!(missed.abs() < 4.0, "one missed path: {missed}");
    let shifted = vec![2.0 + 58.0 / 16.0; 16];
    let moved = deviate(&draws, &shifted, 4.0);
    assert!(moved > 6.0, "a moved mean: {moved}");
}

/// A picture of 64 × 64 whose every level is 250, or 200 for a rare dark path (1 in 20),
/// each pixel's expected mean and variance exactly those, and its draws in exact
/// proportion; `block` gives the levels of the 16 pixels at x 20–23, y 20–23.
fn skewed(block: &dyn Fn(usize) -> u16) -> (Picture, Expected, Vec<[Vec<f64>; 3]>) {
    let (w, h) = (64u32, 64u32);
    let mean = 0.95 * 250.0 + 0.05 * 200.0;
    let variance = 0.05 * 0.95 * 50.0 * 50.0;
    let mut levels = Vec::new();
    let mut k = 0;
    for y in 0..h {
        for x in 0..w {
            let l = if (20..24).contains(&x) && (20..24).contains(&y) {
                k += 1;
                block(k - 1)
            } else if (y * w + x) % 20 == 0 {
                200
            } else {
                250
            };
            levels.extend([l; 3]);
        }
    }
    let n = (3 * w * h) as usize;
    let picture = Picture {
        width: w,
        height: h,
        maxval: 255,
        levels,
        past_maxval: 0,
        jpeg: None,
    };
    let e = Expected {
        width: w,
        height: h,
        mean: vec![mean; n],
        variance: vec![variance; n],
        pixel_variance: vec![variance; n],
        samples: 10,
        maxval: 255,
    };
    let pixel: Vec<f64> = (0..256)
        .map(|i| if i < 13 { 200.0 } else { 250.0 })
        .collect();
    let draws = (0..(w * h) as usize)
        .map(|_| [pixel.clone(), pixel.clone(), pixel.clone()])
        .collect();
    (picture, e, draws)
}

/// Six rare dark paths in one block of 16 pixels (a chance of about 1 in 13,000, as the
/// exact tail has it) is past the normal model's limit; the closer look passes it, and it
/// draws only that block's pixels.
#[test]
fn a_block_rare_only_to_the_normal_passes_at_a_closer_look() {
    let (picture, e, draws) = skewed(&|k| if k < 6 { 200 } else { 250 });
    let plain = judge::judge_noisy(&picture, &e);
    assert!(!plain.pass, "the normal model calls it: {}", plain.figure);
    let mut asked = 0;
    let closer = judge_closer(&picture, &e, 10, |pixels, groups| {
        assert_eq!(groups, GROUPS);
        asked = pixels.len();
        pixels
            .iter()
            .map(|&(x, y)| draws[(y * 64 + x) as usize].clone())
            .collect()
    });
    assert!(closer.pass, "{}", closer.figure);
    assert!(
        closer.figure.contains("1 block looked at closer"),
        "{}",
        closer.figure
    );
    assert_eq!(asked, 16);
}

/// A block moved far enough that no count of dark paths explains it (every pixel 215: 11
/// of 16 dark, a chance of about 10⁻¹¹) stays past its limit at the closer look.
#[test]
fn a_block_that_differs_fails_at_a_closer_look_too() {
    let (picture, e, draws) = skewed(&|_| 215);
    let closer = judge_closer(&picture, &e, 10, |pixels, _| {
        pixels
            .iter()
            .map(|&(x, y)| draws[(y * 64 + x) as usize].clone())
            .collect()
    });
    assert!(!closer.pass, "{}", closer.figure);
    assert!(
        closer.figure.contains("looked at closer"),
        "{}",
        closer.figure
    );
}

/// With no skew the closer look is the normal's z: levels spread evenly about their mean.
#[test]
fn a_symmetric_spread_gives_the_normal_z() {
    let pixel: Vec<f64> = (0..210).map(|i| f64::from(i % 21) - 10.0).collect();
    let draws: Vec<&[f64]> = (0..64).map(|_| pixel.as_slice()).collect();
    let var: f64 = pixel.iter().map(|x| x * x).sum::<f64>() / 210.0;
    let observed = vec![-1.0; 64];
    let z = -64.0 / (64.0 * var * (1.0 + 1.0 / 210.0)).sqrt();
    let r = deviate(&draws, &observed, 0.0);
    assert!((r - z).abs() < 0.05 * z.abs(), "r* {r}, normal {z}");
}
