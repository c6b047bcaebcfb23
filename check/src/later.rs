//! Beyond the book: the later editions' images in the check — the mistakes a follower of v3 or
//! v4 can make, named in that edition's terms and sections, and the remarks a verdict on one of
//! their images carries (another image drawing the same picture; an image that is another's
//! mistake, as v4's Images 7 and 8 have the acne its Image 9 fixes).

use crate::chapters::Variant;
use crate::mistake::{Change, Mistake, render, version, version_at};
use crate::scene::Scene;
use common::editions::Edition;
use common::editions::methods::{Bounce, Fuzz, Glass, Methods, Pixels};
use common::editions::stage::{Dev, dev_world};
use common::editions::stage::{Levels, Picture, Published, Rand, Stage, World, all};

/// The names the later editions' mistakes add, with what each means, for `check --list`.
pub const NAMES: [(&str, &str); 12] = [
    (
        "in-float",
        "v3/v4, not a mistake: matches the listing solved in single precision (float), whose acne rounds differently",
    ),
    (
        "as-published",
        "v3/v4, not a mistake: matches the way the book's own picture was made, where that is not its listing",
    ),
    (
        "as-the-program",
        "v3/v4, not a mistake: matches the author's finished program, where it differs from the listing",
    ),
    (
        "in-ball-diffuse",
        "v3/v4: the diffuse bounce by normal plus a point in the unit ball (v3's first, 8.1)",
    ),
    (
        "lambertian-diffuse",
        "v3/v4: the true Lambertian (normal plus a unit vector) where the image has another bounce",
    ),
    (
        "fuzz-not-absorbed",
        "v3/v4: fuzzed reflections below the surface kept where the text absorbs them",
    ),
    (
        "fuzz-absorbed",
        "v3/v4: fuzzed reflections below the surface absorbed where the image keeps them",
    ),
    (
        "fuzz-in-ball",
        "v4: the fuzz as a point in the unit ball (v3's) where v4 adds a unit vector",
    ),
    (
        "fuzz-unit-vector",
        "v3: the fuzz as a unit vector (v4's) where v3 adds a point in the unit ball",
    ),
    (
        "glass-always-refracts",
        "v3/v4: glass that refracts even past the critical angle (the first dielectric listing)",
    ),
    (
        "glass-without-schlick",
        "v3/v4: glass that reflects only past the critical angle, without Schlick's reflectance",
    ),
    (
        "glass-with-schlick",
        "v3/v4: Schlick's reflectance where the image's glass has none yet",
    ),
];

/// The section of `edition` where a topic is taught, by topic.
fn section(edition: Edition, topic: &str) -> &'static str {
    let v4 = edition == Edition::V4;
    match topic {
        "file" => "2.2 Creating an Image File",
        "viewport" => "4.2 Sending Rays Into the Scene",
        "clamp" if v4 => "8.2 Generating Pixels with Multiple Samples",
        "clamp" => "7.2 Generating Pixels with Multiple Samples",
        "acne" if v4 => "9.3 Fixing Shadow Acne",
        "acne" => "8.4 Fixing Shadow Acne",
        "gamma" if v4 => "9.5 Using Gamma Correction for Accurate Color Intensity",
        "gamma" => "8.3 Using Gamma Correction for Accurate Color Intensity",
        "hemisphere" if v4 => "9.1 A Simple Diffuse Material",
        "hemisphere" => "8.6 An Alternative Diffuse Formulation",
        "in-ball" => "8.1 A Simple Diffuse Material",
        "lambertian" if v4 => "9.4 True Lambertian Reflection",
        "lambertian" => "8.5 True Lambertian Reflection",
        "fuzz" if v4 => "10.6 Fuzzy Reflection",
        "fuzz" => "9.6 Fuzzy Reflection",
        "snell" if v4 => "11.2 Snell's Law",
        "snell" => "10.2 Snell's Law",
        "tir" if v4 => "11.3 Total Internal Reflection",
        "tir" => "10.3 Total Internal Reflection",
        "schlick" if v4 => "11.4 Schlick Approximation",
        _ => "10.4 Schlick Approximation",
    }
}

fn with(methods: Methods) -> Variant {
    Variant {
        methods: Some(methods),
        ..Variant::default()
    }
}

