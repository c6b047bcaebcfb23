//! Ray–sphere precision: the stable roots against exact and double-double references, and the
//! book's formula shown failing where it fails.

use common::book::random::{pixel_rng, uniform};
use common::{Ray, Sphere, Vec3};
use weekend_tests::dd::near_root;

/// Rays from the origin towards (x, y, −D·S), integers, at a unit sphere centred at (0, 0, −D):
/// the ray hits iff D²(x² + y²) < x² + y² + (D·S)², decided exactly in i128. The rays are drawn
/// near the silhouette, where a lost digit flips the answer. Returns (misclassified by the stable
/// roots, by the book's formula, rays tested).
fn misclassified(d: i64, rays: u32) -> (u32, u32, u32) {
    const S: i64 = 1 << 20;
    let sphere = Sphere::new(Vec3::new(0.0, 0.0, -(d as f64)), 1.0);
    let z = d * S;
    let mut rng = pixel_rng(0x9EC, d as u64);
    let (mut stable, mut book, mut tested) = (0, 0, 0);
    for _ in 0..rays {
        let phi = 2.0 * std::f64::consts::PI * uniform(&mut rng);
        // Relative offsets from the silhouette from 1e-16 to 1e-4, either side.
        let delta =
            10f64.powf(-16.0 + 12.0 * uniform(&mut rng)) * (uniform(&mut rng) - 0.5).signum();
        let rho = S as f64 * (1.0 + delta);
        let (x, y) = (
            (rho * phi.cos()).round() as i64,
            (rho * phi.sin()).round() as i64,
        );
        let (x2, y2, z2, d2) = (
            i128::from(x * x),
            i128::from(y * y),
            i128::from(z) * i128::from(z),
            i128::from(d * d),
        );
        let (lhs, rhs) = (d2 * (x2 + y2), x2 + y2 + z2);
        if lhs == rhs {
            continue; // exactly tangent: either answer is right
        }
        tested += 1;
        let truth = lhs < rhs;
        let ray = Ray::new(Vec3::ZERO, Vec3::new(x as f64, y as f64, -(z as f64)));
        stable += u32::from(sphere.roots(&ray).is_some() != truth);
        book += u32::from(sphere.roots_book(&ray).is_some() != truth);
    }
    (stable, book, tested)
}

#[test]
fn no_misclassified_rays_up_to_ten_million_units_away() {
    let mut book_failed_far = false;
    for d in [10, 1_000, 100_000, 1_000_000, 10_000_000] {
        let (stable, book, tested) = misclassified(d, 20_000);
        eprintln!("D = {d:>8}: misclassified {stable} (stable), {book} (book) of {tested}");
        assert_eq!(stable, 0, "stable roots misclassify at D = {d}");
        book_failed_far |= d >= 1_000_000 && book > 0;
    }
    assert!(book_failed_far, "the book's formula held even at 1e6–1e7");
}

#[test]
fn near_root_on_the_ground_sphere_from_height_one() {
    // The ground of radius 1e6 with its top at y = 0, seen from (0, 1, 0).
    let (c, r) = ([0.0, -1e6, 0.0], 1e6);
    let sphere = Sphere::new(Vec3::new(c[0], c[1], c[2]), r);
    let mut rng = pixel_rng(0x6D, 1);
    let (mut stable, mut book): (f64, f64) = (0.0, 0.0);
    for _ in 0..20_000 {
        let d = [
            2.0 * uniform(&mut rng) - 1.0,
            -1.0,
            2.0 * uniform(&mut rng) - 1.0,
        ];
        let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::new(d[0], d[1], d[2]));
        let reference = near_root([0.0, 1.0, 0.0], d, c, r).expect("a downward ray hits");
        let rel = |t: f64| ((t - reference) / reference).abs();
        stable = stable.max(rel(sphere.roots(&ray).unwrap().0));
        book = book.max(rel(sphere.roots_book(&ray).unwrap().0));
    }
    eprintln!("near root, worst relative error: stable {stable:.2e}, book {book:.2e}");
    assert!(stable <= 1e-14);
    assert!(book > 1e-12, "the book's near root held: {book:.2e}");
}
