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
    let mut outcome = check_levels(picture, request);
    if picture.past_maxval > 0 {
        past_maxval(&mut outcome, picture);
    }
    outcome
}

/// A text file with values past its maxval differs whatever its levels show: the wrapping
/// mistake comes first, and what the levels say (read as maxval) follows it.
fn past_maxval(outcome: &mut Outcome, picture: &Picture) {
    let m = picture.maxval;
    let levels_say = if outcome.matches {
        format!("read as {m}, it matches otherwise: {}", outcome.book.figure)
    } else {
        format!("read as {m}: {}", outcome.book.figure)
    };
    let explained = outcome.matches || outcome.fully_explained();
    outcome.notes.insert(0, levels_say);
    outcome.book.figure = format!(
        "{} values are {}, past the file's maxval {m}",
        picture.past_maxval,
        m + 1
    );
    outcome.matches = false;
    outcome.explained.retain(|r| r.mistake.name != "wrap");
    let judgement = run::Ranked {
        mistake: mistake::wrap_as_text(m),
        judgement: judge::Judgement {
            pass: explained,
            score: 0.0,
            figure: outcome.book.figure.clone(),
            worst: outcome.book.worst,
        },
    };
    outcome.explained.insert(0, judgement);
    if explained {
        outcome.nearest.clear();
    }
}

/// Checks `picture`'s levels, as [`check`] does, leaving aside values past its maxval.
fn check_levels(picture: &Picture, request: &Request) -> Outcome {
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
