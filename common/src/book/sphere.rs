//! Chapter 5: the sphere, the one shape of the book.

use crate::book::hittable::{HitRecord, Hittable};
use crate::book::ray::Ray;
use crate::book::vec3::Point3;

/// A sphere of `radius` about `center`, made of `material`.
///
/// A negative radius keeps the surface but turns the normal inwards: chapter 9 uses it for the
/// inside wall of a hollow glass sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere<M = ()> {
    /// The centre.
    pub center: Point3,
    /// The radius; negative to flip the normal.
    pub radius: f64,
    /// What the surface is made of.
    pub material: M,
}

impl Sphere {
    /// A sphere with no material, for the scenes before chapter 8.
    #[must_use]
    pub const fn new(center: Point3, radius: f64) -> Sphere {
        Sphere::with_material(center, radius, ())
    }
}

impl<M> Sphere<M> {
    /// A sphere made of `material`.
    #[must_use]
    pub const fn with_material(center: Point3, radius: f64, material: M) -> Sphere<M> {
        Sphere {
            center,
            radius,
            material,
        }
    }
}

// ANCHOR: roots
impl<M> Sphere<M> {
    /// The two ray parameters where the ray crosses the sphere, nearest first, if it does.
    ///
    /// Solved in the forms that keep their precision. The discriminant comes from the distance of
    /// the centre to the ray, |f × d| / |d|, as a·r² − |f × d|², not from b² − ac, which cancels
    /// for a far sphere (distance ≫ radius); near the horizon of a huge near sphere both forms
    /// cancel alike. The roots are q/a and c/q with q = −(b + sign(b)√Δ), so neither subtracts
    /// near-equal terms, as the book's near root does for a huge sphere (there c ≪ b²).
    #[inline]
    #[must_use]
    pub fn roots(&self, ray: &Ray) -> Option<(f64, f64)> {
        let f = ray.origin - self.center;
        let a = ray.direction.length_squared();
        let half_b = f.dot(ray.direction);
        let c = f.length_squared() - self.radius * self.radius;
        // The cross product gives the distance without a division, so the square root waits
        // on nothing slower than products.
        let across = f.cross(ray.direction);
        let discriminant = a * (self.radius * self.radius) - across.length_squared();
        if discriminant < 0.0 {
            return None;
        }
        let q = -(half_b + half_b.signum() * discriminant.sqrt());
        let (t0, t1) = if q == 0.0 {
            // Only when the ray starts on the sphere and grazes it: both roots are 0.
            (0.0, 0.0)
        } else {
            (c / q, q / a)
        };
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }
}
// ANCHOR_END: roots

impl<M> Sphere<M> {
    /// The roots as the book computes them, kept to show where they fail: the discriminant
    /// b² − 4ac (which cancels catastrophically for a far sphere, misclassifying rays near its
    /// silhouette) and (−b ∓ √Δ)/2a (whose near root cancels when 4ac ≪ b², as for a ray that
    /// starts close to the surface or near a huge sphere).
    #[must_use]
    pub fn roots_book(&self, ray: &Ray) -> Option<(f64, f64)> {
        let oc = ray.origin - self.center;
        let a = ray.direction.dot(ray.direction);
        let b = 2.0 * oc.dot(ray.direction);
        let c = oc.dot(oc) - self.radius * self.radius;
        let discriminant = b * b - 4.0 * a * c;
        if discriminant < 0.0 {
            return None;
        }
        let root = discriminant.sqrt();
        Some(((-b - root) / (2.0 * a), (-b + root) / (2.0 * a)))
    }
}

// ANCHOR: sphere_hit
impl<M> Sphere<M> {
    /// The nearest root in `(t_min, t_max)`: the near one, or else the far one.
    #[inline]
    #[must_use]
    pub fn nearest_root(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<f64> {
        let (near, far) = self.roots(ray)?;
        [near, far].into_iter().find(|&t| t_min < t && t < t_max)
    }

    /// The record of the ray's hit at `t`: the point, and the normal pointing out.
    #[inline]
    #[must_use]
    pub fn record(&self, ray: &Ray, t: f64) -> HitRecord<'_, M> {
        let p = ray.at(t);
        HitRecord {
            t,
            p,
            normal: (p - self.center) / self.radius,
            material: &self.material,
        }
    }
}

impl<M> Hittable for Sphere<M> {
    type Material = M;

