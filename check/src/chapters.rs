//! Beyond the book: the one adapter between the check and the chapters. It renders a scene as
//! the chapter does (its world, its camera, its tracer), or with one change a hypothesis names,
//! and returns each pixel's mean and the variance of its samples.
//!
//! The book's own rendering here is tested to equal the chapter's render function bit for bit
//! (`check/tests/all/adapter.rs`), so what the check expects is what the chapters draw.

use crate::scene::Scene;
use ch12_cover::scene::Layout;
use common::Bvh;
use common::book::acne::T_MIN;
use common::book::background::background;
use common::book::camera::{Camera, Lens};
use common::book::hittable::{HitRecord, Hittable, HittableList};
use common::book::material::{Material, Scatter};
use common::book::random::{PixelRng, pixel_rng, random_on_hemisphere};
use common::book::ray::Ray;
use common::book::sampling::{Sampler, Sampling, pixel_color};
use common::book::sphere::Sphere;
use common::book::trace::MAX_DEPTH;
use common::book::vec3::{Color, Point3};
use common::editions::methods::Methods;
use common::editions::picture::StageSampler;
use common::editions::stage::{self as later, Picture, Rand, Stage};
use common::museum::bug::Exhibit;
use common::plumbing::render::{RenderSettings, render};
use std::sync::atomic::{AtomicU64, Ordering};

/// How a diffuse bounce picks its direction, the book's way or a tutorial's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Bounce {
    /// The material's own (the book's point in the unit ball, unless an exhibit changes it).
    #[default]
    Material,
    /// A uniformly random direction in the hemisphere about the normal.
    Hemisphere,
}

/// One way of drawing a scene: the book's, or the book's with one change.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Variant {
    /// A bug-museum exhibit (the mistake, or the fix of a mistake the book makes).
    pub exhibit: Option<Exhibit>,
    /// The diffuse direction.
    pub bounce: Bounce,
    /// The sky computed from the ray's direction without `unit_vector`.
    pub raw_sky: bool,
    /// The camera sized for the other aspect: the image's for chapters 3 to 9 (whose view is
    /// fixed), the book's for chapters 10 to 12 (whose camera follows the image).
    pub other_aspect: bool,
    /// Chapter 8's centre sphere with the albedo its listing prints, not its pictures' pink.
    pub listed_albedo: bool,
    /// A later edition's diffuse image with this reflectance, in per cent, instead of its own
    /// (the strips of v4's gamut composites).
    pub reflectance: Option<u8>,
    /// A later edition's image with the camera of this aspect, not its text's (v3's program
    /// sets 16:9 for the cover its text draws at 3:2).
    pub aspect: Option<(u32, u32)>,
    /// A later edition's image drawn with these methods instead of its own.
    pub methods: Option<Methods>,
    /// A later edition's image rendered smaller than the picture (the coarse look at which
    /// scene it is): the picture's size, whose pixels the edition's rays are counted on.
    pub counted: Option<(u32, u32)>,
    /// With `counted`, only the picture's columns `x0..x0 + n` are rendered (a strip of a
    /// composite), `(x0, n)`.
    pub columns: Option<(u32, u32)>,
    /// A later edition's cover with its small spheres drawn by this C library's `rand()`
    /// (the published pictures' were Microsoft's).
    pub layout: Option<Rand>,
    /// A v4 image with the spheres of v4's `dev` branch, where they differ (`later::dev_world`).
    pub dev: Option<later::Dev>,
}

/// Each pixel's mean linear colour and the unbiased variance of its samples, top row first.
#[derive(Clone, Debug, PartialEq)]
pub struct Moments {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Mean colour of each pixel.
    pub mean: Vec<[f64; 3]>,
    /// Variance of one sample of each pixel (0 for the unsampled chapters), made robust
    /// against rare paths our samples missed (see `regularise`): for the uncertainty.
    pub variance: Vec<[f64; 3]>,
    /// The plain sample variance: for the mean level, which the robust one would bias.
    pub raw_variance: Vec<[f64; 3]>,
    /// Samples per pixel behind the means (1 for the unsampled chapters).
    pub samples: u32,
    /// The levels measured in groups of the learner's count, if asked for (see [`Grouping`]).
    pub grouped: Option<Grouped>,
}

