//! Chapter 8: materials, which decide whether a ray that hits them is absorbed or scattered, and
//! how much of each colour survives the bounce (chapter 9 adds glass).

use crate::book::diffuse::Diffuse;
use crate::book::hittable::HitRecord;
use crate::book::random::{Rng, random_in_unit_sphere, uniform};
use crate::book::ray::Ray;
use crate::book::vec3::{Color, Vec3};

// ANCHOR: scatter_struct
/// A bounce that was not absorbed: the ray that leaves, and the colour it is multiplied by.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scatter {
    /// Per-channel attenuation (the albedo, for the book's materials).
    pub attenuation: Color,
    /// The scattered ray, starting at the hit point.
    pub ray: Ray,
}
// ANCHOR_END: scatter_struct

// ANCHOR: reflectance
/// How glass splits light between reflection and refraction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Reflectance {
    /// Schlick's approximation with the cosine the book prints: for a ray leaving glass, η·cos θᵢ
    /// (which can exceed 1 and is not the angle Schlick's formula wants).
    #[default]
    SchlickBook,
    /// Schlick's approximation with the cosine of the angle on the air side: cos θᵢ entering,
    /// cos θₜ = √(1 − η²(1 − cos²θᵢ)) leaving (what the author's own program computes).
    SchlickOutside,
    /// The exact Fresnel equations for unpolarised light.
    Exact,
}
// ANCHOR_END: reflectance

// ANCHOR: material
/// What a surface is made of: the book's three materials, as one closed set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Material {
    /// A diffuse surface that scatters every ray, attenuated by `albedo`.
    Lambertian {
        /// The fraction of each channel reflected.
        albedo: Color,
        /// How the scattered direction is chosen.
        diffuse: Diffuse,
    },
    /// A mirror, blurred by `fuzz` (0: perfect; at most 1).
    Metal {
        /// The fraction of each channel reflected.
        albedo: Color,
        /// The radius of the sphere the reflected direction is perturbed within.
        fuzz: f64,
    },
    /// Glass-like: reflects or refracts, absorbing nothing.
    Dielectric {
        /// The refractive index (η) relative to the air outside.
        refractive_index: f64,
        /// How the reflected fraction is computed.
        reflectance: Reflectance,
    },
}
// ANCHOR_END: material

impl Material {
    /// The book's Lambertian: `albedo`, with its in-ball diffuse direction.
    #[must_use]
    pub const fn lambertian(albedo: Color) -> Material {
        Material::Lambertian {
            albedo,
            diffuse: Diffuse::InBall,
        }
    }

    /// A metal of `albedo`; `fuzz` is clamped to at most 1, as the book does.
    #[must_use]
    pub fn metal(albedo: Color, fuzz: f64) -> Material {
        Material::Metal {
            albedo,
            fuzz: fuzz.min(1.0),
        }
    }

    /// The book's glass of `refractive_index`, with the book's Schlick cosine.
    #[must_use]
    pub const fn dielectric(refractive_index: f64) -> Material {
        Material::Dielectric {
            refractive_index,
            reflectance: Reflectance::SchlickBook,
        }
    }

    // ANCHOR: scatter
    /// The bounce of `ray` at `rec`, or `None` if the ray is absorbed.
    pub fn scatter<R: Rng + ?Sized>(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        rng: &mut R,
    ) -> Option<Scatter> {
        match *self {
            Material::Lambertian { albedo, diffuse } => Some(Scatter {
                attenuation: albedo,
                ray: Ray::new(rec.p, diffuse.direction(rec.normal, rng)),
            }),
            Material::Metal { albedo, fuzz } => {
                let reflected = reflect(ray.direction.normalize(), rec.normal);
                let scattered = reflected + fuzz * random_in_unit_sphere(rng);
                // Fuzz can tip the ray below the surface: the surface absorbs it.
                (scattered.dot(rec.normal) > 0.0).then_some(Scatter {
                    attenuation: albedo,
                    ray: Ray::new(rec.p, scattered),
                })
            }
            Material::Dielectric {
                refractive_index,
                reflectance,
            } => Some(dielectric_scatter(
                ray,
                rec,
                refractive_index,
                reflectance,
                rng,
            )),
        }
    }
    // ANCHOR_END: scatter
}

