//! A generator that plays back a script, to force the degenerate cases a sampler must survive.

use rand::TryRng;
use std::convert::Infallible;

/// Yields the 64-bit words whose `common::book::random::uniform` (or `uniform_pair`) values are
/// the scripted numbers, in order; panics when the script runs out (a test that draws more than
/// it scripted is wrong).
#[derive(Clone, Debug)]
pub struct Scripted {
    words: Vec<u64>,
    next: usize,
}

impl Scripted {
    /// A script of uniforms in [0, 1), each a multiple of 2⁻⁵³ so it is reproduced exactly.
    #[must_use]
    pub fn uniforms(values: &[f64]) -> Scripted {
        let words = values
            .iter()
            .map(|&u| {
                assert!((0.0..1.0).contains(&u), "a uniform is in [0, 1): {u}");
                let k = u * (1u64 << 53) as f64;
                assert_eq!(k.fract(), 0.0, "{u} is not a multiple of 2⁻⁵³");
                (k as u64) << 11
            })
            .collect();
        Scripted { words, next: 0 }
    }

    /// A script of draws, each one uniform or a pair, reproduced exactly.
    #[must_use]
    pub fn draws(draws: &[Draw]) -> Scripted {
        let words = draws.iter().map(|d| d.word()).collect();
        Scripted { words, next: 0 }
    }

    /// How many 64-bit words were drawn.
    #[must_use]
    pub fn drawn(&self) -> usize {
        self.next
    }
}

/// One word of a script: a uniform as `common::book::random::uniform` reads it, or two as
/// `uniform_pair` reads them.
#[derive(Clone, Copy, Debug)]
pub enum Draw {
    /// One uniform in [0, 1), a multiple of 2⁻⁵³.
    One(f64),
    /// Two uniforms in [0, 1), each a multiple of 2⁻³².
    Pair(f64, f64),
}

impl Draw {
    fn word(self) -> u64 {
        let bits = |u: f64, n: i32| {
            assert!((0.0..1.0).contains(&u), "a uniform is in [0, 1): {u}");
            let k = u * 2f64.powi(n);
            assert_eq!(k.fract(), 0.0, "{u} is not a multiple of 2^-{n}");
            k as u64
        };
        match self {
            Draw::One(u) => bits(u, 53) << 11,
            Draw::Pair(x, y) => (bits(x, 32) << 32) | bits(y, 32),
        }
    }
}

impl TryRng for Scripted {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        let w = *self.words.get(self.next).expect("the script ran out");
        self.next += 1;
        Ok(w)
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let w = self.try_next_u64()?.to_le_bytes();
            chunk.copy_from_slice(&w[..chunk.len()]);
        }
        Ok(())
    }
}
