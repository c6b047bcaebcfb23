//! Chapter 9: dielectrics. Glass bends a ray by Snell's law as it passes through, reflects it
//! where it cannot pass (total internal reflection) and, by Schlick's approximation, sometimes
//! where it could; a sphere of negative radius inside a glass one makes it a hollow bubble.

use common::book::hittable::HittableList;
use common::book::material::Material;
use common::book::sphere::Sphere;
use common::book::vec3::{Color, Point3};
use common::museum::bug::{Exhibit, showing};
use common::plumbing::render::{RenderSettings, Rendered};

/// The book's image size.
pub const SIZE: (u32, u32) = (200, 100);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 100;

// ANCHOR: world
/// The chapter's scene, also seen by chapters 10 and 11: a blue matte sphere between a gold
/// metal one and a hollow glass one, on the yellow ground.
#[must_use]
pub fn world() -> HittableList<Sphere<Material>> {
    let mut world = HittableList::new();
    world.add(Sphere::with_material(
        Point3::new(0.0, 0.0, -1.0),
        0.5,
        Material::lambertian(Color::new(0.1, 0.2, 0.5)),
    ));
    world.add(Sphere::with_material(
        Point3::new(0.0, -100.5, -1.0),
        100.0,
        Material::lambertian(Color::new(0.8, 0.8, 0.0)),
    ));
    // The book's listing leaves the gold sphere sharp (fuzz 0), but its pictures show it fuzzy:
    // the pictures win, with fuzz 0.3.
    world.add(Sphere::with_material(
        Point3::new(1.0, 0.0, -1.0),
        0.5,
        Material::metal(Color::new(0.8, 0.6, 0.2), 0.3),
    ));
    world.add(Sphere::with_material(
        Point3::new(-1.0, 0.0, -1.0),
        0.5,
        Material::dielectric(1.5),
    ));
    // A negative radius turns the normal inwards: this inner wall makes the glass sphere a
    // shell of thickness 0.05 with air inside.
    world.add(Sphere::with_material(
        Point3::new(-1.0, 0.0, -1.0),
        -0.45,
        Material::dielectric(1.5),
    ));
    world
}
// ANCHOR_END: world

/// Chapter 8's renderer serves unchanged: glass is one more material, not a new tracer.
pub use ch08_metal::render_world;

/// Renders the chapter's scene with the sampling in `settings`, showing `exhibit` if there is
/// one. Write it with `Gamma::Two` (or the exhibit's gamma).
#[must_use]
pub fn render_dielectric(settings: &RenderSettings, exhibit: Option<Exhibit>) -> Rendered {
    render_world(&world(), &showing(exhibit), settings)
}
