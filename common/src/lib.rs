//! The shared library of *Ray Tracing in One Weekend*, in folders by concern:
//!
//! - [`book`]: the book's core, what the chapters teach, each module naming its chapter;
//! - [`plumbing`]: the command line, files, signals and the threads that run a render;
//! - [`shards`]: one image rendered as many and averaged back;
//! - [`museum`]: the classic mistakes, shown through the interfaces the core offers;
//! - [`accel`]: the bounding volume hierarchy the cover is rendered with;
//! - [`editions`]: what the later editions (v3, v4) draw differently, as data.
//!
//! The dependencies run one way: the core imports none of the others.

pub mod accel;
pub mod book;
pub mod editions;
pub mod museum;
pub mod plumbing;
pub mod shards;

pub use accel::bvh::Bvh;
pub use book::camera::Camera;
pub use book::hittable::{HitRecord, Hittable, HittableList};
pub use book::image::Image;
pub use book::material::Material;
pub use book::ray::Ray;
pub use book::sphere::Sphere;
pub use book::vec3::{Color, Point3, Vec3};
