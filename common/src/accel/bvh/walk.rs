//! Chapter 12 (beyond the book): one ray's walk through the tree, a node or a leaf a step, so
//! that two walks can take turns (`pair`). At a node it tests the eight boxes, goes on into the
//! nearest child the ray enters and defers the others, nearest on top; a deferred subtree the
//! ray enters beyond the nearest hit found since is dropped unvisited.

use super::deferred::Deferred;
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
use super::node::Narrow;
use super::node::{Node, WIDTH, up};
use super::{Bvh, Child, Found};
use crate::accel::aabb::RayInverse;
use crate::book::ray::Ray;
use crate::book::sphere::Sphere;

thread_local! {
    /// Each thread's stacks of deferred subtrees, kept from ray to ray: nothing to clear but
    /// their lengths. A ray walked alone uses the first; two walked in turn
    /// ([`Bvh::hit_pair`]) use both.
    pub(super) static DEFERRED: std::cell::RefCell<[Deferred; 2]> =
        const { std::cell::RefCell::new([Deferred::new(), Deferred::new()]) };
}

/// A ray set up for a node's box test: in `f64` ([`RayInverse`], any ray on any processor) or
/// in `f32` ([`Narrow`]).
pub(super) trait Slabs: Copy {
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

#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
impl Slabs for Narrow {
    #[inline(always)]
    fn enter(&self, node: &Node, _: f64, _: f64, bound: f32) -> (u32, [f32; WIDTH]) {
        node.enter_narrow(self, bound)
    }
}

/// One ray's walk through the tree, a node or a leaf a step, so two walks can take turns.
pub(super) struct Walk<'w, 'r, M, S> {
    pub(super) ray: &'r Ray,
    /// The ray set up for the box tests.
    pub(super) slabs: S,
    pub(super) t_min: f64,
    /// The nearest hit's t so far (at first the interval's end).
    pub(super) closest: f64,
    /// `closest` rounded up to `f32`, the far bound of the `f32` box tests (the `f64` ones
    /// ignore it): rounded once each time `closest` shrinks, not at every node.
    pub(super) bound: f32,
    /// The winner so far, at `closest`: its index in the list and the sphere. Its record (a
    /// point and a division for the normal) is made once, for the last winner only.
    pub(super) best: Option<(u32, &'w Sphere<M>)>,
    /// The node or leaf the next step visits.
    pub(super) child: Child,
    /// The subtrees deferred, each with where the ray enters it (rounded down).
    pub(super) stack: &'r mut Deferred,
}

impl<'w, 'r, M, S: Slabs> Walk<'w, 'r, M, S> {
    /// A walk from `root` for `ray` in `(t_min, t_max)`, deferring subtrees on `stack` (empty).
    #[inline(always)]
    pub(super) fn new(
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
    pub(super) fn found(&self) -> Option<Found<'w, M>> {
        self.best.map(|(_, sphere)| Found {
            sphere,
            t: self.closest,
        })
    }
}

impl<M> Bvh<M> {
    /// One step of `walk`: its leaf's spheres, or its node's boxes. False once nothing is left.
    #[inline(always)]
    pub(super) fn step<'w, S: Slabs>(&'w self, walk: &mut Walk<'w, '_, M, S>) -> bool {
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

    /// A walk to its end in `f32`: on x86-64 compiled for AVX2 and FMA, so that
    /// `Node::enter_narrow`'s arithmetic is inlined into it as vector instructions; in
    /// WebAssembly built with `simd128`, as the module is.
    #[cfg(any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    ))]
    #[inline(always)]
    pub(super) fn walk_narrow<'w>(&'w self, walk: &mut Walk<'w, '_, M, Narrow>) {
        // SAFETY: a `Narrow` exists only where the processor has AVX2 and FMA.
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        unsafe {
            self.walk_avx2(walk);
        }
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        while self.step(walk) {}
    }

    #[cfg(target_arch = "x86_64")]
    /// [`Bvh::walk_narrow`] compiled for AVX2 and FMA.
    #[target_feature(enable = "avx2,fma")]
    fn walk_avx2<'w>(&'w self, walk: &mut Walk<'w, '_, M, Narrow>) {
        while self.step(walk) {}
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

#[cfg(test)]
mod tests {
    use super::super::MAX_DEPTH;
    use super::super::tests::random_spheres;
    use super::*;
    use crate::accel::aabb::Aabb;
    use crate::book::hittable::{HitRecord, Hittable, HittableList};
    use crate::book::vec3::Vec3;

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
}
