//! Chapter 12 (beyond the book): a bounding volume hierarchy over spheres, so a ray tests a few
//! boxes and a handful of spheres instead of all 485 of the cover.
//!
//! The build is the surface area heuristic with a full sweep (every split of the centroids
//! sorted along each axis is costed). It is chosen over a median split because of the cover's
//! ground: a sphere of radius 1000 whose box holds the whole scene. A median split would put it
//! in one half, and that half's box would then hold everything, so every ray would walk it;
//! the heuristic sees the cost and hangs the ground alone under the root. A full sweep is
//! O(n log² n), a few milliseconds for thousands of spheres, so binning buys nothing here.
//!
//! The binary tree is then widened to eight children a node (`build::widen`), their boxes stored
//! in `f32` (`node`): the traversal tests a node's eight boxes at once, with eight-lane vector
//! instructions, and a ray walks a third as many levels. Four `f64` children a node made the
//! cover about 1.6 times as fast as the binary tree; eight `f32` ones are 3–4 % faster still.
//!
//! The hierarchy returns exactly the hit the plain list returns: the nearest, and at equal t
//! the sphere that comes first in the list (the list keeps the first of equal hits because it
//! only accepts hits strictly nearer than the best so far).

mod build;
mod deferred;
mod node;

use crate::accel::aabb::{Aabb, RayInverse};
use crate::accel::beam::Beam;
use crate::accel::behind::behind;
use crate::book::hittable::{HitRecord, Hittable, HittableList};
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;
use build::{Item, build, widen};
use deferred::Deferred;
#[cfg(target_arch = "x86_64")]
use node::Narrow;
use node::{Node, WIDTH, up};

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

/// The next float above a positive `t` (∞ stays ∞): turns the open bound t < t_max into t ≤ t_max.
#[inline]
fn next_up(t: f64) -> f64 {
    if t.is_finite() {
        f64::from_bits(t.to_bits() + 1)
    } else {
        t
    }
}