/// The mistakes that could explain a picture of `stage` at `width` × `height` with levels up to
/// `maxval`, in the edition's own terms.
#[must_use]
pub fn candidates(
    stage: &Stage,
    scene: Scene,
    width: u32,
    height: u32,
    maxval: u32,
) -> Vec<Mistake> {
    let e = stage.edition;
    let m = stage.methods;
    let at = |topic| section(e, topic);
    let mut out = Vec::new();
    if let Picture::Traced(world) = stage.picture {
        if m.margin {
            let fix = if e == Edition::V4 {
                "ignore hits nearer than 0.001: world.hit(r, interval(0.001, infinity), rec)"
            } else {
                "ignore hits nearer than 0.001: world.hit(r, 0.001, infinity, rec)"
            };
            out.push(render(
                "acne",
                &format!("surfaces darker and speckled (shadow acne): bounced rays hit their own surface again at t near 0; {fix} ({e}, {})", at("acne")),
                with(Methods { margin: false, ..m }),
            ));
        }
        let bounces = [
            (
                Bounce::Hemisphere,
                "hemisphere-diffuse",
                "uniform in the hemisphere about the normal",
                "hemisphere",
            ),
            (
                Bounce::Lambertian,
                "lambertian-diffuse",
                "the normal plus a random unit vector",
                "lambertian",
            ),
            (
                Bounce::InBall,
                "in-ball-diffuse",
                "the normal plus a random point in the unit ball",
                "in-ball",
            ),
        ];
        let own = bounces.iter().find(|b| b.0 == m.bounce).expect("a bounce");
        for (bounce, name, what, topic) in bounces {
            if bounce != m.bounce {
                // v4 never prints the in-ball bounce: it is v3's.
                let taught = if e == Edition::V4 && topic == "in-ball" {
                    "v3, 8.1 A Simple Diffuse Material; v4 has no such listing".to_owned()
                } else {
                    format!("{e}, {}", at(topic))
                };
                out.push(render(
                    name,
                    &format!(
                        "the diffuse surfaces' shading differs: your bounce is {what} ({taught}); this image's is {} ({e}, {})",
                        own.2,
                        at(own.3)
                    ),
                    with(Methods { bounce, ..m }),
                ));
            }
        }
        if world.fuzzed() && m.fuzz != Fuzz::None {
            if m.absorbs {
                out.push(render(
                    "fuzz-not-absorbed",
                    &format!("rough metal lighter: your fuzzed reflections that dip below the surface are kept; the text absorbs them, return dot(scattered.direction(), rec.normal) > 0 ({e}, {})", at("fuzz")),
                    with(Methods { absorbs: false, ..m }),
                ));
            } else {
                out.push(render(
                    "fuzz-absorbed",
                    "rough metal darker: your fuzzed reflections that dip below the surface are absorbed; this image's metal keeps them",
                    with(Methods { absorbs: true, ..m }),
                ));
            }
            let (fuzz, name, what) = match m.fuzz {
                Fuzz::UnitVector => (
                    Fuzz::InBall,
                    "fuzz-in-ball",
                    "fuzz times a point in the unit ball (v3's); v4 adds fuzz * random_unit_vector() to the unit reflection",
                ),
                _ => (
                    Fuzz::UnitVector,
                    "fuzz-unit-vector",
                    "fuzz times a unit vector (v4's); v3 adds fuzz * random_in_unit_sphere()",
                ),
            };
            out.push(render(
                name,
                &format!(
                    "the rough metal's blur differs: your fuzz is {what} ({e}, {})",
                    at("fuzz")
                ),
                with(Methods { fuzz, ..m }),
            ));
        }
        if scene.has_glass() {
            let glasses = [
                (
                    Glass::AlwaysRefract,
                    "glass-always-refracts",
                    "refracts even past the critical angle",
                    "snell",
                ),
                (
                    Glass::TotalInternalReflection,
                    "glass-without-schlick",
                    "reflects only past the critical angle, without Schlick's reflectance",
                    "tir",
                ),
                (
                    Glass::Schlick,
                    "glass-with-schlick",
                    "also reflects with Schlick's probability",
                    "schlick",
                ),
            ];
            for (glass, name, what, topic) in glasses {
                if glass != m.glass {
                    out.push(render(
                        name,
                        &format!("the glass differs: yours {what} ({e}, {}); this image's is the one of {e}'s {}", at(topic), stage.section),
                        with(Methods { glass, ..m }),
                    ));
                }
            }
        }
    }
    let (bw, bh) = stage.size;
    let other_aspect = u64::from(width) * u64::from(bh) != u64::from(height) * u64::from(bw);
    if scene.has_camera() && other_aspect {
        let text = if e == Edition::V3 {
            format!(
                "the view is fitted to your image's shape: v3's viewport_width is aspect_ratio * viewport_height, the ratio the program sets, not the image's ({e}, {})",
                at("viewport")
            )
        } else {
            format!(
                "the picture is stretched: v4's viewport_width is viewport_height * (double(image_width)/image_height), the image's own ratio ({e}, {})",
                at("viewport")
            )
        };
        out.push(render(
            "wrong-aspect",
            &text,
            Variant {
                other_aspect: true,
                ..Variant::default()
            },
        ));
    }
    let made = |name, text: String, change| Mistake {
        name,
        text,
        change,
        version: false,
    };
    if stage.levels == Levels::ClampedGamma {
        out.push(made("no-gamma", format!("the picture is too dark: the linear colour is written without gamma; write linear_to_gamma(c) = sqrt(c) of each channel ({e}, {})", at("gamma")), Change::NoGamma));
        out.push(made("double-gamma", format!("the picture is washed out: gamma 2 is applied twice; take one square root ({e}, {})", at("gamma")), Change::ExtraGamma));
    } else {
        out.push(made("early-gamma", format!("the picture is too light: gamma 2 is applied, but {e}'s Image {} is written linear; the text takes the square root from {} on", stage.image, at("gamma")), Change::ExtraGamma));
    }
    if maxval == 255 {
        out.push(made("wrap", format!("full channels turn black: int(256*c) wraps past 255; clamp it to 0.999 first ({e}, {})", at("clamp")), Change::Wrap));
    }
    let rows = if e == Edition::V4 {
        "write j from 0 (the top) up to image_height-1"
    } else {
        "write j from image_height-1 (the top) down to 0"
    };
    out.push(made(
        "upside-down",
        format!(
            "the picture is upside down: rows are written bottom first; {rows} ({e}, {})",
            at("file")
        ),
        Change::UpsideDown,
    ));
    out.push(made(
        "mirrored",
        format!(
            "the picture is mirrored left to right: write i from 0 up to image_width-1 ({e}, {})",
            at("file")
        ),
        Change::Mirrored,
    ));
    for order in [[2, 1, 0], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1]] {
        let names = order.map(|k| ["r", "g", "b"][k]).join(" ");
        out.push(made(
            "channel-order",
            format!(
                "the colours are swapped: channels are written as {names}; write r g b ({e}, {})",
                at("file")
            ),
            Change::Channels(order),
        ));
    }
    versions(stage, &mut out);
    out
}

