//! Ray–sphere precision: the stable roots against exact and double-double references, and the
//! book's formula shown failing where it fails.

use common::book::random::{pixel_rng, uniform};
use common::{Ray, Sphere, Vec3};
use weekend_tests::dd::{Dd, near_root};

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
        // The figures the book's chapter 5 page quotes: over a third wrong at 1e5, about half
        // from 1e6 on.
        let share = f64::from(book) / f64::from(tested);
        match d {
            100_000 => assert!(share > 1.0 / 3.0, "{share}"),
            1_000_000 | 10_000_000 => assert!(share > 0.45, "{share}"),
            _ => {}
        }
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

/// A vector of 32-bit floats, for the book's arithmetic as its program does it.
type V32 = [f32; 3];

fn dot32(a: V32, b: V32) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub32(a: V32, b: V32) -> V32 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The discriminant in the book's form, b² − ac with the 2s cancelled, in f32.
fn book_discriminant32(o: V32, d: V32, c: V32, r: f32) -> f32 {
    let oc = sub32(o, c);
    let (a, b, cc) = (dot32(d, d), dot32(oc, d), dot32(oc, oc) - r * r);
    b * b - a * cc
}

/// The discriminant from the distance of the centre to the ray, a·r² − |oc × d|², in f32.
fn distance_discriminant32(o: V32, d: V32, c: V32, r: f32) -> f32 {
    let oc = sub32(o, c);
    let across = [
        oc[1] * d[2] - oc[2] * d[1],
        oc[2] * d[0] - oc[0] * d[2],
        oc[0] * d[1] - oc[1] * d[0],
    ];
    dot32(d, d) * (r * r) - dot32(across, across)
}

/// The near root in f32: the book's (−b − √Δ)/a, and c/q with q = −(b + sign(b)√Δ).
fn near_roots32(o: V32, d: V32, c: V32, r: f32) -> (f32, f32) {
    let oc = sub32(o, c);
    let (a, b, cc) = (dot32(d, d), dot32(oc, d), dot32(oc, oc) - r * r);
    let root = (b * b - a * cc).sqrt();
    let q = -(b + b.signum() * root);
    ((-b - root) / a, cc / q)
}

/// b² − ac for the f32 inputs, in double-double (their differences and products are exact in it).
fn exact_discriminant(o: V32, d: V32, c: V32, r: f32) -> Dd {
    let f: Vec<Dd> = (0..3)
        .map(|i| Dd::from(f64::from(o[i])) - Dd::from(f64::from(c[i])))
        .collect();
    let dd: Vec<Dd> = d.iter().map(|&x| Dd::from(f64::from(x))).collect();
    let dot = |u: &[Dd], v: &[Dd]| (0..3).fold(Dd::from(0.0), |s, i| s + u[i] * v[i]);
    let rr = Dd::from(f64::from(r)) * Dd::from(f64::from(r));
    let (a, b) = (dot(&dd, &dd), dot(&f, &dd));
    b * b - a * (dot(&f, &f) - rr)
}

/// The cover's camera rays, in f32, aimed at the horizon of its ground sphere: each starts at a
/// random point of the 0.1 lens about (13, 2, 3) and leaves at a random angle δ (1e-10 to 1e-3
/// rad, either side) from the tangent to the ground. Returns for each ray the angle the f32 ray
/// actually makes with the tangent (positive: a miss), whether the book's f32 discriminant
/// classifies it right, and whether the distance form does.
fn cover_horizon_rays(rays: u32) -> Vec<(f64, bool, bool)> {
    let (centre, radius) = ([0.0f32, -1000.0, 0.0], 1000.0f32);
    let camera = ch12_cover::camera(1.5);
    let mut rng = pixel_rng(0x40B, 12);
    let mut out = Vec::new();
    for _ in 0..rays {
        let lens = (2.0 * uniform(&mut rng) - 1.0, 2.0 * uniform(&mut rng) - 1.0);
        if lens.0 * lens.0 + lens.1 * lens.1 >= 1.0 {
            continue;
        }
        let o = camera.origin + camera.lens_radius * (lens.0 * camera.u + lens.1 * camera.v);
        let o32 = [o.x as f32, o.y as f32, o.z as f32];
        let o = Vec3::new(f64::from(o32[0]), f64::from(o32[1]), f64::from(o32[2]));
        let to_centre = Vec3::new(0.0, -1000.0, 0.0) - o;
        let e = to_centre.normalize();
        // An azimuth within the cover's view (about 27° across), made perpendicular to e.
        let psi = (uniform(&mut rng) - 0.5) * 0.5;
        let view = -Vec3::new(13.0, 0.0, 3.0).normalize();
        let h = Vec3::new(
            view.x * psi.cos() - view.z * psi.sin(),
            0.0,
            view.x * psi.sin() + view.z * psi.cos(),
        );
        let p = (h - h.dot(e) * e).normalize();
        let tangent = (f64::from(radius) / to_centre.length()).asin();
        let delta =
            10f64.powf(-10.0 + 7.0 * uniform(&mut rng)) * (uniform(&mut rng) - 0.5).signum();
        let alpha = tangent + delta;
        let d = alpha.cos() * e + alpha.sin() * p;
        let d32 = [d.x as f32, d.y as f32, d.z as f32];
        let exact = exact_discriminant(o32, d32, centre, radius);
        if exact.hi == 0.0 {
            continue;
        }
        // The f32 ray's own angle from the tangent: Δ/a = r² − |perp|² ≈ 2r·L·angle, L the
        // tangent length.
        let a: f64 = d32.iter().map(|&x| f64::from(x) * f64::from(x)).sum();
        let l = (to_centre.length_squared() - f64::from(radius).powi(2)).sqrt();
        let angle = -exact.to_f64() / a / (2.0 * f64::from(radius) * l);
        let truth = exact.hi > 0.0;
        let book = book_discriminant32(o32, d32, centre, radius) >= 0.0;
        let distance = distance_discriminant32(o32, d32, centre, radius) >= 0.0;
        out.push((angle, book == truth, distance == truth));
    }
    out
}

