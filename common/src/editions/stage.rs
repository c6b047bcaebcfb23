//! The editions (beyond the 2016 book): every numbered image of the v3 and v4 texts that a
//! follower's program renders whole, described once as data: its scene, camera, methods and
//! settings. The check, the chapters (`--edition`) and the book read them from here.
//!
//! Read from the texts (v3.2.3; v4 as its `release` branch, 4.0.0-alpha.1) and checked against
//! their published pictures: `docs/editions/stages.md` has each image with its sources.

use crate::book::vec3::Point3;
use crate::editions::Edition;
use crate::editions::methods::{Bounce, Fuzz, Glass, Methods, Pixels};

/// What the spheres of a traced image are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum World {
    /// The sphere on the ground, both diffuse of this albedo (the diffuse chapter).
    Diffuse(f64),
    /// The metal chapter's four: ground, a matte centre, metal left and right of these fuzzes.
    Metal(f64, f64),
    /// The first glass images: the centre and the left sphere glass, the right metal of fuzz 1.
    AllGlass,
    /// The glass chapter's: a blue matte centre, glass left, metal right of fuzz 0, and inside
    /// the glass, if given, a bubble of this (negative) radius.
    Glass(Option<f64>),
    /// The camera chapter's first: a blue and a red sphere side by side, no ground.
    Wide,
    /// The picture both editions show as "Glass first", from the 2016 era: the centre and the
    /// left sphere glass of index 1.1, the right metal of fuzz 0.
    GlassFirst,
    /// The final scene, its small spheres from this C library's `rand()`.
    Cover(Rand),
    /// v4's dev text (see [`dev_world`]): the metal chapter's four with the centre at z = −1.2.
    DevMetal(f64, f64),
    /// v4's dev text: a blue matte centre at z = −1.2, the left sphere glass of index `left`
    /// with a sphere of (radius, index) inside it if `inner` (a bubble by its index, not a
    /// negative radius), the right metal of `fuzz`.
    DevGlass {
        /// The left sphere's index of refraction.
        left: f64,
        /// The sphere inside it, (radius, index of refraction).
        inner: Option<(f64, f64)>,
        /// The right metal sphere's fuzz.
        fuzz: f64,
    },
}

/// Which of v4's `dev` branch's versions of an image: its text's listing, or its picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Dev {
    /// The dev text's listing.
    Text,
    /// The picture the dev branch publishes (only Images 16 and 17 are rendered anew there):
    /// both of the air bubble, beside a metal sphere unfuzzed where the listings say fuzz 1.
    Picture,
}

/// v4's spheres as its `dev` branch draws them (2024-03-25, a week after the release this crate
/// follows), where they differ: the text puts the centre sphere at z = −1.2 from the metal
/// chapter on, makes the first glass the left sphere alone, "sometimes reflects" an air bubble
/// in water (index 1/1.33) beside metal of fuzz 1, and the hollow sphere an inner sphere of
/// radius 0.4 and index 0.67 (its 1.00/1.50), not a negative radius. Readers meet both.
#[must_use]
pub fn dev_world(stage: &Stage, dev: Dev) -> Option<World> {
    if stage.edition != Edition::V4 {
        return None;
    }
    let glass = |left, inner, fuzz| World::DevGlass { left, inner, fuzz };
    let bubble = 1.0 / 1.33;
    match (stage.picture, dev) {
        (Picture::Traced(World::AllGlass), Dev::Text) => Some(glass(1.5, None, 1.0)),
        (Picture::Traced(World::Glass(None)), Dev::Text) => Some(glass(bubble, None, 1.0)),
        // The dev branch's pictures of Images 16 and 17: the bubble in both, the metal unfuzzed.
        (Picture::Traced(World::AllGlass | World::Glass(None)), Dev::Picture) => {
            Some(glass(bubble, None, 0.0))
        }
        (Picture::Traced(World::Metal(l, r)), Dev::Text) => Some(World::DevMetal(l, r)),
        (Picture::Traced(World::Glass(Some(_))), Dev::Text) => {
            Some(glass(1.5, Some((0.4, 0.67)), 0.0))
        }
        _ => None,
    }
}

