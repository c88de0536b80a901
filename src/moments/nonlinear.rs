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
//! was evaluated symbolically in d (docs/derivations/beyond_sonine.py) and transcribed by
//! docs/derivations/to_rust.py into the generated `pair_integrals.rs`. The lambda_i^2 term is the i-i pair at theta_j = theta_i,
//! kappa_ii = (1 + alpha_ii)/2; the lambda_i lambda_j term is the i-j pair. In the Appendix's variables,
//! t = theta_i/theta_j and k = kappa (1 + t), the cooling-rate term reads
//!   zeta_ij^(2) = -(3/(128 d)) common w_ij kappa t^{3/2} theta_j^{-1/2} (1 + t)^{-7/2} (3k - 8t + 2),
//!   zeta_ii^(2) = (9/(2048 sqrt(2) d)) common w_ii (1 - alpha_ii^2) theta_i^{-1/2}  (= (9/4096) of the
//!   self part of zeta_i0, the single-gas 9 a_2^2/1024 of Brilliantov & Poeschel 2006).
//! Verified identically against the exact engine (tests/nonlinear.rs).

use num_dual::DualNum;
use serde::Serialize;

pub use super::pair_integrals::{pair_c2_l_l, pair_c4_l_l};
use super::ring::{Lift, Pair, PairPoly, Parts, RingParameters, Scalar};
use super::{Coefficients, closed};
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;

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

/// The quadratic closed forms of one mixture: the theta-independent polynomial coefficients of the pair
/// integrals (functions of kappa_ij and d only) computed once, for species i = 0, 1 and the self (i-i) and
/// cross (i-j) pairs. Constants of type T (`f64`, or `Exact` for the identity checks).
#[derive(Debug, Clone, PartialEq)]
pub struct QuadraticForms<T> {
    dimension: usize,
    weight: [[T; 2]; 2],
    /// [species][0 = self, 1 = cross]: psi = c^2 and c^4, gradings lambda_i x lambda_j.
    c2: [[PairPoly<T>; 2]; 2],
    c4: [[PairPoly<T>; 2]; 2],
}

impl<T: Scalar> QuadraticForms<T> {
    pub fn new(p: &RingParameters<T>) -> Self {
        let d = T::int(p.dimension as i64);
        let k = &p.kappa;
        let table = |f: fn(&T, &T) -> PairPoly<T>| [0, 1].map(|i| [f(&k[i][i], &d), f(&k[i][1 - i], &d)]);
        QuadraticForms {
            dimension: p.dimension,
            weight: p.weight.clone(),
            c2: table(pair_c2_l_l),
            c4: table(pair_c4_l_l),
        }
    }

    /// The quadratic terms of species i at temperatures theta = (theta_1, theta_2), of type V (a dual
    /// number, or `Exact`).
    pub fn parts<V: Lift<T>>(&self, theta: &[V; 2], i: usize) -> QuadraticParts<V> {
        let j = 1 - i;
        let sp = Pair::self_pair(theta[i].clone());
        let cp = Pair::new(theta[i].clone(), theta[j].clone());
        let (ws, wc) = (self.weight[i][i].clone(), self.weight[i][j].clone());
        // zeta_i* = -(2/d) theta_i sum_j int c^2 J*_ij (eq. zetaired)
        let fz = theta[i].clone() * T::ratio(-2, self.dimension as i64);
        let zero = || V::int(0);
        let (c2, c4) = (&self.c2[i], &self.c4[i]);
        QuadraticParts {
            zeta_self_sq: Parts { self_part: fz.clone() * (c2[0].eval(&sp) * ws.clone()), cross_part: zero() },
            zeta_self_other: Parts { self_part: zero(), cross_part: fz * (c2[1].eval(&cp) * wc.clone()) },
            sigma_self_sq: Parts { self_part: c4[0].eval(&sp) * ws, cross_part: zero() },
            sigma_self_other: Parts { self_part: zero(), cross_part: c4[1].eval(&cp) * wc },
        }
    }
}

