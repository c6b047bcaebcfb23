//! Chapter 3: `Ray`, a half-line from an origin along a direction.

use crate::book::vec3::{Point3, Vec3};

// ANCHOR: ray
/// The ray `p(t) = origin + t·direction`; the direction need not be unit length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Point3,
    /// Which way it goes, and how far per unit of `t`.
    pub direction: Vec3,
}
// ANCHOR_END: ray

impl Ray {
    /// A ray from its origin and direction.
    #[inline]
    #[must_use]
    pub const fn new(origin: Point3, direction: Vec3) -> Ray {
        Ray { origin, direction }
    }

    /// The point at parameter `t` (the book's `point_at_parameter`).
    #[inline]
    #[must_use]
    pub fn at(&self, t: f64) -> Point3 {
        self.origin + t * self.direction
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn at_walks_along_the_direction() {
        let r = Ray::new(Vec3::new(1.0, 2.0, 3.0), Vec3::new(0.0, -2.0, 0.5));
        assert_eq!(r.at(0.0), r.origin);
        let p = r.at(2.5);
        assert_relative_eq!(p.x, 1.0);
        assert_relative_eq!(p.y, -3.0);
        assert_relative_eq!(p.z, 4.25);
        assert_eq!(r.at(-1.0), Vec3::new(1.0, 4.0, 2.5));
    }
}
