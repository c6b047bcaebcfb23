//! Beyond the book: the mistakes the check names, each a hypothesis that can be rendered (or
//! made from the book's render by a transform) and scored against the learner's picture.

use crate::chapters::{Bounce, Variant};
use crate::scene::Scene;
use common::museum::bug::Bug;

/// What a hypothesis changes from the book's picture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Change {
    /// Nothing: the book's picture.
    Book,
    /// A different way of rendering it.
    Render(Variant),
    /// A different way of rendering it, by a learner who took this many samples a pixel (an
    /// author's program, which renders with other settings than its text's listing).
    RenderAt(Variant, u32),
    /// The linear colour written without gamma 2.
    NoGamma,
    /// One square root more than the book takes (gamma twice; or gamma before chapter 7).
    ExtraGamma,
    /// `int(256 · c)` without a clamp: a full channel wraps to 0.
    Wrap,
    /// Rows written bottom first.
    UpsideDown,
    /// Columns written right to left.
    Mirrored,
    /// Channels written in another order: output channel k is input channel `order[k]`.
    Channels([usize; 3]),
    /// Another sample count.
    Samples(u32),
}

/// A named mistake, as the check ranks it.
#[derive(Clone, Debug, PartialEq)]
pub struct Mistake {
    /// Its name (`acne`, `upside-down`).
    pub name: &'static str,
    /// What it does to the image; the fix, and where in the book.
    pub text: String,
    /// How to make its picture.
    pub change: Change,
    /// Not a mistake but one of the book's own versions (the listing as printed where the
    /// book's picture was made by other code): a picture it explains outright matches.
    pub version: bool,
}

/// Every name the check may give, with what it means in general, for `check --list`.
pub const NAMES: [(&str, &str); 20] = [
    (
        "as-listed",
        "not a mistake: matches the book's listing as printed where its pictures differ (chapter 8's blue centre sphere)",
    ),
    (
        "acne",
        "the bug museum's shadow acne (t_min = 0), chapter 7",
    ),
    ("no-gamma", "the bug museum's missing gamma 2, chapter 7"),
    (
        "cos3-diffuse",
        "the exact Lambertian (normal plus a unit vector) where the book has its in-ball diffuse, chapter 7",
    ),
    (
        "fuzz-absorbed",
        "fuzzed reflections below the surface redrawn where the book absorbs them, chapter 8",
    ),
    (
        "glass-attenuation",
        "the first glass listing's attenuation (1, 1, 0), chapter 9",
    ),
    (
        "never-reflects",
        "glass that refracts or absorbs but never reflects, chapter 9",
    ),
    (
        "leaving-schlick",
        "Schlick's cosine of the outside angle where the book uses eta cos(theta), chapter 9",
    ),
    (
        "defocus-from-centre",
        "defocus rays starting at the camera centre, chapter 11",
    ),
    (
        "hemisphere-diffuse",
        "diffuse bounces uniform in the hemisphere, chapter 7",
    ),
    (
        "sky-without-unit-vector",
        "the sky blended on the raw direction, chapter 3",
    ),
    ("upside-down", "rows written bottom first, chapter 1"),
    ("mirrored", "columns written right to left, chapter 1"),
    (
        "channel-order",
        "channels written in another order than r g b, chapter 1",
    ),
    ("double-gamma", "gamma 2 applied twice, chapter 7"),
    (
        "early-gamma",
        "gamma applied before the book does (chapters 1 to 6 write linear colour)",
    ),
    (
        "wrap",
        "int(256*c) without a clamp: full channels wrap to black (as text, 256 past maxval 255), chapter 1",
    ),
    (
        "wrong-aspect",
        "the camera sized for another aspect than the book's way, chapters 3 and 10",
    ),
    (
        "fewer-samples",
        "fewer samples per pixel than the book's (noisier), chapter 6",
    ),
    (
        "more-samples",
        "more samples per pixel than the book's (smoother), chapter 6",
    ),
];

/// A mistake whose picture is rendered the way `variant` says.
pub(crate) fn render(name: &'static str, text: &str, variant: Variant) -> Mistake {
    Mistake {
        name,
        text: text.to_owned(),
        change: Change::Render(variant),
        version: false,
    }
}

