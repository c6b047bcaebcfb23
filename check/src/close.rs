//! Beyond the book: a closer look at a block past its limit, where the normal model of a
//! block's noise fails.
//!
//! A block's z-score takes the sum of its pixels' differences as normal. At a few samples a
//! pixel of sky seen through glass is sky in most samples and a diffuse sphere in a few, so
//! the sum of a block's levels has a long dark tail, and a correct picture passes the normal
//! limit far more often than the limit says (2016's cover at 10 spp: 2 % of the author's
//! pictures, every one a block of blue, darker). And every picture is judged against one
//! render of ours, whose own noise is the same offset in a block for all of them.
//!
//! So a block past its limit is drawn again: each of its pixels [`GROUPS`] times as a learner's
//! program draws it, with fresh samples. How far out in its own tail the picture's sum is, is
//! read from those levels themselves by the empirical saddlepoint (Davison and Hinkley, 1988),
//! as the normal deviate as far out (Barndorff-Nielsen's r*), and held to the same limit. A
//! real difference moves the block's mean, which no tail explains: it stays past its limit.

use crate::decode::Picture;
use crate::expect::Expected;
use crate::judge::{self, Judgement, ROUNDING_VARIANCE};

/// The most blocks looked at closer. A correct picture has one past its limit, rarely two; a
/// picture with many is different, and looking closer cannot change that.
pub const MOST_BLOCKS: usize = 8;
/// Each pixel of a block is drawn this many times as the learner's program draws it: enough
/// for the tilted tails the saddlepoint reads at a block's limit (measured: 128 and 512 give
/// the same verdicts on the author's 150 covers).
pub const GROUPS: u32 = 256;
/// The most samples a closer look draws in all; fewer groups a pixel beyond it.
pub const MOST_SAMPLES: u64 = 1 << 23;
/// The fewest groups a pixel, whatever the cost.
pub const FEWEST_GROUPS: u32 = 64;

/// Judges a noisy picture as [`judge::judge_noisy`] does, then, if only blocks failed it and
/// not too many, each such block again by its drawn levels. `draw(pixels, groups)` gives the
/// learner's levels at each pixel ((x, y) from the top left) `groups` times, per channel.
pub fn judge_closer<F>(picture: &Picture, e: &Expected, samples: u32, draw: F) -> Judgement
where
    F: FnOnce(&[(u32, u32)], u32) -> Vec<[Vec<f64>; 3]>,
{
    let plain = judge::judge_noisy(picture, e);
    if plain.pass {
        return plain;
    }
    let flagged = judge::flagged(picture, e);
    let cleared: Vec<_> = flagged
        .iter()
        .map(|f| (f.side, f.block, f.channel, 0.0))
        .collect();
    // Failed by a pixel or the χ² of all blocks too: no closer look at blocks can pass it.
    if flagged.is_empty()
        || flagged.len() > MOST_BLOCKS
        || !judge::judge_noisy_with(picture, e, &cleared).pass
    {
        return plain;
    }
    let mut pixels: Vec<(u32, u32)> = flagged
        .iter()
        .flat_map(|f| {
            let p = f.place;
            (p.y0..p.y1).flat_map(move |y| (p.x0..p.x1).map(move |x| (x, y)))
        })
        .collect();
    pixels.sort_unstable();
    pixels.dedup();
    let per_group = u64::from(samples.max(1)) * pixels.len() as u64;
    let groups = u32::try_from(MOST_SAMPLES / per_group.max(1))
        .unwrap_or(GROUPS)
        .clamp(FEWEST_GROUPS, GROUPS);
    let levels = draw(&pixels, groups);
    let w = picture.width as usize;
    let given: Vec<_> = flagged
        .iter()
        .map(|f| {
            let p = f.place;
            let k = f.channel;
            let (mut draws, mut observed) = (Vec::new(), Vec::new());
            for (at, &(x, y)) in pixels.iter().enumerate() {
                if (p.x0..p.x1).contains(&x) && (p.y0..p.y1).contains(&y) {
                    draws.push(levels[at][k].as_slice());
                    observed.push(f64::from(
                        picture.levels[3 * (y as usize * w + x as usize) + k],
                    ));
                }
            }
            let rounding = ROUNDING_VARIANCE * observed.len() as f64;
            (f.side, f.block, k, deviate(&draws, &observed, rounding))
        })
        .collect();
    let mut closer = judge::judge_noisy_with(picture, e, &given);
    let mut places: Vec<(u32, usize)> = flagged.iter().map(|f| (f.side, f.block)).collect();
    places.dedup();
    closer.figure += &format!(
        "; {} block{} looked at closer",
        places.len(),
        if places.len() == 1 { "" } else { "s" }
    );
    closer
}