/// How to measure the learner's levels directly: our samples of each pixel taken in
/// consecutive groups of the learner's count, each group's mean colour written as a level.
#[derive(Clone, Copy)]
pub struct Grouping<'a> {
    /// The learner's samples per pixel.
    pub samples: u32,
    /// The level the learner's program writes for a mean colour channel.
    pub level: &'a (dyn Fn(f64) -> f64 + Sync),
}

/// Each pixel's mean level over its groups: the learner's expected level measured, whatever
/// the distribution of its samples (a normal model misjudges the rare bright paths of glass at
/// a few samples, and a block of them adds the error up).
#[derive(Clone, Debug, PartialEq)]
pub struct Grouped {
    /// The learner's samples per pixel the groups were of.
    pub samples: u32,
    /// How many groups each pixel had.
    pub groups: u32,
    /// Each pixel's mean level over its groups.
    pub mean: Vec<[f64; 3]>,
}

/// The book's settings for rendering `scene` at `width` × `height` with `samples` samples per
/// pixel (ignored by chapters 1 to 5, which sample each pixel corner once) and `seed`.
#[must_use]
pub fn settings(scene: Scene, width: u32, height: u32, samples: u32, seed: u64) -> RenderSettings {
    let s = RenderSettings::new(width, height).seed(seed);
    match scene.book_samples() {
        None => s,
        Some(_) => s.jittered(samples.max(1)),
    }
}

/// Renders `scene` the way `variant` says, with `settings`, recording every sample's square too.
#[must_use]
pub fn moments(scene: Scene, variant: Variant, settings: &RenderSettings) -> Moments {
    moments_grouped(scene, variant, settings, None)
}

/// A running sum kept in an atomic's bits: each pixel's samples are drawn on one thread, so a
/// plain load and store add without a race.
fn add(cell: &AtomicU64, x: f64) {
    let b = cell.load(Ordering::Relaxed);
    cell.store((f64::from_bits(b) + x).to_bits(), Ordering::Relaxed);
}

fn get(cell: &AtomicU64) -> f64 {
    f64::from_bits(cell.load(Ordering::Relaxed))
}

/// As [`moments`], and with `grouping` the learner's levels measured in groups of their count.
#[must_use]
pub fn moments_grouped(
    scene: Scene,
    variant: Variant,
    settings: &RenderSettings,
    grouping: Option<Grouping<'_>>,
) -> Moments {
    let (w, h) = (settings.width as usize, settings.height as usize);
    let squares: Vec<[AtomicU64; 3]> = (0..w * h).map(|_| Default::default()).collect();
    // Per pixel: the open group's sums and sample count, and the sums of its groups' levels.
    let cells = if grouping.is_some() { w * h } else { 0 };
    let groups: Vec<[AtomicU64; 7]> = (0..cells).map(|_| Default::default()).collect();
    let sample = sampler(scene, variant, settings);
    let rendered = render(settings, |u, v, s| {
        let c = sample.color(u, v, s);
        // The pixel is the one (u, v) fall in; its samples are all drawn on one thread.
        let i = ((u * w as f64) as usize).min(w - 1);
        let j = ((v * h as f64) as usize).min(h - 1);
        let here = (h - 1 - j) * w + i;
        if c.is_finite() {
            let cell = &squares[here];
            for (k, x) in [c.x, c.y, c.z].into_iter().enumerate() {
                add(&cell[k], x * x);
            }
        }
        if let Some(g) = grouping {
            let cell = &groups[here];
            let c = if c.is_finite() { c } else { Color::default() };
            for (k, x) in [c.x, c.y, c.z].into_iter().enumerate() {
                add(&cell[k], x);
            }
            add(&cell[3], 1.0);
            if get(&cell[3]) == f64::from(g.samples) {
                let n = f64::from(g.samples);
                for k in 0..3 {
                    add(&cell[4 + k], (g.level)(get(&cell[k]) / n));
                    cell[k].store(0, Ordering::Relaxed);
                }
                cell[3].store(0, Ordering::Relaxed);
            }
        }
        count(s);
        c
    });
    let n = f64::from(settings.sampling.samples());
    let mean: Vec<[f64; 3]> = rendered
        .image
        .pixels()
        .iter()
        .map(|c| [c.x, c.y, c.z])
        .collect();
    let raw: Vec<[f64; 3]> = mean
        .iter()
        .zip(&squares)
        .map(|(m, sq)| {
            [0, 1, 2].map(|k| {
                if n < 2.0 {
                    return 0.0;
                }
                let s = f64::from_bits(sq[k].load(Ordering::Relaxed));
                ((s - n * m[k] * m[k]) / (n - 1.0)).max(0.0)
            })
        })
        .collect();
    let variance = if n < 2.0 {
        raw.clone()
    } else {
        regularise(&mean, &raw, w, h, n)
    };
    Moments {
        width: settings.width,
        height: settings.height,
        mean,
        variance,
        raw_variance: raw,
        samples: settings.sampling.samples(),
        grouped: grouping.map(|g| {
            let k = settings.sampling.samples() / g.samples.max(1);
            Grouped {
                samples: g.samples,
                groups: k,
                mean: groups
                    .iter()
                    .map(|c| [4, 5, 6].map(|i| get(&c[i]) / f64::from(k.max(1))))
                    .collect(),
            }
        }),
    }
}

