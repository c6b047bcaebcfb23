//! Equal-solid-angle bins over the sphere of directions about a chosen axis, for χ² tests of
//! direction samplers: cos θ and φ are cut into equal steps, so every cell spans the same solid
//! angle and the expected count of a cell is an exact integral of the density over it.

use common::Vec3;
use std::f64::consts::PI;

/// A right-handed orthonormal frame (u, v) completing the unit vector `n`.
#[must_use]
pub fn frame(n: Vec3) -> (Vec3, Vec3) {
    // Cross with the axis least aligned with n, so the cross product is well conditioned.
    let a = if n.x.abs() > 0.9 {
        Vec3::new(0.0, 1.0, 0.0)
    } else {
        Vec3::new(1.0, 0.0, 0.0)
    };
    let u = a.cross(n).normalize();
    (u, n.cross(u))
}

/// Counts of directions in `n_mu` × `n_phi` cells of (cos θ, φ) about `axis`.
#[derive(Clone, Debug)]
pub struct SphereBins {
    /// Cells of cos θ over [−1, 1]; odd, so the horizon cos θ = 0 is inside a cell, not an edge.
    pub n_mu: usize,
    /// Cells of φ over [0, 2π).
    pub n_phi: usize,
    axis: Vec3,
    u: Vec3,
    v: Vec3,
    /// Counts, φ-major within each cos θ row.
    pub counts: Vec<u64>,
    /// How many directions were added.
    pub total: u64,
}

impl SphereBins {
    /// Empty bins about the unit `axis`.
    #[must_use]
    pub fn new(axis: Vec3, n_mu: usize, n_phi: usize) -> SphereBins {
        assert!(
            n_mu % 2 == 1,
            "an odd number of cos θ cells keeps the horizon off an edge"
        );
        let (u, v) = frame(axis);
        SphereBins {
            n_mu,
            n_phi,
            axis,
            u,
            v,
            counts: vec![0; n_mu * n_phi],
            total: 0,
        }
    }

    /// The cell of direction `d` (any length but zero).
    #[must_use]
    pub fn cell(&self, d: Vec3) -> usize {
        let d = d.normalize();
        let mu = d.dot(self.axis).clamp(-1.0, 1.0);
        let phi = d.dot(self.v).atan2(d.dot(self.u)) + PI;
        let i = (((mu + 1.0) / 2.0 * self.n_mu as f64) as usize).min(self.n_mu - 1);
        let j = ((phi / (2.0 * PI) * self.n_phi as f64) as usize).min(self.n_phi - 1);
        i * self.n_phi + j
    }

    /// Counts one direction.
    pub fn add(&mut self, d: Vec3) {
        let c = self.cell(d);
        self.counts[c] += 1;
        self.total += 1;
    }

    /// The probability of each cell for a density symmetric about the axis, given the
    /// probability `mass(μ0, μ1)` of the band μ0 ≤ cos θ < μ1.
    #[must_use]
    pub fn probabilities(&self, mass: impl Fn(f64, f64) -> f64) -> Vec<f64> {
        let mut p = Vec::with_capacity(self.counts.len());
        for i in 0..self.n_mu {
            let mu0 = -1.0 + 2.0 * i as f64 / self.n_mu as f64;
            let mu1 = -1.0 + 2.0 * (i + 1) as f64 / self.n_mu as f64;
            let band = mass(mu0, mu1) / self.n_phi as f64;
            p.extend(std::iter::repeat_n(band, self.n_phi));
        }
        p
    }

    /// Expected counts for `mass` (see [`SphereBins::probabilities`]) at this many samples.
    #[must_use]
    pub fn expected(&self, mass: impl Fn(f64, f64) -> f64) -> Vec<f64> {
        let n = self.total as f64;
        self.probabilities(mass)
            .into_iter()
            .map(|p| p * n)
            .collect()
    }
}

/// The band masses of the densities the diffuse samplers are tested against.
pub mod mass {
    /// Uniform on the sphere, 1/(4π).
    #[must_use]
    pub fn uniform(mu0: f64, mu1: f64) -> f64 {
        (mu1 - mu0) / 2.0
    }

    /// Lambert's cos θ/π on the upper hemisphere: the band holds μ1² − μ0².
    #[must_use]
    pub fn cosine(mu0: f64, mu1: f64) -> f64 {
        mu1.max(0.0).powi(2) - mu0.max(0.0).powi(2)
    }

    /// The book's in-ball density (2/π)cos³θ on the upper hemisphere: the band holds μ1⁴ − μ0⁴.
    #[must_use]
    pub fn cos_cubed(mu0: f64, mu1: f64) -> f64 {
        mu1.max(0.0).powi(4) - mu0.max(0.0).powi(4)
    }
}
