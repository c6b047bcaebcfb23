//! The editions (beyond the 2016 book): one stage's picture, sample by sample, with the book's
//! own camera, spheres and tracer and the stage's methods; the chapters' `--edition` renders
//! it, and the check renders it as the picture a follower of that edition should have.

use crate::accel::bvh::Bvh;
use crate::book::acne::{AcneGuard, T_MIN};
use crate::book::background::background;
use crate::book::camera::Camera;
use crate::book::hittable::{Hittable, HittableList};
use crate::book::material::Material;
use crate::book::ray::Ray;
use crate::book::sampling::Sampler;
use crate::book::sphere::Sphere;
use crate::book::trace::{Background, Tracer};
use crate::book::vec3::{Color, Point3, Vec3};
use crate::editions::Edition;
use crate::editions::methods::{Methods, Pixels};
use crate::editions::printed::Printed;
use crate::editions::stage::{Picture, Stage, View, World};
use crate::editions::world::{on_the_ground, spheres};
use crate::plumbing::render::{RenderSettings, Rendered, render};

/// What a stage's rays can hit.
enum Spheres {
    /// Nothing but the sky, or shapes tested by hand.
    None,
    /// Spheres without materials, coloured by their normals.
    Normals(HittableList<Sphere>),
    /// A few spheres, tested in turn.
    List(HittableList<Sphere<Material>>),
    /// A few spheres solved as the listings print them, for a stage without a margin.
    Printed(HittableList<Printed<Material>>),
    /// The cover, through the bounding volume hierarchy (the same hits as the list).
    Tree(Bvh<Material>),
}

/// Everything one sample of a stage needs, made once per image.
pub struct StageSampler {
    stage: Stage,
    methods: Methods,
    camera: Camera,
    spheres: Spheres,
    size: (u32, u32),
}

impl StageSampler {
    /// The sampler of `stage` drawn with `methods` (the stage's own, or a mistake's) at
    /// `width` × `height`.
    #[must_use]
    pub fn new(stage: &Stage, methods: Methods, width: u32, height: u32) -> StageSampler {
        StageSampler::with_camera_aspect(
            stage,
            methods,
            width,
            height,
            stage.camera_aspect(width, height),
        )
    }

    /// As [`StageSampler::new`], with the camera sized for `aspect` whatever the image's; the
    /// rays are those of a `width` × `height` image even if the render is smaller (the check's
    /// coarse look).
    #[must_use]
    pub fn with_camera_aspect(
        stage: &Stage,
        methods: Methods,
        width: u32,
        height: u32,
        aspect: f64,
    ) -> StageSampler {
        let up = Vec3::new(0.0, 1.0, 0.0);
        let camera = match stage.view {
            View::Fixed => Camera {
                lower_left_corner: Point3::new(-aspect, -1.0, -1.0),
                horizontal: Vec3::new(2.0 * aspect, 0.0, 0.0),
                ..Camera::AXIS_ALIGNED
            },
            View::LookAt { from, at, vfov } => Camera::look_at(from, at, up, vfov, aspect),
            View::Lens {
                from,
                at,
                vfov,
                radius,
                focus,
            } => Camera::with_lens(from, at, up, vfov, aspect, 2.0 * radius, focus),
        };
        let spheres = match stage.picture {
            Picture::Normals => Spheres::Normals(on_the_ground()),
            Picture::Traced(w @ World::Cover(_)) => Spheres::Tree(Bvh::from(spheres(w))),
            Picture::Traced(w) if !methods.margin => {
                let (inclusive, float) = (methods.inclusive, methods.float);
                let printed = |sphere| Printed {
                    sphere,
                    inclusive,
                    float,
                };
                Spheres::Printed(spheres(w).objects.into_iter().map(printed).collect())
            }
            Picture::Traced(w) => Spheres::List(spheres(w)),
            _ => Spheres::None,
        };
        StageSampler {
            stage: *stage,
            methods,
            camera,
            spheres,
            size: (width, height),
        }
    }

    /// The image point (s, t) of the camera for the 2016 point (u, v) the renderer gives: the
    /// pixel's corner unsampled, (i + ξ)/W and (j + ξ)/H sampled, j from the bottom.
    fn image_point(&self, u: f64, v: f64) -> (f64, f64) {
        let (w, h) = (f64::from(self.size.0), f64::from(self.size.1));
        let before = |n: f64| (n - 1.0).max(1.0);
        match (self.stage.sampled(), self.methods.pixels) {
            (true, Pixels::CentredV4) => (u, v),
            (true, Pixels::StretchedV3) => (u * w / before(w), v * h / before(h)),
            (false, pixels) => {
                let (i, j) = ((u * w).round(), (v * h).round());
                match pixels {
                    Pixels::CentredV4 => ((i + 0.5) / w, (j + 0.5) / h),
                    Pixels::StretchedV3 => (i / before(w), j / before(h)),
                }
            }
        }
    }

