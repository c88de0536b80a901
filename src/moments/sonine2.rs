//! The second Sonine approximation: the distributions of eq. (23) [eq:23] with the third Sonine polynomial
//! added,
//!
//!   phi_i = phi_M,i [1 + (lambda_i/4) S(theta_i c^2) + a3_i S3(theta_i c^2)],
//!   S3(x) = L_3^{(d/2-1)}(x) = -x^3/6 + (d+4)/4 x^2 - (d+2)(d+4)/8 x + d(d+2)(d+4)/48,
//!
//! (Sonine convention of Brilliantov & Poeschel, *Kinetic Theory of Granular Gases* (2004), and Santos &
//! Montanero, Granular Matter 11, 157 (2009); lambda_i = 2 a2_i). S3 is orthogonal to 1, c^2, c^4 under
//! phi_M,i, so T_i (eq. [tempi]) and lambda_i (eq. (26) [eq:26]) keep their meaning, and
//! <c^6>_i = d(d+2)(d+4)/(8 theta_i^3) (1 + 3 lambda_i/2 - a3_i).
//!
//! Order kept: first order in (lambda_i, a3_i, lambda_j, a3_j) for zeta_i* (eq. [zetaired]), Sigma_i (eq. (29)
//! [eq:29]) and the sixth-degree moment Sigma6_i = sum_j int c^6 J*_ij (the "linear" second Sonine
//! approximation of Santos & Montanero 2009 and of Brilliantov & Poeschel, EPL 74, 424 (2006)). Reason:
//! a3 is of the same order as a2 (Brilliantov & Poeschel 2006), so the a2^2 terms are of the order of the
//! a2 a3 and a3^2 terms; keeping a2^2 alone would be an inconsistent truncation, and the non-linear first
//! Sonine closure (`nonlinear.rs`) already measures what the a2^2 terms do.
//!
//!   zeta_i*  = [Appendix A: eq. (31)]   + zeta_ii^(3) a3_i + zeta_ij^(3) a3_j,
//!   Sigma_i  = [Appendix A: eq. (31.1)] + Sigma_ii^(3) a3_i + Sigma_ij^(3) a3_j,
//!   Sigma6_i = Sigma6_i0 + Sigma6_ii lambda_i + Sigma6_ij lambda_j + Sigma6_ii^(3) a3_i + Sigma6_ij^(3) a3_j.
//!
//! Every new coefficient is common (self_part sqrt(theta_i/2) + cross_part sqrt(B_ij)) with the parts
//! w_ij P(theta_i, theta_j, kappa_ij, d) of the pair integrals below (docs/exact.md, eq. (E); self pair at
//! theta_j = theta_i, kappa_ii = (1 + alpha_ii)/2, both gradings summed), derived symbolically in d
//! (docs/derivations/beyond_sonine.py) and verified identically against the exact engine
//! `moments::exact::sixth` (tests/sonine2.rs). Pair-integral names: psi = c^2, c^4, c^6 and the gradings of
//! species i and j, "m" the Maxwellian factor, "l" the (lambda/4) S factor, "a3" the a3 S3 factor.
//!
//! The moment equation of degree six, eq. (16) [eq:16] times c^6 integrated with eqs. (29.1) [eq:29.1] and
//! (29.2) [eq:29.2], is [`sixth_degree_residual`].

use num_dual::DualNum;
use serde::Serialize;

use super::ring::{Pair, Parts, RingParameters, Scalar};
use super::{Form, closed};
use crate::error::{Error, Result};
use crate::model::CollisionParameters;

/// The second-Sonine terms of species i beyond Appendix A, in surd form.
#[derive(Debug, Clone, PartialEq)]
pub struct Sonine2Parts<T> {
    pub zeta_a3_self: Parts<T>,
    pub zeta_a3_other: Parts<T>,
    pub sigma_a3_self: Parts<T>,
    pub sigma_a3_other: Parts<T>,
    pub sixth0: Parts<T>,
    pub sixth_lambda_self: Parts<T>,
    pub sixth_lambda_other: Parts<T>,
    pub sixth_a3_self: Parts<T>,
    pub sixth_a3_other: Parts<T>,
}

/// The second-Sonine terms of species i at temperatures theta, over any [`Scalar`].
pub fn parts<T: Scalar>(p: &RingParameters<T>, theta: &[T; 2], i: usize) -> Sonine2Parts<T> {
    let j = 1 - i;
    let sp = p.pair(theta, i, i);
    let sp = Pair { tj: sp.ti.clone(), ..sp };
    let cp = p.pair(theta, i, j);
    let (ws, wc) = (p.weight[i][i].clone(), p.weight[i][j].clone());
    let fz = T::ratio(-2, p.dimension as i64) * theta[i].clone();
    let zero = || T::int(0);
    // self pair: both particles carry the same coefficients, so the two single gradings add
    let own = |f: &T, a: fn(&Pair<T>) -> T, b: fn(&Pair<T>) -> T| Parts {
        self_part: f.clone() * ws.clone() * (a(&sp) + b(&sp)),
        cross_part: f.clone() * wc.clone() * a(&cp),
    };
    let other = |f: &T, b: fn(&Pair<T>) -> T| Parts { self_part: zero(), cross_part: f.clone() * wc.clone() * b(&cp) };
    let one = T::int(1);
    Sonine2Parts {
        zeta_a3_self: own(&fz, pair_c2_a3_m, pair_c2_m_a3),
        zeta_a3_other: other(&fz, pair_c2_m_a3),
        sigma_a3_self: own(&one, pair_c4_a3_m, pair_c4_m_a3),
        sigma_a3_other: other(&one, pair_c4_m_a3),
        sixth0: Parts { self_part: ws.clone() * pair_c6_m_m(&sp), cross_part: wc.clone() * pair_c6_m_m(&cp) },
        sixth_lambda_self: own(&one, pair_c6_l_m, pair_c6_m_l),
        sixth_lambda_other: other(&one, pair_c6_m_l),
        sixth_a3_self: own(&one, pair_c6_a3_m, pair_c6_m_a3),
        sixth_a3_other: other(&one, pair_c6_m_a3),
    }
}

