//! Chapter 11: defocus blur. Rays start from random points of a thin lens instead of a pinhole
//! and meet again on the plane of focus: what lies there is sharp, the rest blurs.

use common::book::camera::{Camera, Lens};
use common::book::hittable::HittableList;
use common::book::material::Material;
use common::book::sphere::Sphere;
use common::book::trace::{Scattering, Tracer};
use common::book::vec3::{Point3, Vec3};
use common::museum::bug::{Exhibit, showing};
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

// ANCHOR: camera
/// The chapter's camera for an image of width/height ratio `aspect`: a wide lens (aperture 2)
/// focused on the centre sphere, seen from (3, 3, 2) at a 20° field of view.
#[must_use]
pub fn camera(aspect: f64) -> Camera {
    let lookfrom = Point3::new(3.0, 3.0, 2.0);
    let lookat = Point3::new(0.0, 0.0, -1.0);
    let focus_dist = (lookfrom - lookat).length();
    let aperture = 2.0;
    let vup = Vec3::new(0.0, 1.0, 0.0);
    Camera::with_lens(lookfrom, lookat, vup, 20.0, aspect, aperture, focus_dist)
}
// ANCHOR_END: camera

/// Renders `world` through `camera`, each ray leaving it as `lens` says (the book's
/// [`ThinLens`](common::book::camera::ThinLens), or a bug-museum exhibit's), and traced by
/// `tracer`.
#[must_use]
pub fn render_lens<S, L>(
    world: &HittableList<Sphere<Material>>,
    camera: &Camera,
    tracer: &Tracer<S>,
    lens: &L,
    settings: &RenderSettings,
) -> Rendered
where
    S: Scattering + Sync,
    L: Lens + Sync,
{
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        let ray = lens.ray(camera, u, v, sampler);
        tracer.ray_color(&ray, world, sampler)
    })
    // ANCHOR_END: sample
}

/// Renders chapter 9's spheres through the chapter's camera with the sampling in `settings`,
/// showing `exhibit` if there is one. Write it with `Gamma::Two` (or the exhibit's gamma).
#[must_use]
pub fn render_defocus(settings: &RenderSettings, exhibit: Option<Exhibit>) -> Rendered {
    let camera = camera(settings.aspect());
    render_lens(
        &ch09_dielectric::world(),
        &camera,
        &showing(exhibit),
        &exhibit,
        settings,
    )
}
