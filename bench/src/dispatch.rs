//! `dyn` against `enum`: the book's C++ design (an abstract material and an abstract hittable,
//! called through pointers) rebuilt in Rust, to measure what the closed enum and the generic
//! list save. As in the book, each material is a type of its own behind the vtable. Its
//! `scatter` builds the matching enum value and calls the enum's, so both designs do the same
//! bounce and differ in how they reach it.

use common::book::acne::T_MIN;
use common::book::diffuse::Diffuse;
use common::book::hittable::{HitRecord, Hittable, HittableList};
use common::book::material::{Material, Reflectance, Scatter};
use common::book::random::PixelRng;
use common::book::ray::Ray;
use common::book::sampling::Sampler;
use common::book::sphere::Sphere;
use common::book::trace::MAX_DEPTH;
use common::book::vec3::Color;
use common::plumbing::render::{RenderSettings, Rendered, render};

/// A material called through a vtable, as the book's `material*`.
pub trait DynMaterial: Sync + Send {
    /// The bounce of `ray` at the hit (`t`, `p`, `normal` of `rec`), as `Material::scatter`.
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, BoxedMaterial>,
        rng: &mut PixelRng,
    ) -> Option<Scatter>;
}

/// A boxed material: what a sphere holds in the `dyn` design.
pub type BoxedMaterial = Box<dyn DynMaterial>;
/// A boxed hittable with enum materials.
pub type BoxedHittable = Box<dyn Hittable<Material = Material> + Sync + Send>;
/// A boxed hittable with boxed materials: the book's design throughout.
pub type BoxedBoth = Box<dyn Hittable<Material = BoxedMaterial> + Sync + Send>;

/// The book's `lambertian` class.
struct Lambertian {
    albedo: Color,
    diffuse: Diffuse,
}

/// The book's `metal` class.
struct Metal {
    albedo: Color,
    fuzz: f64,
}

/// The book's `dielectric` class.
struct Dielectric {
    refractive_index: f64,
    reflectance: Reflectance,
}

/// A material class of the `dyn` design: it knows which enum value it is.
trait Class: Sync + Send {
    /// The enum value of this material.
    fn material(&self) -> Material;
}

impl Class for Lambertian {
    fn material(&self) -> Material {
        let (albedo, diffuse) = (self.albedo, self.diffuse);
        Material::Lambertian { albedo, diffuse }
    }
}

impl Class for Metal {
    fn material(&self) -> Material {
        let (albedo, fuzz) = (self.albedo, self.fuzz);
        Material::Metal { albedo, fuzz }
    }
}

impl Class for Dielectric {
    fn material(&self) -> Material {
        let (refractive_index, reflectance) = (self.refractive_index, self.reflectance);
        Material::Dielectric {
            refractive_index,
            reflectance,
        }
    }
}

/// Each class's vtable entry, compiled once per class: the enum value it builds is that
/// class's variant.
impl<T: Class> DynMaterial for T {
    fn scatter(
        &self,
        ray: &Ray,
        rec: &HitRecord<'_, BoxedMaterial>,
        rng: &mut PixelRng,
    ) -> Option<Scatter> {
        let material = self.material();
        let enum_rec = HitRecord {
            t: rec.t,
            p: rec.p,
            normal: rec.normal,
            material: &material,
        };
        material.scatter(ray, &enum_rec, rng)
    }
}

/// `material` as an object of its class.
fn boxed(material: Material) -> BoxedMaterial {
    match material {
        Material::Lambertian { albedo, diffuse } => Box::new(Lambertian { albedo, diffuse }),
        Material::Metal { albedo, fuzz } => Box::new(Metal { albedo, fuzz }),
        Material::Dielectric {
            refractive_index,
            reflectance,
        } => Box::new(Dielectric {
            refractive_index,
            reflectance,
        }),
    }
}

/// The same spheres with their materials boxed.
#[must_use]
pub fn boxed_materials(
    list: &HittableList<Sphere<Material>>,
) -> HittableList<Sphere<BoxedMaterial>> {
    list.objects
        .iter()
        .map(|s| Sphere::with_material(s.center, s.radius, boxed(s.material)))
        .collect()
}

