//! Chapter 12 (beyond the book): a leaf's spheres tested against the walk's best hit so far.
//! The tree tests spheres in another order than the list's, so it keeps the list's tie rule
//! itself: a hit at exactly the best t wins if its sphere comes first in the list.

use super::node::up;
use super::walk::Walk;
use super::{Bvh, Child};
use crate::accel::behind::behind;

/// The next float above a positive `t` (∞ stays ∞): turns the open bound t < t_max into t ≤ t_max.
#[inline]
pub(super) fn next_up(t: f64) -> f64 {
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
pub(super) fn wins<S>(t: f64, index: u32, closest: f64, best: Option<(u32, S)>) -> bool {
    t < closest || best.is_some_and(|(b, _)| t == closest && index < b)
}

impl<M> Bvh<M> {
    /// A leaf's spheres tested against the best so far.
    #[inline(always)]
    pub(super) fn leaf<'w, S>(&'w self, walk: &mut Walk<'w, '_, M, S>, child: Child) {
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

#[cfg(test)]
mod tests {
    use super::super::node::Node;
    use super::*;
    use crate::accel::aabb::Aabb;
    use crate::book::hittable::Hittable;
    use crate::book::ray::Ray;
    use crate::book::sphere::Sphere;
    use crate::book::vec3::Vec3;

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
}
