use check::scene::*;

#[test]
fn chapters_and_scenes_by_name() {
    assert_eq!(Scene::of_chapter(10, None), Ok(Scene::Ch10Zoom));
    assert_eq!(Scene::of_chapter(5, Some("single")), Ok(Scene::Ch05Single));
    assert!(Scene::of_chapter(13, None).is_err());
    assert!(Scene::of_chapter(0, None).is_err());
    let e = Scene::of_chapter(10, Some("wide")).unwrap_err();
    assert_eq!(
        e,
        "chapter 10 has no scene wide; its scenes are fov, look-at, zoom"
    );
    assert_eq!(Scene::Ch10LookAt.label(), "ch10-camera look-at");
}
