//! The editions (beyond the 2016 book): the final scene's layout as the v3 and v4 programs
//! build it, which is the same in both. The rules are 2016's (a 22 × 22 grid of small spheres
//! around three large ones); what differs is the generator (`crt`), the numbers kept as doubles,
//! and the order the draws are made in.
//!
//! C++ leaves the order of a call's arguments to the compiler, and g++ on x86-64 evaluates them
//! right to left, so `vec3(ξ, ξ, ξ)` draws z first. The order here is the one read off the
//! programs built with g++: a centre's z offset before its x offset; a diffuse albedo as the
//! product of two random colours, each drawn blue, green, red; a metal's albedo (blue first)
//! before its fuzz (unlike 2016's, which drew the fuzz first).

use crate::book::sphere::Sphere;
use crate::book::vec3::{Color, Point3};

/// What a sphere of the layout is made of, with the parameters the editions give it; how it
/// scatters is each edition's own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// Diffuse, of this albedo.
    Diffuse(Color),
    /// A metal of this albedo and fuzz.
    Metal(Color, f64),
    /// Glass of this refractive index.
    Glass(f64),
}

/// The cover's spheres in the order the programs add them (the ground, the small spheres row
/// by row, the three large ones), drawing every number from `xi` as the programs built with g++
/// draw them.
pub fn layout(xi: &mut impl FnMut() -> f64) -> Vec<Sphere<Surface>> {
    let mut balls = vec![Sphere::with_material(
        Point3::new(0.0, -1000.0, 0.0),
        1000.0,
        Surface::Diffuse(Color::splat(0.5)),
    )];
    for a in -11..11 {
        for b in -11..11 {
            let choose = xi();
            let z = f64::from(b) + 0.9 * xi();
            let x = f64::from(a) + 0.9 * xi();
            let center = Point3::new(x, 0.2, z);
            // Clear of the large metal sphere at (4, 1, 0).
            if (center - Point3::new(4.0, 0.2, 0.0)).length() <= 0.9 {
                continue;
            }
            let surface = if choose < 0.8 {
                let first = random_colour(xi, 0.0, 1.0);
                let second = random_colour(xi, 0.0, 1.0);
                Surface::Diffuse(first.mul_elem(second))
            } else if choose < 0.95 {
                let albedo = random_colour(xi, 0.5, 1.0);
                Surface::Metal(albedo, 0.5 * xi())
            } else {
                Surface::Glass(1.5)
            };
            balls.push(Sphere::with_material(center, 0.2, surface));
        }
    }
    balls.push(Sphere::with_material(
        Point3::new(0.0, 1.0, 0.0),
        1.0,
        Surface::Glass(1.5),
    ));
    balls.push(Sphere::with_material(
        Point3::new(-4.0, 1.0, 0.0),
        1.0,
        Surface::Diffuse(Color::new(0.4, 0.2, 0.1)),
    ));
    balls.push(Sphere::with_material(
        Point3::new(4.0, 1.0, 0.0),
        1.0,
        Surface::Metal(Color::new(0.7, 0.6, 0.5), 0.0),
    ));
    balls
}

/// A random colour in [lo, hi) a channel, drawn blue first (its constructor's last argument).
fn random_colour(xi: &mut impl FnMut() -> f64, lo: f64, hi: f64) -> Color {
    let (b, g, r) = (xi(), xi(), xi());
    Color::new(lo + (hi - lo) * r, lo + (hi - lo) * g, lo + (hi - lo) * b)
}
