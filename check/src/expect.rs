//! Beyond the book: the level a learner's file should hold at each pixel, as a distribution.
//!
//! A learner's pixel is the mean m of N samples, gamma-encoded and quantised as the book does,
//! q = int(S · m^p) with S = maxval + 0.99 (255.99 for the book's files). Our render gives the
//! pixel's mean μ and one sample's variance σ² from M samples; m is then about normal with mean
//! μ and variance σ²(1/N + 1/M) (the learner's noise and ours), and the mean and variance of q
//! follow exactly from the normal's tail at each level's threshold:
//! E[q] = Σₖ P(q ≥ k), E[q²] = Σₖ (2k − 1) P(q ≥ k).

use crate::chapters::Moments;

/// How linear colour became the learner's levels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Encoding {
    /// The power applied before quantising: 1 linear, 0.5 gamma 2, 0.25 gamma 2 twice.
    pub power: f64,
    /// `int(256 · c)` without a clamp, so a full channel wraps to 0 (8-bit files only).
    pub wrap: bool,
    /// The file's largest level.
    pub maxval: u32,
}

impl Encoding {
    /// The scale of the quantiser: maxval + 0.99, or 256 for the wrapping mistake.
    fn scale(self) -> f64 {
        if self.wrap {
            256.0
        } else {
            f64::from(self.maxval) + 0.99
        }
    }

    /// The level of a linear channel that is exactly `c`.
    #[must_use]
    pub fn level(self, c: f64) -> f64 {
        let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
        let q = (self.scale() * c.powf(self.power)).floor();
        if self.wrap && q >= 256.0 { q - 256.0 } else { q }
    }
}

/// The expected level of every channel and its variance, top row first, three a pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct Expected {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Mean level of each channel.
    pub mean: Vec<f64>,
    /// Variance of each channel's level.
    pub variance: Vec<f64>,
}

/// The distribution of the learner's levels, for a learner who took `samples` samples per pixel.
#[must_use]
pub fn expected(m: &Moments, encoding: Encoding, samples: u32) -> Expected {
    let n = f64::from(samples.max(1));
    let ours = f64::from(m.samples.max(1));
    let mut mean = Vec::with_capacity(m.mean.len() * 3);
    let mut variance = Vec::with_capacity(m.mean.len() * 3);
    for ((mu, var), raw) in m.mean.iter().zip(&m.variance).zip(&m.raw_variance) {
        for k in 0..3 {
            // The mean level from the learner's noise alone; its spread from both, robustly.
            let (e, _) = level_moments(mu[k], (raw[k] / n).sqrt(), encoding);
            let s2 = var[k] * (1.0 / n + 1.0 / ours);
            let (_, v) = level_moments(mu[k], s2.sqrt(), encoding);
            mean.push(e);
            variance.push(v);
        }
    }
    Expected {
        width: m.width,
        height: m.height,
        mean,
        variance,
    }
}

/// Mean and variance of the level of a channel whose mean colour is normal(mu, sd²).
#[must_use]
pub fn level_moments(mu: f64, sd: f64, encoding: Encoding) -> (f64, f64) {
    if !(sd > 1e-12) {
        return (encoding.level(mu), 0.0);
    }
    let scale = encoding.scale();
    let top = if encoding.wrap {
        256
    } else {
        encoding.maxval
    };
    let level_of = |c: f64| scale * c.clamp(0.0, 1.0).powf(encoding.power);
    let lo = level_of(mu - 8.0 * sd).floor().max(0.0) as u32;
    let hi = (level_of(mu + 8.0 * sd).ceil() as u32).min(top);
    if hi - lo > 1024 {
        return smooth_moments(mu, sd, encoding);
    }
    // Levels up to `lo` are certainly reached: their terms sum to lo and lo².
    let (mut e, mut e2) = (f64::from(lo), f64::from(lo) * f64::from(lo));
    let mut p_top = if hi == top && lo == top { 1.0 } else { 0.0 };
    for k in lo + 1..=hi {
        let threshold = (f64::from(k) / scale).powf(1.0 / encoding.power);
        let p = upper_tail((threshold - mu) / sd);
        e += p;
        e2 += f64::from(2 * k - 1) * p;
        if k == top {
            p_top = p;
        }
    }
    if encoding.wrap {
        // Level 256 is written as 0.
        e -= 256.0 * p_top;
        e2 -= 65536.0 * p_top;
    }
    (e, (e2 - e * e).max(0.0))
}