/// The levels a learner's program writes at each of `pixels` ((i, j), j from the bottom, of
/// an image of `settings`' size), drawn afresh `groups` times a pixel: each from a group of
/// `grouping.samples` samples, as a learner's pixel is made, from the stream of `settings`' seed.
/// Per pixel and channel, the `groups` levels in the order drawn.
#[must_use]
pub fn pixel_levels(
    scene: Scene,
    variant: Variant,
    settings: &RenderSettings,
    pixels: &[(u32, u32)],
    grouping: Grouping<'_>,
    groups: u32,
) -> Vec<[Vec<f64>; 3]> {
    use rayon::prelude::*;
    let n = grouping.samples.max(1);
    let sampling = Sampling::Jittered {
        samples: n * groups,
    };
    let sample = sampler(scene, variant, settings);
    let size = (settings.width, settings.height);
    pixels
        .par_iter()
        .map(|&(i, j)| {
            let index = u64::from(j) * u64::from(settings.width) + u64::from(i);
            let mut s = Sampler::new(pixel_rng(settings.stream(), index));
            // The book's pixel loop draws the samples; each group of n is written as a level.
            let drawn = std::cell::RefCell::new((<[Vec<f64>; 3]>::default(), [0.0; 3], 0));
            pixel_color(i, j, size, sampling, &mut s, |u, v, s| {
                let c = sample.color(u, v, s);
                // A non-finite sample counts as black, as in the grouped render.
                let finite = if c.is_finite() { c } else { Color::default() };
                let (levels, sum, count) = &mut *drawn.borrow_mut();
                for (total, x) in sum.iter_mut().zip([finite.x, finite.y, finite.z]) {
                    *total += x;
                }
                *count += 1;
                if *count % n == 0 {
                    for (l, total) in levels.iter_mut().zip(sum.iter_mut()) {
                        l.push((grouping.level)(*total / f64::from(n)));
                        *total = 0.0;
                    }
                }
                c
            });
            drawn.into_inner().0
        })
        .collect()
}

/// Each pixel's variance, made robust against what `samples` samples may not have seen.
///
/// A pixel whose samples all missed a rare bright path (the sky through a glass rim, a caustic)
/// would otherwise claim little or no noise, and one such path in the learner's pixel would look
/// impossible. So each variance is at least the mean of its 3 × 3 neighbourhood's, and at least
/// Δ²/samples, where Δ² is the largest spread seen within 3 pixels (a neighbour's variance plus
/// its squared difference in mean): a path of that contrast, with a chance of 1/samples that
/// ours missed.
fn regularise(
    mean: &[[f64; 3]],
    raw: &[[f64; 3]],
    w: usize,
    h: usize,
    samples: f64,
) -> Vec<[f64; 3]> {
    let mut out = raw.to_vec();
    for y in 0..h {
        for x in 0..w {
            let here = y * w + x;
            let (mut sum, mut n, mut spread) = ([0.0; 3], 0.0, [0.0f64; 3]);
            for ny in y.saturating_sub(3)..(y + 4).min(h) {
                for nx in x.saturating_sub(3)..(x + 4).min(w) {
                    let q = ny * w + nx;
                    for k in 0..3 {
                        let d = mean[q][k] - mean[here][k];
                        spread[k] = spread[k].max(raw[q][k] + d * d);
                        if ny.abs_diff(y) <= 1 && nx.abs_diff(x) <= 1 {
                            sum[k] += raw[q][k];
                        }
                    }
                    if ny.abs_diff(y) <= 1 && nx.abs_diff(x) <= 1 {
                        n += 1.0;
                    }
                }
            }
            for k in 0..3 {
                out[here][k] = raw[here][k].max(sum[k] / n).max(spread[k] / samples);
            }
        }
    }
    out
}

