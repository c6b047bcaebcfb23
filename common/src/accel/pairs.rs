//! Beyond the book: a row of pixels traced two at a time, their paths stepped through the tree
//! together ([`Bvh::hit_pair`]), so one ray's search runs while the other's waits.
//!
//! Each pixel keeps its own generator and draws from it in the order it would alone: its
//! samples one after the other, each path's bounces in turn. Which pixel it is paired with
//! changes when its rays are traced, never what they draw or hit, so every pixel is the colour
//! the plain render gives it, bit for bit (`tests/tests/bvh.rs`).

use crate::accel::bvh::Bvh;
use crate::book::acne::AcneGuard;
use crate::book::camera::Camera;
use crate::book::hittable::{HitRecord, Hittable};
use crate::book::material::Material;
use crate::book::random::pixel_rng;
use crate::book::ray::Ray;
use crate::book::sampling::{Mean, Sampler, Sampling};
use crate::book::trace::Tracer;
use crate::book::vec3::{Color, Vec3};

/// What every pixel of an image shares: the scene, the camera, the tracer and the sampling.
#[derive(Clone, Copy, Debug)]
pub struct Pairs<'a> {
    world: &'a Bvh<Material>,
    camera: &'a Camera,
    tracer: Tracer,
    t_min: f64,
    sampling: Sampling,
    size: (u32, u32),
    stream: u64,
}

/// One pixel being traced: its generator, the mean of its samples, and its current sample's path.
struct Pixel {
    i: u32,
    sampler: Sampler,
    sample: u32,
    mean: Mean,
    ray: Ray,
    throughput: Color,
    depth: u32,
}

