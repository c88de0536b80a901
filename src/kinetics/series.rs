//! The Sonine series to order K as a closure: phi_i = phi_M,i [1 + sum_{k=2..K} a_k^(i) S_k(theta_i c^2)],
//! moments with every bilinear term (`moments::sonine_n`), and one moment equation of degree 2k per species
//! and k = 2..K (eq. (16) [eq:16] times c^{2k}, `sonine_n::moment_rate`). Its Sonine unknowns are
//! (lambda_1, lambda_2, a_3^(1), a_3^(2), .., a_K^(1), a_K^(2)), lambda_i = 2 a_2^(i); K = 2 is the non-linear
//! first Sonine closure, K = 3 the second Sonine with its products kept (docs/beyond-sonine.md, Sec. 11).

use super::closure::{Closure, ClosureMoments, Number};
use super::{Frame, Product, Rates};
use crate::error::Result;
use crate::mixture::CollisionParameters;
use crate::moments::closed;
use crate::moments::sonine_n::{MAX_SONINE_ORDER, SonineN, moment_rate, scaled_velocity_moments};

/// The order-K closure with the tables of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct SonineSeries(Box<SonineN>);

/// The higher-degree part of a state: the coefficients a_k^(i) (entry k - 2) and theta_i^p sum_j int c^{2p}
/// J*_ij (entry p - 1).
#[derive(Debug, Clone, Copy)]
pub struct SeriesMoments<D> {
    pub a: [[D; MAX_SONINE_ORDER]; 2],
    pub scaled: [[D; MAX_SONINE_ORDER]; 2],
}

impl SonineSeries {
    /// The closure of order K of a model (`Error::field("order", ..)` outside 2..=MAX_SONINE_ORDER).
    pub fn new(p: &CollisionParameters, order: usize) -> Result<SonineSeries> {
        Ok(SonineSeries(Box::new(SonineN::new(p, order)?)))
    }

    /// The order K.
    pub fn order(&self) -> usize {
        self.0.order
    }

    /// a_k^(i) (entry k - 2) from the Sonine unknowns (lambda_1, lambda_2, a_3^(1), a_3^(2), ..).
    pub fn coefficients<D: Number>(&self, sonine: &[D]) -> [[D; MAX_SONINE_ORDER]; 2] {
        let mut a = [[D::from(0.0); MAX_SONINE_ORDER]; 2];
        for (i, ai) in a.iter_mut().enumerate() {
            ai[0] = sonine[i] * 0.5;
            for k in 3..=self.order() {
                ai[k - 2] = sonine[2 * (k - 2) + i];
            }
        }
        a
    }

    /// The moments and the higher-degree part at theta and the Sonine unknowns.
    pub fn moments_series<D: Number>(
        &self,
        p: &CollisionParameters,
        theta: [D; 2],
        sonine: &[D],
    ) -> (ClosureMoments<D>, SeriesMoments<D>) {
        let a = self.coefficients(sonine);
        let scaled = self.0.scaled_moments(theta, [&a[0], &a[1]]);
        let d = p.dimension as f64;
        let zeta = [scaled[0][0] * (-2.0 / d), scaled[1][0] * (-2.0 / d)];
        let sigma = [scaled[0][1] / (theta[0] * theta[0]), scaled[1][1] / (theta[1] * theta[1])];
        (ClosureMoments { zeta, sigma, coefficients: closed::at_theta(p, theta) }, SeriesMoments { a, scaled })
    }