impl World {
    /// Whether it has a metal sphere.
    #[must_use]
    pub fn has_metal(self) -> bool {
        !matches!(self, World::Diffuse(_) | World::Wide)
    }

    /// Whether it has a glass sphere.
    #[must_use]
    pub fn has_glass(self) -> bool {
        self.has_metal() && !matches!(self, World::Metal(..) | World::DevMetal(..))
    }

    /// Whether a metal sphere in it is fuzzed, so the fuzz's method shows.
    #[must_use]
    pub fn fuzzed(self) -> bool {
        match self {
            World::Metal(left, right) | World::DevMetal(left, right) => left > 0.0 || right > 0.0,
            World::DevGlass { fuzz, .. } => fuzz > 0.0,
            World::AllGlass | World::Cover(_) => true,
            World::Diffuse(_) | World::Glass(_) | World::GlassFirst | World::Wide => false,
        }
    }
}

/// Which C library's `rand()` drew the cover's small spheres.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Rand {
    /// glibc's, as the programs built on Linux draw it.
    Glibc,
    /// Microsoft's, as the editions' published pictures were made.
    Msvc,
}

/// What an image shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Picture {
    /// The first image: red across, green down (v4) or up (v3), and a constant blue.
    Gradient {
        /// The constant blue.
        blue: f64,
        /// Whether green grows towards the top (v3) or the bottom (v4).
        green_up: bool,
    },
    /// The sky alone.
    Sky,
    /// The red sphere, hit where the discriminant is positive, or also zero (`touching`).
    RedSphere {
        /// Whether a ray that touches the sphere hits it (v4: `discriminant >= 0`).
        touching: bool,
    },
    /// One sphere coloured by its normal.
    NormalSphere,
    /// The sphere on the ground coloured by normals.
    Normals,
    /// A path-traced world.
    Traced(World),
}

/// The camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum View {
    /// At the origin looking down −z at a viewport 2 high, one unit away.
    Fixed,
    /// At `from`, towards `at`, up (0, 1, 0), with `vfov` degrees vertically.
    LookAt {
        /// The eye.
        from: Point3,
        /// What it looks at.
        at: Point3,
        /// The vertical field of view, degrees.
        vfov: f64,
    },
    /// As `LookAt`, through a lens of this radius focused at `focus`.
    Lens {
        /// The eye (the lens's centre).
        from: Point3,
        /// What it looks at.
        at: Point3,
        /// The vertical field of view, degrees.
        vfov: f64,
        /// The lens's radius: v3's aperture / 2, or v4's focus · tan(defocus angle / 2).
        radius: f64,
        /// The distance to the plane in focus.
        focus: f64,
    },
}

/// How a pixel's colour becomes its level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Levels {
    /// `int(255.999 · c)`, before antialiasing.
    Fine,
    /// `int(256 · clamp(c, 0, 0.999))`, linear.
    Clamped,
    /// The same after gamma 2 (`sqrt`).
    ClampedGamma,
    /// 2016's `int(255.99 · sqrt(c))`: the 2016-era picture both editions reuse.
    Book,
}

/// One numbered image of an edition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage {
    /// The edition.
    pub edition: Edition,
    /// Its number in the edition's text ("Image 12").
    pub image: u32,
    /// Its caption.
    pub caption: &'static str,
    /// The section it ends, in the edition's numbering.
    pub section: &'static str,
    /// The 2016 chapter whose lesson it belongs to (the crate that renders it with
    /// `--edition`).
    pub chapter: u32,
    /// The text's image size.
    pub size: (u32, u32),
    /// The aspect ratio the text sets (the height is `int(width / aspect)`).
    pub aspect: (u32, u32),
    /// Samples per pixel (`None`: one ray through each pixel, unsampled).
    pub samples: Option<u32>,
    /// What it shows.
    pub picture: Picture,
    /// Its camera.
    pub view: View,
    /// Its methods.
    pub methods: Methods,
    /// Its levels.
    pub levels: Levels,
    /// Where the published picture was made by other code than its listing, what differs.
    pub published: Option<Published>,
    /// Where the text shows the picture as wrong (it has no listing), what made it.
    pub wrong: Option<&'static str>,
}

