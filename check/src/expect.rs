//! Beyond the book: the level a learner's file should hold at each pixel, as a distribution.
//!
//! A learner's pixel is the mean m of N samples, gamma-encoded and quantised as the book does,
//! q = int(S · m^p) with S = maxval + 0.99 (255.99 for the book's files). Our render gives the
//! pixel's mean μ and one sample's variance σ² from M samples; m is then about normal with mean
//! μ and variance σ²(1/N + 1/M) (the learner's noise and ours), and the mean and variance of q
//! follow exactly from the normal's tail at each level's threshold:
//! E[q] = Σₖ P(q ≥ k), E[q²] = Σₖ (2k − 1) P(q ≥ k).

use crate::chapters::Moments;

/// A channel at least this is full, for the wrapping mistake: the sky's blue, (1 − t) + t, is 1
/// to within rounding in either program.
const FULL: f64 = 1.0 - 1e-6;

/// How linear colour became the learner's levels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Encoding {
    /// The power applied before quantising: 1 linear, 0.5 gamma 2, 0.25 gamma 2 twice.
    pub power: f64,
    /// `int(256 · c)` without a clamp, so a full channel wraps to 0 (8-bit files only).
    pub wrap: bool,
    /// The file's largest level.
    pub maxval: u32,
    /// The quantiser.
    pub quantiser: Quantiser,
}

/// How a gamma-encoded channel c in [0, 1] becomes a level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Quantiser {
    /// 2016's `int(255.99 · c)`: maxval + 0.99.
    #[default]
    Book,
    /// The later editions' first images, `int(255.999 · c)`: maxval + 0.999.
    Fine,
    /// The later editions' `int(256 · clamp(c, 0, 0.999))`: maxval + 1, at most maxval.
    Clamped,
}

impl Encoding {
    /// The scale of the quantiser: maxval + 0.99 (or the editions' own), or 256 for the
    /// wrapping mistake.
    fn scale(self) -> f64 {
        let m = f64::from(self.maxval);
        match (self.wrap, self.quantiser) {
            (true, _) => 256.0,
            (false, Quantiser::Book) => m + 0.99,
            (false, Quantiser::Fine) => m + 0.999,
            (false, Quantiser::Clamped) => m + 1.0,
        }
    }

    /// The level of a full channel short of the scale: its fraction (0.99 for the book's).
    fn full_fraction(self) -> f64 {
        let s = self.scale();
        if self.wrap {
            s - s.floor()
        } else {
            s - s.floor().min(f64::from(self.maxval))
        }
    }

    /// `c` raised to the encoding's power. The book's two powers by their own operations: a
    /// square root is `powf(0.5)` to the bit (IEEE's correctly rounded root; the C library's
    /// `pow` and the `libm` of WebAssembly return it too) at a fraction of the cost, and the
    /// expected levels call this tens of times a channel.
    #[must_use]
    pub fn curve(self, c: f64) -> f64 {
        match self.power {
            1.0 => c,
            // Plus zero: `pow` takes −0 to +0, the root keeps its sign.
            0.5 => c.sqrt() + 0.0,
            p => libm::pow(c, p),
        }
    }

