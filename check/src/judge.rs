//! Beyond the book: judging a picture against an expected one, with the noise.
//!
//! Noisy pictures (chapter 6 on) are tested three ways, each at a small chance of a false alarm:
//! every noiseless pixel's z-score (the sky, flat colours), every block's (the sum of its pixels' differences over its standard
//! deviation, at two block sizes), and the χ² of all small blocks together, which finds a bias
//! too small for any one block (the exact Lambertian against the book's in-ball diffuse); a
//! block past its limit can be judged again by a closer look at its tail (see `close`). The
//! unsampled chapters 1 to 5 are compared exactly, allowing the one-level differences rounding
//! makes, and a pixel on an edge that rounding put on the other side.

use crate::decode::Picture;
use crate::expect::{Expected, upper_tail};

/// The chance that one test of a correct picture raises a false alarm; the four together stay
/// below 1% (measured: see the book's page "Check your own render").
pub const ALPHA: f64 = 0.002;
/// Small blocks (side, pixels), and large ones.
pub const BLOCKS: [u32; 2] = [4, 16];
/// Variance added to every level: the one-level disagreements that float arithmetic (32-bit in
/// the book's program, 64-bit here) makes at a level's edge.
pub const ROUNDING_VARIANCE: f64 = 0.25;

/// Where a picture differs most.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    /// Leftmost column.
    pub x0: u32,
    /// Topmost row.
    pub y0: u32,
    /// One past the rightmost column.
    pub x1: u32,
    /// One past the bottom row.
    pub y1: u32,
    /// The channel (0 red, 1 green, 2 blue; 3 the luma of a JPEG's blocks).
    pub channel: usize,
    /// The signed z-score, or the level difference for exact comparisons.
    pub z: f64,
}

impl Place {
    /// Where, as the verdict says it.
    #[must_use]
    pub fn describe(&self) -> String {
        let side = if self.z > 0.0 { "lighter" } else { "darker" };
        let ch = ["red", "green", "blue", "luma"][self.channel];
        if self.x1 - self.x0 == 1 && self.y1 - self.y0 == 1 {
            format!(
                "at pixel ({}, {}) from the top left, {ch} {side}",
                self.x0, self.y0
            )
        } else {
            format!(
                "in pixels x {}-{}, y {}-{} from the top left, {ch} {side}",
                self.x0,
                self.x1 - 1,
                self.y0,
                self.y1 - 1
            )
        }
    }
}

/// The outcome of one comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Judgement {
    /// Whether the picture is consistent with the expected one.
    pub pass: bool,
    /// How far it is, for ranking hypotheses: lower explains better.
    pub score: f64,
    /// The figure that decided it, for the verdict line.
    pub figure: String,
    /// Where it differs most.
    pub worst: Place,
}

