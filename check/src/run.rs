//! Beyond the book: one whole check, from a decoded picture to a verdict and ranked mistakes.

use crate::chapters::{self, Moments, Variant};
use crate::compressed::judge_compressed;
use crate::decode::Picture;
use crate::expect::{Encoding, Expected, Quantiser, expected, expected_in, expected_measured};
use crate::judge::{Judgement, judge_exact, judge_noisy};
use crate::kept;
use crate::mistake::{self, Change, Mistake};
use crate::noise;
use crate::scene::Scene;
use common::editions::stage::Levels;
use common::plumbing::progress::{Bar, counting_bar};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::sync::Arc;

/// The seed of the check's own renders: apart from the chapters' default 0, so a learner who
/// renders with our chapters is not compared with the very same noise.
pub const SEED: u64 = 0x00c0_ffee;
/// The seed of a closer look's draws (see `close`): apart from [`SEED`], so they are fresh.
pub const CLOSER_SEED: u64 = 0x00c0_ffef;
/// The fewest samples per pixel the check renders its expected pictures with.
pub const FEWEST_SAMPLES: u32 = 64;
/// The most: beyond this our noise is a small part of the comparison's.
pub const MOST_SAMPLES: u32 = 256;
/// Samples per pixel of the first look at each rendered mistake; the best few are then
/// rendered again at the full count.
pub const FIRST_LOOK: u32 = 16;
/// How many rendered mistakes get the second, full look, at most.
pub const SECOND_LOOK: usize = 3;
/// The most samples a pixel of a second look: it ranks a mistake against the others, and the
/// doubled count of the book's render (see `ours_for`) is for the book's verdict.
pub const SECOND_LOOK_MOST: u32 = 128;
/// A rendered mistake gets the second look if its first look's distance is at most this many
/// times the best one's: further off, it is so far behind that the full count cannot bring it
/// level (a first look's distance over thousands of blocks varies by a few per cent).
pub const NEAR: f64 = 2.0;

/// A version of the book's gets its full look if its first look's distance is at most this
/// fraction of the book's first look (measured on the published pictures that are versions,
/// v3's Images 7 and 8 and v4's 14 and 16: 0.003 to 0.33 of it at 16 samples; a picture with
/// another mistake is about as far from both).
pub const VERSION_NEARER: f64 = 0.8;

/// What the learner asked.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The chapter and scene, if given.
    pub scene: Option<Scene>,
    /// The scenes to choose among when none is given (`--edition`, `--chapter` of an edition);
    /// `None`: every scene the check knows.
    pub among: Option<Vec<Scene>>,
    /// The samples per pixel, if given.
    pub samples: Option<u32>,
    /// Draw a progress bar (on a terminal only).
    pub progress: bool,
}

/// A mistake's standing against the picture.
#[derive(Clone, Debug)]
pub struct Ranked {
    /// The mistake.
    pub mistake: Mistake,
    /// How it fared.
    pub judgement: Judgement,
}

/// What the check found.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The scene judged against.
    pub scene: Scene,
    /// Whether the picture matches the book's.
    pub matches: bool,
    /// The book's judgement.
    pub book: Judgement,
    /// The samples per pixel the book's picture was judged at.
    pub samples: Option<u32>,
    /// The samples per pixel the noise suggests, if it could be estimated.
    pub estimate: Option<u32>,
    /// Remarks for the verdict's parenthesis ("this looks like chapter 8's scene").
    pub notes: Vec<String>,
    /// The mistakes that explain the picture, best first (empty on a match): those whose
    /// picture matches it, or else those that explain most of the difference.
    pub explained: Vec<Ranked>,
    /// The nearest mistakes when none explains even most of it.
    pub nearest: Vec<Ranked>,
    /// The expected picture, for `--diff`.
    pub expected: Expected,
    /// The book's own version the picture matches where it is not the listing's (the way the
    /// book's picture was made), if that is what matched.
    pub version: Option<Mistake>,
    /// Whether it matched as a picture assembled from renders, as the stage's published one
    /// is (a montage of crops, a composite of strips).
    pub assembled: bool,
}

