//! Chapters 7 to 11, the bug museum: the classic mistakes of the book and its readers, each
//! reproducible by name beside its fix, so its effect on the image can be seen and measured.

use crate::camera::Camera;
use crate::diffuse::Diffuse;
use crate::hittable::HitRecord;
use crate::image::Gamma;
use crate::material::{Material, Reflectance, Scatter, refract};
use crate::random::{Rng, random_in_unit_disk};
use crate::ray::Ray;
use crate::trace::{AcneGuard, T_MIN};
use crate::vec3::Color;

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
    /// Chapter 9's first listing: glass attenuation (1, 1, 0), which kills the blue channel
    /// (fix: (1, 1, 1)).
    GlassAttenuation,
    /// Chapter 9's first dielectric, the book's admitted bug: it refracts when it can and
    /// returns "absorbed" when it would reflect, so glass never reflects (fix: reflect).
    NeverReflects,
    /// Chapter 9 (the book's default): Schlick's formula given η·cos θᵢ for rays leaving glass
    /// (fix: the cosine of the outside angle).
    LeavingSchlick,
    /// Chapter 8 (the book's default): a fuzzed reflection that dips below the surface is
    /// absorbed, darkening rough metal (fix: draw the fuzz again, keeping the energy).
    FuzzAbsorbed,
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

    /// The shadow-acne strategy.
    #[must_use]
    pub fn acne_guard(self) -> AcneGuard {
        match self {
            Exhibit {
                bug: Bug::Acne,
                fixed: false,
            } => AcneGuard::TMin(0.0),
            _ => AcneGuard::TMin(T_MIN),
        }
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

    /// The camera ray through (s, t) from a random point of the lens.
    pub fn camera_ray<R: Rng + ?Sized>(self, camera: &Camera, s: f64, t: f64, rng: &mut R) -> Ray {
        if self.bug != Bug::DefocusFromCentre || self.fixed {
            return camera.get_ray_through_lens(s, t, rng);
        }
        let rd = camera.lens_radius * random_in_unit_disk(rng);
        let offset = camera.u * rd.x + camera.v * rd.y;
        let target = camera.lower_left_corner + s * camera.horizontal + t * camera.vertical;
        Ray::new(camera.origin, target - camera.origin - offset)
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
                let d_dot_n = ray.direction.dot(rec.normal);
                let (outward, ratio) = if d_dot_n > 0.0 {
                    (-rec.normal, refractive_index)
                } else {
                    (rec.normal, 1.0 / refractive_index)
                };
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
