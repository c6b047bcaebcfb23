//! The scenes of chapters 7 to 11, taken from the chapter crates themselves (their `world()` and
//! camera) for the accuracy tests, the render used to compare two versions of one, and the
//! measures of how far two images differ.

use common::book::camera::Camera;
use common::book::hittable::HittableList;
use common::book::image::{Gamma, Image};
use common::book::trace::Tracer;
use common::plumbing::render::{RenderSettings, Rendered, render};
use common::{Color, Material, Sphere};

/// A scene: its spheres and its camera.
pub struct Scene {
    /// The spheres.
    pub world: HittableList<Sphere<Material>>,
    /// The camera (a lens only in chapter 11).
    pub camera: Camera,
}

/// Chapter 7: chapter 5's two spheres ([`ch05_normals::world`]), each given chapter 7's
/// reflectance as a Lambertian albedo, so the material tracer can render them (the chapter's own
/// loop has no materials and no bounce limit; the tracer stops at 50, which no path here nears).
#[must_use]
pub fn ch07() -> Scene {
    let grey = Material::lambertian(Color::splat(ch07_diffuse::REFLECTANCE));
    Scene {
        world: ch05_normals::world()
            .objects
            .iter()
            .map(|s| Sphere::with_material(s.center, s.radius, grey))
            .collect(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 8's own scene through the book's fixed camera.
#[must_use]
pub fn ch08() -> Scene {
    Scene {
        world: ch08_metal::world(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 9's own scene through the book's fixed camera.
#[must_use]
pub fn ch09() -> Scene {
    Scene {
        world: ch09_dielectric::world(),
        camera: Camera::AXIS_ALIGNED,
    }
}

/// Chapter 10's last image, as the chapter builds it, for a 2:1 image.
#[must_use]
pub fn ch10() -> Scene {
    let zoom = ch10_camera::Scene::Zoom;
    Scene {
        world: ch10_camera::world(zoom),
        camera: ch10_camera::camera(zoom, 2.0),
    }
}

/// Chapter 11's scene and lens, as the chapter builds them, for a 2:1 image.
#[must_use]
pub fn ch11() -> Scene {
    Scene {
        world: ch09_dielectric::world(),
        camera: ch11_defocus::camera(2.0),
    }
}

/// Renders `scene` with `tracer`, each camera ray through the lens (a pinhole camera's lens has
/// radius 0, so its rays start at the centre; the draw is made all the same).
#[must_use]
pub fn render_scene(scene: &Scene, tracer: &Tracer, settings: &RenderSettings) -> Rendered {
    render(settings, |u, v, sampler| {
        let ray = scene.camera.get_ray_through_lens(u, v, &mut sampler.rng);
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