/// Whether a hit at `t` on the list's sphere `index` wins over the best so far, `best` at
/// `closest`: it is nearer, or as near and earlier in the list. The list's tie rule, for
/// spheres tested in another order than the list's.
#[inline(always)]
fn wins<S>(t: f64, index: u32, closest: f64, best: Option<(u32, S)>) -> bool {
    t < closest || best.is_some_and(|(b, _)| t == closest && index < b)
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
            #[cfg(target_arch = "x86_64")]
            if let Some(narrow) = Narrow::new(ray, t_min) {
                let mut walk = Walk::new(self.root, ray, narrow, t_min, t_max, stack);
                // SAFETY: a `Narrow` exists only where the processor has AVX2 and FMA.
                #[allow(unsafe_code)]
                unsafe {
                    self.walk_narrow(&mut walk);
                }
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

thread_local! {
    /// Each thread's stacks of deferred subtrees, kept from ray to ray: nothing to clear but
    /// their lengths. A ray walked alone uses the first; two walked in turn
    /// ([`Bvh::hit_pair`]) use both.
    static DEFERRED: std::cell::RefCell<[Deferred; 2]> =
        const { std::cell::RefCell::new([Deferred::new(), Deferred::new()]) };
}

/// A ray set up for a node's box test: in `f64` ([`RayInverse`], any ray on any processor) or
/// in `f32` ([`Narrow`]).
trait Slabs: Copy {
    /// Which of `node`'s children the ray meets within `(t_min, closest)`, as bits, and where
    /// it enters each, rounded down; `bound` is `closest` rounded up to `f32`.
    fn enter(&self, node: &Node, t_min: f64, closest: f64, bound: f32) -> (u32, [f32; WIDTH]);
}

impl Slabs for RayInverse {
    #[inline(always)]
    fn enter(&self, node: &Node, t_min: f64, closest: f64, _: f32) -> (u32, [f32; WIDTH]) {
        node.enter(self, t_min, closest)
    }
}

#[cfg(target_arch = "x86_64")]
impl Slabs for Narrow {
    #[inline(always)]
    fn enter(&self, node: &Node, _: f64, _: f64, bound: f32) -> (u32, [f32; WIDTH]) {
        node.enter_narrow(self, bound)
    }
}

/// One ray's walk through the tree, a node or a leaf a step, so two walks can take turns.
struct Walk<'w, 'r, M, S> {
    ray: &'r Ray,
    /// The ray set up for the box tests.
    slabs: S,
    t_min: f64,
    /// The nearest hit's t so far (at first the interval's end).
    closest: f64,
    /// `closest` rounded up to `f32`, the far bound of the `f32` box tests (the `f64` ones
    /// ignore it): rounded once each time `closest` shrinks, not at every node.
    bound: f32,
    /// The winner so far, at `closest`: its index in the list and the sphere. Its record (a
    /// point and a division for the normal) is made once, for the last winner only.
    best: Option<(u32, &'w Sphere<M>)>,
    /// The node or leaf the next step visits.
    child: Child,
    /// The subtrees deferred, each with where the ray enters it (rounded down).
    stack: &'r mut Deferred,
}

impl<'w, 'r, M, S: Slabs> Walk<'w, 'r, M, S> {
    /// A walk from `root` for `ray` in `(t_min, t_max)`, deferring subtrees on `stack` (empty).
    #[inline(always)]
    fn new(
        root: Child,
        ray: &'r Ray,
        slabs: S,
        t_min: f64,
        t_max: f64,
        stack: &'r mut Deferred,
    ) -> Self {
        Walk {
            ray,
            slabs,
            t_min,
            closest: t_max,
            bound: up(t_max),
            best: None,
            child: root,
            stack,
        }
    }

    /// The sphere hit and where, its record not yet made.
    #[inline(always)]
    fn found(&self) -> Option<Found<'w, M>> {
        self.best.map(|(_, sphere)| Found {
            sphere,
            t: self.closest,
        })
    }
}

impl<M> Bvh<M> {
    /// One step of `walk`: its leaf's spheres, or its node's boxes. False once nothing is left.
    #[inline(always)]
    fn step<'w, S: Slabs>(&'w self, walk: &mut Walk<'w, '_, M, S>) -> bool {
        let child = walk.child;
        if child.is_leaf() {
            self.leaf(walk, child);
        } else {
            debug_assert!((child.first as usize) < self.nodes.len());
            // SAFETY: an inner child's `first` is the index of its node, which the build
            // (`build::widen`) pushed before it made the child: always in bounds. No bounds
            // check on the walk's chain (2-4 % of the render, with the leaf's below).
            #[allow(unsafe_code)]
            let node = unsafe { self.nodes.get_unchecked(child.first as usize) };
            let (hit, t) = walk.slabs.enter(node, walk.t_min, walk.closest, walk.bound);
            if descend(walk, node, hit, &t) {
                return true;
            }
        }
        resume(walk)
    }

    /// A walk to its end in `f32`, compiled for AVX2 and FMA so that `Node::enter_narrow`'s
    /// arithmetic is inlined into it as vector instructions.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn walk_narrow<'w>(&'w self, walk: &mut Walk<'w, '_, M, Narrow>) {
        while self.step(walk) {}
    }

    /// A leaf's spheres tested against the best so far.
    #[inline(always)]
    fn leaf<'w, S>(&'w self, walk: &mut Walk<'w, '_, M, S>, child: Child) {
        let leaf = child.first as usize..(child.first + child.count) as usize;
        debug_assert!(leaf.end <= self.spheres.len());
        // SAFETY: a leaf's spheres are a run of the list the build sorted, `first` to
        // `first + count`, which it made from that list's own indices: always in bounds.
        #[allow(unsafe_code)]
        let spheres = unsafe { self.spheres.get_unchecked(leaf) };
        for (sphere, index) in spheres {
            let index = *index;
            // Most misses are the sphere the ray has just left: skip their full test.
            if behind(sphere, walk.ray, walk.t_min) {
                continue;
            }
            // Also take a hit at exactly the best t, to apply the list's tie rule.
            let limit = next_up(walk.closest);
            let Some(t) = sphere.nearest_root(walk.ray, walk.t_min, limit) else {
                continue;
            };
            if wins(t, index, walk.closest, walk.best) {
                walk.closest = t;
                walk.bound = up(t);
                walk.best = Some((index, sphere));
            }
        }
    }
}

