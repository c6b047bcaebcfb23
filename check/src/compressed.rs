//! Beyond the book: judging a JPEG. Its compression is not noise: it moves every pixel, most
//! of all the colour at edges, and keeps each block's brightness. A JPEG is judged by what
//! survives: the mean luma of each whole 16x16 block of its grid, each allowed the shift that
//! compression at the file's quantiser step can give it, as measured on renders (not the
//! book's pictures) compressed at seven qualities with and without chroma subsampling by
//! `weekend-bench --features jpeg-rule`: book/src/check.md has the table.

use crate::decode::{Jpeg, Picture};
use crate::expect::Expected;
use crate::judge::{ALPHA, Judgement, Place, ROUNDING_VARIANCE, sidak};

/// The side of the blocks judged: a 4:2:0 file's unit of luma and chroma.
pub const SIDE: u32 = 16;

/// JFIF's luma weights of red, green and blue: the brightness the blocks are judged by.
pub const LUMA: [f64; 3] = [0.299, 0.587, 0.114];

/// A little more than the most, in levels, that compression moved a whole block's mean luma
/// in the rule's measurement: a block farther off than this and its noise differs.
#[must_use]
pub fn allowance(jpeg: Jpeg) -> f64 {
    let step = f64::from(jpeg.steps[0]);
    // Measured (the most of 13344 blocks a step): 0.48 to 2.27 levels at full chroma (luma DC
    // steps 1 to 16), 1.9 to 2.7 with the chroma subsampled, where colours clipped at an edge
    // move the luma too; at most three quarters of the allowance.
    let (base, per_step) = if jpeg.subsampled {
        (2.6, 0.07)
    } else {
        (0.5, 0.15)
    };
    1.25 * (base + per_step * step)
}

/// The standard deviation, in levels, of the shift compression gives a whole block's mean
/// luma (the rule's measurement: 0.10 to 0.35 at full chroma, 0.17 to 0.40 subsampled).
#[must_use]
pub fn compression_sd(jpeg: Jpeg, pixels: u32) -> f64 {
    let step = f64::from(jpeg.steps[0]);
    // A DC step q moves an 8x8 block's mean by up to q/16, uniformly; and every pixel of the
    // block is rounded, in a way shared by pixels of one colour (the floor at q = 1).
    let blocks = f64::from(pixels) / 64.0;
    let dc = step / (16.0 * 3f64.sqrt());
    (0.1f64.powi(2) + 1.6 * dc * dc / blocks).sqrt()
}

/// Judges a JPEG against the distribution expected of the picture it was compressed from.
#[must_use]
pub fn judge_compressed(picture: &Picture, e: &Expected, jpeg: Jpeg) -> Judgement {
    let (w, h) = (picture.width, picture.height);
    // Whole blocks only; an image smaller than one is a single block of its own size.
    let side_x = if w >= SIDE { SIDE } else { w };
    let side_y = if h >= SIDE { SIDE } else { h };
    let (bw, bh) = (w / side_x, h / side_y);
    let n = f64::from(side_x * side_y);
    let allowed = allowance(jpeg);
    let limit = sidak((bw * bh) as usize, ALPHA);
    let mut worst = Place {
        x0: 0,
        y0: 0,
        x1: side_x,
        y1: side_y,
        channel: 3,
        z: 0.0,
    };
    let (mut sum, mut off) = (0.0, 0.0f64);
    for by in 0..bh {
        for bx in 0..bw {
            let (mut d, mut var) = (0.0, 0.0);
            for y in by * side_y..(by + 1) * side_y {
                for x in bx * side_x..(bx + 1) * side_x {
                    let p = 3 * (y * w + x) as usize;
                    let mut sd = 0.0;
                    for (k, weight) in LUMA.iter().enumerate() {
                        d += weight * (f64::from(picture.levels[p + k]) - e.mean[p + k]);
                        // The channels of a path are correlated: their deviations add.
                        sd += weight * (e.variance[p + k] + ROUNDING_VARIANCE).sqrt();
                    }
                    var += sd * sd;
                }
            }
            let d = d / n;
            let sd = (var / (n * n) + compression_sd(jpeg, side_x * side_y).powi(2)).sqrt();
            // Beyond what compression can move, in standard deviations of the rest.
            let z = (d.abs() - allowed).max(0.0) / sd;
            sum += z * z;
            if z > off {
                off = z;
                worst = Place {
                    x0: bx * side_x,
                    y0: by * side_y,
                    x1: (bx + 1) * side_x,
                    y1: (by + 1) * side_y,
                    channel: 3,
                    z: d.signum() * z,
                };
            }
        }
    }
    let blocks = f64::from(bw * bh);
    Judgement {
        pass: off < limit,
        score: sum / blocks,
        figure: format!(
            "a JPEG, judged by what survives compression: the luma of {} 16x16 blocks, each allowed {allowed:.1} levels for the file's quantiser step {}; the largest |z| past that {off:.1} {} {limit:.1}",
            bw * bh,
            jpeg.steps[0],
            if off < limit { "<" } else { ">=" }
        ),
        worst,
    }
}