/// The nine second-Sonine coefficients of species i (j the other species).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Sonine2Coefficients<D> {
    pub zeta_a3_self: D,
    pub zeta_a3_other: D,
    pub sigma_a3_self: D,
    pub sigma_a3_other: D,
    pub sixth0: D,
    pub sixth_lambda_self: D,
    pub sixth_lambda_other: D,
    pub sixth_a3_self: D,
    pub sixth_a3_other: D,
}

/// The coefficients of both species at temperature ratio chi_1.
pub fn coefficients<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
) -> [Sonine2Coefficients<D>; 2] {
    coefficients_at_theta(p, closed::thetas(p, chi1))
}

/// The coefficients of both species at (theta_1, theta_2).
pub fn coefficients_at_theta<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    theta: [D; 2],
) -> [Sonine2Coefficients<D>; 2] {
    let rp = RingParameters::<D>::from_collision(p);
    let species = |i: usize| {
        let q = parts(&rp, &theta, i);
        let v = |x: &Parts<D>| x.value(theta[i], theta[1 - i], p.prefactor);
        Sonine2Coefficients {
            zeta_a3_self: v(&q.zeta_a3_self),
            zeta_a3_other: v(&q.zeta_a3_other),
            sigma_a3_self: v(&q.sigma_a3_self),
            sigma_a3_other: v(&q.sigma_a3_other),
            sixth0: v(&q.sixth0),
            sixth_lambda_self: v(&q.sixth_lambda_self),
            sixth_lambda_other: v(&q.sixth_lambda_other),
            sixth_a3_self: v(&q.sixth_a3_self),
            sixth_a3_other: v(&q.sixth_a3_other),
        }
    };
    [species(0), species(1)]
}

/// zeta_i*, Sigma_i and Sigma6_i of both species.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sonine2Moments<D> {
    pub zeta: [D; 2],
    pub sigma: [D; 2],
    pub sixth: [D; 2],
}

/// The moments of the second-Sonine distributions at (chi_1, lambda, a3), first order in (lambda, a3),
/// from closed forms only (Appendix A in its audited form for the first-Sonine terms). Generic over dual
/// numbers.
pub fn moments<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
    lambda: [D; 2],
    a3: [D; 2],
) -> Sonine2Moments<D> {
    let theta = closed::thetas(p, chi1);
    let lin = closed::coefficients_at_theta(p, theta, Form::Audited);
    let c = coefficients_at_theta(p, theta);
    let mut m = Sonine2Moments { zeta: [D::zero(); 2], sigma: [D::zero(); 2], sixth: [D::zero(); 2] };
    for i in 0..2 {
        let j = 1 - i;
        let q = &c[i];
        m.zeta[i] = lin.zeta(i, lambda) + q.zeta_a3_self * a3[i] + q.zeta_a3_other * a3[j];
        m.sigma[i] = lin.sigma(i, lambda) + q.sigma_a3_self * a3[i] + q.sigma_a3_other * a3[j];
        m.sixth[i] = q.sixth0
            + q.sixth_lambda_self * lambda[i]
            + q.sixth_lambda_other * lambda[j]
            + q.sixth_a3_self * a3[i]
            + q.sixth_a3_other * a3[j];
    }
    m
}

/// [`moments`] in f64 with the input checked (`Error::field("chi1" | "lambda" | "a3", ..)`).
pub fn try_moments(p: &CollisionParameters, chi1: f64, lambda: [f64; 2], a3: [f64; 2]) -> Result<Sonine2Moments<f64>> {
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
    if !(a3[0].is_finite() && a3[1].is_finite()) {
        return Err(Error::field("a3", format!("must be finite, got {a3:?}")));
    }
    Ok(moments(p, chi1, lambda, a3))
}

/// <c^4>_i = d(d+2)/(4 theta_i^2) (1 + lambda_i/2) (eq. (26) [eq:26]; unchanged by a3_i).
pub fn fourth_velocity_moment<D: DualNum<Primitive = f64> + Copy>(d: usize, theta_i: D, lambda_i: D) -> D {
    let d = d as f64;
    (lambda_i * 0.5 + 1.0) * (d * (d + 2.0) / 4.0) / (theta_i * theta_i)
}

/// <c^6>_i = d(d+2)(d+4)/(8 theta_i^3) (1 + 3 lambda_i/2 - a3_i) for the second-Sonine distribution.
pub fn sixth_velocity_moment<D: DualNum<Primitive = f64> + Copy>(d: usize, theta_i: D, lambda_i: D, a3_i: D) -> D {
    let d = d as f64;
    (lambda_i * 1.5 - a3_i + 1.0) * (d * (d + 2.0) * (d + 4.0) / 8.0) / (theta_i * theta_i * theta_i)
}

