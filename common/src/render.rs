//! Chapter 6: the render loop, which samples every pixel in parallel and averages the samples.
//!
//! Each pixel draws from its own generator, seeded from the image's seed and the pixel's index,
//! so the image does not depend on how rows are shared between threads.

use crate::image::Image;
use crate::random::{PixelRng, pixel_rng, uniform};
use crate::vec3::Color;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Where in a pixel its samples fall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
            .find(|r| samples % r == 0)
            .unwrap_or(1);
        (samples / rows.max(1), rows)
    }
}

/// What to render: the size, the sampling, the seed and the threads.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    /// Width in pixels (`nx`).
    pub width: u32,
    /// Height in pixels (`ny`).
    pub height: u32,
    /// Where each pixel's samples fall.
    pub sampling: Sampling,
    /// The seed every pixel's generator derives from.
    pub seed: u64,
    /// Worker threads; 0 means one per core.
    pub threads: usize,
    /// Whether to draw a progress bar (on a terminal only) and print a statistics line on stderr.
    pub report: bool,
}

impl RenderSettings {
    /// The book's conventions at this size: one sample at each pixel corner, seed 0, all cores,
    /// silent.
    #[must_use]
    pub fn new(width: u32, height: u32) -> RenderSettings {
        RenderSettings {
            width,
            height,
            sampling: Sampling::PixelCorner,
            seed: 0,
            threads: 0,
            report: false,
        }
    }

    /// The same settings with `samples` jittered samples per pixel.
    #[must_use]
    pub fn jittered(mut self, samples: u32) -> RenderSettings {
        self.sampling = Sampling::Jittered { samples };
        self
    }

    /// The same settings with another seed.
    #[must_use]
    pub fn seed(mut self, seed: u64) -> RenderSettings {
        self.seed = seed;
        self
    }

    /// The same settings with another thread count (0: one per core).
    #[must_use]
    pub fn threads(mut self, threads: usize) -> RenderSettings {
        self.threads = threads;
        self
    }
}

/// What one sample may use: the pixel's generator, and a counter of the rays it traces.
#[derive(Debug)]
pub struct Sampler {
    /// The pixel's own generator.
    pub rng: PixelRng,
    rays: u64,
}

impl Sampler {
    /// Counts one traced ray, for the statistics line.
    #[inline]
    pub fn count_ray(&mut self) {
        self.rays += 1;
    }
}

/// What a render measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderStats {
    /// Rays traced, camera rays and bounces alike.
    pub rays: u64,
    /// Samples that came out NaN or infinite and were left out of their pixel's average.
    pub non_finite: u64,
    /// Wall time of the render.
    pub elapsed: Duration,
}

impl RenderStats {
    /// Millions of rays per second of wall time.
    #[must_use]
    pub fn mrays_per_second(&self) -> f64 {
        self.rays as f64 / self.elapsed.as_secs_f64().max(1e-9) / 1e6
    }
}

/// A rendered image and what rendering it measured.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// The linear image.
    pub image: Image,
    /// The measurements.
    pub stats: RenderStats,
}

/// Renders an image: `sample(u, v, sampler)` is the colour seen through image point (u, v).
///
/// Panics if the thread pool cannot be built.
pub fn render<F>(settings: &RenderSettings, sample: F) -> Rendered
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
{
    let (nx, ny) = (settings.width as usize, settings.height as usize);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.threads)
        .build()
        .expect("a rayon thread pool");
    let progress = progress_bar(settings);
    let start = Instant::now();
    let mut pixels = vec![Color::ZERO; nx * ny];
    let (rays, non_finite) = pool.install(|| {
        pixels
            .par_chunks_mut(nx)
            .enumerate()
            .map(|(row, out)| {
                // Rows are stored top first; the book counts j from the bottom.
                let j = ny - 1 - row;
                let counts = render_row(settings, j, out, &sample);
                progress.inc(1);
                counts
            })
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
    });
    let stats = RenderStats {
        rays,
        non_finite,
        elapsed: start.elapsed(),
    };
    progress.finish_and_clear();
    if settings.report {
        eprintln!("{}", stats_line(settings, &stats));
    }
    Rendered {
        image: Image::from_pixels(settings.width, settings.height, pixels),
        stats,
    }
}

