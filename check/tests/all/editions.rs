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
    png_at(stage, methods, stage.samples.unwrap_or(1), seed, gamma)
}

/// As [`png`], at `samples` samples per pixel.
fn png_at(stage: &Stage, methods: Methods, samples: u32, seed: u64, gamma: Gamma) -> Vec<u8> {
    let (w, h) = (WIDTH, height_for(stage, WIDTH));
    let s = settings(stage, w, h, samples).seed(seed);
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
    // A stage of each kind from each edition at their own samples (every image of both, at
    // another size and count, is the C++ program's test in `edition_programs.rs`).
    let cases: [(Edition, u32); 10] = [
        (Edition::V3, 1),
        (Edition::V3, 4),
        (Edition::V3, 9),
        (Edition::V3, 15),
        (Edition::V3, 20),
        (Edition::V4, 3),
        (Edition::V4, 6),
        (Edition::V4, 10),
        (Edition::V4, 14),
        (Edition::V4, 18),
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
    // At the check's 1 % per image, two or more of ten fail by chance 0.4 % of the time.
    assert!(
        failed.len() <= 1,
        "{} of 10 failed:\n{}",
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
fn the_books_own_versions_of_an_image_match() {
    // v4's Image 14 as its picture was made (a fuzz that never absorbs) and as its author's
    // program makes it (fuzz in the unit ball): neither is a mistake, each matches as itself.
    use common::editions::methods::Fuzz;
    let stage = find(Edition::V4, 14).unwrap();
    let request = Request {
        scene: Some(Scene::of_stage(stage)),
        ..FOUND
    };
    let versions = [
        (
            "as-published",
            Methods {
                absorbs: false,
                ..stage.methods
            },
        ),
        (
            "as-the-program",
            Methods {
                fuzz: Fuzz::InBall,
                ..stage.methods
            },
        ),
    ];
    for (k, (name, methods)) in versions.into_iter().enumerate() {
        crate::support::two_of_three(|seed| {
            let bytes = png(
                stage,
                methods,
                4400 + 10 * k as u64 + seed,
                stage.levels.gamma(),
            );
            let o = judge(&bytes, &request);
            if o.matches && o.version.as_ref().is_some_and(|v| v.name == name) {
                Ok(())
            } else {
                Err(format!("{name}: {}", account(&o)))
            }
        });
    }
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

/// `stage` rendered at its own size with `seed`, decoded.
fn whole(stage: &Stage, seed: u64) -> Picture {
    let (w, h) = stage.size;
    let s = settings(stage, w, h, stage.samples.unwrap_or(1)).seed(seed);
    let sampler = StageSampler::new(stage, stage.methods, w, h);
    let rendered = render(&s, |u, v, x| sampler.color(u, v, x));
    let mut out = Vec::new();
    let gamma = stage.levels.gamma();
    rendered.image.write(&mut out, Format::Png, gamma).unwrap();
    check::decode(&out).unwrap()
}

/// A 40x40 crop of `left` at `a` beside one of `right` at `b`.
fn montage(left: &Picture, a: (u32, u32), right: &Picture, b: (u32, u32)) -> Picture {
    let mut levels = Vec::new();
    for y in 0..40 {
        for (p, (x0, y0)) in [(left, a), (right, b)] {
            for x in 0..40 {
                levels.extend((0..3).map(|k| p.level(x0 + x, y0 + y, k)));
            }
        }
    }
    Picture {
        width: 80,
        height: 40,
        levels,
        ..left.clone()
    }
}

#[test]
fn a_montage_of_before_and_after_is_judged_as_the_image_it_shows() {
    // As the editions publish their Image 6: a crop of Image 5 across the sphere's edge and the
    // horizon beside the same pixels (one row lower, as v3's) of a render of Image 6.
    let (five, six) = (find(Edition::V4, 5).unwrap(), find(Edition::V4, 6).unwrap());
    let before = whole(five, 0);
    crate::support::two_of_three(|seed| {
        let after = whole(six, 4500 + seed);
        let picture = montage(&before, (116, 104), &after, (116, 105));
        let o = check::check(&picture, &FOUND);
        let said = o.notes.iter().any(|n| {
            n.contains("v4's Image 5's pixels x 116-155, y 104-143")
                && n.contains("v4's Image 6's pixels x 116-155, y 105-144")
        });
        if o.matches && said && o.scene.label() == "v4's Image 6" {
            Ok(())
        } else {
            Err(account(&o))
        }
    });
    // Its power: the jagged crop twice (no antialiasing after) is no match.
    let twice = montage(&before, (116, 104), &before, (116, 105));
    let o = check::check(&twice, &FOUND);
    assert!(!o.matches, "{}", account(&o));
}

#[test]
fn strips_of_renders_side_by_side_are_judged_as_the_composite() {
    // As v4 publishes its gamut pictures (Images 11 and 12): five 80-pixel strips of the two
    // diffuse spheres rendered at reflectance 10 % to 90 %, each from its own render.
    use common::editions::stage::{Picture as Drawn, World};
    let twelve = find(Edition::V4, 12).unwrap();
    // Each strip rendered by itself: its 80 columns of the 400x225 image's rays.
    let strips = |order: [u8; 5], seed: u64| {
        let mut out = vec![0_u8; 400 * 225 * 3];
        for (k, &r) in order.iter().enumerate() {
            let stage = Stage {
                picture: Drawn::Traced(World::Diffuse(f64::from(r) / 100.0)),
                ..*twelve
            };
            let sampler = StageSampler::new(&stage, stage.methods, 400, 225);
            let s = settings(&stage, 80, 225, 100).seed(seed + u64::from(r));
            let x0 = 80.0 * k as f64;
            let strip = render(&s, |u, v, x| sampler.color((x0 + 80.0 * u) / 400.0, v, x));
            let rgb = strip.image.to_rgb8(stage.levels.gamma());
            for (y, row) in rgb.chunks(80 * 3).enumerate() {
                let at = 3 * (y * 400 + 80 * k);
                out[at..at + 240].copy_from_slice(row);
            }
        }
        Picture {
            width: 400,
            height: 225,
            maxval: 255,
            levels: out.into_iter().map(u16::from).collect(),
            past_maxval: 0,
            jpeg: None,
        }
    };
    let request = Request {
        scene: Some(Scene::of_stage(twelve)),
        ..FOUND
    };
    crate::support::two_of_three(|k| {
        let o = check::check(&strips([10, 30, 50, 70, 90], 4600 + 100 * k), &request);
        let said = o
            .notes
            .iter()
            .any(|n| n.contains("0.1, 0.3, 0.5, 0.7, 0.9"));
        if o.matches && said {
            Ok(())
        } else {
            Err(account(&o))
        }
    });
    // Its power: the strips in the other order are no composite of the book's.
    let reversed = strips([90, 70, 50, 30, 10], 4900);
    assert!(check::composite::judge(&reversed, twelve).is_none());
}

#[test]
fn v4s_program_cover_matches_as_the_program() {
    // v4's finished program renders the cover at 10 spp with max_depth 20 and its metal fuzz in
    // the unit ball (its text: 500 spp, 50, a unit vector): no mistake.
    use common::editions::methods::Fuzz;
    let cover = find(Edition::V4, 23).unwrap();
    let program = Methods {
        fuzz: Fuzz::InBall,
        depth: Some(20),
        ..cover.methods
    };
    crate::support::two_of_three(|k| {
        let bytes = png_at(cover, program, 10, 4700 + k, cover.levels.gamma());
        as_the_program(&judge(&bytes, &FOUND), "v4's Image 23")
    });
}

/// Whether `o` matches `label` as its author's program at 10 spp.
fn as_the_program(o: &check::Outcome, label: &str) -> Result<(), String> {
    let named = o
        .version
        .as_ref()
        .is_some_and(|v| v.name == "as-the-program");
    if o.matches && named && o.samples == Some(10) && o.scene.label() == label {
        Ok(())
    } else {
        Err(account(o))
    }
}

#[test]
fn v3s_program_cover_matches_as_the_program() {
    // v3's finished program renders the cover at 16:9 and 10 spp (its text: 3:2 at 500): no
    // mistake, though its shape is not the text's.
    let cover = find(Edition::V3, 21).unwrap();
    let program = Stage {
        aspect: (16, 9),
        ..*cover
    };
    crate::support::two_of_three(|k| {
        let bytes = png_at(
            &program,
            program.methods,
            10,
            4800 + k,
            program.levels.gamma(),
        );
        as_the_program(&judge(&bytes, &FOUND), "v3's Image 21")
    });
}
