//! Double-double arithmetic (about 32 significant digits) from error-free transformations, as
//! the higher-precision reference for the ray–sphere precision tests.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// An unevaluated sum hi + lo with |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dd {
    /// The leading part.
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
}

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd {
        hi: s,
        lo: (a - (s - bb)) + (b - bb),
    }
}

fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

impl Dd {
    /// An f64, exactly.
    #[must_use]
    pub const fn from(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The nearest f64.
    #[must_use]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// The square root, by one Newton step from the f64 root.
    #[must_use]
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::from(0.0);
        }
        let x = self.hi.sqrt();
        let xx = Dd::from(x) * Dd::from(x);
        let correction = (self - xx).to_f64() / (2.0 * x);
        quick_two_sum(x, correction)
    }

    /// The sign as −1, 0 or 1.
    #[must_use]
    pub fn signum(self) -> f64 {
        if self.hi == 0.0 {
            0.0
        } else {
            self.hi.signum()
        }
    }
}

impl Add for Dd {
    type Output = Dd;
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.hi, o.hi);
        let t = two_sum(self.lo, o.lo);
        let s = quick_two_sum(s.hi, s.lo + t.hi);
        quick_two_sum(s.hi, s.lo + t.lo)
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, o: Dd) -> Dd {
        self + (-o)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, o: Dd) -> Dd {
        let p = self.hi * o.hi;
        // The fused multiply-add recovers the rounding error of the product exactly.
        let e = self.hi.mul_add(o.hi, -p);
        quick_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi))
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self - o * Dd::from(q1);
        let q2 = r.hi / o.hi;
        let r = r - o * Dd::from(q2);
        let q3 = r.hi / o.hi;
        let q = quick_two_sum(q1, q2);
        q + Dd::from(q3)
    }
}

/// The near root of |o + t·d − c|² = r² in double-double from exact f64 inputs, or None if the
/// line misses; computed in the stable form, so the reference is as good as its precision.
#[must_use]
pub fn near_root(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64) -> Option<f64> {
    let f: Vec<Dd> = (0..3).map(|i| Dd::from(o[i]) - Dd::from(c[i])).collect();
    let dot = |u: &[Dd], v: &[Dd]| (0..3).fold(Dd::from(0.0), |s, i| s + u[i] * v[i]);
    let dd: Vec<Dd> = d.iter().map(|&x| Dd::from(x)).collect();
    let a = dot(&dd, &dd);
    let half_b = dot(&f, &dd);
    let cc = dot(&f, &f) - Dd::from(r) * Dd::from(r);
    let disc = half_b * half_b - a * cc;
    if disc.hi < 0.0 {
        return None;
    }
    let q = -(half_b + Dd::from(half_b.signum()) * disc.sqrt());
    let (t0, t1) = (cc / q, q / a);
    let (lo, hi) = if t0.to_f64() <= t1.to_f64() {
        (t0, t1)
    } else {
        (t1, t0)
    };
    Some(if lo.hi > 0.0 { lo } else { hi }.to_f64())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holds_what_f64_loses() {
        // (1 + 2⁻⁶⁰)² − 1 = 2⁻⁵⁹ + 2⁻¹²⁰: gone in f64, kept here.
        let x = Dd::from(1.0) + Dd::from(2f64.powi(-60));
        let y = x * x - Dd::from(1.0);
        assert_eq!(y.hi, 2f64.powi(-59));
        let two = Dd::from(2.0).sqrt();
        let err = two * two - Dd::from(2.0);
        assert!(err.to_f64().abs() < 1e-30);
        let third = Dd::from(1.0) / Dd::from(3.0);
        assert!((third * Dd::from(3.0) - Dd::from(1.0)).to_f64().abs() < 1e-31);
    }
}
