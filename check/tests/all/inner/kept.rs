use check::chapters::{Moments, Variant};
use check::kept::*;
use check::scene::Scene;
use common::plumbing::render::RenderSettings;

fn blank(width: u32, height: u32) -> Moments {
    let n = (width * height) as usize;
    Moments {
        width,
        height,
        mean: vec![[0.5; 3]; n],
        variance: vec![[0.0; 3]; n],
        raw_variance: vec![[0.0; 3]; n],
        samples: 1,
        grouped: None,
    }
}

#[test]
fn a_render_is_drawn_once_per_key_and_the_oldest_let_go_past_the_limit() {
    let drawn = std::cell::Cell::new(0);
    // A size no other test of this process renders at, so its keys are this test's own.
    let s = RenderSettings::new(1001, 1).seed(7);
    let get = |variant: Variant, grouped, s: &RenderSettings| {
        render(Scene::Ch07, variant, s, grouped, || {
            drawn.set(drawn.get() + 1);
            blank(s.width, s.height)
        })
    };
    get(Variant::default(), None, &s);
    get(Variant::default(), None, &s);
    assert_eq!(drawn.get(), 1, "kept: drawn once");
    get(Variant::default(), Some((10, 255)), &s);
    get(Variant::default(), None, &s.clone().seed(8));
    assert_eq!(drawn.get(), 3, "another grouping or seed is another render");
    // Past the limit in pixels, the first is let go and drawn again.
    let big = RenderSettings::new(1000, PIXELS as u32 / 1000).seed(7);
    get(Variant::default(), None, &big);
    get(Variant::default(), None, &s);
    assert_eq!(drawn.get(), 5);
}
