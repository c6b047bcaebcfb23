//! Beyond the book: a row of pixels traced two at a time, their paths stepped through the tree
//! together ([`Bvh::hit_pair`]), so one ray's search runs while the other's waits. A camera ray
//! does not walk the tree: it tests the few spheres its tile's beam may meet (`accel::tiles`).
//!
//! Each pixel keeps its own generator and draws from it in the order it would alone: its
//! samples one after the other, each path's bounces in turn. Which pixel it is paired with
//! changes when its rays are traced, never what they draw or hit, so every pixel is the colour
//! the plain render gives it, bit for bit (`tests/tests/bvh.rs`).

use crate::accel::bvh::{Bvh, Found};
use crate::accel::tiles::Tiles;
use crate::book::acne::AcneGuard;
use crate::book::camera::Camera;
use crate::book::material::Material;
use crate::book::random::pixel_rng;
use crate::book::ray::Ray;
use crate::book::sampling::{Mean, Sampler, Sampling};
use crate::book::trace::{Scattering, Tracer};
use crate::book::vec3::{Color, Vec3};

/// What every pixel of an image shares: the scene, the camera, the tracer and the sampling.
#[derive(Debug)]
pub struct Pairs<'a> {
    world: &'a Bvh<Material>,
    camera: &'a Camera,
    tracer: Tracer,
    t_min: f64,
    sampling: Sampling,
    size: (u32, u32),
    stream: u64,
    /// The spheres each tile's camera rays may meet.
    tiles: Tiles<'a, Material>,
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

/// What a row's finished pixels add up to: the rays traced and the non-finite samples left out.
#[derive(Default)]
struct Tally {
    rays: u64,
    non_finite: u64,
}