/// Adds the book's own versions of `stage` to `out`, each in place of the mistake it would be.
fn versions(stage: &Stage, out: &mut Vec<Mistake>) {
    let own = own_versions(stage);
    out.retain(|x| !own.iter().any(|v| v.change == x.change));
    out.extend(own);
}

/// The book's own versions of `stage` where they are not its listing's: the methods its picture
/// was made with, and its author's program.
#[must_use]
pub fn own_versions(stage: &Stage) -> Vec<Mistake> {
    let (e, m) = (stage.edition, stage.methods);
    let mut own = Vec::new();
    if !m.margin && matches!(stage.picture, Picture::Traced(_)) {
        // Acne is rounding: a follower's program in float rounds its own way, and is right.
        own.push(version(
            "in-float",
            "not a mistake: the listing solved in single precision (float), whose shadow acne differs from the double of the book's programs by its rounding",
            with(Methods { float: true, ..m }),
        ));
    }
    if let Some(Published {
        note,
        methods: Some(p),
        ..
    }) = stage.published
    {
        own.push(version(
            "as-published",
            &format!("the book's own version, not its listing: {note}"),
            with(p),
        ));
    }
    let program_fuzz = e == Edition::V4 && m.fuzz == Fuzz::UnitVector;
    if let (true, Picture::Traced(world)) = (program_fuzz, stage.picture)
        && world.fuzzed()
    {
        own.push(version(
            "as-the-program",
            "the book's own version, not its listing: v4's program's metal adds fuzz * random_in_unit_sphere() where the text adds a unit vector (src/InOneWeekend/material.h)",
            with(Methods { fuzz: Fuzz::InBall, ..m }),
        ));
    }
    if let (Some(p), Picture::Traced(World::Cover(_))) = (stage.published, stage.picture) {
        // The published covers' small spheres came from Microsoft's rand().
        let published = Variant {
            layout: Some(Rand::Msvc),
            ..Variant::default()
        };
        own.push(version(
            "as-published",
            &format!("the book's own version, not its listing: {}", p.note),
            published,
        ));
    }
    if let Some(world) = dev_world(stage, Dev::Text) {
        let drawn = match world {
            World::DevMetal(..) => "the centre sphere at z = -1.2".to_string(),
            World::DevGlass { inner: Some((r, index)), .. } => format!(
                "the hollow sphere's inside a sphere of radius {r} and index {index} (1.00/1.50), not a negative radius, and the centre sphere at z = -1.2"
            ),
            World::DevGlass { left, .. } if left < 1.0 => "an air bubble in water for the left sphere (index 1.00/1.33), the right metal's fuzz 1.0 and the centre sphere at z = -1.2".to_string(),
            _ => "only the left sphere glass, the centre matte at z = -1.2".to_string(),
        };
        let raw = m.fuzz == Fuzz::UnitVector && world.fuzzed();
        let drawn = if raw {
            format!(
                "{drawn}, its metal fuzzed about the reflection of the ray's own direction, not of its unit vector (the dev branch's #1340)"
            )
        } else {
            drawn
        };
        own.push(version(
            "as-the-dev-text",
            &format!(
                "the book's own version, not its listing: v4's dev text (its dev branch, 2024-03-25) draws this image with {drawn}"
            ),
            Variant {
                dev: Some(Dev::Text),
                // And its metal reflects the ray's own direction, not its unit one.
                methods: Some(Methods {
                    fuzz: match m.fuzz {
                        Fuzz::UnitVector => Fuzz::UnitVectorOfRay,
                        f => f,
                    },
                    ..m
                }),
                ..Variant::default()
            },
        ));
    }
    if dev_world(stage, Dev::Picture).is_some() {
        own.push(version(
            "as-the-dev-picture",
            "the book's own version, not its listing: the picture v4's dev branch publishes (2024-03-25), of an air bubble in water for the left sphere (index 1.00/1.33) beside an unfuzzed metal sphere, the centre at z = -1.2 (its listings: fuzz 1.0, and for Image 16 glass of index 1.5)",
            Variant {
                dev: Some(Dev::Picture),
                ..Variant::default()
            },
        ));
    }
    if let (Edition::V4, Picture::Traced(World::Cover(_))) = (e, stage.picture) {
        // v4's program renders the cover at 10 spp with max_depth 20 (its text: 500 and 50).
        let program = Methods {
            fuzz: Fuzz::InBall,
            depth: Some(20),
            ..m
        };
        own.push(version_at("as-the-program", "the book's own version, not its listing: v4's program (src/InOneWeekend/main.cc) renders the cover at samples_per_pixel 10 and max_depth 20, its metal's fuzz a point in the unit ball", with(program), 10));
    }
    if let (Edition::V3, Picture::Traced(World::Cover(_))) = (e, stage.picture) {
        // v3's program renders the cover at 16:9 and 10 spp (its text: 3:2 at 500).
        let program = Variant {
            aspect: Some((16, 9)),
            ..Variant::default()
        };
        own.push(version_at("as-the-program", "the book's own version, not its listing: v3's program (v3/src/InOneWeekend/main.cc) renders the cover at aspect_ratio 16:9, 1200x675, and samples_per_pixel 10", program, 10));
    }
    own
}