/// How a published picture was made where its listing would not make it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Published {
    /// What differs, as a verdict says it.
    pub note: &'static str,
    /// The methods that made it, where they are methods the editions have (not a montage's).
    pub methods: Option<Methods>,
    /// Where it is a composite of equal vertical strips, left to right, each from a render of
    /// its diffuse scene at this reflectance in per cent (v4's gamut pictures).
    pub strips: Option<&'static [u8]>,
}

/// A published picture that no methods here make: a montage, a composite, a JPEG.
const fn made_otherwise(note: &'static str) -> Option<Published> {
    Some(Published {
        note,
        methods: None,
        strips: None,
    })
}

impl Stage {
    /// "v4's Image 12".
    #[must_use]
    pub fn name(&self) -> String {
        format!("{}'s Image {}", self.edition, self.image)
    }

    /// The width / height the camera sees at `width` × `height`: v4 the image's own, v3 the
    /// ratio it sets (its viewport ignores the rounding of the height).
    #[must_use]
    pub fn camera_aspect(&self, width: u32, height: u32) -> f64 {
        match self.edition {
            Edition::V4 => f64::from(width) / f64::from(height),
            Edition::V3 => f64::from(self.aspect.0) / f64::from(self.aspect.1),
        }
    }

    /// The chapter of its edition's text it is in (the section's first number).
    #[must_use]
    pub fn chapter_number(&self) -> u32 {
        let first = self.section.split('.').next().unwrap_or("");
        first.parse().unwrap_or(0)
    }

    /// Whether the sampled methods apply (antialiasing on).
    #[must_use]
    pub fn sampled(&self) -> bool {
        self.samples.is_some()
    }
}

/// Every stage of both editions, v3's then v4's, in image order.
#[must_use]
pub fn all() -> &'static [Stage] {
    &STAGES
}

/// The stage `image` of `edition`, if it renders whole.
#[must_use]
pub fn find(edition: Edition, image: u32) -> Option<&'static Stage> {
    STAGES
        .iter()
        .find(|s| s.edition == edition && s.image == image)
}

/// The stages of `edition` in 2016's `chapter`, in image order.
pub fn of_chapter(edition: Edition, chapter: u32) -> impl Iterator<Item = &'static Stage> {
    STAGES
        .iter()
        .filter(move |s| s.edition == edition && s.chapter == chapter)
}

const V3: Methods = Methods {
    pixels: Pixels::StretchedV3,
    bounce: Bounce::Lambertian,
    margin: true,
    inclusive: true,
    float: false,
    fuzz: Fuzz::InBall,
    absorbs: true,
    glass: Glass::Schlick,
    depth: Some(50),
};

const V4: Methods = Methods {
    pixels: Pixels::CentredV4,
    inclusive: false,
    fuzz: Fuzz::UnitVector,
    ..V3
};

/// v3's first diffuse listings (in-ball, no margin) as the pictures of its Images 7 and 8
/// were made: with v3.2.2's strict hit test.
const V3_STRICT_ACNE: Methods = Methods {
    bounce: Bounce::InBall,
    margin: false,
    inclusive: false,
    ..V3
};

const BASE: Stage = Stage {
    edition: Edition::V4,
    image: 0,
    caption: "",
    section: "",
    chapter: 0,
    size: (400, 225),
    aspect: (16, 9),
    samples: Some(100),
    picture: Picture::Sky,
    view: View::Fixed,
    methods: V4,
    levels: Levels::ClampedGamma,
    published: None,
    wrong: None,
};

/// "Glass first" (v3's Image 13, v4's 15): the text's example of a refraction gone wrong, a
/// 2016-era picture. Fitted to it (docs/editions/disagreements.md, D-all-3), since no code of
/// the books' makes it: every ray is bent as if leaving the glass, so none enters.
const GLASS_FIRST: Stage = Stage {
    caption: "Glass first",
    chapter: 9,
    size: (200, 100),
    aspect: (2, 1),
    // Its file is a 254-colour palette, whose rounding looks like the noise of about 85 spp; a
    // fit on the palette's own colours puts the render at 250 to 300.
    samples: Some(100),
    picture: Picture::Traced(World::GlassFirst),
    methods: Methods {
        glass: Glass::WrongSide,
        ..V4
    },
    levels: Levels::Book,
    wrong: Some(
        "the text's own example of glass gone wrong (\"Is that right? ... But no, it isn't right\"): every ray is refracted as if it were leaving the glass, with index 1.1, so none enters and the world is not flipped; where that refraction fails the ray is absorbed, the black rims",
    ),
    ..BASE
};

