//! Chapter 11: defocus blur. Rays start from random points of a thin lens instead of a pinhole
//! and meet again on the plane of focus: what lies there is sharp, the rest blurs.

use common::bug::Exhibit;
use common::camera::Camera;
use common::hittable::HittableList;
use common::material::Material;
use common::render::{RenderSettings, Rendered, render};
use common::sphere::Sphere;
use common::trace::Tracer;
use common::vec3::{Point3, Vec3};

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

/// Renders `world` through the lens of `camera`, each path at most
/// [`MAX_DEPTH`](common::trace::MAX_DEPTH) bounces, with the book's tracer or one side of a
/// bug-museum `exhibit` (which may also choose where the camera ray starts).
#[must_use]
pub fn render_world(
    world: &HittableList<Sphere<Material>>,
    camera: &Camera,
    settings: &RenderSettings,
    exhibit: Option<Exhibit>,
) -> Rendered {
    let tracer = Tracer::showing(exhibit);
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        let ray = match exhibit {
            Some(e) => e.camera_ray(camera, u, v, &mut sampler.rng),
            None => camera.get_ray_through_lens(u, v, &mut sampler.rng),
        };
        tracer.ray_color(&ray, world, sampler)
    })
    // ANCHOR_END: sample
}

/// Renders chapter 9's spheres through the chapter's camera with the sampling in `settings`,
/// showing `exhibit` if there is one. Write it with `Gamma::Two` (or the exhibit's gamma).
#[must_use]
pub fn render_defocus(settings: &RenderSettings, exhibit: Option<Exhibit>) -> Rendered {
    let aspect = f64::from(settings.width) / f64::from(settings.height);
    render_world(
        &ch09_dielectric::world(),
        &camera(aspect),
        settings,
        exhibit,
    )
}
