//! `cargo bench -p weekend-bench --features divan`: the sphere hit, BVH traversal, each
//! material's scatter, the cover at a small size, and `dyn` against `enum` dispatch.

use ch12_cover::scene::{Layout, world};
use ch12_cover::{Accel, render_cover, render_with};
use common::accel::bvh::Bvh;
use common::accel::tiles::Tiles;
use common::book::camera::Camera;
use common::book::diffuse::Diffuse;
use common::book::hittable::{HitRecord, Hittable};
use common::book::material::{Material, Reflectance};
use common::book::random::{PixelRng, pixel_rng, random_unit_vector, uniform};
use common::book::ray::Ray;
use common::book::sampling::Sampler;
use common::book::sphere::Sphere;
use common::book::trace::Tracer;
use common::book::vec3::{Color, Vec3};
use common::plumbing::render::{RenderSettings, render};
use divan::counter::ItemsCount;
use divan::{Bencher, black_box};
use weekend_bench::dispatch::{boxed_both, boxed_hittables, boxed_materials, render_cover_plain};

fn main() {
    divan::main();
}

/// Rays per batch in the per-ray benchmarks.
const RAYS: usize = 1024;

/// A camera ray and the pixel (i, j) it was drawn through.
type PixelRay = ((u32, u32), Ray);

/// Camera rays of the cover at 1200 × 800, drawn once, each with its pixel.
fn cover_rays() -> Vec<PixelRay> {
    let camera = ch12_cover::camera(1.5);
    let mut rng = pixel_rng(1, 2);
    (0..RAYS)
        .map(|_| {
            let (i, j) = (
                (uniform(&mut rng) * 1200.0) as u32,
                (uniform(&mut rng) * 800.0) as u32,
            );
            let (u, v) = (
                f64::from(i) + uniform(&mut rng),
                f64::from(j) + uniform(&mut rng),
            );
            let ray = camera.get_ray_through_lens(u / 1200.0, v / 800.0, &mut rng);
            ((i, j), ray)
        })
        .collect()
}

#[divan::bench]
fn sphere_hit(bencher: Bencher) {
    let sphere = Sphere::new(Vec3::new(0.0, 0.0, -1.0), 0.5);
    let mut rng = pixel_rng(3, 4);
    // Half hit, half miss: directions spread over a cone around the sphere.
    let rays: Vec<Ray> = (0..RAYS)
        .map(|_| {
            Ray::new(
                Vec3::ZERO,
                Vec3::new(0.0, 0.0, -1.0) + 0.6 * random_unit_vector(&mut rng),
            )
        })
        .collect();
    bencher.counter(ItemsCount::new(RAYS)).bench_local(|| {
        rays.iter()
            .filter(|r| black_box(&sphere).hit(r, 0.001, f64::INFINITY).is_some())
            .count()
    });
}

/// A camera ray through the list, the tree, or its tile's spheres (`accel::tiles`, the tiles
/// gathered before timing).
#[divan::bench(args = ["list", "bvh", "tiles"])]
fn cover_camera_rays(bencher: Bencher, accel: &str) {
    let list = world(Layout::Book);
    let rays = cover_rays();
    let count = |w: &dyn Fn(&PixelRay) -> bool| rays.iter().filter(|r| w(r)).count();
    let bvh = Bvh::from(list.clone());
    let camera = ch12_cover::camera(1.5);
    let tiles = Tiles::new(&bvh, &camera, (1200, 800));
    let bench = bencher.counter(ItemsCount::new(RAYS));
    match accel {
        "list" => bench.bench_local(|| {
            count(&|(_, r)| black_box(&list).hit(r, 0.001, f64::INFINITY).is_some())
        }),
        "bvh" => bench.bench_local(|| {
            count(&|(_, r)| black_box(&bvh).hit(r, 0.001, f64::INFINITY).is_some())
        }),
        _ => {
            // Gather every tile the rays fall in once, outside the timing.
            count(&|&((i, j), _)| tiles.of(i, j).is_some());
            bench.bench_local(|| {
                count(&|&((i, j), r)| match black_box(&tiles).of(i, j) {
                    Some(among) => bvh.hit_among(&r, 0.001, among).is_some(),
                    None => bvh.hit(&r, 0.001, f64::INFINITY).is_some(),
                })
            });
        }
    }
}

#[divan::bench]
fn bvh_build_cover(bencher: Bencher) {
    let list = world(Layout::Book);
    bencher.bench_local(|| Bvh::new(black_box(list.objects.clone())));
}

