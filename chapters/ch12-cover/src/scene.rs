//! The cover's scene: the book's random layout, reproduced sphere for sphere, or another one.

use common::book::drand48::Drand48;
use common::book::hittable::HittableList;
use common::book::material::Material;
use common::book::random::{pixel_rng, uniform};
use common::book::sphere::Sphere;
use common::book::vec3::{Color, Point3, Vec3};

/// The book's grid: small spheres in cells a, b = −11 … 10.
pub const BOOK_GRID: i32 = 22;

/// Which random layout of small spheres to build.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layout {
    /// The book program's own: `drand48` from state 0, drawn in its order.
    #[default]
    Book,
    /// Another layout, from the project's seeded generator.
    Seeded(u64),
}

/// The cover's world for `layout`, with the book's grid.
#[must_use]
pub fn world(layout: Layout) -> HittableList<Sphere<Material>> {
    world_on_grid(layout, BOOK_GRID)
}

/// The cover's world for `layout` with a `grid` × `grid` field of small spheres: the knob that
/// measures how the cost grows with the sphere count.
#[must_use]
pub fn world_on_grid(layout: Layout, grid: i32) -> HittableList<Sphere<Material>> {
    match layout {
        Layout::Book => {
            let mut drand48 = Drand48::new();
            random_scene(&mut || drand48.next_f64(), grid)
        }
        Layout::Seeded(seed) => {
            // A stream apart from every pixel's: the layout seed does not touch the noise.
            let mut rng = pixel_rng(seed, u64::MAX);
            random_scene(&mut || uniform(&mut rng), grid)
        }
    }
}

// ANCHOR: random_scene
/// The cover: a ground sphere, a `grid` × `grid` field of small random spheres, and three large
/// ones, drawing every random number from `xi` in the order the book's program draws them.
///
/// The book's program evaluates a constructor's arguments right to left and stores 32-bit
/// floats, so the z offset is drawn before the x offset, colour channels from blue to red, a
/// metal's fuzz before its albedo, and every value is rounded to `f32` as it is stored.
pub fn random_scene(xi: &mut impl FnMut() -> f64, grid: i32) -> HittableList<Sphere<Material>> {
    let float = |x: f64| f64::from(x as f32);
    let mut world = HittableList::new();
    world.add(Sphere::with_material(
        Point3::new(0.0, -1000.0, 0.0),
        1000.0,
        Material::lambertian(Color::splat(0.5)),
    ));
    let half = grid / 2;
    for a in -half..grid - half {
        for b in -half..grid - half {
            let choose_mat = xi();
            let z = float(f64::from(b) + 0.9 * xi());
            let x = float(f64::from(a) + 0.9 * xi());
            let center = Point3::new(x, float(0.2), z);
            // Keep the small spheres clear of the large metal one at (4, 1, 0).
            if float_length(center - Point3::new(4.0, float(0.2), 0.0)) <= 0.9 {
                continue;
            }
            let material = if choose_mat < 0.8 {
                let (bz, gy, rx) = (xi() * xi(), xi() * xi(), xi() * xi());
                Material::lambertian(Color::new(float(rx), float(gy), float(bz)))
            } else if choose_mat < 0.95 {
                let fuzz = float(0.5 * xi());
                let (bz, gy, rx) = (0.5 * (1.0 + xi()), 0.5 * (1.0 + xi()), 0.5 * (1.0 + xi()));
                Material::metal(Color::new(float(rx), float(gy), float(bz)), fuzz)
            } else {
                Material::dielectric(1.5)
            };
            world.add(Sphere::with_material(center, float(0.2), material));
        }
    }
    world.add(Sphere::with_material(
        Point3::new(0.0, 1.0, 0.0),
        1.0,
        Material::dielectric(1.5),
    ));
    world.add(Sphere::with_material(
        Point3::new(-4.0, 1.0, 0.0),
        1.0,
        Material::lambertian(Color::new(0.4, 0.2, 0.1)),
    ));
    world.add(Sphere::with_material(
        Point3::new(4.0, 1.0, 0.0),
        1.0,
        Material::metal(Color::new(0.7, 0.6, 0.5), 0.0),
    ));
    world
}
// ANCHOR_END: random_scene

/// A vector's length computed in 32-bit floats, as the book's program decides which cells to
/// leave empty (a cell at the 0.9 boundary must fall on the same side).
fn float_length(v: Vec3) -> f64 {
    let (x, y, z) = (v.x as f32, v.y as f32, v.z as f32);
    f64::from((x * x + y * y + z * z).sqrt())
}
