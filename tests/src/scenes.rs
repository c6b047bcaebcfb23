//! The book's scenes of chapters 7 to 11, built from `book-scenes.md` for the accuracy tests and
//! the bug museum (the chapter crates own their scenes; these copies let the tests measure
//! mistakes before and independently of them), and the render used to compare two versions.

use common::bug::Exhibit;
use common::camera::Camera;
use common::hittable::HittableList;
use common::image::{Gamma, Image};
use common::render::{RenderSettings, Rendered, render};
use common::trace::Tracer;
use common::{Color, Material, Sphere, Vec3};

/// A scene: its spheres and its camera.
pub struct Scene {
    /// The spheres.
    pub world: HittableList<Sphere<Material>>,
    /// The camera (a lens only in chapter 11).
    pub camera: Camera,
}

fn ground(albedo: Color) -> Sphere<Material> {
    Sphere::with_material(
        Vec3::new(0.0, -100.5, -1.0),
        100.0,
        Material::lambertian(albedo),
    )
}

/// Chapter 7: chapter 5's two spheres, both diffuse of albedo 0.5.
#[must_use]
pub fn ch07() -> Scene {
    let grey = Material::lambertian(Color::splat(0.5));
    Scene {
        world: [
            Sphere::with_material(Vec3::new(0.0, 0.0, -1.0), 0.5, grey),
            ground(Color::splat(0.5)),
        ]
        .into_iter()
        .collect(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 8: a pink diffuse sphere between two metals on a yellow ground.
#[must_use]
pub fn ch08() -> Scene {
    Scene {
        world: [
            Sphere::with_material(
                Vec3::new(0.0, 0.0, -1.0),
                0.5,
                Material::lambertian(Color::new(0.8, 0.3, 0.3)),
            ),
            ground(Color::new(0.8, 0.8, 0.0)),
            Sphere::with_material(
                Vec3::new(1.0, 0.0, -1.0),
                0.5,
                Material::metal(Color::new(0.8, 0.6, 0.2), 1.0),
            ),
            Sphere::with_material(
                Vec3::new(-1.0, 0.0, -1.0),
                0.5,
                Material::metal(Color::new(0.8, 0.8, 0.8), 0.3),
            ),
        ]
        .into_iter()
        .collect(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 9's spheres: blue diffuse, fuzzed gold metal, and a hollow glass sphere.
fn ch09_world() -> HittableList<Sphere<Material>> {
    [
        Sphere::with_material(
            Vec3::new(0.0, 0.0, -1.0),
            0.5,
            Material::lambertian(Color::new(0.1, 0.2, 0.5)),
        ),
        ground(Color::new(0.8, 0.8, 0.0)),
        Sphere::with_material(
            Vec3::new(1.0, 0.0, -1.0),
            0.5,
            Material::metal(Color::new(0.8, 0.6, 0.2), 0.3),
        ),
        Sphere::with_material(Vec3::new(-1.0, 0.0, -1.0), 0.5, Material::dielectric(1.5)),
        Sphere::with_material(Vec3::new(-1.0, 0.0, -1.0), -0.45, Material::dielectric(1.5)),
    ]
    .into_iter()
    .collect()
}

/// Chapter 9: glass, seen by the fixed camera.
#[must_use]
pub fn ch09() -> Scene {
    Scene {
        world: ch09_world(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 10's last image: chapter 9's spheres from (−2, 2, 1) at 20°.
#[must_use]
pub fn ch10() -> Scene {
    let up = Vec3::new(0.0, 1.0, 0.0);
    Scene {
        world: ch09_world(),
        camera: Camera::look_at(
            Vec3::new(-2.0, 2.0, 1.0),
            Vec3::new(0.0, 0.0, -1.0),
            up,
            20.0,
            2.0,
        ),
    }
}

/// Chapter 11: chapter 9's spheres through a lens of aperture 2 focused on the middle sphere.
#[must_use]
pub fn ch11() -> Scene {
    let (from, at) = (Vec3::new(3.0, 3.0, 2.0), Vec3::new(0.0, 0.0, -1.0));
    let up = Vec3::new(0.0, 1.0, 0.0);
    Scene {
        world: ch09_world(),
        camera: Camera::with_lens(from, at, up, 20.0, 2.0, 2.0, (from - at).length()),
    }
}

/// Renders `scene` with `tracer`, the camera ray taken through `exhibit` when there is one.
#[must_use]
pub fn render_scene(
    scene: &Scene,
    tracer: &Tracer,
    exhibit: Option<Exhibit>,
    settings: &RenderSettings,
) -> Rendered {
    render(settings, |u, v, sampler| {
        let ray = match exhibit {
            Some(e) => e.camera_ray(&scene.camera, u, v, &mut sampler.rng),
            None => scene.camera.get_ray_through_lens(u, v, &mut sampler.rng),
        };
        tracer.ray_color(&ray, &scene.world, sampler)
    })
}

/// Root-mean-square difference of two images over every channel, after `gamma` (values on the
/// displayed 0–1 scale, clamped as the 8-bit file clamps them).
#[must_use]
pub fn rmse(a: &Image, ga: Gamma, b: &Image, gb: Gamma) -> f64 {
    let sum: f64 = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .flat_map(|(p, q)| (0..3).map(move |c| (p[c], q[c])))
        .map(|(x, y)| {
            let d = ga.encode(x).clamp(0.0, 1.0) - gb.encode(y).clamp(0.0, 1.0);
            d * d
        })
        .sum();
    (sum / (3 * a.pixels().len()) as f64).sqrt()
}

/// Mean of each channel over the image, linear.
#[must_use]
pub fn mean_color(image: &Image) -> Color {
    let sum = image.pixels().iter().fold(Color::ZERO, |s, &p| s + p);
    sum / image.pixels().len() as f64
}

/// The image averaged over `block` × `block` squares (linear colour): a mistake that shifts
/// colour systematically survives the averaging, sampling noise mostly does not.
#[must_use]
pub fn downsample(image: &Image, block: u32) -> Image {
    let (w, h) = (image.width() / block, image.height() / block);
    let mut pixels = Vec::with_capacity((w * h) as usize);
    for j in (0..h).rev() {
        for i in 0..w {
            let mut sum = Color::ZERO;
            for dj in 0..block {
                for di in 0..block {
                    sum += image.get(i * block + di, j * block + dj);
                }
            }
            pixels.push(sum / f64::from(block * block));
        }
    }
    Image::from_pixels(w, h, pixels)
}