fn materials() -> Vec<(&'static str, Material)> {
    vec![
        (
            "lambertian_in_ball",
            Material::lambertian(Color::splat(0.5)),
        ),
        (
            "lambertian_exact",
            Material::Lambertian {
                albedo: Color::splat(0.5),
                diffuse: Diffuse::Lambertian,
            },
        ),
        ("metal_fuzz_0.3", Material::metal(Color::splat(0.8), 0.3)),
        ("dielectric_schlick", Material::dielectric(1.5)),
        (
            "dielectric_exact_fresnel",
            Material::Dielectric {
                refractive_index: 1.5,
                reflectance: Reflectance::Exact,
            },
        ),
    ]
}

#[divan::bench(args = ["lambertian_in_ball", "lambertian_exact", "metal_fuzz_0.3", "dielectric_schlick", "dielectric_exact_fresnel"])]
fn scatter(bencher: Bencher, name: &str) {
    let material = materials().into_iter().find(|(n, _)| *n == name).unwrap().1;
    let ray = Ray::new(Vec3::new(0.0, 0.3, 1.0), Vec3::new(0.1, -0.3, -1.0));
    let rec = HitRecord {
        t: 1.0,
        p: Vec3::new(0.1, 0.0, 0.0),
        normal: Vec3::new(0.0, 1.0, 0.0),
        material: &material,
    };
    let mut rng: PixelRng = pixel_rng(5, 6);
    bencher.bench_local(|| black_box(&material).scatter(black_box(&ray), &rec, &mut rng));
}

/// The cover at 60 × 40, 2 samples, one thread.
fn small() -> RenderSettings {
    RenderSettings::new(60, 40).jittered(2).seed(1).threads(1)
}

#[divan::bench(args = ["list", "bvh"], sample_count = 30)]
fn cover_60x40_2spp(bencher: Bencher, accel: &str) {
    let accel = if accel == "bvh" {
        Accel::Bvh
    } else {
        Accel::List
    };
    let s = small();
    bencher.bench_local(|| render_with(world(Layout::Book), accel, &s).stats.rays);
}

/// Chapter 9's five spheres at 100 × 50, 8 samples, one thread: whether the small chapters'
/// scenes would gain from the tree (they keep the list unless it is measured faster).
#[divan::bench(args = ["list", "bvh"], sample_count = 20)]
fn chapter9_100x50_8spp(bencher: Bencher, accel: &str) {
    let list = ch09_dielectric::world();
    let s = RenderSettings::new(100, 50).jittered(8).seed(1).threads(1);
    let through = |world: &(dyn Fn(&Ray, &mut Sampler) -> Color + Sync)| {
        render(&s, |u, v, sampler| {
            world(&Camera::AXIS_ALIGNED.get_ray(u, v), sampler)
        })
        .stats
        .rays
    };
    if accel == "bvh" {
        let bvh = Bvh::from(list);
        bencher.bench_local(|| through(&|r, s| Tracer::BOOK.ray_color(r, &bvh, s)));
    } else {
        bencher.bench_local(|| through(&|r, s| Tracer::BOOK.ray_color(r, &list, s)));
    }
}

/// `dyn` against `enum`, on the book's list (485 hit calls per ray) and on the BVH.
#[divan::bench(
    args = ["enum_list", "dyn_hittable_list", "dyn_material_list", "dyn_both_list", "enum_bvh", "dyn_material_bvh", "enum_bvh_tracer"],
    sample_count = 30
)]
fn dispatch_cover_60x40_2spp(bencher: Bencher, variant: &str) {
    let list = world(Layout::Book);
    let s = small();
    match variant {
        "enum_list" => bencher.bench_local(|| render_cover_plain(&list, &s).stats.rays),
        "dyn_hittable_list" => {
            let w = boxed_hittables(&list);
            bencher.bench_local(|| render_cover_plain(&w, &s).stats.rays);
        }
        "dyn_material_list" => {
            let w = boxed_materials(&list);
            bencher.bench_local(|| render_cover_plain(&w, &s).stats.rays);
        }
        "dyn_both_list" => {
            let w = boxed_both(&list);
            bencher.bench_local(|| render_cover_plain(&w, &s).stats.rays);
        }
        "enum_bvh" => {
            let w = Bvh::from(list.clone());
            bencher.bench_local(|| render_cover_plain(&w, &s).stats.rays);
        }
        "enum_bvh_tracer" => {
            // The cover's own path: `common::book::trace::Tracer`, with the bug museum's switches.
            let w = Bvh::from(list.clone());
            bencher.bench_local(|| render_cover(&w, &s).stats.rays);
        }
        _ => {
            let w = Bvh::from(boxed_materials(&list));
            bencher.bench_local(|| render_cover_plain(&w, &s).stats.rays);
        }
    }
}
