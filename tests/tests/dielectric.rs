//! Glass: exact Fresnel numbers, Snell's law, total internal reflection, the reflected fraction
//! against its probability, and how far Schlick's approximation strays from exact Fresnel.

use common::book::material::{Reflectance, fresnel, refract, schlick};
use common::book::random::pixel_rng;
use common::{HitRecord, Material, Ray, Vec3};
use weekend_tests::stats::{binomial_p_value, sidak};

const N: f64 = 1.5;
const UP: Vec3 = Vec3::new(0.0, 1.0, 0.0);

/// A unit direction arriving at the plane y = 0 from above at `deg` degrees from the normal.
fn incoming(deg: f64) -> Vec3 {
    let t = deg.to_radians();
    Vec3::new(t.sin(), -t.cos(), 0.0)
}

/// The angle of `v` from the axis `a`, in degrees, computed without acos's loss near 0 and 180.
fn angle_deg(v: Vec3, a: Vec3) -> f64 {
    v.cross(a).length().atan2(v.dot(a)).to_degrees()
}

#[test]
fn fresnel_at_normal_incidence_and_at_80_degrees() {
    assert!((fresnel(1.0, 1.0, N) - 0.04).abs() < 1e-12);
    // Reference computed with mpmath at 30 digits.
    let f80 = fresnel(80f64.to_radians().cos(), 1.0, N);
    assert!((f80 - 0.387_704_354_691_473).abs() < 1e-12, "{f80}");
    let t = refract(incoming(80.0), UP, 1.0 / N).expect("entering glass always refracts");
    let theta_t = angle_deg(t, -UP);
    assert!((theta_t - 41.036_410_525_203_35).abs() < 1e-12, "{theta_t}");
}

#[test]
fn snells_law_and_unit_length_over_all_angles() {
    let mut worst: f64 = 0.0;
    for k in 0..900 {
        let deg = k as f64 * 0.1;
        for (d, n, ratio) in [(incoming(deg), UP, 1.0 / N), (-incoming(deg), -UP, N)] {
            let sin_i = d.cross(n).length();
            let Some(t) = refract(d, n, ratio) else {
                assert!(
                    ratio * sin_i >= 1.0 - 1e-12,
                    "TIR below the critical angle at {deg}"
                );
                continue;
            };
            worst = worst.max((t.length() - 1.0).abs());
            worst = worst.max((t.cross(n).length() - ratio * sin_i).abs());
        }
    }
    eprintln!("worst deviation from Snell or unit length: {worst:.2e}");
    assert!(worst < 1e-12);
}

#[test]
fn total_internal_reflection_exactly_beyond_the_critical_angle() {
    // Leaving glass: TIR iff η sin θ > 1; sweep finely, skipping a 1e-9 band at the boundary.
    for k in 0..90_000 {
        let deg = k as f64 * 0.001;
        let d = incoming(deg);
        let s = N * deg.to_radians().sin();
        if (s - 1.0).abs() < 1e-9 {
            continue;
        }
        assert_eq!(refract(-d, -UP, N).is_none(), s > 1.0, "at {deg}°");
    }
}

