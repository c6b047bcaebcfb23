//! A generator that plays back a script, to force the degenerate cases a sampler must survive.

use rand::TryRng;
use std::convert::Infallible;

/// Yields the 64-bit words whose `common::book::random::uniform` values are the scripted numbers, in
/// order; panics when the script runs out (a test that draws more than it scripted is wrong).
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

    /// How many values were drawn.
    #[must_use]
    pub fn drawn(&self) -> usize {
        self.next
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
