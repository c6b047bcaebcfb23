//! The later editions against a second implementation: `tests/reference/editions.cc`, a C++
//! program written from the v3 and v4 texts with its own copy of glibc's `rand()`. Every image
//! of both editions that it renders is found and matched without being told which, at a small
//! size and few samples; each of its mistake switches, made there independently of the check,
//! is named first. At the editions' own settings (400 wide, 100 spp; the covers at 400 wide)
//! every image is checked by the ignored test below, which takes five to seven minutes:
//! `cargo test --release -p check --test all -- --ignored at_the_editions_settings`.
//!
//! False alarms are controlled over the seeds, not at one: at the check's 1 % a correct picture
//! is called wrong, so of the 42 images here four or more fail with probability 0.07 %
//! (binomial, 42 at 1 %); a misfound image counts as a failure too.

use crate::support::{
    account, at_most_one_failed, check, program, two_of_three, unless_named_first,
};
use check::{Outcome, Scene};
use common::editions::Edition;
use common::editions::picture::height_for;
use common::editions::stage::{Stage, all, find};
use std::process::Command;

/// The file the program writes of `stage` at `width` (the edition's height for it).
fn render(stage: &Stage, width: u32, samples: u32, seed: u64, defines: &[&str]) -> Vec<u8> {
    let edition = match stage.edition {
        Edition::V3 => "v3",
        Edition::V4 => "v4",
    };
    let out = Command::new(program("editions", defines))
        .args([edition.to_owned(), stage.image.to_string()])
        .args([width, height_for(stage, width), samples].map(|n| n.to_string()))
        .arg(seed.to_string())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stage.name());
    out.stdout
}

/// The images the program draws: all but "Glass first", which has no listing.
fn drawn() -> impl Iterator<Item = &'static Stage> {
    all().iter().filter(|s| s.wrong.is_none())
}

/// Checks every image at `width` and `samples`; at most `allowed` may fail.
fn every_image_matches(width: u32, samples: u32, seed: u64, allowed: usize) {
    let failed: Vec<String> = drawn()
        .filter_map(|stage| {
            let file = render(stage, width, samples, seed, &[]);
            let o = check(&file, None, Some(samples));
            let found = o
                .scene
                .stage()
                .is_some_and(|s| s == stage || check::later::same_picture(stage).contains(&s));
            (!(o.matches && found)).then(|| format!("{}: {}", stage.name(), account(&o)))
        })
        .collect();
    // Said whatever the verdict, for the record of a run (with --nocapture).
    eprintln!(
        "{width} wide, {samples} spp, seed {seed}: {} of {} called wrong or misfound{}",
        failed.len(),
        drawn().count(),
        failed
            .iter()
            .map(|f| format!("\n  {f}"))
            .collect::<String>()
    );
    assert!(
        failed.len() <= allowed,
        "{} of {} called wrong or misfound:\n{}",
        failed.len(),
        drawn().count(),
        failed.join("\n")
    );
}

#[test]
fn the_programs_images_are_found_and_match() {
    every_image_matches(96, 20, 3, 3);
}

#[test]
#[ignore = "five to seven minutes: the editions' own settings"]
fn at_the_editions_settings() {
    every_image_matches(400, 100, 7, 3);
}

#[test]
#[ignore = "a minute: the acne images of a float program at the editions' own settings"]
fn a_float_programs_acne_is_its_own_at_the_editions_settings() {
    // At 400x225 and 100 spp the double listing calls a float program's acne wrong (five of five
    // seeds of v4's Image 7 here): the picture matches as the listing solved in float.
    for (edition, image) in [(Edition::V3, 7), (Edition::V4, 7)] {
        let stage = find(edition, image).unwrap();
        two_of_three(|k| {
            let o = check(
                &render(stage, 400, 100, 7 + k, &["REAL_FLOAT"]),
                None,
                Some(100),
            );
            match (o.matches, o.version.as_ref().map(|v| v.name)) {
                (true, Some("in-float")) => Ok(()),
                _ => Err(account(&o)),
            }
        });
    }
}

