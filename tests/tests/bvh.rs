//! Chapter 12 (beyond the book): the bounding volume hierarchy changes how fast the cover is
//! found, never what it looks like.

use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
use ch12_cover::{Accel, render_with};
use common::book::image::Gamma;
use common::plumbing::render::RenderSettings;
use weekend_tests::ppm_bytes;

/// Renders the cover with both accelerations; panics unless every linear value is the same.
fn assert_same_image(layout: Layout, grid: i32, settings: &RenderSettings) {
    let list = render_with(world_on_grid(layout, grid), Accel::List, settings);
    let bvh = render_with(world_on_grid(layout, grid), Accel::Bvh, settings);
    // Bit for bit in linear colour, which is stronger than equal bytes after gamma.
    let bits = |r: &common::plumbing::render::Rendered| -> Vec<[u64; 3]> {
        let pixels = r.image.pixels().iter();
        pixels
            .map(|c| [c.x.to_bits(), c.y.to_bits(), c.z.to_bits()])
            .collect()
    };
    assert!(bits(&list) == bits(&bvh), "linear pixels differ");
    assert_eq!(list.stats.rays, bvh.stats.rays);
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
