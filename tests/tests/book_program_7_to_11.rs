//! Chapters 7 to 12 converge to the image the book's own program converges to.
//!
//! The reference is an independent program in 32-bit floats with a drand48-style generator
//! (tests/reference/book_ch07_11.cc, compiled here), written from the book's formulas. Both
//! programs render each scene at a small size and many samples and report every pixel's mean and
//! the variance of its samples. Under the hypothesis that both estimate the same image, each
//! channel's difference divided by its standard error is about standard normal; every one of
//! them must stay below a threshold that all of them together cross by chance with probability
//! 1e-3 (Šidák's correction). The images are seeded, so the outcome is fixed, not flaky.

use ch12_cover::scene::Layout;
use common::book::camera::Camera;
use common::book::diffuse::{Diffuse, scattered};
use common::book::hittable::{HitRecord, HittableList};
use common::book::image::Image;
use common::book::material::{Material, Scatter};
use common::book::points::sphere_point;
use common::book::random::uniform;
use common::book::ray::Ray;
use common::book::sampling::{Sampler, Sampling};
use common::book::sphere::Sphere;
use common::book::trace::{MAX_DEPTH, Scattering, Tracer, ray_color};
use common::book::vec3::Color;
use common::plumbing::render::{RenderSettings, render};
use std::cell::Cell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use weekend_tests::compile_reference;

const WIDTH: u32 = 32;
const HEIGHT: u32 = 16;
/// Samples per pixel on each side: standard errors of about 0.005 in a typical channel.
const SAMPLES: u32 = 1024;
/// The chance that all the scenes together fail although both programs agree.
const FAMILY_ALPHA: f64 = 1e-3;
/// A floor on the standard error: the float32 rounding of the reference's mean (its values are
/// at most about 1, whose float32 spacing is 6e-8, summed over a handful of operations).
const ROUNDING: f64 = 1e-6;

/// The scenes, as the reference program names them.
const SCENES: [&str; 8] = ["7", "8", "9", "10-fov", "10-look-at", "10-zoom", "11", "12"];

/// Each pixel's mean colour and the unbiased variance of its samples, top row first.
struct Moments {
    mean: Vec<[f64; 3]>,
    variance: Vec<[f64; 3]>,
    samples: u32,
}

fn reference_program() -> &'static PathBuf {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| compile_reference("book_ch07_11", Path::new(env!("CARGO_TARGET_TMPDIR"))))
}

/// The reference program's moments of every scene, its runs made side by side.
fn book(scene: &str) -> &'static Moments {
    static RUNS: OnceLock<HashMap<&'static str, Moments>> = OnceLock::new();
    let runs = RUNS.get_or_init(|| {
        let children: Vec<_> = SCENES
            .iter()
            .map(|&scene| {
                let child = Command::new(reference_program())
                    .args([scene, &WIDTH.to_string(), &HEIGHT.to_string()])
                    .args([SAMPLES.to_string(), "1".into()])
                    .stdout(Stdio::piped())
                    .spawn()
                    .unwrap();
                (scene, child)
            })
            .collect();
        children
            .into_iter()
            .map(|(scene, child)| {
                let out = child.wait_with_output().unwrap();
                assert!(out.status.success(), "reference scene {scene}");
                (scene, parse(&out.stdout))
            })
            .collect()
    });
    &runs[scene]
}

fn parse(text: &[u8]) -> Moments {
    let (mut mean, mut variance) = (Vec::new(), Vec::new());
    for line in std::str::from_utf8(text).unwrap().lines() {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|w| w.parse().unwrap())
            .collect();
        assert_eq!(v.len(), 6, "a line of six numbers");
        mean.push([v[0], v[1], v[2]]);
        variance.push([v[3], v[4], v[5]]);
    }
    assert_eq!(mean.len(), (WIDTH * HEIGHT) as usize);
    Moments {
        mean,
        variance,
        samples: SAMPLES,
    }
}

