//! The later editions in the check: renders of v3's and v4's images (by `common::editions`, the
//! code `chNN --edition` runs, at seeds apart from the check's own) are found and matched
//! without being told which they are, and a mistake made in one is named first.
//!
//! Its false alarms are controlled over the seeds, not at one: the check calls a correct picture
//! different at most 1 % of the time (the rate the book's check page measures), so of the 20
//! correct renders here three or more are called wrong with probability below 0.1 % (binomial,
//! 20 at 1 %: P(≥ 3) = 0.001); a change of random streams elsewhere cannot fail this test by
//! chance. A misfound image counts as a failure too.

use crate::support::{account, first_mistake};
use check::{Picture, Request, Scene};
use common::book::image::Gamma;
use common::editions::Edition;
use common::editions::flag::EditionJob;
use common::editions::methods::Methods;
use common::editions::picture::{StageSampler, height_for, settings};
use common::editions::stage::{Stage, find};
use common::plumbing::format::Format;
use common::plumbing::render::render;

/// Every image's render at this width (the edition's height for it) and the edition's samples.
const WIDTH: u32 = 160;

/// The PNG bytes of `stage` drawn with `methods` at `WIDTH`, `seed`, written with `gamma`.
fn png(stage: &Stage, methods: Methods, seed: u64, gamma: Gamma) -> Vec<u8> {
    let (w, h) = (WIDTH, height_for(stage, WIDTH));
    let s = settings(stage, w, h, stage.samples.unwrap_or(1)).seed(seed);
    let sampler = StageSampler::new(stage, methods, w, h);
    let rendered = render(&s, |u, v, x| sampler.color(u, v, x));
    let mut out = Vec::new();
    rendered.image.write(&mut out, Format::Png, gamma).unwrap();
    out
}

fn judge(bytes: &[u8], request: &Request) -> check::Outcome {
    let picture: Picture = check::decode(bytes).unwrap();
    check::check(&picture, request)
}

const FOUND: Request = Request {
    scene: None,
    among: None,
    samples: None,
    progress: false,
};

#[test]
fn renders_of_both_editions_are_found_and_match() {
    let cases: [(Edition, u32); 20] = [
        (Edition::V3, 1),
        (Edition::V3, 2),
        (Edition::V3, 4),
        (Edition::V3, 8),
        (Edition::V3, 9),
        (Edition::V3, 12),
        (Edition::V3, 15),
        (Edition::V3, 19),
        (Edition::V3, 20),
        (Edition::V4, 1),
        (Edition::V4, 3),
        (Edition::V4, 5),
        (Edition::V4, 6),
        (Edition::V4, 8),
        (Edition::V4, 10),
        (Edition::V4, 12),
        (Edition::V4, 13),
        (Edition::V4, 14),
        (Edition::V4, 18),
        (Edition::V4, 22),
    ];
    let mut failed = Vec::new();
    for (edition, image) in cases {
        let stage = find(edition, image).unwrap();
        let seed = 4100 + u64::from(image) + 100 * (edition as u64);
        let o = judge(
            &png(stage, stage.methods, seed, stage.levels.gamma()),
            &FOUND,
        );
        // The image itself, or one drawing the same picture that names it.
        let name = stage.name();
        let found = o.scene.label() == name
            || o.notes
                .iter()
                .any(|n| n.contains(&name[4..]) && n.contains("same picture"));
        if !(o.matches && found) {
            failed.push(format!("{name}: {}", account(&o)));
        }
    }
    assert!(
        failed.len() <= 2,
        "{} of 20 failed:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

#[test]
fn a_mistake_in_an_editions_image_is_named_in_its_terms() {
    // (edition, image, the mistake's change, its name, a word of the edition's own fix)
    let acne = |m: Methods| Methods { margin: false, ..m };
    let cases: [(Edition, u32, &str, &str); 3] = [
        (Edition::V4, 9, "acne", "interval(0.001, infinity)"),
        (
            Edition::V3,
            16,
            "glass-without-schlick",
            "10.3 Total Internal Reflection",
        ),
        (Edition::V4, 13, "no-gamma", "9.5 Using Gamma Correction"),
    ];
    for (edition, image, name, words) in cases {
        let stage = find(edition, image).unwrap();
        let (methods, gamma) = match name {
            "acne" => (acne(stage.methods), stage.levels.gamma()),
            "glass-without-schlick" => (
                Methods {
                    glass: common::editions::methods::Glass::TotalInternalReflection,
                    ..stage.methods
                },
                stage.levels.gamma(),
            ),
            _ => (stage.methods, Gamma::Clamped),
        };
        let request = Request {
            scene: Some(Scene::of_stage(stage)),
            ..FOUND
        };
        let o = judge(
            &png(stage, methods, 4200 + u64::from(image), gamma),
            &request,
        );
        assert!(!o.matches, "{}", account(&o));
        assert_eq!(first_mistake(&o), Some(name), "{}", account(&o));
        let text = &o.explained[0].mistake.text;
        assert!(text.contains(words), "{text}");
    }
}

#[test]
fn the_acne_of_v4s_image_9_is_its_images_7_and_8() {
    // The shadow acne v4's Image 9 fixes is the picture of its Images 7 and 8: judged as Image
    // 9 it is the mistake and the verdict says so; found by itself it matches them.
    let nine = find(Edition::V4, 9).unwrap();
    let bytes = png(
        nine,
        Methods {
            margin: false,
            ..nine.methods
        },
        4309,
        Gamma::Clamped,
    );
    let as_nine = judge(
        &bytes,
        &Request {
            scene: Some(Scene::of_stage(nine)),
            ..FOUND
        },
    );
    assert_eq!(
        first_mistake(&as_nine),
        Some("acne"),
        "{}",
        account(&as_nine)
    );
    assert!(
        as_nine
            .notes
            .iter()
            .any(|n| n.contains("v4's Images 7 and 8")),
        "{}",
        account(&as_nine)
    );
    let found = judge(&bytes, &FOUND);
    assert!(found.matches, "{}", account(&found));
    assert!(["v4's Image 7", "v4's Image 8"].contains(&found.scene.label().as_str()));
    assert!(
        found
            .notes
            .iter()
            .any(|n| n.contains("v4's Image 9 fixes it")),
        "{}",
        account(&found)
    );
}

#[test]
fn a_chapter_renders_its_editions_images() {
    // `ch07-diffuse --edition v4` is the last of v4's images of chapter 7's stage.
    use common::editions::flag::EditionArgs;
    use common::plumbing::cli::RenderArgs;
    let render: RenderArgs<200, 100, 100> = RenderArgs::default();
    let args = EditionArgs::<7> {
        edition: Some(Edition::V4),
        image: None,
    };
    assert_eq!(args.stage().unwrap().unwrap().image, 12);
    let job: EditionJob = args.open_render(&render).unwrap().unwrap();
    assert_eq!(
        (job.job.settings.width, job.job.settings.height),
        (400, 225)
    );
    assert_eq!(job.job.settings.sampling.samples(), 100);
    let wrong = EditionArgs::<7> {
        edition: Some(Edition::V4),
        image: Some(18),
    };
    let e = wrong.stage().unwrap_err().to_string();
    assert!(
        e.contains("7, 8, 9, 10, 11, 12") && e.contains("chapter 9's"),
        "{e}"
    );
}
