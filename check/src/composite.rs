//! Beyond the book: a picture made of vertical strips of several renders, as v4 publishes its
//! gamut images (Images 11 and 12: five strips of its two diffuse spheres at reflectance 10 %
//! to 90 %). Each strip is judged, as any sampled picture is, against the same columns of the
//! render at its own reflectance.

use crate::chapters::Variant;
use crate::decode::Picture;
use crate::expect::Expected;
use crate::judge::{Judgement, judge_noisy};
use crate::run::{Outcome, expected_render};
use crate::scene::Scene;
use common::editions::stage::Stage;

/// Columns `x0..x0 + w` of a picture or an expectation's three values a pixel.
fn columns<T: Copy>(v: &[T], width: u32, x0: u32, w: u32) -> Vec<T> {
    v.chunks(3 * width as usize)
        .flat_map(|row| row[3 * x0 as usize..3 * (x0 + w) as usize].iter().copied())
        .collect()
}

/// Columns `x0..x0 + n` of the render of `stage` at `reflectance` per cent, as a learner at its
/// samples would write them.
fn strip_render(stage: &Stage, reflectance: u8, (x0, n): (u32, u32), maxval: u32) -> Expected {
    let variant = Variant {
        reflectance: Some(reflectance),
        counted: Some(stage.size),
        columns: Some((x0, n)),
        ..Variant::default()
    };
    let scene = Scene::of_stage(stage);
    let samples = stage.samples.unwrap_or(1);
    expected_render(scene, variant, (n, stage.size.1), samples, maxval)
}

/// `picture` judged as `stage`'s published composite, if the stage's picture is one, the
/// picture is of its size and every strip matches (judged left to right, the first that
/// differs ends it: a picture that is not one costs a render or two).
#[must_use]
pub fn judge(picture: &Picture, stage: &Stage) -> Option<Outcome> {
    let strips = stage.published.and_then(|p| p.strips)?;
    let fits = stage.size == (picture.width, picture.height)
        && picture.width.is_multiple_of(strips.len() as u32);
    if !fits {
        return None;
    }
    let (w, h) = (picture.width, picture.height);
    let sw = w / strips.len() as u32;
    let mut judged: Vec<Judgement> = Vec::new();
    let mut whole = Expected {
        width: w,
        height: h,
        mean: vec![0.0; picture.levels.len()],
        variance: vec![0.0; picture.levels.len()],
        pixel_variance: vec![0.0; picture.levels.len()],
        samples: stage.samples.unwrap_or(1),
        maxval: picture.maxval,
    };
    for (k, &r) in strips.iter().enumerate() {
        let x0 = k as u32 * sw;
        let strip = strip_render(stage, r, (x0, sw), picture.maxval);
        let mine = Picture {
            width: sw,
            levels: columns(&picture.levels, w, x0, sw),
            ..picture.clone()
        };
        let mut j = judge_noisy(&mine, &strip);
        if !j.pass {
            return None;
        }
        j.worst.x0 += x0;
        j.worst.x1 += x0;
        judged.push(j);
        // The strip into the whole expectation, for `--diff`.
        for y in 0..h as usize {
            let (to, from) = (3 * (y * w as usize + x0 as usize), 3 * y * sw as usize);
            let n = 3 * sw as usize;
            whole.mean[to..to + n].copy_from_slice(&strip.mean[from..from + n]);
            whole.variance[to..to + n].copy_from_slice(&strip.variance[from..from + n]);
            whole.pixel_variance[to..to + n].copy_from_slice(&strip.pixel_variance[from..from + n]);
        }
    }
    // The verdict's figure is the strip furthest off.
    let book = judged
        .into_iter()
        .max_by(|a, b| a.worst.z.abs().total_cmp(&b.worst.z.abs()))
        .expect("a strip");
    let percents: Vec<String> = strips
        .iter()
        .map(|r| format!("{}", f64::from(*r) / 100.0))
        .collect();
    let note = format!(
        "a composite of {} strips {sw} pixels wide, left to right from renders at reflectance {}, each matching its render's same columns",
        strips.len(),
        percents.join(", ")
    );
    Some(Outcome {
        scene: Scene::of_stage(stage),
        matches: true,
        book,
        samples: stage.samples,
        estimate: None,
        notes: vec![note],
        explained: Vec::new(),
        nearest: Vec::new(),
        expected: whole,
        version: None,
        assembled: true,
    })
}