    #[inline]
    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, M>> {
        let t = self.nearest_root(ray, t_min, t_max)?;
        Some(self.record(ray, t))
    }

    fn hit_bounded(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<(HitRecord<'_, M>, f64)> {
        let mut rec = self.hit(ray, t_min, t_max)?;
        // Re-project the point onto the sphere: its error then no longer depends on the error
        // of t, only on rounding at the scale of the centre and the radius.
        let radial = rec.p - self.center;
        let length = radial.length();
        if length > 0.0 {
            rec.p = self.center + radial * (self.radius.abs() / length);
            rec.normal = (rec.p - self.center) / self.radius;
        }
        let scale = self.center.max_abs() + self.radius.abs();
        Some((rec, 64.0 * f64::EPSILON * scale))
    }
}
// ANCHOR_END: sphere_hit

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::vec3::Vec3;
    use approx::assert_relative_eq;

    fn unit_sphere_ahead() -> Sphere {
        Sphere::new(Vec3::new(0.0, 0.0, -3.0), 1.0)
    }

    #[test]
    fn both_roots_of_a_ray_through_the_centre() {
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        let (near, far) = unit_sphere_ahead().roots(&ray).unwrap();
        assert_relative_eq!(near, 2.0, epsilon = 1e-12);
        assert_relative_eq!(far, 4.0, epsilon = 1e-12);
        // An unnormalised direction scales t, not the hit point.
        let slow = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -0.5));
        let (near, far) = unit_sphere_ahead().roots(&slow).unwrap();
        assert_relative_eq!(near, 4.0, epsilon = 1e-12);
        assert_relative_eq!(far, 8.0, epsilon = 1e-12);
    }

    #[test]
    fn the_t_range_picks_the_root() {
        let s = unit_sphere_ahead();
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        assert_relative_eq!(s.hit(&ray, 0.0, f64::INFINITY).unwrap().t, 2.0);
        assert_relative_eq!(s.hit(&ray, 2.5, f64::INFINITY).unwrap().t, 4.0);
        assert!(s.hit(&ray, 0.0, 1.5).is_none());
        assert!(s.hit(&ray, 4.5, f64::INFINITY).is_none());
        // The interval is open at both ends.
        assert!(s.hit(&ray, 2.0, 2.0 + 1e-9).is_none());
    }

    #[test]
    fn a_ray_from_inside_hits_the_far_wall() {
        let s = unit_sphere_ahead();
        let ray = Ray::new(s.center, Vec3::new(1.0, 0.0, 0.0));
        let rec = s.hit(&ray, 0.0, f64::INFINITY).unwrap();
        assert_relative_eq!(rec.t, 1.0, epsilon = 1e-12);
        assert_relative_eq!(rec.normal.x, 1.0, epsilon = 1e-12);
    }

    #[test]
    fn tangent_and_missing_rays() {
        let s = unit_sphere_ahead();
        let tangent = Ray::new(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
        let (near, far) = s.roots(&tangent).unwrap();
        assert_relative_eq!(near, 3.0, epsilon = 1e-6);
        assert_relative_eq!(far, 3.0, epsilon = 1e-6);
        let miss = Ray::new(Vec3::new(1.0 + 1e-6, 0.0, 0.0), Vec3::new(0.0, 0.0, -1.0));
        assert!(s.roots(&miss).is_none());
        let away = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, 1.0));
        assert!(s.hit(&away, 0.0, f64::INFINITY).is_none());
    }

    #[test]
    fn normals_are_unit_and_point_out() {
        let s = unit_sphere_ahead();
        for (dx, dy) in [(0.0, 0.0), (0.2, 0.1), (-0.2, 0.15), (0.0, -0.31)] {
            let ray = Ray::new(Vec3::ZERO, Vec3::new(dx, dy, -1.0));
            let rec = s.hit(&ray, 0.0, f64::INFINITY).unwrap();
            assert_relative_eq!(rec.normal.length(), 1.0, epsilon = 1e-12);
            assert!(rec.normal.dot(ray.direction) < 0.0);
            assert_relative_eq!((rec.p - s.center).length(), 1.0, epsilon = 1e-12);
        }
        // A negative radius turns the same normal inwards.
        let inward = Sphere::new(s.center, -1.0);
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        let rec = inward.hit(&ray, 0.0, f64::INFINITY).unwrap();
        assert_relative_eq!(rec.normal.z, -1.0, epsilon = 1e-12);
    }
}