    /// All rates and the higher-degree part at (ln(T_1/T_2), Sonine unknowns, xi*).
    pub fn rates<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], xi_star: D) -> (Rates<D>, SeriesMoments<D>) {
        k.rates_with(ln_tau, [sonine[0], sonine[1]], xi_star, |theta| self.moments_series(&k.params, theta, sonine))
    }

    /// The right-hand sides of the moment equations of species i, degree 2p at entry p (p = 2..=K), with the
    /// noise frequency nu_i ([`moment_rate`]).
    fn moment_rates<D: Number>(
        &self,
        r: &Rates<D>,
        m: &SeriesMoments<D>,
        i: usize,
        nu: D,
    ) -> [D; MAX_SONINE_ORDER + 1] {
        let kk = self.order();
        let mu = scaled_velocity_moments(self.0.velocity_moments(), &m.a[i][..kk - 1]);
        let mut out = [D::from(0.0); MAX_SONINE_ORDER + 1];
        for (p, o) in out.iter_mut().enumerate().take(kk + 1).skip(2) {
            *o = moment_rate(r.dimension, p, m.scaled[i][p - 1], r.moments.zeta[i], nu, &mu);
        }
        out
    }

    /// The scale of the moment equation of degree 2p: p (d/2)_p (the p = 2 equation divided by it is
    /// eq. (28) [eq:28] divided by 4 on the energy shell).
    fn scale(&self, p: usize) -> f64 {
        p as f64 * self.0.velocity_moments()[p][0]
    }
}

impl Closure for SonineSeries {
    fn sonine_unknowns(&self) -> usize {
        2 * (self.order() - 1)
    }

    /// Whole: the series keeps every product.
    fn hcs_product(&self) -> Product {
        Product::Full
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        self.moments_series(p, theta, sonine).0
    }

    /// (d ln T/dtau, d ln(T_1/T_2)/dtau) of eqs. (18) [eq:18], (21) [eq:21], then da_k/dtau from the moment
    /// equations: sum_{k<=p} m_pk da_k/dtau = [`moment_rate`] (lower triangular), dlambda_i/dtau = 2 da_2/dtau.
    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        let (r, m) = self.rates(k, y[1], &y[2..], k.xi_star_at(y[0]));
        let base = r.time_map();
        dy[..2].copy_from_slice(&base[..2]);
        let kk = self.order();
        let v = self.0.velocity_moments();
        for i in 0..2 {
            let rhs = self.moment_rates(&r, &m, i, r.noise[i] / r.chi[i]);
            let mut rate = [D::from(0.0); MAX_SONINE_ORDER + 1];
            for p in 2..=kk {
                let mut x = rhs[p];
                for q in 2..p {
                    x -= rate[q] * v[p][q];
                }
                rate[p] = x / v[p][p];
            }
            dy[2 + i] = rate[2] * 2.0;
            for q in 3..=kk {
                dy[2 + 2 * (q - 2) + i] = rate[q];
            }
        }
    }

    /// Driven: Lambda_i* over xi*/M_i^{lambda-1} + chi_i nu_i, then the moment equations on Lambda_i* = 0
    /// (noise frequency 2 gamma*/M_i^beta + zeta_i*) over p (d/2)_p (nu_i + gamma*/M_i^beta). HCS:
    /// (zeta_1* - zeta_2*)/(nu_1 + nu_2), then the moment equations without a bath over p (d/2)_p nu_i.
    /// nu_i is [`Frame::frequencies`]; the equation of degree 2p of species i sits at balance + 2(p - 2) + i.
    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        let (r, m) = self.rates(k, ln_tau, sonine, k.steady_xi_star(ln_xi));
        let nu = k.frequencies(r.theta);
        let balance = match k.drive {
            Some(_) => {
                for i in 0..2 {
                    f[i] = r.energy_rate(i) / (r.noise[i] + r.chi[i] * nu[i]);
                }
                2
            }
            None => {
                f[0] = (r.moments.zeta[0] - r.moments.zeta[1]) / (nu[0] + nu[1]);
                1
            }
        };
        for i in 0..2 {
            let (noise, rate_scale) = match k.drive {
                Some(_) => (r.drag[i] * 2.0 + r.moments.zeta[i], nu[i] + r.drag[i]),
                None => (D::from(0.0), nu[i]),
            };
            let rhs = self.moment_rates(&r, &m, i, noise);
            for p in 2..=self.order() {
                f[balance + 2 * (p - 2) + i] = rhs[p] / (rate_scale * self.scale(p));
            }
        }
    }
}
