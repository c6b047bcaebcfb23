//! Shards and `merge`, end to end: 4 shards of N samples merge to an image statistically equal
//! to one render of 4N samples, and the same shards always merge to the same bytes.

use common::book::image::Image;
use std::path::Path;
use std::process::Command;
use weekend_tests::binary;

const N: u32 = 16;
const SIZE: [&str; 4] = ["--width", "200", "--height", "100"];

fn run(dir: &Path, bin: &str, args: &[&str]) {
    let out = Command::new(binary(bin))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{bin} {args:?}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
}

fn shard(dir: &Path, k: u32, seed: &str, count: u32, name: &str) {
    let (samples, shard) = (N.to_string(), format!("{k}/{count}"));
    let mut args = vec!["--samples", &samples, "--seed", seed];
    args.extend(["--shard", &shard, "-o", name]);
    args.extend(SIZE);
    run(dir, "ch06-antialiasing", &args);
}

fn channels(dir: &Path, name: &str) -> Vec<f64> {
    let image = Image::read_pfm(&std::fs::read(dir.join(name)).unwrap()[..]).unwrap();
    image
        .pixels()
        .iter()
        .flat_map(|c| [c.x, c.y, c.z])
        .collect()
}

/// Shards that only measure the noise: independent of those under test (another seed).
const NOISE_SHARDS: u32 = 16;

/// How far `merged` is from `full`, a render of the merge's whole sample count at another
/// seed, against the noise the 16 independent `noise` shards measure: (R, its standard error, z).
///
/// If the merge is right, it and the full render each have variance v/4 per channel (v: the
/// variance of an N-sample mean), so their difference d has variance v/2. Per pixel, a = Σd²
/// over its channels and b = Σv/2, with v estimated from the noise shards (another seed, so
/// independent of d). R = Σa / Σb is then near 1 whatever the shape of the noise. Its standard
/// error is taken under that hypothesis, √Σ(a − b)² / Σb (pixels independent; about 0.1 here,
/// as the few edge pixels carry most of the noise): the ratio estimator's own residuals,
/// a − R·b, shrink exactly when R comes out low, and put 5 of them below 1 about 0.15 % of
/// seeds. z = Σd / √Σb is near-standard normal: no bias.
fn agreement(merged: &[f64], full: &[f64], noise: &[Vec<f64>]) -> (f64, f64, f64) {
    let k = noise.len() as f64;
    let (mut a, mut b, mut sum_d) = (Vec::new(), Vec::new(), 0.0);
    for (pixel, m3) in merged.chunks_exact(3).enumerate() {
        let (mut a_i, mut b_i) = (0.0, 0.0);
        for (ch, &m) in m3.iter().enumerate() {
            let c = 3 * pixel + ch;
            let mean = noise.iter().map(|s| s[c]).sum::<f64>() / k;
            let v = noise.iter().map(|s| (s[c] - mean).powi(2)).sum::<f64>() / (k - 1.0);
            let d = m - full[c];
            a_i += d * d;
            b_i += v / 2.0;
            sum_d += d;
        }
        a.push(a_i);
        b.push(b_i);
    }
    let (sum_a, sum_b) = (a.iter().sum::<f64>(), b.iter().sum::<f64>());
    let resid: f64 = a.iter().zip(&b).map(|(a, b)| (a - b).powi(2)).sum();
    (sum_a / sum_b, resid.sqrt() / sum_b, sum_d / sum_b.sqrt())
}

#[test]
fn four_shards_of_n_match_one_render_of_4n() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for k in 0..4 {
        shard(d, k, "5", 4, &format!("s{k}.pfm"));
    }
    for k in 0..NOISE_SHARDS {
        shard(d, k, "6", NOISE_SHARDS, &format!("noise{k}.pfm"));
    }
    let samples = (4 * N).to_string();
    let mut args = vec!["--samples", &samples, "--seed", "5", "-o", "full.pfm"];
    args.extend(SIZE);
    run(d, "ch06-antialiasing", &args);
    run(
        d,
        "merge",
        &["-o", "m.pfm", "s0.pfm", "s1.pfm", "s2.pfm", "s3.pfm"],
    );

    let shards: Vec<Vec<f64>> = (0..4).map(|k| channels(d, &format!("s{k}.pfm"))).collect();
    let noise: Vec<Vec<f64>> = (0..NOISE_SHARDS)
        .map(|k| channels(d, &format!("noise{k}.pfm")))
        .collect();
    let (merged, full) = (channels(d, "m.pfm"), channels(d, "full.pfm"));
    // Equal sample counts: the merge is the plain mean of the shards, to f32 rounding.
    for (c, &m) in merged.iter().enumerate() {
        let mean4 = shards.iter().map(|s| s[c]).sum::<f64>() / 4.0;
        assert!(
            (m - mean4).abs() <= 1e-6 * mean4.abs().max(1.0),
            "channel {c}"
        );
    }
    let (ratio, se, z) = agreement(&merged, &full, &noise);
    eprintln!("R = {ratio:.4} ± {se:.4} (expected 1), z = {z:.3}");
    assert!((ratio - 1.0).abs() < 5.0 * se, "R = {ratio}, se {se}");
    assert!(z.abs() < 5.0, "z = {z}");
    // Its power: four shards drawing one stream merge to one shard's noise, R about 2.5, some
    // 15 of the test's standard errors past 1.
    let (shared, _, _) = agreement(&shards[0], &full, &noise);
    eprintln!("one stream four times: R = {shared:.4}");
    assert!(shared - 1.0 > 5.0 * se, "R = {shared}, se {se}");
    let record = std::fs::read_to_string(d.join("m.pfm.meta")).unwrap();
    assert!(
        record.contains(&format!("\nsamples: {}\n", 4 * N)),
        "{record}"
    );
}

#[test]
fn the_same_shards_merge_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for k in 0..4 {
        shard(d, k, "5", 4, &format!("s{k}.pfm"));
    }
    // Rendering a shard again gives its bytes again.
    shard(d, 2, "5", 4, "again.pfm");
    let read = |name: &str| std::fs::read(d.join(name)).unwrap();
    assert_eq!(read("s2.pfm"), read("again.pfm"));
    // In any order, to any format, twice.
    for ext in ["pfm", "png", "ppm"] {
        let (a, b) = (format!("a.{ext}"), format!("b.{ext}"));
        run(
            d,
            "merge",
            &["-o", &a, "s0.pfm", "s1.pfm", "s2.pfm", "s3.pfm"],
        );
        run(
            d,
            "merge",
            &["-o", &b, "s3.pfm", "s1.pfm", "s0.pfm", "s2.pfm"],
        );
        assert_eq!(read(&a), read(&b), "{ext}");
    }
    assert_eq!(read("a.pfm.meta"), read("b.pfm.meta"));
    // A merge merges again: two halves give the whole.
    run(d, "merge", &["-o", "h0.pfm", "s0.pfm", "s1.pfm"]);
    run(d, "merge", &["-o", "h1.pfm", "s2.pfm", "s3.pfm"]);
    run(d, "merge", &["-o", "whole.pfm", "h1.pfm", "h0.pfm"]);
    let (whole, once) = (channels(d, "whole.pfm"), channels(d, "a.pfm"));
    for (w, o) in whole.iter().zip(&once) {
        assert!((w - o).abs() <= 1e-6 * o.abs().max(1.0));
    }
    assert_eq!(read("whole.pfm.meta"), read("a.pfm.meta"));
}
