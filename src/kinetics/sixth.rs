//! The second Sonine closure: eq. (23) [eq:23] plus a3_i S3(θ_i c²), moments to first order in (λ, a3)
//! (`moments::sonine2`). Its Sonine coefficients are (λ_1, λ_2, a3_1, a3_2); the a3_i are closed per species by
//! the sixth-degree moment equation (eq. (16) [eq:16] times c⁶, `moments::sonine2::sixth_degree_equation`,
//! docs/beyond-sonine.md).

use super::closure::{Closure, ClosureMoments, Number, derived_equations, first_sonine_residuals};
use super::{Frame, Product, Rates};
use crate::mixture::CollisionParameters;
use crate::moments::closed;
use crate::moments::sonine2::{self, Sonine2};

/// The second Sonine closure with the coefficient tables of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct SecondSonine(Box<Sonine2>);

/// The sixth-degree part of a second-Sonine state: a3_i, the sixth-degree collision moments
/// Σ6_i = Σ_j ∫c⁶ J*_ij, and the a3 terms of ζ_i* (which the linearised HCS product keeps, being linear).
#[derive(Debug, Clone, Copy)]
pub struct Sixth<D> {
    pub a3: [D; 2],
    pub sixth: [D; 2],
    pub zeta_a3: [D; 2],
}

impl SecondSonine {
    /// The closure of a model (builds its κ- and d-only tables).
    pub fn new(p: &CollisionParameters) -> SecondSonine {
        SecondSonine(Box::new(Sonine2::new(p)))
    }

    /// The moments and the sixth-degree part at θ and Sonine coefficients (λ_1, λ_2, a3_1, a3_2).
    pub fn moments_sixth<D: Number>(
        &self,
        p: &CollisionParameters,
        theta: [D; 2],
        sonine: &[D],
    ) -> (ClosureMoments<D>, Sixth<D>) {
        let c = closed::at_theta(p, theta);
        let (lambda, a3) = ([sonine[0], sonine[1]], [sonine[2], sonine[3]]);
        let m = self.0.moments_at_theta(&c, theta, lambda, a3);
        let zeta_a3 = [m.zeta[0] - c.zeta(0, lambda), m.zeta[1] - c.zeta(1, lambda)];
        (ClosureMoments { zeta: m.zeta, sigma: m.sigma, coefficients: c }, Sixth { a3, sixth: m.sixth, zeta_a3 })
    }

    /// All rates and the sixth-degree part at (ln(T_1/T_2), Sonine coefficients, ξ*).
    pub fn rates<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], xi_star: D) -> (Rates<D>, Sixth<D>) {
        k.rates_with(ln_tau, [sonine[0], sonine[1]], xi_star, |theta| self.moments_sixth(&k.params, theta, sonine))
    }
}

impl Closure for SecondSonine {
    fn sonine_unknowns(&self) -> usize {
        4
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        self.moments_sixth(p, theta, sonine).0
    }

    /// The first-Sonine time map at a3, and da3_i/dτ from the sixth-degree equation ([`Sixth::a3_rate`]).
    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        let (r, six) = self.rates(k, y[1], &y[2..], k.xi_star_at(y[0]));
        let m = r.time_map();
        dy[..4].copy_from_slice(&m);
        dy[4] = six.a3_rate(&r, 0, m[2]);
        dy[5] = six.a3_rate(&r, 1, m[3]);
    }

    /// The first-Sonine residuals with the a3 terms of ζ_i* in the linearised HCS product
    /// ([`Sixth::hcs_cumulant`]), then the sixth-degree equations (driven: [`Sixth::steady_sixth`], HCS:
    /// [`Sixth::hcs_sixth`]), each divided by the rate scale of the cumulant equation of its species.
    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        let (r, six) = self.rates(k, ln_tau, sonine, k.steady_xi_star(ln_xi));
        let product = self.hcs_product();
        let nu = k.frequencies(r.theta);
        first_sonine_residuals(k, &r, nu, product, derived_equations, f);
        for i in 0..2 {
            match k.drive {
                Some(_) => f[4 + i] = six.steady_sixth(&r, i) / (nu[i] + r.drag[i]),
                None => {
                    // The HCS cumulant equations again, with the a3 terms of the linearised product.
                    f[1 + i] = six.hcs_cumulant(&r, i, product) / nu[i];
                    f[3 + i] = six.hcs_sixth(&r, i, product) / nu[i];
                }
            }
        }
    }
}

