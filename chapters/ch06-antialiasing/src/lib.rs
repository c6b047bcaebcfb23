//! Chapter 6: antialiasing. Chapter 5's scene, but each pixel averages many rays through random
//! points inside it, so edges blend instead of stepping. The camera gets a name here.

use ch05_normals::{color, world};
use common::book::camera::Camera;
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

/// Renders chapter 5's world with the sampling in `settings` (the book: 100 jittered samples).
#[must_use]
pub fn render_antialiased(settings: &RenderSettings) -> Rendered {
    let camera = Camera::AXIS_ALIGNED;
    let world = world();
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        sampler.count_ray();
        color(&camera.get_ray(u, v), &world)
    })
    // ANCHOR_END: sample
}
