//! Beyond the book: acceleration, finding a ray's hit among the cover's 485 spheres without
//! testing each, always the hit the book's plain list finds, bit for bit.
//!
//! The design, each idea in a file of its own:
//! - `aabb`: the box around a sphere, and a ray's inverse direction for the slab test.
//! - `bvh`: the tree over the spheres. `bvh/build` costs every split by the surface area
//!   heuristic, then widens the binary tree to eight children a node; `bvh/node` holds their
//!   boxes in `f32` and tests all eight at once with vector instructions (`f64` for any ray the
//!   `f32` test cannot take); `bvh/walk` walks one ray nearest child first; `bvh/leaf` tests a
//!   leaf's spheres with the list's tie rule; `bvh/pair` steps two rays' walks in turn.
//! - `behind`: two dot products that pass over the sphere a ray has just left (the ground, most
//!   often), the commonest miss, without the full test's square root.
//! - `pairs`: a row of pixels traced two at a time, each pixel drawing from its own generator in
//!   its own order, so pairing changes when a ray is traced, never what it hits.
//! - `beam` and `tiles` (with `bvh/among`): the image cut into tiles, each with the few spheres
//!   the beam of its camera rays may meet, so a camera ray tests those instead of walking.
//!
//! Each is measured against what it replaced in the book's lab notes (`book/src/lab-notes.md`).

pub mod aabb;
pub mod beam;
pub mod behind;
pub mod bvh;
pub mod pairs;
pub mod tiles;
