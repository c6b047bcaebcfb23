//! Chapter 12 (beyond the book): the subtrees a walk has put off, nearest on top, in a fixed
//! array that needs no capacity check: the build bounds the tree's depth, and so the stack.
//!
//! A walk at a node of depth d holds at most `WIDTH - 1` deferred siblings from each of the d
//! nodes above it: whatever was pushed later has been popped before the walk came back up. The
//! node itself then pushes at most `WIDTH`. An inner node is at most `MAX_DEPTH - 1` deep (the
//! build makes a leaf at `MAX_DEPTH`, and widening only merges levels), so the stack never
//! holds more than [`MOST`]. With a growable `Vec`, which checked its capacity at every push,
//! the cover rendered 1–2 % slower.

use super::node::WIDTH;
use super::{Child, MAX_DEPTH};

/// The most subtrees a walk can have put off at once.
const MOST: usize = (WIDTH - 1) * (MAX_DEPTH - 1) + WIDTH;
/// The array's length: the bound rounded up to a power of two, so that an index masked to it
/// is in bounds by construction and the compiler checks nothing at run time.
const SLOTS: usize = MOST.next_power_of_two();

/// A walk's deferred subtrees, each with where the ray enters it (rounded down).
pub(super) struct Deferred {
    len: usize,
    items: [(f32, Child); SLOTS],
}

impl Deferred {
    /// An empty stack.
    pub(super) const fn new() -> Deferred {
        Deferred {
            len: 0,
            items: [(0.0, Child::NONE); SLOTS],
        }
    }

    /// Empties it, for the next walk.
    #[inline(always)]
    pub(super) fn clear(&mut self) {
        self.len = 0;
    }

    /// How many are deferred.
    #[inline(always)]
    pub(super) fn len(&self) -> usize {
        self.len
    }

    /// Defers `item`, on top.
    #[inline(always)]
    pub(super) fn push(&mut self, item: (f32, Child)) {
        debug_assert!(
            self.len < MOST,
            "more deferred than the tree's depth allows"
        );
        self.items[self.len % SLOTS] = item;
        self.len += 1;
    }

    /// The one on top, taken off.
    #[inline(always)]
    pub(super) fn pop(&mut self) -> Option<(f32, Child)> {
        self.len = self.len.checked_sub(1)?;
        Some(self.items[self.len % SLOTS])
    }

    /// Where the ray enters the subtree at `at` (from the bottom).
    #[inline(always)]
    pub(super) fn entry(&self, at: usize) -> f32 {
        self.items[at % SLOTS].0
    }

    /// Exchanges the subtrees at `a` and `b`.
    #[inline(always)]
    pub(super) fn swap(&mut self, a: usize, b: usize) {
        self.items.swap(a % SLOTS, b % SLOTS);
    }
}