impl Outcome {
    /// Whether a mistake's picture matches this one outright.
    #[must_use]
    pub fn fully_explained(&self) -> bool {
        self.explained.first().is_some_and(|r| r.judgement.pass)
    }

    /// Whether the picture is right: it matches an image the text does not show as wrong
    /// (the editions' "Glass first" is the text's picture of a mistake).
    #[must_use]
    pub fn right(&self) -> bool {
        self.matches && self.scene.stage().is_none_or(|s| s.wrong.is_none())
    }
}

/// A mistake that is not matched outright still explains a picture if its distance is at most
/// this fraction of the book's: the same mistake made in another precision (shadow acne in
/// 32-bit floats is worse than in 64) is then still named.
pub const MOSTLY: f64 = 0.1;

/// The renders of one check, each made once.
struct Renders<'a> {
    picture: &'a Picture,
    scene: Scene,
    ours: u32,
    /// The learner's samples per pixel, for the measured levels.
    learner: u32,
    cache: HashMap<(Variant, u32, u32), Arc<Moments>>,
    bar: Bar,
}

impl Renders<'_> {
    /// The render of `variant` at our current count, its levels measured at the learner's.
    fn get(&mut self, variant: Variant) -> &Moments {
        let (ours, n) = (self.ours, self.learner);
        self.get_at(variant, ours, n)
    }

    /// The render of `variant` with `ours` samples a pixel, its levels measured in groups of
    /// `n` where it has at least one.
    fn get_at(&mut self, variant: Variant, ours: u32, n: u32) -> &Moments {
        let (scene, w, h, maxval) = (
            self.scene,
            self.picture.width,
            self.picture.height,
            self.picture.maxval,
        );
        let encoding = book_encoding(scene, maxval);
        let bar = &self.bar;
        self.cache.entry((variant, ours, n)).or_insert_with(|| {
            let s = chapters::settings(scene, w, h, ours, SEED);
            let level = |c: f64| encoding.level(c);
            // Sampled, with at least one whole group of the learner's count in ours.
            let grouping =
                (scene.book_samples().is_some() && n <= ours).then_some(chapters::Grouping {
                    samples: n,
                    level: &level,
                });
            let grouped = grouping.map(|g| (g.samples, maxval));
            let m = kept::render(scene, variant, &s, grouped, || {
                chapters::moments_grouped(scene, variant, &s, grouping)
            });
            bar.inc(1);
            m
        })
    }
}

/// The picture a learner who took `samples` a pixel (1: unsampled) writes of `scene` drawn
/// with `variant` at `width` × `height`, as the check expects it: our render at [`ours_for`]
/// their count, its levels measured in groups of theirs.
#[must_use]
pub fn expected_render(
    scene: Scene,
    variant: Variant,
    (width, height): (u32, u32),
    samples: u32,
    maxval: u32,
) -> Expected {
    let encoding = book_encoding(scene, maxval);
    if scene.book_samples().is_none() {
        let s = chapters::settings(scene, width, height, 1, SEED);
        let m = kept::render(scene, variant, &s, None, || {
            chapters::moments(scene, variant, &s)
        });
        return expected(&m, encoding, 1);
    }
    let level = |c: f64| encoding.level(c);
    let s = chapters::settings(scene, width, height, ours_for(samples), SEED);
    let grouping = chapters::Grouping {
        samples,
        level: &level,
    };
    let m = kept::render(scene, variant, &s, Some((samples, maxval)), || {
        chapters::moments_grouped(scene, variant, &s, Some(grouping))
    });
    expected_measured(&m, encoding, samples)
}

