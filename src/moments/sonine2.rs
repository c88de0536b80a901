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
//! (docs/derivations/beyond_sonine.py, transcribed into the generated `pair_integrals.rs` by
//! docs/derivations/to_rust.py) and verified identically against the exact engine
//! `moments::exact::sixth` (tests/sonine2.rs). Pair-integral names: psi = c^2, c^4, c^6 and the gradings of
//! species i and j, "m" the Maxwellian factor, "l" the (lambda/4) S factor, "a3" the a3 S3 factor.
//!
//! The moment equation of degree six, eq. (16) [eq:16] times c^6 integrated with eqs. (29.1) [eq:29.1] and
//! (29.2) [eq:29.2], is [`sixth_degree_residual`].

use num_dual::DualNum;
use serde::Serialize;

pub use super::pair_integrals::{
    pair_c2_a3_m, pair_c2_m_a3, pair_c4_a3_m, pair_c4_m_a3, pair_c6_a3_m, pair_c6_l_m, pair_c6_m_a3, pair_c6_m_l,
    pair_c6_m_m,
};
use super::ring::{Lift, Pair, PairPoly, Parts, RingParameters, Scalar};
use super::{Coefficients, closed};
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;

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

/// The second-Sonine closed forms of one mixture: the theta-independent polynomial coefficients of the
/// pair integrals (functions of kappa_ij and d) computed once, per species i and pair (0 = i-i, 1 = i-j).
#[derive(Debug, Clone, PartialEq)]
pub struct Sonine2Forms<T> {
    dimension: usize,
    weight: [[T; 2]; 2],
    /// [species][pair] for each pair integral, in the order of [`PAIR_INTEGRALS`].
    table: Vec<[[PairPoly<T>; 2]; 2]>,
}

type PairFn<T> = fn(&T, &T) -> PairPoly<T>;

/// The pair integrals the second-Sonine terms need (names: psi = c^2, c^4, c^6; gradings of species i and j,
/// "m" Maxwellian, "l" the (lambda/4) S factor, "a3" the a3 S3 factor).
pub const PAIR_INTEGRALS: [&str; 9] =
    ["c2_a3_m", "c2_m_a3", "c4_a3_m", "c4_m_a3", "c6_m_m", "c6_l_m", "c6_m_l", "c6_a3_m", "c6_m_a3"];

impl<T: Scalar> Sonine2Forms<T> {
    pub fn new(p: &RingParameters<T>) -> Self {
        let d = T::int(p.dimension as i64);
        let k = &p.kappa;
        let fns: [PairFn<T>; 9] = [
            pair_c2_a3_m,
            pair_c2_m_a3,
            pair_c4_a3_m,
            pair_c4_m_a3,
            pair_c6_m_m,
            pair_c6_l_m,
            pair_c6_m_l,
            pair_c6_a3_m,
            pair_c6_m_a3,
        ];
        let table = fns.iter().map(|f| [0, 1].map(|i| [f(&k[i][i], &d), f(&k[i][1 - i], &d)])).collect();
        Sonine2Forms { dimension: p.dimension, weight: p.weight.clone(), table }
    }

    /// The second-Sonine terms of species i at temperatures theta, of type V (a dual number, or `Exact`).
    pub fn parts<V: Lift<T>>(&self, theta: &[V; 2], i: usize) -> Sonine2Parts<V> {
        let j = 1 - i;
        let sp = Pair::self_pair(theta[i].clone());
        let cp = Pair::new(theta[i].clone(), theta[j].clone());
        let (ws, wc) = (self.weight[i][i].clone(), self.weight[i][j].clone());
        let fz = theta[i].clone() * T::ratio(-2, self.dimension as i64);
        let one = V::int(1);
        let at = |k: usize, pair: usize| {
            let f = &self.table[k][i][pair];
            if pair == 0 { f.eval(&sp) } else { f.eval(&cp) }
        };
        // self pair: both particles carry the same coefficients, so the two single gradings (k, l) add
        let own = |f: &V, k: usize, l: usize| Parts {
            self_part: f.clone() * ((at(k, 0) + at(l, 0)) * ws.clone()),
            cross_part: f.clone() * (at(k, 1) * wc.clone()),
        };
        let other = |f: &V, l: usize| Parts { self_part: V::int(0), cross_part: f.clone() * (at(l, 1) * wc.clone()) };
        Sonine2Parts {
            zeta_a3_self: own(&fz, 0, 1),
            zeta_a3_other: other(&fz, 1),
            sigma_a3_self: own(&one, 2, 3),
            sigma_a3_other: other(&one, 3),
            sixth0: Parts { self_part: at(4, 0) * ws.clone(), cross_part: at(4, 1) * wc.clone() },
            sixth_lambda_self: own(&one, 5, 6),
            sixth_lambda_other: other(&one, 6),
            sixth_a3_self: own(&one, 7, 8),
            sixth_a3_other: other(&one, 8),
        }
    }
}

