//! Snapshots of chapters 7 to 11 at a reduced size and sample count, and what holds across them:
//! every material of every scene shows in its snapshot, and threads do not change the bytes.

use common::book::camera::ThinLens;
use common::book::diffuse::Diffuse;
use common::book::hittable::HittableList;
use common::book::image::Gamma;
use common::book::material::Material;
use common::book::sphere::Sphere;
use common::book::trace::Tracer;
use common::plumbing::render::RenderSettings;
use insta::assert_snapshot;
use weekend_tests::{ppm_bytes, summary};

/// A quarter of the book's pixels at a quarter of its samples: the whole file runs in seconds.
fn reduced() -> RenderSettings {
    RenderSettings::new(100, 50).jittered(25).seed(1)
}

type World = HittableList<Sphere<Material>>;

#[test]
fn ch07_diffuse() {
    let s = reduced();
    let r = ch07_diffuse::render_diffuse(Diffuse::InBall, &s, None);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch07_diffuse_lambertian() {
    let s = reduced();
    let r = ch07_diffuse::render_diffuse(Diffuse::Lambertian, &s, None);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch08_metal() {
    let s = reduced();
    let r = ch08_metal::render_metal(&s, None);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch09_dielectric() {
    let s = reduced();
    let r = ch09_dielectric::render_dielectric(&s, None);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch10_camera_fov() {
    let s = reduced();
    let r = ch10_camera::render_camera(ch10_camera::Scene::Fov, &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch10_camera_look_at() {
    let s = reduced();
    let r = ch10_camera::render_camera(ch10_camera::Scene::LookAt, &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch10_camera_zoom() {
    let s = reduced();
    let r = ch10_camera::render_camera(ch10_camera::Scene::Zoom, &s);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

#[test]
fn ch11_defocus() {
    let s = reduced();
    let r = ch11_defocus::render_defocus(&s, None);
    assert_snapshot!(summary(&s, &r.image, Gamma::Two));
}

/// Every one-parameter change to one material of `world`: each albedo channel nudged by 0.05
/// (toward the middle, so it stays in [0, 1]), each fuzz by 0.05 and each refractive index by
/// 0.05, with a label saying which.
fn material_mutations(world: &World) -> Vec<(String, World)> {
    let nudge = |x: f64| if x > 0.5 { x - 0.05 } else { x + 0.05 };
    let mut out = Vec::new();
    for (k, sphere) in world.objects.iter().enumerate() {
        let mut changed = Vec::new();
        match sphere.material {
            Material::Lambertian { albedo, diffuse } => {
                for c in 0..3 {
                    let mut a = [albedo.x, albedo.y, albedo.z];
                    a[c] = nudge(a[c]);
                    let albedo = common::Color::new(a[0], a[1], a[2]);
                    changed.push((
                        format!("albedo[{c}]"),
                        Material::Lambertian { albedo, diffuse },
                    ));
                }
            }
            Material::Metal { albedo, fuzz } => {
                for c in 0..3 {
                    let mut a = [albedo.x, albedo.y, albedo.z];
                    a[c] = nudge(a[c]);
                    let albedo = common::Color::new(a[0], a[1], a[2]);
                    changed.push((format!("albedo[{c}]"), Material::Metal { albedo, fuzz }));
                }
                let fuzz = nudge(fuzz);
                changed.push(("fuzz".into(), Material::Metal { albedo, fuzz }));
            }
            Material::Dielectric {
                refractive_index,
                reflectance,
            } => {
                let refractive_index = refractive_index - 0.05;
                let glass = Material::Dielectric {
                    refractive_index,
                    reflectance,
                };
                changed.push(("refractive index".into(), glass));
            }
        }
        for (what, material) in changed {
            let mut w = world.clone();
            w.objects[k].material = material;
            out.push((format!("sphere {k} {what}"), w));
        }
    }
    out
}

/// Asserts that every material mutation of `world` changes the snapshot `render` gives.
fn assert_every_material_shows(name: &str, world: &World, render: impl Fn(&World) -> String) {
    let original = render(world);
    let mutations = material_mutations(world);
    assert!(mutations.len() >= world.objects.len());
    for (what, mutated) in mutations {
        assert_ne!(
            render(&mutated),
            original,
            "{name}: {what} leaves the snapshot unchanged"
        );
    }
}

/// Smaller than the snapshots, as this renders each scene once per parameter.
fn mutation_settings() -> RenderSettings {
    RenderSettings::new(50, 25).jittered(8).seed(1)
}

#[test]
fn every_material_of_chapters_8_and_9_shows_in_the_snapshot() {
    let s = mutation_settings();
    let snap = |r: common::plumbing::render::Rendered| summary(&s, &r.image, Gamma::Two);
    assert_every_material_shows("ch08", &ch08_metal::world(), |w| {
        snap(ch08_metal::render_world(w, &Tracer::BOOK, &s))
    });
    assert_every_material_shows("ch09", &ch09_dielectric::world(), |w| {
        snap(ch09_dielectric::render_world(w, &Tracer::BOOK, &s))
    });
}

#[test]
fn every_material_of_chapters_10_and_11_shows_in_the_snapshot() {
    use ch10_camera::Scene;
    let s = mutation_settings();
    let aspect = s.aspect();
    let snap = |r: common::plumbing::render::Rendered| summary(&s, &r.image, Gamma::Two);
    for scene in [Scene::Fov, Scene::LookAt, Scene::Zoom] {
        let camera = ch10_camera::camera(scene, aspect);
        assert_every_material_shows(
            &format!("ch10 {scene:?}"),
            &ch10_camera::world(scene),
            |w| snap(ch10_camera::render_view(w, &camera, &s)),
        );
    }
    let camera = ch11_defocus::camera(aspect);
    assert_every_material_shows("ch11", &ch09_dielectric::world(), |w| {
        snap(ch11_defocus::render_lens(
            w,
            &camera,
            &Tracer::BOOK,
            &ThinLens,
            &s,
        ))
    });
}

#[test]
fn ch07_depends_on_the_diffuse_direction() {
    // Chapter 7 has no materials: its one choice is how a bounce picks its direction.
    let s = mutation_settings();
    let book = ch07_diffuse::render_diffuse(Diffuse::InBall, &s, None).image;
    let exact = ch07_diffuse::render_diffuse(Diffuse::Lambertian, &s, None).image;
    assert_ne!(ppm_bytes(&book, Gamma::Two), ppm_bytes(&exact, Gamma::Two));
}

#[test]
fn ch07_paths_stay_far_from_the_bounce_cap() {
    // The cap stands in for the book's unlimited recursion only if no path reaches it.
    let world = ch05_normals::world();
    let camera = common::Camera::AXIS_ALIGNED;
    let mut rng = common::book::random::pixel_rng(7, 0);
    let mut longest = 0;
    let mut total = 0u64;
    let n = 200_000;
    for k in 0..n {
        // One ray through each point of a 500 × 400 grid over the whole image.
        let (u, v) = (f64::from(k % 500) / 500.0, f64::from(k / 500) / 400.0);
        let ray = camera.get_ray(u, v);
        let path =
            ch07_diffuse::trace_path(&ray, &world, Diffuse::InBall, ch07_diffuse::T_MIN, &mut rng);
        longest = longest.max(path.bounces);
        total += u64::from(path.bounces);
    }
    eprintln!(
        "longest path {longest} bounces, mean {:.3}, cap {}",
        total as f64 / f64::from(n),
        ch07_diffuse::MAX_BOUNCES
    );
    assert!(longest > 3, "the paths do bounce");
    // The longest of these paths is about 100 bounces (rays trapped where the sphere meets the
    // ground): the cap is ten times that.
    assert!(
        longest < ch07_diffuse::MAX_BOUNCES / 4,
        "a path of {longest} bounces"
    );
}

#[test]
fn ch11_same_seed_gives_the_same_bytes_on_1_2_or_7_threads() {
    let bytes = |threads, seed| {
        let s = RenderSettings::new(61, 37)
            .jittered(9)
            .seed(seed)
            .threads(threads);
        ppm_bytes(&ch11_defocus::render_defocus(&s, None).image, Gamma::Two)
    };
    let one = bytes(1, 5);
    assert_eq!(one, bytes(2, 5));
    assert_eq!(one, bytes(7, 5));
    // And a different seed does change the image, so the comparison is not vacuous.
    assert_ne!(one, bytes(1, 6));
}
