//! Statistics shared by every stochastic method (Monte Carlo quadrature, MD, DSMC): an estimate with one
//! standard error, Student-t and normal quantiles, running moments, block averages, and the smallest
//! deviation a test can detect.
//!
//! Convention (everywhere in the toolkit, JSON included): `err` is **one standard error** of the mean. A
//! table may print a 95 % interval, and then says so; [`Estimate::half_width`] gives it.

use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

/// A mean with one standard error and the degrees of freedom behind the error.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Estimate {
    pub value: f64,
    /// One standard error of `value`.
    pub err: f64,
    /// Degrees of freedom of `err`: `None` means a large-sample (normal) error.
    pub dof: Option<usize>,
}

impl Estimate {
    /// A value with a large-sample (normal) standard error.
    pub fn normal(value: f64, err: f64) -> Estimate {
        Estimate { value, err, dof: None }
    }

    /// A number known without statistical error (a closed form, an exact evaluation).
    pub fn exact(value: f64) -> Estimate {
        Estimate { value, err: 0.0, dof: None }
    }

    /// Mean and standard error of independent values (replicas, blocks); `dof = n - 1`.
    /// With fewer than two values the error is unknown: `err = +inf`, never NaN.
    pub fn from_independent(values: &[f64]) -> Estimate {
        let n = values.len();
        if n == 0 {
            return Estimate { value: f64::NAN, err: f64::INFINITY, dof: Some(0) };
        }
        let mut m = RunningMoments::default();
        values.iter().for_each(|&x| m.push(x));
        if n < 2 {
            return Estimate { value: m.mean(), err: f64::INFINITY, dof: Some(0) };
        }
        Estimate { value: m.mean(), err: m.standard_error(), dof: Some(n - 1) }
    }

    /// Two-sided half-width at `confidence` (e.g. 0.95): Student-t with `dof`, normal without.
    pub fn half_width(&self, confidence: f64) -> f64 {
        two_sided_quantile(confidence, self.dof) * self.err
    }

    /// (value − reference) / err: the deviation in standard errors.
    pub fn z(&self, reference: f64) -> f64 {
        (self.value - reference) / self.err
    }

    /// A function of this estimate by first-order error propagation: f(value), |f'(value)| err.
    pub fn map(&self, f: impl Fn(f64) -> f64, derivative: f64) -> Estimate {
        Estimate { value: f(self.value), err: derivative.abs() * self.err, dof: self.dof }
    }

    /// The difference of two independent estimates (errors added in quadrature; Welch's dof).
    pub fn minus(&self, other: &Estimate) -> Estimate {
        let err = self.err.hypot(other.err);
        let dof = match (self.dof, other.dof) {
            (Some(a), Some(b)) if a > 0 && b > 0 => {
                let (va, vb) = (self.err.powi(2), other.err.powi(2));
                let nu = (va + vb).powi(2) / (va * va / a as f64 + vb * vb / b as f64);
                Some(nu.floor().max(1.0) as usize)
            }
            (Some(a), None) | (None, Some(a)) => Some(a),
            _ => None,
        };
        Estimate { value: self.value - other.value, err, dof }
    }
}

/// The two-sided quantile q with P(|X| <= q) = confidence, X Student-t with `dof` (normal for `None`).
pub fn two_sided_quantile(confidence: f64, dof: Option<usize>) -> f64 {
    let p = 0.5 + 0.5 * confidence;
    match dof {
        Some(k) if k > 0 => StudentsT::new(0.0, 1.0, k as f64).map(|t| t.inverse_cdf(p)).unwrap_or(f64::INFINITY),
        Some(_) => f64::INFINITY,
        None => Normal::standard().inverse_cdf(p),
    }
}

/// Normal quantile z_p (P(Z <= z_p) = p).
pub fn normal_quantile(p: f64) -> f64 {
    Normal::standard().inverse_cdf(p)
}

/// Two-sided threshold in standard errors for a family of `comparisons` tests with family-wise false-alarm
/// rate `family_alpha` (Bonferroni).
pub fn bonferroni_threshold(family_alpha: f64, comparisons: usize) -> f64 {
    normal_quantile(1.0 - family_alpha / (2.0 * comparisons.max(1) as f64))
}

/// The Bonferroni threshold of [`bonferroni_threshold`] for errors with `dof` degrees of freedom: the
/// Student-t quantile (normal for `None`). Errors from R replicas have R - 1 degrees of freedom.
pub fn bonferroni_t_threshold(family_alpha: f64, comparisons: usize, dof: Option<usize>) -> f64 {
    two_sided_quantile(1.0 - family_alpha / comparisons.max(1) as f64, dof)
}

/// Smallest true deviation (in the units of `sigma`, the standard error of the tested difference) that a
/// two-sided test at threshold `threshold` (in standard errors) detects with probability `power`:
/// (threshold + z_power) σ. A statistical test must claim to see only effects larger than this.
pub fn detectable_deviation(sigma: f64, threshold: f64, power: f64) -> f64 {
    (threshold + normal_quantile(power)) * sigma
}

/// Running count, mean and sum of squared deviations (Welford), mergeable (Chan et al.).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RunningMoments {
    pub n: u64,
    pub mean: f64,
    pub m2: f64,
}

