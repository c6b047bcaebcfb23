//! Each mistake, made independently of the code that scores it — a compile-time switch in the
//! C++ reference program, or the chapter's own `--bug`/`--fix` exhibit rendered by the chapter
//! — is named first in the ranking.

use crate::support;

use check::Scene;
use common::book::image::{Gamma, Image};
use common::museum::bug::{Bug, Exhibit};
use common::plumbing::render::RenderSettings;
use support::{
    account, at_most_one_failed, book_image, check, early_image, first_mistake, program_scene,
    unless_named_first,
};

fn named_first(file: &[u8], scene: Option<Scene>, samples: Option<u32>, name: &str) {
    let o = check(file, scene, samples);
    if let Some(account) = unless_named_first(&o, name) {
        panic!("{name} not named first: {account}");
    }
}

/// A compile-time switch, its scene and size, whether `--chapter` is given, the name expected.
type Case = (&'static str, Scene, (u32, u32), bool, &'static str);

/// The C++ program's mistakes: (switch, scene, size, whether --chapter is given, the name the
/// check must give first). Case n renders at seed 70 + n.
const CASES: [Case; 12] = [
    ("LEARNER_ACNE", Scene::Ch07, (100, 50), true, "acne"),
    ("LEARNER_NO_GAMMA", Scene::Ch07, (100, 50), true, "no-gamma"),
    (
        "LEARNER_LAMBERT",
        Scene::Ch07,
        (200, 100),
        true,
        "cos3-diffuse",
    ),
    (
        "LEARNER_HEMISPHERE",
        Scene::Ch07,
        (100, 50),
        true,
        "hemisphere-diffuse",
    ),
    (
        "LEARNER_RAW_SKY",
        Scene::Ch08,
        (100, 50),
        true,
        "sky-without-unit-vector",
    ),
    (
        "LEARNER_DOUBLE_GAMMA",
        Scene::Ch09,
        (100, 50),
        true,
        "double-gamma",
    ),
    (
        "LEARNER_UPSIDE_DOWN",
        Scene::Ch09,
        (100, 50),
        false,
        "upside-down",
    ),
    ("LEARNER_MIRRORED", Scene::Ch09, (100, 50), true, "mirrored"),
    (
        "LEARNER_BGR",
        Scene::Ch08,
        (100, 50),
        false,
        "channel-order",
    ),
    ("LEARNER_WRAP", Scene::Ch07, (100, 50), true, "wrap"),
    // Without --chapter too: the scene is found through the wrapped sky.
    ("LEARNER_WRAP", Scene::Ch07, (200, 100), false, "wrap"),
    // Written as text, a full channel is 256, past maxval 255.
    ("LEARNER_WRAP_TEXT", Scene::Ch09, (100, 50), false, "wrap"),
];

/// Renders each of `CASES[range]` with its switch on and asserts that its mistake is named
/// first, for all but at most one of them ([`support::at_most_one_failed`]: for eight, 0.28 %
/// by chance).
fn cases_named_first(range: std::ops::Range<usize>) {
    let outcomes = range
        .map(|n| {
            let (define, scene, (w, h), given, name) = CASES[n];
            let file = book_image(program_scene(scene), w, h, 100, 70 + n as u64, &[define]);
            let o = check(&file, given.then_some(scene), None);
            (
                format!("{define} on {scene:?}"),
                unless_named_first(&o, name),
            )
        })
        .collect();
    at_most_one_failed(outcomes);
}

// Two tests, not one, so that the test threads share the compiles and renders evenly.
#[test]
fn the_c_plus_plus_programs_diffuse_mistakes_are_named() {
    cases_named_first(0..4);
}

#[test]
fn the_c_plus_plus_programs_sky_gamma_and_pixel_mistakes_are_named() {
    cases_named_first(4..CASES.len());
}

#[test]
fn a_camera_that_keeps_the_books_aspect_is_named() {
    let file = book_image("10-zoom", 100, 100, 100, 5, &["LEARNER_BOOK_ASPECT"]);
    named_first(&file, Some(Scene::Ch10Zoom), None, "wrong-aspect");
}

#[test]
fn fewer_samples_are_named_not_called_wrong() {
    // Four claims, each false by chance at most at the check's 1 %: two false 0.06 % of the time.
    let mut outcomes = Vec::new();
    for ((w, h), seed) in [((100, 50), 9), ((200, 100), 2000)] {
        let file = book_image("9", w, h, 10, seed, &[]);
        let o = check(&file, None, None);
        let verdict = check::report::verdict("f", &o);
        let named =
            first_mistake(&o) == Some("fewer-samples") && verdict.contains("as noisy as about");
        outcomes.push((format!("{w}x{h} named"), (!named).then(|| account(&o))));
        // Told the count, the check finds nothing wrong.
        let told = check(&file, Some(Scene::Ch09), Some(10));
        outcomes.push((
            format!("{w}x{h} told"),
            (!told.matches).then(|| account(&told)),
        ));
    }
    at_most_one_failed(outcomes);
}

