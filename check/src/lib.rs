//! Beyond the book: `check`, which answers the question readers of the book ask most — does my
//! picture match the book's, and if not, which mistake is it?
//!
//! The learner's file is decoded ([`decode`]), the book's picture is rendered at its size through
//! the chapters ([`chapters`], the one adapter to them), and each pixel's expected level is a
//! distribution at the learner's sample count ([`expect`]). The picture is judged against it
//! ([`judge`]), and where it differs, every known mistake ([`mistake`]) is rendered or made by a
//! transform and ranked by how well it explains the picture ([`run`]).

pub mod chapters;
pub mod decode;
pub mod detect;
pub mod diff;
pub mod expect;
pub mod judge;
pub mod mistake;
pub mod noise;
pub mod report;
pub mod run;
pub mod scene;

pub use decode::{Picture, decode};
pub use run::{Outcome, Request};
pub use scene::Scene;

/// How many of the nearest scenes are checked in full when no chapter is given.
const TRIED: usize = 3;

/// Checks `picture`: against the scene asked for, or the nearest one that matches.
#[must_use]
pub fn check(picture: &Picture, request: &Request) -> Outcome {
    let near = detect::nearest(picture);
    let best = near[0];
    let looks_like = |s: Scene| match (s, s.scene_name()) {
        (Scene::Ch01 | Scene::Ch02, _) => {
            "this looks like chapters 1 and 2's scene (they draw the same picture)".to_owned()
        }
        (_, Some(name)) => format!("this looks like chapter {}'s {name} scene", s.chapter()),
        (_, None) => format!("this looks like chapter {}'s scene", s.chapter()),
    };
    if let Some(scene) = request.scene {
        let mut outcome = run::check_scene(picture, scene, request);
        let given = near
            .iter()
            .find(|(s, _)| *s == scene)
            .map_or(f64::MAX, |n| n.1);
        if best.0 != scene && best.1 < 0.5 * given && !outcome.matches {
            outcome.notes.insert(0, looks_like(best.0));
        }
        return outcome;
    }
    // The nearest scene that matches; else the nearest a mistake explains; else the nearest.
    // The book's pictures first, each a render: the mistakes, many renders, only if none
    // matches.
    let mut begun = Vec::new();
    for &(scene, distance) in near.iter().take(TRIED) {
        if distance > 2.0 * best.1 + 4.0 {
            break;
        }
        let b = run::begin(picture, scene, request);
        if b.matches() {
            let mut outcome = b.finish();
            outcome.notes.insert(0, looks_like(scene));
            return outcome;
        }
        begun.push(b);
    }
    let mut tried = Vec::new();
    for b in begun {
        let mut outcome = b.finish();
        outcome.notes.insert(0, looks_like(outcome.scene));
        if outcome.fully_explained() {
            return outcome;
        }
        tried.push(outcome);
    }
    tried.swap_remove(0)
}
