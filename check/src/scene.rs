//! Beyond the book: the pictures the check knows, one per chapter and scene, with the book's
//! settings for each, and every numbered image of the later editions (`common::editions`).

use common::editions::Edition;
use common::editions::stage::{self, Levels, Picture, Stage, View};

/// One picture of the book.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scene {
    /// Chapter 1's gradient.
    Ch01,
    /// Chapter 2's gradient, computed with `Vec3`.
    Ch02,
    /// Chapter 3's sky.
    Ch03,
    /// Chapter 4's red sphere.
    Ch04,
    /// Chapter 5's first picture: one sphere shaded by its normal.
    Ch05Single,
    /// Chapter 5's last picture: the sphere on the ground sphere.
    Ch05World,
    /// Chapter 6: chapter 5's world, antialiased.
    Ch06,
    /// Chapter 7: the diffuse grey spheres.
    Ch07,
    /// Chapter 8: metal.
    Ch08,
    /// Chapter 9: glass.
    Ch09,
    /// Chapter 10's field-of-view picture.
    Ch10Fov,
    /// Chapter 10's view from above and to the left, 90°.
    Ch10LookAt,
    /// Chapter 10's zoomed view, 20°.
    Ch10Zoom,
    /// Chapter 11: defocus blur.
    Ch11,
    /// Chapter 12: the cover.
    Ch12,
    /// A numbered image of a later edition.
    Later(Later),
}

/// A numbered image of a later edition, by its edition and number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Later {
    /// The edition.
    pub edition: Edition,
    /// The image's number in its text.
    pub image: u32,
}

impl Later {
    /// Its description.
    #[must_use]
    pub fn stage(self) -> &'static Stage {
        stage::find(self.edition, self.image).expect("a stage that exists")
    }
}

impl Scene {
    /// Every picture, in chapter order.
    pub const ALL: [Scene; 15] = [
        Scene::Ch01,
        Scene::Ch02,
        Scene::Ch03,
        Scene::Ch04,
        Scene::Ch05Single,
        Scene::Ch05World,
        Scene::Ch06,
        Scene::Ch07,
        Scene::Ch08,
        Scene::Ch09,
        Scene::Ch10Fov,
        Scene::Ch10LookAt,
        Scene::Ch10Zoom,
        Scene::Ch11,
        Scene::Ch12,
    ];

    /// Every picture: the 2016 book's in chapter order, then each later edition's in its
    /// images' order.
    #[must_use]
    pub fn every() -> Vec<Scene> {
        let later = stage::all().iter().map(Scene::of_stage);
        Scene::ALL.into_iter().chain(later).collect()
    }

    /// The scene of a later edition's image.
    #[must_use]
    pub fn of_stage(s: &Stage) -> Scene {
        Scene::Later(Later {
            edition: s.edition,
            image: s.image,
        })
    }

