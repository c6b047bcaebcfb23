//! Chapter 5: surface normals and multiple objects. The sphere is shaded by its normal, and then
//! the scene becomes a list of hittable spheres: a small one resting on a huge one.

use ch03_rays_background::get_ray;
use common::book::background::background;
use common::book::hittable::{Hittable, HittableList};
use common::book::ray::Ray;
use common::book::sphere::Sphere;
use common::book::vec3::{Color, Point3, Vec3};
use common::plumbing::render::{RenderSettings, Rendered, render_corners};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);

// ANCHOR: hit_sphere
/// The nearest `t` at which `ray` meets the sphere, or `None` if it misses: the smaller root
/// (−b − √(b² − 4ac)) / 2a of the chapter 4 quadratic.
#[must_use]
pub fn hit_sphere(center: Point3, radius: f64, ray: &Ray) -> Option<f64> {
    let oc = ray.origin - center;
    let a = ray.direction.dot(ray.direction);
    let b = 2.0 * oc.dot(ray.direction);
    let c = oc.dot(oc) - radius * radius;
    let discriminant = b * b - 4.0 * a * c;
    (discriminant >= 0.0).then(|| (-b - discriminant.sqrt()) / (2.0 * a))
}
// ANCHOR_END: hit_sphere

// ANCHOR: normal_color
/// A unit normal shown as a colour: each component mapped from [−1, 1] to [0, 1].
#[must_use]
pub fn normal_color(normal: Vec3) -> Color {
    0.5 * (normal + Color::ONE)
}
// ANCHOR_END: normal_color

// ANCHOR: color_single
/// The chapter's first image: the sphere at (0, 0, −1) of radius 0.5 shaded by its normal.
#[must_use]
pub fn color_single(ray: &Ray) -> Color {
    let center = Point3::new(0.0, 0.0, -1.0);
    match hit_sphere(center, 0.5, ray) {
        Some(t) if t > 0.0 => normal_color((ray.at(t) - center).normalize()),
        _ => background(ray),
    }
}
// ANCHOR_END: color_single

// ANCHOR: world
/// The chapter's last scene: the small sphere, and a sphere of radius 100 below it as ground.
#[must_use]
pub fn world() -> HittableList<Sphere> {
    let mut world = HittableList::new();
    world.add(Sphere::new(Point3::new(0.0, 0.0, -1.0), 0.5));
    world.add(Sphere::new(Point3::new(0.0, -100.5, -1.0), 100.0));
    world
}
// ANCHOR_END: world

// ANCHOR: color
/// The normal colour of the nearest thing the ray hits in `world`, sky if nothing.
#[must_use]
pub fn color<H: Hittable>(ray: &Ray, world: &H) -> Color {
    // The book counts every hit in front of the camera here: t_min is 0.
    match world.hit(ray, 0.0, f64::INFINITY) {
        Some(rec) => normal_color(rec.normal),
        None => background(ray),
    }
}
// ANCHOR_END: color

/// Which of the chapter's two images to draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Scene {
    /// One sphere, shaded by its normal.
    Single,
    /// The list of two spheres that ends the chapter.
    #[default]
    World,
}

/// Renders one of the chapter's images, one ray through each pixel corner.
#[must_use]
pub fn render_normals(scene: Scene, settings: &RenderSettings) -> Rendered {
    let world = world();
    render_corners(settings, 1, |u, v| {
        let ray = get_ray(u, v);
        match scene {
            Scene::Single => color_single(&ray),
            Scene::World => color(&ray, &world),
        }
    })
}