/// For files of many levels: the level as a continuous quantity, by Gauss–Hermite quadrature,
/// with the quantiser's mean offset of −½ and variance of 1/12.
fn smooth_moments(mu: f64, sd: f64, encoding: Encoding) -> (f64, f64) {
    // Nodes and weights of the 10-point rule for ∫ f(x) exp(−x²) dx.
    const X: [f64; 5] = [0.342_901_327_2, 1.036_610_83, 1.756_683_649, 2.532_731_674, 3.436_159_119];
    const W: [f64; 5] = [0.610_862_634, 0.240_138_611, 0.033_874_394, 0.001_343_646, 0.000_007_64];
    let scale = encoding.scale();
    let f = |x: f64| scale * (mu + std::f64::consts::SQRT_2 * sd * x).clamp(0.0, 1.0).powf(encoding.power);
    let (mut e, mut e2) = (0.0, 0.0);
    for (x, w) in X.iter().zip(W) {
        for y in [f(*x), f(-x)] {
            e += w * y;
            e2 += w * y * y;
        }
    }
    let norm = std::f64::consts::PI.sqrt();
    let (e, e2) = (e / norm, e2 / norm);
    (e - 0.5, (e2 - e * e).max(0.0) + 1.0 / 12.0)
}

/// P(Z > x) for a standard normal Z.
#[must_use]
pub fn upper_tail(x: f64) -> f64 {
    0.5 * erfc(x / std::f64::consts::SQRT_2)
}

/// The complementary error function, by a Chebyshev fit (fractional error below 1.2e-7).
#[must_use]
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BOOK: Encoding = Encoding {
        power: 0.5,
        wrap: false,
        maxval: 255,
    };

    #[test]
    fn the_tail_is_the_normals() {
        assert!((upper_tail(0.0) - 0.5).abs() < 1e-7);
        assert!((upper_tail(1.959_964) - 0.025).abs() < 1e-7);
        assert!((upper_tail(-3.0) - 0.998_650_1).abs() < 1e-7);
    }

    #[test]
    fn a_sure_channel_has_the_books_level() {
        assert_eq!(level_moments(0.25, 0.0, BOOK), (127.0, 0.0));
        assert_eq!(level_moments(1.0, 0.0, BOOK), (255.0, 0.0));
        let wrap = Encoding { wrap: true, ..BOOK };
        assert_eq!(level_moments(1.0, 0.0, wrap), (0.0, 0.0));
        assert_eq!(level_moments(0.25, 0.0, wrap), (128.0, 0.0));
    }

    #[test]
    fn levels_match_a_simulation() {
        // A simple generator: the mean and variance of int(255.99 √m) over many normal draws.
        let (mu, sd) = (0.2, 0.03);
        let mut state = 1u64;
        let mut uniform = || {
            state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let (mut s, mut s2, n) = (0.0, 0.0, 200_000);
        for _ in 0..n {
            let z = (-2.0 * uniform().ln()).sqrt() * (2.0 * std::f64::consts::PI * uniform()).cos();
            let q = BOOK.level(mu + sd * z);
            s += q;
            s2 += q * q;
        }
        let (e, v) = (s / f64::from(n), s2 / f64::from(n) - (s / f64::from(n)).powi(2));
        let (me, mv) = level_moments(mu, sd, BOOK);
        assert!((me - e).abs() < 0.05, "{me} {e}");
        assert!((mv / v - 1.0).abs() < 0.02, "{mv} {v}");
        let (se, sv) = smooth_moments(mu, sd, BOOK);
        assert!((se - e).abs() < 0.2 && (sv / v - 1.0).abs() < 0.05, "{se} {sv}");
    }
}
