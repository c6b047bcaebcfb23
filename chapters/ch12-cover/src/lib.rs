//! Chapter 12: where next? The book's cover: hundreds of small random spheres on a huge ground
//! sphere, three large ones in the middle, seen through the thin lens of chapter 11.

pub mod scene;

use common::accel::bvh::Bvh;
use common::accel::pairs::Pairs;
use common::book::camera::Camera;
use common::book::hittable::{Hittable, HittableList};
use common::book::material::Material;
use common::book::sampling::Sampler;
use common::book::sphere::Sphere;
use common::book::trace::Tracer;
use common::book::vec3::{Color, Point3, Vec3};
use common::plumbing::render::{RenderSettings, Rendered, render, render_by_rows};

/// The book's image size.
pub const SIZE: (u32, u32) = (1200, 800);
/// The book's samples per pixel.
pub const SAMPLES: u32 = 10;

// ANCHOR: camera
/// The cover's camera for an image of `aspect` = width / height: from (13, 2, 3) towards the
/// origin, 20° field of view, a 0.1 aperture focused 10 units away.
#[must_use]
pub fn camera(aspect: f64) -> Camera {
    let lookfrom = Point3::new(13.0, 2.0, 3.0);
    let lookat = Point3::new(0.0, 0.0, 0.0);
    let dist_to_focus = 10.0;
    let aperture = 0.1;
    Camera::with_lens(
        lookfrom,
        lookat,
        Vec3::new(0.0, 1.0, 0.0),
        20.0,
        aspect,
        aperture,
        dist_to_focus,
    )
}
// ANCHOR_END: camera

/// How a ray finds the sphere it hits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Accel {
    /// The book's: test every sphere in turn.
    List,
    /// A bounding volume hierarchy (`common::accel::bvh`), walked by two pixels' paths at a
    /// time (`common::accel::pairs`): the same image, found sooner.
    #[default]
    Bvh,
}

/// Renders the spheres of `world` with `accel` through the cover's camera.
#[must_use]
pub fn render_with(
    world: HittableList<Sphere<Material>>,
    accel: Accel,
    settings: &RenderSettings,
) -> Rendered {
    match accel {
        Accel::List => render_cover(&world, settings),
        Accel::Bvh => render_in_pairs(&Bvh::from(world), settings),
    }
}

/// [`render_cover`] through a tree, its pixels traced two at a time: the same image.
#[must_use]
pub fn render_in_pairs(world: &Bvh<Material>, settings: &RenderSettings) -> Rendered {
    let camera = camera(settings.aspect());
    let size = (settings.width, settings.height);
    let pairs = Pairs::new(
        world,
        &camera,
        Tracer::BOOK,
        settings.sampling,
        size,
        settings.stream(),
    )
    .expect("the book's tracer, which the pairs follow");
    render_by_rows(settings, sample(&camera, world), |j, out, stopped| {
        pairs.row(j, out, stopped)
    })
}

/// Renders `world` through the cover's camera with the sampling in `settings`.
#[must_use]
pub fn render_cover<H>(world: &H, settings: &RenderSettings) -> Rendered
where
    H: Hittable<Material = Material> + Sync,
{
    let camera = camera(settings.aspect());
    render(settings, sample(&camera, world))
}

/// The colour one sample of image point (u, v) sees of `world`.
fn sample<'a, H>(
    camera: &'a Camera,
    world: &'a H,
) -> impl Fn(f64, f64, &mut Sampler) -> Color + Sync + 'a
where
    H: Hittable<Material = Material> + Sync,
{
    // ANCHOR: sample
    |u, v, sampler| {
        let ray = camera.get_ray_from_lens(u, v, sampler.lens_point());
        Tracer::BOOK.ray_color(&ray, world, sampler)
    }
    // ANCHOR_END: sample
}