    /// The later edition's image this is, if it is one.
    #[must_use]
    pub fn stage(self) -> Option<&'static Stage> {
        match self {
            Scene::Later(l) => Some(l.stage()),
            _ => None,
        }
    }

    /// The chapter's number (for a later edition's image, the 2016 chapter of its stage).
    #[must_use]
    pub fn chapter(self) -> u32 {
        match self {
            Scene::Later(l) => l.stage().chapter,
            Scene::Ch01 => 1,
            Scene::Ch02 => 2,
            Scene::Ch03 => 3,
            Scene::Ch04 => 4,
            Scene::Ch05Single | Scene::Ch05World => 5,
            Scene::Ch06 => 6,
            Scene::Ch07 => 7,
            Scene::Ch08 => 8,
            Scene::Ch09 => 9,
            Scene::Ch10Fov | Scene::Ch10LookAt | Scene::Ch10Zoom => 10,
            Scene::Ch11 => 11,
            Scene::Ch12 => 12,
        }
    }

    /// The chapter's package name (`ch08-metal`).
    #[must_use]
    pub fn package(self) -> &'static str {
        [
            "ch01-output-image",
            "ch02-vec3",
            "ch03-rays-background",
            "ch04-sphere",
            "ch05-normals",
            "ch06-antialiasing",
            "ch07-diffuse",
            "ch08-metal",
            "ch09-dielectric",
            "ch10-camera",
            "ch11-defocus",
            "ch12-cover",
        ][self.chapter() as usize - 1]
    }

    /// The scene's name where its chapter has several (`--scene NAME`).
    #[must_use]
    pub fn scene_name(self) -> Option<&'static str> {
        match self {
            Scene::Ch05Single => Some("single"),
            Scene::Ch05World => Some("world"),
            Scene::Ch10Fov => Some("fov"),
            Scene::Ch10LookAt => Some("look-at"),
            Scene::Ch10Zoom => Some("zoom"),
            _ => None,
        }
    }

    /// The package and scene, as the verdict names them (`ch10-camera zoom`; `v4's Image 12`).
    #[must_use]
    pub fn label(self) -> String {
        if let Some(s) = self.stage() {
            return s.name();
        }
        match self.scene_name() {
            Some(s) => format!("{} {s}", self.package()),
            None => self.package().to_owned(),
        }
    }

    /// What the picture shows, in a few words.
    #[must_use]
    pub fn what(self) -> &'static str {
        match self {
            Scene::Later(l) => l.stage().caption,
            Scene::Ch01 | Scene::Ch02 => "the red-green gradient",
            Scene::Ch03 => "the sky",
            Scene::Ch04 => "the red sphere",
            Scene::Ch05Single => "one sphere coloured by its normal",
            Scene::Ch05World => "the sphere on the ground, coloured by normals",
            Scene::Ch06 => "chapter 5's world, antialiased",
            Scene::Ch07 => "the grey diffuse spheres",
            Scene::Ch08 => "a matte sphere between two metal ones",
            Scene::Ch09 => "blue matte, gold metal and hollow glass spheres",
            Scene::Ch10Fov => "a blue and a red sphere at 90°",
            Scene::Ch10LookAt => "chapter 9's spheres from above, 90°",
            Scene::Ch10Zoom => "chapter 9's spheres from above, 20°",
            Scene::Ch11 => "chapter 9's spheres through a wide lens",
            Scene::Ch12 => "the cover's field of random spheres",
        }
    }

    /// The chapter's scene without `--scene`: the chapter's last picture.
    pub fn of_chapter(chapter: u32, scene: Option<&str>) -> Result<Scene, String> {
        let of: Vec<Scene> = Scene::ALL
            .into_iter()
            .filter(|s| s.chapter() == chapter)
            .collect();
        if of.is_empty() {
            return Err(format!(
                "no chapter {chapter}: the book's chapters are 1 to 12"
            ));
        }
        match scene {
            None => Ok(*of.last().expect("a scene")),
            Some(name) => of
                .iter()
                .copied()
                .find(|s| s.scene_name() == Some(name))
                .ok_or_else(|| {
                    let names: Vec<&str> = of.iter().filter_map(|s| s.scene_name()).collect();
                    if names.is_empty() {
                        format!("chapter {chapter} has one picture; --scene {name} names none")
                    } else {
                        format!(
                            "chapter {chapter} has no scene {name}; its scenes are {}",
                            names.join(", ")
                        )
                    }
                }),
        }
    }

    /// The book's image size.
    #[must_use]
    pub fn book_size(self) -> (u32, u32) {
        match self {
            Scene::Later(l) => l.stage().size,
            Scene::Ch12 => (1200, 800),
            _ => (200, 100),
        }
    }

    /// The book's samples per pixel, for the chapters that sample (6 on).
    #[must_use]
    pub fn book_samples(self) -> Option<u32> {
        if let Some(s) = self.stage() {
            return s.samples;
        }
        match self.chapter() {
            1..=5 => None,
            12 => Some(10),
            _ => Some(100),
        }
    }

    /// Whether the book writes this picture with gamma 2 (chapter 7 on); before, linear.
    #[must_use]
    pub fn gamma_two(self) -> bool {
        match self.stage() {
            Some(s) => matches!(s.levels, Levels::ClampedGamma | Levels::Book),
            None => self.chapter() >= 7,
        }
    }

    /// Whether the camera is the book's fixed 4 × 2 view (chapters 3 to 9), which does not
    /// follow the image's aspect.
    #[must_use]
    pub fn fixed_view(self) -> bool {
        match self.stage() {
            // v3's viewport keeps the ratio it sets; v4's follows the image.
            Some(s) => s.edition == Edition::V3,
            None => (3..=9).contains(&self.chapter()),
        }
    }

    /// Whether the scene has a camera at all (chapters 1 and 2 draw a gradient).
    #[must_use]
    pub fn has_camera(self) -> bool {
        match self.stage() {
            Some(s) => !matches!(s.picture, Picture::Gradient { .. }),
            None => self.chapter() >= 3,
        }
    }

    /// Whether its surfaces scatter light (chapter 7 on).
    #[must_use]
    pub fn bounces(self) -> bool {
        match self.stage() {
            Some(s) => matches!(s.picture, Picture::Traced(_)),
            None => self.chapter() >= 7,
        }
    }

    /// Whether it has metal spheres.
    #[must_use]
    pub fn has_metal(self) -> bool {
        match self.stage().map(|s| s.picture) {
            Some(Picture::Traced(w)) => w.has_metal(),
            Some(_) => false,
            None => self.bounces() && !matches!(self, Scene::Ch07 | Scene::Ch10Fov),
        }
    }

    /// Whether it has glass spheres.
    #[must_use]
    pub fn has_glass(self) -> bool {
        match self.stage().map(|s| s.picture) {
            Some(Picture::Traced(w)) => w.has_glass(),
            Some(_) => false,
            None => self.has_metal() && self != Scene::Ch08,
        }
    }

    /// Whether it is seen through a lens (chapter 11 on).
    #[must_use]
    pub fn has_lens(self) -> bool {
        match self.stage() {
            Some(s) => matches!(s.view, View::Lens { .. }),
            None => self.chapter() >= 11,
        }
    }
}