    /// The colour of one sample through the renderer's point (u, v).
    pub fn color(&self, u: f64, v: f64, sampler: &mut Sampler) -> Color {
        let (s, t) = self.image_point(u, v);
        let ray = || self.camera.get_ray(s, t);
        match (self.stage.picture, &self.spheres) {
            (Picture::Gradient { blue, green_up }, _) => {
                let (w, h) = (f64::from(self.size.0), f64::from(self.size.1));
                let (i, j) = ((u * w).round(), (v * h).round());
                let across = |n: f64, of: f64| n / (of - 1.0).max(1.0);
                let green = if green_up { j } else { h - 1.0 - j };
                Color::new(across(i, w), across(green, h), blue)
            }
            (Picture::Sky, _) => background(&ray()),
            (Picture::RedSphere { touching }, _) => {
                let ray = ray();
                let (_, _, d) = quadratic(&ray);
                if d > 0.0 || (touching && d == 0.0) {
                    Color::new(1.0, 0.0, 0.0)
                } else {
                    background(&ray)
                }
            }
            (Picture::NormalSphere, _) => {
                let ray = ray();
                let (a, b, d) = quadratic(&ray);
                let t = if d < 0.0 {
                    -1.0
                } else {
                    (-b - d.sqrt()) / (2.0 * a)
                };
                if t > 0.0 {
                    let n = (ray.at(t) - CENTER).normalize();
                    0.5 * (n + Color::ONE)
                } else {
                    background(&ray)
                }
            }
            (Picture::Normals, Spheres::Normals(world)) => {
                let ray = ray();
                match world.hit(&ray, 0.0, f64::INFINITY) {
                    Some(rec) => 0.5 * (rec.normal + Color::ONE),
                    None => background(&ray),
                }
            }
            (Picture::Traced(_), spheres) => {
                let ray = if self.camera.lens_radius > 0.0 {
                    self.camera.get_ray_from_lens(s, t, sampler.lens_point())
                } else {
                    ray()
                };
                let tracer = Tracer {
                    max_depth: self.methods.max_bounces(),
                    acne: AcneGuard::TMin(if self.methods.margin { T_MIN } else { 0.0 }),
                    background: Background::Sky,
                    scattering: self.methods,
                };
                match spheres {
                    Spheres::List(w) => tracer.ray_color(&ray, w, sampler),
                    Spheres::Printed(w) => tracer.ray_color(&ray, w, sampler),
                    Spheres::Tree(w) => tracer.ray_color(&ray, w, sampler),
                    _ => Color::ZERO,
                }
            }
            _ => Color::ZERO,
        }
    }
}

/// The centre of the early images' sphere, of radius ½.
const CENTER: Point3 = Point3::new(0.0, 0.0, -1.0);

/// The ray's a, b and b² − 4ac against the early images' sphere, as their listings write them.
fn quadratic(ray: &Ray) -> (f64, f64, f64) {
    let oc = ray.origin - CENTER;
    let a = ray.direction.dot(ray.direction);
    let b = 2.0 * oc.dot(ray.direction);
    let c = oc.dot(oc) - 0.25;
    (a, b, b * b - 4.0 * a * c)
}

/// The edition's own settings for `stage` at `width` × `height`: one ray through each pixel
/// before antialiasing, else `samples` jittered samples.
#[must_use]
pub fn settings(stage: &Stage, width: u32, height: u32, samples: u32) -> RenderSettings {
    let s = RenderSettings::new(width, height);
    if stage.sampled() {
        s.jittered(samples.max(1))
    } else {
        s
    }
}

/// Renders `stage` with its own methods and `settings`.
#[must_use]
pub fn render_stage(stage: &Stage, settings: &RenderSettings) -> Rendered {
    let sampler = StageSampler::new(stage, stage.methods, settings.width, settings.height);
    render(settings, |u, v, s| sampler.color(u, v, s))
}

/// The height an edition's program gives an image `width` wide at the stage's aspect:
/// `int(width / aspect)`, and v4 at least 1.
#[must_use]
pub fn height_for(stage: &Stage, width: u32) -> u32 {
    let (a, b) = stage.aspect;
    let h = (f64::from(width) / (f64::from(a) / f64::from(b))) as u32;
    match stage.edition {
        Edition::V4 => h.max(1),
        Edition::V3 => h,
    }
}