/// Our samples a pixel for a learner who took `n`: twice theirs, within our bounds. A rare
/// bright path among ours (a firefly through glass) then moves our expected mean half as far,
/// and it is one picture every learner's is judged against (measured: at 100 spp a 4x4 block
/// of chapter 9 was off by 2.9 of its standard deviations over 40 pictures, 1.8 with twice the
/// samples).
fn ours_for(n: u32) -> u32 {
    n.saturating_mul(2).clamp(FEWEST_SAMPLES, MOST_SAMPLES)
}

fn progress(request: &Request, renders: u64) -> Bar {
    let shown = request.progress && std::io::stderr().is_terminal();
    counting_bar(renders, "renders", shown)
}

/// The book's encoding of `scene` for a file of `maxval`.
#[must_use]
pub fn book_encoding(scene: Scene, maxval: u32) -> Encoding {
    let quantiser = match scene.stage().map(|s| s.levels) {
        None | Some(Levels::Book) => Quantiser::Book,
        Some(Levels::Fine) => Quantiser::Fine,
        Some(Levels::Clamped | Levels::ClampedGamma) => Quantiser::Clamped,
    };
    Encoding {
        power: if scene.gamma_two() { 0.5 } else { 1.0 },
        wrap: false,
        maxval,
        quantiser,
    }
}

/// The levels a file of `maxval` may differ by through rounding: one level of the book's 255.
#[must_use]
pub fn tolerance(maxval: u32) -> f64 {
    (f64::from(maxval) / 255.0).ceil().max(1.0)
}

fn judge(picture: &Picture, scene: Scene, e: &Expected) -> Judgement {
    if let Some(jpeg) = picture.jpeg {
        judge_compressed(picture, e, jpeg)
    } else if scene.book_samples().is_none() {
        judge_exact(picture, e, tolerance(picture.maxval))
    } else {
        judge_noisy(picture, e)
    }
}

/// As [`judge`], with a noisy picture's blocks past their limits looked at closer (see
/// `close`): for the book's picture and its versions, drawn with `variant` at `samples`.
fn judge_closely(
    picture: &Picture,
    scene: Scene,
    variant: Variant,
    e: &Expected,
    samples: u32,
    encoding: Encoding,
) -> Judgement {
    if picture.jpeg.is_some() || scene.book_samples().is_none() {
        return judge(picture, scene, e);
    }
    crate::close::judge_closer(picture, e, samples, |pixels, groups| {
        let s = chapters::settings(scene, picture.width, picture.height, 1, CLOSER_SEED);
        let level = |c: f64| encoding.level(c);
        let grouping = chapters::Grouping {
            samples,
            level: &level,
        };
        // The draws count rows from the bottom, as the book does.
        let at: Vec<(u32, u32)> = pixels
            .iter()
            .map(|&(x, y)| (x, picture.height - 1 - y))
            .collect();
        chapters::pixel_levels(scene, variant, &s, &at, grouping, groups)
    })
}

/// The expected picture under `change`, from the book's render or the change's own.
fn expected_under(
    renders: &mut Renders<'_>,
    book_expected: &Expected,
    change: Change,
    encoding: Encoding,
    samples: u32,
) -> Expected {
    let book =
        |r: &mut Renders<'_>, enc: Encoding, n: u32| expected(r.get(Variant::default()), enc, n);
    match change {
        Change::Book => expected_measured(renders.get(Variant::default()), encoding, samples),
        Change::Render(v) => expected_measured(renders.get(v), encoding, samples),
        Change::RenderAt(v, n) => expected_measured(renders.get_at(v, ours_for(n), n), encoding, n),
        Change::NoGamma => book(
            renders,
            Encoding {
                power: 1.0,
                ..encoding
            },
            samples,
        ),
        Change::ExtraGamma => book(
            renders,
            Encoding {
                power: encoding.power * 0.5,
                ..encoding
            },
            samples,
        ),
        Change::Wrap => book(
            renders,
            Encoding {
                wrap: true,
                ..encoding
            },
            samples,
        ),
        // Measured at that count too: a normal model misjudges glass at a few samples.
        Change::Samples(n) => expected_measured(
            renders.get_at(Variant::default(), ours_for(n), n),
            encoding,
            n,
        ),
        Change::UpsideDown => flip(book_expected, true),
        Change::Mirrored => flip(book_expected, false),
        Change::Channels(order) => {
            let e = book_expected.clone();
            let permute = |v: &[f64]| -> Vec<f64> {
                v.chunks_exact(3)
                    .flat_map(|p| order.map(|k| p[k]))
                    .collect()
            };
            Expected {
                mean: permute(&e.mean),
                variance: permute(&e.variance),
                pixel_variance: permute(&e.pixel_variance),
                ..e
            }
        }
    }
}

