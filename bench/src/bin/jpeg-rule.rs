//! Beyond the book: the rule by which `check` judges a JPEG, measured on renders that are not
//! the book's pictures. Every image of both later editions is rendered at SEEDS seeds (3 unless
//! given), written as JPEG at seven qualities with the chroma at full resolution and at 4:2:0,
//! and read back by the check's own decoder. What the compression moved is measured where the check looks, in
//! the mean of each 16x16 block, against the quantiser step the file declares for block means.
//!
//! `cargo run --release -p weekend-bench --features jpeg-rule --bin jpeg-rule [-- SEEDS]`
//! prints, per subsampling and luma step, the shift of the blocks' mean luma in levels (its
//! root mean square, 99.9th percentile and largest), the check's allowance for that step, and
//! how many blocks moved farther than it (the rule holds if none did).

use check::compressed::{LUMA, SIDE, allowance, compression_sd};
use common::editions::picture::{StageSampler, height_for, settings};
use common::editions::stage::all;
use common::plumbing::render::render;
use jpeg_encoder::{ColorType, Encoder, SamplingFactor};
use std::collections::BTreeMap;

/// The renders' width (each image's own height for it).
const WIDTH: u32 = 192;

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map_or(3, |s| s.parse().expect("SEEDS: a count"));
    // (subsampled, luma step, chroma step) -> each whole block's shift.
    let mut shifts: BTreeMap<(bool, u16, u16), Vec<f64>> = BTreeMap::new();
    let stages = all();
    for (n, stage) in stages.iter().enumerate() {
        let (w, h) = (WIDTH, height_for(stage, WIDTH));
        for seed in 0..seeds {
            let s = settings(stage, w, h, stage.samples.unwrap_or(1)).seed(1000 + seed);
            let sampler = StageSampler::new(stage, stage.methods, w, h);
            let rgb = render(&s, |u, v, x| sampler.color(u, v, x))
                .image
                .to_rgb8(stage.levels.gamma());
            for quality in [50, 60, 70, 80, 90, 95, 100] {
                for sampling in [SamplingFactor::R_4_4_4, SamplingFactor::R_4_2_0] {
                    let mut file = Vec::new();
                    let mut encoder = Encoder::new(&mut file, quality);
                    encoder.set_sampling_factor(sampling);
                    encoder
                        .encode(&rgb, w as u16, h as u16, ColorType::Rgb)
                        .expect("encoding");
                    let picture = check::decode(&file).expect("our own JPEG reads back");
                    let jpeg = picture.jpeg.expect("a JPEG");
                    let key = (jpeg.subsampled, jpeg.steps[0], jpeg.steps[1]);
                    let entry = shifts.entry(key).or_default();
                    for by in 0..h / SIDE {
                        for bx in 0..w / SIDE {
                            // The block's shift in luma, weighted as the check weighs it.
                            let mut d = 0.0;
                            for y in by * SIDE..(by + 1) * SIDE {
                                for x in bx * SIDE..(bx + 1) * SIDE {
                                    let p = 3 * (y * w + x) as usize;
                                    for (k, weight) in LUMA.iter().enumerate() {
                                        let (was, is) = (rgb[p + k], picture.levels[p + k]);
                                        d += weight * (f64::from(is) - f64::from(was));
                                    }
                                }
                            }
                            entry.push(d / f64::from(SIDE * SIDE));
                        }
                    }
                }
            }
        }
        eprint!("\r{} of {} images", n + 1, stages.len());
    }
    eprintln!();
    println!(
        "chroma  steps(Y,C)  blocks    rms   q99.9    max  allowed  max/allowed  rule_sd  past"
    );
    for ((sub, y, c), d) in &shifts {
        let mut a: Vec<f64> = d.iter().map(|x| x.abs()).collect();
        a.sort_by(f64::total_cmp);
        let q = |p: f64| a[((a.len() as f64 * p) as usize).min(a.len() - 1)];
        let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
        let jpeg = check::decode::Jpeg {
            steps: [*y, *c],
            subsampled: *sub,
        };
        let allowed = allowance(jpeg);
        let past = a.iter().filter(|&&x| x > allowed).count();
        println!(
            "{:<7} {:>4},{:<5} {:>7} {:>6.3} {:>7.3} {:>6.3} {:>8.2} {:>12.2} {:>8.3} {:>5}",
            if *sub { "4:2:0" } else { "4:4:4" },
            y,
            c,
            d.len(),
            rms,
            q(0.999),
            a[a.len() - 1],
            allowed,
            a[a.len() - 1] / allowed,
            compression_sd(jpeg, SIDE * SIDE),
            past
        );
    }
}
