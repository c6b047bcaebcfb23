//! Chapter 2: `Vec3`, the one small vector type used for points, directions and colours.

use std::ops::{Add, AddAssign, Div, DivAssign, Index, Mul, MulAssign, Neg, Sub, SubAssign};

// ANCHOR: vec3
/// A vector of three `f64`s, taken by value everywhere.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec3 {
    /// The first component (red, for a colour).
    pub x: f64,
    /// The second component (green, for a colour).
    pub y: f64,
    /// The third component (blue, for a colour).
    pub z: f64,
}

/// A point in space: a `Vec3` that means a position.
pub type Point3 = Vec3;
/// A linear RGB colour: a `Vec3` whose components are red, green and blue.
pub type Color = Vec3;
// ANCHOR_END: vec3

impl Vec3 {
    /// The zero vector.
    pub const ZERO: Vec3 = Vec3::new(0.0, 0.0, 0.0);
    /// The vector with every component 1 (white, as a colour).
    pub const ONE: Vec3 = Vec3::new(1.0, 1.0, 1.0);

    /// A vector from its three components.
    #[inline]
    #[must_use]
    pub const fn new(x: f64, y: f64, z: f64) -> Vec3 {
        Vec3 { x, y, z }
    }

    /// The vector with all three components equal to `v`.
    #[inline]
    #[must_use]
    pub const fn splat(v: f64) -> Vec3 {
        Vec3::new(v, v, v)
    }

    // ANCHOR: dot
    /// The dot product.
    #[inline]
    #[must_use]
    pub fn dot(self, other: Vec3) -> f64 {
        self.x * other.x + self.y * other.y + self.z * other.z
    }
    // ANCHOR_END: dot

    /// The cross product (right-handed).
    #[inline]
    #[must_use]
    pub fn cross(self, other: Vec3) -> Vec3 {
        Vec3::new(
            self.y * other.z - self.z * other.y,
            self.z * other.x - self.x * other.z,
            self.x * other.y - self.y * other.x,
        )
    }

    /// The squared length, cheaper than `length` where only comparisons are needed.
    #[inline]
    #[must_use]
    pub fn length_squared(self) -> f64 {
        self.dot(self)
    }

    /// The Euclidean length.
    #[inline]
    #[must_use]
    pub fn length(self) -> f64 {
        self.length_squared().sqrt()
    }

    // ANCHOR: normalize
    /// The unit vector in the same direction (the book's `unit_vector`).
    ///
    /// The zero vector has no direction: the result is then NaN in every component; use
    /// [`Vec3::try_normalize`] where the input may be zero.
    #[inline]
    #[must_use]
    pub fn normalize(self) -> Vec3 {
        self / self.length()
    }
    // ANCHOR_END: normalize

    /// The unit vector in the same direction, or `None` if the length is zero or not finite.
    #[inline]
    #[must_use]
    pub fn try_normalize(self) -> Option<Vec3> {
        let len = self.length();
        (len > 0.0 && len.is_finite()).then(|| self / len)
    }

    /// The component-wise product (how a colour attenuates a colour).
    #[inline]
    #[must_use]
    pub fn mul_elem(self, other: Vec3) -> Vec3 {
        Vec3::new(self.x * other.x, self.y * other.y, self.z * other.z)
    }

    /// The component-wise square root (gamma 2).
    #[inline]
    #[must_use]
    pub fn sqrt(self) -> Vec3 {
        Vec3::new(self.x.sqrt(), self.y.sqrt(), self.z.sqrt())
    }

