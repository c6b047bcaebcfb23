//! Chapter 12 (beyond the book): a node of the traversed tree, eight children's boxes in `f32`,
//! and the slab tests that find where a ray enters each.
//!
//! A box only culls: the spheres' own `f64` tests decide every hit. So a box test may let a ray
//! through that misses, but must never stop one that hits. In `f32` the test's rounding is
//! coarser than the spheres' pads, so each face is moved outwards, by more than the `f32` test
//! can err for a ray starting within [`REACH`] of the origin, and then rounded outwards. Rays
//! from farther away, or with a direction component 0 or so small that `1/d` overflows `f32`,
//! and every ray on a processor without AVX2 and FMA, take the `f64` test of the same boxes
//! (`Node::enter`), which the spheres' own pads cover as before.

use super::Child;
use crate::accel::aabb::{Aabb, RayInverse};
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
use crate::book::ray::Ray;

/// How many children a node has: eight `f32` lanes fill one 256-bit register.
pub(super) const WIDTH: usize = 8;

/// Rays starting farther than this from the origin along some axis take the `f64` test.
pub(super) const REACH: f64 = 64.0;

/// A node: the boxes of up to eight children side by side, by face, then axis, then child, so
/// one pass of vector instructions tests all eight.
#[derive(Clone, Copy, Debug)]
// `C`: the bounds first, so each row of eight starts on a 32-byte boundary for the aligned loads.
#[repr(C, align(32))]
pub(super) struct Node {
    /// `bounds[0][axis][k]` is child k's minimum along `axis`, `bounds[1][axis][k]` its maximum.
    pub(super) bounds: [[[f32; WIDTH]; 3]; 2],
    /// What each slot holds: a leaf, an inner node, or nothing ([`Child::NONE`]).
    pub(super) children: [Child; WIDTH],
}

/// The largest `f32` at or below `x`.
pub(super) fn down(x: f64) -> f32 {
    let f = x as f32;
    if f64::from(f) > x { f.next_down() } else { f }
}

/// The smallest `f32` at or above `x`.
#[inline(always)]
pub(super) fn up(x: f64) -> f32 {
    let f = x as f32;
    if f.is_sign_negative() {
        return if f64::from(f) < x { f.next_up() } else { f };
    }
    // For a positive f the next f32 up is the next bit pattern (f32::MAX's is ∞), without a
    // branch: this runs once a node.
    f32::from_bits(f.to_bits() + u32::from(f64::from(f) < x))
}

/// How far a face at `x` is moved outwards: 2⁻¹⁹ (`REACH` + |x|), eight to sixteen times the
/// `f32` test's worst error in position, about 2⁻²⁴ (4 `REACH` + 2|x|) (see `Narrow`).
fn pad(x: f64) -> f64 {
    (REACH + x.abs()) * 2f64.powi(-19)
}

impl Node {
    /// A node whose slots are all unused: empty boxes, which every ray misses.
    pub(super) const EMPTY: Node = Node {
        bounds: [[[f32::INFINITY; WIDTH]; 3], [[f32::NEG_INFINITY; WIDTH]; 3]],
        children: [Child::NONE; WIDTH],
    };

    /// Puts `child`, inside `bounds`, in slot `k`, its box padded and rounded outwards.
    pub(super) fn set(&mut self, k: usize, child: Child, bounds: &Aabb) {
        let (lo, hi) = bounds.corners();
        for axis in 0..3 {
            self.bounds[0][axis][k] = down(lo[axis] - pad(lo[axis]));
            self.bounds[1][axis][k] = up(hi[axis] + pad(hi[axis]));
        }
        self.children[k] = child;
    }

    /// A node holding `b` alone in slot 0, its faces rounded to the nearest `f32` and not
    /// padded: what the pads are there to avoid, for the tests.
    #[cfg(test)]
    pub(super) fn unpadded(b: &Aabb) -> Node {
        let mut node = Node::EMPTY;
        let (lo, hi) = b.corners();
        for axis in 0..3 {
            node.bounds[0][axis][0] = lo[axis] as f32;
            node.bounds[1][axis][0] = hi[axis] as f32;
        }
        node
    }

