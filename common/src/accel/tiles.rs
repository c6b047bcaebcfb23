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

/// The side of a tile, in pixels: on the cover, a camera ray of a tile of 16 x 16 meets about
/// three spheres' beams, and a row of 1200 pixels gathers 75 tiles.
pub const SIDE: u32 = 16;

/// The tiles of one image and the spheres their camera rays may meet.
#[derive(Debug)]
pub struct Tiles<'a, M> {
    world: &'a Bvh<M>,
    camera: &'a Camera,
    size: (u32, u32),
    /// Each row of tiles, gathered once it is needed.
    rows: Vec<OnceLock<Row>>,
}

/// One row of tiles: tile k's spheres are `met[starts[k]..starts[k + 1]]`.
#[derive(Debug)]
struct Row {
    starts: Vec<u32>,
    met: Vec<Met>,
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
    /// the camera's t), nearest first, for [`Bvh::hit_among`]. Panics outside the image.
    #[must_use]
    pub fn of(&self, i: u32, j: u32) -> &[Met] {
        assert!(i < self.size.0, "pixel {i} of a row of {}", self.size.0);
        let row = self.rows[(j / SIDE) as usize].get_or_init(|| self.gather(j / SIDE));
        let k = (i / SIDE) as usize;
        &row.met[row.starts[k] as usize..row.starts[k + 1] as usize]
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
        };
        for c in 0..self.size.0.div_ceil(SIDE) {
            let beam = Beam::through(self.camera, span(c, self.size.0, nx), t);
            row.met.extend(self.world.met_by(&beam));
            row.starts
                .push(u32::try_from(row.met.len()).expect("fewer than 2^32 spheres a row"));
        }
        row
    }
}
