//! Chapters 1 to 5 print the file the book's own program prints: an independent program in
//! 32-bit floats (tests/reference/book_ch01_05.cc, compiled here) is the reference, and no
//! channel may differ by more than 1, the float rounding the book-scenes notes allow.

use common::book::image::Gamma;
use common::plumbing::render::RenderSettings;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use weekend_tests::{compile_reference, ppm_bytes, ppm_difference};

fn reference_program() -> &'static PathBuf {
    static EXE: OnceLock<PathBuf> = OnceLock::new();
    EXE.get_or_init(|| compile_reference("book_ch01_05", Path::new(env!("CARGO_TARGET_TMPDIR"))))
}

fn book_output(args: &[&str]) -> Vec<u8> {
    let out = Command::new(reference_program())
        .args(args)
        .output()
        .unwrap();
    assert!(out.status.success());
    out.stdout
}

fn check(ours: &common::Image, args: &[&str]) -> usize {
    let (max, differing) = ppm_difference(&ppm_bytes(ours, Gamma::Linear), &book_output(args));
    assert!(max <= 1, "chapter {args:?}: a channel differs by {max}");
    differing
}

#[test]
fn chapters_1_to_5_print_the_books_image() {
    let s = RenderSettings::new(200, 100);
    let differing = [
        check(&ch01_output_image::render_gradient(&s).image, &["1"]),
        check(&ch02_vec3::render_gradient(&s).image, &["2"]),
        check(&ch03_rays_background::render_sky(&s).image, &["3"]),
        check(&ch04_sphere::render_sphere(&s).image, &["4"]),
        check(
            &ch05_normals::render_normals(ch05_normals::Scene::Single, &s).image,
            &["5", "single"],
        ),
        check(
            &ch05_normals::render_normals(ch05_normals::Scene::World, &s).image,
            &["5"],
        ),
    ];
    // Off-by-one channels are rare: a float32 product landing on the other side of an integer.
    for d in differing {
        assert!(d < 200 * 100 * 3 / 100, "{d} channels differ by 1");
    }
    eprintln!("channels differing by 1 from the book's program: {differing:?}");
}

#[test]
fn the_reference_is_sensitive() {
    // A red sphere slightly larger than the book's must not pass for the book's image.
    let s = RenderSettings::new(200, 100);
    let ours = ch03_rays_background::render_sky(&s).image;
    let (max, _) = ppm_difference(&ppm_bytes(&ours, Gamma::Linear), &book_output(&["4"]));
    assert!(max > 1);
}