const fn p(x: f64, y: f64, z: f64) -> Point3 {
    Point3::new(x, y, z)
}

const COVER_V3: View = View::Lens {
    from: p(13.0, 2.0, 3.0),
    at: p(0.0, 0.0, 0.0),
    vfov: 20.0,
    radius: 0.05,
    focus: 10.0,
};

const DISTANT: View = View::LookAt {
    from: p(-2.0, 2.0, 1.0),
    at: p(0.0, 0.0, -1.0),
    vfov: 90.0,
};

const ZOOM: View = View::LookAt {
    from: p(-2.0, 2.0, 1.0),
    at: p(0.0, 0.0, -1.0),
    vfov: 20.0,
};

/// An unsampled stage of `edition`: pixels by the edition's rule, `int(255.999 · c)`.
const fn early(edition: Edition, image: u32, chapter: u32, picture: Picture) -> Stage {
    Stage {
        edition,
        image,
        chapter,
        picture,
        samples: None,
        levels: Levels::Fine,
        methods: match edition {
            Edition::V3 => V3,
            Edition::V4 => V4,
        },
        ..BASE
    }
}

/// v3's Images 7 and 8 as published.
const STRICT_HIT: &str =
    "the book's picture was made with v3.2.2's strict hit test, t_min < t < t_max";
/// v4's Images 14 and 16 as published.
const NEVER_ABSORBS: &str = "the book's picture was made with a fuzzed metal that never absorbs (no dot(scattered, normal) > 0 test)";

/// v4's Images 11 and 12 as published: five strips, the reflectances of v4's 9.5.
const GAMUT: Option<Published> = Some(Published {
    note: "the book's picture is a composite of five renders, at reflectance 0.1, 0.3, 0.5, 0.7 and 0.9",
    methods: None,
    strips: Some(&[10, 30, 50, 70, 90]),
});

/// √27: v3's lens from (3, 3, 2) focuses on (0, 0, −1), √27 away.
const V3_FOCUS: f64 = 5.196_152_422_706_632;

