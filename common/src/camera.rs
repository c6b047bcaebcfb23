//! Chapter 6: the camera, which turns a point on the image plane into a ray (chapter 3 fixes the
//! view it starts from; chapter 6 gives it a name).

use crate::ray::Ray;
use crate::vec3::{Point3, Vec3};

/// A pinhole camera: rays start at `origin` and pass through the image rectangle spanned by
/// `horizontal` and `vertical` from its `lower_left_corner`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Where every ray starts.
    pub origin: Point3,
    /// The corner of the image rectangle at u = 0, v = 0.
    pub lower_left_corner: Point3,
    /// The rectangle's bottom edge, from u = 0 to u = 1.
    pub horizontal: Vec3,
    /// The rectangle's left edge, from v = 0 to v = 1.
    pub vertical: Vec3,
}

impl Camera {
    /// The book's fixed camera of chapters 3 to 9: at the origin, looking down −z at a 4 × 2
    /// rectangle one unit away.
    pub const AXIS_ALIGNED: Camera = Camera {
        origin: Vec3::ZERO,
        lower_left_corner: Vec3::new(-2.0, -1.0, -1.0),
        horizontal: Vec3::new(4.0, 0.0, 0.0),
        vertical: Vec3::new(0.0, 2.0, 0.0),
    };

    /// The ray through the image point (u, v), both in [0, 1] from the lower-left corner.
    ///
    /// The direction is left unnormalised, as the book leaves it.
    #[inline]
    #[must_use]
    pub fn get_ray(&self, u: f64, v: f64) -> Ray {
        Ray::new(
            self.origin,
            self.lower_left_corner + u * self.horizontal + v * self.vertical - self.origin,
        )
    }
}

impl Default for Camera {
    fn default() -> Self {
        Camera::AXIS_ALIGNED
    }
}
