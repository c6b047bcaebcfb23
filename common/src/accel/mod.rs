//! Beyond the book: acceleration, the boxes and the bounding volume hierarchy that find a ray's
//! hit among thousands of spheres without testing each, and the pairs of pixels whose paths
//! walk it together.

pub mod aabb;
pub mod behind;
pub mod bvh;
pub mod pairs;
