//! Beyond the book: the beam of camera rays through a patch of the image, which tells the
//! spheres those rays may meet from the ones they cannot (`accel::tiles` keeps the first kind
//! for each patch, so a camera ray tests a few spheres instead of walking the tree).
//!
//! A camera ray starts at a point of the lens disk and passes through a point of the image
//! rectangle, which lies in the plane of focus. For the rays through a patch of that rectangle,
//! the point at ray parameter λ lies within |1 − λ|·lens + λ·h of the patch's central ray at λ
//! (h: the patch's half-diagonal): a radius that shrinks or grows linearly from the lens's to h
//! at the plane of focus, and grows linearly beyond it. So every such ray stays in the union of
//! those balls about the central ray's points: two cones, joined at the plane of focus. A sphere
//! that union misses, by more than rounding, no camera ray through the patch can hit.

use crate::book::camera::Camera;
use crate::book::vec3::{Point3, Vec3};

/// The region every camera ray through one rectangle of the image stays in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Beam {
    /// Where the central ray starts: the lens's centre.
    apex: Point3,
    /// The central ray's unit direction.
    axis: Vec3,
    /// The radius at the apex: the lens's.
    lens: f64,
    /// The central ray's length to the plane of focus, where the radius is `half`.
    focus: f64,
    /// The patch's half-diagonal.
    half: f64,
    /// How far from the apex a ray of the beam gets per unit of its parameter, at most.
    speed: f64,
    /// The camera's size, which scales the pad for rounding.
    scale: f64,
}

impl Beam {
    /// The beam of `camera`'s rays through the image points (s, t), s in `s.0..=s.1` and t in
    /// `t.0..=t.1`, starting anywhere on its lens.
    #[must_use]
    pub fn through(camera: &Camera, s: (f64, f64), t: (f64, f64)) -> Beam {
        // The image point (s, t), from the lens's centre: the pinhole ray's direction.
        let point = |s: f64, t: f64| camera.get_ray(s, t).direction;
        let corners = [(s.0, t.0), (s.1, t.1), (s.0, t.1), (s.1, t.0)].map(|(s, t)| point(s, t));
        let to_centre = point(0.5 * (s.0 + s.1), 0.5 * (t.0 + t.1));
        // Half the longer diagonal: the rectangle's sides need not be square to each other.
        let half = 0.5
            * (corners[1] - corners[0])
                .length()
                .max((corners[3] - corners[2]).length());
        let farthest = corners.map(Vec3::length).into_iter().fold(0.0, f64::max);
        let length = to_centre.length();
        let lens = camera.lens_radius.abs();
        Beam {
            apex: camera.origin,
            axis: to_centre / length,
            lens,
            focus: length,
            half,
            // The point at λ, (1 − λ)·(lens point) + λ·(image point), is within
            // |1 − λ|·lens + λ·farthest ≤ lens + λ·(lens + farthest) of the apex.
            speed: lens + farthest,
            scale: camera.origin.max_abs()
                + camera.lower_left_corner.max_abs()
                + camera.horizontal.max_abs()
                + camera.vertical.max_abs()
                + lens,
        }
    }

    /// Whether a ray of the beam may meet the ball of `radius` about `centre`, and if so the
    /// least ray parameter at which it can. `None` only where the beam misses the ball by far
    /// more than the rounding of the rays and of a sphere's test: the pad is a millionth of the
    /// scene's size, as for the tree's boxes.
    #[must_use]
    pub fn meets(&self, centre: Point3, radius: f64) -> Option<f64> {
        let r = radius.abs();
        let reach = r + 1e-6 * (r + centre.max_abs() + self.scale);
        let to = centre - self.apex;
        // Nearer than `distance − reach − lens` to the apex, a ray is not yet at the ball.
        let earliest = ((to.length() - reach - self.lens) / self.speed).max(0.0);
        let along = to.dot(self.axis);
        let across = (to - along * self.axis).length();
        let (lens, half, focus) = (self.lens, self.half, self.focus);
        // The radius is lens + (half − lens)·d/focus before the plane of focus, and
        // −lens + (lens + half)·d/focus beyond it.
        let before = gap(along, across, (0.0, focus), lens, (half - lens) / focus);
        let beyond = gap(
            along,
            across,
            (focus, f64::INFINITY),
            -lens,
            (lens + half) / focus,
        );
        let outside = before.min(beyond);
        // A NaN (a degenerate camera or ball) keeps the sphere: it may be met.
        if outside > reach {
            None
        } else {
            Some(if earliest.is_nan() { 0.0 } else { earliest })
        }
    }
}

