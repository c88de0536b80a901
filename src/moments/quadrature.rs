//! What the Monte Carlo and the quasi-Monte Carlo estimators (modules `monte_carlo`, `qmc`) share beyond the
//! integrand of [`super::sampling`]: the result type [`Quadrature`], the sample-count check, the three pair
//! kernels (with the control-variate pilot run), and the assembly of the result from per-pair statistics.
//! Both estimators build on this module; it knows neither of them.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Serialize;

use super::sampling::{self, Assembled, PAIRS, PairKernel, Q, QuantityStat, Variant};
use super::{Coefficients, SpeciesCoefficients};
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;
use crate::stats::Estimate;

/// Most collision samples per pair accepted (2^40; beyond, a run takes days).
pub const MAX_SAMPLES: u64 = 1 << 40;

/// The terms the Appendix drops: ζ_i* and Σ_i are bilinear in (λ_1, λ_2), and for species i the
/// non-linear parts are `self_self` λ_i² (like collisions) and `self_other` λ_iλ_j (cross collisions).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Quadratic {
    pub zeta_self_self: Estimate,
    pub zeta_self_other: Estimate,
    pub sigma_self_self: Estimate,
    pub sigma_self_other: Estimate,
}

/// A quadrature result.
#[derive(Debug, Clone, Serialize)]
pub struct Quadrature {
    /// "mc" or "qmc".
    pub method: &'static str,
    pub variant: Variant,
    /// The twelve Appendix coefficients (linear in λ).
    pub coefficients: Coefficients<Estimate>,
    /// The quadratic terms of each species.
    pub quadratic: [Quadratic; 2],
    /// ζ_i* at the requested λ, full first-Sonine value (not linearised).
    pub zeta: [Estimate; 2],
    /// Σ_i at the requested λ, full first-Sonine value (not linearised).
    pub sigma: [Estimate; 2],
    /// θ_i = M_i/χ_i used.
    pub theta: [f64; 2],
    pub lambda: [f64; 2],
    /// Collision samples per pair (11, 22, 12) actually drawn.
    pub samples_per_pair: u64,
    /// Degrees of freedom of the error bars: `None` for large-sample normal (MC), R − 1 for QMC (also in
    /// every [`Estimate::dof`]).
    pub degrees_of_freedom: Option<usize>,
    /// Worst relative uncertainty of any variance estimate behind the outputs.
    pub worst_variance_precision: f64,
    /// Worst share of the sum of squares in one chunk / randomisation.
    pub worst_dominance: f64,
    /// Unreliable error bars of the twelve coefficients and the four full moments, by name; empty when all
    /// diagnostics pass.
    pub warnings: Vec<String>,
}

impl Quadrature {
    /// The twelve coefficients with their names, in the order of [`super::COEFFICIENT_NAMES`].
    pub fn named_coefficients(&self) -> Vec<(&'static str, Estimate)> {
        let v = |c: &SpeciesCoefficients<Estimate>| {
            [c.zeta0, c.zeta_self, c.zeta_other, c.sigma0, c.sigma_self, c.sigma_other]
        };
        let [a, b] = &self.coefficients.species;
        super::COEFFICIENT_NAMES.iter().copied().zip(v(a).into_iter().chain(v(b))).collect()
    }
}

pub(crate) fn validate_samples(samples: u64, min: u64) -> Result<()> {
    if samples < min || samples > MAX_SAMPLES {
        return Err(Error::field("samples", format!("must be in [{min}, {MAX_SAMPLES}] per pair, got {samples}")));
    }
    Ok(())
}

/// Domain tag of the control-variate pilot streams.
const DOMAIN_PILOT: u64 = 3;

/// Pilot samples per pair for [`Variant::Control`]: a sixteenth of the run, between 2^13 and 2^20 (one and
/// 128 Monte Carlo chunks).
pub fn pilot_samples(samples: u64) -> u64 {
    const UNIT: u64 = 8192;
    (samples / 16).clamp(UNIT, 128 * UNIT)
}

