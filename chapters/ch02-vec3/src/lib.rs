//! Chapter 2: the `Vec3` class. The same gradient as chapter 1, now computed as one `Color`.

use common::book::vec3::Color;
use common::plumbing::render::{RenderSettings, Rendered, render_corners};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

// ANCHOR: gradient
/// The gradient as a colour: red is `u = i/nx`, green is `v = j/ny`, blue is 0.2.
#[must_use]
pub fn gradient(u: f64, v: f64) -> Color {
    Color::new(u, v, 0.2)
}
// ANCHOR_END: gradient

/// Renders the gradient at the pixel corners; no rays are traced.
#[must_use]
pub fn render_gradient(settings: &RenderSettings) -> Rendered {
    render_corners(settings, 0, gradient)
}