/// The |z| that `tests` standard normal scores all stay below with probability 1 − `alpha`.
#[must_use]
pub fn sidak(tests: usize, alpha: f64) -> f64 {
    let each = -((-alpha).ln_1p() / tests.max(1) as f64).exp_m1();
    let (mut lo, mut hi) = (0.0, 40.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if 2.0 * upper_tail(mid) > each {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The z-score of each block of `side` × `side` pixels and channel, row-major by block.
#[must_use]
pub fn block_z(picture: &Picture, e: &Expected, side: u32) -> (u32, u32, Vec<[f64; 3]>) {
    let (bw, bh, z, _) = blocks(picture, e, side);
    (bw, bh, z)
}

/// Each block's z-score, and whether its noise is more than rounding's (only those count in
/// the χ² of all blocks: a noiseless block that matches would dilute it).
type Blocks = (u32, u32, Vec<[f64; 3]>, Vec<[bool; 3]>);

fn blocks(picture: &Picture, e: &Expected, side: u32) -> Blocks {
    let (w, h) = (picture.width, picture.height);
    let (bw, bh) = (w.div_ceil(side), h.div_ceil(side));
    let mut sums = vec![[(0.0, 0.0); 3]; (bw * bh) as usize];
    let mut noise = vec![[0.0; 3]; (bw * bh) as usize];
    for y in 0..h {
        for x in 0..w {
            let b = ((y / side) * bw + x / side) as usize;
            let p = 3 * (y * w + x) as usize;
            for k in 0..3 {
                let d = f64::from(picture.levels[p + k]) - e.mean[p + k];
                sums[b][k].0 += d;
                sums[b][k].1 += e.pixel_variance[p + k] + ROUNDING_VARIANCE;
                noise[b][k] += e.variance[p + k];
            }
        }
    }
    let z = sums
        .iter()
        .map(|s| [0, 1, 2].map(|k| s[k].0 / s[k].1.sqrt()))
        .collect();
    let counted = sums
        .iter()
        .zip(&noise)
        .map(|(s, n)| [0, 1, 2].map(|k| n[k] > 0.5 * s[k].1))
        .collect();
    (bw, bh, z, counted)
}

/// A block past its limit in one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flagged {
    /// The block's side in pixels (one of [`BLOCKS`]).
    pub side: u32,
    /// The block's index, row-major among blocks of its side.
    pub block: usize,
    /// The channel.
    pub channel: usize,
    /// Where it is.
    pub place: Place,
}

/// Every block of either size past its limit, in any channel.
#[must_use]
pub fn flagged(picture: &Picture, e: &Expected) -> Vec<Flagged> {
    let (w, h) = (picture.width, picture.height);
    let mut out = Vec::new();
    for side in BLOCKS {
        let (bw, _, z, _) = blocks(picture, e, side);
        let limit = sidak(3 * z.len(), ALPHA);
        for (b, zs) in z.iter().enumerate() {
            for (k, &zk) in zs.iter().enumerate() {
                if zk.abs() >= limit {
                    out.push(Flagged {
                        side,
                        block: b,
                        channel: k,
                        place: block_place(b, bw, side, (w, h), k, zk),
                    });
                }
            }
        }
    }
    out
}

/// Block `b` of a row of `bw` blocks of `side` in an image of `size`, channel `k` at `z`.
fn block_place(b: usize, bw: u32, side: u32, (w, h): (u32, u32), k: usize, z: f64) -> Place {
    let (bx, by) = (b as u32 % bw, b as u32 / bw);
    Place {
        x0: bx * side,
        y0: by * side,
        x1: ((bx + 1) * side).min(w),
        y1: ((by + 1) * side).min(h),
        channel: k,
        z,
    }
}

/// The z-score `given` for block `at` (side, block, channel), or `z`.
fn given_or(given: &[(u32, usize, usize, f64)], at: (u32, usize, usize), z: f64) -> f64 {
    given
        .iter()
        .find(|g| (g.0, g.1, g.2) == at)
        .map_or(z, |g| g.3)
}

/// Judges a sampled picture against the distribution expected of it.
#[must_use]
pub fn judge_noisy(picture: &Picture, e: &Expected) -> Judgement {
    judge_noisy_with(picture, e, &[])
}

/// As [`judge_noisy`], with the z-scores of some blocks given instead (a closer look's): each
/// `(side, block, channel, z)`. The χ² of all blocks keeps the normal model's.
#[must_use]
pub fn judge_noisy_with(
    picture: &Picture,
    e: &Expected,
    given: &[(u32, usize, usize, f64)],
) -> Judgement {
    let (w, h) = (picture.width, picture.height);
    let mut worst = Place {
        x0: 0,
        y0: 0,
        x1: 1,
        y1: 1,
        channel: 0,
        z: 0.0,
    };
    let mut worst_ratio = 0.0;
    let mut failed = Vec::new();
    // Each pixel.
    let pixel_limit = sidak(3 * (w * h) as usize, ALPHA);
    let mut pixel_max = 0.0f64;
    for y in 0..h {
        for x in 0..w {
            let p = 3 * (y * w + x) as usize;
            for k in 0..3 {
                // A noisy pixel is judged in its blocks only: its mean of a few rare bright
                // (or dark) paths has a long tail that a normal threshold takes for a
                // difference (measured: false alarms at 100 spp in chapters 9 and 10).
                let v = e.pixel_variance[p + k];
                if v > ROUNDING_VARIANCE {
                    continue;
                }
                let d = f64::from(picture.levels[p + k]) - e.mean[p + k];
                let z = d / (v + ROUNDING_VARIANCE).sqrt();
                pixel_max = pixel_max.max(z.abs());
                if z.abs() / pixel_limit > worst_ratio {
                    worst_ratio = z.abs() / pixel_limit;
                    worst = Place {
                        x0: x,
                        y0: y,
                        x1: x + 1,
                        y1: y + 1,
                        channel: k,
                        z,
                    };
                }
            }
        }
    }
    if pixel_max >= pixel_limit {
        failed.push((
            pixel_max / pixel_limit,
            format!("a pixel |z| {pixel_max:.1} >= {pixel_limit:.1}"),
        ));
    }
    // Blocks, small and large.
    let mut chi2 = 0.0;
    let mut dof = 0usize;
    let mut block_max = 0.0f64;
    let mut block_limit = 1.0;
    for side in BLOCKS {
        let (bw, _, z, counted) = blocks(picture, e, side);
        let limit = sidak(3 * z.len(), ALPHA);
        for (b, zs) in z.iter().enumerate() {
            for (k, &zk) in zs.iter().enumerate() {
                if side == BLOCKS[0] && counted[b][k] {
                    chi2 += zk * zk;
                    dof += 1;
                }
                let zk = given_or(given, (side, b, k), zk);
                if zk.abs() / limit > worst_ratio {
                    worst_ratio = zk.abs() / limit;
                    worst = block_place(b, bw, side, (w, h), k, zk);
                }
                if zk.abs() / limit > block_max / block_limit {
                    block_max = zk.abs();
                    block_limit = limit;
                }
            }
        }
        let max = z
            .iter()
            .enumerate()
            .flat_map(|(b, zs)| zs.iter().enumerate().map(move |(k, &v)| (b, k, v)))
            .map(|(b, k, v)| given_or(given, (side, b, k), v))
            .fold(0.0f64, |m, v| m.max(v.abs()));
        if max >= limit {
            failed.push((
                max / limit,
                format!("a {side}x{side} block |z| {max:.1} >= {limit:.1}"),
            ));
        }
    }
    // All small blocks together: Wilson–Hilferty's normal approximation of χ².
    let k = dof.max(1) as f64;
    // libm throughout the check, so the page's verdict is the command's to the last digit.
    let wh = (libm::cbrt(chi2 / k) - (1.0 - 2.0 / (9.0 * k))) / (2.0 / (9.0 * k)).sqrt();
    let wh_limit = sidak(1, 2.0 * ALPHA);
    if wh >= wh_limit {
        failed.push((
            wh / wh_limit,
            format!(
                "chi2/dof {:.2} over {dof} blocks (z {wh:.1} >= {wh_limit:.1})",
                chi2 / k
            ),
        ));
    }
    let pass = failed.is_empty();
    let figure = if pass {
        format!(
            "largest block |z| {block_max:.1} < {block_limit:.1}, chi2/dof {:.2}",
            chi2 / k
        )
    } else {
        // The test that failed by the widest margin decided it.
        failed
            .iter()
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|f| f.1.clone())
            .unwrap_or_default()
    };
    Judgement {
        pass,
        score: chi2 / k,
        figure,
        worst,
    }
}

/// Judges an unsampled picture (chapters 1 to 5) against the exact levels expected.
///
/// A channel more than `tolerance` levels off is excused when a neighbouring pixel's expected
/// level is within the tolerance of it: an edge that rounding moved by a pixel.
#[must_use]
pub fn judge_exact(picture: &Picture, e: &Expected, tolerance: f64) -> Judgement {
    let (w, h) = (picture.width as i64, picture.height as i64);
    let mut off_by_one = 0usize;
    let mut off = 0usize;
    let mut score = 0.0;
    let mut worst = Place {
        x0: 0,
        y0: 0,
        x1: 1,
        y1: 1,
        channel: 0,
        z: 0.0,
    };
    for y in 0..h {
        for x in 0..w {
            let p = 3 * (y * w + x) as usize;
            for k in 0..3 {
                let v = f64::from(picture.levels[p + k]);
                let d = v - e.mean[p + k];
                if d.abs() == 0.0 {
                    continue;
                }
                if d.abs() <= tolerance {
                    off_by_one += 1;
                    continue;
                }
                let excused = (-1..=1).any(|dy| {
                    (-1..=1).any(|dx| {
                        let (nx, ny) = (x + dx, y + dy);
                        (0..w).contains(&nx)
                            && (0..h).contains(&ny)
                            && (v - e.mean[3 * (ny * w + nx) as usize + k]).abs() <= tolerance
                    })
                });
                if excused {
                    off_by_one += 1;
                    continue;
                }
                off += 1;
                let over = d.abs() - tolerance;
                score += over * over;
                if d.abs() > worst.z.abs() {
                    worst = Place {
                        x0: x as u32,
                        y0: y as u32,
                        x1: x as u32 + 1,
                        y1: y as u32 + 1,
                        channel: k,
                        z: d,
                    };
                }
            }
        }
    }
    let channels = (3 * w * h) as f64;
    let pass = off == 0;
    let figure = if pass {
        format!("every channel within one level; {off_by_one} off by one")
    } else {
        format!(
            "{off} channels off by more than one level, the largest by {:.0}",
            worst.z.abs()
        )
    };
    Judgement {
        pass,
        // The one-level differences break ties between pictures none differs from by more.
        score: (score + 1e-3 * off_by_one as f64) / channels,
        figure,
        worst,
    }
}