/// The sixth-degree moment equation of species i: eq. (16) [eq:16] multiplied by c^6 and integrated, with
/// eqs. (29.1) [eq:29.1] (p = 3) and (29.2) [eq:29.2] (p = 3),
///
///   Lambda* [-3 <c^6>_i + (3/2) xi* d<c^6>_i/dxi*] + 6 gamma_i <c^6>_i - (3/2)(d+4) n_i <c^4>_i = Sigma6_i,
///
/// gamma_i = omega* xi*^{1/3}/M_i^beta (drag), n_i = xi*/M_i^lambda (noise), Lambda* of eq. (18) [eq:18]
/// (zero in the steady state; chi zeta* in the undriven single gas). Returns left side minus right side,
/// divided by <c^6>_M,i = d(d+2)(d+4)/(8 theta_i^3), so that it is O(1) like eq. (28) [eq:28].
/// `xi_d_c6` is xi* d<c^6>_i/dxi* (zero in steady states).
#[allow(clippy::too_many_arguments)]
pub fn sixth_degree_residual<D: DualNum<Primitive = f64> + Copy>(
    d: usize,
    theta_i: D,
    lambda_i: D,
    a3_i: D,
    big_lambda: D,
    xi_d_c6: D,
    drag_i: D,
    noise_i: D,
    sixth_i: D,
) -> D {
    let c6 = sixth_velocity_moment(d, theta_i, lambda_i, a3_i);
    let c4 = fourth_velocity_moment(d, theta_i, lambda_i);
    let df = d as f64;
    let c6_maxwell = (theta_i * theta_i * theta_i).recip() * (df * (df + 2.0) * (df + 4.0) / 8.0);
    let lhs = big_lambda * (c6 * -3.0 + xi_d_c6 * 1.5) + drag_i * c6 * 6.0 - noise_i * c4 * (1.5 * (df + 4.0));
    (lhs - sixth_i) / c6_maxwell
}

// The pair integrals below are transcribed from docs/derivations/beyond_sonine.json by
// docs/derivations/to_rust.py (s = ti + tj), each over common sqrt(B_ij) w_ij.

/// Pair integral `2:a3:1` (psi = c^2; gradings a3 x 1), over common sqrt(B) w_ij.
///
/// P = kappa*tj*(kappa*ti + kappa*tj - 4*ti - 2*tj)/(16*ti^2*(ti + tj)^2)
pub fn pair_c2_a3_m<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, .. } = v.clone();
    let num = T::int(0)
        + T::int(-2) * tj.clone() * (T::int(2) * ti.clone() + tj.clone()) * kappa.clone()
        + s.clone() * tj.clone() * kappa.clone().pow(2);
    num / (T::int(16) * s.clone().pow(2) * ti.clone().pow(2))
}

/// Pair integral `2:1:a3` (psi = c^2; gradings 1 x a3), over common sqrt(B) w_ij.
///
/// P = kappa*ti*(kappa*ti + kappa*tj + 2*tj)/(16*tj^2*(ti + tj)^2)
pub fn pair_c2_m_a3<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, .. } = v.clone();
    let num =
        T::int(0) + T::int(2) * ti.clone() * tj.clone() * kappa.clone() + s.clone() * ti.clone() * kappa.clone().pow(2);
    num / (T::int(16) * s.clone().pow(2) * tj.clone().pow(2))
}

/// Pair integral `4:a3:1` (psi = c^4; gradings a3 x 1), over common sqrt(B) w_ij.
///
/// P = -kappa*(6*d*kappa*ti^3 + 17*d*kappa*ti^2*tj + 16*d*kappa*ti*tj^2 + 5*d*kappa*tj^3 - 16*d*ti^3 - 40*d*ti^2*tj - 34*d*ti*tj^2 - 10*d*tj^3 + 10*kappa^3*ti^3 + 30*kappa^3*ti^2*tj + 30*kappa^3*ti*tj^2 + 10*kappa^3*tj^3 - 48*kappa^2*ti^3 - 136*kappa^2*ti^2*tj - 128*kappa^2*ti*tj^2 - 40*kappa^2*tj^3 + 84*kappa*ti^3 + 214*kappa*ti^2*tj + 185*kappa*ti*tj^2 + 55*kappa*tj^3 - 64*ti^3 - 128*ti^2*tj - 104*ti*tj^2 - 30*tj^3)/(16*ti^3*(ti + tj)^3)
pub fn pair_c4_a3_m<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(2)
            * (T::int(8) * d.clone() * ti.clone().pow(3)
                + T::int(20) * d.clone() * tj.clone() * ti.clone().pow(2)
                + T::int(17) * d.clone() * ti.clone() * tj.clone().pow(2)
                + T::int(5) * d.clone() * tj.clone().pow(3)
                + T::int(32) * ti.clone().pow(3)
                + T::int(64) * tj.clone() * ti.clone().pow(2)
                + T::int(52) * ti.clone() * tj.clone().pow(2)
                + T::int(15) * tj.clone().pow(3))
            * kappa.clone()
        + -(s.clone()
            * (T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(11) * d.clone() * ti.clone() * tj.clone()
                + T::int(5) * d.clone() * tj.clone().pow(2)
                + T::int(84) * ti.clone().pow(2)
                + T::int(130) * ti.clone() * tj.clone()
                + T::int(55) * tj.clone().pow(2)))
            * kappa.clone().pow(2)
        + T::int(8) * s.clone().pow(2) * (T::int(6) * ti.clone() + T::int(5) * tj.clone()) * kappa.clone().pow(3)
        + T::int(-10) * s.clone().pow(3) * kappa.clone().pow(4);
    num / (T::int(16) * s.clone().pow(3) * ti.clone().pow(3))
}

