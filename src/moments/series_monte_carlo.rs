//! Monte Carlo quadrature of one pair integral of the Sonine series to order K, an independent check of the
//! tables of `pair_tables.rs` (docs/beyond-sonine.md, Sec. 11): the weak form of J*_ij (eq. (17) [eq:17])
//!
//!   int dc1 c1^{2p} J*_ij = w_ij int dc1 dc2 phi_M,i(c1) phi_M,j(c2) W_i(theta_i c1^2) W_j(theta_j c2^2)
//!                           int dsigma Theta(sigma.g) (sigma.g) [(c1''^2)^p - (c1^2)^p],
//!
//! w_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1}, c1'' = c1 - kappa_ij (sigma.g) sigma, kappa_ij = mu_ji (1 + alpha_ij),
//! phi_M,i = (theta_i/pi)^{d/2} e^{-theta_i c^2}, and the Sonine weights W(x) = sum_k w_k S_k(x) (S_0 = 1,
//! S_k = L_k^{(d/2-1)}): W = S_a gives one graded integral, W = 1 + sum_k a_k S_k the full product.
//!
//! Sampling: c1, c2 from the two Maxwellians, sigma uniform on the sphere folded onto the hemisphere
//! sigma.g > 0 (weight |S^{d-1}|/2 (sigma.g)). With `widen` = w > 1 both velocities are drawn from Maxwellians
//! w times as wide (theta -> theta/w) and weighted by the likelihood ratio w^{d/2} e^{-(w-1)|z|^2/2} each
//! (z the standard normal deviates): importance sampling of the high-energy part that the graded integrands
//! of high degree live in. The samples are cut into R replicas, replica r drawing from its
//! own ChaCha8 stream r of the seed; the estimate is the mean of the replica means with the standard error of
//! R replicas (R - 1 degrees of freedom), independent of the number of threads.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use super::pair_tables::sonine_polynomial;
use super::ring::RingParameters;
use super::sampling::sphere_area;
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;

/// Fewest replicas accepted (a standard error needs a few degrees of freedom).
pub const MIN_REPLICAS: usize = 4;

/// One pair integral: species i against j, psi = c^{2p}, and the Sonine weights of both particles as
/// coefficients w_k of S_k, k = 0..K ([`PairMoment::weights`]).
#[derive(Debug, Clone, PartialEq)]
pub struct PairMoment {
    pub pair: (usize, usize),
    pub power: usize,
    pub weights: [Vec<f64>; 2],
    /// Widening w >= 1 of the sampling Maxwellians (1: plain sampling).
    pub widen: f64,
}

/// The mean of R replica means and its standard error (R - 1 degrees of freedom).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReplicaEstimate {
    pub mean: f64,
    pub se: f64,
    pub replicas: usize,
}

impl PairMoment {
    /// The weights of a single Sonine factor S_a (a = 0 for the Maxwellian factor 1).
    pub fn single(a: usize) -> Vec<f64> {
        let mut w = vec![0.0; a + 1];
        w[a] = 1.0;
        w
    }
}

/// sum_k w_k S_k(x) as coefficients in powers of x.
fn weight_polynomial(d: usize, w: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; w.len().max(1)];
    for (k, wk) in w.iter().enumerate() {
        if *wk != 0.0 {
            for (m, l) in sonine_polynomial::<f64>(d, k).iter().enumerate() {
                out[m] += wk * l;
            }
        }
    }
    out
}

fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, v| acc * x + v)
}

/// Monte Carlo estimate of the pair integral `m` at temperatures theta: `replicas` replicas of
/// `samples_per_replica` collision samples each.
pub fn pair_moment(
    p: &CollisionParameters,
    theta: [f64; 2],
    m: &PairMoment,
    samples_per_replica: u64,
    replicas: usize,
    seed: u64,
) -> Result<ReplicaEstimate> {
    if replicas < MIN_REPLICAS {
        return Err(Error::field("replicas", format!("must be at least {MIN_REPLICAS}, got {replicas}")));
    }
    if samples_per_replica == 0 {
        return Err(Error::field("samples", "must be positive"));
    }
    if !(m.widen >= 1.0 && m.widen.is_finite()) {
        return Err(Error::field("widen", format!("must be a finite number >= 1, got {}", m.widen)));
    }
    if m.power == 0 || m.pair.0 > 1 || m.pair.1 > 1 {
        return Err(Error::field("power", "needs p >= 1 and species indices 0 or 1"));
    }
    let (i, j) = m.pair;
    let d = p.dimension;
    let rp = RingParameters::from_collision(p);
    let (weight, kappa) = (rp.weight[i][j], rp.kappa[i][j]);
    let sd = [(0.5 * m.widen / theta[i]).sqrt(), (0.5 * m.widen / theta[j]).sqrt()];
    let (ratio_norm, ratio_rate) = (m.widen.powi(d as i32), 0.5 * (m.widen - 1.0));
    let poly = [weight_polynomial(d, &m.weights[0]), weight_polynomial(d, &m.weights[1])];
    let half_sphere = 0.5 * sphere_area(d);
    let means: Vec<f64> = (0..replicas as u64)
        .into_par_iter()
        .map(|r| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(r);
            let mut z = vec![0.0; 3 * d];
            let mut sum = 0.0;
            for _ in 0..samples_per_replica {
                for v in z.iter_mut() {
                    *v = StandardNormal.sample(&mut rng);
                }
                let (c1, rest) = z.split_at(d);
                let (c2, e) = rest.split_at(d);
                let (mut c1c1, mut c2c2, mut e2, mut eg, mut ec1) = (0.0, 0.0, 0.0, 0.0, 0.0);
                let mut zz = 0.0;
                for k in 0..d {
                    zz += c1[k] * c1[k] + c2[k] * c2[k];
                    let (a, b) = (sd[0] * c1[k], sd[1] * c2[k]);
                    c1c1 += a * a;
                    c2c2 += b * b;
                    e2 += e[k] * e[k];
                    eg += e[k] * (a - b);
                    ec1 += e[k] * a;
                }
                let inv = e2.sqrt().recip();
                // sigma -> -sigma where sigma.g < 0: s = |sigma.g|, sigma.c1 follows the sign
                let sign = eg.signum();
                let (s, sc1) = (eg * inv * sign, ec1 * inv * sign);
                let after = c1c1 - 2.0 * kappa * s * sc1 + kappa * kappa * s * s;
                let change = after.powi(m.power as i32) - c1c1.powi(m.power as i32);
                let w = horner(&poly[0], theta[i] * c1c1) * horner(&poly[1], theta[j] * c2c2);
                let likelihood = if ratio_rate > 0.0 { ratio_norm * (-ratio_rate * zz).exp() } else { 1.0 };
                sum += half_sphere * s * change * w * likelihood;
            }
            weight * sum / samples_per_replica as f64
        })
        .collect();
    let r = replicas as f64;
    let mean = means.iter().sum::<f64>() / r;
    let var = means.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (r - 1.0);
    Ok(ReplicaEstimate { mean, se: (var / r).sqrt(), replicas })
}
