//! Chapter 6: antialiasing. A pixel's colour is the average of many samples, each the colour
//! seen through a random point inside the pixel, so edges blend instead of stepping.

use crate::book::random::{PixelRng, uniform_pair};
use crate::book::vec3::Color;

/// Where in a pixel its samples fall.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sampling {
    /// One sample at the pixel's lower-left corner, u = i/nx, v = j/ny (chapters 1 to 5).
    PixelCorner,
    /// `samples` samples at uniformly random points, u = (i + ξ)/nx, v = (j + ξ)/ny (chapter 6 on).
    Jittered {
        /// Samples per pixel.
        samples: u32,
    },
    /// Beyond the book: `samples` samples, one uniformly random point in each cell of a
    /// cols × rows grid over the pixel (cols · rows = samples, as square as divides evenly).
    Stratified {
        /// Samples per pixel.
        samples: u32,
    },
}

impl Sampling {
    /// How many samples each pixel takes.
    #[must_use]
    pub fn samples(self) -> u32 {
        match self {
            Sampling::PixelCorner => 1,
            Sampling::Jittered { samples } | Sampling::Stratified { samples } => samples,
        }
    }

    /// The stratified grid for `samples`: (cols, rows) with rows the largest divisor of
    /// `samples` not above its square root, so every cell gets exactly one sample.
    #[must_use]
    pub fn strata(samples: u32) -> (u32, u32) {
        let rows = (1..=samples.isqrt().max(1))
            .rev()
            .find(|r| samples.is_multiple_of(*r))
            .unwrap_or(1);
        (samples / rows.max(1), rows)
    }
}

// ANCHOR: offset
impl Sampling {
    /// Where sample `s` of a pixel falls, as (du, dv) from its lower-left corner, each in [0, 1).
    #[inline]
    pub fn offset(self, s: u32, rng: &mut PixelRng) -> (f64, f64) {
        match self {
            Sampling::PixelCorner => (0.0, 0.0),
            Sampling::Jittered { .. } => uniform_pair(rng),
            Sampling::Stratified { samples } => {
                let (cols, rows) = Sampling::strata(samples);
                let (du, dv) = uniform_pair(rng);
                (
                    (f64::from(s % cols) + du) / f64::from(cols),
                    (f64::from(s / cols) + dv) / f64::from(rows),
                )
            }
        }
    }
}
// ANCHOR_END: offset

/// What one sample may use: the pixel's own generator, and a tally of the rays it traces.
#[derive(Debug)]
pub struct Sampler {
    /// The pixel's own generator.
    pub rng: PixelRng,
    rays: u64,
}

impl Sampler {
    /// A sampler drawing from `rng`, with no rays traced yet.
    #[must_use]
    pub fn new(rng: PixelRng) -> Sampler {
        Sampler { rng, rays: 0 }
    }

    /// Counts one traced ray, for the statistics line.
    #[inline]
    pub fn count_ray(&mut self) {
        self.rays += 1;
    }

    /// The rays counted so far.
    #[must_use]
    pub fn rays(&self) -> u64 {
        self.rays
    }
}

/// A pixel's colour, and how many of its samples were left out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pixel {
    /// The average of the finite samples (black if none was).
    pub color: Color,
    /// Samples that came out NaN or infinite.
    pub non_finite: u64,
}

// ANCHOR: pixel_color
/// The running average of a pixel's samples, leaving out (and counting) NaNs and infinities.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mean {
    sum: Color,
    finite: u32,
    non_finite: u64,
}

impl Mean {
    /// Adds one sample's colour.
    #[inline]
    pub fn add(&mut self, c: Color) {
        // A NaN or infinity would poison the whole pixel: leave it out and count it.
        if c.is_finite() {
            self.sum += c;
            self.finite += 1;
        } else {
            self.non_finite += 1;
        }
    }

    /// The average of the finite samples so far (black if none was), and those left out.
    #[must_use]
    pub fn pixel(&self) -> Pixel {
        let color = if self.finite > 0 {
            self.sum / f64::from(self.finite)
        } else {
            Color::ZERO
        };
        Pixel {
            color,
            non_finite: self.non_finite,
        }
    }
}

/// The colour of pixel (i, j), counted from the bottom left of an nx × ny image: the average
/// of the colours `sample(u, v, sampler)` sees through each of the pixel's sample points.
pub fn pixel_color<F>(
    i: u32,
    j: u32,
    size: (u32, u32),
    sampling: Sampling,
    sampler: &mut Sampler,
    sample: F,
) -> Pixel
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let (nx, ny) = (f64::from(size.0), f64::from(size.1));
    let mut mean = Mean::default();
    for s in 0..sampling.samples() {
        let (du, dv) = sampling.offset(s, &mut sampler.rng);
        mean.add(sample(
            (f64::from(i) + du) / nx,
            (f64::from(j) + dv) / ny,
            sampler,
        ));
    }
    mean.pixel()
}
// ANCHOR_END: pixel_color
