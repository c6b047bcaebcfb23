//! Chapter 12: glibc's `drand48`, the generator the book's program lays out its cover with.
//!
//! It is kept only to reproduce that one layout sphere for sphere: a 48-bit linear congruential
//! generator is far too weak for sampling, which uses `random::PixelRng`.

/// The book program's generator: x ← (0x5DEECE66D·x + 0xB) mod 2⁴⁸, each value x / 2⁴⁸.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Drand48 {
    state: u64,
}

impl Drand48 {
    const MULTIPLIER: u64 = 0x5_DEEC_E66D;
    const INCREMENT: u64 = 0xB;
    const MASK: u64 = (1 << 48) - 1;

    /// The generator as an unseeded program finds it: state 0.
    #[must_use]
    pub const fn new() -> Drand48 {
        Drand48 { state: 0 }
    }

    /// The generator at a given 48-bit state (higher bits are dropped).
    #[must_use]
    pub const fn from_state(state: u64) -> Drand48 {
        Drand48 {
            state: state & Self::MASK,
        }
    }

    /// The next value in [0, 1), as `drand48()` returns it.
    pub fn next_f64(&mut self) -> f64 {
        self.state = Self::MULTIPLIER
            .wrapping_mul(self.state)
            .wrapping_add(Self::INCREMENT)
            & Self::MASK;
        // Exact: 48 bits fit an f64 mantissa, and the division is by a power of two.
        self.state as f64 / (1u64 << 48) as f64
    }
}

impl Default for Drand48 {
    fn default() -> Self {
        Drand48::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_values_of_an_unseeded_program() {
        let mut d = Drand48::new();
        // The first state is 0xB: the value is 11 / 2⁴⁸.
        assert_eq!(d.next_f64(), 11.0 / 281_474_976_710_656.0);
        assert_eq!(d.next_f64(), 0.000_985_394_674_650_308_4);
    }

    #[test]
    fn the_state_wraps_at_48_bits() {
        let mut d = Drand48::from_state((1 << 48) - 1);
        let x = d.next_f64();
        assert!((0.0..1.0).contains(&x));
        assert_eq!(Drand48::from_state(1 << 48), Drand48::new());
    }
}