/// Pair integral `4:1:a3` (psi = c^4; gradings 1 x a3), over common sqrt(B) w_ij.
///
/// P = kappa*(d*kappa*ti^2*tj + 2*d*kappa*ti*tj^2 + d*kappa*tj^3 + 2*d*ti*tj^2 + 2*d*tj^3 - 10*kappa^3*ti^3 - 30*kappa^3*ti^2*tj - 30*kappa^3*ti*tj^2 - 10*kappa^3*tj^3 - 8*kappa^2*ti^2*tj - 16*kappa^2*ti*tj^2 - 8*kappa^2*tj^3 + 2*kappa*ti^2*tj - 5*kappa*ti*tj^2 - 7*kappa*tj^3 + 4*ti*tj^2 - 6*tj^3)/(16*tj^3*(ti + tj)^3)
pub fn pair_c4_m_a3<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(2)
            * tj.clone().pow(2)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(2) * ti.clone() - T::int(3) * tj.clone())
            * kappa.clone()
        + s.clone()
            * tj.clone()
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(2) * ti.clone() - T::int(7) * tj.clone())
            * kappa.clone().pow(2)
        + T::int(-8) * tj.clone() * s.clone().pow(2) * kappa.clone().pow(3)
        + T::int(-10) * s.clone().pow(3) * kappa.clone().pow(4);
    num / (T::int(16) * s.clone().pow(3) * tj.clone().pow(3))
}

/// Pair integral `6:1:1` (psi = c^6; gradings 1 x 1), over common sqrt(B) w_ij.
///
/// P = 3*kappa*(kappa*ti + kappa*tj - 2*tj)*(d^2*ti^2*tj^2 + 2*d^2*ti*tj^3 + d^2*tj^4 + 4*d*kappa^2*ti^3*tj + 12*d*kappa^2*ti^2*tj^2 + 12*d*kappa^2*ti*tj^3 + 4*d*kappa^2*tj^4 - 8*d*kappa*ti^2*tj^2 - 16*d*kappa*ti*tj^3 - 8*d*kappa*tj^4 + 6*d*ti^2*tj^2 + 14*d*ti*tj^3 + 8*d*tj^4 + 8*kappa^4*ti^4 + 32*kappa^4*ti^3*tj + 48*kappa^4*ti^2*tj^2 + 32*kappa^4*ti*tj^3 + 8*kappa^4*tj^4 - 32*kappa^3*ti^3*tj - 96*kappa^3*ti^2*tj^2 - 96*kappa^3*ti*tj^3 - 32*kappa^3*tj^4 + 16*kappa^2*ti^3*tj + 84*kappa^2*ti^2*tj^2 + 120*kappa^2*ti*tj^3 + 52*kappa^2*tj^4 - 32*kappa*ti^2*tj^2 - 72*kappa*ti*tj^3 - 40*kappa*tj^4 + 8*ti^2*tj^2 + 24*ti*tj^3 + 15*tj^4)/(4*ti^4*tj^4*(ti + tj))
pub fn pair_c6_m_m<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(-6)
            * tj.clone().pow(3)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(14) * d.clone() * ti.clone() * tj.clone()
                + T::int(8) * d.clone() * tj.clone().pow(2)
                + T::int(8) * ti.clone().pow(2)
                + T::int(24) * ti.clone() * tj.clone()
                + T::int(15) * tj.clone().pow(2))
            * kappa.clone()
        + T::int(3)
            * s.clone()
            * tj.clone().pow(2)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(30) * d.clone() * ti.clone() * tj.clone()
                + T::int(24) * d.clone() * tj.clone().pow(2)
                + T::int(8) * ti.clone().pow(2)
                + T::int(88) * ti.clone() * tj.clone()
                + T::int(95) * tj.clone().pow(2))
            * kappa.clone().pow(2)
        + T::int(-48)
            * s.clone().pow(2)
            * tj.clone().pow(2)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(4) * ti.clone() + T::int(9) * tj.clone())
            * kappa.clone().pow(3)
        + T::int(12)
            * tj.clone()
            * s.clone().pow(3)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(4) * ti.clone() + T::int(29) * tj.clone())
            * kappa.clone().pow(4)
        + T::int(-144) * tj.clone() * s.clone().pow(4) * kappa.clone().pow(5)
        + T::int(24) * s.clone().pow(5) * kappa.clone().pow(6);
    num / (T::int(4) * s.clone() * ti.clone().pow(4) * tj.clone().pow(4))
}

