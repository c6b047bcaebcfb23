//! The book's core: what the chapters teach, each module opening with the chapter that
//! introduces it. Nothing here imports the plumbing, the shards, the museum or the acceleration.

pub mod acne;
pub mod background;
pub mod camera;
pub mod diffuse;
pub mod drand48;
pub mod hittable;
pub mod image;
pub mod material;
pub mod points;
pub mod random;
pub mod ray;
pub mod sampling;
pub mod sphere;
pub mod trace;
pub mod vec3;
