//! Chapter 7: shadow acne, and how a bounced ray is kept from hitting the surface it leaves.

// ANCHOR: t_min
/// The nearest hit must be farther than this: a bounced ray starts on the surface, and without
/// the margin rounding lets it hit that same surface again at t ≈ 0, darkening it in speckles
/// (shadow acne).
pub const T_MIN: f64 = 0.001;
// ANCHOR_END: t_min

/// How a scattered ray is kept from hitting the surface it leaves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AcneGuard {
    /// The book's: ignore hits nearer than this `t` (fails when the scene is much smaller or
    /// larger than the book's, and with t = 0 shows the acne itself).
    TMin(f64),
    /// Beyond the book: re-project the hit onto the surface and start the next ray beyond the
    /// point's rounding bound along the normal, on the side it leaves to, with t_min = 0: holds
    /// at any scale (see [`Bounded`](crate::book::hittable::Bounded)).
    Offset,
}

impl AcneGuard {
    /// The book's guard: [`T_MIN`].
    pub const BOOK: AcneGuard = AcneGuard::TMin(T_MIN);
}