/// The sample-count hypothesis for `stage`, in its edition's words: the picture looks like
/// `estimate` samples per pixel where the listing (or `--samples`) says `stated`.
#[must_use]
pub fn samples_text(stage: &Stage, estimate: u32, stated: u32) -> String {
    let what = if estimate < stated {
        "noisier"
    } else {
        "smoother"
    };
    let e = stage.edition;
    format!(
        "the picture is {what} than at {stated} samples per pixel: it looks like about {estimate}; not wrong, but {e}'s listing for its Image {} sets samples_per_pixel = {stated} ({e}, {})",
        stage.image,
        section(e, "clamp")
    )
}

/// `stage`'s methods with those its picture cannot show left out, so two stages that draw the
/// same picture compare equal.
fn shown(stage: &Stage) -> (Picture, Methods, Option<u32>, Levels, (u32, u32)) {
    let mut m = stage.methods;
    // With a margin no root is ever exactly t_min: the hit test's strictness is not seen.
    if m.margin {
        m.inclusive = false;
        m.float = false;
    }
    // 50 bounces or none: the light of a longer path is below a level.
    if m.depth.is_none_or(|d| d >= 50) {
        m.depth = None;
    }
    // Sampled, the stretch of v3's pixels moves an edge by under a pixel at the border.
    if stage.sampled() {
        m.pixels = Pixels::CentredV4;
    }
    if let Picture::Traced(world) = stage.picture {
        if !world.fuzzed() {
            m.fuzz = Fuzz::None;
            m.absorbs = false;
        }
        if !world.has_glass() {
            m.glass = Glass::Schlick;
        }
    }
    (stage.picture, m, stage.samples, stage.levels, stage.size)
}

