//! Chapter 3: rays, a simple camera, and background. Every pixel sends one ray into a scene
//! that is all sky.

use common::book::background::background;
use common::book::ray::Ray;
use common::book::vec3::{Point3, Vec3};
use common::plumbing::render::{RenderSettings, Rendered, render_corners};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

// ANCHOR: camera
/// The eye, at the origin.
pub const ORIGIN: Point3 = Vec3::ZERO;
/// The lower-left corner of the image rectangle, one unit down −z.
pub const LOWER_LEFT_CORNER: Point3 = Vec3::new(-2.0, -1.0, -1.0);
/// The rectangle's bottom edge: 4 wide, for the 2:1 image.
pub const HORIZONTAL: Vec3 = Vec3::new(4.0, 0.0, 0.0);
/// The rectangle's left edge: 2 high.
pub const VERTICAL: Vec3 = Vec3::new(0.0, 2.0, 0.0);

/// The ray from the eye through the point (u, v) of the image rectangle, both in [0, 1] from
/// its lower-left corner; the direction is left unnormalised, as the book leaves it.
#[must_use]
pub fn get_ray(u: f64, v: f64) -> Ray {
    Ray::new(ORIGIN, LOWER_LEFT_CORNER + u * HORIZONTAL + v * VERTICAL)
}
// ANCHOR_END: camera

/// Renders the sky: one ray through each pixel corner, coloured by `background`.
#[must_use]
pub fn render_sky(settings: &RenderSettings) -> Rendered {
    // ANCHOR: sample
    render_corners(settings, 1, |u, v| background(&get_ray(u, v)))
    // ANCHOR_END: sample
}