/// Pair integral `6:l:1` (psi = c^6; gradings l x 1), over common sqrt(B) w_ij.
///
/// P = 3*kappa*(8*d^2*kappa*ti^5 + 64*d^2*kappa*ti^4*tj + 179*d^2*kappa*ti^3*tj^2 + 233*d^2*kappa*ti^2*tj^3 + 145*d^2*kappa*ti*tj^4 + 35*d^2*kappa*tj^5 - 48*d^2*ti^4*tj - 216*d^2*ti^3*tj^2 - 358*d^2*ti^2*tj^3 - 260*d^2*ti*tj^4 - 70*d^2*tj^5 + 80*d*kappa^3*ti^5 + 460*d*kappa^3*ti^4*tj + 1040*d*kappa^3*ti^3*tj^2 + 1160*d*kappa^3*ti^2*tj^3 + 640*d*kappa^3*ti*tj^4 + 140*d*kappa^3*tj^5 - 128*d*kappa^2*ti^5 - 1024*d*kappa^2*ti^4*tj - 2864*d*kappa^2*ti^3*tj^2 - 3728*d*kappa^2*ti^2*tj^3 - 2320*d*kappa^2*ti*tj^4 - 560*d*kappa^2*tj^5 + 48*d*kappa*ti^5 + 816*d*kappa*ti^4*tj + 3018*d*kappa*ti^3*tj^2 + 4620*d*kappa*ti^2*tj^3 + 3210*d*kappa*ti*tj^4 + 840*d*kappa*tj^5 - 288*d*ti^4*tj - 1488*d*ti^3*tj^2 - 2660*d*ti^2*tj^3 - 2020*d*ti*tj^4 - 560*d*tj^5 + 280*kappa^5*ti^5 + 1400*kappa^5*ti^4*tj + 2800*kappa^5*ti^3*tj^2 + 2800*kappa^5*ti^2*tj^3 + 1400*kappa^5*ti*tj^4 + 280*kappa^5*tj^5 - 960*kappa^4*ti^5 - 5520*kappa^4*ti^4*tj - 12480*kappa^4*ti^3*tj^2 - 13920*kappa^4*ti^2*tj^3 - 7680*kappa^4*ti*tj^4 - 1680*kappa^4*tj^5 + 1120*kappa^3*ti^5 + 8240*kappa^3*ti^4*tj + 22060*kappa^3*ti^3*tj^2 + 27940*kappa^3*ti^2*tj^3 + 17060*kappa^3*ti*tj^4 + 4060*kappa^3*tj^5 - 512*kappa^2*ti^5 - 6016*kappa^2*ti^4*tj - 20096*kappa^2*ti^3*tj^2 - 29232*kappa^2*ti^2*tj^3 - 19680*kappa^2*ti*tj^4 - 5040*kappa^2*tj^5 + 64*kappa*ti^5 + 2240*kappa*ti^4*tj + 9928*kappa*ti^3*tj^2 + 16672*kappa*ti^2*tj^3 + 12245*kappa*ti*tj^4 + 3325*kappa*tj^5 - 384*ti^4*tj - 2496*ti^3*tj^2 - 4752*ti^2*tj^3 - 3720*ti*tj^4 - 1050*tj^5)/(64*ti^4*tj^2*(ti + tj)^3)
pub fn pair_c6_l_m<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(-6)
            * tj.clone()
            * (T::int(24) * d.clone().pow(2) * ti.clone().pow(4)
                + T::int(108) * tj.clone() * d.clone().pow(2) * ti.clone().pow(3)
                + T::int(179) * d.clone().pow(2) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(130) * ti.clone() * d.clone().pow(2) * tj.clone().pow(3)
                + T::int(35) * d.clone().pow(2) * tj.clone().pow(4)
                + T::int(144) * d.clone() * ti.clone().pow(4)
                + T::int(744) * d.clone() * tj.clone() * ti.clone().pow(3)
                + T::int(1330) * d.clone() * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(1010) * d.clone() * ti.clone() * tj.clone().pow(3)
                + T::int(280) * d.clone() * tj.clone().pow(4)
                + T::int(192) * ti.clone().pow(4)
                + T::int(1248) * tj.clone() * ti.clone().pow(3)
                + T::int(2376) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(1860) * ti.clone() * tj.clone().pow(3)
                + T::int(525) * tj.clone().pow(4))
            * kappa.clone()
        + T::int(3)
            * s.clone()
            * (T::int(8) * d.clone().pow(2) * ti.clone().pow(4)
                + T::int(56) * tj.clone() * d.clone().pow(2) * ti.clone().pow(3)
                + T::int(123) * d.clone().pow(2) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(110) * ti.clone() * d.clone().pow(2) * tj.clone().pow(3)
                + T::int(35) * d.clone().pow(2) * tj.clone().pow(4)
                + T::int(48) * d.clone() * ti.clone().pow(4)
                + T::int(768) * d.clone() * tj.clone() * ti.clone().pow(3)
                + T::int(2250) * d.clone() * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(2370) * d.clone() * ti.clone() * tj.clone().pow(3)
                + T::int(840) * d.clone() * tj.clone().pow(4)
                + T::int(64) * ti.clone().pow(4)
                + T::int(2176) * tj.clone() * ti.clone().pow(3)
                + T::int(7752) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(8920) * ti.clone() * tj.clone().pow(3)
                + T::int(3325) * tj.clone().pow(4))
            * kappa.clone().pow(2)
        + T::int(-48)
            * s.clone().pow(2)
            * (T::int(8) * d.clone() * ti.clone().pow(3)
                + T::int(48) * d.clone() * tj.clone() * ti.clone().pow(2)
                + T::int(75) * d.clone() * ti.clone() * tj.clone().pow(2)
                + T::int(35) * d.clone() * tj.clone().pow(3)
                + T::int(32) * ti.clone().pow(3)
                + T::int(312) * tj.clone() * ti.clone().pow(2)
                + T::int(600) * ti.clone() * tj.clone().pow(2)
                + T::int(315) * tj.clone().pow(3))
            * kappa.clone().pow(3)
        + T::int(60)
            * s.clone().pow(3)
            * (T::int(4) * d.clone() * ti.clone().pow(2)
                + T::int(11) * d.clone() * ti.clone() * tj.clone()
                + T::int(7) * d.clone() * tj.clone().pow(2)
                + T::int(56) * ti.clone().pow(2)
                + T::int(244) * ti.clone() * tj.clone()
                + T::int(203) * tj.clone().pow(2))
            * kappa.clone().pow(4)
        + T::int(-720) * s.clone().pow(4) * (T::int(4) * ti.clone() + T::int(7) * tj.clone()) * kappa.clone().pow(5)
        + T::int(840) * s.clone().pow(5) * kappa.clone().pow(6);
    num / (T::int(64) * s.clone().pow(3) * ti.clone().pow(4) * tj.clone().pow(2))
}

