//! The first Sonine approximation without linearisation in the cumulants: with the distributions of
//! eq. (23) [eq:23] the moments zeta_i* (eq. [zetaired]) and Sigma_i (eq. (29) [eq:29]) are *exactly*
//! quadratic in (lambda_i, lambda_j),
//!
//!   zeta_i* = zeta_i0 + zeta_ii lambda_i + zeta_ij lambda_j + zeta_ii^(2) lambda_i^2 + zeta_ij^(2) lambda_i lambda_j,
//!
//! and likewise Sigma_i. The paper (eqs. (31) [eq:31], (31.1) [eq:31.1], Appendix A) keeps the linear terms;
//! this module supplies the two quadratic ones in closed form in d dimensions (the lambda_j^2 coefficient is
//! identically zero: lambda_j enters J*_ij only through phi_j, linearly; docs/exact.md, Sec. 1).
//!
//! Route (docs/beyond-sonine.md): the pair integral of docs/exact.md, eq. (E),
//!   int psi J*_ij |_(lambda_i lambda_j) = common sqrt(B_ij) w_ij P_psi(theta_i, theta_j, kappa_ij, d),
//! with common = pi^{(d-1)/2}/Gamma(d/2), B_ij = theta_i theta_j/(theta_i+theta_j), kappa_ij = mu_ji (1 + alpha_ij),
//! was evaluated symbolically in d (docs/derivations/beyond_sonine.py) and transcribed here
//! (docs/derivations/to_rust.py). The lambda_i^2 term is the i-i pair at theta_j = theta_i,
//! kappa_ii = (1 + alpha_ii)/2; the lambda_i lambda_j term is the i-j pair. In the Appendix's variables,
//! t = theta_i/theta_j and k = kappa (1 + t), the cooling-rate term reads
//!   zeta_ij^(2) = -(3/(128 d)) common w_ij kappa t^{3/2} theta_j^{-1/2} (1 + t)^{-7/2} (3k - 8t + 2),
//!   zeta_ii^(2) = (9/(2048 sqrt(2) d)) common w_ii (1 - alpha_ii^2) theta_i^{-1/2}  (= (9/4096) of the
//!   self part of zeta_i0, the single-gas 9 a_2^2/1024 of Brilliantov & Poeschel 2006).
//! Verified identically against the exact engine (tests/nonlinear.rs).

use num_dual::DualNum;
use serde::Serialize;

use super::ring::{Pair, Parts, RingParameters, Scalar};
use super::{Form, closed};
use crate::error::{Error, Result};
use crate::model::CollisionParameters;

/// The quadratic terms of species i in surd form (each value is
/// common (self_part sqrt(theta_i/2) + cross_part sqrt(B_ij))).
#[derive(Debug, Clone, PartialEq)]
pub struct QuadraticParts<T> {
    /// Coefficient of lambda_i^2 in zeta_i* (i-i collisions only: cross_part = 0).
    pub zeta_self_sq: Parts<T>,
    /// Coefficient of lambda_i lambda_j in zeta_i* (i-j collisions only: self_part = 0).
    pub zeta_self_other: Parts<T>,
    /// Coefficient of lambda_i^2 in Sigma_i.
    pub sigma_self_sq: Parts<T>,
    /// Coefficient of lambda_i lambda_j in Sigma_i.
    pub sigma_self_other: Parts<T>,
}

/// The quadratic terms of species i at temperatures theta = (theta_1, theta_2), over any [`Scalar`].
pub fn quadratic_parts<T: Scalar>(p: &RingParameters<T>, theta: &[T; 2], i: usize) -> QuadraticParts<T> {
    let j = 1 - i;
    let self_pair = p.pair(&[theta[i].clone(), theta[i].clone()], i, i);
    let self_pair = Pair { tj: self_pair.ti.clone(), ..self_pair };
    let cross_pair = p.pair(theta, i, j);
    let (ws, wc) = (p.weight[i][i].clone(), p.weight[i][j].clone());
    // zeta_i* = -(2/d) theta_i sum_j int c^2 J*_ij (eq. zetaired)
    let fz = T::ratio(-2, p.dimension as i64) * theta[i].clone();
    let zero = || T::int(0);
    QuadraticParts {
        zeta_self_sq: Parts { self_part: fz.clone() * ws.clone() * pair_c2_l_l(&self_pair), cross_part: zero() },
        zeta_self_other: Parts { self_part: zero(), cross_part: fz * wc.clone() * pair_c2_l_l(&cross_pair) },
        sigma_self_sq: Parts { self_part: ws * pair_c4_l_l(&self_pair), cross_part: zero() },
        sigma_self_other: Parts { self_part: zero(), cross_part: wc * pair_c4_l_l(&cross_pair) },
    }
}

/// The four quadratic coefficients of species i (j the other species).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct QuadraticCoefficients<D> {
    pub zeta_self_sq: D,
    pub zeta_self_other: D,
    pub sigma_self_sq: D,
    pub sigma_self_other: D,
}

/// The quadratic coefficients of both species at temperature ratio chi_1 (chi_2 = (1 - x1 chi1)/x2).
pub fn quadratic_coefficients<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
) -> [QuadraticCoefficients<D>; 2] {
    quadratic_coefficients_at_theta(p, closed::thetas(p, chi1))
}

/// The quadratic coefficients of both species at (theta_1, theta_2).
pub fn quadratic_coefficients_at_theta<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    theta: [D; 2],
) -> [QuadraticCoefficients<D>; 2] {
    let rp = RingParameters::<D>::from_collision(p);
    let species = |i: usize| {
        let q = quadratic_parts(&rp, &theta, i);
        let v = |x: &Parts<D>| x.value(theta[i], theta[1 - i], p.prefactor);
        QuadraticCoefficients {
            zeta_self_sq: v(&q.zeta_self_sq),
            zeta_self_other: v(&q.zeta_self_other),
            sigma_self_sq: v(&q.sigma_self_sq),
            sigma_self_other: v(&q.sigma_self_other),
        }
    };
    [species(0), species(1)]
}

