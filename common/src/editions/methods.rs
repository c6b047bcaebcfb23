//! The editions (beyond the 2016 book): the methods v3 and v4 compute differently, each a small
//! named variant beside the 2016 method it replaces, and the bounce rule that applies them
//! through the book's own tracer (`book::trace::Tracer`), so there is no second tracer.

use crate::book::hittable::HitRecord;
use crate::book::material::{Material, Scatter, reflect, refract};
use crate::book::random::{
    PixelRng, random_in_unit_sphere, random_on_hemisphere, random_unit_vector, uniform,
};
use crate::book::ray::Ray;
use crate::book::sampling::Sampler;
use crate::book::trace::Scattering;
use crate::book::vec3::{Color, Vec3};

/// Where a pixel's rays pass through the image rectangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Pixels {
    /// v3: u = (i + ξ)/(W − 1), v = (j + ξ)/(H − 1), so the last column and row reach past the
    /// rectangle by a pixel (2016 divides by W and H; unsampled, ξ = 0).
    StretchedV3,
    /// v4: the pixel's square around its centre (i + ½)/W; sampled, (i + ξ)/W as in 2016.
    CentredV4,
}

/// How a diffuse bounce picks its direction about the surface's normal N.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Bounce {
    /// N plus a point in the unit ball (2016's, and v3's first diffuse images).
    InBall,
    /// A direction uniform in the hemisphere about N (v4's first diffuse images; v3's
    /// "alternative diffuse formulation").
    Hemisphere,
    /// N plus a unit vector, the true Lambertian; a sum that cancels to near zero is replaced by
    /// N (the guard v3 and v4 add with their Lambertian material; without it the measure-zero
    /// case is the only difference).
    Lambertian,
}

/// How a metal blurs its reflection.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Fuzz {
    /// No fuzz and no test: the first metal listing of v4 (its Image 13).
    None,
    /// fuzz · a point in the unit ball (2016 and v3).
    InBall,
    /// fuzz · a unit vector, added to the unit reflection (v4's text).
    UnitVector,
    /// fuzz · a unit vector, added to the reflection of the ray's own direction, not made unit
    /// first (v4's dev text of 2024-03-25, its #1340; upstream restored the unit in #1499), so
    /// a longer ray is fuzzed less.
    UnitVectorOfRay,
}

/// How glass chooses between reflecting and refracting.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Glass {
    /// Always refract (the first dielectric listing of v3 and v4): a ray past the critical angle
    /// still bends, by the listing's `fabs` under the root.
    AlwaysRefract,
    /// Reflect only past the critical angle (total internal reflection).
    TotalInternalReflection,
    /// Reflect also with Schlick's probability, from the cosine on the side the ray comes from
    /// (2016 took η·cos θ for a ray leaving the glass).
    Schlick,
    /// "Glass first"'s: every ray bent as if leaving the glass (ratio η, about the normal
    /// against it), so it turns back out; absorbed where that has no solution.
    WrongSide,
}

/// The methods one numbered image of an edition is drawn with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Methods {
    /// The pixel's rays.
    pub pixels: Pixels,
    /// The diffuse bounce.
    pub bounce: Bounce,
    /// Whether hits nearer than t = 0.001 are ignored; without it, shadow acne.
    pub margin: bool,
    /// Whether a hit at exactly the nearest t allowed counts, as v3.2.3's `sphere::hit` has it
    /// (`root < t_min` rejects): without a margin a bounced ray's root of exactly 0 then sticks
    /// to its surface, darker acne than the strict `t_min < t` of 2016, v3.2.2 and v4.
    pub inclusive: bool,
    /// Whether the spheres are solved in single precision, as a follower's program in `float`
    /// would solve them: seen only without a margin, as acne of its own rounding (lighter than
    /// the double listing's on v4's ground: fewer bounced rays hit it again).
    pub float: bool,
    /// The metal's fuzz.
    pub fuzz: Fuzz,
    /// Whether a fuzzed reflection below the surface is absorbed.
    pub absorbs: bool,
    /// The glass.
    pub glass: Glass,
    /// The edition's `max_depth`: rays a path may test, the camera's included (`None`: no
    /// limit, as v4's first diffuse listing).
    pub depth: Option<u32>,
}

