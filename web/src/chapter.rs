//! Beyond the book: each chapter's picture, drawn by that chapter's own render function with
//! the settings a page asks for, and the gamma its binary writes it with.

use crate::live::Live;
use check::scene::Scene;
use common::book::image::Gamma;
use common::plumbing::render::{RenderSettings, Rendered};

/// The gamma `live`'s chapter binary writes its picture with.
#[must_use]
pub fn draw_gamma(live: &Live) -> Gamma {
    if let Some(stage) = live.scene.stage() {
        return stage.levels.gamma();
    }
    match live.scene.chapter() {
        1..=6 => Gamma::Linear,
        _ => live
            .exhibit
            .map_or(Gamma::Two, common::museum::bug::Exhibit::gamma),
    }
}

/// Renders `live`'s picture with `settings` as its chapter's binary does; returns it and the
/// gamma the binary would write it with.
#[must_use]
pub fn draw(live: &Live, settings: &RenderSettings) -> (Rendered, Gamma) {
    let exhibit = live.exhibit;
    let gamma = draw_gamma(live);
    match live.scene {
        Scene::Ch01 => (ch01_output_image::render_gradient(settings), Gamma::Linear),
        Scene::Ch02 => (ch02_vec3::render_gradient(settings), Gamma::Linear),
        Scene::Ch03 => (ch03_rays_background::render_sky(settings), Gamma::Linear),
        Scene::Ch04 => (ch04_sphere::render_sphere(settings), Gamma::Linear),
        Scene::Ch05Single | Scene::Ch05World => {
            let scene = match live.scene {
                Scene::Ch05Single => ch05_normals::Scene::Single,
                _ => ch05_normals::Scene::World,
            };
            (ch05_normals::render_normals(scene, settings), Gamma::Linear)
        }
        Scene::Ch06 => (
            ch06_antialiasing::render_antialiased(settings),
            Gamma::Linear,
        ),
        Scene::Ch07 => (
            ch07_diffuse::render_diffuse(live.diffuse, settings, exhibit),
            gamma,
        ),
        Scene::Ch08 => (ch08_metal::render_metal(settings, exhibit), gamma),
        Scene::Ch09 => (ch09_dielectric::render_dielectric(settings, exhibit), gamma),
        Scene::Ch10Fov | Scene::Ch10LookAt | Scene::Ch10Zoom => {
            let scene = match live.scene {
                Scene::Ch10Fov => ch10_camera::Scene::Fov,
                Scene::Ch10LookAt => ch10_camera::Scene::LookAt,
                _ => ch10_camera::Scene::Zoom,
            };
            (ch10_camera::render_camera(scene, settings), Gamma::Two)
        }
        Scene::Ch11 => (ch11_defocus::render_defocus(settings, exhibit), gamma),
        Scene::Ch12 => {
            use ch12_cover::scene::{BOOK_GRID, Layout, world_on_grid};
            let world = world_on_grid(Layout::Book, BOOK_GRID);
            let rendered = ch12_cover::render_with(world, ch12_cover::Accel::Bvh, settings);
            (rendered, Gamma::Two)
        }
        // A later edition's image, as `chNN --edition` renders it.
        Scene::Later(later) => (
            common::editions::picture::render_stage(later.stage(), settings),
            gamma,
        ),
    }
}