/// The picture turned upside down (`rows`) or mirrored.
fn flip(e: &Expected, rows: bool) -> Expected {
    let (w, h) = (e.width as usize, e.height as usize);
    let at = |v: &[f64]| -> Vec<f64> {
        let mut out = Vec::with_capacity(v.len());
        for y in 0..h {
            for x in 0..w {
                let (sx, sy) = if rows { (x, h - 1 - y) } else { (w - 1 - x, y) };
                let p = 3 * (sy * w + sx);
                out.extend_from_slice(&v[p..p + 3]);
            }
        }
        out
    };
    Expected {
        mean: at(&e.mean),
        variance: at(&e.variance),
        pixel_variance: at(&e.pixel_variance),
        ..e.clone()
    }
}

/// A check of one scene begun: the book's picture rendered and judged, the mistakes not yet.
pub struct Begun<'a> {
    renders: Renders<'a>,
    outcome: Outcome,
    candidates: Vec<Mistake>,
    encoding: Encoding,
    stated: Option<u32>,
    disagrees: bool,
}

/// Checks `picture` against `scene`.
#[must_use]
pub fn check_scene(picture: &Picture, scene: Scene, request: &Request) -> Outcome {
    begin(picture, scene, request).finish()
}

/// Renders the book's picture of `scene` and judges `picture` against it.
#[must_use]
pub fn begin<'a>(picture: &'a Picture, scene: Scene, request: &Request) -> Begun<'a> {
    let stated = request.samples.or(scene.book_samples());
    // A JPEG is judged by its blocks' means, which few samples of ours already pin down.
    let ours = match (stated, picture.jpeg) {
        (Some(_), Some(_)) => FIRST_LOOK,
        (Some(n), None) => ours_for(n),
        (None, _) => 1,
    };
    let candidates = mistake::candidates(scene, picture.width, picture.height, picture.maxval);
    // The bar counts the book's render, the two sample counts tried when the noise says
    // another, and at most every rendered mistake's two looks; a check that needs fewer ends
    // early.
    let distinct_renders = 3
        + (SECOND_LOOK + 1)
            * candidates
                .iter()
                .filter(|m| matches!(m.change, Change::Render(_)))
                .count();
    let encoding = book_encoding(scene, picture.maxval);
    let samples = stated.unwrap_or(1);
    let mut renders = Renders {
        picture,
        scene,
        ours,
        learner: samples,
        cache: HashMap::new(),
        bar: progress(request, distinct_renders as u64),
    };
    let book_expected = expected_measured(renders.get(Variant::default()), encoding, samples);
    let book = judge_closely(
        picture,
        scene,
        Variant::default(),
        &book_expected,
        samples,
        encoding,
    );
    // Compression takes the noise out: a JPEG's samples are the listing's or the ones stated.
    let estimate = stated
        .filter(|_| picture.jpeg.is_none())
        .and_then(|_| noise::estimate(picture, renders.get(Variant::default()), encoding));
    let mut notes = Vec::new();
    let (bw, bh) = scene.book_size();
    if (picture.width, picture.height) != (bw, bh) {
        notes.push(format!(
            "judged at your {}x{}; the book's is {bw}x{bh}",
            picture.width, picture.height
        ));
    }
    let disagrees = match (estimate, stated) {
        (Some(e), Some(s)) => {
            let r = f64::from(e) / f64::from(s);
            !(0.67..=1.5).contains(&r)
        }
        _ => false,
    };
    if let (true, Some(e)) = (disagrees, estimate) {
        notes.push(format!("your image is as noisy as about {e} spp"));
    }
    let mut outcome = Outcome {
        scene,
        matches: book.pass,
        book,
        samples: stated,
        estimate,
        notes,
        explained: Vec::new(),
        nearest: Vec::new(),
        expected: book_expected,
        version: None,
        assembled: false,
    };
    // The book's own versions, where they are not its listing, are matches: each tried before
    // any mistake, at the full count if a first look at few samples fits the picture better
    // than the book's first look does (a picture with another mistake fits both alike).
    let (versions, candidates): (Vec<Mistake>, Vec<Mistake>) =
        candidates.into_iter().partition(|m| m.version);
    for v in versions {
        let (variant, n) = match v.change {
            Change::Render(variant) => (variant, samples),
            Change::RenderAt(variant, n) => (variant, n),
            _ => unreachable!("a version is rendered"),
        };
        if outcome.matches {
            break;
        }
        if n != samples {
            // A program's own sample count: tried if the picture is noisier than the listing's
            // count by as much (the estimate is against the listing's render, which may be of
            // another shape, as v3's program's cover is).
            let noisier = |e: u32| f64::from(e) < 0.67 * f64::from(samples);
            if (n < samples) != estimate.is_some_and(noisier) {
                continue;
            }
        } else if ours > FIRST_LOOK && !variant.methods.is_some_and(|m| m.float) {
            // (Rounding moves few pixels by little, which a first look cannot see: a version
            // in float always gets its full look.)
            let noise = outcome.expected.clone();
            let first = |r: &mut Renders<'_>, variant| {
                r.ours = FIRST_LOOK;
                let e = expected_in(r.get(variant), encoding, samples, &noise);
                r.ours = ours;
                fit(picture, &e, &noise)
            };
            let book_first = first(&mut renders, Variant::default());
            if first(&mut renders, variant) > VERSION_NEARER * book_first {
                continue;
            }
        }
        let e = expected_measured(renders.get_at(variant, ours_for(n), n), encoding, n);
        let j = judge_closely(picture, scene, variant, &e, n, encoding);
        if j.pass {
            outcome.matches = true;
            outcome.samples = Some(n);
            outcome.book = j;
            outcome
                .notes
                .retain(|n| !n.starts_with("your image is as noisy"));
            outcome.notes.push(v.text.clone());
            outcome.expected = e;
            outcome.version = Some(v);
        }
    }
    if !outcome.matches
        && let Some(strips) = scene
            .stage()
            .and_then(|s| crate::composite::judge(picture, s))
    {
        // Strips of several renders side by side, as v4 publishes its gamut pictures.
        outcome = strips;
    }
    Begun {
        renders,
        outcome,
        candidates,
        encoding,
        stated,
        disagrees,
    }
}

