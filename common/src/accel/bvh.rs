//! Chapter 12 (beyond the book): a bounding volume hierarchy over spheres, so a ray tests a few
//! boxes and a handful of spheres instead of all 485 of the cover: the tree and its one-ray
//! query here, each idea it uses in a file of its own beside it (`build`, `node`, `walk` with
//! `deferred`, `leaf`, `pair`, `among`; `accel`'s first lines say what each does).
//!
//! The build is the surface area heuristic, not a median split, because of the cover's ground:
//! a sphere of radius 1000 whose box holds the whole scene. A median split would put it in one
//! half, whose box would then hold everything, so every ray would walk it; the heuristic sees
//! the cost and hangs the ground alone under the root.
//!
//! The hierarchy returns exactly the hit the plain list returns: the nearest, and at equal t
//! the sphere that comes first in the list (the list keeps the first of equal hits because it
//! only accepts hits strictly nearer than the best so far).

mod among;
mod build;
mod deferred;
mod leaf;
mod node;
mod pair;
mod walk;

use crate::accel::aabb::{Aabb, RayInverse};
use crate::book::hittable::{HitRecord, Hittable, HittableList};
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;
pub use among::Met;
use build::{Item, build, widen};
use deferred::Deferred;
use leaf::next_up;
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
use node::Narrow;
use node::Node;
use walk::{DEFERRED, Walk};

/// The most spheres a leaf may hold.
const MAX_LEAF: usize = 4;
/// The cost of visiting a node, relative to testing one sphere.
const TRAVERSAL_COST: f64 = 1.0;
/// Below this depth every node is a leaf, so a degenerate scene cannot make the build recurse
/// without end.
const MAX_DEPTH: usize = 32;

/// A reference to a subtree: a leaf's range of spheres, or an inner node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Child {
    /// A leaf's first sphere, or an inner node's index.
    first: u32,
    /// How many spheres a leaf holds; [`Child::INNER`] for an inner node.
    count: u32,
}

impl Child {
    /// The `count` that marks an inner node.
    const INNER: u32 = u32::MAX;
    /// An unused slot of a node: an empty leaf (its box is empty, so no ray reaches it).
    const NONE: Child = Child { first: 0, count: 0 };

    /// A reference to inner node `index`.
    fn inner(index: usize) -> Child {
        Child {
            first: index as u32,
            count: Child::INNER,
        }
    }

    /// Whether it is a leaf (perhaps an empty one).
    #[inline(always)]
    fn is_leaf(self) -> bool {
        self.count != Child::INNER
    }
}

/// A bounding volume hierarchy over spheres made of `M`.
#[derive(Clone, Debug)]
pub struct Bvh<M> {
    nodes: Vec<Node>,
    root: Child,
    /// The spheres in leaf order, each with its index in the list the hierarchy was built
    /// from: the tie-break.
    spheres: Vec<(Sphere<M>, u32)>,
}

impl<M> Bvh<M> {
    /// Builds the hierarchy over `spheres`, remembering their order for ties.
    ///
    /// Panics if there are more than 2³² − 1 spheres.
    #[must_use]
    pub fn new(spheres: Vec<Sphere<M>>) -> Bvh<M> {
        let count = u32::try_from(spheres.len()).expect("fewer than 2^32 spheres");
        let mut items: Vec<Item> = (0..count)
            .zip(&spheres)
            .map(|(index, s)| Item {
                index,
                bounds: Aabb::around(s),
            })
            .collect();
        let mut binary = Vec::with_capacity(spheres.len());
        let (root, _) = build(&mut items, 0, &mut binary, 0);
        let mut nodes = Vec::with_capacity(binary.len());
        let root = widen(&binary, root, &mut nodes);
        // Move the spheres into leaf order.
        let mut slots: Vec<Option<Sphere<M>>> = spheres.into_iter().map(Some).collect();
        let ordered = items
            .iter()
            .map(|it| {
                let sphere = slots[it.index as usize].take().expect("each sphere once");
                (sphere, it.index)
            })
            .collect();
        Bvh {
            nodes,
            root,
            spheres: ordered,
        }
    }

    /// How many spheres it holds.
    #[must_use]
    pub fn len(&self) -> usize {
        self.spheres.len()
    }

    /// Whether it holds no spheres.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.spheres.is_empty()
    }

    /// How many inner nodes the tree has.
    #[must_use]
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }
}

impl<M> From<HittableList<Sphere<M>>> for Bvh<M> {
    fn from(list: HittableList<Sphere<M>>) -> Bvh<M> {
        Bvh::new(list.objects)
    }
}