/// The other images (of either edition) that draw the same picture as `stage`.
#[must_use]
pub fn same_picture(stage: &Stage) -> Vec<&'static Stage> {
    let key = shown(stage);
    all()
        .iter()
        .filter(|s| {
            (s.edition, s.image) != (stage.edition, stage.image)
                && shown(s) == key
                && s.view == stage.view
        })
        .collect()
}

/// The images of `stage`'s edition that are `stage` with its acne fixed (if `stage` has acne),
/// or with acne (if it has none): the two readings of one picture.
#[must_use]
pub fn acne_twins(stage: &Stage) -> Vec<&'static Stage> {
    let (picture, m, samples, levels, size) = shown(stage);
    let flipped = (
        picture,
        Methods {
            margin: !m.margin,
            ..m
        },
        samples,
        levels,
        size,
    );
    all()
        .iter()
        .filter(|s| s.edition == stage.edition && shown(s) == flipped && s.view == stage.view)
        .collect()
}

/// "v4's Images 7 and 8", "v3's Image 16 and v4's Image 18".
#[must_use]
pub fn names(stages: &[&Stage]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < stages.len() {
        let e = stages[i].edition;
        let numbers: Vec<String> = stages[i..]
            .iter()
            .take_while(|s| s.edition == e)
            .map(|s| s.image.to_string())
            .collect();
        i += numbers.len();
        let (last, rest) = numbers.split_last().expect("an image");
        parts.push(if rest.is_empty() {
            format!("{e}'s Image {last}")
        } else {
            format!("{e}'s Images {} and {last}", rest.join(", "))
        });
    }
    parts.join(" and ")
}

/// The remarks for a verdict on `stage`: whether it matched (`as_version`: as one of the book's
/// own versions, which says how; `dev`: as v4's dev text draws it), and the first mistake named.
#[must_use]
pub fn notes(
    stage: &Stage,
    matched: bool,
    (as_version, dev): (bool, bool),
    first_mistake: Option<&str>,
) -> Vec<String> {
    let mut out = Vec::new();
    if matched {
        let same = same_picture(stage);
        // The dev text's spheres are v4's alone: an image of another edition does not draw them.
        if !same.is_empty() && !dev {
            out.push(format!("{} draws the same picture", names(&same)));
        }
        if !stage.methods.margin && matches!(stage.picture, Picture::Traced(_)) {
            let fixed = acne_twins(stage);
            let by = section(stage.edition, "acne");
            out.push(if fixed.is_empty() {
                format!("its shadow acne is the text's own, before {by} fixes it")
            } else {
                format!("its shadow acne is the text's own: {} fixes it ({by}); if you meant that image, the mistake is acne", names(&fixed))
            });
        }
        if let (Some(p), false) = (stage.published, as_version) {
            out.push(format!("note: {}", p.note));
        }
    } else if first_mistake == Some("acne") {
        let mut with_acne = acne_twins(stage);
        with_acne.sort_by_key(|s| s.image);
        if !with_acne.is_empty() {
            out.push(format!(
                "it matches {}, the text's pictures before it fixes the acne",
                names(&with_acne)
            ));
        }
    }
    out
}
