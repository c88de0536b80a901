//! Randomised quasi-Monte Carlo quadrature of the collision moments ζ_i* (eq. zetaired) and Σ_i (eq. 29)
//! with the first-Sonine distributions (eq. 23): Owen-scrambled Sobol points (`sobol_burley`, Burley's
//! hash-based scrambling), mapped to normal deviates by the inverse CDF, the integrand of [`super::sampling`]
//! (the one Monte Carlo samples).
//!
//! Error bar: R independent randomisations (independent scramble seeds per randomisation and pair); the
//! estimate is the mean of the R randomisation means and its error the standard error over them, with
//! R − 1 degrees of freedom ([`Quadrature::degrees_of_freedom`]).
//!
//! `sobol_burley` returns `f32` coordinates k·2⁻²³ and at most 2¹⁶ points per sequence. Each coordinate is
//! jittered uniformly within its 2⁻²³ cell from a ChaCha8 stream (keyed by seed, stream = randomisation),
//! which keeps every coordinate exactly uniform on (0, 1) in f64 — the normal tails beyond 5.3σ are not
//! cut off — and moves points by at most 2⁻²³, far below the QMC error at 2¹⁶ points.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::quadrature::{Quadrature, finish, kernels, validate_samples};
use super::sampling::{self, Central, PairKernel, PowerSums, Q, QuantityStat, Variant, inverse_normal_cdf};
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;
use crate::state_point::StatePoint;

/// Most points in one scrambled Sobol sequence (a limit of `sobol_burley`).
pub const MAX_POINTS: u64 = 1 << 16;
/// Fewest randomisations (the error bar has R − 1 degrees of freedom).
pub const MIN_RANDOMISATIONS: usize = 16;
/// Fewest collision samples per pair accepted: 16 randomisations × 256 points.
pub const MIN_SAMPLES: u64 = 4096;
/// Domain tag of the jitter streams.
const DOMAIN_QMC: u64 = 2;

/// QMC settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Collision samples per pair (total over randomisations); see [`layout`].
    pub samples: u64,
    /// Number of randomisations; `None` chooses [`layout`]'s default.
    pub randomisations: Option<usize>,
    pub seed: u64,
    pub variant: Variant,
}

impl Default for Config {
    fn default() -> Self {
        Config { samples: 1 << 20, randomisations: None, seed: 0, variant: Variant::Importance }
    }
}

/// (randomisations R, points per randomisation n): n is a power of two (Sobol nets balance at powers
/// of two), at most [`MAX_POINTS`]; R is at least [`MIN_RANDOMISATIONS`] and grows beyond when the samples
/// exceed R × 2¹⁶. R·n ≤ samples, and R·n > samples/2.
pub fn layout(samples: u64, randomisations: Option<usize>) -> Result<(usize, u64)> {
    let r = match randomisations {
        Some(r) if r < 2 => return Err(Error::field("randomisations", format!("must be at least 2, got {r}"))),
        Some(r) => r as u64,
        None => (MIN_RANDOMISATIONS as u64).max(samples.div_ceil(MAX_POINTS)),
    };
    let per = samples / r;
    if per < 16 {
        return Err(Error::field("samples", format!("{samples} gives fewer than 16 points per randomisation")));
    }
    let n = (1u64 << (63 - per.leading_zeros())).min(MAX_POINTS);
    Ok((r as usize, n))
}

/// Randomised QMC estimate of the collision moments at temperature ratio χ_1 and cumulants λ.
pub fn estimate(p: &CollisionParameters, chi1: f64, lambda: [f64; 2], config: &Config) -> Result<Quadrature> {
    estimate_at(p, &StatePoint::new(p, chi1, lambda)?, config)
}

/// As [`estimate`] at given (θ_1, θ_2).
pub fn estimate_at_theta(
    p: &CollisionParameters,
    theta: [f64; 2],
    lambda: [f64; 2],
    config: &Config,
) -> Result<Quadrature> {
    estimate_at(p, &StatePoint::from_theta(p, theta, lambda)?, config)
}

/// Randomised QMC estimate of the collision moments at a validated state point.
pub fn estimate_at(p: &CollisionParameters, state: &StatePoint, config: &Config) -> Result<Quadrature> {
    validate_samples(config.samples, MIN_SAMPLES)?;
    let (theta, lambda) = (state.theta(), state.lambda());
    let (r, n) = layout(config.samples, config.randomisations)?;
    let kernels = kernels(p, theta, lambda, config.variant, config.samples, config.seed);
    let dims = kernels[0].normals();
    if dims > 4 * sobol_burley::NUM_DIMENSION_SETS_4D as usize {
        return Err(Error::Unsupported(format!("QMC needs {dims} Sobol dimensions, more than sobol_burley's 256")));
    }
    let key = sampling::chacha_key(config.seed, DOMAIN_QMC);
    // Per randomisation and pair: the randomisation's mean of each quantity, and the within-sequence
    // moments (for the kurtosis diagnostic).
    let per_r: Vec<[([f64; Q], [Central; Q]); 3]> = (0..r)
        .into_par_iter()
        .map(|ri| {
            let mut rng = ChaCha8Rng::from_seed(key);
            rng.set_stream(ri as u64);
            std::array::from_fn(|k| {
                let scramble = sampling::mix_seed(config.seed, ri as u64, k as u64);
                run_sequence(&kernels[k], n, scramble, &mut rng)
            })
        })
        .collect();
    let stats = std::array::from_fn(|pair| {
        std::array::from_fn(|q| {
            let mut between = Central::default();
            let mut within = Central::default();
            for rr in &per_r {
                let x = rr[pair].0[q];
                between.merge(&Central { n: 1.0, mean: x, m2: 0.0, m3: 0.0, m4: 0.0 });
                within.merge(&rr[pair].1[q]);
            }
            let max_dev = per_r.iter().map(|rr| (rr[pair].0[q] - between.mean).powi(2)).fold(0.0, f64::max);
            QuantityStat {
                mean: between.mean,
                se: (between.variance() / between.n).sqrt(),
                precision: within.variance_precision(),
                dominance: if between.m2 > 0.0 { max_dev / between.m2 } else { 0.0 },
                groups: r,
            }
        })
    });
    Ok(finish("qmc", config.variant, p.dimension, theta, lambda, r as u64 * n, Some(r - 1), &stats))
}

/// One scrambled Sobol sequence of `n` points for one pair.
fn run_sequence(kernel: &PairKernel, n: u64, scramble: u32, rng: &mut ChaCha8Rng) -> ([f64; Q], [Central; Q]) {
    const CELL: f64 = 1.0 / (1u64 << 23) as f64;
    const UNIT: f64 = 1.0 / (1u64 << 53) as f64;
    let dims = kernel.normals();
    let sets = dims.div_ceil(4);
    let mut normals = vec![0.0; sets * 4];
    let mut out = [0.0; Q];
    let mut sums = PowerSums::new();
    let live = kernel.live();
    for i in 0..n as u32 {
        for set in 0..sets {
            let u4 = sobol_burley::sample_4d(i, set as u32, scramble);
            for (k, u) in u4.iter().enumerate() {
                let jitter = ((rng.next_u64() >> 11) as f64 + 0.5) * UNIT;
                normals[4 * set + k] = inverse_normal_cdf(*u as f64 + jitter * CELL);
            }
        }
        kernel.eval(&normals[..dims], &mut out);
        sums.add(&out, live);
    }
    let central = sums.central();
    (std::array::from_fn(|q| central[q].mean), central)
}