/// Goes on into the children of `node` whose boxes the ray meets (the bits of `hit`, entered
/// at `t`): true if the walk has its next child, false if it must resume a deferred one.
#[inline(always)]
fn descend<M, S>(walk: &mut Walk<'_, '_, M, S>, node: &Node, hit: u32, t: &[f32; WIDTH]) -> bool {
    // Most nodes let the ray into one or two children: handle those without a sort.
    // (Bit tricks, not `count_ones`: x86-64's baseline has no popcount instruction.)
    let rest = hit & hit.wrapping_sub(1);
    if hit != 0 && rest == 0 {
        walk.child = node.children[hit.trailing_zeros() as usize];
        return true;
    }
    if hit != 0 && rest & rest.wrapping_sub(1) == 0 {
        let (a, b) = (
            hit.trailing_zeros() as usize,
            31 - hit.leading_zeros() as usize,
        );
        // Nearer child first: its hits shrink `closest` and may cull the other.
        let (near, far) = if t[b] < t[a] { (b, a) } else { (a, b) };
        walk.stack.push((t[far], node.children[far]));
        walk.child = node.children[near];
        return true;
    }
    // Three or more: push them farthest first (an insertion sort), so the nearest is resumed
    // first.
    let bottom = walk.stack.len();
    let mut left = hit;
    while left != 0 {
        let k = left.trailing_zeros() as usize;
        left &= left - 1;
        walk.stack.push((t[k], node.children[k]));
        let mut at = walk.stack.len() - 1;
        while at > bottom && walk.stack.entry(at - 1) < t[k] {
            walk.stack.swap(at, at - 1);
            at -= 1;
        }
    }
    false
}

/// Resumes the nearest deferred subtree that can still hold a nearer hit; false if none is left.
#[inline(always)]
fn resume<M, S>(walk: &mut Walk<'_, '_, M, S>) -> bool {
    while let Some((entry, deferred)) = walk.stack.pop() {
        if f64::from(entry) <= walk.closest {
            walk.child = deferred;
            return true;
        }
    }
    false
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

/// A sphere a beam may meet ([`Bvh::met_by`]): where it is in the tree, and the least ray
/// parameter at which a ray of the beam can reach it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Met {
    earliest: f64,
    sphere: u32,
}

impl<M> Bvh<M> {
    /// The spheres `beam` may meet, nearest first, for [`Bvh::hit_among`], found by walking the
    /// tree, a node's children tested by the balls around their boxes; `None` once there are
    /// more than `most` (then a ray of the beam is better off walking the tree).
    #[must_use]
    pub fn met_by(&self, beam: &Beam, most: usize) -> Option<Vec<Met>> {
        let mut met = Vec::new();
        let mut todo = vec![self.root];
        while let Some(child) = todo.pop() {
            if child.is_leaf() {
                for sphere in child.first..child.first + child.count {
                    let (s, _) = &self.spheres[sphere as usize];
                    if let Some(earliest) = beam.meets(s.center, s.radius) {
                        met.push(Met { earliest, sphere });
                    }
                }
                if met.len() > most {
                    return None;
                }
                continue;
            }
            let node = &self.nodes[child.first as usize];
            for k in 0..WIDTH {
                // An unused slot has no box; a used one's is padded, so the ball around it holds
                // every sphere of the subtree.
                let Some(bounds) = node.slot(k) else { continue };
                let half_diagonal = 0.5 * (bounds.max - bounds.min).length();
                if beam.meets(bounds.centroid(), half_diagonal).is_some() {
                    todo.push(node.children[k]);
                }
            }
        }
        met.sort_unstable_by(|a, b| {
            a.earliest
                .total_cmp(&b.earliest)
                .then(a.sphere.cmp(&b.sphere))
        });
        Some(met)
    }