    /// Slot `k`'s box as stored (padded), or `None` for an unused slot.
    pub(super) fn slot(&self, k: usize) -> Option<Aabb> {
        let corner = |face: usize| {
            let b = &self.bounds[face];
            crate::book::vec3::Vec3::new(b[0][k].into(), b[1][k].into(), b[2][k].into())
        };
        let (min, max) = (corner(0), corner(1));
        (min.x <= max.x).then_some(Aabb { min, max })
    }

    /// Which children's boxes the ray meets within `(t_min, t_max)`, as bits, and where it
    /// enters each (rounded down to `f32`), in `f64`: for any ray on any processor.
    ///
    /// A zero direction component gives ±∞ bounds, or NaN when the origin lies on a face's
    /// plane; a NaN bound is ignored, so that bound then does not cull, which errs on the side
    /// of testing the spheres inside.
    #[inline(always)]
    pub(super) fn enter(&self, ray: &RayInverse, t_min: f64, t_max: f64) -> (u32, [f32; WIDTH]) {
        let mut t0 = [t_min; WIDTH];
        let mut t1 = [t_max; WIDTH];
        for axis in 0..3 {
            let (o, inv) = (ray.origin[axis], ray.inv_direction[axis]);
            // The near face first, by the direction's sign, picked by index, not by a branch.
            let negative = ray.negative[axis];
            let lo = &self.bounds[usize::from(negative)][axis];
            let hi = &self.bounds[usize::from(!negative)][axis];
            for k in 0..WIDTH {
                let near = (f64::from(lo[k]) - o) * inv;
                let far = (f64::from(hi[k]) - o) * inv;
                // Ordered by the direction's sign, not by min/max, so a NaN bound stays NaN: these
                // comparisons are false for it, so it is dropped.
                t0[k] = if near > t0[k] { near } else { t0[k] };
                t1[k] = if far < t1[k] { far } else { t1[k] };
            }
        }
        let hit = (0..WIDTH).fold(0, |m, k| m | u32::from(t0[k] <= t1[k]) << k);
        (hit, t0.map(down))
    }

    /// [`Node::enter`] in `f32`, eight boxes to an instruction, for a ray `Narrow` admits.
    ///
    /// Each face's t is one fused multiply-add, face·(1/d) − origin·(1/d). Every 1/d of such a
    /// ray is finite, so no t is NaN (an unused slot's faces give ±∞, which the ray never meets).
    /// Not a `#[target_feature]` function, so that it can be inlined into the walks, which are.
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    pub(super) fn enter_narrow(&self, ray: &Narrow, t_max: f32) -> (u32, [f32; WIDTH]) {
        use std::arch::x86_64::{
            _CMP_LE_OQ, _mm256_cmp_ps, _mm256_fmsub_ps, _mm256_load_ps, _mm256_max_ps,
            _mm256_min_ps, _mm256_movemask_ps, _mm256_set1_ps, _mm256_storeu_ps,
        };
        let mut t0 = [0.0; WIDTH];
        // SAFETY: a `Narrow` exists only where the processor has AVX2 and FMA; each load is of
        // one row of a node's bounds, eight floats 32-byte aligned (the node is `repr(C)`,
        // aligned to 32, its bounds first, each row 32 bytes), and the store is of eight lanes
        // into eight floats.
        #[allow(unsafe_code)]
        let hit = unsafe {
            let mut near_max = _mm256_set1_ps(ray.t_min);
            let mut far_min = _mm256_set1_ps(t_max);
            for axis in 0..3 {
                let n = ray.near[axis];
                let lo = _mm256_load_ps(self.bounds[n][axis].as_ptr());
                let hi = _mm256_load_ps(self.bounds[1 - n][axis].as_ptr());
                let inv = _mm256_set1_ps(ray.inv_direction[axis]);
                let oi = _mm256_set1_ps(ray.scaled_origin[axis]);
                near_max = _mm256_max_ps(_mm256_fmsub_ps(lo, inv, oi), near_max);
                far_min = _mm256_min_ps(_mm256_fmsub_ps(hi, inv, oi), far_min);
            }
            _mm256_storeu_ps(t0.as_mut_ptr(), near_max);
            _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LE_OQ>(near_max, far_min))
        };
        (hit.cast_unsigned(), t0)
    }
}

