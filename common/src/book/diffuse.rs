//! Chapter 7: the direction a diffuse surface scatters a ray in.

use crate::book::random::{Rng, random_in_unit_sphere, random_unit_vector};
use crate::book::vec3::Vec3;

// ANCHOR: diffuse
/// How a diffuse bounce picks its direction about the unit normal N.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Diffuse {
    /// The book's: N plus a random point inside the unit ball. Its density is (2/π)·cos³θ, not
    /// Lambert's cos θ/π (E[cos θ] is 0.8, not 2/3): whatever the view, it gathers more of the
    /// light arriving near the normal, so a surface is darker wherever that light is dimmer than
    /// the light from the sides (a contact shadow; under the book's sky, whose red and green fade
    /// towards the zenith, anything facing up). It is the default so the images match the book.
    #[default]
    InBall,
    /// Exact Lambertian: N plus a random point *on* the unit sphere, cosine-distributed.
    Lambertian,
}
// ANCHOR_END: diffuse

// ANCHOR: direction
impl Diffuse {
    /// A scattered direction (not normalised) about the unit `normal`.
    ///
    /// Never the zero vector: if the random offset cancels the normal to within rounding, the
    /// normal itself is returned, as the cancelled direction carries no information.
    pub fn direction<R: Rng + ?Sized>(self, normal: Vec3, rng: &mut R) -> Vec3 {
        let offset = match self {
            Diffuse::InBall => random_in_unit_sphere(rng),
            Diffuse::Lambertian => random_unit_vector(rng),
        };
        scattered(normal, offset)
    }
}

/// The direction N + `offset` about the unit `normal`, or N itself where the offset cancels it
/// to within rounding, as the cancelled direction carries no information.
#[inline]
#[must_use]
pub fn scattered(normal: Vec3, offset: Vec3) -> Vec3 {
    let direction = normal + offset;
    if direction.length_squared() < 1e-16 {
        normal
    } else {
        direction
    }
}
// ANCHOR_END: direction
