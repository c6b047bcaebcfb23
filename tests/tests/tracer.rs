//! `Tracer::BOOK` is the book's `ray_color`, bit for bit, so the tests that use the tracer
//! measure what the chapters render.

use common::render::{RenderSettings, render};
use common::trace::{MAX_DEPTH, Tracer, ray_color};
use weekend_tests::scenes::{ch08, ch09};

#[test]
fn the_book_tracer_is_ray_color() {
    for scene in [ch08(), ch09()] {
        let settings = RenderSettings::new(40, 20).jittered(8).seed(3);
        let a = render(&settings, |u, v, s| {
            ray_color(&scene.camera.get_ray(u, v), &scene.world, MAX_DEPTH, s)
        });
        let b = render(&settings, |u, v, s| {
            Tracer::BOOK.ray_color(&scene.camera.get_ray(u, v), &scene.world, s)
        });
        assert_eq!(a.image, b.image);
        assert_eq!(a.stats.rays, b.stats.rays);
    }
}