impl Node {
    /// [`Node::enter_narrow`] in WebAssembly's 128-bit vectors, four boxes to an instruction,
    /// twice. It has no fused multiply-add, so each face's t is face·(1/d), rounded, minus
    /// origin·(1/d), rounded again: one rounding more than the AVX2 test's, u |x| in position,
    /// so about u (4R + 3|x|) in all, which each face's pad still exceeds eight times.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(always)]
    pub(super) fn enter_narrow(&self, ray: &Narrow, t_max: f32) -> (u32, [f32; WIDTH]) {
        use core::arch::wasm32::{
            f32x4, f32x4_le, f32x4_mul, f32x4_pmax, f32x4_pmin, f32x4_splat, f32x4_sub,
            i32x4_bitmask, v128, v128_store,
        };
        let row =
            |r: &[f32; WIDTH], h: usize| f32x4(r[4 * h], r[4 * h + 1], r[4 * h + 2], r[4 * h + 3]);
        let mut t0 = [0.0f32; WIDTH];
        let mut hit = 0u32;
        for half in 0..2 {
            let mut near_max: v128 = f32x4_splat(ray.t_min);
            let mut far_min: v128 = f32x4_splat(t_max);
            for axis in 0..3 {
                let n = ray.near[axis];
                let lo = row(&self.bounds[n][axis], half);
                let hi = row(&self.bounds[1 - n][axis], half);
                let inv = f32x4_splat(ray.inv_direction[axis]);
                let oi = f32x4_splat(ray.scaled_origin[axis]);
                // Neither bound is NaN (1/d is finite, unused slots give ±∞): pmax and pmin are
                // then max and min.
                near_max = f32x4_pmax(near_max, f32x4_sub(f32x4_mul(lo, inv), oi));
                far_min = f32x4_pmin(far_min, f32x4_sub(f32x4_mul(hi, inv), oi));
            }
            // SAFETY: a store of four lanes into four floats of `t0`.
            #[allow(unsafe_code)]
            unsafe {
                v128_store(t0[4 * half..].as_mut_ptr().cast::<v128>(), near_max);
            }
            hit |= u32::from(i32x4_bitmask(f32x4_le(near_max, far_min))) << (4 * half);
        }
        (hit, t0)
    }
}

/// A ray set up for the `f32` test: 1/d and origin·(1/d) in `f32`, and t_min rounded down.
///
/// The error of a face's t, in position along the axis, for a face at x and an origin within
/// `REACH` (R): the origin's rounding to `f32` (u R, u = 2⁻²⁴), 1/d's (u (|x| + R)), the product
/// origin·(1/d)'s (u R) and the fused multiply-add's (u (|x| + R)): about u (4R + 2|x|), which
/// each face's pad exceeds eight times or more. With t_min rounded down and the far bound t_max
/// rounded up, the `f32` test meets every box the exact one does.
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
#[derive(Clone, Copy, Debug)]
pub(super) struct Narrow {
    inv_direction: [f32; 3],
    scaled_origin: [f32; 3],
    /// Which face (0 the minimum, 1 the maximum) the ray meets first along each axis.
    near: [usize; 3],
    t_min: f32,
}

#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
impl Narrow {
    /// The ray ready for the `f32` test, or `None` if the processor lacks AVX2 or FMA, the ray
    /// starts beyond `REACH`, or some 1/d overflows `f32` (a direction component 0 or below
    /// about 3·10⁻³⁹). So a `Narrow` exists only where [`Node::enter_narrow`] may run.
    #[inline(always)]
    pub(super) fn new(ray: &Ray, t_min: f64) -> Option<Narrow> {
        let (o, d) = (ray.origin.to_array(), ray.direction.to_array());
        let inv = d.map(|d| 1.0 / d);
        // A zero direction component (1/d = ∞) is left to the f64 test too: rare, and simpler.
        let within = (0..3).all(|a| o[a].abs() <= REACH && inv[a].abs() <= f64::from(f32::MAX));
        if !within || !available() {
            return None;
        }
        let inv = inv.map(|i| i as f32);
        Some(Narrow {
            inv_direction: inv,
            scaled_origin: std::array::from_fn(|a| o[a] as f32 * inv[a]),
            near: inv.map(|i| usize::from(i < 0.0)),
            t_min: down(t_min),
        })
    }
}

