//! Beyond the book: the loop that runs a render, every row in parallel on a thread pool, with a
//! progress bar, interrupt polling and a line of statistics; each pixel's colour is chapter 6's
//! [`pixel_color`].
//!
//! Each pixel draws from its own generator, seeded from the image's seed and the pixel's index,
//! so the image does not depend on how rows are shared between threads.

use crate::book::image::Image;
use crate::book::random::pixel_rng;
use crate::book::sampling::{Sampler, Sampling, pixel_color};
use crate::book::vec3::Color;
use crate::plumbing::interrupt::Interrupt;
use crate::shards::shard::{Provenance, Shard, shard_seed};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::time::{Duration, Instant};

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
    /// The shard this render is, if it is one: its samples come from a stream of its own.
    pub shard: Option<Shard>,
    /// A flag that stops the render between samples when raised (by SIGINT, say).
    pub interrupt: Option<Interrupt>,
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
            shard: None,
            interrupt: None,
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

    /// The seed every pixel's generator derives from: the seed, or the shard's own stream.
    #[must_use]
    pub fn stream(&self) -> u64 {
        match self.shard {
            None => self.seed,
            Some(shard) => shard_seed(self.seed, shard.index),
        }
    }

    /// The image's width divided by its height.
    #[must_use]
    pub fn aspect(&self) -> f64 {
        f64::from(self.width) / f64::from(self.height)
    }

    /// What a `.pfm` of this render records of its sampling: none for the book's unsampled
    /// chapters.
    #[must_use]
    pub fn provenance(&self) -> Option<Provenance> {
        match self.sampling {
            Sampling::PixelCorner => None,
            Sampling::Jittered { samples } | Sampling::Stratified { samples } => Some(Provenance {
                samples: samples.into(),
                seed: Some(self.seed),
                shard: self.shard,
                streams: vec![self.stream()],
            }),
        }
    }

    /// The same settings as shard `shard`.
    #[must_use]
    pub fn shard(mut self, shard: Shard) -> RenderSettings {
        self.shard = Some(shard);
        self
    }

    /// The same settings with another thread count (0: one per core).
    #[must_use]
    pub fn threads(mut self, threads: usize) -> RenderSettings {
        self.threads = threads;
        self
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
    /// Whether the interrupt flag stopped the render early: its image is then incomplete.
    pub interrupted: bool,
}

impl RenderStats {
    /// Millions of rays per second of wall time.
    #[must_use]
    pub fn mrays_per_second(&self) -> f64 {
        self.rays as f64 / self.elapsed.as_secs_f64().max(1e-9) / 1e6
    }
}

/// A rendered image and what rendering it measured; check `stats.interrupted` before using it.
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
                let j = (ny - 1 - row) as u32;
                let counts = render_row(settings, j, out, &sample);
                progress.inc(1);
                counts
            })
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
    });
    let interrupted = settings
        .interrupt
        .as_ref()
        .is_some_and(Interrupt::is_raised);
    let stats = RenderStats {
        rays,
        non_finite,
        elapsed: start.elapsed(),
        interrupted,
    };
    progress.finish_and_clear();
    // An interrupted render's one line is the error its writer reports, not statistics.
    if settings.report && !interrupted {
        eprintln!("{}", stats_line(settings, &stats));
    }
    Rendered {
        image: Image::from_pixels(settings.width, settings.height, pixels),
        stats,
    }
}

/// Renders the book's unsampled images of chapters 1 to 5: `color(u, v)` at each pixel's
/// lower-left corner, u = i/nx and v = j/ny, tracing `rays_per_pixel` rays there (0 for the
/// first two chapters, which trace none; the count is for the statistics line).
pub fn render_corners<F, C>(settings: &RenderSettings, rays_per_pixel: u64, color: F) -> Rendered
where
    F: Fn(f64, f64) -> C + Sync,
    C: Into<Color>,
{
    render(settings, |u, v, sampler| {
        for _ in 0..rays_per_pixel {
            sampler.count_ray();
        }
        color(u, v).into()
    })
}

/// Renders row `j` (counted from the bottom) into `out`; returns (rays, non-finite samples).
fn render_row<F>(settings: &RenderSettings, j: u32, out: &mut [Color], sample: &F) -> (u64, u64)
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let (mut rays, mut non_finite) = (0, 0);
    let stream = settings.stream();
    let stopped = || {
        settings
            .interrupt
            .as_ref()
            .is_some_and(Interrupt::is_raised)
    };
    // Polled every sample, so even one pixel of millions of samples stops promptly: once the
    // flag is up, the pixel's remaining samples cost a draw each and trace nothing.
    let polled = |u: f64, v: f64, s: &mut Sampler| {
        if stopped() {
            Color::ZERO
        } else {
            sample(u, v, s)
        }
    };
    for (i, pixel) in (0..settings.width).zip(out.iter_mut()) {
        if stopped() {
            break;
        }
        let index = u64::from(j) * u64::from(settings.width) + u64::from(i);
        let mut sampler = Sampler::new(pixel_rng(stream, index));
        let size = (settings.width, settings.height);
        let p = pixel_color(i, j, size, settings.sampling, &mut sampler, polled);
        *pixel = p.color;
        rays += sampler.rays();
        non_finite += p.non_finite;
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
    if let Some(shard) = settings.shard {
        line.push_str(&format!(", shard {shard}"));
    }
    // Always said, so a clean render is seen to be clean.
    line.push_str(&format!(
        ", {} non-finite samples left out",
        stats.non_finite
    ));
    line
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::uniform;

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

    #[test]
    fn a_raised_interrupt_stops_the_render_before_it_samples() {
        let flag = Interrupt::new();
        let mut settings = RenderSettings::new(8, 4).jittered(1000);
        settings.interrupt = Some(flag.clone());
        flag.raise(crate::plumbing::interrupt::SIGINT);
        let r = render(&settings, |_, _, s| {
            s.count_ray();
            Color::ONE
        });
        assert!(r.stats.interrupted);
        assert_eq!(r.stats.rays, 0);
        settings.interrupt = Some(Interrupt::new());
        assert!(!render(&settings, |_, _, _| Color::ONE).stats.interrupted);
    }

    #[test]
    fn shards_sample_streams_of_their_own() {
        let base = RenderSettings::new(3, 2).jittered(4).seed(5);
        let noise = |s: &RenderSettings| render(s, |_, _, p| Color::splat(uniform(&mut p.rng)));
        let plain = noise(&base).image;
        let zero = noise(&base.clone().shard(Shard { index: 0, count: 2 })).image;
        let one = noise(&base.clone().shard(Shard { index: 1, count: 2 })).image;
        assert_ne!(plain.pixels(), zero.pixels());
        assert_ne!(zero.pixels(), one.pixels());
        let again = noise(&base.clone().shard(Shard { index: 1, count: 2 })).image;
        assert_eq!(one, again);
        let provenance = base
            .clone()
            .shard(Shard { index: 1, count: 2 })
            .provenance();
        let provenance = provenance.unwrap();
        assert_eq!((provenance.samples, provenance.seed), (4, Some(5)));
        assert_eq!(provenance.streams, vec![shard_seed(5, 1)]);
    }
}