static STAGES: [Stage; 44] = [
    // v3.2.3
    Stage {
        caption: "First PPM image",
        section: "2.2 Creating an Image File",
        size: (256, 256),
        aspect: (1, 1),
        ..early(
            Edition::V3,
            1,
            1,
            Picture::Gradient {
                blue: 0.25,
                green_up: true,
            },
        )
    },
    Stage {
        caption: "A blue-to-white gradient depending on ray Y coordinate",
        section: "4.2 Sending Rays Into the Scene",
        ..early(Edition::V3, 2, 3, Picture::Sky)
    },
    Stage {
        caption: "A simple red sphere",
        section: "5.2 Creating Our First Raytraced Image",
        ..early(Edition::V3, 3, 4, Picture::RedSphere { touching: false })
    },
    Stage {
        caption: "A sphere colored according to its normal vectors",
        section: "6.1 Shading with Surface Normals",
        ..early(Edition::V3, 4, 5, Picture::NormalSphere)
    },
    Stage {
        caption: "Resulting render of normals-colored sphere with ground",
        section: "6.7 Common Constants and Utility Functions",
        ..early(Edition::V3, 5, 5, Picture::Normals)
    },
    Stage {
        edition: Edition::V3,
        image: 6,
        caption: "Before and after antialiasing",
        section: "7.2 Generating Pixels with Multiple Samples",
        chapter: 6,
        picture: Picture::Normals,
        methods: V3,
        levels: Levels::Clamped,
        published: made_otherwise(
            "the book's picture is an 80x40 montage of two crops (Image 5's and this render's), not a whole render",
        ),
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 7,
        caption: "First render of a diffuse sphere",
        section: "8.2 Limiting the Number of Child Rays",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::InBall,
            margin: false,
            ..V3
        },
        levels: Levels::Clamped,
        published: Some(Published {
            note: STRICT_HIT,
            methods: Some(V3_STRICT_ACNE),
            strips: None,
        }),
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 8,
        caption: "Diffuse sphere, with gamma correction",
        section: "8.3 Using Gamma Correction for Accurate Color Intensity",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::InBall,
            margin: false,
            ..V3
        },
        published: Some(Published {
            note: STRICT_HIT,
            methods: Some(V3_STRICT_ACNE),
            strips: None,
        }),
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 9,
        caption: "Correct rendering of Lambertian spheres",
        section: "8.5 True Lambertian Reflection",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 10,
        caption: "Rendering of diffuse spheres with hemispherical scattering",
        section: "8.6 An Alternative Diffuse Formulation",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::Hemisphere,
            ..V3
        },
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 11,
        caption: "Shiny metal",
        section: "9.5 A Scene with Metal Spheres",
        chapter: 8,
        picture: Picture::Traced(World::Metal(0.0, 0.0)),
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 12,
        caption: "Fuzzed metal",
        section: "9.6 Fuzzy Reflection",
        chapter: 8,
        picture: Picture::Traced(World::Metal(0.3, 1.0)),
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 13,
        section: "10.1 Refraction",
        ..GLASS_FIRST
    },
    Stage {
        edition: Edition::V3,
        image: 14,
        caption: "Glass sphere that always refracts",
        section: "10.2 Snell's Law",
        chapter: 9,
        picture: Picture::Traced(World::AllGlass),
        methods: Methods {
            glass: Glass::AlwaysRefract,
            ..V3
        },
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 15,
        caption: "Glass sphere that sometimes refracts",
        section: "10.3 Total Internal Reflection",
        chapter: 9,
        picture: Picture::Traced(World::Glass(None)),
        methods: Methods {
            glass: Glass::TotalInternalReflection,
            ..V3
        },
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 16,
        caption: "A hollow glass sphere",
        section: "10.5 Modeling a Hollow Glass Sphere",
        chapter: 9,
        picture: Picture::Traced(World::Glass(Some(-0.4))),
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 17,
        caption: "A wide-angle view",
        section: "11.1 Camera Viewing Geometry",
        chapter: 10,
        picture: Picture::Traced(World::Wide),
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 18,
        caption: "A distant view",
        section: "11.2 Positioning and Orienting the Camera",
        chapter: 10,
        picture: Picture::Traced(World::Glass(Some(-0.45))),
        view: DISTANT,
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 19,
        caption: "Zooming in",
        section: "11.2 Positioning and Orienting the Camera",
        chapter: 10,
        picture: Picture::Traced(World::Glass(Some(-0.45))),
        view: ZOOM,
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 20,
        caption: "Spheres with depth-of-field",
        section: "12.2 Generating Sample Rays",
        chapter: 11,
        picture: Picture::Traced(World::Glass(Some(-0.45))),
        view: View::Lens {
            from: p(3.0, 3.0, 2.0),
            at: p(0.0, 0.0, -1.0),
            vfov: 20.0,
            radius: 1.0,
            focus: V3_FOCUS,
        },
        methods: V3,
        ..BASE
    },
    Stage {
        edition: Edition::V3,
        image: 21,
        caption: "Final scene",
        section: "13.1 A Final Render",
        chapter: 12,
        size: (1200, 800),
        aspect: (3, 2),
        samples: Some(500),
        picture: Picture::Traced(World::Cover(Rand::Glibc)),
        view: COVER_V3,
        methods: V3,
        published: made_otherwise(
            "the book's picture (a JPEG) was rendered with Microsoft's rand(), whose small spheres lie elsewhere than glibc's",
        ),
        ..BASE
    },
    // v4, as its release branch (4.0.0-alpha.1)
    Stage {
        caption: "First PPM image",
        section: "2.2 Creating an Image File",
        size: (256, 256),
        aspect: (1, 1),
        ..early(
            Edition::V4,
            1,
            1,
            Picture::Gradient {
                blue: 0.0,
                green_up: false,
            },
        )
    },
    Stage {
        caption: "A blue-to-white gradient depending on ray Y coordinate",
        section: "4.2 Sending Rays Into the Scene",
        ..early(Edition::V4, 2, 3, Picture::Sky)
    },
    Stage {
        caption: "A simple red sphere",
        section: "5.2 Creating Our First Raytraced Image",
        ..early(Edition::V4, 3, 4, Picture::RedSphere { touching: true })
    },
    Stage {
        caption: "A sphere colored according to its normal vectors",
        section: "6.1 Shading with Surface Normals",
        ..early(Edition::V4, 4, 5, Picture::NormalSphere)
    },
    Stage {
        caption: "Resulting render of normals-colored sphere with ground",
        section: "6.7 Common Constants and Utility Functions",
        ..early(Edition::V4, 5, 5, Picture::Normals)
    },
    Stage {
        image: 6,
        caption: "Before and after antialiasing",
        section: "8.2 Generating Pixels with Multiple Samples",
        chapter: 6,
        picture: Picture::Normals,
        levels: Levels::Clamped,
        published: made_otherwise(
            "the book's picture is v3's 80x40 montage of two crops, not a whole render",
        ),
        ..BASE
    },
    Stage {
        image: 7,
        caption: "First render of a diffuse sphere",
        section: "9.1 A Simple Diffuse Material",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::Hemisphere,
            margin: false,
            depth: None,
            ..V4
        },
        levels: Levels::Clamped,
        ..BASE
    },
    Stage {
        image: 8,
        caption: "Second render of a diffuse sphere with limited bounces",
        section: "9.2 Limiting the Number of Child Rays",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::Hemisphere,
            margin: false,
            ..V4
        },
        levels: Levels::Clamped,
        ..BASE
    },
    Stage {
        image: 9,
        caption: "Diffuse sphere with no shadow acne",
        section: "9.3 Fixing Shadow Acne",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        methods: Methods {
            bounce: Bounce::Hemisphere,
            ..V4
        },
        levels: Levels::Clamped,
        ..BASE
    },
    Stage {
        image: 10,
        caption: "Correct rendering of Lambertian spheres",
        section: "9.4 True Lambertian Reflection",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.5)),
        levels: Levels::Clamped,
        ..BASE
    },
    Stage {
        image: 11,
        caption: "The gamut of our renderer so far",
        section: "9.5 Using Gamma Correction for Accurate Color Intensity",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.1)),
        levels: Levels::Clamped,
        published: GAMUT,
        ..BASE
    },
    Stage {
        image: 12,
        caption: "The gamma-corrected render of two diffuse spheres",
        section: "9.5 Using Gamma Correction for Accurate Color Intensity",
        chapter: 7,
        picture: Picture::Traced(World::Diffuse(0.1)),
        published: GAMUT,
        ..BASE
    },
    Stage {
        image: 13,
        caption: "Shiny metal",
        section: "10.5 A Scene with Metal Spheres",
        chapter: 8,
        picture: Picture::Traced(World::Metal(0.0, 0.0)),
        methods: Methods {
            fuzz: Fuzz::None,
            absorbs: false,
            ..V4
        },
        ..BASE
    },
    Stage {
        image: 14,
        caption: "Fuzzed metal",
        section: "10.6 Fuzzy Reflection",
        chapter: 8,
        picture: Picture::Traced(World::Metal(0.3, 1.0)),
        published: Some(Published {
            note: NEVER_ABSORBS,
            methods: Some(Methods {
                absorbs: false,
                ..V4
            }),
            strips: None,
        }),
        ..BASE
    },
    Stage {
        image: 15,
        section: "11.1 Refraction",
        ..GLASS_FIRST
    },
    Stage {
        image: 16,
        caption: "Glass sphere that always refracts",
        section: "11.2 Snell's Law",
        chapter: 9,
        picture: Picture::Traced(World::AllGlass),
        methods: Methods {
            glass: Glass::AlwaysRefract,
            ..V4
        },
        published: Some(Published {
            note: NEVER_ABSORBS,
            methods: Some(Methods {
                glass: Glass::AlwaysRefract,
                absorbs: false,
                ..V4
            }),
            strips: None,
        }),
        ..BASE
    },
    Stage {
        image: 17,
        caption: "Glass sphere that sometimes refracts",
        section: "11.3 Total Internal Reflection",
        chapter: 9,
        picture: Picture::Traced(World::Glass(None)),
        methods: Methods {
            glass: Glass::TotalInternalReflection,
            ..V4
        },
        ..BASE
    },
    Stage {
        image: 18,
        caption: "A hollow glass sphere",
        section: "11.5 Modeling a Hollow Glass Sphere",
        chapter: 9,
        picture: Picture::Traced(World::Glass(Some(-0.4))),
        ..BASE
    },
    Stage {
        image: 19,
        caption: "A wide-angle view",
        section: "12.1 Camera Viewing Geometry",
        chapter: 10,
        picture: Picture::Traced(World::Wide),
        ..BASE
    },
    Stage {
        image: 20,
        caption: "A distant view",
        section: "12.2 Positioning and Orienting the Camera",
        chapter: 10,
        picture: Picture::Traced(World::Glass(Some(-0.4))),
        view: DISTANT,
        ..BASE
    },
    Stage {
        image: 21,
        caption: "Zooming in",
        section: "12.2 Positioning and Orienting the Camera",
        chapter: 10,
        picture: Picture::Traced(World::Glass(Some(-0.4))),
        view: ZOOM,
        ..BASE
    },
    Stage {
        image: 22,
        caption: "Spheres with depth-of-field",
        section: "13.2 Generating Sample Rays",
        chapter: 11,
        picture: Picture::Traced(World::Glass(Some(-0.4))),
        view: View::Lens {
            from: p(-2.0, 2.0, 1.0),
            at: p(0.0, 0.0, -1.0),
            vfov: 20.0,
            // 3.4 · tan(10° / 2).
            radius: 0.297_461_455_988_141_6,
            focus: 3.4,
        },
        ..BASE
    },
    Stage {
        image: 23,
        caption: "Final scene",
        section: "14.1 A Final Render",
        chapter: 12,
        size: (1200, 675),
        samples: Some(500),
        picture: Picture::Traced(World::Cover(Rand::Glibc)),
        view: View::Lens {
            from: p(13.0, 2.0, 3.0),
            at: p(0.0, 0.0, 0.0),
            vfov: 20.0,
            // 10 · tan(0.6° / 2).
            radius: 0.052_360_356_057_001_275,
            focus: 10.0,
        },
        published: made_otherwise(
            "the book's picture (a JPEG) was rendered with Microsoft's rand(), whose small spheres lie elsewhere than glibc's",
        ),
        ..BASE
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lens_radii_are_the_texts_angles() {
        let radius = |s: &Stage| match s.view {
            View::Lens { radius, focus, .. } => (radius, focus),
            _ => panic!("no lens"),
        };
        let (r, f) = radius(find(Edition::V4, 22).unwrap());
        assert!((r - f * libm::tan(5f64.to_radians())).abs() < 1e-15);
        let (r, f) = radius(find(Edition::V4, 23).unwrap());
        assert!((r - f * libm::tan(0.3f64.to_radians())).abs() < 1e-15);
        let from = p(3.0, 3.0, 2.0);
        assert!(((from - p(0.0, 0.0, -1.0)).length() - V3_FOCUS).abs() < 1e-15);
    }

    #[test]
    fn every_stage_is_numbered_once_in_order() {
        for edition in [Edition::V3, Edition::V4] {
            let numbers: Vec<u32> = all()
                .iter()
                .filter(|s| s.edition == edition)
                .map(|s| s.image)
                .collect();
            assert!(numbers.windows(2).all(|w| w[0] < w[1]), "{numbers:?}");
            // Every numbered image, from the first to the cover.
            let last = if edition == Edition::V3 { 21 } else { 23 };
            assert_eq!(numbers, (1..=last).collect::<Vec<_>>());
        }
        // The one image the text shows as wrong: v3's and v4's glass-first picture.
        let wrong: Vec<_> = all()
            .iter()
            .filter(|s| s.wrong.is_some())
            .map(|s| s.name())
            .collect();
        assert_eq!(wrong, ["v3's Image 13", "v4's Image 15"]);
        assert!(
            all()
                .iter()
                .all(|s| !s.caption.is_empty() && s.chapter >= 1)
        );
    }
}