impl Begun<'_> {
    /// Whether the picture matches the book's.
    #[must_use]
    pub fn matches(&self) -> bool {
        self.outcome.matches
    }

    /// How far the picture is from the book's (lower is nearer).
    #[must_use]
    pub fn score(&self) -> f64 {
        self.outcome.book.score
    }

    /// Ranks the mistakes (none if the picture matches) and says what the check found.
    #[must_use]
    pub fn finish(self) -> Outcome {
        let Begun {
            mut renders,
            mut outcome,
            candidates,
            encoding,
            stated,
            disagrees,
        } = self;
        if outcome.matches {
            renders.bar.finish_and_clear();
            return outcome;
        }
        let (picture, scene) = (renders.picture, renders.scene);
        let samples = stated.unwrap_or(1);
        let mut all = candidates;
        if let (true, Some(e), Some(s)) = (disagrees, outcome.estimate, stated) {
            // The noise's estimate can be a tenth or two off (10 spp is often "about 9"): its
            // neighbours are tried too, first by the model from the book's render (free), and
            // the best two judged in levels measured at their count (a render each).
            let mut counts: Vec<u32> = [0.8, 0.9, 1.0, 1.12, 1.25]
                .map(|f| noise::round_nicely(f64::from(e) * f))
                .into_iter()
                .filter(|&n| n != s)
                .collect();
            counts.dedup();
            let mut scored: Vec<(f64, u32)> = counts
                .into_iter()
                .map(|n| {
                    let e = expected(renders.get(Variant::default()), encoding, n);
                    (fit(picture, &e, &outcome.expected), n)
                })
                .collect();
            scored.sort_by(|a, b| a.0.total_cmp(&b.0));
            all.extend(
                scored
                    .iter()
                    .take(2)
                    .map(|&(_, n)| mistake::samples(scene, n, s)),
            );
        }
        let full = renders.ours;
        let exact = scene.book_samples().is_none();
        let book_e = outcome.expected.clone();
        let book_fit = if exact {
            outcome.book.score
        } else {
            fit(picture, &book_e, &book_e)
        };
        let rank = |renders: &mut Renders<'_>, m: &Mistake| {
            let e = expected_under(renders, &book_e, m.change, encoding, samples);
            let mut j = judge(picture, scene, &e);
            if !exact {
                // Ranked by how well the means fit, in the book's noise for all: a hypothesis
                // rendered with fewer samples (or more noise) must not look better for its noise.
                j.score = fit(picture, &e, &book_e);
            }
            j
        };
        let (rendered, made): (Vec<Mistake>, Vec<Mistake>) = all
            .into_iter()
            .partition(|m| matches!(m.change, Change::Render(_)));
        // The mistakes made from the book's own render cost no render: judged first, at the
        // full count.
        let mut ranked: Vec<Ranked> = made
            .into_iter()
            .map(|m| Ranked {
                judgement: rank(&mut renders, &m),
                mistake: m,
            })
            .collect();
        // One that changes the picture and matches it outright explains it: the rendered ones,
        // each a small change of the book's picture, cannot match it too. (More noise can look
        // like a rendered mistake, so another sample count does not stop the search.)
        let made_matches = ranked
            .iter()
            .any(|r| r.judgement.pass && !matches!(r.mistake.change, Change::Samples(_)));
        if !made_matches && full <= FIRST_LOOK {
            // Unsampled (chapters 1 to 5): one look is exact.
            ranked.extend(rendered.into_iter().map(|m| Ranked {
                judgement: rank(&mut renders, &m),
                mistake: m,
            }));
        } else if !made_matches {
            // A first look at every rendered mistake at few samples, its means judged in the
            // book's noise; then a second at the full count for the best and those near it.
            renders.ours = FIRST_LOOK;
            let mut first: Vec<Ranked> = rendered
                .into_iter()
                .map(|m| {
                    let Change::Render(v) = m.change else {
                        unreachable!("a rendered mistake")
                    };
                    let e = expected_in(renders.get(v), encoding, samples, &book_e);
                    let mut judgement = judge(picture, scene, &e);
                    judgement.score = fit(picture, &e, &book_e);
                    // Our few samples' noise is not in the variances: no match from this look.
                    judgement.pass = false;
                    Ranked {
                        judgement,
                        mistake: m,
                    }
                })
                .collect();
            first.sort_by(|a, b| a.judgement.score.total_cmp(&b.judgement.score));
            renders.ours = full.min(SECOND_LOOK_MOST);
            let best = first.first().map_or(0.0, |r| r.judgement.score);
            // A sample count that matches outright leaves a second look only to a mistake whose
            // first look fits better still.
            let counted = ranked
                .iter()
                .filter(|r| r.judgement.pass && matches!(r.mistake.change, Change::Samples(_)))
                .map(|r| r.judgement.score)
                .fold(f64::INFINITY, f64::min);
            for r in first.iter_mut().take(SECOND_LOOK) {
                if r.judgement.score <= NEAR * best && r.judgement.score < counted {
                    r.judgement = rank(&mut renders, &r.mistake);
                }
            }
            // The nearest, if it did not explain the picture at the second look's count, once
            // more at the book's: with fewer of our samples our own noise can put a block past
            // its limit (v3's Image 7 with hemisphere bounces, each sample black or not, was left
            // unexplained at 4 seeds of 20).
            let none = !first.iter().any(|r| r.judgement.pass);
            let nearest = first
                .iter_mut()
                .min_by(|a, b| a.judgement.score.total_cmp(&b.judgement.score));
            if let (true, true, Some(r)) = (none, full > renders.ours, nearest)
                && r.judgement.score < counted
            {
                renders.ours = full;
                r.judgement = rank(&mut renders, &r.mistake);
            }
            ranked.extend(first);
        }
        renders.bar.finish_and_clear();
        ranked.sort_by(|a, b| a.judgement.score.total_cmp(&b.judgement.score));
        let (explained, rest): (Vec<Ranked>, Vec<Ranked>) =
            ranked.into_iter().partition(|r| r.judgement.pass);
        outcome.explained = dedup(explained);
        let mut rest = rest;
        if outcome.explained.is_empty() {
            let (mostly, others): (Vec<Ranked>, Vec<Ranked>) = rest.into_iter().partition(|r| {
                // More noise explains any difference: only a change of the picture can.
                !matches!(r.mistake.change, Change::Samples(_))
                    && r.judgement.score <= MOSTLY * book_fit
            });
            outcome.explained = dedup(mostly);
            rest = others;
        }
        // The noise of a picture with another mistake says little about its sample count; one
        // with only fewer samples is said to be as noisy as the count that fits it best.
        let noisy = |n: &String| n.starts_with("your image is as noisy");
        match outcome.explained.first().map(|r| r.mistake.change) {
            Some(Change::Samples(n)) => {
                for note in outcome.notes.iter_mut().filter(|n| noisy(n)) {
                    *note = format!("your image is as noisy as about {n} spp");
                }
            }
            Some(_) => outcome.notes.retain(|n| !noisy(n)),
            None => {}
        }
        if !outcome.fully_explained() {
            // The nearest ones that at least halve the book's distance.
            outcome.nearest = dedup(
                rest.into_iter()
                    .filter(|r| r.judgement.score < 0.5 * book_fit)
                    .collect(),
            );
            outcome.nearest.truncate(3);
        }
        outcome
    }
}

/// The mean χ² of small blocks of `e`'s means against the picture, in `book`'s variances.
fn fit(picture: &Picture, e: &Expected, book: &Expected) -> f64 {
    // The blocks' z-scores divide by the pixels' variance: the book's too.
    let same_noise = Expected {
        variance: book.variance.clone(),
        pixel_variance: book.pixel_variance.clone(),
        ..e.clone()
    };
    let (_, _, z) = crate::judge::block_z(picture, &same_noise, crate::judge::BLOCKS[0]);
    let n = (3 * z.len()).max(1) as f64;
    z.iter().flatten().map(|v| v * v).sum::<f64>() / n
}

/// One line per name: the best of each (the channel orders share one).
fn dedup(ranked: Vec<Ranked>) -> Vec<Ranked> {
    let mut seen = std::collections::HashSet::new();
    ranked
        .into_iter()
        .filter(|r| seen.insert(r.mistake.name))
        .collect()
}
