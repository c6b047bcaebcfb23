//! Correct pictures from the independent C++ programs of `tests/reference` (their own
//! generator, their own seeds, 32-bit floats) are judged to match, for every chapter's scene,
//! at the book's settings and at another size and sample count, with and without `--chapter`.

use crate::support;

use check::Scene;
use support::{account, book_image, check, early_image, program_scene};

fn early_args(scene: Scene) -> Vec<&'static str> {
    match scene {
        Scene::Ch05Single => vec!["5", "single"],
        Scene::Ch05World => vec!["5", "world"],
        s => vec![["1", "2", "3", "4"][s.chapter() as usize - 1]],
    }
}

#[test]
fn chapters_1_to_5_match_at_the_books_size_and_another() {
    for scene in &Scene::ALL[..6] {
        for size in [None, Some(["120", "80"])] {
            let mut args = early_args(*scene);
            if let Some(s) = size {
                args.extend(s);
            }
            let file = early_image(&args, &[]);
            let o = check(&file, Some(*scene), None);
            assert!(o.matches, "{scene:?} {size:?}: {}", account(&o));
            // Chapters 1 and 2 draw the same picture: either is a match without --chapter.
            let found = check(&file, None, None);
            assert!(found.matches, "{scene:?} undetected: {}", account(&found));
            if !matches!(scene, Scene::Ch01 | Scene::Ch02) {
                assert_eq!(found.scene, *scene, "{}", account(&found));
            }
        }
    }
}

/// [`support::at_most_one_failed`] for the nine scenes of chapters 6 to 12: 0.34 % by chance.
fn at_most_one_wrong(outcomes: Vec<(Scene, Option<String>)>) {
    support::at_most_one_failed(
        outcomes
            .into_iter()
            .map(|(scene, f)| (format!("{scene:?}"), f))
            .collect(),
    );
}

#[test]
fn chapters_6_to_12_match_at_the_books_settings() {
    let outcomes = Scene::ALL[6..]
        .iter()
        .enumerate()
        .map(|(n, scene)| {
            // The cover at the book's 1200x800 takes the C++ program minutes: a quarter of it.
            let (w, h) = if *scene == Scene::Ch12 {
                (300, 200)
            } else {
                scene.book_size()
            };
            let samples = scene.book_samples().unwrap();
            let file = book_image(program_scene(*scene), w, h, samples, 11 + n as u64, &[]);
            let o = check(&file, None, None);
            let right = o.matches && o.scene == *scene && o.samples == Some(samples);
            (*scene, (!right).then(|| account(&o)))
        })
        .collect();
    at_most_one_wrong(outcomes);
}

#[test]
fn chapters_6_to_12_match_at_another_size_and_sample_count() {
    let outcomes = Scene::ALL[6..]
        .iter()
        .enumerate()
        .map(|(n, scene)| {
            let file = book_image(program_scene(*scene), 96, 64, 30, 40 + n as u64, &[]);
            let o = check(&file, Some(*scene), Some(30));
            (*scene, (!o.matches).then(|| account(&o)))
        })
        .collect();
    at_most_one_wrong(outcomes);
}

#[test]
fn glass_at_a_few_samples_matches_by_measured_levels_where_a_normal_model_fails() {
    // At 10 spp a glass pixel's mean colour is far from normal (rare bright paths through the
    // rim): the normal model's expected level is off by a tenth of its spread, and a 16x16 block
    // adds that up to a false alarm. The levels measured in groups of 10 of our samples hold.
    use check::chapters::{self, Grouping, Variant};
    use check::expect::{expected, expected_measured};
    use check::judge::judge_noisy;
    use check::run::{SEED, book_encoding};
    let (scene, n) = (Scene::Ch11, 10);
    let encoding = book_encoding(scene, 255);
    let level = |c: f64| encoding.level(c);
    let grouping = Grouping {
        samples: n,
        level: &level,
    };
    let settings = chapters::settings(scene, 200, 100, check::run::FEWEST_SAMPLES, SEED);
    let m = chapters::moments_grouped(scene, Variant::default(), &settings, Some(grouping));
    let (modelled, measured) = (
        expected(&m, encoding, n),
        expected_measured(&m, encoding, n),
    );
    // Over 100 of the C++ program's seeds the normal model called 43 wrong and the measured
    // levels 1. At 60 seeds, fewer than 12 of the model's (its rate 20 %) or more than 4 of the
    // measured (6.7 %) happen by chance with probability about 1e-4 and 3e-4 (binomial, at 43 %
    // and 1 %; 6e-3 if the measured rate were 2 %).
    let (mut model_alarms, mut alarms) = (0, 0);
    for seed in 3000..3060 {
        let file = book_image("11", 200, 100, n, seed, &[]);
        let picture = check::decode(&file).unwrap();
        model_alarms += u32::from(!judge_noisy(&picture, &modelled).pass);
        alarms += u32::from(!judge_noisy(&picture, &measured).pass);
    }
    assert!(
        model_alarms >= 12,
        "the normal model's false alarms: {model_alarms} of 60"
    );
    assert!(
        alarms <= 4,
        "false alarms with measured levels: {alarms} of 60"
    );
}

#[test]
fn chapter_8_as_its_listing_prints_it_matches_as_the_books_own_version() {
    // The C++ program with the centre sphere's albedo as chapter 8's listing prints it (a blue;
    // the pictures are pink): no mistake, so it matches, saying which version.
    support::two_of_three(|k| {
        let file = book_image("8", 100, 50, 100, 90 + k, &["LISTED_ALBEDO"]);
        let o = check(&file, None, None);
        let listed = o.version.as_ref().is_some_and(|v| v.name == "as-listed");
        if o.matches && listed && o.scene == Scene::Ch08 {
            Ok(())
        } else {
            Err(account(&o))
        }
    });
}
