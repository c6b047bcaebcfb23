//! Statistics for the accuracy tests: Pearson's χ² goodness of fit with exact expected counts and
//! pooling of sparse cells (in the manner of Mitsuba 3 and pbrt-v4), the χ² survival function,
//! and the Šidák correction for testing several hypotheses at once.
//!
//! The survival function is the regularized upper incomplete gamma function Q(k/2, χ²/2),
//! written here (series below a + 1, Lentz's continued fraction above) rather than taken from
//! `statrs`: it is one function of 60 lines, checked below against tabulated quantiles, and
//! `statrs` would bring `nalgebra` and a second `rand` by default into a workspace that needs
//! neither.

/// ln Γ(x) for x > 0, by Lanczos' approximation (g = 7, 9 terms; relative error below 1e-15).
#[must_use]
pub fn ln_gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection keeps the series in its accurate range.
        let pi = std::f64::consts::PI;
        return (pi / (pi * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, &c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * std::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularized upper incomplete gamma function Q(a, x) = Γ(a, x)/Γ(a), for a > 0, x ≥ 0.
#[must_use]
pub fn gamma_q(a: f64, x: f64) -> f64 {
    assert!(
        a > 0.0 && x >= 0.0,
        "gamma_q({a}, {x}) is outside its domain"
    );
    if x == 0.0 {
        return 1.0;
    }
    let prefix = (a * x.ln() - x - ln_gamma(a)).exp();
    if x < a + 1.0 {
        // P(a, x) by its power series, which converges fast here.
        let (mut term, mut sum, mut n) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            n += 1.0;
            term *= x / n;
            sum += term;
            if term.abs() < sum.abs() * 1e-17 {
                break;
            }
        }
        1.0 - sum * prefix
    } else {
        // Q(a, x) by its continued fraction, evaluated with the modified Lentz method.
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        prefix * h
    }
}

/// The probability that a χ² variable of `dof` degrees of freedom exceeds `statistic`.
#[must_use]
pub fn chi2_sf(statistic: f64, dof: f64) -> f64 {
    gamma_q(dof / 2.0, statistic / 2.0)
}

/// The per-test level that keeps the family-wise level at `alpha` over `tests` independent tests.
#[must_use]
pub fn sidak(alpha: f64, tests: u32) -> f64 {
    1.0 - (1.0 - alpha).powf(1.0 / f64::from(tests))
}

/// The outcome of a χ² goodness-of-fit test.
#[derive(Clone, Debug, PartialEq)]
pub struct Chi2 {
    /// Pearson's statistic over the pooled cells.
    pub statistic: f64,
    /// Degrees of freedom: pooled cells minus one.
    pub dof: u32,
    /// The probability of a statistic at least this large if the samples follow the density;
    /// 0 when a sample fell where the density is 0.
    pub p_value: f64,
    /// Samples that fell in cells whose expected count is 0 (each one refutes the density).
    pub impossible: u64,
    /// Cells after pooling.
    pub cells: usize,
}

/// Pearson's χ² of `observed` counts against `expected` counts (same cells, same total).
///
/// Cells expecting fewer than 5 samples are pooled, smallest first, until each pool expects at
/// least 5 (the rule of thumb that keeps the χ² approximation valid); a sample in a cell that
/// expects none fails the test outright.
#[must_use]
pub fn chi2_test(observed: &[u64], expected: &[f64]) -> Chi2 {
    assert_eq!(observed.len(), expected.len(), "cell counts differ");
    let impossible: u64 = observed
        .iter()
        .zip(expected)
        .filter(|(_, e)| **e <= 0.0)
        .map(|(o, _)| *o)
        .sum();
    let mut cells: Vec<(f64, f64)> = observed
        .iter()
        .zip(expected)
        .filter(|(_, e)| **e > 0.0)
        .map(|(o, e)| (*o as f64, *e))
        .collect();
    cells.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (mut statistic, mut n_cells) = (0.0, 0usize);
    let (mut pool_o, mut pool_e) = (0.0, 0.0);
    for (o, e) in cells {
        if e < 5.0 || pool_e > 0.0 && pool_e < 5.0 {
            pool_o += o;
            pool_e += e;
            if pool_e >= 5.0 {
                statistic += (pool_o - pool_e).powi(2) / pool_e;
                n_cells += 1;
                (pool_o, pool_e) = (0.0, 0.0);
            }
        } else {
            statistic += (o - e).powi(2) / e;
            n_cells += 1;
        }
    }
    if pool_e > 0.0 {
        // A last pool still short of 5: keep it as a cell rather than drop its samples.
        statistic += (pool_o - pool_e).powi(2) / pool_e;
        n_cells += 1;
    }
    let dof = n_cells.saturating_sub(1) as u32;
    let p_value = if impossible > 0 {
        0.0
    } else {
        chi2_sf(statistic, f64::from(dof.max(1)))
    };
    Chi2 {
        statistic,
        dof,
        p_value,
        impossible,
        cells: n_cells,
    }
}

/// The two-sided p-value of `successes` in `trials` Bernoulli trials of probability `p`, by the
/// normal approximation (z² is χ² with one degree of freedom), valid when n·p·(1−p) is large.
#[must_use]
pub fn binomial_p_value(successes: u64, trials: u64, p: f64) -> f64 {
    let n = trials as f64;
    let var = n * p * (1.0 - p);
    assert!(var > 25.0, "too few trials for the normal approximation");
    let z = (successes as f64 - n * p) / var.sqrt();
    chi2_sf(z * z, 1.0)
}

/// The Kolmogorov–Smirnov test of `values` against the uniform distribution on [0, 1]: the
/// largest gap D between their empirical distribution and the identity, and the probability of a
/// gap at least as large if they are uniform (Kolmogorov's limit law with Stephens' correction
/// for finite n, good to a few per cent of the value from n = 5).
///
/// Applied to the p-values of one test at many seeds, it is a test of the test: a right sampler
/// gives uniform p-values, a slightly wrong one p-values that lean towards 0.
#[must_use]
pub fn ks_uniform(values: &[f64]) -> (f64, f64) {
    assert!(!values.is_empty(), "no values to test");
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    let gap = v
        .iter()
        .enumerate()
        .map(|(i, &x)| ((i as f64 + 1.0) / n - x).max(x - i as f64 / n))
        .fold(0.0, f64::max);
    (gap, kolmogorov_q((n.sqrt() + 0.12 + 0.11 / n.sqrt()) * gap))
}

/// Kolmogorov's limit law: the probability that √n·D exceeds `lambda` for uniform values,
/// Q(λ) = 2 Σ (−1)^(k−1) exp(−2k²λ²).
#[must_use]
pub fn kolmogorov_q(lambda: f64) -> f64 {
    // Below λ ≈ 0.2 the series converges slowly, and Q is 1 to many digits.
    if lambda < 0.2 {
        return 1.0;
    }
    let terms = (1..=100u32).map(|k| {
        let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
        let k = f64::from(k);
        sign * (-2.0 * k * k * lambda * lambda).exp()
    });
    (2.0 * terms.sum::<f64>()).clamp(0.0, 1.0)
}

/// Running mean and variance (Welford), for moment tests.
#[derive(Clone, Copy, Debug, Default)]
pub struct Moments {
    n: u64,
    mean: f64,
    m2: f64,
}

impl Moments {
    /// Adds one value.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// The sample mean.
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// The standard error of the mean, from the sample variance.
    #[must_use]
    pub fn standard_error(&self) -> f64 {
        (self.m2 / (self.n as f64 - 1.0) / self.n as f64).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn survival_function_matches_tabulated_quantiles() {
        // Upper 1% and 5% points of χ², computed with mpmath at 30 digits.
        for (x, k, p) in [
            (6.634_896_601_021_215, 1.0, 0.01),
            (3.841_458_820_694_126, 1.0, 0.05),
            (23.209_251_158_954_36, 10.0, 0.01),
            (124.342_113_404_004_1, 100.0, 0.05),
            (135.806_723_171_026_8, 100.0, 0.01),
            (1_106.968_994_352_217, 1_000.0, 0.01),
        ] {
            let got = chi2_sf(x, k);
            assert!(
                (got - p).abs() < p * 1e-10,
                "Q at {x}, {k} dof: {got}, not {p}"
            );
        }
        assert!((ln_gamma(10.0) - 362_880f64.ln()).abs() < 1e-12);
        assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-12);
    }

    #[test]
    fn kolmogorov_smirnov_matches_its_tables_and_sees_a_lean() {
        // Kolmogorov's distribution, tabulated: P(√n·D > 1.3581) = 0.05, P(√n·D > 1.6276) = 0.01.
        assert!((kolmogorov_q(1.3581) - 0.05).abs() < 1e-4);
        assert!((kolmogorov_q(1.6276) - 0.01).abs() < 1e-4);
        assert_eq!(kolmogorov_q(0.1), 1.0);
        // Evenly spaced values are as uniform as values can be: D = 1/(2n), no rejection.
        let n = 1000;
        let even: Vec<f64> = (0..n)
            .map(|i| (f64::from(i) + 0.5) / f64::from(n))
            .collect();
        let (gap, q) = ks_uniform(&even);
        assert!((gap - 0.5 / f64::from(n)).abs() < 1e-12 && q > 0.999);
        // Squared uniforms lean towards 0: rejected.
        let squared: Vec<f64> = (0..400)
            .map(|i| ((f64::from(i) + 0.5) / 400.0).powi(2))
            .collect();
        assert!(ks_uniform(&squared).1 < 1e-6);
    }

    #[test]
    fn pooling_and_impossible_samples() {
        // Perfect agreement: statistic 0, p = 1.
        let r = chi2_test(&[10, 20, 30], &[10.0, 20.0, 30.0]);
        assert_eq!((r.statistic, r.dof, r.cells), (0.0, 2, 3));
        assert!((r.p_value - 1.0).abs() < 1e-12);
        // Three cells of 2 pool into one of 6.
        let r = chi2_test(&[2, 2, 2, 50], &[2.0, 2.0, 2.0, 50.0]);
        assert_eq!(r.cells, 2);
        // One sample where none can fall fails outright.
        let r = chi2_test(&[1, 100], &[0.0, 101.0]);
        assert_eq!((r.impossible, r.p_value), (1, 0.0));
        // A gross misfit is rejected.
        assert!(chi2_test(&[900, 100], &[500.0, 500.0]).p_value < 1e-100);
        assert!((sidak(0.01, 1) - 0.01).abs() < 1e-15);
        // Šidák is a hair less strict than Bonferroni (α/k): 1 − 0.99^¼ = 0.002509430.
        assert!((sidak(0.01, 4) - 0.002_509_430).abs() < 1e-9);
    }
}