/// One of the book's own versions of the picture, rendered the way `variant` says by a
/// learner who took `samples` a pixel (an author's program's own count).
pub(crate) fn version_at(
    name: &'static str,
    text: &str,
    variant: Variant,
    samples: u32,
) -> Mistake {
    Mistake {
        change: Change::RenderAt(variant, samples),
        ..version(name, text, variant)
    }
}

/// One of the book's own versions of the picture, rendered the way `variant` says.
pub(crate) fn version(name: &'static str, text: &str, variant: Variant) -> Mistake {
    Mistake {
        version: true,
        ..render(name, text, variant)
    }
}

fn exhibit(bug: Bug, fixed: bool) -> Variant {
    Variant {
        exhibit: Some(if fixed { bug.fixed() } else { bug.shown() }),
        ..Variant::default()
    }
}

/// The mistakes that could explain a picture of `scene` at `width` × `height` with levels up to
/// `maxval`, in a fixed order (the ranking sorts them).
#[must_use]
pub fn candidates(scene: Scene, width: u32, height: u32, maxval: u32) -> Vec<Mistake> {
    if let Some(stage) = scene.stage() {
        return crate::later::candidates(stage, scene, width, height, maxval);
    }
    let mut out = Vec::new();
    if scene.bounces() {
        out.push(render(
            "acne",
            "surfaces darker and speckled (shadow acne): bounced rays hit their own surface again at t near 0; ignore hits nearer than t = 0.001 (chapter 7, \"shadow acne\")",
            exhibit(Bug::Acne, false),
        ));
        out.push(Mistake {
            name: "no-gamma",
            text: "the picture is too dark: the linear colour is written without gamma; write sqrt(c) of each channel (chapter 7, gamma 2)".into(),
            change: Change::NoGamma,
            version: false,
        });
        out.push(render(
            "cos3-diffuse",
            "diffuse surfaces a little lighter, most in the shadows: your bounce is the exact Lambertian (normal plus a random unit vector) where the book's picture has normal plus a random point in the unit ball; use random_in_unit_sphere (chapter 7, the bug museum's cos3-diffuse)",
            exhibit(Bug::Cos3Diffuse, true),
        ));
        out.push(render(
            "hemisphere-diffuse",
            "diffuse surfaces flatter and lighter at grazing angles: your bounce is uniform in the hemisphere about the normal; the book's is normal plus a random point in the unit ball (chapter 7, random_in_unit_sphere)",
            Variant {
                bounce: Bounce::Hemisphere,
                ..Variant::default()
            },
        ));
    }
    if scene.has_metal() {
        out.push(render(
            "fuzz-absorbed",
            "rough metal lighter than the book's: your fuzzed reflections that dip below the surface are drawn again; the book's metal absorbs them (chapter 8, scatter returns dot(scattered, normal) > 0)",
            exhibit(Bug::FuzzAbsorbed, true),
        ));
    }
    if scene == Scene::Ch08 {
        out.push(version(
            "as-listed",
            "the book's own version, not its pictures: chapter 8's listing gives the centre sphere albedo (0.1, 0.2, 0.5), a blue; the book's pictures show it pink, (0.8, 0.3, 0.3)",
            Variant {
                listed_albedo: true,
                ..Variant::default()
            },
        ));
    }
    if scene.has_glass() {
        out.push(render(
            "glass-attenuation",
            "the glass is yellow: its attenuation (1, 1, 0) kills the blue channel; use (1, 1, 1) (chapter 9, the first dielectric listing)",
            exhibit(Bug::GlassAttenuation, false),
        ));
        out.push(render(
            "never-reflects",
            "the glass never reflects: where it cannot refract the ray is absorbed, leaving dark rims; reflect there, and by Schlick's probability elsewhere (chapter 9, the dielectric's scatter)",
            exhibit(Bug::NeverReflects, false),
        ));
        out.push(render(
            "leaving-schlick",
            "the glass's reflections differ a little: your Schlick cosine for rays leaving glass is the outside angle's; the book's listing uses ref_idx * dot(dir, normal) / length(dir) (chapter 9, schlick)",
            exhibit(Bug::LeavingSchlick, true),
        ));
    }
    if scene.has_lens() {
        out.push(render(
            "defocus-from-centre",
            "the blur is wrong: the defocus ray starts at the camera centre though its direction was aimed from the lens point; start it at origin + offset (chapter 11, get_ray)",
            exhibit(Bug::DefocusFromCentre, false),
        ));
    }
    if scene.has_camera() {
        out.push(render(
            "sky-without-unit-vector",
            "the sky's blend is off (deeper blue at the top, white too far up): the background uses the ray's direction without unit_vector; normalise it first (chapter 3, color)",
            Variant {
                raw_sky: true,
                ..Variant::default()
            },
        ));
    }
    let (bw, bh) = scene.book_size();
    let other_aspect = u64::from(width) * u64::from(bh) != u64::from(height) * u64::from(bw);
    if scene.has_camera() && other_aspect {
        let text = if scene.fixed_view() {
            "the view is fitted to your image's aspect: chapters 3 to 9 keep the book's fixed 4 x 2 view whatever nx and ny are (chapter 3's lower_left_corner, horizontal, vertical; chapter 10 makes the camera follow the aspect)"
        } else {
            "the picture is stretched: the camera's aspect is the book's, not your image's; pass float(nx)/float(ny) (chapter 10, camera)"
        };
        out.push(render(
            "wrong-aspect",
            text,
            Variant {
                other_aspect: true,
                ..Variant::default()
            },
        ));
    }
    if scene.gamma_two() {
        out.push(Mistake {
            name: "double-gamma",
            text: "the picture is washed out: gamma 2 is applied twice (c to the 1/4); take one square root (chapter 7, gamma 2)".into(),
            change: Change::ExtraGamma,
            version: false,
        });
    } else {
        out.push(Mistake {
            name: "early-gamma",
            text: format!(
                "the picture is too light: gamma 2 is applied, but the book writes linear colour until chapter 7; write the colour as it is (chapter {})",
                scene.chapter()
            ),
            change: Change::ExtraGamma,
            version: false,
        });
    }
    if maxval == 255 {
        out.push(Mistake {
            name: "wrap",
            text: "full channels turn black: int(256*c) wraps past 255; use int(255.99*c), clamped (chapter 1)".into(),
            change: Change::Wrap,
            version: false,
        });
    }
    out.push(Mistake {
        name: "upside-down",
        text: "the picture is upside down: rows are written bottom first; write j from ny-1 down to 0 (chapter 1)".into(),
        change: Change::UpsideDown,
        version: false,
    });
    out.push(Mistake {
        name: "mirrored",
        text: "the picture is mirrored left to right: columns are written right to left; write i from 0 up to nx-1 (chapter 1)".into(),
        change: Change::Mirrored,
        version: false,
    });
    for order in [[2, 1, 0], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1]] {
        let names = order.map(|k| ["r", "g", "b"][k]).join(" ");
        out.push(Mistake {
            name: "channel-order",
            text: format!(
                "the colours are swapped: channels are written as {names}; write r g b (chapter 1)"
            ),
            change: Change::Channels(order),
            version: false,
        });
    }
    out
}

