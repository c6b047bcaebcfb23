//! Beyond the book: a render in passes, one sample of every pixel a pass, on one thread, with a
//! watcher shown the image as it converges (the live book's canvas, which runs in the browser
//! where there are no threads).
//!
//! Each pixel keeps its own generator and running sum between passes and adds its samples in
//! the order chapter 6's `pixel_color` does, so the finished image is the same, bit for bit, as
//! the one rendered all at once.

use crate::book::image::Image;
use crate::book::random::pixel_rng;
use crate::book::sampling::{Mean, Sampler, Sampling};
use crate::book::vec3::Color;
use std::fmt;
use std::sync::Arc;

/// How far a render in passes has come, shown to its [`Watch`] after every row.
pub struct Progress<'a> {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Samples every pixel has (the rows above `rows` have one more).
    pub samples: u32,
    /// Rows, from the top, that have finished the current pass.
    pub rows: u32,
    /// Samples every pixel will have at the end.
    pub total: u32,
    pixels: &'a [Pixel],
}

impl Progress<'_> {
    /// Whether every pixel has all its samples.
    #[must_use]
    pub fn finished(&self) -> bool {
        self.samples == self.total
    }

    /// The image so far: each pixel's average over the samples it has.
    #[must_use]
    pub fn image(&self) -> Image {
        let pixels = self.pixels.iter().map(|p| p.mean.pixel().color).collect();
        Image::from_pixels(self.width, self.height, pixels)
    }
}

/// Whom a render in passes shows its progress (the canvas's painter); clones share it.
#[derive(Clone)]
pub struct Watch(Arc<dyn Fn(&Progress<'_>) + Send + Sync>);

impl Watch {
    /// A watcher calling `show` after every row of every pass, and once at the end.
    pub fn new(show: impl Fn(&Progress<'_>) + Send + Sync + 'static) -> Watch {
        Watch(Arc::new(show))
    }
}

impl fmt::Debug for Watch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Watch")
    }
}

impl PartialEq for Watch {
    /// Two watchers are equal when they are one.
    fn eq(&self, other: &Watch) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// One pixel between passes: its generator, and the mean of its samples so far.
struct Pixel {
    sampler: Sampler,
    mean: Mean,
}

/// What [`render_passes`] returns: the pixels top row first, the rays traced and the samples
/// left out as non-finite.
pub struct Passes {
    /// Each pixel's average, top row first.
    pub pixels: Vec<Color>,
    /// Rays traced.
    pub rays: u64,
    /// Samples that came out NaN or infinite.
    pub non_finite: u64,
}

/// Renders an nx × ny image in passes of one sample a pixel, drawing from the streams
/// `pixel_rng(stream, index)` as the all-at-once render does, and showing `watch` each row.
pub fn render_passes<F>(
    size: (u32, u32),
    sampling: Sampling,
    stream: u64,
    watch: Option<&Watch>,
    sample: F,
) -> Passes
where
    F: Fn(f64, f64, &mut Sampler) -> Color,
{
    let (width, height) = size;
    let (nx, ny) = (f64::from(width), f64::from(height));
    // Stored top row first, as the image is; the book's j counts from the bottom.
    let mut pixels: Vec<Pixel> = (0..height)
        .flat_map(|row| (0..width).map(move |i| (height - 1 - row, i)))
        .map(|(j, i)| Pixel {
            sampler: Sampler::new(pixel_rng(
                stream,
                u64::from(j) * u64::from(width) + u64::from(i),
            )),
            mean: Mean::default(),
        })
        .collect();
    let total = sampling.samples();
    let show = |pixels: &[Pixel], samples: u32, rows: u32| {
        if let Some(watch) = watch {
            (watch.0)(&Progress {
                width,
                height,
                samples,
                rows,
                total,
                pixels,
            });
        }
    };
    for s in 0..total {
        for row in 0..height {
            let j = height - 1 - row;
            let start = row as usize * width as usize;
            for (i, p) in (0..width).zip(&mut pixels[start..start + width as usize]) {
                let (du, dv) = sampling.offset(s, &mut p.sampler);
                let (u, v) = ((f64::from(i) + du) / nx, (f64::from(j) + dv) / ny);
                p.mean.add(sample(u, v, &mut p.sampler));
            }
            show(&pixels, s, row + 1);
        }
    }
    show(&pixels, total, 0);
    Passes {
        rays: pixels.iter().map(|p| p.sampler.rays()).sum(),
        non_finite: pixels.iter().map(|p| p.mean.pixel().non_finite).sum(),
        pixels: pixels.iter().map(|p| p.mean.pixel().color).collect(),
    }
}
