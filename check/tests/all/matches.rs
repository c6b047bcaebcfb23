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

#[test]
fn chapters_6_to_12_match_at_the_books_settings() {
    for (n, scene) in Scene::ALL[6..].iter().enumerate() {
        // The cover at the book's 1200x800 takes the C++ program minutes: a quarter of it.
        let (w, h) = if *scene == Scene::Ch12 {
            (300, 200)
        } else {
            scene.book_size()
        };
        let samples = scene.book_samples().unwrap();
        let file = book_image(program_scene(*scene), w, h, samples, 11 + n as u64, &[]);
        let o = check(&file, None, None);
        assert!(o.matches, "{scene:?}: {}", account(&o));
        assert_eq!(o.scene, *scene, "{}", account(&o));
        assert_eq!(o.samples, Some(samples));
    }
}

#[test]
fn chapters_6_to_12_match_at_another_size_and_sample_count() {
    for (n, scene) in Scene::ALL[6..].iter().enumerate() {
        let file = book_image(program_scene(*scene), 96, 64, 30, 40 + n as u64, &[]);
        let o = check(&file, Some(*scene), Some(30));
        assert!(o.matches, "{scene:?}: {}", account(&o));
    }
}