/// The wrapping mistake as a text file shows it: int(256*c) writes `maxval` + 1 for a full
/// channel, which a binary file would wrap to 0.
#[must_use]
pub fn wrap_as_text(maxval: u32) -> Mistake {
    Mistake {
        name: "wrap",
        text: format!(
            "full channels are written as {}, past the file's maxval {maxval}: int(256*c) is not clamped (as bytes they would wrap to black); use int(255.99*c), clamped (chapter 1)",
            maxval + 1
        ),
        change: Change::Wrap,
        version: false,
    }
}

/// The sample-count hypothesis for a picture of `scene` as noisy as `estimate` samples per
/// pixel, where the book (or `--samples`) says `stated`.
#[must_use]
pub fn samples(scene: Scene, estimate: u32, stated: u32) -> Mistake {
    let (name, what) = if estimate < stated {
        ("fewer-samples", "noisier")
    } else {
        ("more-samples", "smoother")
    };
    let text = match scene.stage() {
        Some(stage) => crate::later::samples_text(stage, estimate, stated),
        None => format!(
            "the picture is {what} than at {stated} samples per pixel: it looks like about {estimate}; not wrong, but the book's picture uses ns = {stated} (chapter 6)"
        ),
    };
    Mistake {
        name,
        text,
        change: Change::Samples(estimate),
        version: false,
    }
}