/// In WebAssembly built with `simd128`, every engine that loads the module runs it.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn available() -> bool {
    true
}

/// Whether this processor has AVX2 and FMA (detected once, then a cached flag).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn available() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::book::random::{pixel_rng, random_unit_vector, uniform};
    use crate::book::vec3::Vec3;

    /// Whether the exact (`f64`) slab test lets `ray` into `b` within (t_min, ∞).
    fn meets_exactly(b: &Aabb, ray: &Ray, t_min: f64) -> bool {
        let inv = RayInverse::new(ray);
        let (mut t0, mut t1) = (t_min, f64::INFINITY);
        let (lo, hi) = b.corners();
        for a in 0..3 {
            let (n, f) = (
                (lo[a] - inv.origin[a]) * inv.inv_direction[a],
                (hi[a] - inv.origin[a]) * inv.inv_direction[a],
            );
            let (n, f) = if inv.negative[a] { (f, n) } else { (n, f) };
            t0 = t0.max(n);
            t1 = t1.min(f);
        }
        t0 <= t1
    }

    /// Whether `node`'s slot 0 lets `ray` in by the `f32` test.
    fn meets_narrow(node: &Node, ray: &Ray, t_min: f64) -> bool {
        let narrow = Narrow::new(ray, t_min).expect("a ray the f32 test takes");
        node.enter_narrow(&narrow, f32::INFINITY).0 & 1 != 0
    }

    #[test]
    fn the_f32_test_keeps_every_box_the_exact_one_meets_only_with_its_pads() {
        // Rays aimed at a point on an edge of a small box, from up to REACH away: such a ray
        // only touches the box, and rounded to the nearest f32 half the faces move inwards.
        let probe = Ray::new(Vec3::ZERO, Vec3::ONE);
        if Narrow::new(&probe, 0.0).is_none() {
            // No f32 test on this processor: the tree's tests cover the f64 one.
            return;
        }
        let mut rng = pixel_rng(61, 0);
        let (mut met, mut lost_unpadded) = (0, 0);
        for n in 0..100_000 {
            let c =
                2.0 * REACH * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng))
                    - Vec3::splat(REACH);
            let c = c * 10f64.powf(-3.0 * uniform(&mut rng));
            let h = 10f64.powf(-3.0 + 3.0 * uniform(&mut rng));
            let b = Aabb {
                min: c - Vec3::splat(h),
                max: c + Vec3::splat(h),
            };
            // A point on an edge: two coordinates pinned to faces, the third between them.
            let mut p = (b.min
                + 2.0 * h * Vec3::new(uniform(&mut rng), uniform(&mut rng), uniform(&mut rng)))
            .to_array();
            for axis in [n % 3, (n + 1) % 3] {
                p[axis] = if uniform(&mut rng) < 0.5 {
                    b.min.to_array()[axis]
                } else {
                    b.max.to_array()[axis]
                };
            }
            let target = Vec3::from(p);
            let from = target + REACH * uniform(&mut rng) * random_unit_vector(&mut rng);
            let from = from.to_array().map(|x| x.clamp(-REACH, REACH));
            let origin = Vec3::from(from);
            let ray = Ray::new(
                origin,
                (target - origin) * 10f64.powf(2.0 * uniform(&mut rng) - 1.0),
            );
            if !meets_exactly(&b, &ray, 0.0) {
                continue;
            }
            met += 1;
            let mut padded = Node::EMPTY;
            padded.set(0, Child::NONE, &b);
            assert!(meets_narrow(&padded, &ray, 0.0), "{b:?} {ray:?}");
            // The same box rounded to the nearest f32, unpadded.
            lost_unpadded += usize::from(!meets_narrow(&Node::unpadded(&b), &ray, 0.0));
        }
        assert!(met > 30_000, "{met} rays met their box");
        // 11,431 of 88,289 at this seed.
        assert!(
            lost_unpadded > met / 10,
            "{lost_unpadded} of {met} lost unpadded"
        );
    }
}

/// Where a ray enters a box, by both tests: they agree, at the slabs' edge cases too.
#[cfg(test)]
mod entry {
    use super::*;
    use crate::book::vec3::Vec3;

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
            Some(down(0.001))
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
}
