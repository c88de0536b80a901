//! The Sonine series to order K: phi_i = phi_M,i [1 + sum_{k=2..K} a_k^(i) S_k(theta_i c^2)],
//! S_k = L_k^{(d/2-1)} (lambda_i = 2 a_2^(i), a3_i = a_3^(i): the convention of `sonine2.rs`), and the collision
//! moments int c^{2p} J*_ij of these distributions for p = 1..K with every bilinear term a_a^(i) a_b^(j)
//! (self pair a_a^(i) a_b^(i)) kept: exact for the truncated distributions, so that K = 2 is the non-linear
//! first Sonine closure (`nonlinear.rs`).
//!
//! The pair integrals come from the tables of `pair_tables.rs` (rational in the derivation, per (d, K)),
//! collapsed once per mixture with its kappa_ij ([`SonineN::new`]); a state costs one Laurent-polynomial sum in
//! s = theta_j/(theta_i+theta_j) per integral ([`SonineN::scaled_moments`]).
//!
//! The moment equation of degree 2p (eq. (16) [eq:16] times c^{2p}, with eqs. (29.1) [eq:29.1], (29.2)
//! [eq:29.2]) in the form of eq. (28) [eq:28] is [`moment_rate`]: with mu_p = <(theta_i c^2)^p>_i,
//!
//!   sum_k m_pk da_k/dtau = theta_i^p Sigma_{2p,i} + p (zeta_i* - nu_i) mu_p + (p/2)(2p+d-2) nu_i mu_{p-1},
//!
//! nu_i = xi*/(M_i^{lambda-1} chi_i), m_pk = <x^p S_k(x)>_M (docs/beyond-sonine.md, Sec. 11). p = 1 is the
//! energy balance (identically zero), p = 2 is eq. (28) [eq:28], p = 3 is `sonine2::sixth_degree_equation`.

use num_dual::DualNum;

use super::pair_tables::{self, Laurent, MAX_ORDER, sonine_polynomial};
use super::ring::RingParameters;
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;

/// The largest order K of [`SonineN`].
pub const MAX_SONINE_ORDER: usize = MAX_ORDER;

/// The order-K series of one mixture: the pair integrals with its kappa_ij, per species i and pair.
#[derive(Debug, Clone, PartialEq)]
pub struct SonineN {
    pub params: CollisionParameters,
    pub order: usize,
    /// [species][(p, a, b)]: the self pair at s = 1/2, a number.
    self_values: [Vec<f64>; 2],
    /// [species][(p, a, b)]: the cross pair as a Laurent polynomial in s.
    cross: [Vec<Laurent<f64>>; 2],
    weight: [[f64; 2]; 2],
    /// m_pk = <x^p S_k(x)>_M at [p][k] (p, k = 0..=K), and (d/2)_p at [p][0].
    velocity: Vec<Vec<f64>>,
}

/// Check an order K: 2 <= K <= [`MAX_SONINE_ORDER`] (`Error::field("order", ..)`).
pub fn check_order(order: usize) -> Result<usize> {
    if (2..=MAX_SONINE_ORDER).contains(&order) {
        Ok(order)
    } else {
        Err(Error::field(
            "order",
            format!("must be an integer in 2..={MAX_SONINE_ORDER} (the Sonine order K), got {order}"),
        ))
    }
}

/// m_pk = <x^p S_k(x)>_M for x ~ Gamma(d/2) (S_0 = 1), p, k = 0..=K; zero for k > p (orthogonality).
pub fn velocity_table(d: usize, order: usize) -> Vec<Vec<f64>> {
    let half = d as f64 / 2.0;
    let poch = |n: usize| (0..n).fold(1.0, |acc, k| acc * (half + k as f64));
    (0..=order)
        .map(|p| {
            (0..=order)
                .map(|k| {
                    if k == 1 || k > p {
                        return 0.0;
                    }
                    let s: Vec<f64> = sonine_polynomial(d, k);
                    s.iter().enumerate().map(|(r, l)| l * poch(p + r)).sum()
                })
                .collect()
        })
        .collect()
}