#[test]
fn at_the_covers_horizon_neither_discriminant_form_wins_in_f32() {
    let rays = cover_horizon_rays(40_000);
    let widest = |right: fn(&(f64, bool, bool)) -> bool| {
        rays.iter()
            .filter(|r| !right(r))
            .map(|r| r.0.abs())
            .fold(0.0, f64::max)
    };
    let count = |right: fn(&(f64, bool, bool)) -> bool| rays.iter().filter(|r| !right(r)).count();
    let (book, distance) = (widest(|r| r.1), widest(|r| r.2));
    eprintln!(
        "{} rays at the cover's horizon in f32: the book's b² − ac misclassifies {} (the widest \
         {book:.1e} rad from the tangent), the distance form {} (widest {distance:.1e} rad)",
        rays.len(),
        count(|r| r.1),
        count(|r| r.2)
    );
    // Both fail, only very near the horizon, and the distance form is no better.
    assert!(count(|r| r.1) > 0 && count(|r| r.2) > 0);
    assert_eq!(format!("{book:.1e} {distance:.1e}"), "8.3e-7 1.5e-6");
    assert!(
        distance > book / 2.0,
        "the distance form helped: {distance:.1e} against {book:.1e}"
    );
    // A pixel of the 1200 × 800 cover spans about 4.4e-4 rad: some 300 times the widest miss.
    let (_, ny) = ch12_cover::SIZE;
    let camera = ch12_cover::camera(1.5);
    let pixel = camera.vertical.length() / f64::from(ny) / 10.0;
    let hundreds = (pixel / distance.max(book) / 100.0).round() * 100.0;
    assert_eq!(format!("{pixel:.1e} {hundreds}"), "4.4e-4 300");
}

#[test]
fn on_the_covers_ground_the_q_over_a_root_keeps_its_digits_in_f32() {
    // Pinhole rays from (13, 2, 3), exact in f32, down to the ground across the cover's view: the
    // near root is small against |b|, so −b − √Δ subtracts nearly equal numbers; c/q does not.
    let (centre, radius) = ([0.0f32, -1000.0, 0.0], 1000.0f32);
    let camera = ch12_cover::camera(1.5);
    let o32 = [13.0f32, 2.0, 3.0];
    let (mut book, mut stable): (f64, f64) = (0.0, 0.0);
    let mut kept = 0;
    for j in 0..=40 {
        for i in 0..=40 {
            let ray = camera.get_ray(f64::from(i) / 40.0, f64::from(j) / 40.0);
            let d = ray.direction;
            let d32 = [d.x as f32, d.y as f32, d.z as f32];
            let f = |x: f32| f64::from(x);
            let Some(reference) = near_root(
                [13.0, 2.0, 3.0],
                [f(d32[0]), f(d32[1]), f(d32[2])],
                [0.0, -1000.0, 0.0],
                1000.0,
            ) else {
                continue; // the sky
            };
            // Leave out rays near the horizon, where the two roots meet and any formula's near
            // root is ill-conditioned: keep those whose near root is under a third of the far.
            let oc = [13.0, 1002.0, 3.0];
            let a: f64 = d32.iter().map(|&x| f(x) * f(x)).sum();
            let far = (0..3).map(|i| -oc[i] * f(d32[i])).sum::<f64>() / a * 2.0 - reference;
            if reference > far / 3.0 {
                continue;
            }
            kept += 1;
            let (b32, s32) = near_roots32(o32, d32, centre, radius);
            let rel = |t: f32| ((f64::from(t) - reference) / reference).abs();
            book = book.max(rel(b32));
            stable = stable.max(rel(s32));
        }
    }
    let eps = f64::from(f32::EPSILON);
    eprintln!(
        "the cover's ground in f32, {kept} rays: worst relative error of the near root, the \
         book's {:.1} ulp, c/q {:.1} ulp",
        book / eps,
        stable / eps
    );
    assert!(kept > 100, "{kept} rays");
    assert_eq!(format!("{:.0} {:.0}", book / eps, stable / eps), "31 2");
    assert!(stable < 4.0 * eps, "c/q lost digits: {stable:.1e}");
    assert!(
        book > 4.0 * stable,
        "the book's root held: {book:.1e} against {stable:.1e}"
    );
}
