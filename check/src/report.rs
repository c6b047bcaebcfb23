//! Beyond the book: the check's words — the verdict line, the ranked mistakes, and `--list`.

use crate::mistake::NAMES;
use crate::run::Outcome;
use crate::scene::Scene;
use common::editions::Edition;
use common::editions::stage;

/// The verdict, the first line of stdout: `FILE: matches chNN-name (...)` or
/// `FILE: differs from chNN-name: ...`.
#[must_use]
pub fn verdict(file: &str, o: &Outcome) -> String {
    let mut figures = vec![o.book.figure.clone()];
    if let Some(n) = o.samples {
        figures.push(format!("at {n} spp"));
    }
    figures.extend(o.notes.iter().cloned());
    let label = o.scene.label();
    if let (true, Some(wrong)) = (o.matches, o.scene.stage().and_then(|s| s.wrong)) {
        let stage = o.scene.stage().expect("a stage");
        format!(
            "{file}: is {label}, \"{}\" ({}): {wrong} ({})",
            stage.caption,
            stage.section,
            figures.join("; ")
        )
    } else if o.matches {
        format!("{file}: matches {label} ({})", figures.join("; "))
    } else {
        let (first, rest) = figures.split_first().expect("a figure");
        let mut line = format!("{file}: differs from {label}: {first}");
        if !rest.is_empty() {
            line.push_str(&format!(" ({})", rest.join("; ")));
        }
        line
    }
}

/// The lines after the verdict: each explaining mistake, best first, or an honest "nothing".
#[must_use]
pub fn explanations(o: &Outcome) -> Vec<String> {
    if o.matches {
        return Vec::new();
    }
    let line = |r: &crate::run::Ranked| format!("mistake: {}: {}", r.mistake.name, r.mistake.text);
    let mut out: Vec<String> = o.explained.iter().map(line).collect();
    if o.fully_explained() {
        return out;
    }
    let what = if out.is_empty() {
        "no mistake the check knows explains it"
    } else {
        "the mistake above explains most, not all, of it"
    };
    let worst = o.explained.first().map_or(&o.book, |r| &r.judgement).worst;
    out.push(format!(
        "unexplained: {what}; it differs most {}",
        worst.describe()
    ));
    for r in &o.nearest {
        out.push(format!("nearest {}", line(r)));
    }
    out
}

/// What `check --list` prints: the chapters and their scenes, then the mistakes.
#[must_use]
pub fn list() -> String {
    let mut out = String::from("chapters and scenes (--chapter N [--scene NAME]):\n");
    for s in Scene::ALL {
        let scene = s
            .scene_name()
            .map_or(String::new(), |n| format!(" --scene {n}"));
        let samples = s
            .book_samples()
            .map_or("exact".to_owned(), |n| format!("{n} spp"));
        let (w, h) = s.book_size();
        out.push_str(&format!(
            "  --chapter {}{scene}: {}, {}, {w}x{h}, {samples}\n",
            s.chapter(),
            s.package(),
            s.what()
        ));
    }
    for edition in [Edition::V3, Edition::V4] {
        out.push_str(&format!(
            "{edition}'s images (--edition {edition} --image N):\n"
        ));
        for s in stage::all().iter().filter(|s| s.edition == edition) {
            let samples = s.samples.map_or("exact".to_owned(), |n| format!("{n} spp"));
            let (w, h) = s.size;
            let wrong = if s.wrong.is_some() {
                " (the text's picture of a mistake)"
            } else {
                ""
            };
            out.push_str(&format!(
                "  --image {}: {}{wrong}, {w}x{h}, {samples}; {} (ch{:02} --edition {edition} --image {})\n",
                s.image,
                s.caption,
                s.section,
                s.chapter,
                s.image
            ));
        }
    }
    out.push_str("mistakes:\n");
    for (name, what) in NAMES.iter().chain(crate::later::NAMES.iter()) {
        out.push_str(&format!("  {name}: {what}\n"));
    }
    out
}