fn settings() -> RenderSettings {
    RenderSettings::new(WIDTH, HEIGHT).jittered(SAMPLES).seed(1)
}

/// Our moments: the chapter's own image as the mean, and the same samples squared (the same
/// seed draws the same samples) for the variance. `sample` must be the chapter's sampling; the
/// caller checks it with [`assert_is_the_chapter`].
fn ours<F>(chapter: &Image, sample: F) -> Moments
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
{
    ours_with(chapter, sample, &settings())
}

/// [`ours`] with the chapter rendered at `settings` (the test's size and samples).
fn ours_with<F>(chapter: &Image, sample: F, settings: &RenderSettings) -> Moments
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
{
    let squares = render(settings, |u, v, s| {
        let c = sample(u, v, s);
        c.mul_elem(c)
    })
    .image;
    let n = f64::from(SAMPLES);
    let channels = |c: Color| [c.x, c.y, c.z];
    let mean: Vec<[f64; 3]> = chapter.pixels().iter().map(|&c| channels(c)).collect();
    let variance = mean
        .iter()
        .zip(squares.pixels())
        .map(|(m, &sq)| {
            let sq = channels(sq);
            [0, 1, 2].map(|k| ((sq[k] - m[k] * m[k]) * n / (n - 1.0)).max(0.0))
        })
        .collect();
    Moments {
        mean,
        variance,
        samples: SAMPLES,
    }
}

/// Checks on a few pixels that `sample` renders exactly what the chapter renders.
fn assert_is_the_chapter<F>(name: &str, chapter: impl Fn(&RenderSettings) -> Image, sample: F)
where
    F: Fn(f64, f64, &mut Sampler) -> Color + Sync,
{
    let small = RenderSettings::new(8, 4).jittered(16).seed(3);
    assert_eq!(
        render(&small, sample).image,
        chapter(&small),
        "{name}: the test's sampling is not the chapter's"
    );
}

type World = HittableList<Sphere<Material>>;

fn pinhole<'a>(
    camera: Camera,
    world: &'a World,
) -> impl Fn(f64, f64, &mut Sampler) -> Color + Sync + 'a {
    move |u, v, s| ray_color(&camera.get_ray(u, v), world, MAX_DEPTH, s)
}

fn through_lens<'a>(
    camera: Camera,
    world: &'a World,
) -> impl Fn(f64, f64, &mut Sampler) -> Color + Sync + 'a {
    move |u, v, s| {
        let ray = camera.get_ray_from_lens(u, v, s.lens_point());
        ray_color(&ray, world, MAX_DEPTH, s)
    }
}

