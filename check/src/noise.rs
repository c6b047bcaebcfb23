//! Beyond the book: how many samples per pixel a picture's noise says it was rendered with.
//!
//! For each channel whose noise is plainly visible, the squared difference from the expected
//! level is compared with the variance N samples would give; the N at which the median ratio is
//! the median of χ²₁ (0.455) is the estimate. The median keeps a mistake confined to part of
//! the picture from moving it much.

use crate::chapters::Moments;
use crate::decode::Picture;
use crate::expect::Encoding;
use crate::judge::ROUNDING_VARIANCE;

/// The median of a χ² variable of one degree of freedom.
const CHI2_1_MEDIAN: f64 = 0.454_936;
/// A channel takes part if one sample's spread is at least this many levels.
const VISIBLE: f64 = 20.0;
/// The fewest channels an estimate is made from.
const FEWEST: usize = 50;

/// The estimated samples per pixel, or `None` where too few channels show noise.
#[must_use]
pub fn estimate(picture: &Picture, m: &Moments, encoding: Encoding) -> Option<u32> {
    let scale = f64::from(encoding.maxval) + 0.99;
    let p = encoding.power;
    let ours = f64::from(m.samples.max(1));
    // Each usable channel's squared residual and one sample's variance in levels².
    let mut cells = Vec::new();
    for (i, (mu, var)) in m.mean.iter().zip(&m.raw_variance).enumerate() {
        for k in 0..3 {
            let (mu, var) = (mu[k], var[k]);
            if !(0.01..0.99).contains(&mu) {
                continue;
            }
            let slope = scale * p * libm::pow(mu, p - 1.0);
            let spread2 = slope * slope * var;
            if spread2 < VISIBLE * VISIBLE {
                continue;
            }
            let level = scale * libm::pow(mu, p) - 0.5;
            let r = f64::from(picture.levels[3 * i + k]) - level;
            cells.push((r * r, spread2));
        }
    }
    if cells.len() < FEWEST {
        return None;
    }
    let median_ratio = |n: f64| {
        let mut ratios: Vec<f64> = cells
            .iter()
            .map(|(r2, s2)| r2 / (s2 * (1.0 / n + 1.0 / ours) + 1.0 / 12.0 + ROUNDING_VARIANCE))
            .collect();
        let mid = ratios.len() / 2;
        *ratios.select_nth_unstable_by(mid, f64::total_cmp).1
    };
    // The ratio grows with n: bisect on log n between 1 and 2²⁰ samples.
    if median_ratio(1.0) >= CHI2_1_MEDIAN {
        return Some(1);
    }
    let (mut lo, mut hi) = (0.0f64, 20.0f64);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if median_ratio(mid.exp2()) < CHI2_1_MEDIAN {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(round_nicely(hi.exp2()))
}

/// A count rounded to two significant figures, as "about N" is said.
#[must_use]
pub fn round_nicely(n: f64) -> u32 {
    if n < 10.0 {
        return n.round().max(1.0) as u32;
    }
    let magnitude = libm::pow(10.0, libm::log10(n).floor() - 1.0);
    ((n / magnitude).round() * magnitude) as u32
}
