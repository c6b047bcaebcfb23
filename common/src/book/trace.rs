//! Chapter 8: the path tracer's colour: follow a ray from surface to surface, multiplying in
//! each material's attenuation, until it escapes to the sky, is absorbed, or runs out of depth.

use crate::book::acne::AcneGuard;
use crate::book::background::background;
use crate::book::diffuse::scattered;
use crate::book::hittable::{HitRecord, Hittable};
use crate::book::material::{Material, Scatter};
use crate::book::ray::Ray;
use crate::book::sampling::Sampler;
use crate::book::vec3::Color;

/// The book's bounce limit from chapter 8: a path still going after this many bounces is black.
pub const MAX_DEPTH: u32 = 50;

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

/// The rule that turns a hit into a bounce. The book's is [`ByMaterial`]: each material
/// scatters as it says; the bug museum supplies others to show a mistake or its fix.
pub trait Scattering {
    /// The bounce of `ray` at `rec`, drawn from the sample's `sampler`, or `None` if the ray
    /// is absorbed.
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter>;
}

/// The book's rule: the material hit decides ([`Material::scatter`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ByMaterial;

impl Scattering for ByMaterial {
    #[inline]
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter> {
        // Beyond the book: a spread sampler places a sample's first diffuse bounce too.
        if let Material::Lambertian { albedo, diffuse } = *rec.material
            && let Some(along) = sampler.first_bounce_direction()
        {
            let offset = diffuse.offset_along(along, &mut sampler.rng);
            let direction = scattered(rec.normal, offset);
            return Some(Scatter {
                attenuation: albedo,
                ray: Ray::new(rec.p, direction),
            });
        }
        rec.material.scatter(ray, rec, &mut sampler.rng)
    }
}

/// A configurable path tracer: [`ray_color`] is `Tracer::BOOK` with the book's choices; tests
/// change one choice at a time, and the bug museum its scattering rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracer<S = ByMaterial> {
    /// Bounces allowed, as in [`ray_color`].
    pub max_depth: u32,
    /// The shadow-acne strategy.
    pub acne: AcneGuard,
    /// What escaping paths see.
    pub background: Background,
    /// How a hit becomes a bounce.
    pub scattering: S,
}

impl Tracer {
    /// The book's tracer: 50 bounces, t_min = 0.001, the sky, each material's own scattering.
    pub const BOOK: Tracer = Tracer {
        max_depth: MAX_DEPTH,
        acne: AcneGuard::BOOK,
        background: Background::Sky,
        scattering: ByMaterial,
    };
}

impl<S> Tracer<S> {
    /// The same tracer with another scattering rule.
    #[must_use]
    pub fn with_scattering<T>(self, scattering: T) -> Tracer<T> {
        Tracer {
            max_depth: self.max_depth,
            acne: self.acne,
            background: self.background,
            scattering,
        }
    }
}

// ANCHOR: ray_color
impl<S: Scattering> Tracer<S> {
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
            let Some((rec, bound)) = self.nearest_hit(&ray, world) else {
                return throughput.mul_elem(self.background.color(&ray));
            };
            if depth == self.max_depth {
                break;
            }
            let Some(scatter) = self.scattering.scatter(&ray, &rec, sampler) else {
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
}
// ANCHOR_END: ray_color

impl<S: Scattering> Tracer<S> {
    /// The hit the acne guard allows, with the bound on its point's rounding (0 for t_min).
    #[inline]
    fn nearest_hit<'w, H>(&self, ray: &Ray, world: &'w H) -> Option<(HitRecord<'w, Material>, f64)>
    where
        H: Hittable<Material = Material> + ?Sized,
    {
        match self.acne {
            AcneGuard::TMin(t_min) => world.hit(ray, t_min, f64::INFINITY).map(|r| (r, 0.0)),
            AcneGuard::Offset => world.hit_bounded(ray, 0.0, f64::INFINITY),
        }
    }
}