impl<D: Number> Sixth<D> {
    /// da3_i/dτ from the sixth-degree moment equation in the form of eq. (28) [eq:28]
    /// (`sonine2::sixth_degree_equation`) with (3/2)ξ*Λ* d/dξ* = d/dτ: given dλ_i/dτ,
    /// da3_i/dτ = (3/2) dλ_i/dτ + 3ν_i(λ_i − a3_i) − 3ζ_i*(1 + 3λ_i/2 − a3_i) − 8θ_i³Σ6_i/(d(d+2)(d+4)),
    /// ν_i = ξ*/(M_i^{λ−1}χ_i) (zero without a bath).
    pub fn a3_rate(&self, r: &Rates<D>, i: usize, dlambda: D) -> D {
        let nu = r.noise[i] / r.chi[i];
        // Λ* = 2/3 makes the factor (3/2)Λ* of the rates one; da3/dτ enters with coefficient −1.
        sonine2::sixth_degree_equation(
            r.dimension,
            r.theta[i],
            r.lambda[i],
            self.a3[i],
            D::from(2.0 / 3.0),
            dlambda,
            D::from(0.0),
            nu,
            r.moments.zeta[i],
            self.sixth[i],
        )
    }

    /// The steady sixth-degree equation on Λ_i* = 0 (ν_i = 2γ*/M_i^β + ζ_i*):
    /// 6γ_i(λ_i − a3_i) − 3ζ_i*(1 + λ_i/2) − 8θ_i³Σ6_i/(d(d+2)(d+4)), the fixed point of [`Sixth::a3_rate`].
    pub fn steady_sixth(&self, r: &Rates<D>, i: usize) -> D {
        let zero = D::from(0.0);
        let nu = r.drag[i] * 2.0 + r.moments.zeta[i];
        sonine2::sixth_degree_equation(
            r.dimension,
            r.theta[i],
            r.lambda[i],
            self.a3[i],
            zero,
            zero,
            zero,
            nu,
            r.moments.zeta[i],
            self.sixth[i],
        )
    }

    /// The HCS sixth-degree condition (no bath, fixed point): −3ζ_i*(1 + 3λ_i/2 − a3_i) − 8θ_i³Σ6_i/(d(d+2)(d+4)),
    /// with the product whole or linearised (ζ_i0(1 + 3λ_i/2 − a3_i) + (ζ_i* − ζ_i0), the "linear" second
    /// Sonine).
    pub fn hcs_sixth(&self, r: &Rates<D>, i: usize, product: Product) -> D {
        let zero = D::from(0.0);
        let zeta0 = r.moments.coefficients.species[i].zeta0;
        let (z, rest) = match product {
            Product::Full => (r.moments.zeta[i], zero),
            Product::Linearised => (zeta0, (r.moments.zeta[i] - zeta0) * -3.0),
        };
        sonine2::sixth_degree_equation(
            r.dimension,
            r.theta[i],
            r.lambda[i],
            self.a3[i],
            zero,
            zero,
            zero,
            zero,
            z,
            self.sixth[i],
        ) + rest
    }

    /// The HCS cumulant condition ([`Rates::hcs_cumulant`]) with the a3 terms of ζ_i* kept in the linearised
    /// product (they are linear).
    pub fn hcs_cumulant(&self, r: &Rates<D>, i: usize, product: Product) -> D {
        match product {
            Product::Full => r.hcs_cumulant(i, product),
            Product::Linearised => r.hcs_cumulant(i, product) + self.zeta_a3[i],
        }
    }
}
