//! Chapter 4: adding a sphere. A ray meets a sphere where a quadratic in `t` has real roots; the
//! chapter only asks whether it does, and paints those pixels red.

use ch03_rays_background::get_ray;
use common::book::background::background;
use common::book::ray::Ray;
use common::book::vec3::{Color, Point3};
use common::plumbing::render::{RenderSettings, Rendered, render_corners};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

// ANCHOR: hit_sphere
/// Whether `ray` meets the sphere at `center` of `radius` anywhere on its line.
///
/// |origin + t·d − center|² = r² is a·t² + b·t + c = 0 with the coefficients below; it has real
/// roots exactly when the discriminant b² − 4ac is positive. (Roots behind the camera count too:
/// the chapter does not yet look at `t`.)
#[must_use]
pub fn hit_sphere(center: Point3, radius: f64, ray: &Ray) -> bool {
    let oc = ray.origin - center;
    let a = ray.direction.dot(ray.direction);
    let b = 2.0 * oc.dot(ray.direction);
    let c = oc.dot(oc) - radius * radius;
    let discriminant = b * b - 4.0 * a * c;
    discriminant > 0.0
}
// ANCHOR_END: hit_sphere

// ANCHOR: color
/// Red where the ray meets the sphere at (0, 0, −1) of radius 0.5, sky elsewhere.
#[must_use]
pub fn color(ray: &Ray) -> Color {
    if hit_sphere(Point3::new(0.0, 0.0, -1.0), 0.5, ray) {
        return Color::new(1.0, 0.0, 0.0);
    }
    background(ray)
}
// ANCHOR_END: color

/// Renders the red sphere, one ray through each pixel corner.
#[must_use]
pub fn render_sphere(settings: &RenderSettings) -> Rendered {
    render_corners(settings, 1, |u, v| color(&get_ray(u, v)))
}
