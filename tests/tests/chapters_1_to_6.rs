//! Snapshots of chapters 1 to 6 at the book's settings, and what holds across them.

use common::book::image::Gamma;
use common::plumbing::render::RenderSettings;
use insta::assert_snapshot;
use weekend_tests::{ppm_bytes, summary};

fn book() -> RenderSettings {
    RenderSettings::new(200, 100)
}

#[test]
fn ch01_output_image() {
    let s = book();
    let r = ch01_output_image::render_gradient(&s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn ch02_vec3_prints_chapter_1s_bytes() {
    let s = book();
    let one = ch01_output_image::render_gradient(&s).image;
    let two = ch02_vec3::render_gradient(&s).image;
    assert_eq!(
        ppm_bytes(&one, Gamma::Linear),
        ppm_bytes(&two, Gamma::Linear)
    );
    assert_snapshot!(summary(&s, &two, Gamma::Linear));
}

#[test]
fn ch03_rays_background() {
    let s = book();
    let r = ch03_rays_background::render_sky(&s);
    assert_eq!(r.stats.rays, 200 * 100);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn ch04_sphere() {
    let s = book();
    let r = ch04_sphere::render_sphere(&s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn ch05_normals_single() {
    let s = book();
    let r = ch05_normals::render_normals(ch05_normals::Scene::Single, &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn ch05_normals_world() {
    let s = book();
    let r = ch05_normals::render_normals(ch05_normals::Scene::World, &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn ch06_antialiasing() {
    let s = book().jittered(ch06_antialiasing::SAMPLES).seed(1);
    let r = ch06_antialiasing::render_antialiased(&s);
    assert_eq!(r.stats.rays, 200 * 100 * 100);
    assert_snapshot!(summary(&s, &r.image, Gamma::Linear));
}

#[test]
fn the_same_seed_gives_the_same_bytes_on_1_2_or_7_threads() {
    let bytes = |threads| {
        let s = RenderSettings::new(61, 37)
            .jittered(9)
            .seed(5)
            .threads(threads);
        ppm_bytes(
            &ch06_antialiasing::render_antialiased(&s).image,
            Gamma::Linear,
        )
    };
    let one = bytes(1);
    assert_eq!(one, bytes(2));
    assert_eq!(one, bytes(7));
    // And a different seed does change the image, so the comparison is not vacuous.
    let s = RenderSettings::new(61, 37).jittered(9).seed(6);
    assert_ne!(
        one,
        ppm_bytes(
            &ch06_antialiasing::render_antialiased(&s).image,
            Gamma::Linear
        )
    );
}

#[test]
fn antialiasing_converges_to_the_pixel_average_of_chapter_5() {
    // With many jittered samples a pixel tends to chapter 5's colour averaged over the pixel's
    // area. The average is taken at the centres of a 10 × 10 grid of sub-pixels, exact to about
    // 0.011 here; chapter 5's own pixel corners would be off by up to 0.067 where the sphere
    // meets the ground, a bias that failed about 6 % of seeds at the limit below.
    let (w, h) = (40, 20);
    let s = RenderSettings::new(w, h).jittered(400).seed(2);
    let aa = ch06_antialiasing::render_antialiased(&s).image;
    let world = ch05_normals::world();
    let mut worst: f64 = 0.0;
    for j in 0..h {
        for i in 0..w {
            let mut mean = common::Color::ZERO;
            for dj in 0..10 {
                for di in 0..10 {
                    let u = (f64::from(i) + (f64::from(di) + 0.5) / 10.0) / f64::from(w);
                    let v = (f64::from(j) + (f64::from(dj) + 0.5) / 10.0) / f64::from(h);
                    let ray = ch03_rays_background::get_ray(u, v);
                    mean += ch05_normals::color(&ray, &world);
                }
            }
            let d = aa.get(i, j) - mean / 100.0;
            worst = worst.max(d.x.abs().max(d.y.abs()).max(d.z.abs()));
        }
    }
    // 400 samples of a colour in [0, 1]: the standard error is at most 0.025 (at an edge whose
    // two sides differ by 0.6, 0.015), so 0.1 is 6 errors of the worst edge pixel past the
    // grid's own error. Over 300 seeds the worst pixel was at most 0.071.
    eprintln!("worst pixel differs by {worst:.4}");
    assert!(worst < 0.1, "worst pixel differs by {worst}");
}