// ANCHOR: reflect
/// The mirror image of `v` about the plane of unit normal `n`: v − 2(v·n)n.
#[inline]
#[must_use]
pub fn reflect(v: Vec3, n: Vec3) -> Vec3 {
    v - 2.0 * v.dot(n) * n
}
// ANCHOR_END: reflect

// ANCHOR: refract
/// The direction `v` takes through a surface of unit normal `n` (on the side `v` comes from)
/// with η₁/η₂ = `ratio`, by Snell's law; `None` under total internal reflection.
#[must_use]
pub fn refract(v: Vec3, n: Vec3, ratio: f64) -> Option<Vec3> {
    let uv = v.normalize();
    let dt = uv.dot(n);
    let discriminant = 1.0 - ratio * ratio * (1.0 - dt * dt);
    (discriminant > 0.0).then(|| ratio * (uv - n * dt) - n * discriminant.sqrt())
}
// ANCHOR_END: refract

// ANCHOR: schlick
/// Schlick's approximation of the reflected fraction at incidence cosine `cosine` for glass of
/// index `refractive_index` in air.
#[must_use]
pub fn schlick(cosine: f64, refractive_index: f64) -> f64 {
    let r0 = ((1.0 - refractive_index) / (1.0 + refractive_index)).powi(2);
    r0 + (1.0 - r0) * (1.0 - cosine).powi(5)
}
// ANCHOR_END: schlick

/// The exact Fresnel reflectance for unpolarised light going from index `n1` to `n2` at
/// incidence cosine `cos_i`; 1 under total internal reflection.
#[must_use]
pub fn fresnel(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let sin_t2 = (n1 / n2).powi(2) * (1.0 - cos_i * cos_i);
    if sin_t2 >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin_t2).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);
    0.5 * (rs * rs + rp * rp)
}

/// The normal on the side `ray` comes from, and the ratio η₁/η₂ of the indices it crosses, at
/// a hit on glass of index `n` in air.
#[inline]
#[must_use]
pub fn dielectric_sides(ray: &Ray, rec: &HitRecord<'_, Material>, n: f64) -> (Vec3, f64) {
    // The normal points out of the glass: a ray along it is leaving.
    if ray.direction.dot(rec.normal) > 0.0 {
        (-rec.normal, n)
    } else {
        (rec.normal, 1.0 / n)
    }
}

// ANCHOR: dielectric
/// Glass: refract where Snell's law allows, reflect otherwise, and reflect anyway with the
/// probability the chosen reflectance gives.
fn dielectric_scatter<R: Rng + ?Sized>(
    ray: &Ray,
    rec: &HitRecord<'_, Material>,
    n: f64,
    reflectance: Reflectance,
    rng: &mut R,
) -> Scatter {
    let d = ray.direction;
    let d_dot_n = d.dot(rec.normal);
    let cos_in = d_dot_n.abs() / d.length();
    let (outward_normal, ratio) = dielectric_sides(ray, rec, n);
    let leaving = d_dot_n > 0.0;
    let refracted = refract(d, outward_normal, ratio);
    let reflect_probability = match refracted {
        None => 1.0, // total internal reflection
        Some(_) => match reflectance {
            Reflectance::SchlickBook if leaving => schlick(n * cos_in, n),
            Reflectance::SchlickOutside if leaving => {
                schlick((1.0 - n * n * (1.0 - cos_in * cos_in)).sqrt(), n)
            }
            Reflectance::SchlickBook | Reflectance::SchlickOutside => schlick(cos_in, n),
            Reflectance::Exact if leaving => fresnel(cos_in, n, 1.0),
            Reflectance::Exact => fresnel(cos_in, 1.0, n),
        },
    };
    let direction = match refracted {
        Some(refracted) if uniform(rng) >= reflect_probability => refracted,
        _ => reflect(d, rec.normal),
    };
    Scatter {
        attenuation: Color::ONE,
        ray: Ray::new(rec.p, direction),
    }
}
// ANCHOR_END: dielectric
