use check::asked::*;
use common::editions::Edition;

#[test]
fn an_editions_image_is_one_scene_and_its_chapter_the_images_in_it() {
    let image = Asked {
        edition: Some(Edition::V4),
        image: Some(9),
        ..Asked::default()
    };
    let (one, among) = image.scenes().unwrap();
    assert_eq!(one.and_then(|s| s.stage()).map(|s| s.image), Some(9));
    assert!(among.is_none());
    let chapter = Asked {
        edition: Some(Edition::V4),
        chapter: Some(9),
        ..Asked::default()
    };
    let (none, among) = chapter.scenes().unwrap();
    assert!(none.is_none());
    let among = among.unwrap();
    assert!(!among.is_empty());
    assert!(
        among
            .iter()
            .all(|s| s.stage().is_some_and(|s| s.chapter_number() == 9))
    );
    let missing = Asked {
        image: Some(99),
        ..image
    };
    let e = missing.scenes().unwrap_err();
    assert!(
        e.starts_with("--image 99: v4's images are 1 (chapter 2)"),
        "{e}"
    );
    let past = Asked {
        chapter: Some(13),
        ..Asked::default()
    };
    assert!(past.scenes().unwrap_err().contains("1 to 12"));
}
