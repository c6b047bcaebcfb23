//! The shared library of *Ray Tracing in One Weekend*: each module is what one chapter establishes
//! and later chapters use.

pub mod aabb;
pub mod background;
pub mod bug;
pub mod bug_flag;
pub mod bvh;
pub mod camera;
pub mod cli;
pub mod diffuse;
pub mod drand48;
pub mod hittable;
pub mod image;
pub mod interrupt;
pub mod material;
pub mod merge;
pub mod output;
pub mod random;
pub mod ray;
pub mod render;
pub mod shard;
pub mod sphere;
pub mod trace;
pub mod vec3;

pub use bvh::Bvh;
pub use camera::Camera;
pub use hittable::{HitRecord, Hittable, HittableList};
pub use image::Image;
pub use material::Material;
pub use ray::Ray;
pub use sphere::Sphere;
pub use vec3::{Color, Point3, Vec3};