impl<'a> Pairs<'a> {
    /// Pixels of a `size` image of `world` seen by `camera`, each sampled as `sampling` says
    /// with its generator from `stream` (as the plain render seeds it), traced by `tracer`.
    /// `None` for a tracer that steps off surfaces ([`AcneGuard::Offset`]): the pairs know
    /// only the book's t_min.
    #[must_use]
    pub fn new(
        world: &'a Bvh<Material>,
        camera: &'a Camera,
        tracer: Tracer,
        sampling: Sampling,
        size: (u32, u32),
        stream: u64,
    ) -> Option<Pairs<'a>> {
        let AcneGuard::TMin(t_min) = tracer.acne else {
            return None;
        };
        Some(Pairs {
            world,
            camera,
            tracer,
            t_min,
            sampling,
            size,
            stream,
        })
    }

    /// Renders row `j` (counted from the bottom) into `out`, two pixels at a time; returns the
    /// rays traced and the non-finite samples left out. Stops, leaving the row unfinished, as
    /// soon as `stopped` says so (it is asked before each bounce).
    pub fn row(&self, j: u32, out: &mut [Color], stopped: &dyn Fn() -> bool) -> (u64, u64) {
        let (mut rays, mut non_finite) = (0, 0);
        if self.sampling.samples() == 0 {
            out.fill(Color::ZERO);
            return (rays, non_finite);
        }
        let mut next = 0..self.size.0.min(out.len() as u32);
        let start = |next: &mut std::ops::Range<u32>| next.next().map(|i| self.pixel(i, j));
        let (mut a, mut b) = (start(&mut next), start(&mut next));
        let mut finish = |p: &Pixel, out: &mut [Color]| {
            let done = p.mean.pixel();
            out[p.i as usize] = done.color;
            rays += p.sampler.rays();
            non_finite += done.non_finite;
        };
        while let (Some(pa), Some(pb)) = (&mut a, &mut b) {
            if stopped() {
                return (rays, non_finite);
            }
            let [ha, hb] = self.world.hit_pair([&pa.ray, &pb.ray], self.t_min);
            let (done_a, done_b) = (self.advance(pa, ha, j), self.advance(pb, hb, j));
            if done_a {
                finish(pa, out);
                a = start(&mut next);
            }
            if done_b {
                finish(pb, out);
                b = start(&mut next);
            }
        }
        // The pixel still going once the row has none left to pair with it, traced alone.
        for mut p in [a, b].into_iter().flatten() {
            loop {
                if stopped() {
                    return (rays, non_finite);
                }
                let hit = self.world.hit(&p.ray, self.t_min, f64::INFINITY);
                if self.advance(&mut p, hit, j) {
                    break;
                }
            }
            finish(&p, out);
        }
        (rays, non_finite)
    }

    /// Pixel `i` of row `j`, its first sample's camera ray drawn.
    fn pixel(&self, i: u32, j: u32) -> Pixel {
        let index = u64::from(j) * u64::from(self.size.0) + u64::from(i);
        let mut pixel = Pixel {
            i,
            sampler: Sampler::new(pixel_rng(self.stream, index)),
            sample: 0,
            mean: Mean::default(),
            ray: Ray::new(Vec3::ZERO, Vec3::ZERO),
            throughput: Color::ONE,
            depth: 0,
        };
        self.aim(&mut pixel, j);
        pixel
    }

    /// Starts the pixel's current sample: its point in the pixel and its ray through the lens,
    /// drawn as `pixel_color` and the cover's sample draw them.
    fn aim(&self, pixel: &mut Pixel, j: u32) {
        let (du, dv) = self.sampling.offset(pixel.sample, &mut pixel.sampler.rng);
        let (nx, ny) = (f64::from(self.size.0), f64::from(self.size.1));
        let (u, v) = ((f64::from(pixel.i) + du) / nx, (f64::from(j) + dv) / ny);
        pixel.ray = self
            .camera
            .get_ray_through_lens(u, v, &mut pixel.sampler.rng);
        pixel.throughput = Color::ONE;
        pixel.depth = 0;
    }

    /// One bounce of the pixel's path, given what its ray hit: a step of
    /// [`Tracer::ray_color`]'s loop. True once the pixel's last sample is done.
    fn advance(&self, pixel: &mut Pixel, hit: Option<HitRecord<'_, Material>>, j: u32) -> bool {
        pixel.sampler.count_ray();
        let seen = match hit {
            None => Some(
                pixel
                    .throughput
                    .mul_elem(self.tracer.background.color(&pixel.ray)),
            ),
            // As in the book, a ray past the last bounce that hits anything is black.
            Some(_) if pixel.depth == self.tracer.max_depth => Some(Color::ZERO),
            Some(rec) => {
                let scatter = rec
                    .material
                    .scatter(&pixel.ray, &rec, &mut pixel.sampler.rng);
                scatter.map_or(Some(Color::ZERO), |s| {
                    pixel.throughput = pixel.throughput.mul_elem(s.attenuation);
                    pixel.ray = s.ray;
                    pixel.depth += 1;
                    None
                })
            }
        };
        let Some(color) = seen else {
            return false;
        };
        pixel.mean.add(color);
        pixel.sample += 1;
        if pixel.sample == self.sampling.samples() {
            return true;
        }
        self.aim(pixel, j);
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::acne::AcneGuard;
    use crate::book::sphere::Sphere;
    use crate::book::vec3::Point3;

    fn scene() -> (Bvh<Material>, Camera) {
        let ground = Sphere::with_material(
            Point3::new(0.0, -100.5, -1.0),
            100.0,
            Material::lambertian(Color::splat(0.5)),
        );
        let ball = Sphere::with_material(
            Point3::new(0.0, 0.0, -1.0),
            0.5,
            Material::metal(Color::ONE, 0.1),
        );
        let up = Vec3::new(0.0, 1.0, 0.0);
        let camera = Camera::with_lens(
            Point3::ZERO,
            Point3::new(0.0, 0.0, -1.0),
            up,
            90.0,
            2.0,
            0.1,
            1.0,
        );
        (Bvh::new(vec![ground, ball]), camera)
    }

    #[test]
    fn a_stopped_row_traces_nothing() {
        let (world, camera) = scene();
        let jittered = Sampling::Jittered { samples: 8 };
        let pairs = Pairs::new(&world, &camera, Tracer::BOOK, jittered, (5, 2), 0).expect("t_min");
        let mut out = [Color::splat(7.0); 5];
        assert_eq!(pairs.row(1, &mut out, &|| true), (0, 0));
        assert!(out.iter().all(|&c| c == Color::splat(7.0)));
        // Not stopped: every pixel of the row is traced, the last one alone (5 is odd).
        let (rays, non_finite) = pairs.row(1, &mut out, &|| false);
        assert!(rays >= 5 * 8 && non_finite == 0);
        assert!(out.iter().all(|&c| c != Color::splat(7.0) && c.is_finite()));
    }

    #[test]
    fn only_the_books_t_min_is_followed() {
        let (world, camera) = scene();
        let offset = Tracer {
            acne: AcneGuard::Offset,
            ..Tracer::BOOK
        };
        let jittered = Sampling::Jittered { samples: 1 };
        assert!(Pairs::new(&world, &camera, offset, jittered, (4, 4), 0).is_none());
    }
}
