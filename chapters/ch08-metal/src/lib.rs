//! Chapter 8: materials. Each surface now decides what happens to a ray that hits it: a matte
//! one scatters it with its albedo, a metal mirrors it, blurred by its fuzz. Paths stop after 50
//! bounces.

use common::book::camera::Camera;
use common::book::hittable::HittableList;
use common::book::material::Material;
use common::book::sphere::Sphere;
use common::book::trace::{Scattering, Tracer};
use common::book::vec3::{Color, Point3};
use common::museum::bug::{Exhibit, showing};
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

/// The centre sphere's albedo as the chapter's listing prints it, a blue; the book's pictures
/// show it pink, as [`world`] has it.
pub const LISTED_ALBEDO: Color = Color::new(0.1, 0.2, 0.5);

// ANCHOR: world
/// The chapter's scene: a matte sphere between two metal ones, on a matte yellow ground.
#[must_use]
pub fn world() -> HittableList<Sphere<Material>> {
    let mut world = HittableList::new();
    // The book's listing gives this sphere `LISTED_ALBEDO`, but its pictures show it pink: the
    // pictures win, so the images match what the reader sees.
    world.add(Sphere::with_material(
        Point3::new(0.0, 0.0, -1.0),
        0.5,
        Material::lambertian(Color::new(0.8, 0.3, 0.3)),
    ));
    world.add(Sphere::with_material(
        Point3::new(0.0, -100.5, -1.0),
        100.0,
        Material::lambertian(Color::new(0.8, 0.8, 0.0)),
    ));
    world.add(Sphere::with_material(
        Point3::new(1.0, 0.0, -1.0),
        0.5,
        Material::metal(Color::new(0.8, 0.6, 0.2), 1.0),
    ));
    world.add(Sphere::with_material(
        Point3::new(-1.0, 0.0, -1.0),
        0.5,
        Material::metal(Color::new(0.8, 0.8, 0.8), 0.3),
    ));
    world
}
// ANCHOR_END: world

/// Renders `world` through the book's fixed camera with `tracer`: the book's
/// ([`Tracer::BOOK`], each path at most [`MAX_DEPTH`](common::book::trace::MAX_DEPTH) bounces)
/// or one showing a bug-museum exhibit.
#[must_use]
pub fn render_world<S: Scattering + Sync>(
    world: &HittableList<Sphere<Material>>,
    tracer: &Tracer<S>,
    settings: &RenderSettings,
) -> Rendered {
    let camera = Camera::AXIS_ALIGNED;
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        tracer.ray_color(&camera.get_ray(u, v), world, sampler)
    })
    // ANCHOR_END: sample
}

/// Renders the chapter's scene with the sampling in `settings`, showing `exhibit` if there is
/// one. Write it with `Gamma::Two` (or the exhibit's gamma).
#[must_use]
pub fn render_metal(settings: &RenderSettings, exhibit: Option<Exhibit>) -> Rendered {
    render_world(&world(), &showing(exhibit), settings)
}