#[test]
fn the_early_chapters_mistakes_are_named() {
    for (define, args, name) in [
        ("LEARNER_UPSIDE_DOWN", vec!["1"], "upside-down"),
        ("LEARNER_MIRRORED", vec!["5", "single"], "mirrored"),
        ("LEARNER_BGR", vec!["4"], "channel-order"),
        ("LEARNER_EARLY_GAMMA", vec!["3"], "early-gamma"),
    ] {
        named_first(&early_image(&args, &[define]), None, None, name);
    }
}

/// The chapter's picture showing `exhibit`, as `chNN --bug NAME` (or `--fix`) writes it.
fn exhibit_file(scene: Scene, exhibit: Exhibit, (w, h): (u32, u32), seed: u64) -> Vec<u8> {
    let s = RenderSettings::new(w, h).jittered(100).seed(seed);
    let image: Image = match scene {
        Scene::Ch07 => ch07_diffuse::render_diffuse(Default::default(), &s, Some(exhibit)).image,
        Scene::Ch08 => ch08_metal::render_metal(&s, Some(exhibit)).image,
        Scene::Ch09 => ch09_dielectric::render_dielectric(&s, Some(exhibit)).image,
        Scene::Ch11 => ch11_defocus::render_defocus(&s, Some(exhibit)).image,
        _ => unreachable!(),
    };
    let mut out = Vec::new();
    let gamma = if exhibit == Bug::NoGamma.shown() {
        Gamma::Linear
    } else {
        Gamma::Two
    };
    image.write_ppm(&mut out, gamma).unwrap();
    out
}

#[test]
fn every_museum_exhibit_shown_by_its_chapter_is_named() {
    // The book's own defaults are mistakes too (cos3-diffuse, fuzz-absorbed, leaving-schlick):
    // a learner who made the fix differs from the book's picture, and is told which way.
    let cases = [
        (Scene::Ch07, Bug::Acne.shown(), (100, 50)),
        (Scene::Ch07, Bug::NoGamma.shown(), (100, 50)),
        (Scene::Ch07, Bug::Cos3Diffuse.fixed(), (200, 100)),
        (Scene::Ch08, Bug::FuzzAbsorbed.fixed(), (200, 100)),
        (Scene::Ch09, Bug::GlassAttenuation.shown(), (100, 50)),
        (Scene::Ch09, Bug::NeverReflects.shown(), (100, 50)),
        (Scene::Ch09, Bug::LeavingSchlick.fixed(), (200, 100)),
        (Scene::Ch11, Bug::DefocusFromCentre.shown(), (100, 50)),
    ];
    let mut outcomes = Vec::new();
    for (n, (scene, exhibit, size)) in cases.into_iter().enumerate() {
        let name = clap::ValueEnum::to_possible_value(&exhibit.bug)
            .unwrap()
            .get_name()
            .to_owned();
        let file = exhibit_file(scene, exhibit, size, 90 + n as u64);
        let o = check(&file, Some(scene), None);
        outcomes.push((name.clone(), unless_named_first(&o, &name)));
    }
    // Eight exhibits: two missed by chance at most 0.28 % of the time.
    at_most_one_failed(outcomes);
}

#[test]
fn what_nothing_explains_is_said_honestly() {
    // Chapter 9's picture offered as chapter 8's: no mistake turns one into the other.
    let file = book_image("9", 100, 50, 100, 3, &[]);
    let o = check(&file, Some(Scene::Ch08), None);
    assert!(!o.matches && o.explained.is_empty(), "{}", account(&o));
    let lines = check::report::explanations(&o);
    assert!(lines[0].starts_with("unexplained: "), "{lines:?}");
    // The hint points away from chapter 8: to chapter 9's scene or to v4's Image 18, which
    // draws nearly the same spheres. Which of the two is nearer at the coarse look is a matter
    // of our noise (mean squared block differences 277 and 250 on one stream, the other way
    // round on another), so either is said.
    let verdict = check::report::verdict("f", &o);
    assert!(
        verdict.contains("this looks like chapter 9's scene")
            || verdict.contains("this looks like v4's Image 18"),
        "{verdict}"
    );
}