/// zeta_i* and Sigma_i of both species.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NonlinearMoments<D> {
    pub zeta: [D; 2],
    pub sigma: [D; 2],
}

/// The full (not linearised) zeta_i*, Sigma_i of the first Sonine distributions (eq. 23) at
/// (chi_1, lambda_1, lambda_2), from closed forms only: Appendix A (`closed.rs`, audited form) for the
/// linear terms, [`quadratic_coefficients`] for the quadratic ones. Generic over dual numbers, for the
/// AD Newton of the steady state and the ODE.
pub fn moments<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
    lambda: [D; 2],
) -> NonlinearMoments<D> {
    let theta = closed::thetas(p, chi1);
    let lin = closed::coefficients_at_theta(p, theta, Form::Audited);
    let quad = quadratic_coefficients_at_theta(p, theta);
    let mut zeta = [D::zero(); 2];
    let mut sigma = [D::zero(); 2];
    for i in 0..2 {
        let (li, lj) = (lambda[i], lambda[1 - i]);
        let q = &quad[i];
        zeta[i] = lin.zeta(i, lambda) + q.zeta_self_sq * li * li + q.zeta_self_other * li * lj;
        sigma[i] = lin.sigma(i, lambda) + q.sigma_self_sq * li * li + q.sigma_self_other * li * lj;
    }
    NonlinearMoments { zeta, sigma }
}

/// [`moments`] in f64 with the input checked: chi_1 in (0, 1/x1) and finite lambda, else
/// `Error::field("chi1" | "lambda", ..)`.
pub fn try_moments(p: &CollisionParameters, chi1: f64, lambda: [f64; 2]) -> Result<NonlinearMoments<f64>> {
    let chi2 = p.chi2(chi1);
    if !(chi1.is_finite() && chi1 > 0.0 && chi2.is_finite() && chi2 > 0.0) {
        return Err(Error::field(
            "chi1",
            format!("must lie in (0, 1/x1) so that chi_1, chi_2 > 0 (eq. temp), got {chi1}"),
        ));
    }
    if !(lambda[0].is_finite() && lambda[1].is_finite()) {
        return Err(Error::field("lambda", format!("must be finite, got {lambda:?}")));
    }
    Ok(moments(p, chi1, lambda))
}

// The pair integrals below are transcribed from docs/derivations/beyond_sonine.json by
// docs/derivations/to_rust.py (s = ti + tj). Gradings: "l" is the (lambda/4) S factor of eq. (23),
// "1" the Maxwellian factor.

/// Pair integral `2:l:l` (psi = c^2; gradings l x l), over common sqrt(B) w_ij.
///
/// P = 3*kappa*(3*kappa*ti + 3*kappa*tj - 8*ti + 2*tj)/(256*(ti + tj)^3)
pub fn pair_c2_l_l<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, .. } = v.clone();
    let num = T::int(0)
        + T::int(-6) * (T::int(4) * ti.clone() - tj.clone()) * kappa.clone()
        + T::int(9) * s.clone() * kappa.clone().pow(2);
    num / (T::int(256) * s.clone().pow(3))
}

/// Pair integral `4:l:l` (psi = c^4; gradings l x l), over common sqrt(B) w_ij.
///
/// P = -kappa*(12*d*kappa*ti^3 + 27*d*kappa*ti^2*tj + 18*d*kappa*ti*tj^2 + 3*d*kappa*tj^3 - 16*d*ti^3 + 18*d*ti*tj^2 + 2*d*tj^3 + 30*kappa^3*ti^3 + 90*kappa^3*ti^2*tj + 90*kappa^3*ti*tj^2 + 30*kappa^3*tj^3 - 96*kappa^2*ti^3 - 216*kappa^2*ti^2*tj - 144*kappa^2*ti*tj^2 - 24*kappa^2*tj^3 + 96*kappa*ti^3 + 54*kappa*ti^2*tj - 45*kappa*ti*tj^2 - 3*kappa*tj^3 - 32*ti^3 + 144*ti^2*tj - 36*ti*tj^2 - 2*tj^3)/(256*ti*tj*(ti + tj)^4)
pub fn pair_c4_l_l<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(2)
            * (T::int(8) * d.clone() * ti.clone().pow(3)
                - T::int(9) * d.clone() * ti.clone() * tj.clone().pow(2)
                - d.clone() * tj.clone().pow(3)
                + T::int(16) * ti.clone().pow(3)
                - T::int(72) * tj.clone() * ti.clone().pow(2)
                + T::int(18) * ti.clone() * tj.clone().pow(2)
                + tj.clone().pow(3))
            * kappa.clone()
        + T::int(-3)
            * s.clone()
            * (T::int(4) * d.clone() * ti.clone().pow(2)
                + T::int(5) * d.clone() * ti.clone() * tj.clone()
                + d.clone() * tj.clone().pow(2)
                + T::int(32) * ti.clone().pow(2)
                - T::int(14) * ti.clone() * tj.clone()
                - tj.clone().pow(2))
            * kappa.clone().pow(2)
        + T::int(24) * s.clone().pow(2) * (T::int(4) * ti.clone() + tj.clone()) * kappa.clone().pow(3)
        + T::int(-30) * s.clone().pow(3) * kappa.clone().pow(4);
    num / (T::int(256) * ti.clone() * tj.clone() * s.clone().pow(4))
}