#[test]
fn the_programs_mistakes_are_named_first() {
    // The editions' own methods; the image-level slips (gamma, rows, channels) are the same
    // transforms for every edition and are named in the 2016 program's tests.
    let mut outcomes = Vec::new();
    for (define, edition, image, name) in [
        ("LEARNER_ACNE", Edition::V4, 9, "acne"),
        (
            "LEARNER_HEMISPHERE_DIFFUSE",
            Edition::V4,
            10,
            "hemisphere-diffuse",
        ),
        ("LEARNER_IN_BALL_DIFFUSE", Edition::V3, 9, "in-ball-diffuse"),
        (
            "LEARNER_FUZZ_UNIT_VECTOR",
            Edition::V3,
            12,
            "fuzz-unit-vector",
        ),
        (
            "LEARNER_GLASS_ALWAYS_REFRACTS",
            Edition::V4,
            18,
            "glass-always-refracts",
        ),
        (
            "LEARNER_GLASS_WITH_SCHLICK",
            Edition::V3,
            15,
            "glass-with-schlick",
        ),
    ] {
        let stage = find(edition, image).unwrap();
        let file = render(stage, 160, 30, 11, &[define]);
        let o = check(&file, Some(Scene::of_stage(stage)), Some(30));
        outcomes.push((define.to_owned(), unless_named_first(&o, name)));
    }
    // Six mistakes at one seed each: two missed by chance at most 0.15 % of the time.
    at_most_one_failed(outcomes);
}

#[test]
fn v4s_dev_text_is_one_of_the_books_own_versions() {
    // A week after the release these stages follow, v4's dev branch moved the centre sphere to
    // z = -1.2, made the first glass the left sphere alone, Image 17 an air bubble in water, the
    // hollow sphere a bubble by its index, and fuzzed metal about the ray's own (not unit)
    // reflection; its own pictures of Images 16 and 17 show the
    // bubble beside unfuzzed metal. A follower of that text is right: each such image matches as
    // that version, which is tried only once the listing has not matched.
    for (image, define, version) in [
        (14, "V4_DEV", "as-the-dev-text"),
        (16, "V4_DEV", "as-the-dev-text"),
        (17, "V4_DEV", "as-the-dev-text"),
        (18, "V4_DEV", "as-the-dev-text"),
        (16, "V4_DEV_PICTURE", "as-the-dev-picture"),
    ] {
        let stage = find(Edition::V4, image).unwrap();
        two_of_three(|k| {
            let file = render(stage, 120, 30, 50 + k, &[define]);
            let o = check(&file, None, Some(30));
            found_and_matched(&o, stage)?;
            match o.version.as_ref().map(|v| v.name) {
                Some(v) if v == version => Ok(()),
                _ => Err(format!("{define}, not {version}: {}", account(&o))),
            }
        });
    }
}

/// `Ok` if the check found `stage` (or an image drawing the same picture) and matched it.
fn found_and_matched(o: &Outcome, stage: &Stage) -> Result<(), String> {
    match (o.matches, o.scene.stage()) {
        (true, Some(s)) if s == stage || check::later::same_picture(stage).contains(&s) => Ok(()),
        _ => Err(account(o)),
    }
}

#[test]
fn a_float_programs_acne_matches() {
    // Acne is rounding: in float it rounds otherwise (the ground is lighter by half a level),
    // and the double listing alone called this picture wrong at 20 of 50 seeds at this size
    // (book/src/check.md), and at 400x225 at every seed tried. (v3's sticking acne, 11 of 50,
    // takes five times as long: it is in the ignored test below.)
    let stage = find(Edition::V4, 7).unwrap();
    two_of_three(|k| {
        let file = render(stage, 160, 100, 40 + k, &["REAL_FLOAT"]);
        found_and_matched(&check(&file, None, Some(100)), stage)
    });
}

#[test]
fn sticking_acne_is_found_through_the_noise_of_its_coarse_look() {
    // v3's Image 8: each sample of an acned surface is black or not, so a coarse look of few
    // samples is far from the picture; it was found as v4's Image 12 before it looked again.
    v3_found_at_32_spp(8, 160);
}

#[test]
fn sticking_acne_is_found_where_only_our_noise_keeps_it_far() {
    // v3's Image 7 at 120x67: its coarse look was too far to be tried (314 against the nearest
    // 144) and not looked at again, though our noise was a third of that; it was found as Image
    // 8 without gamma, a 16x16 block |z| 671 away.
    v3_found_at_32_spp(7, 120);
}

/// The program's v3 `image` at `width` and 32 spp is found and matched, two seeds of three.
fn v3_found_at_32_spp(image: u32, width: u32) {
    let stage = find(Edition::V3, image).unwrap();
    two_of_three(|k| {
        let file = render(stage, width, 32, 20 + k, &[]);
        found_and_matched(&check(&file, None, Some(32)), stage)
    });
}
