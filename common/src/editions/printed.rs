//! The editions (beyond the 2016 book): the sphere solved as the listings print it, for the
//! stages without a margin, whose shadow acne is the listings' own rounding, in double or, as
//! a follower's program in `float` rounds, in single precision.

use crate::book::hittable::{HitRecord, Hittable};
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;
use crate::book::vec3::Vec3;

/// A sphere whose hit is the listings' (−b ∓ √(b² − ac))/a, not the book core's stable roots.
///
/// For a ray leaving the surface the printed near root is often exactly 0, which the strict
/// `t > 0` of the acne stages rejects; the stable c/q is a tiny positive root instead, so
/// the core's spheres would show more acne than a follower's program and the published
/// pictures (v3's and v4's Images 7 and 8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Printed<M> {
    /// The sphere.
    pub sphere: Sphere<M>,
    /// Whether a root of exactly `t_min` counts (v3.2.3's listing), not only `t_min < t`.
    pub inclusive: bool,
    /// Whether the hit is solved in single precision, each operation as the listing orders it.
    pub float: bool,
}

impl<M> Hittable for Printed<M> {
    type Material = M;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, M>> {
        if self.float {
            return self.hit_in_float(ray, t_min as f32, t_max as f32);
        }
        let (near, far) = self.sphere.roots_book(ray)?;
        let after = |t: f64| t_min < t || (self.inclusive && t == t_min);
        let t = [near, far].into_iter().find(|&t| after(t) && t < t_max)?;
        Some(self.sphere.record(ray, t))
    }
}

/// A vector in single precision.
type F3 = [f32; 3];

fn single(v: Vec3) -> F3 {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn widened(v: F3) -> Vec3 {
    Vec3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
}

fn dot(u: F3, v: F3) -> f32 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

impl<M> Printed<M> {
    /// The listing's hit with every operation in `f32` (the ray's start and direction rounded to
    /// it first, as a float program holds them): its half-b roots, the point `o + t·d` and the
    /// normal `(p − c)/r`, so the next bounce starts where a float program's would.
    fn hit_in_float(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<HitRecord<'_, M>> {
        let (o, d, c) = (
            single(ray.origin),
            single(ray.direction),
            single(self.sphere.center),
        );
        let r = self.sphere.radius as f32;
        let oc = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let (a, half_b) = (dot(d, d), dot(oc, d));
        let discriminant = half_b * half_b - a * (dot(oc, oc) - r * r);
        if discriminant < 0.0 {
            return None;
        }
        let root = discriminant.sqrt();
        let after = |t: f32| t_min < t || (self.inclusive && t == t_min);
        let t = [(-half_b - root) / a, (-half_b + root) / a]
            .into_iter()
            .find(|&t| after(t) && t < t_max)?;
        let p = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
        let normal = [(p[0] - c[0]) / r, (p[1] - c[1]) / r, (p[2] - c[2]) / r];
        Some(HitRecord {
            t: f64::from(t),
            p: widened(p),
            normal: widened(normal),
            material: &self.sphere.material,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::vec3::{Point3, Vec3};

    /// Rays leaving the points where camera rays hit the sphere, outwards: as printed, their
    /// near root rounds to 0 and `t > 0` rejects it more often than the stable roots' does;
    /// an inclusive test (v3.2.3's) accepts those zeros.
    #[test]
    fn a_ray_leaving_the_surface_hits_it_again_less_often_as_printed() {
        let sphere = Sphere::new(Point3::new(0.0, 0.0, -1.0), 0.5);
        let (mut printed, mut stable, mut sticks) = (0_u32, 0_u32, 0_u32);
        // A grid of camera rays over the sphere's disc, each bounced a little off its normal.
        for k in 0..4000 {
            let (x, y) = (
                f64::from(k % 63) / 70.0 - 0.45,
                f64::from(k / 63) / 70.0 - 0.45,
            );
            let camera = Ray::new(Point3::ZERO, Vec3::new(x, y, -1.0));
            let Some(t) = sphere.nearest_root(&camera, 0.0, f64::INFINITY) else {
                continue;
            };
            let p = camera.at(t);
            let out = Ray::new(p, (p - sphere.center) + Vec3::new(0.1, -0.2, 0.05));
            let printed_sphere = Printed {
                sphere,
                inclusive: false,
                float: false,
            };
            printed += u32::from(printed_sphere.hit(&out, 0.0, f64::INFINITY).is_some());
            let inclusive = Printed {
                inclusive: true,
                ..printed_sphere
            };
            sticks += u32::from(
                inclusive
                    .hit(&out, 0.0, f64::INFINITY)
                    .is_some_and(|r| r.t == 0.0),
            );
            stable += u32::from(sphere.hit(&out, 0.0, f64::INFINITY).is_some());
        }
        println!("re-hits: printed {printed}, stable {stable}; at t = 0 if inclusive {sticks}");
        assert!(
            4 * printed < 3 * stable,
            "printed {printed}, stable {stable}"
        );
        // The zeros the strict test rejects are the roots v3.2.3's inclusive listing keeps.
        assert!(2 * sticks > printed, "{sticks} stick");
    }

    /// Camera rays bounced off the ground (radius 100) as a float program solves them: fewer hit
    /// it again than in double (1.5 % here), so a float program's acne is its own. Over many
    /// bounces it adds up: at 2000 spp the bottom rows of v4's Image 7 at 160x90 are lighter by
    /// 0.5 to 0.7 of a level, in `tests/reference/editions.cc -DREAL_FLOAT` as in this model.
    #[test]
    fn in_single_precision_a_ray_leaving_the_ground_hits_it_again_less_often() {
        let ground = Sphere::new(Point3::new(0.0, -100.5, -1.0), 100.0);
        let solved = |float| Printed {
            sphere: ground,
            inclusive: false,
            float,
        };
        let mut again = [0_u32; 2];
        for k in 0..250_000 {
            let (x, y) = (
                f64::from(k % 500) / 250.0 - 1.0,
                -f64::from(k / 500) / 1000.0,
            );
            let camera = Ray::new(Point3::ZERO, Vec3::new(x, y, -1.0));
            // A bounce direction from the ray's own numbers, as a diffuse bounce scatters.
            let (u, v) = ((x * 7919.0).sin(), (y * 104_729.0).cos());
            for float in [false, true] {
                let solver = solved(float);
                let Some(rec) = solver.hit(&camera, 0.0, f64::INFINITY) else {
                    continue;
                };
                let out = Ray::new(rec.p, rec.normal + 0.9 * Vec3::new(u, v, u * v));
                again[usize::from(float)] +=
                    u32::from(solver.hit(&out, 0.0, f64::INFINITY).is_some());
            }
        }
        let [double, single] = again;
        println!("re-hits off the ground: double {double}, single {single}");
        assert!(single < double, "double {double}, single {single}");
    }
}