/// Our moments of one of the reference program's scenes, with chapter 7's diffuse direction.
fn our_scene(scene: &str, diffuse: Diffuse) -> Moments {
    use ch10_camera::Scene;
    let s = settings();
    let aspect = f64::from(WIDTH) / f64::from(HEIGHT);
    let ch10 = |scene: Scene| {
        let world = ch10_camera::world(scene);
        let camera = ch10_camera::camera(scene, aspect);
        let chapter = |s: &RenderSettings| ch10_camera::render_camera(scene, s).image;
        assert_is_the_chapter("ch10", chapter, pinhole(camera, &world));
        ours(&chapter(&settings()), pinhole(camera, &world))
    };
    match scene {
        "7" => {
            let world = ch05_normals::world();
            let sample = |u, v, s: &mut Sampler| {
                let ray = Camera::AXIS_ALIGNED.get_ray(u, v);
                ch07_diffuse::trace_path(&ray, &world, diffuse, ch07_diffuse::T_MIN, &mut s.rng)
                    .color
            };
            let chapter = |s: &RenderSettings| ch07_diffuse::render_diffuse(diffuse, s, None).image;
            assert_is_the_chapter("ch07", chapter, sample);
            ours(&chapter(&s), sample)
        }
        "8" => {
            let world = ch08_metal::world();
            let chapter = |s: &RenderSettings| ch08_metal::render_metal(s, None).image;
            assert_is_the_chapter("ch08", chapter, pinhole(Camera::AXIS_ALIGNED, &world));
            ours(&chapter(&s), pinhole(Camera::AXIS_ALIGNED, &world))
        }
        "9" => {
            let world = ch09_dielectric::world();
            let chapter = |s: &RenderSettings| ch09_dielectric::render_dielectric(s, None).image;
            assert_is_the_chapter("ch09", chapter, pinhole(Camera::AXIS_ALIGNED, &world));
            ours(&chapter(&s), pinhole(Camera::AXIS_ALIGNED, &world))
        }
        "10-fov" => ch10(Scene::Fov),
        "10-look-at" => ch10(Scene::LookAt),
        "10-zoom" => ch10(Scene::Zoom),
        "11" => {
            let world = ch09_dielectric::world();
            let camera = ch11_defocus::camera(aspect);
            let chapter = |s: &RenderSettings| ch11_defocus::render_defocus(s, None).image;
            assert_is_the_chapter("ch11", chapter, through_lens(camera, &world));
            ours(&chapter(&s), through_lens(camera, &world))
        }
        "12" => {
            let world = ch12_cover::scene::world(Layout::Book);
            let camera = ch12_cover::camera(aspect);
            let chapter = |s: &RenderSettings| ch12_cover::render_cover(&world, s).image;
            assert_is_the_chapter("ch12", chapter, through_lens(camera, &world));
            ours(&chapter(&s), through_lens(camera, &world))
        }
        _ => unreachable!("no scene {scene}"),
    }
}

/// Each channel's difference in standard errors.
fn z_scores(a: &Moments, b: &Moments) -> Vec<f64> {
    let (na, nb) = (f64::from(a.samples), f64::from(b.samples));
    let mut z = Vec::new();
    for p in 0..a.mean.len() {
        for k in 0..3 {
            let var = a.variance[p][k] / na + b.variance[p][k] / nb + ROUNDING * ROUNDING;
            z.push((a.mean[p][k] - b.mean[p][k]) / var.sqrt());
        }
    }
    z
}

/// The |z| that `tests` independent standard normal scores all stay below with probability
/// 1 − `family` (Šidák), rounded up: it solves 2φ(z)/z = α for each test's α, and as
/// P(|Z| > z) < 2φ(z)/z (Mills' ratio) the true chance of a false failure is a little smaller.
fn sidak_threshold(tests: usize, family: f64) -> f64 {
    let each = -((-family).ln_1p() / tests as f64).exp_m1();
    let bound = |z: f64| 2.0 * (-z * z / 2.0).exp() / ((2.0 * std::f64::consts::PI).sqrt() * z);
    let (mut lo, mut hi) = (0.5, 40.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if bound(mid) > each {
            lo = mid
        } else {
            hi = mid
        }
    }
    hi
}

/// The largest |z| of a scene, and the mean z² over its channels that vary.
fn agreement(ours: &Moments, scene: &str) -> (f64, f64) {
    let z = z_scores(ours, book(scene));
    let max = z.iter().fold(0.0f64, |m, z| m.max(z.abs()));
    let varying: Vec<f64> = z.iter().copied().filter(|z| *z != 0.0).collect();
    let mean_square = varying.iter().map(|z| z * z).sum::<f64>() / varying.len() as f64;
    (max, mean_square)
}

#[test]
fn the_threshold_is_sidaks() {
    // Two-sided 5σ has α = 5.733e-7; the Mills bound puts the threshold just above 5.
    let z = sidak_threshold(1, 5.733e-7);
    assert!(z > 5.0 && z < 5.05, "{z}");
    // More tests need a higher threshold.
    assert!(sidak_threshold(1000, 1e-3) > sidak_threshold(10, 1e-3));
}