/// The least of |c − d·axis| − (base + slope·d) over d in `span`, for a point c `along` the axis
/// and `across` from it: how far c lies outside the balls of radius base + slope·d about the
/// axis. The expression is convex in d, so its least value is at the stationary point, or at
/// the end of `span` nearest to it. −∞ for a cone too wide to have one (|slope| ≥ 1).
fn gap(along: f64, across: f64, span: (f64, f64), base: f64, slope: f64) -> f64 {
    if slope.is_nan() || slope.abs() >= 1.0 {
        return f64::NEG_INFINITY;
    }
    let stationary = along + slope * across / (1.0 - slope * slope).sqrt();
    let d = stationary.max(span.0).min(span.1);
    ((along - d) * (along - d) + across * across).sqrt() - (base + slope * d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::{pixel_rng, uniform};
    use crate::book::sphere::Sphere;

    /// A camera like the cover's, from `from` towards the origin, with `aperture`.
    fn camera(from: Point3, aperture: f64) -> Camera {
        let up = Vec3::new(0.0, 1.0, 0.0);
        Camera::with_lens(from, Point3::ZERO, up, 20.0, 1.5, aperture, 10.0)
    }

    /// Spheres of many sizes scattered around the origin, one of them a ground like the cover's.
    fn spheres(seed: u64) -> Vec<Sphere> {
        let mut rng = pixel_rng(seed, 0);
        let mut out = vec![Sphere::new(Point3::new(0.0, -1000.0, 0.0), 1000.0)];
        for k in 0..400 {
            let at = Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng));
            let radius = [1e-3, 0.05, 0.2, 1.0][k % 4] * (0.5 + uniform(&mut rng));
            out.push(Sphere::new(8.0 * at - Vec3::new(4.0, 1.0, 4.0), radius));
        }
        out
    }

    #[test]
    fn no_camera_ray_hits_a_sphere_its_beam_rules_out_or_before_the_earliest_t() {
        let mut rng = pixel_rng(5, 5);
        let (mut hits, mut ruled_out) = (0, 0);
        for (seed, from, aperture) in [
            (1, Point3::new(13.0, 2.0, 3.0), 0.1),
            (2, Point3::new(6.0, 0.5, -2.0), 2.0),
            (3, Point3::new(0.0, 9.0, 0.1), 0.0),
        ] {
            let camera = camera(from, aperture);
            let world = spheres(seed);
            for tile in 0..300 {
                // A patch of 1 to 64 pixels of a 400 x 267 image.
                let (w, h) = (1 + tile % 8, 1 + tile / 8 % 8);
                let (i, j) = (
                    (uniform(&mut rng) * 392.0) as u32,
                    (uniform(&mut rng) * 259.0) as u32,
                );
                let s = (f64::from(i) / 400.0, f64::from(i + w) / 400.0);
                let t = (f64::from(j) / 267.0, f64::from(j + h) / 267.0);
                let beam = Beam::through(&camera, s, t);
                let met: Vec<Option<f64>> = world
                    .iter()
                    .map(|b| beam.meets(b.center, b.radius))
                    .collect();
                ruled_out += met.iter().filter(|m| m.is_none()).count();
                for _ in 0..40 {
                    let u = s.0 + (s.1 - s.0) * uniform(&mut rng);
                    let v = t.0 + (t.1 - t.0) * uniform(&mut rng);
                    let ray = camera.get_ray_through_lens(u, v, &mut rng);
                    for (ball, met) in world.iter().zip(&met) {
                        if let Some(root) = ball.nearest_root(&ray, 1e-3, f64::INFINITY) {
                            hits += 1;
                            let earliest =
                                met.unwrap_or_else(|| panic!("{ball:?} ruled out, hit at {root}"));
                            assert!(
                                earliest <= root,
                                "{ball:?} hit at {root}, before {earliest}"
                            );
                        }
                    }
                }
            }
        }
        // Both sides were exercised: many hits checked, and most spheres culled.
        assert!(
            hits > 100_000 && ruled_out > 250_000,
            "{hits} hits, {ruled_out} ruled out"
        );
    }

    #[test]
    fn a_ball_just_outside_the_beam_is_ruled_out_and_one_just_inside_is_not() {
        let camera = camera(Point3::new(13.0, 2.0, 3.0), 0.1);
        let beam = Beam::through(&camera, (0.5, 0.51), (0.5, 0.51));
        let centre = camera.lower_left_corner + 0.505 * camera.horizontal + 0.505 * camera.vertical;
        // Where the patch's rays cross the plane of focus, the beam is as wide as the patch:
        // its half-diagonal h, the lens's width gone.
        let h = 0.5 * (0.01 * camera.horizontal + 0.01 * camera.vertical).length();
        let side = camera.u;
        assert!(beam.meets(centre + 0.9 * h * side, 0.0).is_some());
        assert!(beam.meets(centre + 1.2 * h * side, 0.0).is_none());
        // Behind the camera, nothing is met, however wide the ball.
        let behind = camera.origin + 20.0 * (camera.origin - centre).normalize();
        assert!(beam.meets(behind, 5.0).is_none());
        assert!(beam.meets(behind, 30.0).is_some());
    }
}
