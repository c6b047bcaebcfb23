//! Chapter 10: a positionable camera. The field of view and the image's aspect ratio size the
//! image rectangle; lookfrom, lookat and view-up place and aim it.

use common::book::camera::Camera;
use common::book::hittable::HittableList;
use common::book::material::Material;
use common::book::sphere::Sphere;
use common::book::trace::Tracer;
use common::book::vec3::{Color, Point3, Vec3};
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

/// Which of the chapter's images to draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Scene {
    /// Two touching spheres, blue and red, as tall as a 90° field of view.
    Fov,
    /// Chapter 9's spheres seen from above and to the left, at a 90° field of view.
    LookAt,
    /// The same view zoomed in to 20°: the chapter's last image.
    #[default]
    Zoom,
}

// ANCHOR: fov_world
/// The field-of-view scene: two spheres of radius R = cos(π/4) whose edges meet at x = 0. At 90°
/// each silhouette just touches the top and bottom edges (on the plane z = −1 it reaches
/// y = R/√(1 − R²) = 1) and runs off its side of the view (to x = ±2√2, the edge being at ±2).
#[must_use]
pub fn fov_world() -> HittableList<Sphere<Material>> {
    // libm's cos, as the camera's tan: the same on every target.
    let r = libm::cos(std::f64::consts::FRAC_PI_4);
    let mut world = HittableList::new();
    world.add(Sphere::with_material(
        Point3::new(-r, 0.0, -1.0),
        r,
        Material::lambertian(Color::new(0.0, 0.0, 1.0)),
    ));
    world.add(Sphere::with_material(
        Point3::new(r, 0.0, -1.0),
        r,
        Material::lambertian(Color::new(1.0, 0.0, 0.0)),
    ));
    world
}
// ANCHOR_END: fov_world

/// The scene's spheres: the field-of-view pair, or chapter 9's.
#[must_use]
pub fn world(scene: Scene) -> HittableList<Sphere<Material>> {
    match scene {
        Scene::Fov => fov_world(),
        Scene::LookAt | Scene::Zoom => ch09_dielectric::world(),
    }
}

// ANCHOR: camera
/// The scene's camera for an image of width/height ratio `aspect`.
#[must_use]
pub fn camera(scene: Scene, aspect: f64) -> Camera {
    let lookfrom = Point3::new(-2.0, 2.0, 1.0);
    let lookat = Point3::new(0.0, 0.0, -1.0);
    let vup = Vec3::new(0.0, 1.0, 0.0);
    match scene {
        Scene::Fov => Camera::with_fov(90.0, aspect),
        Scene::LookAt => Camera::look_at(lookfrom, lookat, vup, 90.0, aspect),
        Scene::Zoom => Camera::look_at(lookfrom, lookat, vup, 20.0, aspect),
    }
}
// ANCHOR_END: camera

/// Renders `world` through the pinhole `camera`, each path at most
/// [`MAX_DEPTH`](common::book::trace::MAX_DEPTH) bounces: the book's tracer.
#[must_use]
pub fn render_view(
    world: &HittableList<Sphere<Material>>,
    camera: &Camera,
    settings: &RenderSettings,
) -> Rendered {
    // ANCHOR: sample
    render(settings, |u, v, sampler| {
        Tracer::BOOK.ray_color(&camera.get_ray(u, v), world, sampler)
    })
    // ANCHOR_END: sample
}

/// Renders one of the chapter's images with the sampling in `settings`. Write it with
/// `Gamma::Two`.
#[must_use]
pub fn render_camera(scene: Scene, settings: &RenderSettings) -> Rendered {
    render_view(&world(scene), &camera(scene, settings.aspect()), settings)
}
