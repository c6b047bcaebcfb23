//! Chapter 1: output an image. Red grows to the right, green grows upwards, blue stays at 0.2,
//! and the result is written in the plain-text PPM format (see `common::book::image`).

use common::plumbing::render::{RenderSettings, Rendered, render_corners};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

// ANCHOR: gradient
/// The chapter's colour at column `i` and row `j` (from the bottom) of an `nx` × `ny` image,
/// as three plain numbers: the book has no vector type yet.
#[must_use]
pub fn gradient(i: f64, j: f64, nx: f64, ny: f64) -> [f64; 3] {
    let r = i / nx;
    let g = j / ny;
    let b = 0.2;
    [r, g, b]
}
// ANCHOR_END: gradient

/// Renders the gradient: `u` and `v` at the pixel corners are exactly `i/nx` and `j/ny`.
#[must_use]
pub fn render_gradient(settings: &RenderSettings) -> Rendered {
    // gradient(i, j, nx, ny) with i/nx = u and j/ny = v; no rays are traced.
    render_corners(settings, 0, |u, v| gradient(u, v, 1.0, 1.0))
}
