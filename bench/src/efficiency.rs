//! Chapter 12 (beyond the book): accuracy for the time against the author's own program. The
//! cover at 300x200, 64 spp, his program's and ours with each sampler, scored by RMSE·√time
//! against his program's converged picture (1024 spp), its own noise subtracted: the error a
//! program reaches for the time it takes. The ratio of two scores is how much sooner one reaches
//! the other's accuracy, squared.

use crate::author::AuthorProgram;
use crate::cache;
use crate::measure::rmse;
use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, render_with};
use common::book::image::{Image, to_byte};
use common::book::vec3::Color;
use common::plumbing::cli::SamplerArg;
use common::plumbing::render::RenderSettings;

/// The measured renders' size and samples per pixel.
pub const SIZE: (u32, u32) = (300, 200);
/// Samples per pixel of the measured renders.
pub const SAMPLES: u32 = 64;
/// Samples per pixel of each of his two converged pictures.
pub const REFERENCE_SAMPLES: u32 = 1024;
/// Rounds, in turn; each round's renders take the round's seed.
pub const ROUNDS: u32 = 3;

/// One program's score.
#[derive(Clone, Debug)]
pub struct Score {
    /// Which program, which sampler, how many threads.
    pub name: String,
    /// RMSE against his converged picture, its noise subtracted, over the rounds' renders.
    pub rmse: f64,
    /// The fastest round's wall seconds.
    pub seconds: f64,
}

impl Score {
    /// RMSE·√seconds: lower is better.
    #[must_use]
    pub fn efficiency(&self) -> f64 {
        self.rmse * self.seconds.sqrt()
    }
}

/// His picture's form of ours: gamma 2 and `int(255.99·c)`, as values in [0, 1], so that both
/// programs are measured on what they write.
#[must_use]
pub fn as_written(image: &Image) -> Image {
    let byte = |c: f64| f64::from(to_byte(c.sqrt())) / 255.0;
    let pixels = image
        .pixels()
        .iter()
        .map(|c| Color::new(byte(c.x), byte(c.y), byte(c.z)))
        .collect();
    Image::from_pixels(image.width(), image.height(), pixels)
}

/// His two converged pictures (seeds 1 and 2), from the cache in target/weekend-bench/ or
/// rendered now, side by side (about 5 minutes on 2 cores).
fn references(author: &AuthorProgram) -> Result<[Image; 2], String> {
    let (w, h) = SIZE;
    let one = |seed: u32| {
        let name = format!("author-cover-{w}x{h}-{REFERENCE_SAMPLES}spp-seed{seed}.f64");
        cache::try_cached(&name, w, h, || {
            eprintln!(
                "rendering the author's cover at {w}x{h}, {REFERENCE_SAMPLES} spp, seed {seed} ..."
            );
            author.render(w, h, REFERENCE_SAMPLES, seed).map(|(i, _)| i)
        })
    };
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| one(1));
        let b = one(2);
        (a.join().expect("the render's thread"), b)
    });
    Ok([a?, b?])
}

/// The scores of his program and of ours with each sampler on 2 threads and 1, measured in
/// [`ROUNDS`] rounds that take turns, and the RMS noise of his converged reference that was
/// subtracted.
pub fn measure(author: &AuthorProgram) -> Result<(Vec<Score>, f64), String> {
    let (w, h) = SIZE;
    let [a, b] = references(author)?;
    // Two independent pictures: their mean squared difference is twice each one's noise, and
    // their average, the reference, has half of that.
    let noise = rmse(&a, &b).powi(2) / 4.0;
    let mean = Image::from_pixels(
        w,
        h,
        a.pixels()
            .iter()
            .zip(b.pixels())
            .map(|(p, q)| (*p + *q) / 2.0)
            .collect(),
    );
    let list = world_on_grid(Layout::Book, BOOK_GRID);
    let ours: Vec<(SamplerArg, usize)> = [
        SamplerArg::Random,
        SamplerArg::Stratified,
        SamplerArg::Sobol,
    ]
    .into_iter()
    .flat_map(|s| [(s, 0), (s, 1)])
    .collect();
    // Per program: the sum of squared errors over the rounds, and the fastest time.
    let mut tally = vec![(0.0, f64::INFINITY); 1 + ours.len()];
    for round in 0..ROUNDS {
        let seed = 3 + round;
        eprintln!("round {} of {ROUNDS}: the author's program ...", round + 1);
        let (image, seconds) = author.render(w, h, SAMPLES, seed)?;
        tally[0].0 += rmse(&image, &mean).powi(2);
        tally[0].1 = tally[0].1.min(seconds);
        for (k, &(sampler, threads)) in ours.iter().enumerate() {
            let mut settings = RenderSettings::new(w, h)
                .seed(u64::from(seed))
                .threads(threads);
            settings.sampling = sampler.sampling(SAMPLES);
            let r = render_with(list.clone(), Accel::Bvh, &settings);
            tally[k + 1].0 += rmse(&as_written(&r.image), &mean).powi(2);
            tally[k + 1].1 = tally[k + 1].1.min(r.stats.elapsed.as_secs_f64());
        }
    }
    let names = std::iter::once("the author's program, 1 thread".to_string()).chain(
        ours.iter().map(|(s, t)| {
            let threads = if *t == 0 { "2 threads" } else { "1 thread" };
            format!("ours, {}, {threads}", s.name())
        }),
    );
    let scores = names
        .zip(tally)
        .map(|(name, (squares, seconds))| Score {
            name,
            rmse: (squares / f64::from(ROUNDS) - noise).max(0.0).sqrt(),
            seconds,
        })
        .collect();
    Ok((scores, noise.sqrt()))
}

/// Prints the scores as a table, each against his program's.
pub fn print(scores: &[Score], noise: f64) {
    let (w, h) = SIZE;
    println!(
        "\naccuracy for the time against the author's program: cover {w}x{h}, {SAMPLES} spp, \
         RMSE of what each writes (gamma 2, 8 bits, in [0, 1]) against his {REFERENCE_SAMPLES}-spp \
         picture (two averaged; their RMS noise {noise:.5} subtracted), over {ROUNDS} rounds in \
         turn, fastest time:"
    );
    let his = scores[0].efficiency();
    for s in scores {
        println!(
            "  {:<34} RMSE {:.5}  {:>7.3} s  RMSE·√s {:.5}  {:>5.1}x his",
            s.name,
            s.rmse,
            s.seconds,
            s.efficiency(),
            his / s.efficiency()
        );
    }
}