    /// The hit [`Hittable::hit`] gives `ray` in `(t_min, ∞)`, for a ray that can meet no sphere
    /// but those in `among` (from [`Bvh::met_by`] for a beam the ray is in), tested nearest
    /// first until the rest are known to be no nearer.
    #[inline]
    #[must_use]
    pub fn hit_among(&self, ray: &Ray, t_min: f64, among: &[Met]) -> Option<Found<'_, M>> {
        let mut closest = f64::INFINITY;
        let mut best: Option<(u32, &Sphere<M>)> = None;
        for met in among {
            if met.earliest > closest {
                break;
            }
            let (sphere, index) = &self.spheres[met.sphere as usize];
            // Also take a hit at exactly the best t, to apply the list's tie rule.
            let Some(t) = sphere.nearest_root(ray, t_min, next_up(closest)) else {
                continue;
            };
            if wins(t, *index, closest, best) {
                closest = t;
                best = Some((*index, sphere));
            }
        }
        best.map(|(_, sphere)| Found { sphere, t: closest })
    }
}

impl<M> Bvh<M> {
    /// The nearest hits of two rays in `(t_min, ∞)`, each the one [`Hittable::hit`] gives it,
    /// found by walking the tree for both in turn.
    ///
    /// One walk is a chain: a node's boxes are tested before the next node is known. Stepping
    /// two walks in turn lets the processor work on one ray's node while the other's waits
    /// (`accel::pairs`: the cover renders 1.07–1.08 times as fast).
    pub fn hit_pair(&self, rays: [&Ray; 2], t_min: f64) -> [Option<Found<'_, M>>; 2] {
        if self.spheres.is_empty() {
            return [None, None];
        }
        DEFERRED.with_borrow_mut(|stacks| {
            let [sa, sb] = stacks;
            sa.clear();
            sb.clear();
            #[cfg(target_arch = "x86_64")]
            if let [Some(na), Some(nb)] = rays.map(|r| Narrow::new(r, t_min)) {
                let mut a = Walk::new(self.root, rays[0], na, t_min, f64::INFINITY, sa);
                let mut b = Walk::new(self.root, rays[1], nb, t_min, f64::INFINITY, sb);
                // SAFETY: a `Narrow` exists only where the processor has AVX2 and FMA.
                #[allow(unsafe_code)]
                unsafe {
                    self.pair_narrow(&mut a, &mut b);
                }
                return [a.found(), b.found()];
            }
            self.pair_in_f64(rays, t_min, [sa, sb])
        })
    }

