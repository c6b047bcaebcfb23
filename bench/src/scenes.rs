//! The scenes the charts sweep: chapter 7's diffuse spheres, chapter 9's glass, and the cover,
//! each with a choice of methods (the book's or the exact ones).

use ch12_cover::Accel;
use ch12_cover::scene::{Layout, world_on_grid};
use common::book::camera::Camera;
use common::book::diffuse::Diffuse;
use common::book::hittable::{Hittable, HittableList};
use common::book::material::{Material, Reflectance};
use common::book::sphere::Sphere;
use common::book::trace::{MAX_DEPTH, ray_color};
use common::book::vec3::{Color, Point3};
use common::plumbing::render::{RenderSettings, Rendered, render};

/// The methods a render uses where the book approximates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Methods {
    /// How diffuse bounces pick a direction.
    pub diffuse: Diffuse,
    /// How glass splits reflection from refraction.
    pub reflectance: Reflectance,
}

impl Methods {
    /// The book's: in-ball diffuse and its Schlick cosine.
    pub const BOOK: Methods = Methods {
        diffuse: Diffuse::InBall,
        reflectance: Reflectance::SchlickBook,
    };
    /// The exact ones the references use: Lambertian diffuse and the Fresnel equations.
    pub const EXACT: Methods = Methods {
        diffuse: Diffuse::Lambertian,
        reflectance: Reflectance::Exact,
    };

    /// `material` with these methods in place of its own.
    #[must_use]
    pub fn apply(self, material: Material) -> Material {
        match material {
            Material::Lambertian { albedo, .. } => Material::Lambertian {
                albedo,
                diffuse: self.diffuse,
            },
            Material::Dielectric {
                refractive_index, ..
            } => Material::Dielectric {
                refractive_index,
                reflectance: self.reflectance,
            },
            metal => metal,
        }
    }
}

/// A scene of the charts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    /// Chapter 7: chapter 5's two spheres, diffuse with albedo 0.5.
    Diffuse,
    /// Chapter 9: the blue diffuse sphere, the metal, and the hollow glass sphere.
    Dielectric,
    /// Chapter 12: the book's cover layout on a `grid` × `grid` field.
    Cover {
        /// The grid of small spheres (22 is the book's).
        grid: i32,
    },
}

impl Scene {
    /// A short name for files and legends.
    #[must_use]
    pub fn name(self) -> String {
        match self {
            Scene::Diffuse => "diffuse".into(),
            Scene::Dielectric => "dielectric".into(),
            Scene::Cover { grid } => format!("cover-grid{grid}"),
        }
    }

    /// The scene's spheres with `methods`.
    #[must_use]
    pub fn world(self, methods: Methods) -> HittableList<Sphere<Material>> {
        let sphere = |x, y, z, r, m| Sphere::with_material(Point3::new(x, y, z), r, m);
        let book = match self {
            Scene::Diffuse => {
                let grey = Material::lambertian(Color::splat(0.5));
                vec![
                    sphere(0.0, 0.0, -1.0, 0.5, grey),
                    sphere(0.0, -100.5, -1.0, 100.0, grey),
                ]
            }
            Scene::Dielectric => vec![
                sphere(
                    0.0,
                    0.0,
                    -1.0,
                    0.5,
                    Material::lambertian(Color::new(0.1, 0.2, 0.5)),
                ),
                sphere(
                    0.0,
                    -100.5,
                    -1.0,
                    100.0,
                    Material::lambertian(Color::new(0.8, 0.8, 0.0)),
                ),
                sphere(
                    1.0,
                    0.0,
                    -1.0,
                    0.5,
                    Material::metal(Color::new(0.8, 0.6, 0.2), 0.3),
                ),
                sphere(-1.0, 0.0, -1.0, 0.5, Material::dielectric(1.5)),
                sphere(-1.0, 0.0, -1.0, -0.45, Material::dielectric(1.5)),
            ],
            Scene::Cover { grid } => world_on_grid(Layout::Book, grid).objects,
        };
        book.into_iter()
            .map(|s| Sphere::with_material(s.center, s.radius, methods.apply(s.material)))
            .collect()
    }

    /// Renders the scene with `methods`, finding hits with `accel`.
    ///
    /// Chapters 7 and 9 use the fixed camera; the book sets no depth limit in chapter 7, and 50
    /// bounces of albedo 0.5 leave 2⁻⁵⁰ of the light, so chapter 8's limit changes nothing seen.
    #[must_use]
    pub fn render(self, methods: Methods, accel: Accel, settings: &RenderSettings) -> Rendered {
        let world = self.world(methods);
        match self {
            Scene::Cover { .. } => ch12_cover::render_with(world, accel, settings),
            _ => match accel {
                Accel::List => render_fixed(&world, settings),
                Accel::Bvh => render_fixed(&common::accel::bvh::Bvh::from(world), settings),
            },
        }
    }
}

/// Renders through chapter 3's fixed camera.
fn render_fixed<H>(world: &H, settings: &RenderSettings) -> Rendered
where
    H: Hittable<Material = Material> + Sync,
{
    let camera = Camera::AXIS_ALIGNED;
    render(settings, |u, v, sampler| {
        ray_color(&camera.get_ray(u, v), world, MAX_DEPTH, sampler)
    })
}
