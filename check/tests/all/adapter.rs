//! The check's adapter renders the book's picture exactly as each chapter does: bit for bit, at
//! a small size, for every scene. So what the check expects is what the chapters draw.

use ch12_cover::scene::Layout;
use check::Scene;
use check::chapters::{self, Variant};
use common::book::image::Image;
use common::plumbing::render::RenderSettings;

fn chapter(scene: Scene, s: &RenderSettings) -> Image {
    use ch05_normals::Scene as Five;
    use ch10_camera::Scene as Ten;
    match scene {
        Scene::Ch01 => ch01_output_image::render_gradient(s).image,
        Scene::Ch02 => ch02_vec3::render_gradient(s).image,
        Scene::Ch03 => ch03_rays_background::render_sky(s).image,
        Scene::Ch04 => ch04_sphere::render_sphere(s).image,
        Scene::Ch05Single => ch05_normals::render_normals(Five::Single, s).image,
        Scene::Ch05World => ch05_normals::render_normals(Five::World, s).image,
        Scene::Ch06 => ch06_antialiasing::render_antialiased(s).image,
        Scene::Ch07 => ch07_diffuse::render_diffuse(Default::default(), s, None).image,
        Scene::Ch08 => ch08_metal::render_metal(s, None).image,
        Scene::Ch09 => ch09_dielectric::render_dielectric(s, None).image,
        Scene::Ch10Fov => ch10_camera::render_camera(Ten::Fov, s).image,
        Scene::Ch10LookAt => ch10_camera::render_camera(Ten::LookAt, s).image,
        Scene::Ch10Zoom => ch10_camera::render_camera(Ten::Zoom, s).image,
        Scene::Ch11 => ch11_defocus::render_defocus(s, None).image,
        Scene::Ch12 => {
            let world = ch12_cover::scene::world(Layout::Book);
            ch12_cover::render_with(world, ch12_cover::Accel::Bvh, s).image
        }
        // What `chNN --edition` renders.
        Scene::Later(l) => common::editions::picture::render_stage(l.stage(), s).image,
    }
}

#[test]
fn the_adapter_renders_every_scene_as_its_chapter_does() {
    for scene in Scene::every() {
        let s = chapters::settings(scene, 12, 6, 16, 3);
        let ours = chapters::moments(scene, Variant::default(), &s);
        let theirs = chapter(scene, &s);
        let theirs: Vec<[f64; 3]> = theirs.pixels().iter().map(|c| [c.x, c.y, c.z]).collect();
        assert_eq!(ours.mean, theirs, "{scene:?}");
    }
}

#[test]
fn a_variant_changes_the_picture() {
    let s = chapters::settings(Scene::Ch09, 12, 6, 16, 3);
    let book = chapters::moments(Scene::Ch09, Variant::default(), &s);
    let glass = Variant {
        exhibit: Some(common::museum::bug::Bug::GlassAttenuation.shown()),
        ..Variant::default()
    };
    assert_ne!(chapters::moments(Scene::Ch09, glass, &s).mean, book.mean);
}
