//! Beyond the book: the loop that runs a render, rows in parallel on a thread pool, with a
//! progress bar, interrupt polling and the statistics its `wrote` line reports; each pixel's
//! colour is chapter 6's [`pixel_color`].
//!
//! Each pixel draws from its own generator, seeded from the image's seed and the pixel's index,
//! so the image does not depend on how rows are shared between threads.

use crate::book::image::Image;
#[cfg(not(target_family = "wasm"))]
use crate::book::random::pixel_rng;
#[cfg(not(target_family = "wasm"))]
use crate::book::sampling::pixel_color;
use crate::book::sampling::{Sampler, Sampling};
use crate::book::vec3::Color;
use crate::plumbing::interrupt::Interrupt;
use crate::plumbing::passes::{Watch, render_passes};
#[cfg(not(target_family = "wasm"))]
use crate::plumbing::progress::{progress_bar, row_order};
use crate::shards::shard::{Provenance, Shard, shard_seed};
#[cfg(not(target_family = "wasm"))]
use rayon::iter::ParallelExtend;
#[cfg(not(target_family = "wasm"))]
use std::io::IsTerminal;
#[cfg(not(target_family = "wasm"))]
use std::sync::Mutex;
#[cfg(not(target_family = "wasm"))]
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;
#[cfg(not(target_family = "wasm"))]
use std::time::Instant;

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
    /// Whether to draw a progress bar (on a terminal only); `cli::Job::write` also prints its
    /// statistics line only if this is set.
    pub report: bool,
    /// The shard this render is, if it is one: its samples come from a stream of its own.
    pub shard: Option<Shard>,
    /// A flag that stops the render between samples when raised (by SIGINT, say).
    pub interrupt: Option<Interrupt>,
    /// Who watches the image converge: if set, the render runs in passes on this thread
    /// (see `passes`), as it always does in the browser.
    pub watch: Option<Watch>,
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
            watch: None,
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
            Sampling::Jittered { samples }
            | Sampling::Stratified { samples }
            | Sampling::Sobol { samples } => Some(Provenance {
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
/// With a watcher, or in the browser (which has neither threads nor a clock), it renders in
/// passes on this thread instead, the same image bit for bit, not polling the interrupt and
/// not timing itself. Panics if the thread pool cannot be built.
pub fn render<F>(settings: &RenderSettings, sample: F) -> Rendered
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
{
    #[cfg(target_family = "wasm")]
    return render_in_passes(settings, sample);
    #[cfg(not(target_family = "wasm"))]
    render_by_rows(settings, &sample, |j, out, stopped| {
        render_row(settings, j, out, &sample, stopped)
    })
}

/// Renders as [`render`] does, but on threads each row by `draw_row(j, out, stopped)`: row j
/// (counted from the bottom) into `out`, returning its rays and non-finite samples, and giving
/// up once `stopped()` is true. It must give every pixel the colour `sample` gives it, which
/// renders instead in passes (watched, or in the browser).
pub fn render_by_rows<F, R>(settings: &RenderSettings, sample: F, draw_row: R) -> Rendered
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
    R: Fn(u32, &mut [Color], &dyn Fn() -> bool) -> (u64, u64) + Sync,
{
    #[cfg(target_family = "wasm")]
    {
        drop(draw_row);
        render_in_passes(settings, sample)
    }
    #[cfg(not(target_family = "wasm"))]
    match settings.watch {
        Some(_) => render_in_passes(settings, sample),
        None => render_on_threads(settings, draw_row),
    }
}

/// Renders in passes (see `passes`): rays and non-finite samples counted, no time taken.
fn render_in_passes<F>(settings: &RenderSettings, sample: F) -> Rendered
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let size = (settings.width, settings.height);
    let stream = settings.stream();
    let passes = render_passes(
        size,
        settings.sampling,
        stream,
        settings.watch.as_ref(),
        sample,
    );
    Rendered {
        image: Image::from_pixels(settings.width, settings.height, passes.pixels),
        stats: RenderStats {
            rays: passes.rays,
            non_finite: passes.non_finite,
            ..RenderStats::default()
        },
    }
}

/// Renders rows in parallel on a thread pool of `settings.threads`.
#[cfg(not(target_family = "wasm"))]
fn render_on_threads<R>(settings: &RenderSettings, draw_row: R) -> Rendered
where
    R: Fn(u32, &mut [Color], &dyn Fn() -> bool) -> (u64, u64) + Sync,
{
    let (nx, ny) = (settings.width as usize, settings.height as usize);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.threads)
        .build()
        .expect("a rayon thread pool");
    let progress = progress_bar(
        settings.height,
        settings.report && std::io::stderr().is_terminal(),
    );
    let start = Instant::now();
    // Zeroed by the pool's threads together: alone, the first touch of the cover's 23 MB of
    // pixels took one thread 10 ms before any ray was traced.
    let mut pixels = Vec::with_capacity(nx * ny);
    pool.install(|| pixels.par_extend(rayon::iter::repeat_n(Color::ZERO, nx * ny)));
    // Each thread takes the next row of `order` until none is left: the rows done at any moment
    // spread over the image, so the bar's estimate holds (see `progress`). Each row is locked
    // once, by the one thread that renders it.
    let order = row_order(settings.height);
    let rows: Vec<Mutex<&mut [Color]>> = pixels.chunks_mut(nx).map(Mutex::new).collect();
    let next = AtomicUsize::new(0);
    let stopped = || {
        settings
            .interrupt
            .as_ref()
            .is_some_and(Interrupt::is_raised)
    };
    let counts = pool.broadcast(|_| {
        let mut counts = (0, 0);
        while let Some(&row) = order.get(next.fetch_add(1, Ordering::Relaxed)) {
            let mut out = rows[row as usize]
                .lock()
                .expect("a row no other thread holds");
            // Rows are stored top first; the book counts j from the bottom.
            let j = settings.height - 1 - row;
            let (rays, non_finite) = draw_row(j, &mut out, &stopped);
            counts = (counts.0 + rays, counts.1 + non_finite);
            progress.inc(1);
        }
        counts
    });
    drop(rows);
    let (rays, non_finite) = counts
        .into_iter()
        .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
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

/// Renders row `j` (counted from the bottom) into `out`, a pixel at a time, until `stopped()`;
/// returns (rays, non-finite samples).
#[cfg(not(target_family = "wasm"))]
fn render_row<F>(
    settings: &RenderSettings,
    j: u32,
    out: &mut [Color],
    sample: &F,
    stopped: &dyn Fn() -> bool,
) -> (u64, u64)
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let (mut rays, mut non_finite) = (0, 0);
    let stream = settings.stream();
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

/// The statistics of a finished render, as its `wrote` line ends (see `cli::Job::write`):
/// `1200x800, 10 spp, seed 0: 1.257 s, 25 249 932 rays, 20.08 Mrays/s`. Unsampled renders say
/// so instead of the samples and seed, renders that trace nothing leave out the rays, and the
/// non-finite samples left out are counted only if there are any.
#[must_use]
pub fn stats_line(settings: &RenderSettings, stats: &RenderStats) -> String {
    let mut line = format!("{}x{}", settings.width, settings.height);
    match settings.sampling {
        Sampling::PixelCorner => line.push_str(", one sample at each pixel's corner"),
        sampling => line.push_str(&format!(
            ", {} spp, seed {}",
            thousands(sampling.samples().into()),
            settings.seed
        )),
    }
    if let Some(shard) = settings.shard {
        line.push_str(&format!(", shard {shard}"));
    }
    line.push_str(&format!(": {:.3} s", stats.elapsed.as_secs_f64()));
    if stats.rays > 0 {
        line.push_str(&format!(
            ", {} rays, {:.2} Mrays/s",
            thousands(stats.rays),
            stats.mrays_per_second()
        ));
    }
    if stats.non_finite > 0 {
        line.push_str(&format!(
            ", {} non-finite samples left out",
            thousands(stats.non_finite)
        ));
    }
    line
}

/// A count with its digits in groups of three, `25 246 183`, so it reads at a glance.
#[must_use]
pub fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (k, d) in digits.chars().enumerate() {
        if k > 0 && (digits.len() - k).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(d);
    }
    out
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
    fn passes_give_the_image_rendered_at_once_and_show_it_converging() {
        // A sample whose draws and result depend on the stream, with NaNs to leave out.
        let noisy = |u: f64, v: f64, s: &mut Sampler| {
            s.count_ray();
            let x = uniform(&mut s.rng);
            if x < 0.1 {
                Color::splat(f64::NAN)
            } else {
                Color::new(u * x, v, x * x)
            }
        };
        for sampling in [
            Sampling::Jittered { samples: 7 },
            Sampling::Stratified { samples: 6 },
        ] {
            let at_once = RenderSettings {
                sampling,
                ..RenderSettings::new(5, 3).seed(9)
            };
            let shown = std::sync::Arc::new(Mutex::new(Vec::new()));
            let log = shown.clone();
            let watched = RenderSettings {
                watch: Some(Watch::new(move |p| {
                    log.lock()
                        .unwrap()
                        .push((p.samples, p.rows, p.finished(), p.image()));
                })),
                ..at_once.clone()
            };
            let a = render(&at_once, noisy);
            let b = render(&watched, noisy);
            assert_eq!(a.image, b.image);
            assert_eq!(
                (a.stats.rays, a.stats.non_finite),
                (b.stats.rays, b.stats.non_finite)
            );
            let shown = shown.lock().unwrap();
            // Every row of every pass, then the finished image once more.
            assert_eq!(shown.len(), sampling.samples() as usize * 3 + 1);
            assert_eq!(shown[0].0..shown[0].1, 0..1);
            let last = shown.last().unwrap();
            assert!(last.2 && last.3 == a.image);
            // The last pass's last row completes it; every earlier view is still converging.
            assert_eq!(shown[shown.len() - 2].3, a.image);
            assert!(shown.iter().rev().skip(2).all(|s| !s.2 && s.3 != a.image));
        }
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
