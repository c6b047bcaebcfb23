//! Chapter 6: the camera, which turns a point on the image plane into a ray (chapter 3 fixes the
//! view it starts from, chapter 6 gives it a name, chapter 10 aims it and chapter 11 adds a lens).

use crate::book::random::{Rng, random_in_unit_disk};
use crate::book::ray::Ray;
use crate::book::sampling::Sampler;
use crate::book::vec3::{Point3, Vec3};

/// A camera: rays pass through the image rectangle spanned by `horizontal` and `vertical` from
/// its `lower_left_corner`, starting at `origin` or, with a lens, at a point of the lens disk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Where every ray starts (the centre of the lens).
    pub origin: Point3,
    /// The corner of the image rectangle at s = 0, t = 0.
    pub lower_left_corner: Point3,
    /// The rectangle's bottom edge, from s = 0 to s = 1.
    pub horizontal: Vec3,
    /// The rectangle's left edge, from t = 0 to t = 1.
    pub vertical: Vec3,
    /// The camera's unit right and up directions, across which the lens extends.
    pub u: Vec3,
    /// See `u`.
    pub v: Vec3,
    /// Half the aperture; 0 for a pinhole.
    pub lens_radius: f64,
}

// ANCHOR: axis_aligned
impl Camera {
    /// The book's fixed view of chapters 3 to 9 as a camera: chapter 3's eye at the origin,
    /// looking down −z at a 4 × 2 rectangle one unit away.
    pub const AXIS_ALIGNED: Camera = Camera {
        origin: Vec3::ZERO,
        lower_left_corner: Vec3::new(-2.0, -1.0, -1.0),
        horizontal: Vec3::new(4.0, 0.0, 0.0),
        vertical: Vec3::new(0.0, 2.0, 0.0),
        u: Vec3::new(1.0, 0.0, 0.0),
        v: Vec3::new(0.0, 1.0, 0.0),
        lens_radius: 0.0,
    };
}
// ANCHOR_END: axis_aligned

// ANCHOR: fov
impl Camera {
    /// Chapter 10's first camera: at the origin looking down −z, with a vertical field of view of
    /// `vfov` degrees and width/height ratio `aspect`.
    #[must_use]
    pub fn with_fov(vfov: f64, aspect: f64) -> Camera {
        let theta = vfov.to_radians();
        // libm's tan, the same to the last bit on every target (the browser's too).
        let half_height = libm::tan(theta / 2.0);
        let half_width = aspect * half_height;
        Camera {
            lower_left_corner: Vec3::new(-half_width, -half_height, -1.0),
            horizontal: Vec3::new(2.0 * half_width, 0.0, 0.0),
            vertical: Vec3::new(0.0, 2.0 * half_height, 0.0),
            ..Camera::AXIS_ALIGNED
        }
    }
}
// ANCHOR_END: fov

// ANCHOR: look_at
impl Camera {
    /// Chapter 10's positionable camera: at `lookfrom`, facing `lookat`, with `vup` giving which
    /// way is up, and the field of view of [`Camera::with_fov`].
    #[must_use]
    pub fn look_at(lookfrom: Point3, lookat: Point3, vup: Vec3, vfov: f64, aspect: f64) -> Camera {
        Camera::with_lens(lookfrom, lookat, vup, vfov, aspect, 0.0, 1.0)
    }
}
// ANCHOR_END: look_at

// ANCHOR: lens
impl Camera {
    /// Chapter 11's thin-lens camera: as [`Camera::look_at`], with a lens of diameter `aperture`
    /// focused at distance `focus_dist`, where the image rectangle is placed.
    #[must_use]
    pub fn with_lens(
        lookfrom: Point3,
        lookat: Point3,
        vup: Vec3,
        vfov: f64,
        aspect: f64,
        aperture: f64,
        focus_dist: f64,
    ) -> Camera {
        let half_height = libm::tan(vfov.to_radians() / 2.0);
        let half_width = aspect * half_height;
        // An orthonormal basis: w points backwards (away from lookat), u right, v up.
        let w = (lookfrom - lookat).normalize();
        let u = vup.cross(w).normalize();
        let v = w.cross(u);
        Camera {
            origin: lookfrom,
            lower_left_corner: lookfrom - focus_dist * (half_width * u + half_height * v + w),
            horizontal: 2.0 * half_width * focus_dist * u,
            vertical: 2.0 * half_height * focus_dist * v,
            u,
            v,
            lens_radius: aperture / 2.0,
        }
    }
}
// ANCHOR_END: lens