    /// [`Bvh::hit_pair`] with every box tested in `f64`: for any rays on any processor. Not
    /// inlined, as the rare case, so that it does not crowd the common one.
    #[inline(never)]
    fn pair_in_f64<'w>(
        &'w self,
        rays: [&Ray; 2],
        t_min: f64,
        [sa, sb]: [&mut Deferred; 2],
    ) -> [Option<Found<'w, M>>; 2] {
        let [ia, ib] = rays.map(RayInverse::new);
        let mut a = Walk::new(self.root, rays[0], ia, t_min, f64::INFINITY, sa);
        let mut b = Walk::new(self.root, rays[1], ib, t_min, f64::INFINITY, sb);
        self.pair(&mut a, &mut b);
        [a.found(), b.found()]
    }

    /// The two walks of [`Bvh::hit_pair`], a step each in turn while both go on.
    #[inline(always)]
    fn pair<'w, S: Slabs>(&'w self, a: &mut Walk<'w, '_, M, S>, b: &mut Walk<'w, '_, M, S>) {
        let (mut on_a, mut on_b) = (true, true);
        while on_a && on_b {
            on_a = self.step(a);
            on_b = self.step(b);
        }
        while on_a {
            on_a = self.step(a);
        }
        while on_b {
            on_b = self.step(b);
        }
    }

    /// [`Bvh::pair`] in `f32`, compiled as [`Bvh::walk_narrow`] is. Not inlined either: inlined
    /// into the row's loop, the walks measured 1–2 % slower.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline(never)]
    fn pair_narrow<'w>(&'w self, a: &mut Walk<'w, '_, M, Narrow>, b: &mut Walk<'w, '_, M, Narrow>) {
        self.pair(a, b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::book::random::{pixel_rng, random_unit_vector, uniform};
    use crate::book::vec3::Vec3;

    /// `n` random spheres, a ground-like giant, then a coincident twin of every one, so
    /// every hit is a tie that the list gives to the first.
    fn random_spheres(n: usize, seed: u64) -> Vec<Sphere<u32>> {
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
    fn a_camera_ray_finds_the_lists_hit_among_the_spheres_its_beam_meets() {
        use crate::book::camera::Camera;
        let spheres = random_spheres(300, 9);
        let list: HittableList<_> = spheres.iter().copied().collect();
        let bvh = Bvh::new(spheres);
        let up = Vec3::new(0.0, 1.0, 0.0);
        let camera = Camera::with_lens(
            Vec3::new(25.0, 6.0, 18.0),
            Vec3::splat(5.0),
            up,
            40.0,
            1.5,
            0.5,
            20.0,
        );
        let mut rng = pixel_rng(10, 3);
        let (mut hits, mut tested, mut met_at_all) = (0, 0, 0);
        let key = |r: Option<HitRecord<'_, u32>>| r.map(|r| (r.t.to_bits(), *r.material, r.p));
        // Patches of a 60 x 40 image, 1 to 16 pixels a side, at random places.
        for patch in 0..400 {
            let side = 1 + patch % 16;
            let (i, j) = (
                (uniform(&mut rng) * 44.0) as u32,
                (uniform(&mut rng) * 24.0) as u32,
            );
            let s = (f64::from(i) / 60.0, f64::from(i + side) / 60.0);
            let t = (f64::from(j) / 40.0, f64::from(j + side) / 40.0);
            let met = bvh
                .met_by(&Beam::through(&camera, s, t), usize::MAX)
                .expect("no limit");
            met_at_all += met.len();
            assert!(met.windows(2).all(|w| w[0].earliest <= w[1].earliest));
            // Equally near spheres in the other order (each twin's second first): the tie rule,
            // not the order, must give the hit to the first in the list.
            let mut swapped = met.clone();
            swapped.sort_by(|a, b| {
                a.earliest
                    .total_cmp(&b.earliest)
                    .then(b.sphere.cmp(&a.sphere))
            });
            for _ in 0..50 {
                let u = s.0 + (s.1 - s.0) * uniform(&mut rng);
                let v = t.0 + (t.1 - t.0) * uniform(&mut rng);
                let ray = camera.get_ray_through_lens(u, v, &mut rng);
                let among = bvh.hit_among(&ray, 0.001, &met).map(|f| f.record(&ray));
                assert_eq!(key(among), key(list.hit(&ray, 0.001, f64::INFINITY)));
                let swapped = bvh.hit_among(&ray, 0.001, &swapped).map(|f| f.record(&ray));
                assert_eq!(key(swapped), key(among));
                tested += 1;
                hits += usize::from(among.is_some());
            }
        }
        // Most rays hit (each a tie between twins, which the list gives to the first), and
        // each patch's list leaves out most of the 602 spheres of this crowded box.
        assert!(hits > tested / 2, "{hits} hits of {tested}");
        assert!(
            met_at_all < 400 * 602 / 4,
            "{met_at_all} met by 400 patches"
        );
    }

    #[test]
    fn two_rays_walked_in_turn_find_what_each_finds_alone() {
        let spheres = random_spheres(300, 7);
        let bvh = Bvh::new(spheres);
        let key =
            |r: Option<HitRecord<'_, u32>>| r.map(|r| (r.t.to_bits(), *r.material, r.p, r.normal));
        let mut rng = pixel_rng(8, 2);
        let mut ray = || {
            let o = Vec3::new(-5.0, 0.0, -5.0)
                + 20.0 * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng));
            Ray::new(o, random_unit_vector(&mut rng))
        };
        let (mut hits, mut one_of_two) = (0, 0);
        for _ in 0..10_000 {
            let (a, b) = (ray(), ray());
            let alone = [
                bvh.hit(&a, 0.001, f64::INFINITY),
                bvh.hit(&b, 0.001, f64::INFINITY),
            ];
            let expected = alone.map(key);
            let records = |found: [Option<Found<'_, u32>>; 2]| {
                [
                    found[0].map(|f| f.record(&a)),
                    found[1].map(|f| f.record(&b)),
                ]
                .map(key)
            };
            assert_eq!(records(bvh.hit_pair([&a, &b], 0.001)), expected);
            // `hit_pair` tests the boxes in `f32` where the processor can; in `f64` too.
            let stacks = [&mut Deferred::new(), &mut Deferred::new()];
            assert_eq!(records(bvh.pair_in_f64([&a, &b], 0.001, stacks)), expected);
            // One ray at a time, as a row's last pixel is traced, too.
            let inf = f64::INFINITY;
            let found = [bvh.nearest(&a, 0.001, inf), bvh.nearest(&b, 0.001, inf)];
            assert_eq!(records(found), expected);
            hits += expected.iter().filter(|e| e.is_some()).count();
            one_of_two += usize::from(expected[0].is_some() != expected[1].is_some());
        }
        // Pairs of hits, of misses, and of one each (where one walk goes on alone).
        assert!(
            hits > 5_000 && one_of_two > 1_000,
            "{hits} hits, {one_of_two} mixed"
        );
        // And an empty tree hits nothing.
        let empty: Bvh<u32> = Bvh::new(Vec::new());
        let r = ray();
        assert!(empty.hit_pair([&r, &r], 0.001).iter().all(Option::is_none));
    }

    /// Hits by the list, the tree as `hit` runs it, and the tree's portable build, as bits.
    fn three_ways(
        list: &HittableList<Sphere<u32>>,
        bvh: &Bvh<u32>,
        ray: &Ray,
    ) -> [Option<(u64, u32)>; 3] {
        let key = |r: Option<HitRecord<'_, u32>>| r.map(|r| (r.t.to_bits(), *r.material));
        let portable = bvh
            .nearest_in_f64(ray, 0.001, f64::INFINITY, &mut Deferred::new())
            .map(|found| found.record(ray));
        [
            key(list.hit(ray, 0.001, f64::INFINITY)),
            key(bvh.hit(ray, 0.001, f64::INFINITY)),
            key(portable),
        ]
    }

    #[test]
    fn rays_along_the_axes_and_in_the_boxes_planes_find_the_lists_hit() {
        // A zero direction component makes its slab bounds ±∞ (and −0 makes them −∞ the other
        // way round), and a ray starting in a box's face plane makes one of them 0·∞ = NaN.
        // (Such a ray only grazes the box, which the padded sphere inside does not reach, so
        // whether the NaN culls cannot change a hit; the sign of a zero can, and this catches it.)
        let spheres = random_spheres(200, 9);
        let list: HittableList<_> = spheres.iter().copied().collect();
        let bvh = Bvh::new(spheres.clone());
        let mut hits = 0;
        for s in &spheres[..100] {
            let b = Aabb::around(s);
            for x in [b.min.x, b.max.x, s.center.x] {
                let c = s.center;
                for (o, d) in [
                    (Vec3::new(x, c.y, -20.0), Vec3::new(0.0, 0.0, 1.0)),
                    (Vec3::new(x, c.y, 30.0), Vec3::new(0.0, 0.0, -1.0)),
                    (Vec3::new(x, 30.0, c.z), Vec3::new(0.0, -1.0, 0.0)),
                    (Vec3::new(x, c.y, c.z), Vec3::new(0.0, 1.0, 0.0)),
                ] {
                    // The same direction with its zero components −0 instead of +0.
                    let flip = |v: f64| if v == 0.0 { -0.0 } else { v };
                    for d in [d, Vec3::new(flip(d.x), flip(d.y), flip(d.z))] {
                        let [a, b, p] = three_ways(&list, &bvh, &Ray::new(o, d));
                        assert_eq!(a, b, "from {o:?} along {d:?}");
                        assert_eq!(a, p, "portable, from {o:?} along {d:?}");
                        hits += usize::from(a.is_some());
                    }
                }
            }
        }
        // Through every centre at least: the rays do meet spheres.
        assert!(hits > 600, "{hits}");
    }

    #[test]
    fn a_tie_across_leaves_goes_to_the_first_in_the_list() {
        // Built by hand so the later twin sits in the leaf visited first: a tie the build's
        // ordering would otherwise hide.
        let twin = |material| Sphere::with_material(Vec3::new(0.0, 0.0, -3.0), 1.0, material);
        let bounds = Aabb::around(&twin(0));
        let mut node = Node::EMPTY;
        node.set(0, Child { first: 0, count: 1 }, &bounds);
        node.set(1, Child { first: 1, count: 1 }, &bounds);
        let bvh = Bvh {
            nodes: vec![node],
            root: Child::inner(0),
            spheres: vec![(twin(1), 1), (twin(0), 0)],
        };
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        let rec = bvh.hit(&ray, 0.001, f64::INFINITY).unwrap();
        assert_eq!((rec.t, *rec.material), (2.0, 0));
    }

    #[test]
    fn the_deepest_walk_the_build_allows_fits_its_stack() {
        // By hand, the worst case the deferred stack is sized for: a chain of nodes down to the
        // build's depth limit, each deferring seven leaves (entered farther than the chain's
        // next node), the last deferring all eight. One more would trip `Deferred::push`.
        let sphere = Sphere::with_material(Vec3::new(0.0, 0.0, -5.0), 1.0, 0);
        let leaf = Aabb::around(&sphere);
        let nearer = Aabb {
            min: Vec3::new(-1.0, -1.0, -10.0),
            max: Vec3::new(1.0, 1.0, -2.0),
        };
        let one = Child { first: 0, count: 1 };
        let nodes: Vec<Node> = (0..MAX_DEPTH)
            .map(|k| {
                let mut node = Node::EMPTY;
                for slot in 0..WIDTH {
                    node.set(slot, one, &leaf);
                }
                if k + 1 < MAX_DEPTH {
                    node.set(0, Child::inner(k + 1), &nearer);
                }
                node
            })
            .collect();
        let bvh = Bvh {
            nodes,
            root: Child::inner(0),
            spheres: vec![(sphere, 0)],
        };
        for ray in [
            // Along the axis the box tests are in `f64` (a direction component is 0); off it,
            // in `f32` where the processor can.
            Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0)),
            Ray::new(Vec3::ZERO, Vec3::new(1e-3, 1e-3, -1.0)),
        ] {
            let expected = sphere.hit(&ray, 0.001, f64::INFINITY).map(|r| r.t);
            assert!(expected.is_some());
            assert_eq!(bvh.hit(&ray, 0.001, f64::INFINITY).map(|r| r.t), expected);
            let walked = bvh.nearest_in_f64(&ray, 0.001, f64::INFINITY, &mut Deferred::new());
            assert_eq!(walked.map(|f| f.t), expected);
            let [a, b] = bvh.hit_pair([&ray, &ray], 0.001);
            assert_eq!([a.map(|f| f.t), b.map(|f| f.t)], [expected, expected]);
        }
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

    /// Where `ray` enters `b` within `(t_min, t_max)`, tested in `f64`.
    fn entry(b: Aabb, ray: &Ray, t_min: f64, t_max: f64) -> Option<f32> {
        // Unpadded: these tests' boxes are exact in `f32`.
        let (hit, t) = Node::unpadded(&b).enter(&RayInverse::new(ray), t_min, t_max);
        // The empty slots are missed by every ray.
        assert_eq!(hit & !1, 0);
        (hit & 1 != 0).then_some(t[0])
    }

    /// The same in `f32` (`None` where that test cannot take the ray or run), which must agree.
    fn entry_narrow(b: Aabb, ray: &Ray, t_min: f64, t_max: f64) -> Option<Option<f32>> {
        #[cfg(target_arch = "x86_64")]
        if let Some(narrow) = Narrow::new(ray, t_min) {
            let (hit, t) = Node::unpadded(&b).enter_narrow(&narrow, up(t_max));
            assert_eq!(hit & !1, 0);
            return Some((hit & 1 != 0).then_some(t[0]));
        }
        None
    }

    /// Where `ray` enters `b`, the same both ways where both can test it.
    fn entry_both(b: Aabb, ray: &Ray, t_min: f64, t_max: f64) -> Option<f32> {
        let wide = entry(b, ray, t_min, t_max);
        if let Some(narrow) = entry_narrow(b, ray, t_min, t_max) {
            assert_eq!(narrow, wide, "{ray:?}");
        }
        wide
    }

    fn unit_box() -> Aabb {
        Aabb {
            min: Vec3::splat(-1.0),
            max: Vec3::splat(1.0),
        }
    }

    #[test]
    fn entry_is_where_the_ray_crosses_the_first_slab() {
        let ray = Ray::new(Vec3::new(-5.0, 0.2, 0.1), Vec3::new(2.0, 0.1, 0.1));
        assert_eq!(entry_both(unit_box(), &ray, 0.0, f64::INFINITY), Some(2.0));
        // From inside, the entry is t_min itself (rounded down).
        let inside = Ray::new(Vec3::ZERO, Vec3::new(0.3, -0.2, 1.0));
        assert_eq!(
            entry_both(unit_box(), &inside, 0.001, f64::INFINITY),
            Some(node::down(0.001))
        );
    }

    #[test]
    fn misses_and_the_t_range_cull() {
        let b = unit_box();
        let away = Ray::new(Vec3::new(-5.0, 0.2, 0.1), Vec3::new(-1.0, 0.1, 0.1));
        assert!(entry_both(b, &away, 0.0, f64::INFINITY).is_none());
        let toward = Ray::new(Vec3::new(-5.0, 0.2, 0.1), Vec3::new(1.0, 0.01, 0.01));
        assert!(entry_both(b, &toward, 0.0, 3.9).is_none());
        assert!(entry_both(b, &toward, 0.0, 4.1).is_some());
        // A ray parallel to a slab and outside it is culled by that slab (in f64; the f32 test
        // does not take rays with a zero direction component).
        let beside = Ray::new(Vec3::new(-5.0, 1.5, 0.0), Vec3::new(1.0, 0.0, 0.0));
        assert!(entry(b, &beside, 0.0, f64::INFINITY).is_none());
        assert_eq!(entry_narrow(b, &beside, 0.0, f64::INFINITY), None);
    }

    #[test]
    fn a_ray_in_a_face_plane_is_not_culled_by_that_axis() {
        // Direction 0 in x and the origin exactly on the x = 1 face: (1 − 1)·∞ is NaN.
        let ray = Ray::new(Vec3::new(1.0, 0.0, -5.0), Vec3::new(0.0, 0.0, 1.0));
        assert!(entry(unit_box(), &ray, 0.0, f64::INFINITY).is_some());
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
