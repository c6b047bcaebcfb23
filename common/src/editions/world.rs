//! The editions (beyond the 2016 book): the spheres of each traced stage, in the order the
//! editions' listings add them (the order decides only ties).

use crate::book::hittable::HittableList;
use crate::book::material::Material;
use crate::book::sphere::Sphere;
use crate::book::vec3::{Color, Point3};
use crate::editions::cover::{self, Surface};
use crate::editions::crt::{GlibcRand, MsvcRand};
use crate::editions::stage::{Rand, World};

/// The sphere on the ground, without materials: the normals images.
#[must_use]
pub fn on_the_ground() -> HittableList<Sphere> {
    [
        (Point3::new(0.0, 0.0, -1.0), 0.5),
        (Point3::new(0.0, -100.5, -1.0), 100.0),
    ]
    .into_iter()
    .map(|(c, r)| Sphere::new(c, r))
    .collect()
}

fn ball(x: f64, y: f64, z: f64, radius: f64, material: Material) -> Sphere<Material> {
    Sphere::with_material(Point3::new(x, y, z), radius, material)
}

/// The spheres of `world`.
#[must_use]
pub fn spheres(world: World) -> HittableList<Sphere<Material>> {
    let matte = |r, g, b| Material::lambertian(Color::new(r, g, b));
    let ground = ball(0.0, -100.5, -1.0, 100.0, matte(0.8, 0.8, 0.0));
    let glass = Material::dielectric(1.5);
    let gold = |fuzz| {
        ball(
            1.0,
            0.0,
            -1.0,
            0.5,
            Material::metal(Color::new(0.8, 0.6, 0.2), fuzz),
        )
    };
    // The metal chapter's four, the centre sphere at z = `centre`.
    let metal = |centre, left, right| {
        vec![
            ground,
            ball(0.0, 0.0, centre, 0.5, matte(0.7, 0.3, 0.3)),
            ball(
                -1.0,
                0.0,
                -1.0,
                0.5,
                Material::metal(Color::splat(0.8), left),
            ),
            gold(right),
        ]
    };
    // The glass chapter's: a blue matte centre at z = `centre`, the left sphere of index
    // `left` with a sphere of (radius, index) inside it if given, the right metal of `fuzz`.
    let glassy = |centre, left, inner: Option<(f64, f64)>, fuzz| {
        let mut list = vec![
            ground,
            ball(0.0, 0.0, centre, 0.5, matte(0.1, 0.2, 0.5)),
            ball(-1.0, 0.0, -1.0, 0.5, Material::dielectric(left)),
        ];
        list.extend(inner.map(|(r, index)| ball(-1.0, 0.0, -1.0, r, Material::dielectric(index))));
        list.push(gold(fuzz));
        list
    };
    let list = match world {
        World::Diffuse(albedo) => on_the_ground()
            .objects
            .iter()
            .map(|s| {
                Sphere::with_material(
                    s.center,
                    s.radius,
                    Material::lambertian(Color::splat(albedo)),
                )
            })
            .collect(),
        World::Metal(left, right) => metal(-1.0, left, right),
        World::AllGlass => vec![
            ground,
            ball(0.0, 0.0, -1.0, 0.5, glass),
            ball(-1.0, 0.0, -1.0, 0.5, glass),
            gold(1.0),
        ],
        World::GlassFirst => {
            let glass = Material::dielectric(1.1);
            vec![
                ground,
                ball(0.0, 0.0, -1.0, 0.5, glass),
                ball(-1.0, 0.0, -1.0, 0.5, glass),
                gold(0.0),
            ]
        }
        World::Glass(bubble) => glassy(-1.0, 1.5, bubble.map(|r| (r, 1.5)), 0.0),
        World::Wide => {
            let r = std::f64::consts::FRAC_PI_4.cos();
            vec![
                ball(-r, 0.0, -1.0, r, matte(0.0, 0.0, 1.0)),
                ball(r, 0.0, -1.0, r, matte(1.0, 0.0, 0.0)),
            ]
        }
        World::Cover(rand) => cover_spheres(rand),
        World::DevMetal(left, right) => metal(-1.2, left, right),
        World::DevGlass { left, inner, fuzz } => glassy(-1.2, left, inner, fuzz),
    };
    HittableList { objects: list }
}

/// The cover's spheres from `rand`'s first numbers, `rand() / (RAND_MAX + 1.0)`.
#[must_use]
pub fn cover_spheres(rand: Rand) -> Vec<Sphere<Material>> {
    let layout = match rand {
        Rand::Glibc => {
            let mut g = GlibcRand::new();
            cover::layout(&mut || g.next_f64())
        }
        Rand::Msvc => {
            let mut m = MsvcRand::new();
            cover::layout(&mut || m.next_f64())
        }
    };
    layout
        .into_iter()
        .map(|s| {
            let material = match s.material {
                Surface::Diffuse(albedo) => Material::lambertian(albedo),
                Surface::Metal(albedo, fuzz) => Material::metal(albedo, fuzz),
                Surface::Glass(index) => Material::dielectric(index),
            };
            Sphere::with_material(s.center, s.radius, material)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hollow_sphere_follows_its_glass_and_the_covers_have_their_counts() {
        let w = spheres(World::Glass(Some(-0.4)));
        assert_eq!(w.objects.len(), 5);
        assert_eq!(w.objects[3].radius, -0.4);
        assert_eq!(cover_spheres(Rand::Glibc).len(), 487);
        assert_eq!(cover_spheres(Rand::Msvc).len(), 484);
    }

    #[test]
    fn v4s_dev_text_moves_the_centre_and_makes_the_hollow_a_bubble_by_its_index() {
        use crate::editions::Edition;
        use crate::editions::stage::{Dev, dev_world, find};
        let v4 = |image| find(Edition::V4, image).expect("a v4 image");
        let hollow = spheres(dev_world(v4(18), Dev::Text).expect("the dev hollow sphere"));
        assert_eq!(hollow.objects[1].center.z, -1.2);
        let inner = &hollow.objects[3];
        assert_eq!(
            (inner.radius, inner.material),
            (0.4, Material::dielectric(0.67))
        );
        // The camera chapter's two spheres, and v3, are as they were; the dev branch's
        // pictures are new only for Images 16 and 17.
        assert_eq!(dev_world(v4(19), Dev::Text), None);
        assert_eq!(dev_world(find(Edition::V3, 16).unwrap(), Dev::Text), None);
        let pictured: Vec<u32> = (13..=22)
            .filter(|&i| dev_world(v4(i), Dev::Picture).is_some())
            .collect();
        assert_eq!(pictured, [16, 17]);
    }
}
