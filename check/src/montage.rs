//! Beyond the book: a picture made of two crops side by side, before and after a stage, as the
//! editions publish their antialiasing image (Image 6 of v3 and v4 is one 80x40 montage). It
//! is found by its content: the left half is searched for, to a level, in every unsampled
//! image; the right half is judged, as any sampled picture is, against the same pixels of the
//! image that samples the same scene.

use crate::chapters::Variant;
use crate::decode::Picture;
use crate::expect::Expected;
use crate::judge::{Judgement, judge_noisy};
use crate::run::{Outcome, expected_render, tolerance};
use crate::scene::Scene;
use common::editions::Edition;
use common::editions::stage::{self, Stage};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Where a montage's halves come from.
pub struct Found {
    /// The image of the left half, unsampled.
    pub before: &'static Stage,
    /// The image of the right half: the same scene, sampled.
    pub after: &'static Stage,
    /// The left crop's left column and top row in `before`.
    pub at: (u32, u32),
    /// The right crop's in `after`.
    pub right_at: (u32, u32),
    /// The right half against the same pixels of `after`.
    pub judgement: Judgement,
    /// The whole montage's expected picture, for `--diff`.
    pub expected: Expected,
}

/// The two halves of `picture`, if it has an even width.
fn halves(picture: &Picture) -> Option<(Picture, Picture)> {
    let (w, h) = (picture.width, picture.height);
    if w < 2 || w % 2 != 0 || h == 0 {
        return None;
    }
    let half = |from: u32| Picture {
        width: w / 2,
        height: h,
        maxval: picture.maxval,
        levels: (0..h)
            .flat_map(|y| (from..from + w / 2).map(move |x| (x, y)))
            .flat_map(|(x, y)| (0..3).map(move |k| picture.level(x, y, k)))
            .collect(),
        past_maxval: 0,
        jpeg: None,
    };
    Some((half(0), half(w / 2)))
}

/// The `w` × `h` crop of `e` at `(x0, y0)`.
fn crop(e: &Expected, (x0, y0): (u32, u32), w: u32, h: u32) -> Expected {
    let take = |v: &[f64]| -> Vec<f64> {
        (y0..y0 + h)
            .flat_map(|y| {
                let p = 3 * (y as usize * e.width as usize + x0 as usize);
                v[p..p + 3 * w as usize].iter().copied()
            })
            .collect()
    };
    Expected {
        width: w,
        height: h,
        mean: take(&e.mean),
        variance: take(&e.variance),
        pixel_variance: take(&e.pixel_variance),
        ..e.clone()
    }
}

/// The first place where `part` is `whole`'s pixels to a level, left to right, top down, and
/// how many levels off it is there in all.
fn place(part: &Picture, whole: &Expected) -> Option<((u32, u32), f64)> {
    let (w, h) = (part.width, part.height);
    if w > whole.width || h > whole.height {
        return None;
    }
    let tol = tolerance(part.maxval);
    let same = |x0: u32, y0: u32| {
        (0..h).all(|y| {
            (0..w).all(|x| {
                let p = 3 * ((y0 + y) as usize * whole.width as usize + (x0 + x) as usize);
                (0..3).all(|k| (f64::from(part.level(x, y, k)) - whole.mean[p + k]).abs() <= tol)
            })
        })
    };
    let at = (0..=whole.height - h)
        .flat_map(|y0| (0..=whole.width - w).map(move |x0| (x0, y0)))
        .find(|&(x0, y0)| same(x0, y0))?;
    let off = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let p = 3 * ((at.1 + y) as usize * whole.width as usize + (at.0 + x) as usize);
            (0..3)
                .map(|k| (f64::from(part.level(x, y, k)) - whole.mean[p + k]).abs())
                .sum::<f64>()
        })
        .sum();
    Some((at, off))
}

/// The picture of `stage` a learner at its own samples would write, as the check expects it.
fn expected_of(stage: &Stage, maxval: u32) -> Expected {
    let scene = Scene::of_stage(stage);
    let samples = stage.samples.unwrap_or(1);
    expected_render(scene, Variant::default(), stage.size, samples, maxval)
}

/// The unsampled `stage`'s picture for a file of `maxval`, rendered once a process: every
/// picture the check cannot match is looked for in all of them.
fn exact_of(stage: &Stage, maxval: u32) -> Arc<Expected> {
    type Cache = Mutex<HashMap<(Edition, u32, u32), Arc<Expected>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = (stage.edition, stage.image, maxval);
    let cache = CACHE.get_or_init(Cache::default);
    if let Some(e) = cache.lock().expect("the cache").get(&key) {
        return Arc::clone(e);
    }
    let e = Arc::new(expected_of(stage, maxval));
    cache.lock().expect("the cache").insert(key, Arc::clone(&e));
    e
}

