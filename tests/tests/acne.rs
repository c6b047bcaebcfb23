//! Shadow acne: a scattered ray that hits its own starting surface through rounding. t_min = 0
//! shows it, the book's t_min = 0.001 holds at the book's scale but not at every scale, and the
//! fix (`AcneGuard::Offset`: re-project the hit onto the sphere, start the next ray past the
//! rounding bound along the normal) holds for radii 1e-3…1e3 at distances 1…1e4.

use common::book::acne::AcneGuard;
use common::book::diffuse::Diffuse;
use common::book::hittable::Hittable;
use common::book::image::Gamma;
use common::book::material::refract;
use common::book::random::{pixel_rng, random_unit_vector};
use common::book::trace::Tracer;
use common::plumbing::render::RenderSettings;
use common::{Ray, Sphere, Vec3};
use weekend_tests::scenes::{Scene, ch07, ch09, render_scene, rmse};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Guard {
    TMin(f64),
    Offset,
}

/// Counts, for camera rays at a sphere of radius `r` at distance `d`: (self-hits of outward
/// diffuse rays, refracted rays that miss the far wall, rays tried).
fn acne(r: f64, d: f64, guard: Guard, rays: u32) -> (u32, u32, u32) {
    let centre = d * Vec3::new(0.3, 0.2, -1.0).normalize();
    let sphere = Sphere::new(centre, r);
    let mut rng = pixel_rng(0xAC4E, (r * 1e3) as u64 ^ ((d as u64) << 32));
    let (mut self_hits, mut lost) = (0, 0);
    for _ in 0..rays {
        // Aim at a point inside the near half of the sphere.
        let mut u = random_unit_vector(&mut rng);
        if u.dot(centre) > 0.0 {
            u = -u;
        }
        let ray = Ray::new(Vec3::ZERO, centre + 0.99 * r * u);
        let (n, t_min, out_origin, in_origin) = match guard {
            Guard::TMin(t) => {
                let rec = sphere.hit(&ray, t, f64::INFINITY).expect("aimed inside");
                (rec.normal, t, rec.p, rec.p)
            }
            Guard::Offset => {
                let (rec, bound) = sphere.hit_bounded(&ray, 0.0, f64::INFINITY).unwrap();
                let step = 2.0 * bound * rec.normal;
                (rec.normal, 0.0, rec.p + step, rec.p - step)
            }
        };
        // Outward: any hit at all on this convex sphere is a self-hit.
        let out = Ray::new(out_origin, Diffuse::InBall.direction(n, &mut rng));
        self_hits += u32::from(sphere.hit(&out, t_min, f64::INFINITY).is_some());
        // Inward, refracted into glass: it must reach the far wall, at least 1.49 r away.
        let inward = Ray::new(in_origin, refract(ray.direction, n, 1.0 / 1.5).unwrap());
        let far = sphere.hit(&inward, t_min, f64::INFINITY);
        lost += u32::from(far.is_none_or(|h| h.t * inward.direction.length() < 1.4 * r));
    }
    (self_hits, lost, rays)
}

const RADII: [f64; 7] = [1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3];
const DISTANCES: [f64; 5] = [1.0, 1e1, 1e2, 1e3, 1e4];

#[test]
fn the_offset_fix_holds_at_every_scale() {
    let (mut total, mut tried) = (0, 0);
    for r in RADII {
        for d in DISTANCES.into_iter().filter(|&d| d >= 2.0 * r) {
            let (s, l, n) = acne(r, d, Guard::Offset, 2000);
            total += s + l;
            tried += n;
            assert_eq!((s, l), (0, 0), "offset fails at r = {r}, D = {d}");
        }
    }
    eprintln!("offset: {total} self-hits or lost far walls in {tried} rays");
}

