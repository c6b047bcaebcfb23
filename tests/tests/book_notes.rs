//! What the book's pages say about the 2016 text of chapters 1 to 6, measured: each test is cited
//! by the page that makes the claim.

use common::book::camera::Camera;
use common::book::vec3::Point3;

const NX: u32 = 200;
const NY: u32 = 100;

/// Whether the book's chapter 4 test says the camera ray through pixel corner (i, j) meets the
/// sphere of radius 0.5 at `center`.
fn chapter_4_hits(center: Point3, i: u32, j: u32) -> bool {
    let ray =
        Camera::AXIS_ALIGNED.get_ray(f64::from(i) / f64::from(NX), f64::from(j) / f64::from(NY));
    ch04_sphere::hit_sphere(center, 0.5, &ray)
}

fn ahead() -> Point3 {
    Point3::new(0.0, 0.0, -1.0)
}

#[test]
fn chapter_4_sees_a_sphere_behind_the_camera() {
    let behind = Point3::new(0.0, 0.0, 1.0);
    let mut hits = 0;
    for j in 0..NY {
        for i in 0..NX {
            let h = chapter_4_hits(ahead(), i, j);
            assert_eq!(h, chapter_4_hits(behind, i, j), "pixel ({i}, {j})");
            hits += u32::from(h);
        }
    }
    // Not vacuous: the disc covers its silhouette. Seen from the eye at distance 1, a sphere of
    // radius 0.5 spans radius 0.5/√0.75 on the image plane, 50 pixels per unit; the count may
    // differ from the area by at most about the perimeter's pixels.
    let radius = 50.0 * 0.5 / 0.75_f64.sqrt();
    let area = std::f64::consts::PI * radius * radius;
    let perimeter = 2.0 * std::f64::consts::PI * radius;
    assert!(
        (f64::from(hits) - area).abs() < perimeter,
        "{hits} pixels hit, the silhouette covers {area:.0}"
    );
    // Chapter 5's root finder reports that sphere behind the camera: a negative t.
    let centre_ray = Camera::AXIS_ALIGNED.get_ray(0.5, 0.5);
    let t = ch05_normals::hit_sphere(behind, 0.5, &centre_ray).expect("the line meets it");
    assert!(t < 0.0, "t = {t}");
}

#[test]
fn a_tangent_test_of_ge_or_gt_changes_no_pixel_of_chapter_4() {
    // Chapter 4 asks discriminant > 0, chapter 5 discriminant >= 0: on this grid no ray is
    // tangent, so both draw the same disc.
    let mut hits = 0;
    for j in 0..NY {
        for i in 0..NX {
            let ray = Camera::AXIS_ALIGNED
                .get_ray(f64::from(i) / f64::from(NX), f64::from(j) / f64::from(NY));
            let strict = ch04_sphere::hit_sphere(ahead(), 0.5, &ray);
            assert_eq!(
                strict,
                ch05_normals::hit_sphere(ahead(), 0.5, &ray).is_some()
            );
            hits += u32::from(strict);
        }
    }
    assert!(hits > 0);
}

#[test]
fn the_books_images_are_sampled_at_pixel_corners() {
    // The sphere is centred in the view. Sampling at pixel corners (u = i/nx), column i mirrors
    // column nx − i, not nx − 1 − i as it would with centres; rows likewise.
    let mut off_by_half = 0;
    for j in 0..NY {
        for i in 0..NX {
            let h = chapter_4_hits(ahead(), i, j);
            if i > 0 {
                assert_eq!(h, chapter_4_hits(ahead(), NX - i, j), "column {i}, row {j}");
            }
            if j > 0 {
                assert_eq!(h, chapter_4_hits(ahead(), i, NY - j), "column {i}, row {j}");
            }
            off_by_half += usize::from(h != chapter_4_hits(ahead(), NX - 1 - i, j));
        }
    }
    // With centres the picture would be its own mirror image; with corners it is not.
    assert!(off_by_half > 0);
    eprintln!("pixels that differ from their centre-mirror: {off_by_half}");
}
