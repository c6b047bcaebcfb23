//! A JPEG is judged by what survives compression: correct renders compressed at a low, a
//! middling and a high quality, with the chroma at full resolution and subsampled, match; a
//! mistake compressed as much is still named first; and the rule's allowance is what keeps a
//! compressed correct picture from being called wrong by the test for lossless files.

use crate::support::{account, check, first_mistake, two_of_three};
use check::later::same_picture;
use check::{Request, Scene};
use common::editions::Edition;
use common::editions::methods::{Bounce, Methods};
use common::editions::picture::{StageSampler, height_for, settings};
use common::editions::stage::{Stage, find};
use common::plumbing::render::render;
use jpeg_encoder::{ColorType, Encoder, SamplingFactor};

/// The renders' width (each image's own height for it).
const WIDTH: u32 = 192;

/// `stage` drawn with `methods` at `seed`, as 8-bit RGB with the stage's own gamma.
fn rgb(stage: &Stage, methods: Methods, seed: u64) -> (Vec<u8>, u32, u32) {
    let (w, h) = (WIDTH, height_for(stage, WIDTH));
    let s = settings(stage, w, h, stage.samples.unwrap_or(1)).seed(seed);
    let sampler = StageSampler::new(stage, methods, w, h);
    let image = render(&s, |u, v, x| sampler.color(u, v, x)).image;
    (image.to_rgb8(stage.levels.gamma()), w, h)
}

/// The JPEG of `rgb` at `quality`, its chroma subsampled 4:2:0 or not.
fn jpeg((rgb, w, h): &(Vec<u8>, u32, u32), quality: u8, subsampled: bool) -> Vec<u8> {
    let mut file = Vec::new();
    let mut encoder = Encoder::new(&mut file, quality);
    encoder.set_sampling_factor(if subsampled {
        SamplingFactor::R_4_2_0
    } else {
        SamplingFactor::R_4_4_4
    });
    encoder
        .encode(rgb, *w as u16, *h as u16, ColorType::Rgb)
        .unwrap();
    file
}

fn v4(image: u32) -> &'static Stage {
    find(Edition::V4, image).unwrap()
}

#[test]
fn a_jpeg_reads_with_its_quantiser_steps() {
    let stage = v4(10);
    let pixels = rgb(stage, stage.methods, 1);
    // IJG's tables at quality 50 are the standard ones: DC steps 16 (luma) and 17 (chroma).
    let p = check::decode(&jpeg(&pixels, 50, true)).unwrap();
    let j = p.jpeg.expect("read as a JPEG");
    assert_eq!((j.steps, j.subsampled), ([16, 17], true));
    let j = check::decode(&jpeg(&pixels, 100, false)).unwrap().jpeg;
    assert_eq!(j.map(|j| (j.steps, j.subsampled)), Some(([1, 1], false)));
    assert_eq!((p.width, p.height, p.maxval), (pixels.1, pixels.2, 255));
}

#[test]
fn correct_renders_compressed_match_without_being_told_which() {
    // A diffuse, a glass and a defocus image; each compression kept to two of three seeds
    // (at the check's 1 % a correct picture fails this with probability 3e-4).
    for (image, quality, subsampled) in [(10, 50, true), (18, 80, true), (22, 95, false)] {
        let stage = v4(image);
        two_of_three(|k| {
            let file = jpeg(&rgb(stage, stage.methods, 40 + k), quality, subsampled);
            let o = check(&file, None, None);
            let label = format!("v4 {image} at quality {quality}");
            // Found as the image, or as one of v3's that draws the same picture.
            let same = |s: &Stage| s == stage || same_picture(stage).contains(&s);
            match (o.matches, o.scene.stage()) {
                (true, Some(s)) if same(s) => Ok(()),
                _ => Err(format!("{label}: {}", account(&o))),
            }
        });
    }
}

#[test]
fn a_mistake_compressed_is_named_first() {
    let stage = v4(10);
    let hemisphere = Methods {
        bounce: Bounce::Hemisphere,
        ..stage.methods
    };
    let file = jpeg(&rgb(stage, hemisphere, 3), 70, true);
    let o = check(&file, Some(Scene::of_stage(stage)), None);
    assert!(!o.matches, "{}", account(&o));
    assert_eq!(
        first_mistake(&o),
        Some("hemisphere-diffuse"),
        "{}",
        account(&o)
    );
    // A gamma image written linear: too dark.
    let glass = v4(18);
    let (mut pixels, w, h) = rgb(glass, glass.methods, 4);
    for l in &mut pixels {
        *l = ((f64::from(*l) / 255.0).powi(2) * 255.0) as u8;
    }
    let file = jpeg(&(pixels, w, h), 70, true);
    let o = check(&file, Some(Scene::of_stage(glass)), None);
    assert_eq!(first_mistake(&o), Some("no-gamma"), "{}", account(&o));
}

#[test]
fn without_the_rule_compression_would_be_called_a_difference() {
    // The same compressed picture judged as if lossless: compression moves pixels far past
    // their noise, so the rule is what passes it, not a test too weak to fail.
    let stage = v4(18);
    let file = jpeg(&rgb(stage, stage.methods, 5), 50, true);
    let mut picture = check::decode(&file).unwrap();
    let scene = Scene::of_stage(stage);
    let request = Request {
        scene: Some(scene),
        among: None,
        samples: Some(stage.samples.unwrap()),
        progress: false,
    };
    // The book's picture judged, no mistakes ranked: as a JPEG it passes, as lossless not.
    assert!(check::run::begin(&picture, scene, &request).matches());
    picture.jpeg = None;
    assert!(!check::run::begin(&picture, scene, &request).matches());
}
