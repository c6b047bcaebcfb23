//! Beyond the book: acceleration, the boxes and the bounding volume hierarchy that find a ray's
//! hit among thousands of spheres without testing each, the cheap test that passes over the
//! sphere a ray has just left, the pairs of pixels whose paths walk the tree together, and the
//! tiles of the image whose camera rays test only the spheres their beam may meet.

pub mod aabb;
pub mod beam;
pub mod behind;
pub mod bvh;
pub mod pairs;
pub mod tiles;