    /// The level of a linear channel that is exactly `c`.
    #[must_use]
    pub fn level(self, c: f64) -> f64 {
        let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
        // A channel full to rounding (the sky's blue is 1 ± an ulp) wraps in the learner's too.
        if self.wrap && c >= FULL {
            return 0.0;
        }
        let q = (self.scale() * self.curve(c)).floor();
        if self.wrap && q >= 256.0 {
            q - 256.0
        } else if self.wrap {
            q
        } else {
            q.min(f64::from(self.maxval))
        }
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
    /// Variance of each channel's level allowing a path of full contrast (black, or as bright as
    /// the sky) that our samples had a chance of 1 in their count to miss: for the test of single pixels, where one such path
    /// decides.
    pub pixel_variance: Vec<f64>,
    /// The learner's samples per pixel these describe.
    pub samples: u32,
    /// The file's largest level.
    pub maxval: u32,
}

/// The distribution of the learner's levels, for a learner who took `samples` samples per pixel.
#[must_use]
pub fn expected(m: &Moments, encoding: Encoding, samples: u32) -> Expected {
    distribution(m, encoding, samples, true)
}

/// As [`expected`], with the mean levels measured where `m` has them in groups of `samples`
/// (made with `encoding`'s levels, as the check's renders of the book's encoding are): exact in
/// expectation whatever the distribution of the samples. The variances stay the model's (the
/// measured ones, of a few groups a pixel, only made them noisier: raising each to at least its
/// measured value lowered the power and removed no false alarm).
#[must_use]
pub fn expected_measured(m: &Moments, encoding: Encoding, samples: u32) -> Expected {
    let mut e = expected(m, encoding, samples);
    if let Some(g) = m
        .grouped
        .as_ref()
        .filter(|g| g.samples == samples && g.groups > 0)
    {
        e.mean = g.mean.iter().flatten().copied().collect();
    }
    e
}

/// The learner's mean levels as [`expected`] gives them, with `noise`'s variances: half the
/// work, for a hypothesis judged in another picture's noise.
#[must_use]
pub fn expected_in(m: &Moments, encoding: Encoding, samples: u32, noise: &Expected) -> Expected {
    Expected {
        variance: noise.variance.clone(),
        pixel_variance: noise.pixel_variance.clone(),
        ..distribution(m, encoding, samples, false)
    }
}

/// The mean levels, and with `spread` their variances (else 0).
fn distribution(m: &Moments, encoding: Encoding, samples: u32, spread: bool) -> Expected {
    use rayon::prelude::*;
    let n = f64::from(samples.max(1));
    let ours = f64::from(m.samples.max(1));
    let both = 1.0 / n + 1.0 / ours;
    let per_pixel: Vec<[(f64, f64, f64); 3]> = m
        .mean
        .par_iter()
        .zip(&m.variance)
        .zip(&m.raw_variance)
        .map(|((mu, var), raw)| {
            [0, 1, 2].map(|k| {
                // The mean level from the learner's noise alone, less the bias our mean's own
                // noise puts into it through the curve of gamma (a second-order correction:
                // twice the level at the learner's noise less the level at both); its spread
                // from both, robustly.
                let (e_n, _) = level_moments(mu[k], (raw[k] / n).sqrt(), encoding);
                let sd_both = (raw[k] * both).sqrt();
                let (e_both, v_both) = level_moments(mu[k], sd_both, encoding);
                let e = 2.0 * e_n - e_both;
                if !spread {
                    return (e, 0.0, 0.0);
                }
                // The same spread gives the same moments: each computed once.
                let again = |sd: f64, known: (f64, f64)| {
                    if sd.to_bits() == known.0.to_bits() {
                        known.1
                    } else {
                        level_moments(mu[k], sd, encoding).1
                    }
                };
                let sd = (var[k] * both).sqrt();
                let v = again(sd, (sd_both, v_both));
                let rare = if m.samples > 1 {
                    // A path as bright as the sky or as dark as black.
                    mu[k].max(1.0 - mu[k]).clamp(0.0, 1.0).powi(2) / ours
                } else {
                    0.0
                };
                let vp = again((var[k].max(rare) * both).sqrt(), (sd, v));
                (e, v, vp)
            })
        })
        .collect();
    let flat = |f: fn(&(f64, f64, f64)) -> f64| -> Vec<f64> {
        per_pixel.iter().flat_map(|p| p.iter().map(f)).collect()
    };
    Expected {
        width: m.width,
        height: m.height,
        mean: flat(|t| t.0),
        variance: flat(|t| t.1),
        pixel_variance: flat(|t| t.2),
        samples,
        maxval: encoding.maxval,
    }
}

/// Mean and variance of the level of a channel whose mean colour is normal(mu, sd²).
#[must_use]
pub fn level_moments(mu: f64, sd: f64, encoding: Encoding) -> (f64, f64) {
    // Also a NaN spread: no noise to speak of.
    if sd.is_nan() || sd <= 1e-12 {
        return (encoding.level(mu), 0.0);
    }
    let scale = encoding.scale();
    let top = if encoding.wrap { 256 } else { encoding.maxval };
    let level_of = |c: f64| scale * encoding.curve(c.clamp(0.0, 1.0));
    let lo = (level_of(mu - 6.0 * sd).floor().max(0.0) as u32).min(top);
    let hi = (level_of(mu + 6.0 * sd).ceil() as u32).min(top);
    // Spread over many levels, the quantiser is as good as continuous (its error in the mean
    // falls like exp(-2π²σ²) with the spread σ in levels).
    if hi - lo > 24 {
        return smooth_moments(mu, sd, encoding);
    }
    let threshold = |k: u32| {
        let x = f64::from(k) / scale;
        match encoding.power {
            1.0 => x,
            0.5 => x * x,
            0.25 => (x * x) * (x * x),
            p => libm::pow(x, 1.0 / p),
        }
    };
    // Levels up to `lo` are certainly reached: their terms sum to lo and lo².
    let (mut e, mut e2) = (f64::from(lo), f64::from(lo) * f64::from(lo));
    let mut p_top = if hi == top && lo == top { 1.0 } else { 0.0 };
    for k in lo + 1..=hi {
        let t = if encoding.wrap && k == 256 {
            FULL
        } else {
            threshold(k)
        };
        let p = upper_tail((t - mu) / sd);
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

/// For a spread over many levels: the level as a continuous quantity, by Gauss–Hermite
/// quadrature, less the quantiser's mean fraction (½ inside, 0 where the channel is clamped to
/// black, 0.99 where to full) and plus its variance of 1/12 inside.
pub fn smooth_moments(mu: f64, sd: f64, encoding: Encoding) -> (f64, f64) {
    // Nodes and weights of the 20-point rule for ∫ f(x) exp(−x²) dx, positive half.
    const X: [f64; 10] = [
        0.245_340_708_300_901_3,
        0.737_473_728_545_393_8,
        1.234_076_215_395_323,
        1.738_537_712_116_586,
        2.254_974_002_089_276,
        2.788_806_058_428_131,
        3.347_854_567_383_216,
        3.944_764_040_115_625,
        4.603_682_449_550_744,
        5.387_480_890_011_233,
    ];
    const W: [f64; 10] = [
        4.622_436_696_006_1e-1,
        2.866_755_053_628_3e-1,
        1.090_172_060_200_2e-1,
        2.481_052_088_746_4e-2,
        3.243_773_342_238e-3,
        2.283_386_360_163_5e-4,
        7.802_556_478_532e-6,
        1.086_069_370_769e-7,
        4.399_340_992_273e-10,
        2.229_393_645_534e-13,
    ];
    let scale = encoding.scale();
    let f = |x: f64| {
        let c = (mu + std::f64::consts::SQRT_2 * sd * x).clamp(0.0, 1.0);
        scale * encoding.curve(c)
    };
    let (mut e, mut e2) = (0.0, 0.0);
    for (x, w) in X.iter().zip(W) {
        for y in [f(*x), f(-x)] {
            e += w * y;
            e2 += w * y * y;
        }
    }
    let norm = std::f64::consts::PI.sqrt();
    let (e, e2) = (e / norm, e2 / norm);
    let black = 1.0 - upper_tail(-mu / sd);
    let full = upper_tail((if encoding.wrap { FULL } else { 1.0 } - mu) / sd);
    let inside = (1.0 - black - full).max(0.0);
    let fraction = 0.5 * inside + encoding.full_fraction() * full;
    let (mut mean, var) = (e - fraction, (e2 - e * e).max(0.0) + inside / 12.0);
    if encoding.wrap {
        // A full channel is written as 0.
        mean -= 256.0 * full;
        return (mean, var + 65536.0 * full * (1.0 - full));
    }
    (mean, var)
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
    let r = t * libm::exp(poly);
    if x >= 0.0 { r } else { 2.0 - r }
}