impl<M> Hittable for Bvh<M> {
    type Material = M;

    #[inline]
    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, M>> {
        self.nearest(ray, t_min, t_max)
            .map(|found| found.record(ray))
    }

    /// The list's answer: the nearest sphere's own bound, from its re-projected point.
    fn hit_bounded(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<(HitRecord<'_, M>, f64)> {
        let found = self.nearest(ray, t_min, t_max)?;
        // The sphere's nearest root in (t_min, t] is t itself: the same hit, bounded.
        found.sphere.hit_bounded(ray, t_min, next_up(found.t))
    }
}

impl<M> Bvh<M> {
    /// The nearest hit in `(t_min, t_max)`, as [`Hittable::hit`] finds it, its record not made.
    #[inline]
    #[must_use]
    pub fn nearest(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Found<'_, M>> {
        if self.spheres.is_empty() {
            return None;
        }
        // No test of the whole tree's box: the root node tests its children's boxes anyway.
        DEFERRED.with_borrow_mut(|[stack, _]| {
            stack.clear();
            #[cfg(any(
                target_arch = "x86_64",
                all(target_arch = "wasm32", target_feature = "simd128")
            ))]
            if let Some(narrow) = Narrow::new(ray, t_min) {
                let mut walk = Walk::new(self.root, ray, narrow, t_min, t_max, stack);
                self.walk_narrow(&mut walk);
                return walk.found();
            }
            self.nearest_in_f64(ray, t_min, t_max, stack)
        })
    }

    /// [`Bvh::nearest`] with every box tested in `f64`: for any ray on any processor.
    fn nearest_in_f64<'w>(
        &'w self,
        ray: &Ray,
        t_min: f64,
        t_max: f64,
        stack: &mut Deferred,
    ) -> Option<Found<'w, M>> {
        let mut walk = Walk::new(self.root, ray, RayInverse::new(ray), t_min, t_max, stack);
        while self.step(&mut walk) {}
        walk.found()
    }
}

/// A ray's nearest hit as the tree finds it: the sphere and the ray parameter, its record
/// ([`Found::record`]) made by whoever needs it. Small: two full records, written field by field
/// and copied on as whole words, made each step of a pair wait for its stores to land.
#[derive(Debug)]
pub struct Found<'w, M> {
    /// The sphere hit.
    pub sphere: &'w Sphere<M>,
    /// The ray parameter of the hit.
    pub t: f64,
}

// By hand: a derive would copy only where the material `M` is `Copy` itself.
impl<M> Clone for Found<'_, M> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M> Copy for Found<'_, M> {}

impl<'w, M> Found<'w, M> {
    /// The hit record, as [`Hittable::hit`] gives it, of `ray` (the ray that found the hit).
    #[inline]
    #[must_use]
    pub fn record(self, ray: &Ray) -> HitRecord<'w, M> {
        self.sphere.record(ray, self.t)
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::accel::beam::Beam;
    use crate::book::random::{pixel_rng, random_unit_vector, uniform};
    use crate::book::vec3::Vec3;
    use node::WIDTH;

