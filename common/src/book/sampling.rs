//! Chapter 6: antialiasing. A pixel's colour is the average of many samples, each the colour
//! seen through a random point inside the pixel, so edges blend instead of stepping.

use crate::book::points::{
    Shuffle, concentric_disk, fraction, owen_scramble, sobol_2d, sphere_point,
};
use crate::book::random::{PixelRng, random_in_unit_disk, uniform_pair};
use crate::book::vec3::{Color, Vec3};
use rand::Rng;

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
    /// Beyond the book: `samples` Owen-scrambled Sobol points, each pixel scrambling its own
    /// ([`crate::book::points`]).
    Sobol {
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
            Sampling::Jittered { samples }
            | Sampling::Stratified { samples }
            | Sampling::Sobol { samples } => samples,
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
    pub fn offset(self, s: u32, sampler: &mut Sampler) -> (f64, f64) {
        match self {
            Sampling::PixelCorner => (0.0, 0.0),
            Sampling::Jittered { .. } => uniform_pair(&mut sampler.rng),
            // Beyond the book: points spread more evenly, and the lens's to match.
            Sampling::Stratified { .. } | Sampling::Sobol { .. } => sampler.spread(self, s),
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
    /// Beyond the book: the spread sampling of this pixel's current sample, if it has one.
    spread: Option<Spread>,
}

/// A sample of a pixel that spreads its points ([`Sampling::Stratified`] or
/// [`Sampling::Sobol`]): which sample it is, and the pixel's scrambles.
#[derive(Clone, Copy, Debug)]
struct Spread {
    sampling: Sampling,
    sample: u32,
    /// The pixel point's two scrambles.
    pixel: (u32, u32),
    /// The lens's point set.
    lens: Shuffled,
    /// The first bounce's point set.
    bounce: Shuffled,
    /// Whether this sample's first-bounce point was taken.
    bounced: bool,
}

/// A spread point set of the pixel other than its pixel points: its two scrambles, and which of
/// its points each sample takes, so that it does not pair with the pixel points alike.
#[derive(Clone, Copy, Debug)]
struct Shuffled {
    scrambles: (u32, u32),
    shuffle: Shuffle,
}

impl Sampler {
    /// A sampler drawing from `rng`, with no rays traced yet.
    #[must_use]
    pub fn new(rng: PixelRng) -> Sampler {
        Sampler {
            rng,
            rays: 0,
            spread: None,
        }
    }

    /// Beyond the book: where sample `s` of the pixel falls when `sampling` spreads the points;
    /// the pixel's first sample draws its scrambles.
    fn spread(&mut self, sampling: Sampling, s: u32) -> (f64, f64) {
        if s == 0 || self.spread.is_none() {
            let draws: [u64; 4] = std::array::from_fn(|_| self.rng.next_u64());
            let [a, b, c, d] = draws.map(|n| (n as u32, (n >> 32) as u32));
            self.spread = Some(Spread {
                sampling,
                sample: 0,
                pixel: a,
                lens: Shuffled {
                    scrambles: b,
                    shuffle: Shuffle::new(c.0),
                },
                bounce: Shuffled {
                    scrambles: d,
                    shuffle: Shuffle::new(c.1),
                },
                bounced: false,
            });
        }
        let spread = self.spread.as_mut().expect("set above");
        spread.sample = s;
        spread.bounced = false;
        let pixel = spread.pixel;
        self.spread_point(sampling, s, pixel)
    }

    /// A point of the unit disk (z = 0) for the lens: the book's uniform random one, or, where
    /// the sampling spreads its points, one of the pixel's spread lens points, shuffled so that
    /// a pixel point and a lens point do not always pair alike.
    pub fn lens_point(&mut self) -> Vec3 {
        let Some(spread) = self.spread else {
            return random_in_unit_disk(&mut self.rng);
        };
        let (u, v) = self.shuffled_point(spread, spread.lens);
        concentric_disk(u, v)
    }

    /// Beyond the book: a uniform direction for the first diffuse bounce of a spread sample,
    /// from the pixel's spread points (shuffled against its pixel and lens points), once a
    /// sample; `None` for the book's sampling, whose bounces draw from the generator, and after
    /// the first.
    pub fn first_bounce_direction(&mut self) -> Option<Vec3> {
        let spread = self.spread.as_mut().filter(|s| !s.bounced)?;
        spread.bounced = true;
        let spread = *spread;
        let (u, v) = self.shuffled_point(spread, spread.bounce);
        Some(sphere_point(u, v))
    }

    /// The point of `set` that the current sample of `spread` takes.
    fn shuffled_point(&mut self, spread: Spread, set: Shuffled) -> (f64, f64) {
        let k = set.shuffle.apply(spread.sample, spread.sampling.samples());
        self.spread_point(spread.sampling, k, set.scrambles)
    }

    /// Point `k` of the pixel's spread set in [0, 1)²: the Sobol point scrambled by
    /// `scrambles`, or a jittered point of stratum `k`.
    fn spread_point(&mut self, sampling: Sampling, k: u32, scrambles: (u32, u32)) -> (f64, f64) {
        if let Sampling::Sobol { .. } = sampling {
            let (x, y) = sobol_2d(k);
            return (
                fraction(owen_scramble(x, scrambles.0)),
                fraction(owen_scramble(y, scrambles.1)),
            );
        }
        let (cols, rows) = Sampling::strata(sampling.samples());
        let (du, dv) = uniform_pair(&mut self.rng);
        (
            (f64::from(k % cols) + du) / f64::from(cols),
            (f64::from(k / cols) + dv) / f64::from(rows),
        )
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
        let (du, dv) = sampling.offset(s, sampler);
        mean.add(sample(
            (f64::from(i) + du) / nx,
            (f64::from(j) + dv) / ny,
            sampler,
        ));
    }
    mean.pixel()
}
// ANCHOR_END: pixel_color
