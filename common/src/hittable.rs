//! Chapter 5: what a ray can hit, the record of a hit, and a list of hittable things.

use crate::ray::Ray;
use crate::vec3::{Point3, Vec3};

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
}
// ANCHOR_END: hittable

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
        let mut closest = None;
        let mut closest_so_far = t_max;
        for object in &self.objects {
            // Shrinking t_max keeps only hits nearer than the best so far.
            if let Some(rec) = object.hit(ray, t_min, closest_so_far) {
                closest_so_far = rec.t;
                closest = Some(rec);
            }
        }
        closest
    }
}
// ANCHOR_END: list_hit

impl<H: Hittable + ?Sized> Hittable for Box<H> {
    type Material = H::Material;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, H::Material>> {
        (**self).hit(ray, t_min, t_max)
    }
}
