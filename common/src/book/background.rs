//! Chapter 3: the sky, a vertical blend from white to blue seen by every ray that hits nothing.

use crate::book::ray::Ray;
use crate::book::vec3::Color;

// ANCHOR: background
/// The background colour for a ray: white at the bottom of the view, light blue at the top,
/// blended linearly in the height of the ray's unit direction.
#[inline]
#[must_use]
pub fn background(ray: &Ray) -> Color {
    let unit_direction = ray.direction.normalize();
    // Map y from [-1, 1] to t in [0, 1].
    let t = 0.5 * (unit_direction.y + 1.0);
    (1.0 - t) * Color::ONE + t * Color::new(0.5, 0.7, 1.0)
}
// ANCHOR_END: background
