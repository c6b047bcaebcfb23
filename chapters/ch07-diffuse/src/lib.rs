//! Chapter 7: diffuse materials. A ray that hits chapter 5's spheres bounces off in a random
//! direction about the normal and keeps half its light each time, until it escapes to the sky;
//! the image is then written with gamma 2.

use ch05_normals::world;
pub use common::book::acne::T_MIN;
use common::book::background::background;
use common::book::camera::Camera;
use common::book::diffuse::Diffuse;
use common::book::hittable::Hittable;
use common::book::random::Rng;
use common::book::ray::Ray;
use common::book::vec3::Color;
use common::museum::bug::Exhibit;
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

// ANCHOR: reflectance
/// The fraction of light every bounce keeps: the spheres are a 50% grey.
pub const REFLECTANCE: f64 = 0.5;
// ANCHOR_END: reflectance

/// A safety cap on bounces that the book's unlimited recursion cannot tell apart from no cap.
///
/// After k bounces a path carries 0.5ᵏ of the sky's light; 0.5¹⁰⁷⁵ is below the smallest f64
/// (2⁻¹⁰⁷⁴ rounds to even: 0), so from here on every further bounce contributes exactly 0 and
/// stopping is exact. In practice no path comes near it (the test
/// `ch07_paths_stay_far_from_the_bounce_cap` measures the longest path).
pub const MAX_BOUNCES: u32 = 1075;

/// The colour along one diffuse path, and how many times it bounced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Path {
    /// The light the path brings back to the camera.
    pub color: Color,
    /// How many surfaces it bounced off before escaping (or reaching the cap).
    pub bounces: u32,
}

// ANCHOR: color
/// The colour seen along `ray`: sky where it escapes, otherwise [`REFLECTANCE`] times the colour
/// of a ray bounced off the hit point in a `diffuse` direction; hits nearer than `t_min` (the
/// book's [`T_MIN`]) are ignored.
///
/// The book writes this as a recursion, 0.5 · colour(bounced ray); a loop with a running factor
/// computes the same product, and the factor is exact as it is a power of two.
pub fn trace_path<H, R>(ray: &Ray, world: &H, diffuse: Diffuse, t_min: f64, rng: &mut R) -> Path
where
    H: Hittable + ?Sized,
    R: Rng + ?Sized,
{
    let mut ray = *ray;
    let mut factor = 1.0;
    for bounces in 0..MAX_BOUNCES {
        let Some(rec) = world.hit(&ray, t_min, f64::INFINITY) else {
            return Path {
                color: factor * background(&ray),
                bounces,
            };
        };
        factor *= REFLECTANCE;
        ray = Ray::new(rec.p, diffuse.direction(rec.normal, rng));
    }
    Path {
        color: Color::ZERO,
        bounces: MAX_BOUNCES,
    }
}
// ANCHOR_END: color

/// Renders chapter 5's world with diffuse spheres and the sampling in `settings` (the book: 100
/// jittered samples, the in-ball diffuse direction). Write the result with `Gamma::Two`, or
/// the exhibit's gamma.
///
/// An `exhibit` of the bug museum may choose the shadow-acne margin (`acne`) and the diffuse
/// direction (`cos3-diffuse`, which overrides `diffuse`); later chapters' exhibits change
/// nothing here.
#[must_use]
pub fn render_diffuse(
    diffuse: Diffuse,
    settings: &RenderSettings,
    exhibit: Option<Exhibit>,
) -> Rendered {
    let camera = Camera::AXIS_ALIGNED;
    let world = world();
    let diffuse = exhibit.map_or(diffuse, |e| e.diffuse(diffuse));
    let t_min = exhibit.map_or(T_MIN, Exhibit::t_min);
    render(settings, |u, v, sampler| {
        let path = trace_path(
            &camera.get_ray(u, v),
            &world,
            diffuse,
            t_min,
            &mut sampler.rng,
        );
        // The camera ray and one more ray per bounce.
        for _ in 0..=path.bounces {
            sampler.count_ray();
        }
        path.color
    })
}