/// The quadratic terms of species i at temperatures theta (one-off: builds the [`QuadraticForms`]).
pub fn quadratic_parts<T: Scalar, V: Lift<T>>(p: &RingParameters<T>, theta: &[V; 2], i: usize) -> QuadraticParts<V> {
    QuadraticForms::new(p).parts(theta, i)
}

/// The four quadratic coefficients of species i (j the other species).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct QuadraticCoefficients<D> {
    pub zeta_self_sq: D,
    pub zeta_self_other: D,
    pub sigma_self_sq: D,
    pub sigma_self_other: D,
}

/// zeta_i* and Sigma_i of both species.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NonlinearMoments<D> {
    pub zeta: [D; 2],
    pub sigma: [D; 2],
}

/// The non-linear first-Sonine closure of one mixture: build once per model ([`Nonlinear::new`]), evaluate
/// at every state. This is what the steady solver and the ODE call.
#[derive(Debug, Clone, PartialEq)]
pub struct Nonlinear {
    pub params: CollisionParameters,
    forms: QuadraticForms<f64>,
}

impl Nonlinear {
    pub fn new(p: &CollisionParameters) -> Self {
        Nonlinear { params: *p, forms: QuadraticForms::new(&RingParameters::from_collision(p)) }
    }

    /// The quadratic coefficients of both species at (theta_1, theta_2).
    pub fn quadratic_coefficients_at_theta<D: DualNum<Primitive = f64> + Copy>(
        &self,
        theta: [D; 2],
    ) -> [QuadraticCoefficients<D>; 2] {
        let species = |i: usize| {
            let q = self.forms.parts(&theta, i);
            let v = |x: &Parts<D>| x.value(theta[i], theta[1 - i], self.params.prefactor);
            QuadraticCoefficients {
                zeta_self_sq: v(&q.zeta_self_sq),
                zeta_self_other: v(&q.zeta_self_other),
                sigma_self_sq: v(&q.sigma_self_sq),
                sigma_self_other: v(&q.sigma_self_other),
            }
        };
        [species(0), species(1)]
    }

    /// The full (not linearised) zeta_i*, Sigma_i of the first Sonine distributions (eq. 23) at
    /// (chi_1, lambda_1, lambda_2), from closed forms only: Appendix A (`closed.rs`, audited form) for the
    /// linear terms, the quadratic forms for the rest. Generic over dual numbers.
    pub fn moments<D: DualNum<Primitive = f64> + Copy>(&self, chi1: D, lambda: [D; 2]) -> NonlinearMoments<D> {
        let p = &self.params;
        let theta = closed::thetas(p, chi1);
        let lin = closed::at_theta(p, theta);
        self.moments_at_theta(&lin, theta, lambda)
    }

    /// [`Nonlinear::moments`] at (theta_1, theta_2) with the Appendix A coefficients `lin` already evaluated
    /// there (the kinetics core evaluates them once per state for every closure).
    pub fn moments_at_theta<D: DualNum<Primitive = f64> + Copy>(
        &self,
        lin: &Coefficients<D>,
        theta: [D; 2],
        lambda: [D; 2],
    ) -> NonlinearMoments<D> {
        let quad = self.quadratic_coefficients_at_theta(theta);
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
}

/// The quadratic coefficients of both species at temperature ratio chi_1 (chi_2 = (1 - x1 chi1)/x2); one-off.
pub fn quadratic_coefficients<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
) -> [QuadraticCoefficients<D>; 2] {
    Nonlinear::new(p).quadratic_coefficients_at_theta(closed::thetas(p, chi1))
}

/// [`Nonlinear::moments`], one-off (builds the closure each call; solvers keep a [`Nonlinear`]).
pub fn moments<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
    lambda: [D; 2],
) -> NonlinearMoments<D> {
    Nonlinear::new(p).moments(chi1, lambda)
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