/// Pair integral `6:1:l` (psi = c^6; gradings 1 x l), over common sqrt(B) w_ij.
///
/// P = 3*kappa*(3*d^2*kappa*ti^3*tj^2 + 9*d^2*kappa*ti^2*tj^3 + 9*d^2*kappa*ti*tj^4 + 3*d^2*kappa*tj^5 + 2*d^2*ti^2*tj^3 + 4*d^2*ti*tj^4 + 2*d^2*tj^5 + 60*d*kappa^3*ti^4*tj + 240*d*kappa^3*ti^3*tj^2 + 360*d*kappa^3*ti^2*tj^3 + 240*d*kappa^3*ti*tj^4 + 60*d*kappa^3*tj^5 - 48*d*kappa^2*ti^3*tj^2 - 144*d*kappa^2*ti^2*tj^3 - 144*d*kappa^2*ti*tj^4 - 48*d*kappa^2*tj^5 + 18*d*kappa*ti^3*tj^2 + 36*d*kappa*ti^2*tj^3 + 18*d*kappa*ti*tj^4 + 12*d*ti^2*tj^3 + 12*d*ti*tj^4 + 280*kappa^5*ti^5 + 1400*kappa^5*ti^4*tj + 2800*kappa^5*ti^3*tj^2 + 2800*kappa^5*ti^2*tj^3 + 1400*kappa^5*ti*tj^4 + 280*kappa^5*tj^5 - 720*kappa^4*ti^4*tj - 2880*kappa^4*ti^3*tj^2 - 4320*kappa^4*ti^2*tj^3 - 2880*kappa^4*ti*tj^4 - 720*kappa^4*tj^5 + 240*kappa^3*ti^4*tj + 1260*kappa^3*ti^3*tj^2 + 2340*kappa^3*ti^2*tj^3 + 1860*kappa^3*ti*tj^4 + 540*kappa^3*tj^5 - 192*kappa^2*ti^3*tj^2 - 496*kappa^2*ti^2*tj^3 - 416*kappa^2*ti*tj^4 - 112*kappa^2*tj^5 + 24*kappa*ti^3*tj^2 - 27*kappa*ti*tj^4 - 3*kappa*tj^5 + 16*ti^2*tj^3 - 16*ti*tj^4 - 2*tj^5)/(64*ti^2*tj^4*(ti + tj)^3)
pub fn pair_c6_m_l<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(6)
            * tj.clone().pow(3)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone() * tj.clone()
                + T::int(8) * ti.clone().pow(2)
                - T::int(8) * ti.clone() * tj.clone()
                - tj.clone().pow(2))
            * kappa.clone()
        + T::int(9)
            * s.clone()
            * tj.clone().pow(2)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone() * tj.clone()
                + T::int(8) * ti.clone().pow(2)
                - T::int(8) * ti.clone() * tj.clone()
                - tj.clone().pow(2))
            * kappa.clone().pow(2)
        + T::int(-48)
            * s.clone().pow(2)
            * tj.clone().pow(2)
            * (T::int(3) * d.clone() * ti.clone()
                + T::int(3) * d.clone() * tj.clone()
                + T::int(12) * ti.clone()
                + T::int(7) * tj.clone())
            * kappa.clone().pow(3)
        + T::int(180)
            * tj.clone()
            * s.clone().pow(3)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(4) * ti.clone() + T::int(9) * tj.clone())
            * kappa.clone().pow(4)
        + T::int(-2160) * tj.clone() * s.clone().pow(4) * kappa.clone().pow(5)
        + T::int(840) * s.clone().pow(5) * kappa.clone().pow(6);
    num / (T::int(64) * s.clone().pow(3) * ti.clone().pow(2) * tj.clone().pow(4))
}

