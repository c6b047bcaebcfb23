//! Chapter 8: the path tracer's colour: follow a ray from surface to surface, multiplying in
//! each material's attenuation, until it escapes to the sky, is absorbed, or runs out of depth.

use crate::background::background;
use crate::bug::Exhibit;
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

/// The colour seen along `ray` in `world`, scattering at most `max_depth` times, with the
/// book's choices: [`Tracer::BOOK`] at that depth (see [`Tracer::ray_color`] for the loop).
#[inline]
pub fn ray_color<H>(ray: &Ray, world: &H, max_depth: u32, sampler: &mut Sampler) -> Color
where
    H: Hittable<Material = Material> + ?Sized,
{
    Tracer {
        max_depth,
        ..Tracer::BOOK
    }
    .ray_color(ray, world, sampler)
}

/// What a path sees when it escapes the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Background {
    /// The book's sky (chapter 3).
    Sky,
    /// The same colour in every direction: a white one makes the "furnace" energy test.
    Uniform(Color),
}

impl Background {
    /// The colour seen along `ray`.
    #[inline]
    #[must_use]
    pub fn color(self, ray: &Ray) -> Color {
        match self {
            Background::Sky => background(ray),
            Background::Uniform(c) => c,
        }
    }
}

/// How a scattered ray is kept from hitting the surface it leaves (shadow acne).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AcneGuard {
    /// The book's: ignore hits nearer than this `t` (fails when the scene is much smaller or
    /// larger than the book's, and with t = 0 shows the acne itself).
    TMin(f64),
    /// Re-project the hit onto the surface and start the next ray beyond the point's rounding
    /// bound along the normal, on the side it leaves to, with t_min = 0: holds at any scale.
    Offset,
}

/// A configurable path tracer: [`ray_color`] is `Tracer::BOOK` with the book's choices; tests
/// and the bug museum change one choice at a time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracer {
    /// Bounces allowed, as in [`ray_color`].
    pub max_depth: u32,
    /// The shadow-acne strategy.
    pub acne: AcneGuard,
    /// What escaping paths see.
    pub background: Background,
    /// A mistake from the bug museum to reproduce (or its fix), if any.
    pub exhibit: Option<Exhibit>,
}

impl Tracer {
    /// The book's tracer: 50 bounces, t_min = 0.001, the sky, no exhibit.
    pub const BOOK: Tracer = Tracer {
        max_depth: MAX_DEPTH,
        acne: AcneGuard::TMin(T_MIN),
        background: Background::Sky,
        exhibit: None,
    };

    /// The book's tracer showing one side of a bug-museum exhibit (its acne guard and its
    /// bounces), or [`Tracer::BOOK`] itself for `None`.
    #[must_use]
    pub fn showing(exhibit: Option<Exhibit>) -> Tracer {
        match exhibit {
            Some(e) => Tracer {
                acne: e.acne_guard(),
                exhibit: Some(e),
                ..Tracer::BOOK
            },
            None => Tracer::BOOK,
        }
    }

    // ANCHOR: ray_color
    /// The colour seen along `ray` in `world`: follow it from surface to surface, multiplying in
    /// each material's attenuation, until it escapes, is absorbed, or runs out of bounces.
    ///
    /// As in the book, the ray after the last allowed bounce is still traced: if it escapes it
    /// sees the background, if it hits anything the path is black. A loop with a running product
    /// replaces the book's recursion: the same product (up to rounding order), without a stack
    /// frame per bounce.
    #[inline]
    pub fn ray_color<H>(&self, ray: &Ray, world: &H, sampler: &mut Sampler) -> Color
    where
        H: Hittable<Material = Material> + ?Sized,
    {
        let mut ray = *ray;
        let mut throughput = Color::ONE;
        for depth in 0..=self.max_depth {
            sampler.count_ray();
            let hit = match self.acne {
                AcneGuard::TMin(t_min) => world.hit(&ray, t_min, f64::INFINITY).map(|r| (r, 0.0)),
                AcneGuard::Offset => world.hit_bounded(&ray, 0.0, f64::INFINITY),
            };
            let Some((rec, bound)) = hit else {
                return throughput.mul_elem(self.background.color(&ray));
            };
            if depth == self.max_depth {
                break;
            }
            let scattered = match self.exhibit {
                Some(exhibit) => exhibit.scatter(rec.material, &ray, &rec, &mut sampler.rng),
                None => rec.material.scatter(&ray, &rec, &mut sampler.rng),
            };
            let Some(scatter) = scattered else {
                return Color::ZERO;
            };
            throughput = throughput.mul_elem(scatter.attenuation);
            ray = scatter.ray;
            if self.acne == AcneGuard::Offset {
                // Step off the surface to the side the new ray heads for, past the rounding.
                let side = ray.direction.dot(rec.normal).signum();
                ray.origin = rec.p + (side * 2.0 * bound) * rec.normal;
            }
        }
        Color::ZERO
    }
    // ANCHOR_END: ray_color
}
