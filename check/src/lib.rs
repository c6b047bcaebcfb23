//! Beyond the book: `check`, which answers the question readers of the book ask most — does my
//! picture match the book's, and if not, which mistake is it?
//!
//! The learner's file is decoded ([`decode`]), the book's picture is rendered at its size through
//! the chapters ([`chapters`], the one adapter to them), and each pixel's expected level is a
//! distribution at the learner's sample count ([`expect`]). The picture is judged against it
//! ([`judge`]), and where it differs, every known mistake ([`mistake`]) is rendered or made by a
//! transform and ranked by how well it explains the picture ([`run`]).

pub mod asked;
pub mod chapters;
pub mod close;
pub mod composite;
pub mod compressed;
pub mod decode;
pub mod detect;
pub mod diff;
pub mod expect;
pub mod judge;
pub mod kept;
pub mod later;
pub mod mistake;
pub mod montage;
pub mod noise;
pub mod report;
pub mod run;
pub mod scene;

pub use asked::Asked;
pub use decode::{Picture, decode};
pub use run::{Outcome, Request};
pub use scene::Scene;

use crate::chapters::Variant;
use crate::mistake::Change;
use common::editions::picture::height_for;

/// How many of the nearest scenes are checked in full when no chapter is given.
const TRIED: usize = 3;

/// Checks `picture`: against the scene asked for, or the nearest one that matches.
#[must_use]
pub fn check(picture: &Picture, request: &Request) -> Outcome {
    let mut outcome = check_levels(picture, request);
    if !outcome.matches && !outcome.fully_explained() {
        // Two crops side by side, as the editions' Image 6 is: judged as that.
        let among = request
            .scene
            .map(|s| vec![s])
            .or_else(|| request.among.clone());
        if let Some(found) = montage::find(picture, among.as_deref()) {
            outcome = found.outcome();
        }
    }
    if let Some(stage) = outcome.scene.stage() {
        let first = outcome.explained.first().map(|r| r.mistake.name);
        let said = outcome.version.is_some() || outcome.assembled;
        let dev = outcome
            .version
            .as_ref()
            .is_some_and(|v| matches!(v.change, Change::Render(Variant { dev: Some(_), .. })));
        let notes = later::notes(stage, outcome.matches, (said, dev), first);
        outcome.notes.extend(notes);
    }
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
    let near = detect::nearest(picture, request.among.as_deref());
    let best = near[0];
    let looks_like = |s: Scene| match (s, s.scene_name()) {
        (Scene::Later(_), _) => format!("this looks like {}", s.label()),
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
    // The unsampled scenes cost a sample a pixel: every near one is tried, not counted among
    // the few, and of those that match the one nearest to the levels wins (v3's and v4's red
    // spheres differ only at their edges).
    // A scene drawn at the picture's shape is the likelier reading: of two that match (2016's
    // chapter 6 and v4's Image 6 draw the same normals at 2:1), it wins.
    let shaped = |s: Scene| match s.stage() {
        // The height the edition's program gives the picture's width.
        Some(stage) => height_for(stage, picture.width) == picture.height,
        None => {
            let (w, h) = s.book_size();
            u64::from(w) * u64::from(picture.height) == u64::from(h) * u64::from(picture.width)
        }
    };
    // The near scenes, those of the picture's shape first, each kind nearest first.
    let mut near: Vec<(Scene, f64)> = near
        .into_iter()
        .filter(|n| detect::near_enough(n.1, best.1))
        .collect();
    near.sort_by_key(|n| !shaped(n.0));
    let mut begun = Vec::new();
    let mut exact: Option<run::Begun<'_>> = None;
    let mut unshaped: Option<run::Begun<'_>> = None;
    let mut sampled = 0;
    for &(scene, _) in &near {
        if sampled == TRIED && exact.is_some() {
            break;
        }
        let unsampled = scene.book_samples().is_none();
        if !unsampled && sampled == TRIED {
            continue;
        }
        let b = run::begin(picture, scene, request);
        if b.matches() && unsampled {
            if exact.as_ref().is_none_or(|e| b.score() < e.score()) {
                exact = Some(b);
            }
            continue;
        }
        // An exact match already found is the stronger: no noisy picture matches to a level.
        if b.matches() && exact.is_none() {
            if !shaped(scene) {
                sampled += 1;
                unshaped.get_or_insert(b);
                continue;
            }
            let mut outcome = b.finish();
            outcome.notes.insert(0, looks_like(scene));
            return outcome;
        }
        if !unsampled {
            sampled += 1;
        }
        begun.push(b);
    }
    if let Some(b) = exact.or(unshaped) {
        let mut outcome = b.finish();
        outcome.notes.insert(0, looks_like(outcome.scene));
        return outcome;
    }
    // A mistake of a scene drawn at the picture's shape explains it before one of a scene of
    // another shape (a 2016 chapter 7 picture with the true Lambertian is also v4's Image 10
    // written with gamma, but at 2016's size it is the 2016 reader's mistake).
    let mut tried = Vec::new();
    let mut explained: Option<Outcome> = None;
    for b in begun {
        let mut outcome = b.finish();
        outcome.notes.insert(0, looks_like(outcome.scene));
        if outcome.fully_explained() {
            if shaped(outcome.scene) {
                return outcome;
            }
            explained.get_or_insert(outcome);
            continue;
        }
        tried.push(outcome);
    }
    explained.unwrap_or_else(|| nearest_judged(tried))
}

/// Of outcomes none of which explains the picture (the coarse look's nearest first), the one
/// whose full judgement came nearest: the coarse look's nearest need not be (v3's and v4's
/// pictures of one stage are nearly alike, and a picture of v3's Image 12 one block past its
/// limit was named as v4's Image 14). Scores compare only between scenes judged alike (a χ²
/// per block for the sampled, squared levels for the exact): those of the coarse nearest's kind.
#[must_use]
pub fn nearest_judged(mut tried: Vec<Outcome>) -> Outcome {
    let sampled = |o: &Outcome| o.scene.book_samples().is_some();
    let kind = tried.first().map(sampled);
    let nearest = (0..tried.len())
        .filter(|&i| Some(sampled(&tried[i])) == kind)
        .min_by(|&a, &b| tried[a].book.score.total_cmp(&tried[b].book.score))
        .unwrap_or(0);
    tried.swap_remove(nearest)
}
