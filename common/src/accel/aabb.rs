//! Chapter 12 (beyond the book): axis-aligned bounding boxes, which a bounding volume hierarchy
//! builds from and tests (eight at a time, in `bvh`) before it tests the spheres inside.

use crate::book::ray::Ray;
use crate::book::sphere::Sphere;
use crate::book::vec3::{Point3, Vec3};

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
            origin: o.to_array(),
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
            min: self.min.min(other.min),
            max: self.max.max(other.max),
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
        let scale = r + c.max_abs();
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
        (self.min.to_array(), self.max.to_array())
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