impl RunningMoments {
    /// Add one value.
    pub fn push(&mut self, x: f64) {
        self.n += 1;
        let delta = x - self.mean;
        self.mean += delta / self.n as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// Merge another accumulator (order-independent up to rounding; merge in a fixed order for bit-exactness).
    pub fn merge(&mut self, other: &RunningMoments) {
        if other.n == 0 {
            return;
        }
        if self.n == 0 {
            *self = *other;
            return;
        }
        let n = self.n + other.n;
        let delta = other.mean - self.mean;
        self.mean += delta * other.n as f64 / n as f64;
        self.m2 += other.m2 + delta * delta * (self.n as f64 * other.n as f64) / n as f64;
        self.n = n;
    }

    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// Unbiased sample variance.
    pub fn variance(&self) -> f64 {
        if self.n < 2 { f64::INFINITY } else { self.m2 / (self.n - 1) as f64 }
    }

    /// Standard error of the mean, treating the values as independent.
    pub fn standard_error(&self) -> f64 {
        (self.variance() / self.n as f64).sqrt()
    }
}

/// Means of `blocks` consecutive, equal blocks of a time series (the tail that does not fill a block is
/// dropped). Block means are independent when a block is much longer than the correlation time.
pub fn block_means(series: &[f64], blocks: usize) -> Vec<f64> {
    if blocks == 0 || series.len() < blocks {
        return Vec::new();
    }
    let per = series.len() / blocks;
    series.chunks_exact(per).take(blocks).map(|b| b.iter().sum::<f64>() / per as f64).collect()
}

/// Integrated autocorrelation time (in samples) by the initial-positive-sequence rule of Geyer: the sum of
/// the autocorrelation ρ_k while pairs ρ_{2m} + ρ_{2m+1} stay positive; τ = 1 + 2 Σ ρ_k. The effective number
/// of independent samples is n / τ.
pub fn integrated_autocorrelation_time(series: &[f64]) -> f64 {
    let n = series.len();
    if n < 4 {
        return 1.0;
    }
    let mean = series.iter().sum::<f64>() / n as f64;
    let c0 = series.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    if c0 <= 0.0 {
        return 1.0;
    }
    let rho = |k: usize| -> f64 {
        (0..n - k).map(|i| (series[i] - mean) * (series[i + k] - mean)).sum::<f64>() / (n as f64 * c0)
    };
    let mut tau = 1.0;
    let mut k = 1;
    while k + 1 < n / 2 {
        let pair = rho(k) + rho(k + 1);
        if pair <= 0.0 {
            break;
        }
        tau += 2.0 * pair;
        k += 2;
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_moments_merge_equals_one_pass() {
        let xs: Vec<f64> = (0..101).map(|k| ((k * 37) % 17) as f64 * 0.3 - 1.0).collect();
        let mut all = RunningMoments::default();
        xs.iter().for_each(|&x| all.push(x));
        let (mut a, mut b) = (RunningMoments::default(), RunningMoments::default());
        xs[..40].iter().for_each(|&x| a.push(x));
        xs[40..].iter().for_each(|&x| b.push(x));
        a.merge(&b);
        assert_eq!(a.n, all.n);
        assert!((a.mean - all.mean).abs() < 1e-14);
        assert!((a.m2 - all.m2).abs() < 1e-11);
    }

    #[test]
    fn independent_estimate_and_student_t() {
        let e = Estimate::from_independent(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.value, 2.5);
        assert!((e.err - (5.0f64 / 3.0 / 4.0).sqrt()).abs() < 1e-15);
        assert_eq!(e.dof, Some(3));
        // t_{0.975, 3} = 3.182446...
        assert!((e.half_width(0.95) / e.err - 3.182_446_305_284_263).abs() < 1e-9);
        assert!((two_sided_quantile(0.95, None) - 1.959_963_984_540_054).abs() < 1e-9);
        assert_eq!(Estimate::from_independent(&[1.0]).err, f64::INFINITY);
    }

    #[test]
    fn blocks_and_detectable_deviation() {
        let s: Vec<f64> = (0..103).map(|k| k as f64).collect();
        let b = block_means(&s, 10);
        assert_eq!(b.len(), 10);
        assert_eq!(b[0], 4.5);
        // threshold 3 sigma, 80 % power: (3 + 0.8416) sigma.
        assert!((detectable_deviation(1.0, 3.0, 0.8) - 3.841_621_233_572_914).abs() < 1e-9);
        assert!(bonferroni_threshold(1e-3, 1) > 3.29 && bonferroni_threshold(1e-3, 1) < 3.30);
    }

    #[test]
    fn autocorrelation_time_of_white_and_correlated_series() {
        // A deterministic "white" sequence (LCG) and its 10-point moving average.
        let mut s = 12345u64;
        let white: Vec<f64> = (0..4000)
            .map(|_| {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect();
        let tau_white = integrated_autocorrelation_time(&white);
        assert!(tau_white < 1.5, "white noise tau = {tau_white}");
        let smooth: Vec<f64> = white.windows(10).map(|w| w.iter().sum::<f64>() / 10.0).collect();
        let tau_smooth = integrated_autocorrelation_time(&smooth);
        assert!(tau_smooth > 6.0 && tau_smooth < 14.0, "moving-average tau = {tau_smooth}");
    }
}