/// `picture` as a montage of an unsampled image of `among` (every stage if `None`) and its
/// sampled counterpart, if its left half is found in one: of those, the one whose right half
/// matches, then the one the left half is nearest (v3's and v4's Image 5 differ only at edges).
#[must_use]
pub fn find(picture: &Picture, among: Option<&[Scene]>) -> Option<Found> {
    let (left, right) = halves(picture)?;
    let allowed = |s: &Stage| among.is_none_or(|a| a.contains(&Scene::of_stage(s)));
    let mut found: Vec<(f64, Found)> = Vec::new();
    for before in stage::all().iter().filter(|s| !s.sampled()) {
        let Some(after) = stage::all()
            .iter()
            .find(|s| s.edition == before.edition && s.picture == before.picture && s.sampled())
        else {
            continue;
        };
        if !allowed(after) || left.width > before.size.0 || left.height > before.size.1 {
            continue;
        }
        let exact = exact_of(before, picture.maxval);
        let Some((at, off)) = place(&left, &exact) else {
            continue;
        };
        let whole = expected_of(after, picture.maxval);
        // The crops were placed by hand: the right one is looked for within two pixels of the
        // left one's place (v3's Image 6 is one row lower), the best fit judged.
        let near = (-2_i64..=2).flat_map(|dy| (-2_i64..=2).map(move |dx| (dx, dy)));
        let (right_at, expected_right, judgement) = near
            .filter_map(|(dx, dy)| {
                let x = u32::try_from(i64::from(at.0) + dx).ok()?;
                let y = u32::try_from(i64::from(at.1) + dy).ok()?;
                let fits = x + right.width <= whole.width && y + right.height <= whole.height;
                fits.then(|| {
                    let e = crop(&whole, (x, y), right.width, right.height);
                    let j = judge_noisy(&right, &e);
                    ((x, y), e, j)
                })
            })
            .min_by(|a, b| {
                (!a.2.pass, a.2.score)
                    .partial_cmp(&(!b.2.pass, b.2.score))
                    .expect("finite scores")
            })
            .expect("the left crop's own place fits");
        let mut expected = crop(&exact, at, left.width, left.height);
        expected.width = picture.width;
        expected.samples = expected_right.samples;
        let side_by_side = |a: &[f64], b: &[f64]| -> Vec<f64> {
            let row = 3 * left.width as usize;
            a.chunks(row)
                .zip(b.chunks(row))
                .flat_map(|(l, r)| l.iter().chain(r).copied())
                .collect()
        };
        expected.mean = side_by_side(&expected.mean, &expected_right.mean);
        expected.variance = side_by_side(&expected.variance, &expected_right.variance);
        expected.pixel_variance =
            side_by_side(&expected.pixel_variance, &expected_right.pixel_variance);
        found.push((
            off,
            Found {
                before,
                after,
                at,
                right_at,
                judgement,
                expected,
            },
        ));
    }
    found
        .into_iter()
        .min_by(|(a, x), (b, y)| {
            (!x.judgement.pass, *a, x.judgement.score)
                .partial_cmp(&(!y.judgement.pass, *b, y.judgement.score))
                .expect("finite distances")
        })
        .map(|(_, f)| f)
}

impl Found {
    /// The check's outcome for the montage: a match if its right half matches.
    #[must_use]
    pub fn outcome(self) -> Outcome {
        let (w, h) = (self.expected.width / 2, self.expected.height);
        let pixels = |(x, y): (u32, u32)| format!("x {x}-{}, y {y}-{}", x + w - 1, y + h - 1);
        let note = format!(
            "a montage of two crops: its left half is {}'s pixels {} to a level, its right half {}'s pixels {} ({})",
            self.before.name(),
            pixels(self.at),
            self.after.name(),
            pixels(self.right_at),
            self.after.caption,
        );
        Outcome {
            scene: Scene::of_stage(self.after),
            matches: self.judgement.pass,
            book: self.judgement,
            samples: self.after.samples,
            estimate: None,
            notes: vec![note],
            explained: Vec::new(),
            nearest: Vec::new(),
            expected: self.expected,
            version: None,
            assembled: true,
        }
    }
}