/// The normal deviate as far out in its tail as `observed`'s sum is in the distribution of a
/// sum of one level from each pixel (its `draws` and its observed level, equally likely), plus
/// a normal of variance `extra` and the noise of the draws' own means.
#[must_use]
pub fn deviate(draws: &[&[f64]], observed: &[f64], extra: f64) -> f64 {
    // Each pixel's own level is counted among its draws, as a Monte Carlo test counts the
    // observation among its simulations: a path rarer than the draws could show (a level
    // beyond all of them) is then a chance of one in their count, not an impossibility.
    let pooled: Vec<Vec<f64>> = draws
        .iter()
        .zip(observed)
        .map(|(d, &o)| d.iter().copied().chain([o]).collect())
        .collect();
    let means: Vec<f64> = pooled.iter().map(|d| mean(d)).collect();
    let centred: Vec<Vec<f64>> = pooled
        .iter()
        .zip(&means)
        .map(|(d, m)| d.iter().map(|l| l - m).collect())
        .collect();
    let sum: f64 = observed.iter().zip(&means).map(|(o, m)| o - m).sum();
    // The means are estimated from the draws: their noise is the learner's over the count.
    let normal = extra
        + centred
            .iter()
            .map(|c| mean_of(c, |x| x * x) / c.len().max(1) as f64)
            .sum::<f64>();
    let cgf = Cgf {
        centred: &centred,
        normal,
    };
    let (_, _, v0) = cgf.at(0.0);
    if v0 <= 0.0 {
        return if sum == 0.0 {
            0.0
        } else {
            sum.signum() * f64::INFINITY
        };
    }
    let t = cgf.solve(sum);
    let (k, _, v) = cgf.at(t);
    let w = t.signum() * (2.0 * (t * sum - k)).max(0.0).sqrt();
    let u = t * v.sqrt();
    // Near the middle r* divides small by small; the normal holds there.
    if w.abs() < 0.5 {
        return sum / v0.sqrt();
    }
    w + (u / w).ln() / w
}

/// The cumulant generating function of a sum of one drawn level from each pixel plus a normal.
struct Cgf<'a> {
    centred: &'a [Vec<f64>],
    normal: f64,
}

impl Cgf<'_> {
    /// K(t), K′(t) and K″(t).
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let (mut k, mut k1, mut k2) = (0.5 * self.normal * t * t, self.normal * t, self.normal);
        for c in self.centred {
            // Weights e^{t x} taken relative to the largest, so no exponent overflows.
            let top = c.iter().fold(f64::NEG_INFINITY, |m, &x| m.max(t * x));
            let (mut s0, mut s1, mut s2) = (0.0, 0.0, 0.0);
            for &x in c {
                let e = (t * x - top).exp();
                s0 += e;
                s1 += e * x;
                s2 += e * x * x;
            }
            let m1 = s1 / s0;
            k += top + (s0 / c.len() as f64).ln();
            k1 += m1;
            k2 += s2 / s0 - m1 * m1;
        }
        (k, k1, k2)
    }

    /// The saddlepoint: the t with K′(t) = `sum`. K′ increases, so Newton's steps are kept
    /// within a bracket that bisection narrows where a step would leave it.
    fn solve(&self, sum: f64) -> f64 {
        let (mut lo, mut hi) = (-1.0, 1.0);
        while self.at(lo).1 > sum {
            lo *= 2.0;
        }
        while self.at(hi).1 < sum {
            hi *= 2.0;
        }
        let mut t = 0.0;
        for _ in 0..100 {
            let (_, k1, k2) = self.at(t);
            let off = k1 - sum;
            if off.abs() <= 1e-10 * (1.0 + sum.abs()) {
                break;
            }
            if off < 0.0 {
                lo = t;
            } else {
                hi = t;
            }
            let step = t - off / k2;
            t = if step > lo && step < hi {
                step
            } else {
                0.5 * (lo + hi)
            };
        }
        t
    }
}

fn mean(x: &[f64]) -> f64 {
    mean_of(x, |v| v)
}

fn mean_of(x: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    x.iter().map(|&v| f(v)).sum::<f64>() / x.len().max(1) as f64
}