impl Methods {
    /// The bounce limit of the book's tracer for this `depth`: v3 and v4 return black at depth
    /// 0 before testing the ray, so a path tests `depth` rays; 2016 tested one more.
    #[must_use]
    pub fn max_bounces(self) -> u32 {
        // Unlimited: chapter 7's cap, past which every path's light is exactly 0 at albedo ½.
        self.depth.map_or(1075, |d| d.saturating_sub(1))
    }
}

impl Scattering for Methods {
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter> {
        let rng = &mut sampler.rng;
        // The editions keep the normal against the ray (`set_face_normal`).
        let front = ray.direction.dot(rec.normal) < 0.0;
        let normal = if front { rec.normal } else { -rec.normal };
        let (attenuation, direction) = match *rec.material {
            Material::Lambertian { albedo, .. } => (albedo, self.diffuse(normal, rng)),
            Material::Metal { albedo, fuzz } => {
                let reflected = reflect(ray.direction.normalize(), normal);
                let scattered = match self.fuzz {
                    Fuzz::None => reflected,
                    Fuzz::InBall => reflected + fuzz * random_in_unit_sphere(rng),
                    Fuzz::UnitVector => reflected + fuzz * random_unit_vector(rng),
                    Fuzz::UnitVectorOfRay => {
                        reflect(ray.direction, normal) + fuzz * random_unit_vector(rng)
                    }
                };
                if self.absorbs && scattered.dot(normal) <= 0.0 {
                    return None;
                }
                (albedo, scattered)
            }
            Material::Dielectric {
                refractive_index, ..
            } => {
                let ratio = if front {
                    1.0 / refractive_index
                } else {
                    refractive_index
                };
                let index = refractive_index;
                (
                    Color::ONE,
                    self.through_glass(ray.direction, normal, (ratio, index), rng)?,
                )
            }
        };
        Some(Scatter {
            attenuation,
            ray: Ray::new(rec.p, direction),
        })
    }
}

impl Methods {
    /// The diffuse direction about the unit `normal`.
    fn diffuse(self, normal: Vec3, rng: &mut PixelRng) -> Vec3 {
        match self.bounce {
            Bounce::InBall => normal + random_in_unit_sphere(rng),
            Bounce::Hemisphere => random_on_hemisphere(normal, rng),
            Bounce::Lambertian => {
                let d = normal + random_unit_vector(rng);
                let near_zero = [d.x, d.y, d.z].iter().all(|c| c.abs() < 1e-8);
                if near_zero { normal } else { d }
            }
        }
    }

