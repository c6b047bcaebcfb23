//! Chapter 12 (beyond the book): building the hierarchy. The surface area heuristic builds a
//! binary tree, which is then widened to eight children a node for the traversal.
//!
//! The heuristic takes a full sweep: every split of the centroids sorted along each axis is
//! costed. That is O(n log² n), a few milliseconds for thousands of spheres, so binning buys
//! nothing here. Widening only merges levels: a ray then walks a third as many of them.

use super::node::{Node, WIDTH};
use super::{Child, MAX_DEPTH, MAX_LEAF, TRAVERSAL_COST};
use crate::accel::aabb::Aabb;

/// A sphere being sorted into the tree.
#[derive(Clone, Copy)]
pub(super) struct Item {
    /// Its index in the list the hierarchy is built from.
    pub(super) index: u32,
    /// Its box.
    pub(super) bounds: Aabb,
}

/// A node of the binary tree the surface area heuristic builds, before it is widened.
pub(super) struct Binary {
    boxes: [Aabb; 2],
    children: [Child; 2],
}

/// Builds the binary subtree over `items` (starting at list position `offset`): its reference
/// and box.
pub(super) fn build(
    items: &mut [Item],
    offset: usize,
    nodes: &mut Vec<Binary>,
    depth: usize,
) -> (Child, Aabb) {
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
    nodes.push(Binary {
        boxes: [Aabb::EMPTY; 2],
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
        node.boxes[k] = b;
    }
    (Child::inner(here), bounds)
}

/// Turns the binary subtree at `child` into one of `WIDTH` children per node: each node takes
/// its children's children in place of its largest inner children until it has `WIDTH`. Fewer
/// levels means fewer trips through the traversal loop, and all eight boxes cost one pass.
pub(super) fn widen(binary: &[Binary], child: Child, nodes: &mut Vec<Node>) -> Child {
    if child.is_leaf() {
        return child;
    }
    let b = &binary[child.first as usize];
    let mut kids: Vec<(Child, Aabb)> = b.children.into_iter().zip(b.boxes).collect();
    while kids.len() < WIDTH {
        let inner = kids
            .iter()
            .enumerate()
            .filter(|(_, (c, _))| !c.is_leaf())
            .max_by(|(_, (_, a)), (_, (_, b))| a.half_area().total_cmp(&b.half_area()));
        let Some((at, &(c, _))) = inner else { break };
        let g = &binary[c.first as usize];
        kids.splice(at..=at, g.children.into_iter().zip(g.boxes));
    }
    let here = nodes.len();
    nodes.push(Node::EMPTY);
    for (k, (c, bx)) in kids.into_iter().enumerate() {
        let c = widen(binary, c, nodes);
        nodes[here].set(k, c, &bx);
    }
    Child::inner(here)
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
