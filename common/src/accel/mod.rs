//! Beyond the book: acceleration, the boxes and the bounding volume hierarchy that find a ray's
//! hit among thousands of spheres without testing each, the cheap test that passes over the
//! sphere a ray has just left, and the pairs of pixels whose paths walk the tree together.

pub mod aabb;
pub mod behind;
pub mod bvh;
pub mod pairs;
