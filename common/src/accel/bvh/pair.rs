//! Beyond the book: two rays' nearest hits found by walking the tree for both in turn.
//!
//! One walk is a chain: a node's boxes are tested before the next node is known. Stepping two
//! walks in turn lets the processor work on one ray's node while the other's waits
//! (`accel::pairs` pairs a row's pixels this way: the cover renders 1.07–1.08 times as fast).

use super::deferred::Deferred;
#[cfg(any(
    target_arch = "x86_64",
    all(target_arch = "wasm32", target_feature = "simd128")
))]
use super::node::Narrow;
use super::walk::{DEFERRED, Slabs, Walk};
use super::{Bvh, Found};
use crate::accel::aabb::RayInverse;
use crate::book::ray::Ray;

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
            #[cfg(any(
                target_arch = "x86_64",
                all(target_arch = "wasm32", target_feature = "simd128")
            ))]
            if let [Some(na), Some(nb)] = rays.map(|r| Narrow::new(r, t_min)) {
                let mut a = Walk::new(self.root, rays[0], na, t_min, f64::INFINITY, sa);
                let mut b = Walk::new(self.root, rays[1], nb, t_min, f64::INFINITY, sb);
                self.pair_narrow(&mut a, &mut b);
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

    /// [`Bvh::pair`] in `f32`, compiled as [`Bvh::walk_narrow`] is.
    #[cfg(any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    ))]
    #[inline(always)]
    fn pair_narrow<'w>(&'w self, a: &mut Walk<'w, '_, M, Narrow>, b: &mut Walk<'w, '_, M, Narrow>) {
        // SAFETY: a `Narrow` exists only where the processor has AVX2 and FMA.
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        unsafe {
            self.pair_avx2(a, b);
        }
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        self.pair_simd128(a, b);
    }

    /// [`Bvh::pair`] compiled for AVX2 and FMA. Not inlined: inlined into the row's loop, the
    /// walks measured 1–2 % slower.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[inline(never)]
    fn pair_avx2<'w>(&'w self, a: &mut Walk<'w, '_, M, Narrow>, b: &mut Walk<'w, '_, M, Narrow>) {
        self.pair(a, b);
    }

    /// [`Bvh::pair`] in WebAssembly built with `simd128`, not inlined as on x86-64.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline(never)]
    fn pair_simd128<'w>(
        &'w self,
        a: &mut Walk<'w, '_, M, Narrow>,
        b: &mut Walk<'w, '_, M, Narrow>,
    ) {
        self.pair(a, b);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::random_spheres;
    use super::*;
    use crate::book::hittable::{HitRecord, Hittable};
    use crate::book::random::{pixel_rng, random_unit_vector, uniform};
    use crate::book::vec3::Vec3;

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
}