impl SonineN {
    /// The series of order K for a mixture (K checked by [`check_order`]).
    pub fn new(p: &CollisionParameters, order: usize) -> Result<SonineN> {
        let order = check_order(order)?;
        let tables = pair_tables::cached(p.dimension, order);
        let rp = RingParameters::from_collision(p);
        let kk = order;
        let mut self_values: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
        let mut cross: [Vec<Laurent<f64>>; 2] = [Vec::new(), Vec::new()];
        for i in 0..2 {
            for idx in 0..kk * kk * kk {
                let q = &tables.q[idx];
                self_values[i].push(q.collapse(&rp.kappa[i][i]).eval(&0.5, &2.0));
                cross[i].push(q.collapse(&rp.kappa[i][1 - i]));
            }
        }
        Ok(SonineN {
            params: *p,
            order,
            self_values,
            cross,
            weight: rp.weight,
            velocity: velocity_table(p.dimension, order),
        })
    }

    /// m_pk = <x^p S_k(x)>_M ([`velocity_table`]); [p][0] = (d/2)_p.
    pub fn velocity_moments(&self) -> &[Vec<f64>] {
        &self.velocity
    }

    /// theta_i^p sum_j int c^{2p} J*_ij for p = 1..K (entry p - 1) of both species, at temperatures theta and
    /// Sonine coefficients `a[i] = [a_2, .., a_K]` of species i.
    pub fn scaled_moments<D: DualNum<Primitive = f64> + Copy>(
        &self,
        theta: [D; 2],
        a: [&[D]; 2],
    ) -> [[D; MAX_SONINE_ORDER]; 2] {
        let kk = self.order;
        let grading = |i: usize| {
            let mut g = [D::from(0.0); MAX_SONINE_ORDER];
            g[0] = D::from(1.0);
            g[1..kk].copy_from_slice(&a[i][..kk - 1]);
            g
        };
        let gr = [grading(0), grading(1)];
        let mut out = [[D::from(0.0); MAX_SONINE_ORDER]; 2];
        for i in 0..2 {
            let j = 1 - i;
            let sum = theta[i] + theta[j];
            let (s, inv_s) = (theta[j] / sum, sum / theta[j]);
            let common = self.params.prefactor * 2.0;
            let pre_self = (theta[i] * 0.5).sqrt().recip() * (common * self.weight[i][i]);
            let pre_cross = (sum / (theta[i] * theta[j])).sqrt() * (common * self.weight[i][j]);
            let (gi, gj) = (&gr[i], &gr[j]);
            for p in 1..=kk {
                let mut own = D::from(0.0);
                let mut other = D::from(0.0);
                for ga in 0..kk {
                    let base = ((p - 1) * kk + ga) * kk;
                    let mut row_self = D::from(0.0);
                    let mut row_cross = D::from(0.0);
                    for gb in 0..kk {
                        row_self += gi[gb] * self.self_values[i][base + gb];
                        row_cross += gj[gb] * self.cross[i][base + gb].eval(&s, &inv_s);
                    }
                    own += gi[ga] * row_self;
                    other += gi[ga] * row_cross;
                }
                out[i][p - 1] = pre_self * own + pre_cross * other;
            }
        }
        out
    }
}

/// mu_p = <(theta_i c^2)^p>_i = (d/2)_p + sum_{k=2..min(p,K)} a_k m_pk for p = 0..=K (`velocity` from
/// [`velocity_table`], `a` = [a_2, .., a_K]).
pub fn scaled_velocity_moments<D: DualNum<Primitive = f64> + Copy>(velocity: &[Vec<f64>], a: &[D]) -> Vec<D> {
    let order = velocity.len() - 1;
    (0..=order)
        .map(|p| {
            let mut m = D::from(velocity[p][0]);
            for k in 2..=p.min(order) {
                m += a[k - 2] * velocity[p][k];
            }
            m
        })
        .collect()
}

/// The right-hand side of the moment equation of degree 2p of species i in the form of eq. (28) [eq:28]
/// (module docs): theta_i^p Sigma_{2p,i} + p (zeta_i* - nu_i) mu_p + (p/2)(2p+d-2) nu_i mu_{p-1}, which equals
/// sum_k m_pk da_k/dtau. `scaled_moment` is theta_i^p Sigma_{2p,i}, `mu` the scaled velocity moments.
pub fn moment_rate<D: DualNum<Primitive = f64> + Copy>(
    d: usize,
    p: usize,
    scaled_moment: D,
    zeta: D,
    nu: D,
    mu: &[D],
) -> D {
    let pf = p as f64;
    scaled_moment + (zeta - nu) * mu[p] * pf + nu * mu[p - 1] * (pf * 0.5 * (2.0 * pf + d as f64 - 2.0))
}
