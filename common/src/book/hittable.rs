//! Chapter 5: what a ray can hit, the record of a hit, and a list of hittable things.

use crate::book::ray::Ray;
use crate::book::vec3::{Point3, Vec3};

// ANCHOR: hit_record
/// Where and how a ray met a surface.
///
/// `M` is what the surface is made of; the scenes before chapter 8 have no materials and use `()`.
#[derive(Clone, Copy, Debug)]
pub struct HitRecord<'a, M = ()> {
    /// The ray parameter of the hit.
    pub t: f64,
    /// The point hit.
    pub p: Point3,
    /// The unit normal there, pointing out of the surface as the surface defines "out".
    pub normal: Vec3,
    /// The material of the surface hit.
    pub material: &'a M,
}
// ANCHOR_END: hit_record

// ANCHOR: hittable
/// Anything a ray can hit.
pub trait Hittable {
    /// The material its hit records refer to.
    type Material;

    /// The nearest hit with `t_min < t < t_max`, if any.
    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, Self::Material>>;
    // ANCHOR_END: hittable

    /// Beyond the book: the nearest hit as [`Hittable::hit`] finds it, with a bound on how far
    /// rounding may have put its point off the true surface. A ray leaving the point offset
    /// along the normal by more than the bound cannot hit the same surface again by error: the
    /// cure for chapter 7's shadow acne at any scale (`acne::AcneGuard::Offset`).
    ///
    /// The default bounds the rounding of p = o + t·d; shapes that can do better (a sphere
    /// re-projects its point onto itself) override it.
    fn hit_bounded(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
    ) -> Option<(HitRecord<'_, Self::Material>, f64)> {
        let rec = self.hit(ray, t_min, t_max)?;
        let scale = ray.origin.max_abs() + (rec.t * ray.direction).max_abs();
        Some((rec, 64.0 * f64::EPSILON * scale))
    }
    // ANCHOR: hittable_end
}
// ANCHOR_END: hittable_end

/// A scene as a plain list: every ray is tested against every object, and the nearest hit wins.
#[derive(Clone, Debug, Default)]
pub struct HittableList<H> {
    /// The objects, in the order they were added.
    pub objects: Vec<H>,
}

impl<H> HittableList<H> {
    /// An empty list.
    #[must_use]
    pub const fn new() -> Self {
        HittableList {
            objects: Vec::new(),
        }
    }

    /// Adds one object.
    pub fn add(&mut self, object: H) {
        self.objects.push(object);
    }
}

impl<H> FromIterator<H> for HittableList<H> {
    fn from_iter<I: IntoIterator<Item = H>>(iter: I) -> Self {
        HittableList {
            objects: iter.into_iter().collect(),
        }
    }
}

// ANCHOR: list_hit
impl<H: Hittable> Hittable for HittableList<H> {
    type Material = H::Material;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, H::Material>> {
        self.nearest(t_max, |object, closest_so_far| {
            let rec = object.hit(ray, t_min, closest_so_far)?;
            let t = rec.t;
            Some((rec, t))
        })
    }
    // ANCHOR_END: list_hit

    fn hit_bounded(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
    ) -> Option<(HitRecord<'_, H::Material>, f64)> {
        self.nearest(t_max, |object, closest_so_far| {
            let found = object.hit_bounded(ray, t_min, closest_so_far)?;
            let t = found.0.t;
            Some((found, t))
        })
    }
    // ANCHOR: list_hit_end
}
// ANCHOR_END: list_hit_end

// ANCHOR: nearest
impl<H> HittableList<H> {
    /// The nearest of the objects' hits: `hit(object, closest_so_far)` finds an object's hit
    /// and its `t`, and asking only for hits nearer than the best so far keeps the nearest.
    #[inline]
    fn nearest<'a, T>(
        &'a self,
        t_max: f64,
        mut hit: impl FnMut(&'a H, f64) -> Option<(T, f64)>,
    ) -> Option<T> {
        let mut closest = None;
        let mut closest_so_far = t_max;
        for object in &self.objects {
            if let Some((found, t)) = hit(object, closest_so_far) {
                closest_so_far = t;
                closest = Some(found);
            }
        }
        closest
    }
}
// ANCHOR_END: nearest

impl<H: Hittable + ?Sized> Hittable for Box<H> {
    type Material = H::Material;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, H::Material>> {
        (**self).hit(ray, t_min, t_max)
    }

    fn hit_bounded(
        &self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
    ) -> Option<(HitRecord<'_, H::Material>, f64)> {
        (**self).hit_bounded(ray, t_min, t_max)
    }
}
