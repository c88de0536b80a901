//! Appendix A: closed forms of zeta_ij and Sigma_ij in d dimensions, written once and generic over
//! `num_dual::DualNum<f64>`, so that the same lines give values and exact derivatives.
//!
//! Notation of the paper: theta_i = M_i / chi_i, theta = theta_1 / theta_2 (for species 1; for species 2,
//! 1 <-> 2 and theta -> 1/theta, which here is "theta = theta_self / theta_other").
//!
//! The printed eqs. [a13] and [a19] contain an undefined theta_12; the only reading that agrees with
//! the exact collision integrals is theta_12 = theta (`proofs/appendix-a13.md`, `proofs/appendix-a19.md`), so
//! the printed and the audited Appendix are one function here ([`at_chi1`], [`at_theta`]). Where the paper's
//! printed equations do differ from the audited ones (the steady eqs. [lambda1], [Lambda1=0]), the difference
//! lives in `steady::printed`.

use std::f64::consts::SQRT_2;

use num_dual::DualNum;

use super::{Coefficients, SpeciesCoefficients};
use crate::mixture::CollisionParameters;

/// theta_i = M_i / chi_i for both species (eq. (24) [eq:24]), with chi_2 = (1 - x1 chi1) / x2.
pub fn thetas<D: DualNum<Primitive = f64> + Copy>(p: &CollisionParameters, chi1: D) -> [D; 2] {
    let chi2 = (-chi1 * p.x[0] + 1.0) / p.x[1];
    [chi1.recip() * p.big_m[0], chi2.recip() * p.big_m[1]]
}

/// The twelve coefficients at temperature ratio chi_1 (eqs. [a11]-[a13], [a17]-[a19]
/// and their 1 <-> 2 images).
pub fn at_chi1<D: DualNum<Primitive = f64> + Copy>(p: &CollisionParameters, chi1: D) -> Coefficients<D> {
    at_theta(p, thetas(p, chi1))
}

/// The twelve coefficients at given (theta_1, theta_2).
pub fn at_theta<D: DualNum<Primitive = f64> + Copy>(p: &CollisionParameters, theta: [D; 2]) -> Coefficients<D> {
    Coefficients { species: [species(p, 0, theta), species(p, 1, theta)] }
}

/// Coefficients of species i ("self"); j = 1 - i is the other species.
fn species<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    i: usize,
    theta: [D; 2],
) -> SpeciesCoefficients<D> {
    let j = 1 - i;
    let d = p.dimension as f64;
    let a = p.prefactor;
    let (th_i, th_j) = (theta[i], theta[j]);
    let th = th_i / th_j;
    let one_th = th + 1.0;
    let mu = p.mu[j][i]; // mu_ji
    let (aii, aij) = (p.alpha[i][i], p.alpha[i][j]);
    // x_i g_ii (sigma_i/sigma_12)^{d-1} and x_j g_ij (sigma_ij = sigma_12).
    let w_self = p.x[i] * p.g[i][i] * p.size_factor[i][i];
    let w_cross = p.x[j] * p.g[i][j] * p.size_factor[i][j];
    let inelastic_self = 1.0 - aii * aii;
    let m1a = mu * (1.0 + aij); // mu_ji (1 + alpha_ij)
    let k = one_th * m1a; // mu_ji (1 + alpha_ij)(1 + theta)
    // Powers through sqrt and recip (cheaper than powf, also for dual numbers).
    let rs_i = th_i.sqrt().recip(); // theta_i^{-1/2}
    let rs_j = th_j.sqrt().recip(); // theta_j^{-1/2}
    let th_i_m52 = (th_i * th_i).recip() * rs_i; // theta_i^{-5/2}
    let rs_one_th = one_th.sqrt().recip(); // (1 + theta)^{-1/2}
    let one_th_m32 = rs_one_th / one_th; // (1 + theta)^{-3/2}
    let one_th_m52 = one_th_m32 / one_th; // (1 + theta)^{-5/2}
    let rs_th = th.sqrt().recip(); // theta^{-1/2}

    // (a11)
    let zeta0 = rs_i * (SQRT_2 * a / d * w_self * inelastic_self)
        + one_th * rs_one_th * rs_th * rs_j * (-k * 0.5 + 1.0) * (4.0 * a / d * w_cross * m1a);
    // (a12)
    let zeta_self = rs_i * (3.0 * a / (16.0 * SQRT_2 * d) * w_self * inelastic_self)
        + one_th_m32 * rs_th * rs_j * ((th * 4.0 + 3.0) * 2.0 - k * 3.0) * (a / (8.0 * d) * w_cross * m1a);
    // (a13); the printed theta_12 in the bracket is read as theta.
    let zeta_other = -one_th_m32 * th * th.sqrt() * rs_j * (k * 3.0 + 2.0) * (a / (8.0 * d) * w_cross * m1a);
    // (a17); (d^2 + 5d + 6)/(d + 3) = d + 2.
    let sigma0 = th_i_m52 * (-a / SQRT_2 * w_self * (3.0 + 2.0 * d + 2.0 * aii * aii) / 2.0 * inelastic_self)
        + th_i_m52
            * rs_one_th
            * (-(th * (d + 2.0) + (d + 3.0)) * 2.0 + k * (th * ((d * d + 5.0 * d + 6.0) / (d + 3.0)) + (11.0 + d))
                - k.powi(2) * 8.0
                + k.powi(3) * 2.0)
            * (a * w_cross * m1a);
    // (a18)
    let sigma_self = th_i_m52
        * (-a / SQRT_2
            * w_self
            * ((d - 1.0) / 2.0 * (1.0 + aii) + 3.0 / 64.0 * (10.0 * d + 39.0 + 10.0 * aii * aii) * inelastic_self))
        + th_i_m52
            * one_th_m52
            * (-(th * (114.0 + 39.0 * d)
                + th.powi(2) * (88.0 + 32.0 * d)
                + th.powi(3) * (16.0 + 8.0 * d)
                + (45.0 + 15.0 * d))
                * 2.0
                + k * 3.0 * (th * (9.0 * (10.0 + d)) + th.powi(2) * (4.0 * (8.0 + d)) + (55.0 + 5.0 * d))
                - k.powi(2) * 24.0 * (th * 4.0 + 5.0)
                + k.powi(3) * 30.0)
            * (a / 16.0 * w_cross * m1a);
    // (a19); the printed theta_12 is read as theta.
    let bracket = th * (d + 2.0) + (d - 1.0);
    let sigma_other = th_i_m52
        * th.powi(2)
        * one_th_m52
        * (bracket * 2.0 + k * 3.0 * bracket - k.powi(2) * 24.0 + k.powi(3) * 30.0)
        * (a / 16.0 * w_cross * m1a);

    SpeciesCoefficients { zeta0, zeta_self, zeta_other, sigma0, sigma_self, sigma_other }
}
