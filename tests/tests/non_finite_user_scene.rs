//! A user's scene that returns NaN and infinity: the samples are counted, left out of the
//! average, reported in the statistics line, and never reach the file.

use common::book::image::{Gamma, Image};
use common::book::random::uniform;
use common::book::vec3::Color;
use common::plumbing::output::Output;
use common::plumbing::render::{RenderSettings, render, stats_line};
use std::sync::atomic::{AtomicU64, Ordering};

#[test]
fn non_finite_samples_never_reach_the_file() {
    let settings = RenderSettings::new(8, 4).jittered(16).seed(3);
    let returned = AtomicU64::new(0);
    let r = render(&settings, |u, v, s| {
        let bad = if u < 1.0 / 8.0 {
            // The first column: nothing but NaN, so those pixels have no finite sample at all.
            Some(Color::new(f64::NAN, 0.5, 0.5))
        } else if uniform(&mut s.rng) < 0.3 {
            Some(Color::new(0.5, f64::INFINITY, -f64::INFINITY))
        } else {
            None
        };
        match bad {
            Some(c) => {
                returned.fetch_add(1, Ordering::Relaxed);
                c
            }
            None => Color::new(u, v, 0.25),
        }
    });
    let returned = returned.into_inner();
    assert!(
        returned > 4 * 16,
        "the scene produced too few bad samples to test"
    );
    assert_eq!(r.stats.non_finite, returned);
    let line = stats_line(&settings, &r.stats);
    assert!(
        line.ends_with(&format!(", {returned} non-finite samples left out")),
        "{line}"
    );

    let dir = tempfile::tempdir().unwrap();
    let pfm = dir.path().join("image.pfm");
    Output::reserve(Some(&pfm), "--output")
        .unwrap()
        .write(&r.image, Gamma::Linear, None)
        .unwrap();
    let bytes = std::fs::read(&pfm).unwrap();
    let header = b"PF\n8 4\n-1.0\n";
    assert_eq!(&bytes[..header.len()], header);
    let floats: Vec<f32> = bytes[header.len()..]
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect();
    assert_eq!(floats.len(), 8 * 4 * 3);
    assert!(
        floats.iter().all(|f| f.is_finite()),
        "a non-finite value in the file"
    );
    let image = Image::read_pfm(&bytes[..]).unwrap();
    for j in 0..4 {
        // No finite sample: black. Otherwise the average of the finite samples only, whose
        // blue channel is 0.25 exactly.
        assert_eq!(image.get(0, j), Color::ZERO);
        for i in 1..8 {
            let c = image.get(i, j);
            assert!(c.z == 0.25 && c.x > f64::from(i) / 8.0 && c.x < f64::from(i + 1) / 8.0);
        }
    }
    let ppm = dir.path().join("image.ppm");
    Output::reserve(Some(&ppm), "--output")
        .unwrap()
        .write(&r.image, Gamma::Two, None)
        .unwrap();
    let text = std::fs::read_to_string(&ppm).unwrap();
    let numbers: Vec<u32> = text
        .split_whitespace()
        .skip(4)
        .map(|w| w.parse().unwrap())
        .collect();
    assert_eq!(numbers.len(), 8 * 4 * 3);
    // The first pixel of each row is black, not a clamped NaN or infinity.
    for row in numbers.chunks_exact(8 * 3) {
        assert_eq!(&row[..3], &[0, 0, 0]);
    }
}