/// Pair integral `6:a3:1` (psi = c^6; gradings a3 x 1), over common sqrt(B) w_ij.
///
/// P = -3*kappa*(24*d^2*kappa*ti^5 + 132*d^2*kappa*ti^4*tj + 287*d^2*kappa*ti^3*tj^2 + 309*d^2*kappa*ti^2*tj^3 + 165*d^2*kappa*ti*tj^4 + 35*d^2*kappa*tj^5 - 32*d^2*ti^5 - 208*d^2*ti^4*tj - 500*d^2*ti^3*tj^2 - 574*d^2*ti^2*tj^3 - 320*d^2*ti*tj^4 - 70*d^2*tj^5 + 120*d*kappa^3*ti^5 + 620*d*kappa^3*ti^4*tj + 1280*d*kappa^3*ti^3*tj^2 + 1320*d*kappa^3*ti^2*tj^3 + 680*d*kappa^3*ti*tj^4 + 140*d*kappa^3*tj^5 - 384*d*kappa^2*ti^5 - 2112*d*kappa^2*ti^4*tj - 4592*d*kappa^2*ti^3*tj^2 - 4944*d*kappa^2*ti^2*tj^3 - 2640*d*kappa^2*ti*tj^4 - 560*d*kappa^2*tj^5 + 432*d*kappa*ti^5 + 2664*d*kappa*ti^4*tj + 6222*d*kappa*ti^3*tj^2 + 7020*d*kappa*ti^2*tj^3 + 3870*d*kappa*ti*tj^4 + 840*d*kappa*tj^5 - 192*d*ti^5 - 1504*d*ti^4*tj - 3832*d*ti^3*tj^2 - 4500*d*ti^2*tj^3 - 2540*d*ti*tj^4 - 560*d*tj^5 + 280*kappa^5*ti^5 + 1400*kappa^5*ti^4*tj + 2800*kappa^5*ti^3*tj^2 + 2800*kappa^5*ti^2*tj^3 + 1400*kappa^5*ti*tj^4 + 280*kappa^5*tj^5 - 1440*kappa^4*ti^5 - 7440*kappa^4*ti^4*tj - 15360*kappa^4*ti^3*tj^2 - 15840*kappa^4*ti^2*tj^3 - 8160*kappa^4*ti*tj^4 - 1680*kappa^4*tj^5 + 2880*kappa^3*ti^5 + 15680*kappa^3*ti^4*tj + 33820*kappa^3*ti^3*tj^2 + 36180*kappa^3*ti^2*tj^3 + 19220*kappa^3*ti*tj^4 + 4060*kappa^3*tj^5 - 2816*kappa^2*ti^5 - 16768*kappa^2*ti^4*tj - 38368*kappa^2*ti^3*tj^2 - 42736*kappa^2*ti^2*tj^3 - 23360*kappa^2*ti*tj^4 - 5040*kappa^2*tj^5 + 1344*kappa*ti^5 + 9504*kappa*ti^4*tj + 23416*kappa*ti^3*tj^2 + 27096*kappa*ti^2*tj^3 + 15165*kappa*ti*tj^4 + 3325*kappa*tj^5 - 256*ti^5 - 2688*ti^4*tj - 7008*ti^3*tj^2 - 8336*ti^2*tj^3 - 4740*ti*tj^4 - 1050*tj^5)/(64*ti^4*tj*(ti + tj)^4)
pub fn pair_c6_a3_m<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(6)
            * (T::int(16) * d.clone().pow(2) * ti.clone().pow(5)
                + T::int(104) * tj.clone() * d.clone().pow(2) * ti.clone().pow(4)
                + T::int(250) * d.clone().pow(2) * ti.clone().pow(3) * tj.clone().pow(2)
                + T::int(287) * d.clone().pow(2) * ti.clone().pow(2) * tj.clone().pow(3)
                + T::int(160) * ti.clone() * d.clone().pow(2) * tj.clone().pow(4)
                + T::int(35) * d.clone().pow(2) * tj.clone().pow(5)
                + T::int(96) * d.clone() * ti.clone().pow(5)
                + T::int(752) * d.clone() * tj.clone() * ti.clone().pow(4)
                + T::int(1916) * d.clone() * ti.clone().pow(3) * tj.clone().pow(2)
                + T::int(2250) * d.clone() * ti.clone().pow(2) * tj.clone().pow(3)
                + T::int(1270) * d.clone() * ti.clone() * tj.clone().pow(4)
                + T::int(280) * d.clone() * tj.clone().pow(5)
                + T::int(128) * ti.clone().pow(5)
                + T::int(1344) * tj.clone() * ti.clone().pow(4)
                + T::int(3504) * ti.clone().pow(3) * tj.clone().pow(2)
                + T::int(4168) * ti.clone().pow(2) * tj.clone().pow(3)
                + T::int(2370) * ti.clone() * tj.clone().pow(4)
                + T::int(525) * tj.clone().pow(5))
            * kappa.clone()
        + T::int(-3)
            * s.clone()
            * (T::int(24) * d.clone().pow(2) * ti.clone().pow(4)
                + T::int(108) * tj.clone() * d.clone().pow(2) * ti.clone().pow(3)
                + T::int(179) * d.clone().pow(2) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(130) * ti.clone() * d.clone().pow(2) * tj.clone().pow(3)
                + T::int(35) * d.clone().pow(2) * tj.clone().pow(4)
                + T::int(432) * d.clone() * ti.clone().pow(4)
                + T::int(2232) * d.clone() * tj.clone() * ti.clone().pow(3)
                + T::int(3990) * d.clone() * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(3030) * d.clone() * ti.clone() * tj.clone().pow(3)
                + T::int(840) * d.clone() * tj.clone().pow(4)
                + T::int(1344) * ti.clone().pow(4)
                + T::int(8160) * tj.clone() * ti.clone().pow(3)
                + T::int(15256) * ti.clone().pow(2) * tj.clone().pow(2)
                + T::int(11840) * ti.clone() * tj.clone().pow(3)
                + T::int(3325) * tj.clone().pow(4))
            * kappa.clone().pow(2)
        + T::int(48)
            * s.clone().pow(2)
            * (T::int(24) * d.clone() * ti.clone().pow(3)
                + T::int(84) * d.clone() * tj.clone() * ti.clone().pow(2)
                + T::int(95) * d.clone() * ti.clone() * tj.clone().pow(2)
                + T::int(35) * d.clone() * tj.clone().pow(3)
                + T::int(176) * ti.clone().pow(3)
                + T::int(696) * tj.clone() * ti.clone().pow(2)
                + T::int(830) * ti.clone() * tj.clone().pow(2)
                + T::int(315) * tj.clone().pow(3))
            * kappa.clone().pow(3)
        + T::int(-60)
            * s.clone().pow(3)
            * (T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(13) * d.clone() * ti.clone() * tj.clone()
                + T::int(7) * d.clone() * tj.clone().pow(2)
                + T::int(144) * ti.clone().pow(2)
                + T::int(352) * ti.clone() * tj.clone()
                + T::int(203) * tj.clone().pow(2))
            * kappa.clone().pow(4)
        + T::int(720) * s.clone().pow(4) * (T::int(6) * ti.clone() + T::int(7) * tj.clone()) * kappa.clone().pow(5)
        + T::int(-840) * s.clone().pow(5) * kappa.clone().pow(6);
    num / (T::int(64) * tj.clone() * s.clone().pow(4) * ti.clone().pow(4))
}

