//! Beyond the book (chapters 7 to 11's mistakes): the classic mistakes of the book and its
//! readers, each reproducible by name beside its fix, so its effect on the image can be seen and
//! measured. An exhibit changes the method only through the core's interfaces: the tracer's
//! [`Scattering`] rule, a camera-ray function, the acne guard, the diffuse direction, the gamma.

use crate::book::acne::{AcneGuard, T_MIN};
use crate::book::camera::{Camera, Lens};
use crate::book::diffuse::Diffuse;
use crate::book::hittable::HitRecord;
use crate::book::image::Gamma;
use crate::book::material::{Material, Reflectance, Scatter, dielectric_sides, refract};
use crate::book::random::Rng;
use crate::book::ray::Ray;
use crate::book::sampling::Sampler;
use crate::book::trace::{ByMaterial, Scattering, Tracer};
use crate::book::vec3::Color;

/// A mistake on show. Some are the book's own defaults (the chapters follow the book); for
/// those the fix is the alternative the library offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Bug {
    /// Chapter 7: t_min = 0, so scattered rays re-hit their own surface (fix: 0.001).
    Acne,
    /// Chapter 7: the linear colour written without gamma 2 (fix: √c).
    NoGamma,
    /// Chapter 7 (the book's default): N + a point *in* the ball, density (2/π)cos³θ
    /// (fix: N + a point *on* the sphere, Lambert's cos θ/π).
    Cos3Diffuse,
    /// Chapter 8 (the book's default): a fuzzed reflection that dips below the surface is
    /// absorbed, darkening rough metal (fix: draw the fuzz again, keeping the energy).
    FuzzAbsorbed,
    /// Chapter 9's first listing: glass attenuation (1, 1, 0), which kills the blue channel
    /// (fix: (1, 1, 1)).
    GlassAttenuation,
    /// Chapter 9's first dielectric, the book's admitted bug: it refracts when it can and
    /// returns "absorbed" when it would reflect, so glass never reflects (fix: reflect).
    NeverReflects,
    /// Chapter 9 (the book's default): Schlick's formula given η·cos θᵢ for rays leaving glass
    /// (fix: the cosine of the outside angle).
    LeavingSchlick,
    /// Chapter 11: the defocus ray starts at the camera centre though its direction was aimed
    /// from the lens point (fix: start it at the lens point).
    DefocusFromCentre,
}

impl Bug {
    /// Every exhibit, in chapter order.
    pub const ALL: [Bug; 8] = [
        Bug::Acne,
        Bug::NoGamma,
        Bug::Cos3Diffuse,
        Bug::FuzzAbsorbed,
        Bug::GlassAttenuation,
        Bug::NeverReflects,
        Bug::LeavingSchlick,
        Bug::DefocusFromCentre,
    ];

    /// The chapter that teaches it, whose program shows it with `--bug`.
    #[must_use]
    pub const fn chapter(self) -> u32 {
        match self {
            Bug::Acne | Bug::NoGamma | Bug::Cos3Diffuse => 7,
            Bug::FuzzAbsorbed => 8,
            Bug::GlassAttenuation | Bug::NeverReflects | Bug::LeavingSchlick => 9,
            Bug::DefocusFromCentre => 11,
        }
    }

    /// The mistake itself.
    #[must_use]
    pub const fn shown(self) -> Exhibit {
        Exhibit {
            bug: self,
            fixed: false,
        }
    }

    /// Its correction.
    #[must_use]
    pub const fn fixed(self) -> Exhibit {
        Exhibit {
            bug: self,
            fixed: true,
        }
    }
}

/// One side of an exhibit: the bug, or its fix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Exhibit {
    /// Which mistake.
    pub bug: Bug,
    /// Whether this is the correction rather than the mistake.
    pub fixed: bool,
}

/// How many times a fuzzed reflection is redrawn before the fix gives up and absorbs it.
const FUZZ_TRIES: u32 = 64;

impl Exhibit {
    /// The gamma an image is written with.
    #[must_use]
    pub fn gamma(self) -> Gamma {
        match self {
            Exhibit {
                bug: Bug::NoGamma,
                fixed: false,
            } => Gamma::Linear,
            _ => Gamma::Two,
        }
    }

    /// The nearest hit a bounced ray may take: 0 for the acne mistake, else the book's.
    #[must_use]
    pub fn t_min(self) -> f64 {
        match self {
            Exhibit {
                bug: Bug::Acne,
                fixed: false,
            } => 0.0,
            _ => T_MIN,
        }
    }

    /// The shadow-acne strategy: the book's, at [`Exhibit::t_min`].
    #[must_use]
    pub fn acne_guard(self) -> AcneGuard {
        AcneGuard::TMin(self.t_min())
    }

