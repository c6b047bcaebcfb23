//! The editions (beyond the 2016 book): the C library's `rand()`, from which v3's and v4's
//! programs draw every number through `rand() / (RAND_MAX + 1.0)`, never seeded. The 2016 program
//! drew from `drand48` instead (`book::drand48`).
//!
//! Which `rand()` depends on the C library, so the same program makes other pictures on other
//! systems: built on Linux, glibc's additive feedback generator; the pictures the editions
//! publish were made with Microsoft's, a 32-bit linear congruential generator
//! (`docs/editions/SUMMARY.md`). Both are kept only to reproduce those layouts and pictures:
//! sampling uses `book::random`.

/// glibc's `rand()` as an unseeded program finds it (seed 1): `random()` with its default
/// state of 31 words, rᵢ = rᵢ₋₃₁ + rᵢ₋₃ (mod 2³²), each value rᵢ ≫ 1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GlibcRand {
    /// The last 31 words of the sequence, a ring.
    state: [u32; 31],
    /// Where the next word is written: it replaces rᵢ₋₃₁ there; rᵢ₋₃ is three slots back.
    front: usize,
}

impl GlibcRand {
    /// The largest value `next` returns (glibc's `RAND_MAX`).
    pub const MAX: u32 = 0x7FFF_FFFF;

    /// The generator of a program that never calls `srand`.
    #[must_use]
    pub fn new() -> GlibcRand {
        GlibcRand::seeded(1)
    }

    /// The generator after `srand(seed)`, for a seed below 2³¹ (`srand(0)` is `srand(1)`, as in
    /// glibc).
    #[must_use]
    pub fn seeded(seed: u32) -> GlibcRand {
        const MODULUS: i64 = 0x7FFF_FFFF;
        let mut state = [0u32; 31];
        let mut word = i64::from(seed.max(1));
        state[0] = word as u32;
        // The first words from the minimal standard generator, 16807·r mod (2³¹ − 1).
        for slot in &mut state[1..] {
            word = 16807 * word % MODULUS;
            *slot = word as u32;
        }
        // glibc's words r₃₁, r₃₂, r₃₃ are copies of r₀, r₁, r₂, so the first new word is
        // r₃₄ = r₃ + r₃₁, written over r₃.
        let mut rand = GlibcRand { state, front: 3 };
        // glibc's seeding throws the first 310 values away.
        for _ in 0..310 {
            rand.step();
        }
        rand
    }

    /// rᵢ = rᵢ₋₃₁ + rᵢ₋₃, in place of rᵢ₋₃₁.
    fn step(&mut self) -> u32 {
        let back = (self.front + 28) % 31;
        let word = self.state[self.front].wrapping_add(self.state[back]);
        self.state[self.front] = word;
        self.front = (self.front + 1) % 31;
        word
    }

    /// The next `rand()`, in 0 ..= [`GlibcRand::MAX`].
    pub fn next_u32(&mut self) -> u32 {
        self.step() >> 1
    }

    /// The editions' `random_double()`: `rand() / (RAND_MAX + 1.0)`, in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        f64::from(self.next_u32()) / (f64::from(Self::MAX) + 1.0)
    }
}

impl Default for GlibcRand {
    fn default() -> Self {
        GlibcRand::new()
    }
}

/// Microsoft's C library `rand()`, unseeded (seed 1): s ← 214013·s + 2531011 (mod 2³²), each
/// value bits 16 to 30 of s.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MsvcRand {
    state: u32,
}

impl MsvcRand {
    /// The largest value `next` returns (its `RAND_MAX`).
    pub const MAX: u32 = 0x7FFF;

    /// The generator of a program that never calls `srand`.
    #[must_use]
    pub const fn new() -> MsvcRand {
        MsvcRand { state: 1 }
    }

    /// The next `rand()`, in 0 ..= [`MsvcRand::MAX`].
    pub fn next_u32(&mut self) -> u32 {
        self.state = self.state.wrapping_mul(214_013).wrapping_add(2_531_011);
        (self.state >> 16) & Self::MAX
    }

    /// The editions' `random_double()`: `rand() / (RAND_MAX + 1.0)`, in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        f64::from(self.next_u32()) / (f64::from(Self::MAX) + 1.0)
    }
}

impl Default for MsvcRand {
    fn default() -> Self {
        MsvcRand::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glibc_reseeded_starts_over_and_zero_is_one() {
        let mut a = GlibcRand::new();
        let first: Vec<u32> = (0..5).map(|_| a.next_u32()).collect();
        assert_eq!(GlibcRand::seeded(0), GlibcRand::new());
        let mut b = GlibcRand::seeded(1);
        assert_eq!((0..5).map(|_| b.next_u32()).collect::<Vec<_>>(), first);
        // Another seed, another stream.
        let mut c = GlibcRand::seeded(2);
        assert_ne!((0..5).map(|_| c.next_u32()).collect::<Vec<_>>(), first);
    }

    #[test]
    fn the_doubles_stay_below_one() {
        let mut g = GlibcRand::new();
        let mut m = MsvcRand::new();
        for _ in 0..100_000 {
            let (x, y) = (g.next_f64(), m.next_f64());
            assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y));
        }
        // The largest value maps just below one.
        assert!(f64::from(GlibcRand::MAX) / (f64::from(GlibcRand::MAX) + 1.0) < 1.0);
    }
}
