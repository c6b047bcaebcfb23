//! Chapter 12 (beyond the book): axis-aligned bounding boxes, the cheap test a bounding volume
//! hierarchy makes before it tests the spheres inside.

use crate::ray::Ray;
use crate::sphere::Sphere;
use crate::vec3::{Point3, Vec3};

/// The box of points `min ≤ p ≤ max`, component by component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The corner with the smallest coordinates.
    pub min: Point3,
    /// The corner with the largest coordinates.
    pub max: Point3,
}

/// A ray prepared for many box tests: its origin and the reciprocal of its direction, as arrays
/// so a loop over the axes indexes them without a match.
#[derive(Clone, Copy, Debug)]
pub struct RayInverse {
    /// The ray's origin.
    pub origin: [f64; 3],
    /// 1 / direction, per component (±∞ where the direction is 0).
    pub inv_direction: [f64; 3],
    /// Whether each direction component is negative (then a box's max face is met first).
    pub negative: [bool; 3],
}

impl RayInverse {
    /// Prepares `ray`: three divisions once, instead of six per box.
    #[inline]
    #[must_use]
    pub fn new(ray: &Ray) -> RayInverse {
        let (o, d) = (ray.origin, ray.direction);
        let inv_direction = [1.0 / d.x, 1.0 / d.y, 1.0 / d.z];
        RayInverse {
            origin: [o.x, o.y, o.z],
            inv_direction,
            // 1/−0 is −∞: the sign of the reciprocal, not of the direction, orders the faces.
            negative: inv_direction.map(|i| i < 0.0),
        }
    }
}

impl Aabb {
    /// The empty box: the identity of [`Aabb::union`].
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::splat(f64::INFINITY),
        max: Vec3::splat(f64::NEG_INFINITY),
    };

    /// The smallest box holding both.
    #[inline]
    #[must_use]
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: Vec3::new(
                self.min.x.min(other.min.x),
                self.min.y.min(other.min.y),
                self.min.z.min(other.min.z),
            ),
            max: Vec3::new(
                self.max.x.max(other.max.x),
                self.max.y.max(other.max.y),
                self.max.z.max(other.max.z),
            ),
        }
    }

    /// The box around a sphere, padded outwards by a millionth of its size.
    ///
    /// The pad makes the box test conservative: a grazing hit whose root comes out a rounding
    /// error outside the exact sphere still lies inside its box, so the hierarchy never drops a
    /// hit the plain list would find.
    #[must_use]
    pub fn around<M>(sphere: &Sphere<M>) -> Aabb {
        let r = sphere.radius.abs();
        let c = sphere.center;
        let scale = r + c.x.abs().max(c.y.abs()).max(c.z.abs());
        let half = Vec3::splat(r + 1e-6 * scale);
        Aabb {
            min: c - half,
            max: c + half,
        }
    }

    /// The corner arrays by axis, for loops over x, y, z.
    #[inline]
    #[must_use]
    pub fn corners(&self) -> ([f64; 3], [f64; 3]) {
        (array(self.min), array(self.max))
    }

    /// The centre of the box.
    #[inline]
    #[must_use]
    pub fn centroid(&self) -> Point3 {
        0.5 * (self.min + self.max)
    }

    /// Half the surface area (the surface area heuristic only compares areas); 0 when empty.
    #[must_use]
    pub fn half_area(&self) -> f64 {
        let d = self.max - self.min;
        if d.x < 0.0 || d.y < 0.0 || d.z < 0.0 {
            return 0.0;
        }
        d.x * d.y + d.y * d.z + d.z * d.x
    }

    /// Where the ray enters the box within `(t_min, t_max)`, or `None` if it misses it there.
    ///
    /// The slab test. A zero direction component gives ±∞ bounds, or NaN when the origin lies
    /// on a face's plane; a NaN bound is ignored, so that bound then does not cull,
    /// which errs on the side of testing the spheres inside.
    #[inline]
    #[must_use]
    pub fn entry(&self, ray: &RayInverse, t_min: f64, t_max: f64) -> Option<f64> {
        let (lo, hi) = self.corners();
        let (mut t0, mut t1) = (t_min, t_max);
        for axis in 0..3 {
            let (o, inv) = (ray.origin[axis], ray.inv_direction[axis]);
            let (a, b) = ((lo[axis] - o) * inv, (hi[axis] - o) * inv);
            // Ordered by the direction's sign, not by min/max, so a NaN bound stays NaN; the
            // comparisons below are false for NaN, so it is dropped, and they compile to one
            // maxsd/minsd each (f64::max's NaN rules cost several instructions).
            let (near, far) = if ray.negative[axis] { (b, a) } else { (a, b) };
            t0 = if near > t0 { near } else { t0 };
            t1 = if far < t1 { far } else { t1 };
        }
        (t0 <= t1).then_some(t0)
    }
}

/// A vector's components as an array.
#[inline]
fn array(v: Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box() -> Aabb {
        Aabb {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
        }
    }

    #[test]
    fn entry_is_where_the_ray_crosses_the_first_slab() {
        let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
        let t = unit_box().entry(&RayInverse::new(&ray), 0.0, f64::INFINITY);
        assert_eq!(t, Some(2.0));
        // From inside, the entry is t_min itself.
        let inside = Ray::new(Vec3::ZERO, Vec3::new(0.3, -0.2, 1.0));
        let t = unit_box().entry(&RayInverse::new(&inside), 0.001, f64::INFINITY);
        assert_eq!(t, Some(0.001));
    }

    #[test]
    fn misses_and_the_t_range_cull() {
        let b = unit_box();
        let away = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(-1.0, 0.0, 0.0));
        assert!(
            b.entry(&RayInverse::new(&away), 0.0, f64::INFINITY)
                .is_none()
        );
        let beside = Ray::new(Vec3::new(-5.0, 1.5, 0.0), Vec3::new(1.0, 0.0, 0.0));
        assert!(
            b.entry(&RayInverse::new(&beside), 0.0, f64::INFINITY)
                .is_none()
        );
        let toward = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 0.0));
        assert!(b.entry(&RayInverse::new(&toward), 0.0, 3.9).is_none());
        assert!(b.entry(&RayInverse::new(&toward), 0.0, 4.1).is_some());
    }

    #[test]
    fn a_ray_in_a_face_plane_is_not_culled_by_that_axis() {
        // Direction 0 in x and the origin exactly on the x = 1 face: (1 − 1)·∞ is NaN.
        let ray = Ray::new(Vec3::new(1.0, 0.0, -5.0), Vec3::new(0.0, 0.0, 1.0));
        assert!(
            unit_box()
                .entry(&RayInverse::new(&ray), 0.0, f64::INFINITY)
                .is_some()
        );
    }

    #[test]
    fn a_sphere_box_holds_the_sphere_and_unions_grow() {
        let s = Sphere::new(Vec3::new(2.0, 0.0, 0.0), -0.5);
        let b = Aabb::around(&s);
        assert!(b.min.x < 1.5 && b.min.x > 1.5 - 1e-5 && b.max.y > 0.5);
        let u = b.union(unit_box());
        assert_eq!(u.min, Vec3::splat(-1.0));
        assert!(u.max.x > 2.5);
        assert_eq!(Aabb::EMPTY.union(b), b);
        assert_eq!(Aabb::EMPTY.half_area(), 0.0);
        assert_eq!(unit_box().half_area(), 12.0);
    }
}
