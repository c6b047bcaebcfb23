//! Chapter 6, beyond the book: sample points spread more evenly than independent ones (`--sampler`), for
//! the pixel, the lens and the first diffuse bounce: jittered strata, and Owen-scrambled Sobol points. Each pixel
//! scrambles its own, from its own generator, so pixels stay independent of each other.

use crate::book::random::splitmix64;
use crate::book::vec3::Vec3;
use std::f64::consts::{FRAC_PI_4, TAU};

/// A nested scramble of the 32 bits of `x`: each bit flipped or not by a hash of `seed` and of
/// the bits above it only, so points that share their leading bits (one cell of a grid of
/// 2^k) still share them after, and a (0, m, 2)-net stays a net. This is the hash form of Owen's
/// scramble that Burley (2020, "Practical Hash-based Owen Scrambling") gives, after Laine and
/// Karras: on the bits reversed, adding the seed and each `x ^= x · even` carry only upwards.
#[must_use]
pub fn owen_scramble(x: u32, seed: u32) -> u32 {
    let mut v = x.reverse_bits();
    v = v.wrapping_add(seed);
    v ^= v.wrapping_mul(0x6c50_b47c);
    v ^= v.wrapping_mul(0xb82f_1e52);
    v ^= v.wrapping_mul(0xc7af_e638);
    v ^= v.wrapping_mul(0x8d22_f6e6);
    v.reverse_bits()
}

/// The first two coordinates of point `i` of the Sobol sequence, as 32-bit fractions: the
/// van der Corput radical inverse, and Sobol's second dimension, whose direction numbers each
/// add the one before shifted by a bit. Together the first 2^m points form a (0, m, 2)-net:
/// every cell of every 2^a × 2^b grid with a + b = m holds exactly one.
#[must_use]
pub fn sobol_2d(i: u32) -> (u32, u32) {
    let (mut y, mut v, mut bits) = (0u32, 1u32 << 31, i);
    while bits != 0 {
        // Without a branch: a pixel's indices come shuffled, so one would be mispredicted often.
        y ^= v & (bits & 1).wrapping_neg();
        v ^= v >> 1;
        bits >>= 1;
    }
    (i.reverse_bits(), y)
}

/// A keyed shuffle of `0..n` for any `n`: a mix of the smallest power of two not below `n`,
/// walked again past `n` until it lands inside. (Owen's scramble of the index would keep a
/// stratum's row with its row: a pixel's rows of strata would pair with the lens's rows one to
/// one, and the picture would lean.)
#[derive(Clone, Copy, Debug)]
pub struct Shuffle {
    /// Each round's addend (low half) and multiplier (high half).
    keys: [u64; 4],
}

impl Shuffle {
    /// The shuffle keyed by `seed`: its rounds' keys are independent bits of a hash of it, so
    /// that even the first addend alone sends any index anywhere with equal chance.
    #[must_use]
    pub fn new(seed: u32) -> Shuffle {
        Shuffle {
            keys: [0u64, 1, 2, 3].map(|round| splitmix64(u64::from(seed) ^ (round << 32))),
        }
    }

    /// Where `i` of `0..n` goes: a permutation of `0..n`.
    #[must_use]
    pub fn apply(&self, i: u32, n: u32) -> u32 {
        debug_assert!(i < n);
        let bits = n.next_power_of_two().trailing_zeros();
        let mask = (1u64 << bits) - 1;
        // Each step is a bijection of 0..2^bits: adding, multiplying by an odd number, and
        // xoring in the high half shifted down.
        let mix = |mut x: u64| {
            for key in self.keys {
                x = x.wrapping_add(key) & mask;
                x = x.wrapping_mul((key >> 32) | 1) & mask;
                x ^= x >> (bits / 2 + 1);
            }
            x
        };
        let mut j = mix(u64::from(i));
        while j >= u64::from(n) {
            j = mix(j);
        }
        j as u32
    }
}

/// A 32-bit fraction as a number in [0, 1).
#[must_use]
pub fn fraction(x: u32) -> f64 {
    f64::from(x) / 4_294_967_296.0
}

