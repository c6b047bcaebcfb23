//! The editions (beyond the 2016 book): the sphere solved as the listings print it, for the
//! stages without a margin, whose shadow acne is the listings' own rounding.

use crate::book::hittable::{HitRecord, Hittable};
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;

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
}

impl<M> Hittable for Printed<M> {
    type Material = M;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, M>> {
        let (near, far) = self.sphere.roots_book(ray)?;
        let after = |t: f64| t_min < t || (self.inclusive && t == t_min);
        let t = [near, far].into_iter().find(|&t| after(t) && t < t_max)?;
        Some(self.sphere.record(ray, t))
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
}
