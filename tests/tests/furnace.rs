//! The white furnace: under a uniform white sky a single sphere can only return what its
//! material keeps, so energy bugs show as numbers. What a furnace cannot see: it passes both
//! diffuse samplers on a convex sphere (each bounce escapes, whatever its direction; the χ²
//! tests in `sampling_chi2.rs` catch the wrong density), and with albedo 1 it hides shadow acne
//! (a self-hit multiplies by 1; `acne.rs` uses albedo 0.5 for that reason).

use common::book::acne::AcneGuard;
use common::book::camera::Camera;
use common::book::diffuse::Diffuse;
use common::book::hittable::HittableList;
use common::book::trace::{Background, Scattering, Tracer};
use common::museum::bug::Bug;
use common::plumbing::render::{RenderSettings, render};
use common::{Color, Material, Sphere, Vec3};
use std::sync::Mutex;

const CENTRE: Vec3 = Vec3::new(0.0, 0.0, -1.0);

fn furnace() -> Tracer {
    Tracer {
        background: Background::Uniform(Color::ONE),
        ..Tracer::BOOK
    }
}

/// Every path's colour over a 40 × 20 view of the spheres, 16 samples a pixel.
fn paths<S: Scattering + Sync>(spheres: &[Sphere<Material>], tracer: &Tracer<S>) -> Vec<Color> {
    let world: HittableList<Sphere<Material>> = spheres.iter().copied().collect();
    let camera = Camera::AXIS_ALIGNED;
    let out = Mutex::new(Vec::new());
    // 64 a pixel: at albedo 1 some 33 paths go wrong, so the 10x margin below holds by about
    // eight standard deviations at any seed (at 16, about 10 paths: a chance failure 0.4 %).
    let settings = RenderSettings::new(40, 20).jittered(64).seed(4);
    let _ = render(&settings, |u, v, s| {
        let c = tracer.ray_color(&camera.get_ray(u, v), &world, s);
        out.lock().unwrap().push(c);
        c
    });
    out.into_inner().unwrap()
}

fn one(material: Material) -> Vec<Sphere<Material>> {
    vec![Sphere::with_material(CENTRE, 0.5, material)]
}

fn worst(paths: &[Color], target: Color) -> f64 {
    paths
        .iter()
        .map(|c| (*c - target).length())
        .fold(0.0, f64::max)
}

fn mean(paths: &[Color]) -> Color {
    paths.iter().fold(Color::ZERO, |s, &c| s + c) / paths.len() as f64
}

#[test]
fn lambertian_returns_its_albedo_on_every_path() {
    for diffuse in [Diffuse::InBall, Diffuse::Lambertian] {
        for rho in [0.2, 0.5, 0.9] {
            let m = Material::Lambertian {
                albedo: Color::splat(rho),
                diffuse,
            };
            let p = paths(&one(m), &furnace());
            // Paths that miss see 1; those that hit see ρ exactly. None may see anything else.
            let bad = p
                .iter()
                .filter(|c| {
                    (**c - Color::ONE).length() > 1e-12
                        && (**c - Color::splat(rho)).length() > 1e-12
                })
                .count();
            assert_eq!(bad, 0, "{diffuse:?} ρ = {rho}");
            assert!(p.iter().any(|c| (*c - Color::splat(rho)).length() < 1e-12));
        }
    }
}

#[test]
fn mirror_returns_one_and_fuzz_never_adds() {
    let p = paths(&one(Material::metal(Color::ONE, 0.0)), &furnace());
    assert!(worst(&p, Color::ONE) < 1e-12);
    let p = paths(&one(Material::metal(Color::ONE, 0.8)), &furnace());
    assert!(
        p.iter()
            .all(|c| c.is_finite() && c.x <= 1.0 && c.y <= 1.0 && c.z <= 1.0)
    );
    eprintln!("fuzz 0.8 metal furnace mean: {:.4}", mean(&p).x);
}

#[test]
fn glass_keeps_its_energy() {
    let p = paths(&one(Material::dielectric(1.5)), &furnace());
    let m = mean(&p);
    eprintln!("glass furnace mean: {m:?}");
    assert!(m.x >= 1.0 - 1e-4 && m.z >= 1.0 - 1e-4);
    let hollow = vec![
        Sphere::with_material(CENTRE, 0.5, Material::dielectric(1.5)),
        Sphere::with_material(CENTRE, -0.45, Material::dielectric(1.5)),
    ];
    let p = paths(&hollow, &furnace());
    let m = mean(&p);
    eprintln!("hollow glass furnace mean: {m:?}");
    assert!(m.x >= 1.0 - 1e-3 && m.z >= 1.0 - 1e-3);
}

#[test]
fn the_books_glass_attenuation_bug_fails_the_furnace() {
    let tracer = furnace().with_scattering(Bug::GlassAttenuation.shown());
    let m = mean(&paths(&one(Material::dielectric(1.5)), &tracer));
    eprintln!("glass (1, 1, 0) furnace mean: {m:?}");
    assert!(m.z < 1.0 - 1e-4, "the blue channel survived");
    let tracer = furnace().with_scattering(Bug::GlassAttenuation.fixed());
    assert!(mean(&paths(&one(Material::dielectric(1.5)), &tracer)).z >= 1.0 - 1e-4);
}

#[test]
fn albedo_one_mostly_hides_acne() {
    // With t_min = 0 a self-hit multiplies by 1 again and changes nothing, so a single self-hit
    // is invisible; only the rare path that self-hits until the depth limit turns black. Under
    // albedo 0.5 the same acne darkens the image many times more (measured in `acne.rs`).
    let acne = |rho: f64| {
        let m = Material::lambertian(Color::splat(rho));
        let tracer = Tracer {
            acne: AcneGuard::TMin(0.0),
            ..furnace()
        };
        let p = paths(&one(m), &tracer);
        let good = paths(&one(m), &furnace());
        // A path is wrong if it returns neither 1 (a miss) nor ρ (one bounce, then the sky).
        let wrong = p
            .iter()
            .filter(|c| (c.x - 1.0).abs() > 1e-12 && (c.x - rho).abs() > 1e-12)
            .count();
        (wrong, p.len(), 1.0 - mean(&p).x / mean(&good).x)
    };
    let (wrong_one, n, deficit_one) = acne(1.0);
    let (wrong_half, _, deficit_half) = acne(0.5);
    eprintln!(
        "t_min = 0 furnace: albedo 1: {wrong_one} of {n} paths wrong, image darkened \
         by {deficit_one:.2e}; albedo 0.5: {wrong_half} wrong, darkened by {deficit_half:.2e}"
    );
    assert!(
        wrong_half > 10 * wrong_one.max(1),
        "albedo 0.5 should expose the acne"
    );
    assert!(deficit_half > 10.0 * deficit_one);
}