/// The three pair kernels; for [`Variant::Control`] their control coefficients are fitted on a pilot
/// run from its own streams (key (seed, pilot tag), stream = pair), so the main estimate stays unbiased.
pub(crate) fn kernels(
    p: &CollisionParameters,
    theta: [f64; 2],
    lambda: [f64; 2],
    variant: Variant,
    samples: u64,
    seed: u64,
) -> Vec<PairKernel> {
    let mut kernels: Vec<PairKernel> =
        PAIRS.iter().map(|&pair| PairKernel::new(p, theta, lambda, pair, variant)).collect();
    if variant == Variant::Control {
        let key = sampling::chacha_key(seed, DOMAIN_PILOT);
        kernels.par_iter_mut().enumerate().for_each(|(k, kernel)| {
            let mut rng = ChaCha8Rng::from_seed(key);
            rng.set_stream(k as u64);
            kernel.fit_controls(&mut rng, pilot_samples(samples));
        });
    }
    kernels
}

/// Build the result from per-pair statistics.
#[allow(clippy::too_many_arguments)]
pub(crate) fn finish(
    method: &'static str,
    variant: Variant,
    d: usize,
    theta: [f64; 2],
    lambda: [f64; 2],
    samples_per_pair: u64,
    dof: Option<usize>,
    stats: &[[QuantityStat; Q]; 3],
) -> Quadrature {
    let mut warnings = Vec::new();
    let mut worst_p: f64 = 0.0;
    let mut worst_d: f64 = 0.0;
    let est = |a: &Assembled| Estimate { value: a.value, err: a.error, dof };
    let mut species = [SpeciesCoefficients::<Estimate>::default(); 2];
    let mut quadratic = [Quadratic::default(); 2];
    let mut zeta = [Estimate::default(); 2];
    let mut sigma = [Estimate::default(); 2];
    for s in 0..2 {
        let (me, other) = (s + 1, 2 - s);
        let z = sampling::assemble(stats, d, theta, s, 0);
        let g = sampling::assemble(stats, d, theta, s, 1);
        let names = [
            (format!("zeta{me}0"), &z[0]),
            (format!("zeta{me}{me}"), &z[1]),
            (format!("zeta{me}{other}"), &z[2]),
            (format!("zeta{me} quadratic lambda{me}^2"), &z[3]),
            (format!("zeta{me} quadratic lambda{me}*lambda{other}"), &z[4]),
            (format!("zeta{me}"), &z[5]),
            (format!("Sigma{me}0"), &g[0]),
            (format!("Sigma{me}{me}"), &g[1]),
            (format!("Sigma{me}{other}"), &g[2]),
            (format!("Sigma{me} quadratic lambda{me}^2"), &g[3]),
            (format!("Sigma{me} quadratic lambda{me}*lambda{other}"), &g[4]),
            (format!("Sigma{me}"), &g[5]),
        ];
        for (name, a) in names {
            // The quadratic parts are reported but not warned about: the full moments at the requested λ
            // carry their own diagnostics.
            if name.contains("quadratic") {
                continue;
            }
            worst_p = worst_p.max(a.precision);
            worst_d = worst_d.max(a.dominance);
            if a.flagged || !a.value.is_finite() || !a.error.is_finite() {
                warnings.push(format!(
                    "{name}: error bar unreliable (variance-estimate precision {:.2}, largest group share {:.2}): \
                     heavy-tailed integrand, do not trust this value",
                    a.precision, a.dominance
                ));
            }
        }
        species[s] = SpeciesCoefficients {
            zeta0: est(&z[0]),
            zeta_self: est(&z[1]),
            zeta_other: est(&z[2]),
            sigma0: est(&g[0]),
            sigma_self: est(&g[1]),
            sigma_other: est(&g[2]),
        };
        quadratic[s] = Quadratic {
            zeta_self_self: est(&z[3]),
            zeta_self_other: est(&z[4]),
            sigma_self_self: est(&g[3]),
            sigma_self_other: est(&g[4]),
        };
        zeta[s] = est(&z[5]);
        sigma[s] = est(&g[5]);
    }
    Quadrature {
        method,
        variant,
        coefficients: Coefficients { species },
        quadratic,
        zeta,
        sigma,
        theta,
        lambda,
        samples_per_pair,
        degrees_of_freedom: dof,
        worst_variance_precision: worst_p,
        worst_dominance: worst_d,
        warnings,
    }
}