#[test]
fn t_min_zero_shows_acne_and_0_001_holds_only_at_the_books_scale() {
    let mut zero_worst: (f64, f64, f64) = (0.0, 0.0, 0.0);
    let mut zero_total = 0;
    let mut fixed_failures = Vec::new();
    for r in RADII {
        for d in DISTANCES.into_iter().filter(|&d| d >= 2.0 * r) {
            let (s, _, n) = acne(r, d, Guard::TMin(0.0), 2000);
            zero_total += s;
            let rate = f64::from(s) / f64::from(n);
            if rate > zero_worst.0 {
                zero_worst = (rate, r, d);
            }
            let (s, l, _) = acne(r, d, Guard::TMin(0.001), 2000);
            if s + l > 0 {
                fixed_failures.push((r, d, s, l));
            }
        }
    }
    eprintln!(
        "t_min 0: {zero_total} self-hits; worst rate {:.3} at r = {}, D = {}",
        zero_worst.0, zero_worst.1, zero_worst.2
    );
    eprintln!("t_min 0.001 fails (r, D, self-hits, lost far walls): {fixed_failures:?}");
    assert!(zero_total > 0, "t_min = 0 showed no acne");
    // The book's scale: its small spheres from the camera, and its ground.
    assert_eq!(acne(0.5, 1.0, Guard::TMin(0.001), 5000).0, 0);
    assert_eq!(acne(100.0, 100.5, Guard::TMin(0.001), 5000).0, 0);
    // On this grid 0.001 neither self-hits nor loses a far wall (the chord of a sphere of radius
    // 1e-3 is 1.5e-3); below it a fixed epsilon swallows the whole sphere: every refracted ray
    // of a sphere of radius 1e-4 misses its far wall, while the offset keeps them all. (Its
    // scene-level failure, lost bounces between objects, is measured in the next test.)
    assert!(fixed_failures.is_empty());
    assert_eq!(acne(1e-4, 1.0, Guard::TMin(0.001), 1000).1, 1000);
    assert_eq!(acne(1e-4, 1.0, Guard::Offset, 1000), (0, 0, 1000));
}

/// `scene` with every length multiplied by `k` (the image is unchanged in exact arithmetic).
fn scaled(k: f64) -> Scene {
    let mut s = ch07();
    for o in &mut s.world.objects {
        o.center *= k;
        o.radius *= k;
    }
    let c = &mut s.camera;
    c.origin *= k;
    c.lower_left_corner *= k;
    c.horizontal *= k;
    c.vertical *= k;
    s
}

#[test]
fn the_image_does_not_depend_on_the_scenes_scale_with_the_offset() {
    let settings = RenderSettings::new(40, 20).jittered(16).seed(9);
    let tracer = |acne| Tracer {
        acne,
        ..Tracer::BOOK
    };
    let reference = render_scene(&scaled(1.0), &tracer(AcneGuard::TMin(0.001)), &settings);
    let (mut offset_worst, mut book_worst): (f64, f64) = (0.0, 0.0);
    for k in [1e-3, 1.0, 1e3] {
        let book = render_scene(&scaled(k), &tracer(AcneGuard::TMin(0.001)), &settings);
        let fix = render_scene(&scaled(k), &tracer(AcneGuard::Offset), &settings);
        let (eb, ef) = (
            rmse(&book.image, Gamma::Two, &reference.image, Gamma::Two),
            rmse(&fix.image, Gamma::Two, &reference.image, Gamma::Two),
        );
        eprintln!("scale {k:e}: RMSE against scale 1, t_min 0.001 {eb:.2e}, offset {ef:.2e}");
        offset_worst = offset_worst.max(ef);
        book_worst = book_worst.max(eb);
    }
    // At scale 1e-3 the fixed 0.001 is the size of the scene: bounces between the spheres are
    // lost and the contact shadows vanish.
    assert!(
        book_worst > 0.02,
        "a fixed epsilon should fail at scale 1e-3"
    );
    // The same random numbers drive every scale, so the offset's images can differ only where
    // a rounding difference sends a path another way.
    assert!(
        offset_worst < 0.002,
        "offset image changes with scale: {offset_worst}"
    );
}

#[test]
fn the_offset_renders_glass_as_the_book_does_at_the_books_scale() {
    // Refracted rays must start on the inside and reflected ones on the outside: the offset
    // picks the side from the new direction, so at the book's scale its glass matches t_min
    // 0.001 but for rounding (2e-12 measured).
    let settings = RenderSettings::new(40, 20).jittered(16).seed(9);
    let tracer = |acne| Tracer {
        acne,
        ..Tracer::BOOK
    };
    let book = render_scene(&ch09(), &tracer(AcneGuard::TMin(0.001)), &settings);
    let fix = render_scene(&ch09(), &tracer(AcneGuard::Offset), &settings);
    let e = rmse(&book.image, Gamma::Two, &fix.image, Gamma::Two);
    eprintln!("chapter 9 at the book's scale: RMSE offset vs t_min 0.001 {e:.2e}");
    assert!(e < 1e-9, "{e}");
}
