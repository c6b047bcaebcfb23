//! Chapter 12 (beyond the book): the bounding volume hierarchy, walked by two pixels' paths at
//! a time, changes how fast the cover is found, never what it looks like.

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, render_with};
use common::book::hittable::HittableList;
use common::book::image::Gamma;
use common::book::material::Material;
use common::book::sampling::Sampling;
use common::book::sphere::Sphere;
use common::book::vec3::{Color, Point3};
use common::plumbing::render::RenderSettings;
use weekend_tests::ppm_bytes;

/// Renders the cover with both accelerations; panics unless every linear value is the same.
fn assert_same_image(layout: Layout, grid: i32, settings: &RenderSettings) {
    assert_same_render(&world_on_grid(layout, grid), settings);
}

/// Renders `world` with both accelerations (the tree's in pairs of pixels); panics unless every
/// linear value, the rays and the non-finite samples left out are the same.
fn assert_same_render(world: &HittableList<Sphere<Material>>, settings: &RenderSettings) {
    let list = render_with(world.clone(), Accel::List, settings);
    let bvh = render_with(world.clone(), Accel::Bvh, settings);
    // Bit for bit in linear colour, which is stronger than equal bytes after gamma.
    let bits = |r: &common::plumbing::render::Rendered| -> Vec<[u64; 3]> {
        let pixels = r.image.pixels().iter();
        pixels
            .map(|c| [c.x.to_bits(), c.y.to_bits(), c.z.to_bits()])
            .collect()
    };
    assert!(bits(&list) == bits(&bvh), "linear pixels differ");
    assert_eq!(list.stats.rays, bvh.stats.rays);
    assert_eq!(list.stats.non_finite, bvh.stats.non_finite);
    assert_eq!(
        ppm_bytes(&list.image, Gamma::Two),
        ppm_bytes(&bvh.image, Gamma::Two)
    );
}

#[test]
fn the_book_cover_is_the_same_with_and_without_the_bvh() {
    let settings = RenderSettings::new(90, 60).jittered(4).seed(3);
    assert_same_image(Layout::Book, BOOK_GRID, &settings);
}

#[test]
fn a_denser_seeded_cover_is_the_same_with_and_without_the_bvh() {
    let settings = RenderSettings::new(48, 32).jittered(2).seed(11);
    assert_same_image(Layout::Seeded(5), 40, &settings);
}

#[test]
fn the_cover_in_pairs_is_the_same_on_two_threads_stratified_and_with_a_row_of_odd_width() {
    // 45 pixels a row: each row's last pixel is traced without a partner.
    let mut settings = RenderSettings::new(45, 30).seed(2).threads(2);
    settings.sampling = Sampling::Stratified { samples: 6 };
    assert_same_image(Layout::Book, BOOK_GRID, &settings);
}

#[test]
fn non_finite_samples_are_left_out_alike_in_pairs() {
    // A NaN albedo turns every path that bounces off it into NaNs, left out and counted.
    let mut world = world_on_grid(Layout::Book, BOOK_GRID);
    world.add(Sphere::with_material(
        Point3::new(4.0, 1.0, 0.0),
        1.2,
        Material::lambertian(Color::splat(f64::NAN)),
    ));
    let settings = RenderSettings::new(60, 40).jittered(3).seed(4);
    let r = render_with(world.clone(), Accel::Bvh, &settings);
    assert!(
        r.stats.non_finite > 100,
        "{} non-finite",
        r.stats.non_finite
    );
    assert_same_render(&world, &settings);
}