#[test]
fn schlick_against_exact_fresnel() {
    let (mut entering, mut book, mut outside): (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut book_at = 0.0;
    let critical = (1.0 / N).asin().to_degrees();
    for k in 0..=9000 {
        let deg = k as f64 * 0.01;
        let c = deg.to_radians().cos();
        entering = entering.max((schlick(c, N) - fresnel(c, 1.0, N)).abs());
        if deg < critical {
            // Leaving glass at θᵢ: the book gives Schlick η·cos θᵢ; the outside angle is θₜ.
            let exact = fresnel(c, N, 1.0);
            let d = (schlick(N * c, N) - exact).abs();
            if d > book {
                (book, book_at) = (d, deg);
            }
            let cos_t = (1.0 - N * N * (1.0 - c * c)).sqrt();
            outside = outside.max((schlick(cos_t, N) - exact).abs());
        }
    }
    eprintln!(
        "max |Schlick − Fresnel| on a 0.01° grid: entering {entering:.5}; leaving, book's cosine \
         {book:.5} (at {book_at:.2}°, critical {critical:.7}°); leaving, outside cosine {outside:.5}"
    );
    assert!(entering < 0.036);
    assert!(outside < 0.036);
    assert_eq!(format!("{entering:.4} {outside:.4}"), "0.0357 0.0357");
    assert_eq!(format!("{critical:.4}"), "41.8103");
    // The grid's 0.940 at 41.81° is only where the grid stops. Closer to the critical angle the
    // exact share goes to 1 while the book's stays at Schlick's value for the cosine
    // η·cos θc = √5/2 > 1, just under 0.04: the gap grows towards 1 − that, about 0.960, which no
    // angle reaches (beyond θc both reflect everything).
    let gap = |deg: f64| {
        let c = deg.to_radians().cos();
        fresnel(c, N, 1.0) - schlick(N * c, N)
    };
    let supremum = 1.0 - schlick(N * (1.0 / N).asin().cos(), N);
    assert_eq!(format!("{supremum:.4}"), "0.9600");
    let mut last = gap(critical - 1e-2);
    for k in 3..=10 {
        let g = gap(critical - 10f64.powi(-k));
        assert!(last < g && g < supremum, "at θc − 1e-{k}°: {g}");
        last = g;
    }
    assert!(supremum - last < 1e-4, "{last}");
    assert_eq!(
        format!("{:.3} {:.4}", gap(41.81), gap(41.810_31)),
        "0.940 0.9575"
    );
}

/// The fraction of `Material::Dielectric` bounces that reflect at `deg`, leaving or entering.
fn reflected_fraction(reflectance: Reflectance, deg: f64, leaving: bool, trials: u64) -> u64 {
    let glass = Material::Dielectric {
        refractive_index: N,
        reflectance,
    };
    let rec = HitRecord {
        t: 1.0,
        p: Vec3::ZERO,
        normal: UP,
        material: &glass,
    };
    let d = if leaving {
        -incoming(deg)
    } else {
        incoming(deg)
    };
    let ray = Ray::new(-d, d);
    let mut rng = pixel_rng(0xD1E, deg.to_bits() ^ u64::from(leaving));
    (0..trials)
        .filter(|_| {
            let s = glass
                .scatter(&ray, &rec, &mut rng)
                .expect("glass absorbs nothing");
            // A reflected ray stays on the side it came from.
            (s.ray.direction.dot(UP) > 0.0) != (d.dot(UP) > 0.0)
        })
        .count() as u64
}

#[test]
fn reflected_fraction_is_the_reflect_probability() {
    const TRIALS: u64 = 100_000;
    let cases = [
        (Reflectance::SchlickBook, 0.0f64, false),
        (Reflectance::SchlickBook, 60.0, false),
        (Reflectance::SchlickBook, 85.0, false),
        (Reflectance::SchlickBook, 30.0, true),
        (Reflectance::SchlickOutside, 40.0, true),
        (Reflectance::Exact, 70.0, false),
        (Reflectance::Exact, 40.0, true),
    ];
    // 0.01 % for the seven together: a right sampler fails this at any seed that rarely.
    let level = sidak(1e-4, cases.len() as u32);
    for (reflectance, deg, leaving) in cases {
        let c = deg.to_radians().cos();
        let p = match (reflectance, leaving) {
            (Reflectance::SchlickBook, true) => schlick(N * c, N),
            (Reflectance::SchlickOutside, true) => schlick((1.0 - N * N * (1.0 - c * c)).sqrt(), N),
            (Reflectance::Exact, true) => fresnel(c, N, 1.0),
            (Reflectance::Exact, false) => fresnel(c, 1.0, N),
            _ => schlick(c, N),
        };
        let k = reflected_fraction(reflectance, deg, leaving, TRIALS);
        let pv = binomial_p_value(k, TRIALS, p);
        eprintln!(
            "{reflectance:?} {deg}° leaving={leaving}: {k}/{TRIALS} vs p = {p:.5}, p-value {pv:.3}"
        );
        assert!(
            pv > level,
            "{reflectance:?} at {deg}° reflects {k} of {TRIALS}, expected p = {p}"
        );
    }
    // Its power: the book's cosine leaving at 40°, near the critical angle, reflects far less
    // than the exact equations say, and the test at that level sees it.
    let c = 40f64.to_radians().cos();
    let k = reflected_fraction(Reflectance::SchlickBook, 40.0, true, TRIALS);
    let pv = binomial_p_value(k, TRIALS, fresnel(c, N, 1.0));
    assert!(
        pv < level,
        "the book's cosine passed as exact: {k} of {TRIALS}"
    );
    // Beyond the critical angle every bounce reflects.
    assert_eq!(
        reflected_fraction(Reflectance::SchlickBook, 50.0, true, 1000),
        1000
    );
}