/// Pair integral `6:1:a3` (psi = c^6; gradings 1 x a3), over common sqrt(B) w_ij.
///
/// P = 3*kappa*(d^2*kappa*ti^3*tj^2 + 3*d^2*kappa*ti^2*tj^3 + 3*d^2*kappa*ti*tj^4 + d^2*kappa*tj^5 + 2*d^2*ti^2*tj^3 + 4*d^2*ti*tj^4 + 2*d^2*tj^5 - 20*d*kappa^3*ti^4*tj - 80*d*kappa^3*ti^3*tj^2 - 120*d*kappa^3*ti^2*tj^3 - 80*d*kappa^3*ti*tj^4 - 20*d*kappa^3*tj^5 - 16*d*kappa^2*ti^3*tj^2 - 48*d*kappa^2*ti^2*tj^3 - 48*d*kappa^2*ti*tj^4 - 16*d*kappa^2*tj^5 + 6*d*kappa*ti^3*tj^2 - 18*d*kappa*ti*tj^4 - 12*d*kappa*tj^5 + 12*d*ti^2*tj^3 + 4*d*ti*tj^4 - 8*d*tj^5 - 280*kappa^5*ti^5 - 1400*kappa^5*ti^4*tj - 2800*kappa^5*ti^3*tj^2 - 2800*kappa^5*ti^2*tj^3 - 1400*kappa^5*ti*tj^4 - 280*kappa^5*tj^5 + 240*kappa^4*ti^4*tj + 960*kappa^4*ti^3*tj^2 + 1440*kappa^4*ti^2*tj^3 + 960*kappa^4*ti*tj^4 + 240*kappa^4*tj^5 - 80*kappa^3*ti^4*tj - 220*kappa^3*ti^3*tj^2 - 180*kappa^3*ti^2*tj^3 - 20*kappa^3*ti*tj^4 + 20*kappa^3*tj^5 - 64*kappa^2*ti^3*tj^2 - 112*kappa^2*ti^2*tj^3 - 32*kappa^2*ti*tj^4 + 16*kappa^2*tj^5 + 8*kappa*ti^3*tj^2 - 48*kappa*ti^2*tj^3 - 45*kappa*ti*tj^4 + 11*kappa*tj^5 + 16*ti^2*tj^3 - 48*ti*tj^4 + 6*tj^5)/(64*ti*tj^4*(ti + tj)^4)
pub fn pair_c6_m_a3<T: Scalar>(v: &Pair<T>) -> T {
    let Pair { ti, tj, s, kappa, d, .. } = v.clone();
    let num = T::int(0)
        + T::int(6)
            * tj.clone().pow(3)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                + T::int(2) * d.clone() * ti.clone() * tj.clone()
                - T::int(4) * d.clone() * tj.clone().pow(2)
                + T::int(8) * ti.clone().pow(2)
                - T::int(24) * ti.clone() * tj.clone()
                + T::int(3) * tj.clone().pow(2))
            * kappa.clone()
        + T::int(3)
            * s.clone()
            * tj.clone().pow(2)
            * (d.clone().pow(2) * ti.clone().pow(2)
                + T::int(2) * ti.clone() * tj.clone() * d.clone().pow(2)
                + d.clone().pow(2) * tj.clone().pow(2)
                + T::int(6) * d.clone() * ti.clone().pow(2)
                - T::int(6) * d.clone() * ti.clone() * tj.clone()
                - T::int(12) * d.clone() * tj.clone().pow(2)
                + T::int(8) * ti.clone().pow(2)
                - T::int(56) * ti.clone() * tj.clone()
                + T::int(11) * tj.clone().pow(2))
            * kappa.clone().pow(2)
        + T::int(-48)
            * s.clone().pow(2)
            * tj.clone().pow(2)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(4) * ti.clone() - tj.clone())
            * kappa.clone().pow(3)
        + T::int(-60)
            * tj.clone()
            * s.clone().pow(3)
            * (d.clone() * ti.clone() + d.clone() * tj.clone() + T::int(4) * ti.clone() - tj.clone())
            * kappa.clone().pow(4)
        + T::int(720) * tj.clone() * s.clone().pow(4) * kappa.clone().pow(5)
        + T::int(-840) * s.clone().pow(5) * kappa.clone().pow(6);
    num / (T::int(64) * ti.clone() * s.clone().pow(4) * tj.clone().pow(4))
}