/// The second-Sonine terms of species i at temperatures theta (one-off: builds the [`Sonine2Forms`]).
pub fn parts<T: Scalar, V: Lift<T>>(p: &RingParameters<T>, theta: &[V; 2], i: usize) -> Sonine2Parts<V> {
    Sonine2Forms::new(p).parts(theta, i)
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

/// zeta_i*, Sigma_i and Sigma6_i of both species.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sonine2Moments<D> {
    pub zeta: [D; 2],
    pub sigma: [D; 2],
    pub sixth: [D; 2],
}

/// The second-Sonine closure of one mixture: build once per model ([`Sonine2::new`]), evaluate at every
/// state. This is what the steady solver and the ODE call.
#[derive(Debug, Clone, PartialEq)]
pub struct Sonine2 {
    pub params: CollisionParameters,
    forms: Sonine2Forms<f64>,
}

impl Sonine2 {
    pub fn new(p: &CollisionParameters) -> Self {
        Sonine2 { params: *p, forms: Sonine2Forms::new(&RingParameters::from_collision(p)) }
    }

    /// The nine coefficients of both species at (theta_1, theta_2).
    pub fn coefficients_at_theta<D: DualNum<Primitive = f64> + Copy>(
        &self,
        theta: [D; 2],
    ) -> [Sonine2Coefficients<D>; 2] {
        let species = |i: usize| {
            let q = self.forms.parts(&theta, i);
            let v = |x: &Parts<D>| x.value(theta[i], theta[1 - i], self.params.prefactor);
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

    /// The moments of the second-Sonine distributions at (chi_1, lambda, a3), first order in (lambda, a3),
    /// from closed forms only (Appendix A in its audited form for the first-Sonine terms). Generic over
    /// dual numbers.
    pub fn moments<D: DualNum<Primitive = f64> + Copy>(
        &self,
        chi1: D,
        lambda: [D; 2],
        a3: [D; 2],
    ) -> Sonine2Moments<D> {
        let p = &self.params;
        let theta = closed::thetas(p, chi1);
        let lin = closed::at_theta(p, theta);
        self.moments_at_theta(&lin, theta, lambda, a3)
    }

    /// [`Sonine2::moments`] at (theta_1, theta_2) with the Appendix A coefficients `lin` already evaluated
    /// there (the kinetics core evaluates them once per state for every closure).
    pub fn moments_at_theta<D: DualNum<Primitive = f64> + Copy>(
        &self,
        lin: &Coefficients<D>,
        theta: [D; 2],
        lambda: [D; 2],
        a3: [D; 2],
    ) -> Sonine2Moments<D> {
        let c = self.coefficients_at_theta(theta);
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
}

/// The coefficients of both species at temperature ratio chi_1 (one-off).
pub fn coefficients<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
) -> [Sonine2Coefficients<D>; 2] {
    Sonine2::new(p).coefficients_at_theta(closed::thetas(p, chi1))
}

/// [`Sonine2::moments`], one-off (builds the closure each call; solvers keep a [`Sonine2`]).
pub fn moments<D: DualNum<Primitive = f64> + Copy>(
    p: &CollisionParameters,
    chi1: D,
    lambda: [D; 2],
    a3: [D; 2],
) -> Sonine2Moments<D> {
    Sonine2::new(p).moments(chi1, lambda, a3)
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

/// The sixth-degree moment equation in the form of eq. (28) [eq:28]: [`sixth_degree_residual`] with
/// xi* d<c^6>_i/dxi* expanded by the chain rule and dchi_i/dxi* taken from eq. (21) [eq:21],
///
///   (3/2) Lambda* [(3/2) xi* dlambda_i/dxi* - xi* da3_i/dxi*] + 3 nu_i (lambda_i - a3_i)
///       - 3 zeta_i* (1 + 3 lambda_i/2 - a3_i) = 8 theta_i^3 Sigma6_i / (d(d+2)(d+4)),
///
/// nu_i = xi*/(M_i^{lambda-1} chi_i) (= theta_i n_i). Returns left minus right side. In the steady state
/// (Lambda* = 0, nu_i = 2 gamma_i + zeta_i* by eq. (18)) it is
/// 6 gamma_i (lambda_i - a3_i) - 3 zeta_i* (1 + lambda_i/2) - 8 theta_i^3 Sigma6_i/(d(d+2)(d+4)). The unknown rates xi* dlambda_i/dxi*, xi* da3_i/dxi* enter linearly,
/// as in eq. (28), for the transient problem.
#[allow(clippy::too_many_arguments)]
pub fn sixth_degree_equation<D: DualNum<Primitive = f64> + Copy>(
    d: usize,
    theta_i: D,
    lambda_i: D,
    a3_i: D,
    big_lambda: D,
    xi_dlambda: D,
    xi_da3: D,
    nu_i: D,
    zeta_i: D,
    sixth_i: D,
) -> D {
    let df = d as f64;
    let r = theta_i * theta_i * theta_i * (8.0 / (df * (df + 2.0) * (df + 4.0)));
    big_lambda * (xi_dlambda * 1.5 - xi_da3) * 1.5 + nu_i * (lambda_i - a3_i) * 3.0
        - zeta_i * (lambda_i * 1.5 - a3_i + 1.0) * 3.0
        - r * sixth_i
}
