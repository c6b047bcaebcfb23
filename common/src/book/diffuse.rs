//! Chapter 7: the direction a diffuse surface scatters a ray in.

use crate::book::random::{Rng, random_in_unit_sphere, random_unit_vector, uniform_pair};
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

impl Diffuse {
    /// Beyond the book: the offset this bounce takes along a given uniform unit `direction`
    /// (a spread sampler's): the direction itself for the exact Lambertian, and for the book's
    /// in-ball bounce the direction times a radius of the ball's law, the largest of three
    /// uniforms (P(r ≤ x) = x³), so the point is uniform in the ball as the rejection's is.
    pub fn offset_along<R: Rng + ?Sized>(self, direction: Vec3, rng: &mut R) -> Vec3 {
        match self {
            Diffuse::InBall => {
                let ((a, b), (c, _)) = (uniform_pair(rng), uniform_pair(rng));
                a.max(b).max(c) * direction
            }
            Diffuse::Lambertian => direction,
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::pixel_rng;

    #[test]
    fn a_given_direction_is_the_lambertian_offset_and_the_in_balls_within_reach() {
        let mut rng = pixel_rng(1, 2);
        let d = Vec3::new(0.0, 0.6, 0.8);
        assert_eq!(Diffuse::Lambertian.offset_along(d, &mut rng), d);
        let radii: Vec<f64> = (0..1000)
            .map(|_| Diffuse::InBall.offset_along(d, &mut rng).length())
            .collect();
        assert!(radii.iter().all(|r| (0.0..1.0).contains(r)));
        // The ball's law has mean radius ¾, a uniform radius ½: 1000 draws put the mean within
        // 0.025 of ¾, four of its standard errors (0.0061), at all but about 6 seeds in 100 000.
        let mean = radii.iter().sum::<f64>() / 1000.0;
        assert!((mean - 0.75).abs() < 0.025, "mean radius {mean}");
    }
}