// ANCHOR: get_ray
impl Camera {
    /// The pinhole ray through the image point (s, t), both in [0, 1] from the lower-left corner.
    ///
    /// The direction is left unnormalised, as the book leaves it; any lens is ignored.
    #[inline]
    #[must_use]
    pub fn get_ray(&self, s: f64, t: f64) -> Ray {
        Ray::new(
            self.origin,
            self.lower_left_corner + s * self.horizontal + t * self.vertical - self.origin,
        )
    }
}
// ANCHOR_END: get_ray

// ANCHOR: get_ray_lens
impl Camera {
    /// The ray through (s, t) from a random point of the lens: points on the plane of focus stay
    /// sharp, nearer and farther ones blur.
    #[inline]
    pub fn get_ray_through_lens<R: Rng + ?Sized>(&self, s: f64, t: f64, rng: &mut R) -> Ray {
        self.get_ray_from_lens(s, t, random_in_unit_disk(rng))
    }

    /// The ray through (s, t) from the lens point `disk`, a point of the unit disk (random in
    /// the book; the samplers beyond it choose it).
    #[inline]
    #[must_use]
    pub fn get_ray_from_lens(&self, s: f64, t: f64, disk: Vec3) -> Ray {
        let offset = self.lens_offset_at(disk);
        Ray::new(
            self.origin + offset,
            self.lower_left_corner + s * self.horizontal + t * self.vertical - self.origin - offset,
        )
    }
}
// ANCHOR_END: get_ray_lens

// ANCHOR: lens_offset
impl Camera {
    /// A random point of the lens, as an offset from its centre in the plane the camera's `u`
    /// and `v` span.
    #[inline]
    pub fn lens_offset<R: Rng + ?Sized>(&self, rng: &mut R) -> Vec3 {
        self.lens_offset_at(random_in_unit_disk(rng))
    }

    /// The lens point `disk` of the unit disk, as that offset.
    #[inline]
    #[must_use]
    pub fn lens_offset_at(&self, disk: Vec3) -> Vec3 {
        let rd = self.lens_radius * disk;
        self.u * rd.x + self.v * rd.y
    }
}
// ANCHOR_END: lens_offset

/// How a camera ray leaves the camera (chapter 11): the book's is [`ThinLens`]; the bug
/// museum supplies a mistaken one beside its fix.
pub trait Lens {
    /// The ray through the image point (s, t) of `camera`, its lens point from `sampler`.
    fn ray(&self, camera: &Camera, s: f64, t: f64, sampler: &mut Sampler) -> Ray;
}

/// The book's thin lens: [`Camera::get_ray_through_lens`], the lens point the sampler's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ThinLens;

impl Lens for ThinLens {
    #[inline]
    fn ray(&self, camera: &Camera, s: f64, t: f64, sampler: &mut Sampler) -> Ray {
        camera.get_ray_from_lens(s, t, sampler.lens_point())
    }
}

impl Default for Camera {
    fn default() -> Self {
        Camera::AXIS_ALIGNED
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn ninety_degrees_at_aspect_two_is_the_fixed_camera() {
        let c = Camera::with_fov(90.0, 2.0);
        let d = c.lower_left_corner - Camera::AXIS_ALIGNED.lower_left_corner;
        assert!(d.length() < 1e-12);
        assert_relative_eq!(c.horizontal.x, 4.0, epsilon = 1e-12);
        assert_relative_eq!(c.vertical.y, 2.0, epsilon = 1e-12);
    }

    #[test]
    fn look_at_points_the_centre_ray_at_lookat() {
        let from = Vec3::new(-2.0, 2.0, 1.0);
        let at = Vec3::new(0.0, 0.0, -1.0);
        let c = Camera::look_at(from, at, Vec3::new(0.0, 1.0, 0.0), 90.0, 2.0);
        let centre = c.get_ray(0.5, 0.5).direction.normalize();
        assert!((centre - (at - from).normalize()).length() < 1e-12);
        assert_relative_eq!(c.u.dot(c.v), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn lens_rays_meet_on_the_focus_plane() {
        let from = Vec3::new(3.0, 3.0, 2.0);
        let at = Vec3::new(0.0, 0.0, -1.0);
        let dist = (from - at).length();
        let c = Camera::with_lens(from, at, Vec3::new(0.0, 1.0, 0.0), 20.0, 2.0, 2.0, dist);
        let mut rng = crate::book::random::pixel_rng(1, 2);
        let target = c.lower_left_corner + 0.3 * c.horizontal + 0.6 * c.vertical;
        for _ in 0..100 {
            let r = c.get_ray_through_lens(0.3, 0.6, &mut rng);
            assert!((r.origin - from).length() <= 1.0 + 1e-12);
            assert!((r.at(1.0) - target).length() < 1e-9);
        }
    }
}