/// Renders row `j` (counted from the bottom) into `out`; returns (rays, non-finite samples).
fn render_row<F>(settings: &RenderSettings, j: usize, out: &mut [Color], sample: &F) -> (u64, u64)
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let (nx, ny) = (settings.width as f64, settings.height as f64);
    let (mut rays, mut non_finite) = (0, 0);
    let width = out.len();
    for (i, pixel) in out.iter_mut().enumerate() {
        let index = (j * width + i) as u64;
        let mut sampler = Sampler {
            rng: pixel_rng(settings.seed, index),
            rays: 0,
        };
        let mut sum = Color::ZERO;
        let mut finite = 0u32;
        let (cols, rows) = Sampling::strata(settings.sampling.samples());
        for s in 0..settings.sampling.samples() {
            let (du, dv) = match settings.sampling {
                Sampling::PixelCorner => (0.0, 0.0),
                Sampling::Jittered { .. } => (uniform(&mut sampler.rng), uniform(&mut sampler.rng)),
                Sampling::Stratified { .. } => (
                    (f64::from(s % cols) + uniform(&mut sampler.rng)) / f64::from(cols),
                    (f64::from(s / cols) + uniform(&mut sampler.rng)) / f64::from(rows),
                ),
            };
            let c = sample((i as f64 + du) / nx, (j as f64 + dv) / ny, &mut sampler);
            // A NaN or infinity would poison the whole pixel: leave it out and count it.
            if c.is_finite() {
                sum += c;
                finite += 1;
            } else {
                non_finite += 1;
            }
        }
        *pixel = if finite > 0 {
            sum / f64::from(finite)
        } else {
            Color::ZERO
        };
        rays += sampler.rays;
    }
    (rays, non_finite)
}

fn progress_bar(settings: &RenderSettings) -> ProgressBar {
    if !settings.report || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(u64::from(settings.height));
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} rows, eta {eta}")
            .expect("a valid progress template")
            .progress_chars("=> "),
    );
    bar
}

/// The one line of statistics a render ends with.
#[must_use]
pub fn stats_line(settings: &RenderSettings, stats: &RenderStats) -> String {
    let mut line = format!(
        "{}x{}, {} spp, seed {}: {:.3} s, {} rays, {:.2} Mrays/s",
        settings.width,
        settings.height,
        settings.sampling.samples(),
        settings.seed,
        stats.elapsed.as_secs_f64(),
        stats.rays,
        stats.mrays_per_second(),
    );
    if stats.non_finite > 0 {
        line.push_str(&format!(
            ", {} non-finite samples left out",
            stats.non_finite
        ));
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_corners_are_the_books_u_and_v() {
        let settings = RenderSettings::new(4, 2);
        let r = render(&settings, |u, v, _| Color::new(u, v, 0.0));
        assert_eq!(r.image.get(0, 0), Color::new(0.0, 0.0, 0.0));
        assert_eq!(r.image.get(3, 1), Color::new(0.75, 0.5, 0.0));
        // The top row is stored first.
        assert_eq!(r.image.pixels()[0], Color::new(0.0, 0.5, 0.0));
    }

    #[test]
    fn jittered_samples_stay_inside_their_pixel() {
        let settings = RenderSettings::new(5, 3).jittered(16).seed(3);
        let r = render(&settings, |u, v, s| {
            s.count_ray();
            Color::new(u, v, 0.0)
        });
        assert_eq!(r.stats.rays, 5 * 3 * 16);
        for j in 0..3 {
            for i in 0..5 {
                let c = r.image.get(i, j);
                assert!(c.x > f64::from(i) / 5.0 && c.x < f64::from(i + 1) / 5.0);
                assert!(c.y > f64::from(j) / 3.0 && c.y < f64::from(j + 1) / 3.0);
            }
        }
    }

    #[test]
    fn stratified_samples_fill_every_cell_once() {
        assert_eq!(Sampling::strata(16), (4, 4));
        assert_eq!(Sampling::strata(8), (4, 2));
        assert_eq!(Sampling::strata(7), (7, 1));
        assert_eq!(Sampling::strata(1), (1, 1));
        let settings = RenderSettings {
            sampling: Sampling::Stratified { samples: 8 },
            ..RenderSettings::new(1, 1)
        };
        let cells = std::sync::Mutex::new(Vec::new());
        render(&settings, |u, v, _| {
            cells
                .lock()
                .unwrap()
                .push(((u * 4.0) as u32, (v * 2.0) as u32));
            Color::ZERO
        });
        let mut cells = cells.into_inner().unwrap();
        cells.sort_unstable();
        let all: Vec<(u32, u32)> = (0..4).flat_map(|i| (0..2).map(move |j| (i, j))).collect();
        assert_eq!(cells, all);
    }

    #[test]
    fn non_finite_samples_are_left_out_and_counted() {
        let settings = RenderSettings::new(2, 2).jittered(8);
        let r = render(&settings, |u, _, s| {
            if uniform(&mut s.rng) < 0.5 {
                Color::splat(f64::NAN)
            } else {
                Color::splat(u)
            }
        });
        assert!(r.stats.non_finite > 0);
        assert!(r.image.pixels().iter().all(|c| c.is_finite()));
    }
}
