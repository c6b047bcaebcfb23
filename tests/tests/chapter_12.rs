//! Chapter 12: the cover, pinned at a reduced size, and stable across thread counts.

use ch12_cover::render_cover;
use ch12_cover::scene::{Layout, world};
use common::book::image::Gamma;
use common::plumbing::render::RenderSettings;
use insta::assert_snapshot;
use weekend_tests::{ppm_bytes, summary};

#[test]
fn ch12_cover_book_layout() {
    let s = RenderSettings::new(120, 80).jittered(4).seed(1);
    let r = render_cover(&world(Layout::Book), &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch12_cover_seeded_layout() {
    let s = RenderSettings::new(60, 40).jittered(4).seed(1);
    let r = render_cover(&world(Layout::Seeded(7)), &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn the_cover_is_the_same_on_1_2_or_7_threads() {
    let world = world(Layout::Book);
    let bytes = |threads| {
        let s = RenderSettings::new(48, 32)
            .jittered(3)
            .seed(9)
            .threads(threads);
        ppm_bytes(&render_cover(&world, &s).image, Gamma::Two)
    };
    let one = bytes(1);
    assert_eq!(one, bytes(2));
    assert_eq!(one, bytes(7));
}
