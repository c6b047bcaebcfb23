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
//! The hierarchy returns exactly the hit the plain list returns: the nearest, and at equal t
//! the sphere that comes first in the list (the list keeps the first of equal hits because it
//! only accepts hits strictly nearer than the best so far).

use crate::aabb::{Aabb, RayInverse};
use crate::hittable::{HitRecord, Hittable, HittableList};
use crate::ray::Ray;
use crate::sphere::Sphere;

/// The most spheres a leaf may hold.
const MAX_LEAF: usize = 4;
/// The cost of visiting a node (two box tests), relative to testing one sphere.
const TRAVERSAL_COST: f64 = 1.0;
/// Below this depth every node is a leaf, so the fixed traversal stack cannot overflow.
const MAX_DEPTH: usize = 48;
/// Room for the nodes a traversal defers: one per level.
const STACK: usize = MAX_DEPTH + 2;

/// A reference to a subtree: a leaf's range of spheres, or an inner node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Child {
    /// A leaf's first sphere, or an inner node's index.
    first: u32,
    /// How many spheres a leaf holds; 0 for an inner node.
    count: u32,
}

/// An inner node: the boxes of both children side by side, laid out by axis and then by child
/// so one pass tests both (the compiler pairs the two lanes into SSE2 instructions).
#[derive(Clone, Copy, Debug)]
struct Node {
    min: [[f64; 2]; 3],
    max: [[f64; 2]; 3],
    children: [Child; 2],
}

impl Node {
    /// Where the ray enters each child's box within `(t_min, t_max)`; a miss is +∞.
    #[inline]
    fn entries(&self, ray: &RayInverse, t_min: f64, t_max: f64) -> [f64; 2] {
        let mut t0 = [t_min; 2];
        let mut t1 = [t_max; 2];
        for axis in 0..3 {
            let (o, inv) = (ray.origin[axis], ray.inv_direction[axis]);
            // The near face first, by the direction's sign (see `Aabb::entry` for why NaN
            // bounds are dropped by these comparisons).
            let (lo, hi) = if ray.negative[axis] {
                (&self.max[axis], &self.min[axis])
            } else {
                (&self.min[axis], &self.max[axis])
            };
            for k in 0..2 {
                let (near, far) = ((lo[k] - o) * inv, (hi[k] - o) * inv);
                t0[k] = if near > t0[k] { near } else { t0[k] };
                t1[k] = if far < t1[k] { far } else { t1[k] };
            }
        }
        [0, 1].map(|k| if t0[k] <= t1[k] { t0[k] } else { f64::INFINITY })
    }
}

/// A bounding volume hierarchy over spheres made of `M`.
#[derive(Clone, Debug)]
pub struct Bvh<M> {
    nodes: Vec<Node>,
    root: Child,
    bounds: Aabb,
    /// The spheres in leaf order.
    spheres: Vec<Sphere<M>>,
    /// Each sphere's index in the list the hierarchy was built from: the tie-break.
    order: Vec<u32>,
}