/// The same spheres, each boxed as a `dyn Hittable`.
#[must_use]
pub fn boxed_hittables(list: &HittableList<Sphere<Material>>) -> HittableList<BoxedHittable> {
    list.objects
        .iter()
        .map(|s| Box::new(*s) as BoxedHittable)
        .collect()
}

/// The same spheres, each boxed, with boxed materials.
#[must_use]
pub fn boxed_both(list: &HittableList<Sphere<Material>>) -> HittableList<BoxedBoth> {
    boxed_materials(list)
        .objects
        .into_iter()
        .map(|s| Box::new(s) as BoxedBoth)
        .collect()
}

/// A material either design can bounce off: the enum directly, a boxed one through its vtable.
pub trait Bounce: Sized {
    /// The bounce of `ray` at `rec`, as `Material::scatter`.
    fn bounce(&self, ray: &Ray, rec: &HitRecord<'_, Self>, rng: &mut PixelRng) -> Option<Scatter>;
}

impl Bounce for Material {
    #[inline]
    fn bounce(&self, ray: &Ray, rec: &HitRecord<'_, Self>, rng: &mut PixelRng) -> Option<Scatter> {
        self.scatter(ray, rec, rng)
    }
}

impl Bounce for BoxedMaterial {
    #[inline]
    fn bounce(&self, ray: &Ray, rec: &HitRecord<'_, Self>, rng: &mut PixelRng) -> Option<Scatter> {
        self.scatter(ray, rec, rng)
    }
}

/// The book's bounce loop (as `common::book::trace::ray_color` without the bug museum's switches), for
/// either design, so the benchmark's variants differ in their dispatch and nothing else.
pub fn ray_color_plain<H, M>(ray: &Ray, world: &H, max_depth: u32, sampler: &mut Sampler) -> Color
where
    H: Hittable<Material = M> + ?Sized,
    M: Bounce,
{
    let mut ray = *ray;
    let mut throughput = Color::ONE;
    for depth in 0..=max_depth {
        sampler.count_ray();
        let Some(rec) = world.hit(&ray, T_MIN, f64::INFINITY) else {
            return throughput.mul_elem(common::book::background::background(&ray));
        };
        if depth == max_depth {
            break;
        }
        match rec.material.bounce(&ray, &rec, &mut sampler.rng) {
            Some(scatter) => {
                throughput = throughput.mul_elem(scatter.attenuation);
                ray = scatter.ray;
            }
            None => return Color::ZERO,
        }
    }
    Color::ZERO
}

/// Renders the cover's view of `world` (enum or boxed materials) with [`ray_color_plain`].
#[must_use]
pub fn render_cover_plain<H, M>(world: &H, settings: &RenderSettings) -> Rendered
where
    H: Hittable<Material = M> + Sync,
    M: Bounce,
{
    let camera = ch12_cover::camera(f64::from(settings.width) / f64::from(settings.height));
    render(settings, |u, v, sampler| {
        let ray = camera.get_ray_from_lens(u, v, sampler.lens_point());
        ray_color_plain(&ray, world, MAX_DEPTH, sampler)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use ch12_cover::render_cover;
    use ch12_cover::scene::{Layout, world};

    /// The variants must render the same image, or the benchmark compares different work.
    #[test]
    fn every_dispatch_renders_the_same_cover() {
        let list = world(Layout::Book);
        let s = RenderSettings::new(24, 16).jittered(2).seed(4);
        let reference = render_cover(&list, &s).image;
        assert_eq!(render_cover_plain(&list, &s).image, reference);
        assert_eq!(
            render_cover_plain(&boxed_hittables(&list), &s).image,
            reference
        );
        assert_eq!(
            render_cover_plain(&boxed_materials(&list), &s).image,
            reference
        );
        assert_eq!(render_cover_plain(&boxed_both(&list), &s).image, reference);
        assert_eq!(
            render_cover_plain(&common::accel::bvh::Bvh::from(boxed_materials(&list)), &s).image,
            reference
        );
        assert_eq!(
            render_cover_plain(&common::accel::bvh::Bvh::from(list.clone()), &s).image,
            reference
        );
    }
}
