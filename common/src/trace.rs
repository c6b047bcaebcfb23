//! Chapter 8: the path tracer's colour: follow a ray from surface to surface, multiplying in
//! each material's attenuation, until it escapes to the sky, is absorbed, or runs out of depth.

use crate::background::background;
use crate::hittable::Hittable;
use crate::material::Material;
use crate::ray::Ray;
use crate::render::Sampler;
use crate::vec3::Color;

/// The book's bounce limit from chapter 8: a path still going after this many bounces is black.
pub const MAX_DEPTH: u32 = 50;

/// The nearest hit must be farther than this, so a scattered ray does not hit its own start
/// point again through rounding error (shadow acne).
pub const T_MIN: f64 = 0.001;

// ANCHOR: ray_color
/// The colour seen along `ray` in `world`, scattering at most `max_depth` times.
///
/// As in the book, the ray after the last allowed bounce is still traced: if it escapes it sees
/// the sky, if it hits anything the path is black. A loop with a running product replaces the
/// book's recursion: the same product (up to rounding order), without a stack frame per bounce.
pub fn ray_color<H>(ray: &Ray, world: &H, max_depth: u32, sampler: &mut Sampler) -> Color
where
    H: Hittable<Material = Material> + ?Sized,
{
    let mut ray = *ray;
    let mut throughput = Color::ONE;
    for depth in 0..=max_depth {
        sampler.count_ray();
        let Some(rec) = world.hit(&ray, T_MIN, f64::INFINITY) else {
            return throughput.mul_elem(background(&ray));
        };
        if depth == max_depth {
            break;
        }
        match rec.material.scatter(&ray, &rec, &mut sampler.rng) {
            Some(scatter) => {
                throughput = throughput.mul_elem(scatter.attenuation);
                ray = scatter.ray;
            }
            None => return Color::ZERO,
        }
    }
    Color::ZERO
}
// ANCHOR_END: ray_color
