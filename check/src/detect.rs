//! Beyond the book: which chapter's picture an image is closest to, from a coarse look.
//!
//! Every scene is rendered small (one pixel for each block of the image, a few samples each) and
//! compared with the image's block means; the nearest scenes are then checked in full.

use crate::chapters::{self, Moments, Variant};
use crate::decode::Picture;
use crate::expect::Encoding;
use crate::kept;
use crate::mistake::Change;
use crate::run::{SEED, book_encoding};
use crate::scene::Scene;
use common::plumbing::render::RenderSettings;
use std::sync::Arc;

/// About how many blocks the coarse look compares.
const BLOCKS: u32 = 1200;
/// Samples per pixel of the coarse renders.
const SAMPLES: u32 = 8;

/// Every scene with its distance from `picture` (mean squared difference of block means, in
/// levels of 255), nearest first.
#[must_use]
pub fn nearest(picture: &Picture, among: Option<&[Scene]>) -> Vec<(Scene, f64)> {
    let (w, h) = (picture.width, picture.height);
    let f = (f64::from(w) * f64::from(h) / f64::from(BLOCKS))
        .sqrt()
        .ceil()
        .max(1.0) as u32;
    let (sw, sh) = (w.div_ceil(f), h.div_ceil(f));
    // The image's block means, in levels of 255.
    let to_255 = 255.0 / f64::from(picture.maxval);
    let mut means = vec![[0.0f64; 3]; (sw * sh) as usize];
    let mut counts = vec![0u32; (sw * sh) as usize];
    for y in 0..h {
        for x in 0..w {
            let b = ((y / f) * sw + x / f) as usize;
            counts[b] += 1;
            for (k, m) in means[b].iter_mut().enumerate() {
                *m += f64::from(picture.level(x, y, k)) * to_255;
            }
        }
    }
    for (m, n) in means.iter_mut().zip(&counts) {
        *m = m.map(|v| v / f64::from(*n));
    }
    // The distance of a coarse render's moments from the picture's block means, the part of it
    // our own noise adds, and whether the nearest reading was through a mistake.
    let distance = |m: &Moments, scene: Scene| -> (Reading, f64) {
        let enc = Encoding {
            maxval: 255,
            ..book_encoding(scene, 255)
        };
        // The nearest of the picture as drawn and as the image-level mistakes change it, so
        // an upside-down or channel-swapped picture is still found.
        let levels: Vec<[f64; 3]> = m.mean.iter().map(|c| c.map(|v| enc.level(v))).collect();
        let (mut d, mut mistaken) = (f64::MAX, false);
        for (rows, cols) in [(false, false), (true, false), (false, true)] {
            for order in [
                [0, 1, 2],
                [2, 1, 0],
                [0, 2, 1],
                [1, 0, 2],
                [1, 2, 0],
                [2, 0, 1],
            ] {
                let mut sum = 0.0;
                for y in 0..sh {
                    for x in 0..sw {
                        let sy = if rows { sh - 1 - y } else { y };
                        let sx = if cols { sw - 1 - x } else { x };
                        let ours = levels[(sy * sw + sx) as usize];
                        let theirs = means[(y * sw + x) as usize];
                        sum += (0..3)
                            .map(|k| (ours[order[k]] - theirs[k]).powi(2))
                            .sum::<f64>();
                    }
                }
                if sum < d {
                    (d, mistaken) = (sum, rows || cols || order != [0, 1, 2]);
                }
            }
        }
        // Gamma applied twice or not at all, and (in an 8-bit file) full channels wrapped.
        let mut changed: Vec<Encoding> = [0.5, 2.0]
            .map(|p| Encoding {
                power: enc.power * p,
                ..enc
            })
            .to_vec();
        if picture.maxval == 255 {
            changed.push(Encoding { wrap: true, ..enc });
        }
        // The encoding the nearest reading was in, for our noise's share in the same levels.
        let mut nearest = enc;
        for e in changed {
            let sum: f64 = m
                .mean
                .iter()
                .zip(&means)
                .map(|(c, l)| (0..3).map(|k| (e.level(c[k]) - l[k]).powi(2)).sum::<f64>())
                .sum();
            if sum < d {
                (d, nearest, mistaken) = (sum, e, true);
            }
        }
        // Our coarse means are noisy too: their share of the squared difference.
        let noise: f64 = m
            .mean
            .iter()
            .zip(&m.raw_variance)
            .map(|(c, v)| {
                (0..3)
                    .map(|k| {
                        let sd = (v[k] / f64::from(m.samples.max(1))).sqrt();
                        let (lo, hi) = (
                            nearest.level((c[k] - sd).max(0.0)),
                            nearest.level(c[k] + sd),
                        );
                        ((hi - lo) / 2.0).powi(2)
                    })
                    .sum::<f64>()
            })
            .sum();
        let blocks = 3.0 * f64::from(sw * sh);
        (
            Reading {
                distance: d / blocks,
                mistaken,
            },
            noise / blocks,
        )
    };
    // A block of a partial edge covers less than f pixels: render at the size that keeps the
    // image's aspect, which is what a block grid of w/f by h/f pixels sees.
    let scenes = among.map_or_else(Scene::every, <[Scene]>::to_vec);
    // Each scene's nearest reading, and each way of drawing it with its distance less our
    // own noise's share.
    type Looked = (Scene, Reading, Vec<(Variant, f64)>);
    let out: Vec<Looked> = scenes
        .into_iter()
        .map(|scene| {
            let settings = chapters::settings(scene, sw, sh, SAMPLES, SEED).jittered(SAMPLES);
            let variant = Variant {
                counted: Some((w, h)),
                ..Variant::default()
            };
            // As the scene's listing draws it, and as the book's own versions do where they
            // differ (v3's Images 7 and 8 and v4's 14 and 16 as published; the programs' covers).
            let versions = scene
                .stage()
                .map(crate::later::own_versions)
                .unwrap_or_default()
                .into_iter()
                .filter_map(|v| match v.change {
                    Change::Render(v) | Change::RenderAt(v, _) => Some(Variant {
                        counted: variant.counted,
                        ..v
                    }),
                    _ => None,
                });
            let mut d = Reading::FAR;
            let mut ways = Vec::new();
            for v in std::iter::once(variant).chain(versions) {
                let (dv, noise) = distance(&coarse(scene, v, &settings), scene);
                d = d.nearer(dv);
                ways.push((v, dv.distance - noise));
            }
            // A published composite of strips (v4's gamut pictures), strip by strip.
            if let Some(strips) = scene.stage().and_then(|s| s.published?.strips) {
                let renders: Vec<Arc<Moments>> = strips
                    .iter()
                    .map(|&r| {
                        let v = Variant {
                            reflectance: Some(r),
                            ..variant
                        };
                        coarse(scene, v, &settings)
                    })
                    .collect();
                let mut composite = Moments::clone(&renders[0]);
                let strip = f64::from(w) / strips.len() as f64;
                for (i, m) in composite.mean.iter_mut().enumerate() {
                    // The strip of the block's centre column in the picture.
                    let x = (i as u32 % sw) * f + f / 2;
                    let k = ((f64::from(x) / strip) as usize).min(strips.len() - 1);
                    *m = renders[k].mean[i];
                }
                d = d.nearer(distance(&composite, scene).0);
            }
            (scene, d, ways)
        })
        .collect();
    // A scene too far to be tried only because our few samples of it are noisy, as where each
    // sample is black or not (v3's sticking acne), is looked at again with more: one near
    // enough once our noise's share is taken off.
    let best = out.iter().map(|o| o.1.distance).fold(f64::MAX, f64::min);
    let more = |scene| chapters::settings(scene, sw, sh, 4 * SAMPLES, SEED).jittered(4 * SAMPLES);
    let mut out: Vec<(Scene, Reading)> = out
        .into_iter()
        .map(|(scene, d, ways)| {
            // (v3's Image 7 at 120x67 was 314 from a picture of it, the nearest 144: 206 again.)
            let again = ways
                .into_iter()
                .filter(|&(_, less)| !near_enough(d.distance, best) && near_enough(less, best))
                .map(|(v, _)| distance(&coarse(scene, v, &more(scene)), scene).0);
            (scene, again.fold(d, Reading::nearer))
        })
        .collect();
    // Of two scenes as near, the one read as drawn first: a picture of v3's Image 8 is also its
    // Image 7 with gamma, from the very same render.
    out.sort_by(|a, b| {
        (a.1.distance.total_cmp(&b.1.distance)).then(a.1.mistaken.cmp(&b.1.mistaken))
    });
    out.into_iter().map(|(s, r)| (s, r.distance)).collect()
}

/// A scene's coarse distance from the picture, and whether it was read through a mistake
/// (flipped, channels swapped, another gamma or wrapped).
#[derive(Clone, Copy)]
struct Reading {
    distance: f64,
    mistaken: bool,
}

impl Reading {
    const FAR: Reading = Reading {
        distance: f64::MAX,
        mistaken: true,
    };

    /// The nearer of the two; of two as near, the one read as drawn.
    fn nearer(self, other: Reading) -> Reading {
        if other.distance < self.distance
            || (other.distance == self.distance && self.mistaken && !other.mistaken)
        {
            other
        } else {
            self
        }
    }
}

/// Whether a scene at distance `d` is near enough to the nearest, at `best`, to be checked.
#[must_use]
pub fn near_enough(d: f64, best: f64) -> bool {
    d <= 2.0 * best + 4.0
}

/// The coarse render of `scene` drawn with `variant`, kept for the next picture of its size.
fn coarse(scene: Scene, variant: Variant, settings: &RenderSettings) -> Arc<Moments> {
    kept::render(scene, variant, settings, None, || {
        chapters::moments(scene, variant, settings)
    })
}
