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

use super::quadrature::{Quadrature, finish, kernels, validate_samples};
use super::sampling::{self, Central, PairKernel, PowerSums, Q, QuantityStat};
use crate::error::Result;
use crate::mixture::CollisionParameters;
use crate::state_point::StatePoint;

pub use super::sampling::Variant;

/// Collision samples per pair in one chunk (the unit of parallel work and of the RNG streams).
pub const CHUNK: u64 = 8192;
/// Fewest collision samples per pair accepted (error bars need a few thousand samples).
pub const MIN_SAMPLES: u64 = 4096;
/// Domain tag of the Monte Carlo streams.
const DOMAIN_MC: u64 = 1;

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