impl Tally {
    /// Writes the finished `pixel` into `out` and counts what it took.
    fn finish(&mut self, pixel: &Pixel, out: &mut [Color]) {
        let done = pixel.mean.pixel();
        out[pixel.i as usize] = done.color;
        self.rays += pixel.sampler.rays();
        self.non_finite += done.non_finite;
    }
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
            tiles: Tiles::new(world, camera, size),
        })
    }

    /// Renders row `j` (counted from the bottom) into `out`, two pixels at a time; returns the
    /// rays traced and the non-finite samples left out. Stops, leaving the row unfinished, as
    /// soon as `stopped` says so (it is asked before each pixel and each walk of the tree).
    pub fn row(&self, j: u32, out: &mut [Color], stopped: &dyn Fn() -> bool) -> (u64, u64) {
        let mut tally = Tally::default();
        if self.sampling.samples() == 0 {
            out.fill(Color::ZERO);
            return (0, 0);
        }
        let mut next = 0..self.size.0.min(out.len() as u32);
        let mut a = self.start(&mut next, j, out, &mut tally, stopped);
        let mut b = self.start(&mut next, j, out, &mut tally, stopped);
        while let (Some(pa), Some(pb)) = (&mut a, &mut b) {
            if stopped() {
                return (tally.rays, tally.non_finite);
            }
            let [ha, hb] = self.world.hit_pair([&pa.ray, &pb.ray], self.t_min);
            let (done_a, done_b) = (self.advance(pa, ha, j), self.advance(pb, hb, j));
            if done_a {
                tally.finish(pa, out);
                a = self.start(&mut next, j, out, &mut tally, stopped);
            }
            if done_b {
                tally.finish(pb, out);
                b = self.start(&mut next, j, out, &mut tally, stopped);
            }
        }
        // The pixel still going once the row has none left to pair with it, traced alone.
        for mut p in [a, b].into_iter().flatten() {
            loop {
                if stopped() {
                    return (tally.rays, tally.non_finite);
                }
                let hit = self.world.nearest(&p.ray, self.t_min, f64::INFINITY);
                if self.advance(&mut p, hit, j) {
                    break;
                }
            }
            tally.finish(&p, out);
        }
        (tally.rays, tally.non_finite)
    }

    /// The next pixel of row `j` from `next` with a ray for the tree to find the hit of; pixels
    /// whose every sample ends at its camera ray (the sky's) are finished into `out` on the way.
    /// `None` once the row has no more, or `stopped` says so.
    fn start(
        &self,
        next: &mut std::ops::Range<u32>,
        j: u32,
        out: &mut [Color],
        tally: &mut Tally,
        stopped: &dyn Fn() -> bool,
    ) -> Option<Pixel> {
        for i in next.by_ref() {
            if stopped() {
                return None;
            }
            let (pixel, done) = self.pixel(i, j);
            if !done {
                return Some(pixel);
            }
            tally.finish(&pixel, out);
        }
        None
    }

    /// Pixel `i` of row `j`, started ([`Pairs::aim`]) up to its first ray for the tree; true if
    /// every sample was done before that.
    fn pixel(&self, i: u32, j: u32) -> (Pixel, bool) {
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
        let done = self.aim(&mut pixel, j);
        (pixel, done)
    }

    /// Starts the pixel's current sample: its point in the pixel and its ray through the lens,
    /// drawn as `pixel_color` and the cover's sample draw them, and that ray's hit found among
    /// the spheres its tile's beam may meet. Goes on with the next sample while a camera ray
    /// ends its path; true once the pixel's last sample is done. In a tile whose rays walk the
    /// tree, the camera ray is left for the walk, as a bounce is.
    fn aim(&self, pixel: &mut Pixel, j: u32) -> bool {
        let met = self.tiles.of(pixel.i, j);
        let (nx, ny) = (f64::from(self.size.0), f64::from(self.size.1));
        loop {
            let (du, dv) = self.sampling.offset(pixel.sample, &mut pixel.sampler);
            let (u, v) = ((f64::from(pixel.i) + du) / nx, (f64::from(j) + dv) / ny);
            pixel.ray = self
                .camera
                .get_ray_from_lens(u, v, pixel.sampler.lens_point());
            pixel.throughput = Color::ONE;
            pixel.depth = 0;
            let Some(met) = met else {
                return false;
            };
            let hit = self.world.hit_among(&pixel.ray, self.t_min, met);
            let Some(color) = self.bounce(pixel, hit) else {
                return false;
            };
            if self.finish_sample(pixel, color) {
                return true;
            }
        }
    }

    /// One bounce of the pixel's path, given what its ray hit: a step of
    /// [`Tracer::ray_color`]'s loop. The colour the sample sees, once its path ends.
    fn bounce(&self, pixel: &mut Pixel, hit: Option<Found<'_, Material>>) -> Option<Color> {
        pixel.sampler.count_ray();
        match hit {
            None => Some(
                pixel
                    .throughput
                    .mul_elem(self.tracer.background.color(&pixel.ray)),
            ),
            // As in the book, a ray past the last bounce that hits anything is black.
            Some(_) if pixel.depth == self.tracer.max_depth => Some(Color::ZERO),
            Some(found) => {
                let rec = found.record(&pixel.ray);
                let scatter = self
                    .tracer
                    .scattering
                    .scatter(&pixel.ray, &rec, &mut pixel.sampler);
                scatter.map_or(Some(Color::ZERO), |s| {
                    pixel.throughput = pixel.throughput.mul_elem(s.attenuation);
                    pixel.ray = s.ray;
                    pixel.depth += 1;
                    None
                })
            }
        }
    }

    /// Adds a finished sample's colour; true if it was the pixel's last.
    fn finish_sample(&self, pixel: &mut Pixel, color: Color) -> bool {
        pixel.mean.add(color);
        pixel.sample += 1;
        pixel.sample == self.sampling.samples()
    }

    /// [`Pairs::bounce`], then the next sample if the path ended: true once the pixel's last
    /// sample is done.
    fn advance(&self, pixel: &mut Pixel, hit: Option<Found<'_, Material>>, j: u32) -> bool {
        let Some(color) = self.bounce(pixel, hit) else {
            return false;
        };
        self.finish_sample(pixel, color) || self.aim(pixel, j)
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
