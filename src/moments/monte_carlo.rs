//! Monte Carlo quadrature of the reduced Enskog collision integrals: ζ_i* (eq. zetaired) and Σ_i (eq. 29)
//! for the full first-Sonine distributions (eq. 23) at any λ, and the twelve Appendix coefficients
//! (eqs. 31, 31.1, a11–a13, a17–a19) with standard errors, in any dimension d ≥ 2.
//!
//! Reproducibility: the samples of each pair are cut into chunks of [`CHUNK`] collisions; chunk k draws
//! from its own ChaCha8 stream (key from the seed, stream number k), chunks run in parallel with rayon and
//! their moment sums are merged in chunk order, so a result depends on the seed only, never on the
//! number of threads.
//!
//! Variance reductions ([`Variant`]): the σ̂-integral done analytically, importance sampling of the
//! relative speed (density ∝ g³ × Maxwellian) and antithetic centre-of-mass deviates. Error bars come
//! with diagnostics (kurtosis-based precision of the variance, share of the largest chunk); a flagged
//! estimate carries a warning rather than a confident number.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use serde::Serialize;

use super::sampling::{self, Assembled, Central, PAIRS, PairKernel, PowerSums, Q, QuantityStat};
use super::{Coefficients, SpeciesCoefficients};
use crate::error::{Error, Result};
use crate::model::CollisionParameters;
use crate::state_point::StatePoint;
use crate::stats::Estimate;

pub use super::sampling::Variant;

/// Collision samples per pair in one chunk (the unit of parallel work and of the RNG streams).
pub const CHUNK: u64 = 8192;
/// Fewest collision samples per pair accepted (error bars need a few thousand samples).
pub const MIN_SAMPLES: u64 = 4096;
/// Most collision samples per pair accepted (2^40; beyond, a run takes days).
pub const MAX_SAMPLES: u64 = 1 << 40;
/// Domain tag of the Monte Carlo streams.
const DOMAIN_MC: u64 = 1;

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

/// Monte Carlo settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Collision samples per pair; rounded up to a multiple of [`CHUNK`].
    pub samples: u64,
    pub seed: u64,
    pub variant: Variant,
}

impl Default for Config {
    fn default() -> Self {
        Config { samples: 1 << 20, seed: 0, variant: Variant::Importance }
    }
}

pub(crate) fn validate_samples(samples: u64, min: u64) -> Result<()> {
    if samples < min || samples > MAX_SAMPLES {
        return Err(Error::field("samples", format!("must be in [{min}, {MAX_SAMPLES}] per pair, got {samples}")));
    }
    Ok(())
}

/// Monte Carlo estimate of the collision moments at temperature ratio χ_1 and cumulants λ.
pub fn estimate(p: &CollisionParameters, chi1: f64, lambda: [f64; 2], config: &Config) -> Result<Quadrature> {
    estimate_at(p, &StatePoint::new(p, chi1, lambda)?, config)
}

/// As [`estimate`] at given (θ_1, θ_2) (for stiff cases given directly by θ_1/θ_2).
pub fn estimate_at_theta(
    p: &CollisionParameters,
    theta: [f64; 2],
    lambda: [f64; 2],
    config: &Config,
) -> Result<Quadrature> {
    estimate_at(p, &StatePoint::from_theta(p, theta, lambda)?, config)
}

/// Monte Carlo estimate of the collision moments at a validated state point.
pub fn estimate_at(p: &CollisionParameters, state: &StatePoint, config: &Config) -> Result<Quadrature> {
    validate_samples(config.samples, MIN_SAMPLES)?;
    let (theta, lambda) = (state.theta(), state.lambda());
    let kernels = kernels(p, theta, lambda, config.variant, config.samples, config.seed);
    let chunks = config.samples.div_ceil(CHUNK);
    let key = sampling::chacha_key(config.seed, DOMAIN_MC);
    let per_chunk: Vec<[[Central; Q]; 3]> = (0..chunks)
        .into_par_iter()
        .map(|c| {
            let mut rng = ChaCha8Rng::from_seed(key);
            rng.set_stream(c);
            std::array::from_fn(|k| run_chunk(&kernels[k], &mut rng))
        })
        .collect();
    let stats = std::array::from_fn(|pair| {
        let mut total = [Central::default(); Q];
        for chunk in &per_chunk {
            for (t, c) in total.iter_mut().zip(chunk[pair].iter()) {
                t.merge(c);
            }
        }
        std::array::from_fn(|q| {
            let t = &total[q];
            let max_m2 = per_chunk.iter().map(|c| c[pair][q].m2).fold(0.0, f64::max);
            QuantityStat {
                mean: t.mean,
                se: (t.variance() / t.n).sqrt(),
                precision: t.variance_precision(),
                dominance: if t.m2 > 0.0 { max_m2 / t.m2 } else { 0.0 },
                groups: per_chunk.len(),
            }
        })
    });
    Ok(finish("mc", config.variant, p.dimension, theta, lambda, chunks * CHUNK, None, &stats))
}

/// Domain tag of the control-variate pilot streams.
const DOMAIN_PILOT: u64 = 3;

/// Pilot samples per pair for [`Variant::Control`]: a sixteenth of the run, between one and 128 chunks.
pub fn pilot_samples(samples: u64) -> u64 {
    (samples / 16).clamp(CHUNK, 128 * CHUNK)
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

/// One chunk of one pair.
fn run_chunk(kernel: &PairKernel, rng: &mut ChaCha8Rng) -> [Central; Q] {
    let mut normals = vec![0.0; kernel.normals()];
    let mut out = [0.0; Q];
    let mut sums = PowerSums::new();
    let live = kernel.live();
    for _ in 0..CHUNK {
        for z in normals.iter_mut() {
            *z = StandardNormal.sample(rng);
        }
        kernel.eval(&normals, &mut out);
        sums.add(&out, live);
    }
    sums.central()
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