    /// Whether every component is finite (neither NaN nor infinite).
    #[inline]
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite() && self.z.is_finite()
    }

    /// The smaller of each pair of components.
    #[inline]
    #[must_use]
    pub fn min(self, other: Vec3) -> Vec3 {
        Vec3::new(
            self.x.min(other.x),
            self.y.min(other.y),
            self.z.min(other.z),
        )
    }

    /// The larger of each pair of components.
    #[inline]
    #[must_use]
    pub fn max(self, other: Vec3) -> Vec3 {
        Vec3::new(
            self.x.max(other.x),
            self.y.max(other.y),
            self.z.max(other.z),
        )
    }

    /// The largest component in absolute value: the scale of the vector's rounding error.
    #[inline]
    #[must_use]
    pub fn max_abs(self) -> f64 {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The components as an array, to index by axis.
    #[inline]
    #[must_use]
    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

// ANCHOR: add
impl Add for Vec3 {
    type Output = Vec3;
    #[inline]
    fn add(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}
// ANCHOR_END: add

impl Sub for Vec3 {
    type Output = Vec3;
    #[inline]
    fn sub(self, o: Vec3) -> Vec3 {
        Vec3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Neg for Vec3 {
    type Output = Vec3;
    #[inline]
    fn neg(self) -> Vec3 {
        Vec3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<f64> for Vec3 {
    type Output = Vec3;
    #[inline]
    fn mul(self, t: f64) -> Vec3 {
        Vec3::new(self.x * t, self.y * t, self.z * t)
    }
}

impl Mul<Vec3> for f64 {
    type Output = Vec3;
    #[inline]
    fn mul(self, v: Vec3) -> Vec3 {
        v * self
    }
}

impl Div<f64> for Vec3 {
    type Output = Vec3;
    #[inline]
    fn div(self, t: f64) -> Vec3 {
        Vec3::new(self.x / t, self.y / t, self.z / t)
    }
}

impl AddAssign for Vec3 {
    #[inline]
    fn add_assign(&mut self, o: Vec3) {
        *self = *self + o;
    }
}

impl SubAssign for Vec3 {
    #[inline]
    fn sub_assign(&mut self, o: Vec3) {
        *self = *self - o;
    }
}

impl MulAssign<f64> for Vec3 {
    #[inline]
    fn mul_assign(&mut self, t: f64) {
        *self = *self * t;
    }
}

impl DivAssign<f64> for Vec3 {
    #[inline]
    fn div_assign(&mut self, t: f64) {
        *self = *self / t;
    }
}

impl Index<usize> for Vec3 {
    type Output = f64;
    /// Component 0, 1 or 2, as the book indexes `e[i]`; panics on any other index.
    #[inline]
    fn index(&self, i: usize) -> &f64 {
        match i {
            0 => &self.x,
            1 => &self.y,
            2 => &self.z,
            _ => panic!("Vec3 index {i} out of range 0..3"),
        }
    }
}

impl From<[f64; 3]> for Vec3 {
    /// Three plain numbers as a vector, as chapter 1 computes its colour before there is one.
    #[inline]
    fn from([x, y, z]: [f64; 3]) -> Vec3 {
        Vec3::new(x, y, z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn operators_follow_the_algebra() {
        let a = Vec3::new(1.0, 2.0, 3.0);
        let b = Vec3::new(-4.0, 0.5, 2.0);
        assert_eq!(a + b, Vec3::new(-3.0, 2.5, 5.0));
        assert_eq!(a - b, Vec3::new(5.0, 1.5, 1.0));
        assert_eq!(-a, Vec3::new(-1.0, -2.0, -3.0));
        assert_eq!(2.0 * a, a * 2.0);
        assert_eq!(a / 2.0, Vec3::new(0.5, 1.0, 1.5));
        assert_eq!(a.mul_elem(b), Vec3::new(-4.0, 1.0, 6.0));
        assert_eq!((a[0], a[1], a[2]), (1.0, 2.0, 3.0));
        let mut c = a;
        c += b;
        c -= b;
        c *= 3.0;
        c /= 3.0;
        assert_relative_eq!(c.x, a.x);
    }

    #[test]
    fn dot_cross_and_length() {
        let a = Vec3::new(1.0, 2.0, 3.0);
        let b = Vec3::new(-4.0, 0.5, 2.0);
        assert_relative_eq!(a.dot(b), 3.0);
        let c = a.cross(b);
        assert_relative_eq!(c.dot(a), 0.0, epsilon = 1e-12);
        assert_relative_eq!(c.dot(b), 0.0, epsilon = 1e-12);
        assert_eq!(
            Vec3::new(1.0, 0.0, 0.0).cross(Vec3::new(0.0, 1.0, 0.0)),
            Vec3::new(0.0, 0.0, 1.0)
        );
        assert_relative_eq!(Vec3::new(3.0, 4.0, 12.0).length(), 13.0);
        assert_relative_eq!(a.normalize().length(), 1.0, epsilon = 1e-15);
    }

    #[test]
    fn zero_has_no_direction() {
        assert_eq!(Vec3::ZERO.try_normalize(), None);
        assert!(!Vec3::ZERO.normalize().is_finite());
        assert_eq!(
            Vec3::new(0.0, 0.0, 2.0).try_normalize(),
            Some(Vec3::new(0.0, 0.0, 1.0))
        );
    }
}
