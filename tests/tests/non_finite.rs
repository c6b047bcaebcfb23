//! Non-finite values: none in the float buffer of any chapter scene over 20 seeds, and each
//! degenerate case a sampler can meet forced with a scripted generator.

use ch10_camera::Scene;
use common::book::diffuse::Diffuse;
use common::book::image::{Gamma, to_byte};
use common::book::material::{Reflectance, fresnel, refract, schlick};
use common::book::random::random_unit_vector;
use common::plumbing::render::{RenderSettings, Rendered};
use common::{HitRecord, Material, Ray, Vec3};
use weekend_tests::scripted::{Draw, Scripted};

const N: Vec3 = Vec3::new(0.0, 0.0, 1.0);

#[test]
fn a_diffuse_offset_that_cancels_the_normal_gives_the_normal() {
    // On the sphere: ξ = (½, ½, ¼) is the point (0, 0, −½), pushed out to exactly −N.
    let mut rng = Scripted::draws(&[Draw::Pair(0.5, 0.5), Draw::One(0.25)]);
    assert_eq!(Diffuse::Lambertian.direction(N, &mut rng), N);
    // In the ball: ξ_z = 2⁻⁵³ gives p_z = −1 + 2⁻⁵², so N + p is a hair above zero.
    let mut rng = Scripted::draws(&[Draw::Pair(0.5, 0.5), Draw::One(2f64.powi(-53))]);
    assert_eq!(Diffuse::InBall.direction(N, &mut rng), N);
}

#[test]
fn an_in_ball_sample_of_zero_length_is_drawn_again() {
    // ξ = (½, ½, ½) is the centre of the ball, which has no direction; the next draw is used.
    let mut rng = Scripted::draws(&[
        Draw::Pair(0.5, 0.5),
        Draw::One(0.5),
        Draw::Pair(0.75, 0.5),
        Draw::One(0.5),
    ]);
    let d = random_unit_vector(&mut rng);
    assert_eq!((d, rng.drawn()), (Vec3::new(1.0, 0.0, 0.0), 4));
}

#[test]
fn a_cosine_a_hair_above_one_stays_finite() {
    // Find a unit normal n and a direction v along it whose normalised dot with n rounds
    // above 1 (the case a careless acos or √(1 − c²) turns into NaN).
    let mut rng = common::book::random::pixel_rng(0xF1, 0);
    let (v, n) = (0..1_000_000)
        .map(|k| {
            let n = random_unit_vector(&mut rng);
            (-(n * (1.0 + k as f64 * 1e-3)), n)
        })
        .find(|(v, n)| v.normalize().dot(-*n) > 1.0)
        .expect("some direction rounds to a cosine above 1");
    let c = v.normalize().dot(-n);
    eprintln!("cosine {c:.17}");
    for ratio in [1.0 / 1.5, 1.5] {
        let t = refract(v, n, ratio).expect("head-on always refracts");
        assert!(t.is_finite() && (t.length() - 1.0).abs() < 1e-12);
    }
    assert!((0.0..=1.0).contains(&fresnel(c, 1.0, 1.5)));
    assert!(schlick(c, 1.5).is_finite());
    for reflectance in [
        Reflectance::SchlickBook,
        Reflectance::SchlickOutside,
        Reflectance::Exact,
    ] {
        let glass = Material::Dielectric {
            refractive_index: 1.5,
            reflectance,
        };
        for normal in [n, -n] {
            let rec = HitRecord {
                t: 1.0,
                p: Vec3::ZERO,
                normal,
                material: &glass,
            };
            let mut rng = Scripted::uniforms(&[0.999]);
            let s = glass.scatter(&Ray::new(-v, v), &rec, &mut rng).unwrap();
            assert!(s.ray.direction.is_finite(), "{reflectance:?}");
        }
    }
}

#[test]
fn a_negative_value_before_the_gamma_square_root_is_black() {
    for c in [-0.0, -1e-300, -1e-17, -1.0] {
        assert_eq!(Gamma::Two.encode(c), 0.0);
        assert_eq!(to_byte(Gamma::Two.encode(c)), 0);
    }
}

#[test]
fn no_chapter_scene_makes_a_non_finite_sample_over_20_seeds() {
    // Chapters 7 to 11 through their own render functions, every image of each.
    let mut samples = 0u64;
    type Render = fn(&RenderSettings) -> Rendered;
    let chapters: [(&str, Render); 8] = [
        ("ch07", |s| {
            ch07_diffuse::render_diffuse(Diffuse::InBall, s, None)
        }),
        ("ch07 lambertian", |s| {
            ch07_diffuse::render_diffuse(Diffuse::Lambertian, s, None)
        }),
        ("ch08", |s| ch08_metal::render_metal(s, None)),
        ("ch09", |s| ch09_dielectric::render_dielectric(s, None)),
        ("ch10 fov", |s| ch10_camera::render_camera(Scene::Fov, s)),
        ("ch10 look-at", |s| {
            ch10_camera::render_camera(Scene::LookAt, s)
        }),
        ("ch10 zoom", |s| ch10_camera::render_camera(Scene::Zoom, s)),
        ("ch11", |s| ch11_defocus::render_defocus(s, None)),
    ];
    for (name, render) in chapters {
        for seed in 0..20 {
            let settings = RenderSettings::new(20, 10).jittered(4).seed(seed);
            let r = render(&settings);
            assert_eq!(r.stats.non_finite, 0, "{name}, seed {seed}");
            assert!(r.image.pixels().iter().all(|c| c.is_finite()));
            samples += 20 * 10 * 4;
        }
    }
    // Chapter 12's cover, through its own render function, at a thumbnail's size.
    let world = ch12_cover::scene::world(ch12_cover::scene::Layout::Book);
    for seed in 0..20 {
        let settings = RenderSettings::new(24, 16).jittered(2).seed(seed);
        let r = ch12_cover::render_cover(&world, &settings);
        assert_eq!(r.stats.non_finite, 0, "cover, seed {seed}");
        assert!(r.image.pixels().iter().all(|c| c.is_finite()));
        samples += 24 * 16 * 2;
    }
    eprintln!("{samples} samples, all finite");
}