    /// The diffuse direction: the exhibit's for the cos³ mistake, else `otherwise`.
    #[must_use]
    pub fn diffuse(self, otherwise: Diffuse) -> Diffuse {
        match self {
            Exhibit {
                bug: Bug::Cos3Diffuse,
                fixed,
            } => {
                if fixed {
                    Diffuse::Lambertian
                } else {
                    Diffuse::InBall
                }
            }
            _ => otherwise,
        }
    }

    /// The camera ray through (s, t) from a random point of the lens, with this exhibit's
    /// mistake or fix.
    pub fn camera_ray<R: Rng + ?Sized>(self, camera: &Camera, s: f64, t: f64, rng: &mut R) -> Ray {
        if self.bug != Bug::DefocusFromCentre || self.fixed {
            return camera.get_ray_through_lens(s, t, rng);
        }
        // Aimed from the lens point, but started at the centre.
        let offset = camera.lens_offset(rng);
        let pinhole = camera.get_ray(s, t);
        Ray::new(pinhole.origin, pinhole.direction - offset)
    }

    /// The bounce of `ray` off `material` at `rec`, with this exhibit's mistake or fix.
    pub fn scatter<R: Rng + ?Sized>(
        self,
        material: &Material,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        rng: &mut R,
    ) -> Option<Scatter> {
        let Exhibit { bug, fixed } = self;
        match (bug, *material) {
            (Bug::Cos3Diffuse, Material::Lambertian { albedo, diffuse }) => {
                let diffuse = self.diffuse(diffuse);
                Material::Lambertian { albedo, diffuse }.scatter(ray, rec, rng)
            }
            (
                Bug::LeavingSchlick,
                Material::Dielectric {
                    refractive_index, ..
                },
            ) => {
                let reflectance = if fixed {
                    Reflectance::SchlickOutside
                } else {
                    Reflectance::SchlickBook
                };
                Material::Dielectric {
                    refractive_index,
                    reflectance,
                }
                .scatter(ray, rec, rng)
            }
            (Bug::GlassAttenuation, Material::Dielectric { .. }) if !fixed => {
                let mut s = material.scatter(ray, rec, rng)?;
                s.attenuation = s.attenuation.mul_elem(Color::new(1.0, 1.0, 0.0));
                Some(s)
            }
            (
                Bug::NeverReflects,
                Material::Dielectric {
                    refractive_index, ..
                },
            ) if !fixed => {
                let (outward, ratio) = dielectric_sides(ray, rec, refractive_index);
                // Where it should reflect, the book's first listing reports "absorbed".
                refract(ray.direction, outward, ratio).map(|direction| Scatter {
                    attenuation: Color::ONE,
                    ray: Ray::new(rec.p, direction),
                })
            }
            (Bug::FuzzAbsorbed, Material::Metal { .. }) if fixed => {
                (0..FUZZ_TRIES).find_map(|_| material.scatter(ray, rec, rng))
            }
            _ => material.scatter(ray, rec, rng),
        }
    }
}

impl Scattering for Exhibit {
    #[inline]
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter> {
        Exhibit::scatter(*self, rec.material, ray, rec, &mut sampler.rng)
    }
}

/// No exhibit, or one: a chapter's `--bug`/`--fix` flags give an `Option<Exhibit>`.
impl Scattering for Option<Exhibit> {
    #[inline]
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter> {
        match self {
            Some(exhibit) => Scattering::scatter(exhibit, ray, rec, sampler),
            None => ByMaterial.scatter(ray, rec, sampler),
        }
    }
}

/// The book's tracer showing one side of an exhibit (its acne guard and its bounces), or the
/// book's own choices for `None`.
#[must_use]
pub fn showing(exhibit: Option<Exhibit>) -> Tracer<Option<Exhibit>> {
    let acne = exhibit.map_or(AcneGuard::BOOK, Exhibit::acne_guard);
    Tracer {
        acne,
        ..Tracer::BOOK
    }
    .with_scattering(exhibit)
}

/// The book's thin lens, or an exhibit's mistake or fix of it.
impl Lens for Option<Exhibit> {
    #[inline]
    fn ray(&self, camera: &Camera, s: f64, t: f64, sampler: &mut Sampler) -> Ray {
        match self {
            Some(e) => e.camera_ray(camera, s, t, &mut sampler.rng),
            None => camera.get_ray_from_lens(s, t, sampler.lens_point()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_named_mistake_changes_anything() {
        for bug in Bug::ALL {
            let (shown, fixed) = (bug.shown(), bug.fixed());
            assert_eq!(fixed.gamma(), Gamma::Two);
            assert_eq!(fixed.acne_guard(), AcneGuard::TMin(T_MIN));
            assert_eq!(shown.gamma() == Gamma::Linear, bug == Bug::NoGamma);
            assert_eq!(shown.acne_guard() == AcneGuard::TMin(0.0), bug == Bug::Acne);
        }
    }
}