    /// `n` random spheres, a ground-like giant, then a coincident twin of every one, so
    /// every hit is a tie that the list gives to the first.
    pub(super) fn random_spheres(n: usize, seed: u64) -> Vec<Sphere<u32>> {
        let mut rng = pixel_rng(seed, 0);
        let mut v: Vec<Sphere<u32>> = (0..n as u32)
            .map(|i| {
                let c = 10.0 * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng));
                Sphere::with_material(c, 0.2 + uniform(&mut rng), i)
            })
            .collect();
        v.push(Sphere::with_material(
            Vec3::new(5.0, -1000.0, 5.0),
            1000.0,
            n as u32,
        ));
        let twins: Vec<_> = v
            .iter()
            .map(|s| Sphere::with_material(s.center, s.radius, s.material + 1000))
            .collect();
        v.extend(twins);
        v
    }

    #[test]
    fn the_tree_finds_exactly_the_lists_hit() {
        let spheres = random_spheres(300, 5);
        let list: HittableList<_> = spheres.iter().copied().collect();
        let bvh = Bvh::new(spheres.clone());
        assert_eq!(bvh.len(), spheres.len());
        // Not one leaf: a tree of L leaves has at least (L − 1)/(WIDTH − 1) nodes.
        assert!(bvh.node_count() >= (spheres.len() / MAX_LEAF - 1) / (WIDTH - 1));
        let mut rng = pixel_rng(6, 1);
        let (mut hits, mut won_by_first) = (0, 0);
        for _ in 0..20_000 {
            let o = Vec3::new(-5.0, 0.0, -5.0)
                + 20.0 * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng));
            let ray = Ray::new(o, random_unit_vector(&mut rng));
            let (a, b) = (
                list.hit(&ray, 0.001, f64::INFINITY),
                bvh.hit(&ray, 0.001, f64::INFINITY),
            );
            // `hit` tests the boxes in `f32` where the processor can; in `f64` it must agree.
            let portable = bvh
                .nearest_in_f64(&ray, 0.001, f64::INFINITY, &mut Deferred::new())
                .map(|found| found.record(&ray));
            let key = |r: &Option<HitRecord<'_, u32>>| r.map(|r| (r.t.to_bits(), *r.material, r.p));
            assert_eq!(key(&portable), key(&b));
            assert_eq!(a.is_some(), b.is_some());
            // The offset acne guard asks for the bound too: the tree must give the list's.
            let bounded = |r: Option<(HitRecord<'_, u32>, f64)>| {
                r.map(|(r, bound)| (r.t.to_bits(), *r.material, r.p, r.normal, bound.to_bits()))
            };
            assert_eq!(
                bounded(list.hit_bounded(&ray, 0.0, f64::INFINITY)),
                bounded(bvh.hit_bounded(&ray, 0.0, f64::INFINITY))
            );
            if let (Some(a), Some(b)) = (a, b) {
                hits += 1;
                won_by_first += usize::from(*b.material < 1000);
                assert_eq!(a.t.to_bits(), b.t.to_bits());
                assert_eq!(a.material, b.material);
                assert_eq!(a.p, b.p);
                assert_eq!(a.normal, b.normal);
            }
        }
        assert!(hits > 10_000);
        // Every hit was a tie between twins: the first in the list won it.
        assert!(won_by_first == hits);
    }

    #[test]
    fn coincident_spheres_build_to_the_depth_limit_and_the_first_wins() {
        // Every split of equal boxes costs the same (but for rounding), so the build splits
        // on until its depth limit.
        let spheres: Vec<_> = (0..64)
            .map(|m| Sphere::with_material(Vec3::new(0.0, 0.0, -5.0), 1.0, m))
            .collect();
        let bvh = Bvh::new(spheres);
        // The limit reached: only there does the build make a leaf of more than `MAX_LEAF`.
        let leaves = bvh
            .nodes
            .iter()
            .flat_map(|n| n.children)
            .filter(|c| c.is_leaf());
        assert!(leaves.map(|c| c.count as usize).max() > Some(MAX_LEAF));
        let mut rng = pixel_rng(7, 1);
        for _ in 0..200 {
            let ray = Ray::new(
                Vec3::ZERO,
                Vec3::new(0.0, 0.0, -5.0) + 0.5 * random_unit_vector(&mut rng),
            );
            let rec = bvh.hit(&ray, 0.001, f64::INFINITY).unwrap();
            assert_eq!(*rec.material, 0);
            let [a, b] = bvh.hit_pair([&ray, &ray], 0.001);
            assert_eq!(
                [a, b].map(|f| f.map(|f| (f.t.to_bits(), f.sphere.material))),
                [Some((rec.t.to_bits(), 0)); 2]
            );
        }
    }

    #[test]
    fn empty_and_single() {
        let key = |r: Option<HitRecord<'_, ()>>| r.map(|r| (r.t.to_bits(), r.p));
        let empty: Bvh<()> = Bvh::new(Vec::new());
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        assert!(empty.is_empty() && empty.hit(&ray, 0.0, f64::INFINITY).is_none());
        let one = Bvh::new(vec![Sphere::new(Vec3::new(0.0, 0.0, -3.0), 1.0)]);
        assert_eq!(one.hit(&ray, 0.0, f64::INFINITY).unwrap().t, 2.0);
        assert!(one.hit(&ray, 0.0, 1.5).is_none());
        // A beam meets nothing in the empty tree, and the one sphere straight ahead of the camera.
        let camera = crate::book::camera::Camera::AXIS_ALIGNED;
        let beam = Beam::through(&camera, (0.45, 0.55), (0.45, 0.55));
        assert_eq!(empty.met_by(&beam, MAX_LEAF), Some(Vec::new()));
        let met = one
            .met_by(&beam, MAX_LEAF)
            .expect("one sphere is within the limit");
        assert_eq!(met.len(), 1);
        assert_eq!(
            key(one.hit_among(&ray, 0.0, &met).map(|f| f.record(&ray))),
            key(one.hit(&ray, 0.0, f64::INFINITY))
        );
        assert_eq!(one.met_by(&beam, 0), None);
    }
}