fn count(s: &mut Sampler) {
    s.count_ray();
}

/// What the chapters' scenes are made of, for the sampler.
enum World {
    None,
    List(HittableList<Sphere<Material>>),
    Tree(Bvh<Material>),
}

/// Everything one sample of a scene needs.
struct SceneSampler {
    scene: Scene,
    variant: Variant,
    camera: Camera,
    world: World,
    normals: HittableList<Sphere>,
    /// A later edition's image, drawn by the editions' own sampler.
    later: Option<StageSampler>,
}

fn sampler(scene: Scene, variant: Variant, settings: &RenderSettings) -> SceneSampler {
    let image_aspect = f64::from(settings.width) / f64::from(settings.height);
    let (bw, bh) = scene.book_size();
    let book_aspect = f64::from(bw) / f64::from(bh);
    let aspect = if variant.other_aspect {
        book_aspect
    } else {
        image_aspect
    };
    let later = scene.stage().map(|stage| {
        let stage = &Stage {
            aspect: variant.aspect.unwrap_or(stage.aspect),
            ..*stage
        };
        let methods = variant.methods.unwrap_or(stage.methods);
        let (w, h) = variant.counted.unwrap_or((settings.width, settings.height));
        let own = stage.camera_aspect(w, h);
        // The other aspect: v3's (fixed) viewport fitted to the image, v4's to the text's.
        let aspect = match (variant.other_aspect, scene.fixed_view()) {
            (false, _) => own,
            (true, true) => image_aspect,
            (true, false) => book_aspect,
        };
        let stage = match (variant.reflectance, variant.layout, stage.picture) {
            (Some(r), _, Picture::Traced(later::World::Diffuse(_))) => Stage {
                picture: Picture::Traced(later::World::Diffuse(f64::from(r) / 100.0)),
                ..*stage
            },
            (_, Some(rand), Picture::Traced(later::World::Cover(_))) => Stage {
                picture: Picture::Traced(later::World::Cover(rand)),
                ..*stage
            },
            _ => *stage,
        };
        let stage = match variant.dev.and_then(|dev| later::dev_world(&stage, dev)) {
            Some(world) => Stage {
                picture: Picture::Traced(world),
                ..stage
            },
            None => stage,
        };
        StageSampler::with_camera_aspect(&stage, methods, w, h, aspect)
    });
    let camera = match scene {
        _ if scene.fixed_view() && variant.other_aspect => Camera::with_fov(90.0, image_aspect),
        Scene::Ch10Fov => ch10_camera::camera(ch10_camera::Scene::Fov, aspect),
        Scene::Ch10LookAt => ch10_camera::camera(ch10_camera::Scene::LookAt, aspect),
        Scene::Ch10Zoom => ch10_camera::camera(ch10_camera::Scene::Zoom, aspect),
        Scene::Ch11 => ch11_defocus::camera(aspect),
        Scene::Ch12 => ch12_cover::camera(aspect),
        _ => Camera::AXIS_ALIGNED,
    };
    let world = match scene {
        Scene::Ch07 => World::List(grey(&ch05_normals::world())),
        Scene::Ch08 if variant.listed_albedo => {
            let mut world = ch08_metal::world();
            world.objects[0].material = Material::lambertian(ch08_metal::LISTED_ALBEDO);
            World::List(world)
        }
        Scene::Ch08 => World::List(ch08_metal::world()),
        Scene::Ch09 | Scene::Ch11 => World::List(ch09_dielectric::world()),
        Scene::Ch10Fov => World::List(ch10_camera::world(ch10_camera::Scene::Fov)),
        Scene::Ch10LookAt | Scene::Ch10Zoom => World::List(ch09_dielectric::world()),
        Scene::Ch12 => World::Tree(Bvh::from(ch12_cover::scene::world(Layout::Book))),
        _ => World::None,
    };
    SceneSampler {
        scene,
        variant,
        camera,
        world,
        normals: ch05_normals::world(),
        later,
    }
}