#[test]
fn chapters_7_to_11_converge_to_the_books_program() {
    let tests = SCENES.len() * (WIDTH * HEIGHT * 3) as usize;
    let threshold = sidak_threshold(tests, FAMILY_ALPHA);
    let mut failures = Vec::new();
    for scene in SCENES {
        let (max, mean_square) = agreement(&our_scene(scene, Diffuse::InBall), scene);
        eprintln!(
            "scene {scene}: largest |z| {max:.2} (threshold {threshold:.2}), mean z² {mean_square:.3}"
        );
        if max >= threshold {
            failures.push(format!("scene {scene}: |z| reaches {max:.2}"));
        }
        // The standard errors are right if z² averages about 1: far above, the test would be
        // too strict; far below, too lenient.
        if !(0.7..1.4).contains(&mean_square) {
            failures.push(format!(
                "scene {scene}: mean z² is {mean_square:.3}, not about 1"
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "differs from the book's program: {failures:?}"
    );
}

#[test]
fn the_comparison_is_sensitive() {
    let tests = SCENES.len() * (WIDTH * HEIGHT * 3) as usize;
    let threshold = sidak_threshold(tests, FAMILY_ALPHA);
    // The exact Lambertian is not the book's diffuse: chapter 7 with it must not pass.
    let (max, _) = agreement(&our_scene("7", Diffuse::Lambertian), "7");
    eprintln!("chapter 7 with the exact Lambertian: largest |z| {max:.2}");
    assert!(
        max > threshold,
        "Lambertian passes for the book's in-ball diffuse: |z| {max:.2}"
    );
    // Nor may chapter 9 with the listing's sharp gold sphere instead of the pictures' fuzz 0.3.
    let mut world = ch09_dielectric::world();
    world.objects[2].material = Material::metal(Color::new(0.8, 0.6, 0.2), 0.0);
    let chapter = ch09_dielectric::render_world(&world, &Tracer::BOOK, &settings()).image;
    let (max, _) = agreement(&ours(&chapter, pinhole(Camera::AXIS_ALIGNED, &world)), "9");
    eprintln!("chapter 9 with a sharp gold sphere: largest |z| {max:.2}");
    assert!(
        max > threshold,
        "fuzz 0 passes for the book's 0.3: |z| {max:.2}"
    );
    // Nor may a cover with another layout of the same kind of spheres: it looks alike, but it is
    // not the book's.
    let world = ch12_cover::scene::world(Layout::Seeded(1));
    let camera = ch12_cover::camera(f64::from(WIDTH) / f64::from(HEIGHT));
    let chapter = ch12_cover::render_cover(&world, &settings()).image;
    let (max, _) = agreement(&ours(&chapter, through_lens(camera, &world)), "12");
    eprintln!("the cover with another layout: largest |z| {max:.2}");
    assert!(
        max > threshold,
        "another layout passes for the book's cover: |z| {max:.2}"
    );
}

/// Chapter 9's glass and chapter 11's lens, rendered with `sampling` by the chapters (as
/// `--sampler` asks) and checked to be the test's own sampling.
fn spread_scene(scene: &str, sampling: Sampling) -> Moments {
    let mut s = settings();
    s.sampling = sampling;
    let aspect = f64::from(WIDTH) / f64::from(HEIGHT);
    let world = ch09_dielectric::world();
    if scene == "9" {
        let sample = pinhole(Camera::AXIS_ALIGNED, &world);
        let chapter = ch09_dielectric::render_dielectric(&s, None).image;
        assert_eq!(render(&s, &sample).image, chapter, "ch09 with {sampling:?}");
        ours_with(&chapter, sample, &s)
    } else {
        let sample = through_lens(ch11_defocus::camera(aspect), &world);
        let chapter = ch11_defocus::render_defocus(&s, None).image;
        assert_eq!(render(&s, &sample).image, chapter, "ch11 with {sampling:?}");
        ours_with(&chapter, sample, &s)
    }
}

#[test]
fn the_spread_samplers_converge_to_the_books_program() {
    // `--sampler stratified` and `sobol` move where a pixel's points, its lens points and its
    // first diffuse bounces fall, not what a pixel averages: the glass and the lens converge to the book's program as the
    // book's sampling does. Their samples are not independent, so a pixel's sample variance
    // overstates its mean's error: the largest |z| is held to the limit, mean z² is not.
    let cases = [("9", 0), ("11", 0), ("9", 1), ("11", 1)];
    let threshold = sidak_threshold(cases.len() * (WIDTH * HEIGHT * 3) as usize, FAMILY_ALPHA);
    for (scene, k) in cases {
        let sampling = [
            Sampling::Stratified { samples: SAMPLES },
            Sampling::Sobol { samples: SAMPLES },
        ][k];
        let (max, mean_square) = agreement(&spread_scene(scene, sampling), scene);
        eprintln!("scene {scene} {sampling:?}: largest |z| {max:.2}, mean z² {mean_square:.3}");
        assert!(
            max < threshold,
            "scene {scene} with {sampling:?}: |z| {max:.2}"
        );
    }
    // Its power, against the mistake a spread sampler invites: the lens point made from the
    // pixel point's own numbers (here the book's random ones, as their fractions of a pixel),
    // so that where in the pixel a ray starts decides where on the lens it leaves.
    let world = ch09_dielectric::world();
    let camera = ch11_defocus::camera(f64::from(WIDTH) / f64::from(HEIGHT));
    let reused = |u: f64, v: f64, s: &mut Sampler| {
        let (du, dv) = (
            (u * f64::from(WIDTH)).fract(),
            (v * f64::from(HEIGHT)).fract(),
        );
        let disk = common::book::points::concentric_disk(du, dv);
        ray_color(&camera.get_ray_from_lens(u, v, disk), &world, MAX_DEPTH, s)
    };
    let chapter = render(&settings(), reused).image;
    let (max, _) = agreement(&ours(&chapter, reused), "11");
    eprintln!("chapter 11, the lens point the pixel point's numbers: largest |z| {max:.2}");
    assert!(
        max > threshold,
        "a lens reusing the pixel's numbers passes: |z| {max:.2}"
    );
    // And the first bounce's direction made from the pixel point's numbers, so that where in
    // the pixel a ray starts decides where it bounces.
    let reused = |u: f64, v: f64, s: &mut Sampler| {
        let pixel = (
            (u * f64::from(WIDTH)).fract(),
            (v * f64::from(HEIGHT)).fract(),
        );
        let first = FirstBounceFrom(Cell::new(Some(pixel)));
        Tracer::BOOK.with_scattering(first).ray_color(
            &Camera::AXIS_ALIGNED.get_ray(u, v),
            &world,
            s,
        )
    };
    let chapter = render(&settings(), reused).image;
    let (max, _) = agreement(&ours(&chapter, reused), "9");
    eprintln!("chapter 9, the first bounce the pixel point's numbers: largest |z| {max:.2}");
    assert!(
        max > threshold,
        "a first bounce reusing the pixel's numbers passes: |z| {max:.2}"
    );
}

/// A mistaken rule for the power test: the first diffuse bounce's ball point made from the
/// pixel point's numbers, then the book's.
struct FirstBounceFrom(Cell<Option<(f64, f64)>>);

impl Scattering for FirstBounceFrom {
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        sampler: &mut Sampler,
    ) -> Option<Scatter> {
        if let Material::Lambertian { albedo, .. } = *rec.material
            && let Some((u, v)) = self.0.take()
        {
            let offset = uniform(&mut sampler.rng).cbrt() * sphere_point(u, v);
            let ray = Ray::new(rec.p, scattered(rec.normal, offset));
            return Some(Scatter {
                attenuation: albedo,
                ray,
            });
        }
        rec.material.scatter(ray, rec, &mut sampler.rng)
    }
}
