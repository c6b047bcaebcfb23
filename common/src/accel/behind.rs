//! Chapter 12 (beyond the book): a cheap test that a sphere has no root past a ray's `t_min`,
//! so the tree can skip the square root and the divisions of the full test for it.
//!
//! Most spheres the cover's rays test and miss are the one the ray has just left (the ground, or
//! the small sphere it bounced off): it starts on the surface and heads away. Two dot products
//! show that, where the full test (`Sphere::roots`) needs a square root and two divisions.

use crate::book::ray::Ray;
use crate::book::sphere::Sphere;

/// True only if `sphere.nearest_root(ray, t_min, t_max)` is `None` for every `t_max`: the ray
/// heads away from the centre (b > 0) and the near root c/q lies below `t_min`.
///
/// Exact, not a guess. It reads the full test's own b and c, computed by the same expressions,
/// so it speaks of the roots that test rounds to. There q = −(b + √Δ) is negative, so the far
/// root q/a is too; the near root c/q is negative when c ≥ 0 (the origin outside), and when
/// c < 0 (inside, say by the rounding of a hit point) its size is |c|/|q| ≤ |c|/b, with |c| at
/// most a quarter of t_min·b. Near the surface |q| is about 2b, so a factor of 2 would be the
/// edge itself; a quarter keeps the root below t_min/2 after every rounding, a product rounded
/// in the subnormal range included. A NaN anywhere makes it false, and so does a negative
/// `t_min`, leaving those rays to the full test.
#[inline(always)]
#[must_use]
pub fn behind<M>(sphere: &Sphere<M>, ray: &Ray, t_min: f64) -> bool {
    let f = ray.origin - sphere.center;
    // The same expressions as the full test's, so the compiler can compute them once for both.
    let half_b = f.dot(ray.direction);
    let c = f.length_squared() - sphere.radius * sphere.radius;
    // b > 0, so that the full test's q = −(b + √Δ) is surely negative.
    half_b > 0.0 && t_min >= 0.0 && -c <= 0.25 * t_min * half_b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::{pixel_rng, random_unit_vector, uniform};
    use crate::book::vec3::Vec3;

    /// Rays from points on, inside and outside spheres of many sizes, in every direction, and
    /// rays that leave a sphere from just inside, a few t_min from its surface (where the near
    /// root sits on either side of t_min): whenever the test says behind, the full test finds
    /// no root past t_min.
    #[test]
    fn behind_only_when_the_full_test_finds_nothing() {
        let mut rng = pixel_rng(41, 0);
        let (mut culled, mut hits_kept, mut near_kept) = (0, 0, 0);
        for n in 0..200_000 {
            let radius = 10f64.powf(-3.0 + 7.0 * uniform(&mut rng));
            let center = 100.0 * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng));
            let sphere = Sphere::with_material(center, radius, ());
            let t_min = [0.0, 1e-3, 1e-6][n % 3];
            let length = 10f64.powf(-2.0 + 4.0 * uniform(&mut rng));
            let mut direction = length * random_unit_vector(&mut rng);
            let outward = random_unit_vector(&mut rng);
            let origin = match n % 5 {
                // On the surface (as a bounce starts), or a little in or out of it.
                0 | 1 => center + radius * outward,
                2 => center + radius * (1.0 - 1e-9 * uniform(&mut rng)) * outward,
                3 => center + radius * (1.0 + 1e-3 * uniform(&mut rng)) * outward,
                // Inside, heading out, the surface a quarter to four t_min ahead.
                _ => {
                    if direction.dot(outward) < 0.0 {
                        direction = -direction;
                    }
                    let ahead = t_min * 4f64.powf(2.0 * uniform(&mut rng) - 1.0);
                    center + radius * outward - ahead * direction
                }
            };
            let ray = Ray::new(origin, direction);
            let found = sphere.nearest_root(&ray, t_min, f64::INFINITY);
            if behind(&sphere, &ray, t_min) {
                culled += 1;
                assert!(
                    found.is_none(),
                    "{sphere:?} {ray:?} t_min {t_min}: {found:?}"
                );
            } else {
                hits_kept += usize::from(found.is_some());
                near_kept += usize::from(n % 5 == 4 && found.is_some_and(|t| t < 2.0 * t_min));
            }
        }
        // It must cull most rays that leave a surface, and keep the hits, those just past t_min
        // among them.
        assert!(
            culled > 60_000 && hits_kept > 50_000 && near_kept > 1_000,
            "{culled} culled, {hits_kept} hits, {near_kept} near t_min"
        );
    }

    #[test]
    fn a_ray_from_the_centre_or_with_a_negative_t_min_is_not_culled() {
        let sphere = Sphere::with_material(Vec3::ZERO, 1.0, ());
        // From the centre (b = 0) the ray crosses the surface at t = 1.
        let ray = Ray::new(Vec3::ZERO, Vec3::new(-1.0, 0.0, 0.0));
        assert!(!behind(&sphere, &ray, 0.001));
        assert!(sphere.nearest_root(&ray, 0.001, f64::INFINITY).is_some());
        // From outside, heading away: nothing past t = 0, but a negative t_min reaches back to
        // the root at t = −1.
        let ray = Ray::new(Vec3::new(2.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
        assert!(behind(&sphere, &ray, 0.0));
        assert!(!behind(&sphere, &ray, -2.0));
        assert_eq!(sphere.nearest_root(&ray, -2.0, f64::INFINITY), Some(-1.0));
        // A NaN origin is left to the full test.
        let ray = Ray::new(Vec3::new(f64::NAN, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
        assert!(!behind(&sphere, &ray, 0.001));
    }
}