/// Chapter 7's spheres as matte surfaces keeping [`ch07_diffuse::REFLECTANCE`] of the light.
fn grey(spheres: &HittableList<Sphere>) -> HittableList<Sphere<Material>> {
    let mut world = HittableList::new();
    for s in &spheres.objects {
        let albedo = Color::splat(ch07_diffuse::REFLECTANCE);
        world.add(Sphere::with_material(
            s.center,
            s.radius,
            Material::lambertian(albedo),
        ));
    }
    world
}

impl SceneSampler {
    fn sky(&self, ray: &Ray) -> Color {
        if self.variant.raw_sky {
            let t = 0.5 * (ray.direction.y + 1.0);
            (1.0 - t) * Color::ONE + t * Color::new(0.5, 0.7, 1.0)
        } else {
            background(ray)
        }
    }

    fn color(&self, u: f64, v: f64, sampler: &mut Sampler) -> Color {
        if let Some(later) = &self.later {
            let u = match (self.variant.columns, self.variant.counted) {
                (Some((x0, n)), Some((w, _))) => (f64::from(x0) + u * f64::from(n)) / f64::from(w),
                _ => u,
            };
            return later.color(u, v, sampler);
        }
        let ray = || self.camera.get_ray(u, v);
        match self.scene {
            Scene::Ch01 => {
                let [r, g, b] = ch01_output_image::gradient(u, v, 1.0, 1.0);
                Color::new(r, g, b)
            }
            Scene::Ch02 => ch02_vec3::gradient(u, v),
            Scene::Ch03 => self.sky(&ray()),
            Scene::Ch04 => {
                let ray = ray();
                if ch04_sphere::hit_sphere(Point3::new(0.0, 0.0, -1.0), 0.5, &ray) {
                    Color::new(1.0, 0.0, 0.0)
                } else {
                    self.sky(&ray)
                }
            }
            Scene::Ch05Single => {
                let ray = ray();
                let center = Point3::new(0.0, 0.0, -1.0);
                match ch05_normals::hit_sphere(center, 0.5, &ray) {
                    Some(t) if t > 0.0 => {
                        ch05_normals::normal_color((ray.at(t) - center).normalize())
                    }
                    _ => self.sky(&ray),
                }
            }
            Scene::Ch05World | Scene::Ch06 => {
                let ray = ray();
                match self.normals.hit(&ray, 0.0, f64::INFINITY) {
                    Some(rec) => ch05_normals::normal_color(rec.normal),
                    None => self.sky(&ray),
                }
            }
            _ => {
                let ray = if self.scene.has_lens() {
                    self.variant.exhibit.ray(&self.camera, u, v, sampler)
                } else {
                    ray()
                };
                let rng = &mut sampler.rng;
                let depth = if self.scene == Scene::Ch07 {
                    ch07_diffuse::MAX_BOUNCES
                } else {
                    MAX_DEPTH
                };
                match &self.world {
                    World::List(w) => self.trace(&ray, w, depth, rng),
                    World::Tree(w) => self.trace(&ray, w, depth, rng),
                    World::None => Color::ZERO,
                }
            }
        }
    }

    /// The book's path tracer (chapter 8's loop), with the variant's bounce, margin and sky.
    fn trace<H>(&self, ray: &Ray, world: &H, max_depth: u32, rng: &mut PixelRng) -> Color
    where
        H: Hittable<Material = Material> + ?Sized,
    {
        let t_min = self.variant.exhibit.map_or(T_MIN, Exhibit::t_min);
        let mut ray = *ray;
        let mut throughput = Color::ONE;
        for depth in 0..=max_depth {
            let Some(rec) = world.hit(&ray, t_min, f64::INFINITY) else {
                return throughput.mul_elem(self.sky(&ray));
            };
            if depth == max_depth {
                break;
            }
            let Some(scatter) = self.scatter(&ray, &rec, rng) else {
                return Color::ZERO;
            };
            throughput = throughput.mul_elem(scatter.attenuation);
            ray = scatter.ray;
        }
        Color::ZERO
    }

    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, Material>,
        rng: &mut PixelRng,
    ) -> Option<Scatter> {
        if let (Bounce::Hemisphere, Material::Lambertian { albedo, .. }) =
            (self.variant.bounce, rec.material)
        {
            return Some(Scatter {
                attenuation: *albedo,
                ray: Ray::new(rec.p, random_on_hemisphere(rec.normal, rng)),
            });
        }
        match self.variant.exhibit {
            Some(exhibit) => exhibit.scatter(rec.material, ray, rec, rng),
            None => rec.material.scatter(ray, rec, rng),
        }
    }
}
