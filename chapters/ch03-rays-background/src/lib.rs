//! Chapter 3: rays, a simple camera, and background. Every pixel sends one ray into a scene
//! that is all sky.

use common::background::background;
use common::camera::Camera;
use common::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

/// Renders the sky: one ray through each pixel corner, coloured by `background`.
#[must_use]
pub fn render_sky(settings: &RenderSettings) -> Rendered {
    let camera = Camera::AXIS_ALIGNED;
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        sampler.count_ray();
        background(&camera.get_ray(u, v))
    })
    // ANCHOR_END: sample
}
