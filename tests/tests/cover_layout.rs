//! The cover's layout, as the book's program lays it out (glibc's `drand48` from state 0, each
//! value drawn in that program's order and stored as an `f32`; see the book's chapter 12 page):
//! the generator, the order of draws, the sphere count and the named spheres.

use ch12_cover::scene::{BOOK_GRID, Layout, random_scene, world};
use common::book::drand48::Drand48;
use common::book::material::Material;
use common::book::sphere::Sphere;
use insta::assert_snapshot;
use std::fmt::Write;

/// One sphere as a line; every value was stored as an `f32` and prints as its shortest form.
fn describe(s: &Sphere<Material>) -> String {
    let f = |v: f64| v as f32;
    let c = s.center;
    let material = match s.material {
        Material::Lambertian { albedo: a, .. } => {
            format!("lambertian {} {} {}", f(a.x), f(a.y), f(a.z))
        }
        Material::Metal { albedo: a, fuzz } => {
            format!("metal {} {} {} fuzz {}", f(a.x), f(a.y), f(a.z), f(fuzz))
        }
        Material::Dielectric {
            refractive_index, ..
        } => format!("dielectric {refractive_index}"),
    };
    let (x, y, z, r) = (f(c.x), f(c.y), f(c.z), f(s.radius));
    format!("({x}, {y}, {z}) r {r} {material}")
}

/// Asserts that `value` is `printed` to the precision it is printed with.
fn assert_printed(value: f64, printed: &str) {
    let decimals = printed.split('.').nth(1).map_or(0, str::len) as i32;
    let stated: f64 = printed.parse().unwrap();
    let half_unit = 0.5 * 10f64.powi(-decimals);
    assert!(
        (value - stated).abs() <= half_unit * (1.0 + 1e-9),
        "{value} is not {printed}"
    );
}

/// Asserts a small Lambertian sphere's centre and albedo.
fn assert_sphere(s: &Sphere<Material>, center: [&str; 3], albedo: [&str; 3]) {
    let Material::Lambertian { albedo: a, .. } = s.material else {
        panic!("not a Lambertian: {}", describe(s));
    };
    for (v, p) in [s.center.x, s.center.y, s.center.z].into_iter().zip(center) {
        assert_printed(v, p);
    }
    for (v, p) in [a.x, a.y, a.z].into_iter().zip(albedo) {
        assert_printed(v, p);
    }
    assert_printed(s.radius, "0.2");
}

#[test]
fn the_layout_leaves_drand48_where_the_book_says() {
    let mut d = Drand48::new();
    let mut next = || d.next_f64();
    let spheres = random_scene(&mut next, BOOK_GRID);
    assert_eq!(spheres.objects.len(), 485);
    assert_eq!(d.next_f64(), 0.555_171_709_368_028_8);
}

#[test]
fn the_layout_has_the_books_counts_and_named_spheres() {
    let spheres = world(Layout::Book).objects;
    let small = &spheres[1..spheres.len() - 3];
    assert_eq!(small.len(), 481);
    let count = |f: fn(&Material) -> bool| small.iter().filter(|s| f(&s.material)).count();
    assert_eq!(count(|m| matches!(m, Material::Lambertian { .. })), 387);
    assert_eq!(count(|m| matches!(m, Material::Metal { .. })), 77);
    assert_eq!(count(|m| matches!(m, Material::Dielectric { .. })), 17);
    assert_sphere(
        &small[0],
        ["-10.962532", "0.2", "-10.999113"],
        ["0.256641805", "0.00842960086", "0.0644043013"],
    );
    assert_sphere(
        small.last().unwrap(),
        ["10.3004627", "0.2", "10.1631088"],
        ["0.171434909", "0.805646718", "0.447533101"],
    );
}

#[test]
fn the_whole_layout_one_sphere_a_line() {
    let mut text = String::new();
    for s in &world(Layout::Book).objects {
        writeln!(text, "{}", describe(s)).unwrap();
    }
    assert_snapshot!(text);
}

#[test]
fn a_scene_seed_gives_another_layout() {
    let book = world(Layout::Book).objects;
    let other = world(Layout::Seeded(1)).objects;
    assert_eq!(world(Layout::Seeded(1)).objects, other);
    assert_ne!(book, other);
}
