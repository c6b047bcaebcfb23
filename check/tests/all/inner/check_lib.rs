use check::*;
use common::editions::Edition;
use common::editions::picture::{StageSampler, settings};
use common::editions::stage::find;
use common::plumbing::render::render;
use decode::Picture;
use run::Request;
use scene::Scene;

#[test]
fn what_nothing_explains_is_named_as_the_image_its_judgement_came_nearest() {
    // v3's Image 12 with one 16x16 block a few levels too red: it differs from its own
    // image by that block and from v4's Image 14, the same stage's fuzz by another method,
    // everywhere. Whichever the coarse look put first, the verdict names v3's.
    let (w, h) = (96, 54);
    let twelve = find(Edition::V3, 12).unwrap();
    let sampler = StageSampler::new(twelve, twelve.methods, w, h);
    let s = settings(twelve, w, h, 30).seed(4712);
    let rgb = render(&s, |u, v, x| sampler.color(u, v, x))
        .image
        .to_rgb8(twelve.levels.gamma());
    let mut levels: Vec<u16> = rgb.into_iter().map(u16::from).collect();
    for y in 16..32 {
        for x in 32..48 {
            let red = &mut levels[3 * (y * w as usize + x)];
            *red = (*red + 12).min(255);
        }
    }
    let picture = Picture {
        width: w,
        height: h,
        maxval: 255,
        levels,
        past_maxval: 0,
        jpeg: None,
    };
    let request = Request {
        samples: Some(30),
        ..Request::default()
    };
    let judged = |edition, image| {
        let stage = find(edition, image).unwrap();
        run::begin(&picture, Scene::of_stage(stage), &request).finish()
    };
    let (own, twin) = (judged(Edition::V3, 12), judged(Edition::V4, 14));
    assert!(
        !own.matches && !own.fully_explained(),
        "{}",
        own.book.figure
    );
    assert!(!twin.matches, "{}", twin.book.figure);
    let named = nearest_judged(vec![twin, own]);
    assert_eq!(
        named.scene.label(),
        "v3's Image 12",
        "{}",
        named.book.figure
    );
}