/// The point of the unit disk (z = 0) that Shirley and Chiu's concentric map gives (u, v) in
/// [0, 1)²: equal areas to equal areas, and a square's strata to the disk's without the
/// rejection that would scatter them.
#[must_use]
pub fn concentric_disk(u: f64, v: f64) -> Vec3 {
    let (a, b) = (2.0 * u - 1.0, 2.0 * v - 1.0);
    if a == 0.0 && b == 0.0 {
        return Vec3::ZERO;
    }
    let (r, phi) = if a.abs() > b.abs() {
        (a, FRAC_PI_4 * (b / a))
    } else {
        (b, 2.0 * FRAC_PI_4 - FRAC_PI_4 * (a / b))
    };
    Vec3::new(r * phi.cos(), r * phi.sin(), 0.0)
}

/// The point of the unit sphere that (u, v) in [0, 1)² gives: z = 1 − 2u, φ = 2πv. By
/// Archimedes' hat-box theorem equal areas go to equal areas, so uniform (u, v) give uniform
/// directions and spread ones spread directions.
#[must_use]
pub fn sphere_point(u: f64, v: f64) -> Vec3 {
    let z = 1.0 - 2.0 * u;
    let ring = (1.0 - z * z).max(0.0).sqrt();
    let (sin, cos) = (TAU * v).sin_cos();
    Vec3::new(ring * cos, ring * sin, z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sphere_map_keeps_areas_so_a_grid_fills_octants_and_caps_evenly() {
        let n = 64;
        let mut octants = [0u32; 8];
        // The cap above z = ½ is a quarter of the sphere; a map taking z = cos πu, even about
        // the equator as it is, would put a third of the points there.
        let mut cap = 0;
        for i in 0..n {
            for j in 0..n {
                let c = |k: u32| (f64::from(k) + 0.5) / f64::from(n);
                let p = sphere_point(c(i), c(j));
                assert!((p.length() - 1.0).abs() < 1e-12, "{p:?} is off the sphere");
                let bit = |x: f64, b: usize| usize::from(x > 0.0) << b;
                octants[bit(p.x, 0) | bit(p.y, 1) | bit(p.z, 2)] += 1;
                cap += u32::from(p.z > 0.5);
            }
        }
        assert_eq!(octants, [n * n / 8; 8]);
        assert_eq!(cap, n * n / 4);
    }

    #[test]
    fn the_first_2_to_the_m_sobol_points_are_a_net_and_stay_one_scrambled() {
        for seed in [None, Some((0x1234_5678, 0x9abc_def0)), Some((7, 11))] {
            let m = 6u32;
            let points: Vec<(u32, u32)> = (0..1u32 << m)
                .map(|i| {
                    let (x, y) = sobol_2d(i);
                    seed.map_or((x, y), |(sx, sy)| {
                        (owen_scramble(x, sx), owen_scramble(y, sy))
                    })
                })
                .collect();
            for a in 0..=m {
                let b = m - a;
                let mut seen = vec![false; 1 << m];
                // The leading k bits of a fraction: its cell among 2^k.
                let top = |x: u32, k: u32| x.checked_shr(32 - k).unwrap_or(0) as usize;
                for &(x, y) in &points {
                    let cell = (top(x, a) << b) | top(y, b);
                    assert!(!seen[cell], "{seed:?}: two points in a 2^{a} x 2^{b} cell");
                    seen[cell] = true;
                }
            }
        }
    }

    #[test]
    fn a_shuffle_is_a_permutation() {
        for n in [1, 2, 3, 10, 16, 17, 100] {
            for seed in [0, 1, 0xdead_beef] {
                let mut seen = vec![false; n as usize];
                let shuffle = Shuffle::new(seed);
                for i in 0..n {
                    let j = shuffle.apply(i, n);
                    assert!(j < n && !seen[j as usize], "n {n} seed {seed}");
                    seen[j as usize] = true;
                }
            }
        }
    }

    #[test]
    fn the_concentric_map_keeps_to_the_disk_and_its_area() {
        // A fine grid of the square lands inside the disk, a quarter of it in each quadrant and
        // an equal share in each of four rings of equal area.
        let n = 200;
        let mut rings = [0u32; 4];
        for i in 0..n {
            for j in 0..n {
                let p = concentric_disk(
                    (f64::from(i) + 0.5) / f64::from(n),
                    (f64::from(j) + 0.5) / f64::from(n),
                );
                let r2 = p.length_squared();
                assert!(r2 < 1.0 && p.z == 0.0);
                rings[((r2 * 4.0) as usize).min(3)] += 1;
            }
        }
        for r in rings {
            assert!(
                (f64::from(r) / f64::from(n * n) - 0.25).abs() < 0.01,
                "{rings:?}"
            );
        }
    }
}
