//! Beyond the book: the image cut into square tiles of pixels, each with the few spheres its
//! camera rays may meet (`accel::beam`), so a camera ray tests those instead of walking the
//! tree: the same hit, found sooner.
//!
//! A row of tiles is gathered the first time a row of pixels in it is rendered, by whichever
//! thread gets there first; every thread then reads the same lists, so the image does not
//! depend on which thread that was.

use crate::accel::beam::Beam;
use crate::accel::bvh::{Bvh, Met};
use crate::book::camera::Camera;
use std::sync::OnceLock;

/// The side of a tile, in pixels: at the cover's 1200 x 800, a tile's camera rays may meet
/// two or three spheres, and a row of tiles is 75 tiles.
pub const SIDE: u32 = 16;

/// The most spheres a tile's camera rays test in turn; a tile whose beam may meet more (a
/// small image's wide tiles, a crowded scene) has its rays walk the tree instead. A camera ray
/// walks the cover's tree in the time of about 17 sphere tests (188 ns against 11 ns in the
/// hot-path benchmarks), and, nearest first, seldom tests a whole list.
pub const MOST: usize = 16;

/// The tiles of one image and the spheres their camera rays may meet.
#[derive(Debug)]
pub struct Tiles<'a, M> {
    world: &'a Bvh<M>,
    camera: &'a Camera,
    size: (u32, u32),
    /// Each row of tiles, gathered once it is needed.
    rows: Vec<OnceLock<Row>>,
}

/// One row of tiles: tile k's spheres are `met[starts[k]..starts[k + 1]]`, unless `walk[k]`.
#[derive(Debug)]
struct Row {
    starts: Vec<u32>,
    met: Vec<Met>,
    /// Whether tile k's beam may meet more than [`MOST`] spheres.
    walk: Vec<bool>,
}

impl<'a, M> Tiles<'a, M> {
    /// The tiles of a `size` image of `world` seen by `camera`, none gathered yet.
    #[must_use]
    pub fn new(world: &'a Bvh<M>, camera: &'a Camera, size: (u32, u32)) -> Tiles<'a, M> {
        let rows = (0..size.1.div_ceil(SIDE))
            .map(|_| OnceLock::new())
            .collect();
        Tiles {
            world,
            camera,
            size,
            rows,
        }
    }

    /// The spheres a camera ray through pixel (i, j) may meet (j counted from the bottom, as
    /// the camera's t), nearest first, for [`Bvh::hit_among`]; `None` where there are too many
    /// and the ray should walk the tree. Panics outside the image.
    #[must_use]
    pub fn of(&self, i: u32, j: u32) -> Option<&[Met]> {
        assert!(i < self.size.0, "pixel {i} of a row of {}", self.size.0);
        let row = self.rows[(j / SIDE) as usize].get_or_init(|| self.gather(j / SIDE));
        let k = (i / SIDE) as usize;
        (!row.walk[k]).then(|| &row.met[row.starts[k] as usize..row.starts[k + 1] as usize])
    }

    /// Row `r` of tiles: each tile's beam through the pixels' whole squares.
    fn gather(&self, r: u32) -> Row {
        let (nx, ny) = (f64::from(self.size.0), f64::from(self.size.1));
        let span = |k: u32, n: u32, scale: f64| {
            (
                f64::from(k * SIDE) / scale,
                f64::from(((k + 1) * SIDE).min(n)) / scale,
            )
        };
        let t = span(r, self.size.1, ny);
        let mut row = Row {
            starts: vec![0],
            met: Vec::new(),
            walk: Vec::new(),
        };
        for c in 0..self.size.0.div_ceil(SIDE) {
            let beam = Beam::through(self.camera, span(c, self.size.0, nx), t);
            let met = self.world.met_by(&beam, MOST);
            row.walk.push(met.is_none());
            row.met.extend(met.into_iter().flatten());
            row.starts
                .push(u32::try_from(row.met.len()).expect("fewer than 2^32 spheres a row"));
        }
        row
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::hittable::{Hittable, HittableList};
    use crate::book::random::{pixel_rng, uniform};
    use crate::book::sphere::Sphere;
    use crate::book::vec3::{Point3, Vec3};

    #[test]
    fn each_tile_lists_at_most_its_share_or_walks_and_finds_the_lists_hit() {
        // A ground, a sparse field of small spheres in front and a crowded clump to the right.
        let mut spheres = vec![Sphere::new(Point3::new(0.0, -1000.0, 0.0), 1000.0)];
        for a in -6..6 {
            for b in -6..6 {
                let at = Point3::new(f64::from(a) * 1.5, 0.2, f64::from(b) * 1.5);
                spheres.push(Sphere::new(at, 0.2));
            }
        }
        for k in 0..200 {
            let k = f64::from(k);
            let at = Point3::new(2.0 + 0.01 * k, 0.5 + 0.003 * k, -3.0 + 0.01 * k);
            spheres.push(Sphere::new(at, 0.3));
        }
        let list: HittableList<Sphere> = spheres.iter().copied().collect();
        let bvh = Bvh::new(spheres);
        let up = Vec3::new(0.0, 1.0, 0.0);
        let camera = Camera::with_lens(
            Point3::new(13.0, 2.0, 3.0),
            Point3::ZERO,
            up,
            30.0,
            1.5,
            0.1,
            10.0,
        );
        let size = (200, 133);
        let tiles = Tiles::new(&bvh, &camera, size);
        let mut rng = pixel_rng(4, 4);
        let (mut listed, mut walked) = (0, 0);
        for _ in 0..20_000 {
            let (i, j) = (
                (uniform(&mut rng) * 200.0) as u32,
                (uniform(&mut rng) * 133.0) as u32,
            );
            let u = (f64::from(i) + uniform(&mut rng)) / 200.0;
            let v = (f64::from(j) + uniform(&mut rng)) / 133.0;
            let ray = camera.get_ray_through_lens(u, v, &mut rng);
            let hit = match tiles.of(i, j) {
                Some(met) => {
                    assert!(met.len() <= MOST);
                    listed += 1;
                    bvh.hit_among(&ray, 0.001, met).map(|f| f.record(&ray))
                }
                None => {
                    walked += 1;
                    bvh.hit(&ray, 0.001, f64::INFINITY)
                }
            };
            let key = |h: Option<crate::book::hittable::HitRecord<'_, ()>>| {
                h.map(|h| (h.t.to_bits(), h.p))
            };
            assert_eq!(key(hit), key(list.hit(&ray, 0.001, f64::INFINITY)));
        }
        // The sparse field's tiles list their spheres; the clump's walk the tree.
        assert!(
            listed > 10_000 && walked > 100,
            "{listed} listed, {walked} walked"
        );
        // The same tile for every pixel in it, and only pixels in the image.
        assert_eq!(
            tiles.of(0, 0).map(<[Met]>::len),
            tiles.of(SIDE - 1, SIDE - 1).map(<[Met]>::len)
        );
        let outside = std::panic::catch_unwind(|| tiles.of(200, 0).is_some());
        assert!(outside.is_err());
    }
}
