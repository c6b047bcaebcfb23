//! Beyond the book: the renders a check draws, kept for the rest of the process. They are
//! seeded, so a later check of a picture of the same size (the live book's page, the tests)
//! takes the very render it would draw again.

use crate::chapters::{Moments, Variant};
use crate::scene::Scene;
use common::book::sampling::Sampling;
use common::plumbing::render::RenderSettings;
use std::collections::{HashMap, VecDeque};
use std::sync::{Arc, Mutex, PoisonError};

/// At most this many pixels of renders are kept (about 150 MB), the oldest let go first: one
/// check at the book's 400x225 draws about twenty renders, which it holds anyway.
pub const PIXELS: usize = 1_000_000;

/// Everything a render is drawn from.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
struct Key {
    scene: Scene,
    variant: Variant,
    size: (u32, u32),
    sampling: Sampling,
    seed: u64,
    /// The learner's count and the file's maxval its levels are measured for, if they are.
    grouped: Option<(u32, u32)>,
}

/// The kept renders, and their keys oldest first.
#[derive(Default)]
struct Kept {
    renders: HashMap<Key, Arc<Moments>>,
    order: VecDeque<Key>,
    pixels: usize,
}

/// The render of `scene` drawn with `variant` and `settings` (its levels measured for a
/// learner's count and a file's maxval if `grouped`): the kept one, or `draw()`'s, then kept.
/// `draw` must render exactly that; the lock is not held while it runs.
pub fn render(
    scene: Scene,
    variant: Variant,
    settings: &RenderSettings,
    grouped: Option<(u32, u32)>,
    draw: impl FnOnce() -> Moments,
) -> Arc<Moments> {
    static KEPT: Mutex<Option<Kept>> = Mutex::new(None);
    let key = Key {
        scene,
        variant,
        size: (settings.width, settings.height),
        sampling: settings.sampling,
        seed: settings.seed,
        grouped,
    };
    let lock = || KEPT.lock().unwrap_or_else(PoisonError::into_inner);
    if let Some(m) = lock().get_or_insert_with(Kept::default).renders.get(&key) {
        return Arc::clone(m);
    }
    let m = Arc::new(draw());
    let mut guard = lock();
    let kept = guard.get_or_insert_with(Kept::default);
    if kept.renders.insert(key, Arc::clone(&m)).is_none() {
        kept.order.push_back(key);
        kept.pixels += m.mean.len();
    }
    while kept.pixels > PIXELS
        && let Some(old) = kept.order.pop_front()
    {
        if let Some(r) = kept.renders.remove(&old) {
            kept.pixels -= r.mean.len();
        }
    }
    m
}