/// A sphere being sorted into the tree.
#[derive(Clone, Copy)]
struct Item {
    index: u32,
    bounds: Aabb,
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
        let mut nodes = Vec::with_capacity(spheres.len());
        let (root, bounds) = build(&mut items, 0, &mut nodes, 0);
        // Move the spheres into leaf order.
        let mut slots: Vec<Option<Sphere<M>>> = spheres.into_iter().map(Some).collect();
        let ordered = items
            .iter()
            .map(|it| slots[it.index as usize].take().expect("each sphere once"))
            .collect();
        Bvh {
            nodes,
            root,
            bounds,
            spheres: ordered,
            order: items.iter().map(|it| it.index).collect(),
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

/// Builds the subtree over `items` (starting at list position `offset`): its reference and box.
fn build(items: &mut [Item], offset: usize, nodes: &mut Vec<Node>, depth: usize) -> (Child, Aabb) {
    let bounds = items.iter().fold(Aabb::EMPTY, |b, it| b.union(it.bounds));
    let n = items.len();
    let leaf = Child {
        first: offset as u32,
        count: n as u32,
    };
    if n <= 1 || depth >= MAX_DEPTH {
        return (leaf, bounds);
    }
    let Some((axis, split, cost)) = best_split(items, bounds.half_area()) else {
        return (leaf, bounds);
    };
    // A leaf costs one sphere test per sphere; split only if that is dearer.
    if n <= MAX_LEAF && n as f64 <= cost {
        return (leaf, bounds);
    }
    sort_along(items, axis);
    let here = nodes.len();
    nodes.push(Node {
        min: [[0.0; 2]; 3],
        max: [[0.0; 2]; 3],
        children: [leaf; 2],
    });
    let (left, right) = items.split_at_mut(split);
    let halves = [
        build(left, offset, nodes, depth + 1),
        build(right, offset + split, nodes, depth + 1),
    ];
    let node = &mut nodes[here];
    for (k, (child, b)) in halves.into_iter().enumerate() {
        node.children[k] = child;
        let (lo, hi) = b.corners();
        for axis in 0..3 {
            node.min[axis][k] = lo[axis];
            node.max[axis][k] = hi[axis];
        }
    }
    (
        Child {
            first: here as u32,
            count: 0,
        },
        bounds,
    )
}

/// Sorts by centroid along `axis`, then by list position, so the build is deterministic.
fn sort_along(items: &mut [Item], axis: usize) {
    items.sort_unstable_by(|a, b| {
        let (ca, cb) = (a.bounds.centroid()[axis], b.bounds.centroid()[axis]);
        ca.total_cmp(&cb).then(a.index.cmp(&b.index))
    });
}

/// The cheapest split by the surface area heuristic: (axis, how many go left, cost), with
/// cost in units of one sphere test; `None` if there is nothing to split.
fn best_split(items: &mut [Item], parent_area: f64) -> Option<(usize, usize, f64)> {
    let n = items.len();
    let mut best: Option<(usize, usize, f64)> = None;
    let mut right_areas = vec![0.0; n];
    for axis in 0..3 {
        sort_along(items, axis);
        let mut b = Aabb::EMPTY;
        for i in (1..n).rev() {
            b = b.union(items[i].bounds);
            right_areas[i] = b.half_area();
        }
        let mut b = Aabb::EMPTY;
        for i in 1..n {
            b = b.union(items[i - 1].bounds);
            let weighted = b.half_area() * i as f64 + right_areas[i] * (n - i) as f64;
            let cost = TRAVERSAL_COST + weighted / parent_area.max(f64::MIN_POSITIVE);
            if best.is_none_or(|(_, _, c)| cost < c) {
                best = Some((axis, i, cost));
            }
        }
    }
    best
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

impl<M> Hittable for Bvh<M> {
    type Material = M;

    fn hit(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<HitRecord<'_, M>> {
        if self.spheres.is_empty() {
            return None;
        }
        let inv = RayInverse::new(ray);
        self.bounds.entry(&inv, t_min, t_max)?;
        let mut closest = t_max;
        let mut best: Option<(u32, HitRecord<'_, M>)> = None;
        // A fixed array, not a Vec: no allocation per ray.
        let mut stack = [(self.root, 0.0f64); STACK];
        let mut depth = 0;
        let mut child = self.root;
        loop {
            if child.count > 0 {
                let first = child.first as usize;
                for k in first..first + child.count as usize {
                    // Also take a hit at exactly the best t, to apply the list's tie rule.
                    let Some(rec) = self.spheres[k].hit(ray, t_min, next_up(closest)) else {
                        continue;
                    };
                    let index = self.order[k];
                    let wins = rec.t < closest
                        || best
                            .as_ref()
                            .is_some_and(|(b, _)| rec.t == closest && index < *b);
                    if wins {
                        closest = rec.t;
                        best = Some((index, rec));
                    }
                }
            } else {
                let node = &self.nodes[child.first as usize];
                let [ta, tb] = node.entries(&inv, t_min, closest);
                let [a, b] = node.children;
                // Nearer child first: its hits shrink `closest` and may cull the other.
                let (near, t_near, far, t_far) = if tb < ta {
                    (b, tb, a, ta)
                } else {
                    (a, ta, b, tb)
                };
                if t_near < f64::INFINITY {
                    if t_far < f64::INFINITY {
                        stack[depth] = (far, t_far);
                        depth += 1;
                    }
                    child = near;
                    continue;
                }
            }
            // Resume the nearest deferred subtree that can still hold a nearer hit.
            loop {
                if depth == 0 {
                    return best.map(|(_, rec)| rec);
                }
                depth -= 1;
                let (deferred, entry) = stack[depth];
                if entry <= closest {
                    child = deferred;
                    break;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::{pixel_rng, random_unit_vector, uniform};
    use crate::vec3::Vec3;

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
        assert!(bvh.node_count() >= spheres.len() / MAX_LEAF);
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
            assert_eq!(a.is_some(), b.is_some());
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
    fn a_tie_across_leaves_goes_to_the_first_in_the_list() {
        // Built by hand so the later twin sits in the leaf visited first: a tie the build's
        // ordering would otherwise hide.
        let twin = |material| Sphere::with_material(Vec3::new(0.0, 0.0, -3.0), 1.0, material);
        let (lo, hi) = Aabb::around(&twin(0)).corners();
        let bvh = Bvh {
            nodes: vec![Node {
                min: lo.map(|x| [x; 2]),
                max: hi.map(|x| [x; 2]),
                children: [Child { first: 0, count: 1 }, Child { first: 1, count: 1 }],
            }],
            root: Child { first: 0, count: 0 },
            bounds: Aabb::around(&twin(0)),
            spheres: vec![twin(1), twin(0)],
            order: vec![1, 0],
        };
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        let rec = bvh.hit(&ray, 0.001, f64::INFINITY).unwrap();
        assert_eq!((rec.t, *rec.material), (2.0, 0));
    }

    #[test]
    fn empty_and_single() {
        let empty: Bvh<()> = Bvh::new(Vec::new());
        let ray = Ray::new(Vec3::ZERO, Vec3::new(0.0, 0.0, -1.0));
        assert!(empty.is_empty() && empty.hit(&ray, 0.0, f64::INFINITY).is_none());
        let one = Bvh::new(vec![Sphere::new(Vec3::new(0.0, 0.0, -3.0), 1.0)]);
        assert_eq!(one.hit(&ray, 0.0, f64::INFINITY).unwrap().t, 2.0);
        assert!(one.hit(&ray, 0.0, 1.5).is_none());
    }
}