    /// The ray's way on through glass, `normal` against it, `ratio` = η₁/η₂; `None` where
    /// the glass absorbs it.
    fn through_glass(
        self,
        direction: Vec3,
        normal: Vec3,
        (ratio, index): (f64, f64),
        rng: &mut PixelRng,
    ) -> Option<Vec3> {
        let unit = direction.normalize();
        let cos = (-unit.dot(normal)).min(1.0);
        let refracted = refract(unit, normal, ratio);
        Some(match (self.glass, refracted) {
            (Glass::WrongSide, _) => {
                let across = index * (unit + cos * normal);
                let k = 1.0 - across.length_squared();
                if k <= 0.0 {
                    return None;
                }
                across + k.sqrt() * normal
            }
            (Glass::AlwaysRefract, None) => {
                // The listing's refraction with |1 − r⊥²| under the root.
                let across = ratio * (unit + cos * normal);
                across - (1.0 - across.length_squared()).abs().sqrt() * normal
            }
            (Glass::AlwaysRefract | Glass::TotalInternalReflection, Some(r)) => r,
            (Glass::Schlick, Some(r)) => {
                let r0 = ((1.0 - ratio) / (1.0 + ratio)).powi(2);
                let reflectance = r0 + (1.0 - r0) * (1.0 - cos).powi(5);
                if reflectance > uniform(rng) {
                    reflect(unit, normal)
                } else {
                    r
                }
            }
            (_, None) => reflect(unit, normal),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::pixel_rng;

    const ALL: Methods = Methods {
        pixels: Pixels::CentredV4,
        bounce: Bounce::Hemisphere,
        margin: true,
        inclusive: false,
        float: false,
        fuzz: Fuzz::UnitVector,
        absorbs: true,
        glass: Glass::Schlick,
        depth: Some(50),
    };

    #[test]
    fn the_hemisphere_stays_on_the_normals_side() {
        let n = Vec3::new(0.0, 0.6, 0.8);
        let mut rng = pixel_rng(3, 1);
        for _ in 0..10_000 {
            let d = ALL.diffuse(n, &mut rng);
            assert!(d.dot(n) >= 0.0 && (d.length() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn past_the_critical_angle_glass_reflects_unless_it_always_refracts() {
        // Leaving glass of 1.5 at 60° from the normal: sin 60° · 1.5 > 1.
        let normal = Vec3::new(0.0, 1.0, 0.0);
        let d = Vec3::new(3f64.sqrt() / 2.0, -0.5, 0.0);
        let mut rng = pixel_rng(1, 1);
        for glass in [Glass::TotalInternalReflection, Glass::Schlick] {
            let m = Methods { glass, ..ALL };
            let out = m.through_glass(d, normal, (1.5, 1.5), &mut rng).unwrap();
            assert!((out - reflect(d, normal)).length() < 1e-12, "{glass:?}");
        }
        let m = Methods {
            glass: Glass::AlwaysRefract,
            ..ALL
        };
        let out = m.through_glass(d, normal, (1.5, 1.5), &mut rng).unwrap();
        assert!(out.dot(normal) < 0.0);
    }

    #[test]
    fn glass_first_turns_every_ray_back_out_and_absorbs_past_one_over_its_index() {
        // Entering glass of 1.1 (ratio 1/1.1) from above at 30° and at 70° from the normal.
        let normal = Vec3::new(0.0, 1.0, 0.0);
        let at = |deg: f64| Vec3::new(deg.to_radians().sin(), -deg.to_radians().cos(), 0.0);
        let mut rng = pixel_rng(1, 1);
        let wrong = Methods {
            glass: Glass::WrongSide,
            ..ALL
        };
        let right = Methods {
            glass: Glass::TotalInternalReflection,
            ..ALL
        };
        let entering = (1.0 / 1.1, 1.1);
        for deg in [30.0, 70.0] {
            // The right glass takes the ray in; it never reflects on the way in.
            let into = right
                .through_glass(at(deg), normal, entering, &mut rng)
                .unwrap();
            assert!(into.dot(normal) < 0.0);
        }
        // The wrong one sends it back out, bent away from the mirror direction by the index.
        let out = wrong
            .through_glass(at(30.0), normal, entering, &mut rng)
            .unwrap();
        assert!(out.dot(normal) > 0.0);
        assert!((out.x - 1.1 * 0.5).abs() < 1e-12);
        // sin 70° · 1.1 > 1: no direction, absorbed (the black rims).
        assert_eq!(
            wrong.through_glass(at(70.0), normal, entering, &mut rng),
            None
        );
    }

    #[test]
    fn a_path_tests_as_many_rays_as_the_editions_depth() {
        assert_eq!(ALL.max_bounces(), 49);
        let unlimited = Methods { depth: None, ..ALL };
        assert_eq!(unlimited.max_bounces(), 1075);
    }
}
