//! The reduced kinetics of the homogeneous state (Sec. III), written once and generic over
//! `num_dual::DualNum`: every method that needs the balance of energy and of the fourth cumulant calls these
//! lines (the steady solver as their fixed point, the transient solver as their time map, the audit as the
//! statement it checks).
//!
//! # Equations
//! With the collision clock dτ = n σ_12^{d−1} v_0 dt (v_0 = sqrt(2T/m̄), eq. (12) [eq:12]) and χ_i = T_i/T:
//! * χ_1 = τ/(x_1τ + x_2), χ_2 = 1/(x_1τ + x_2) from τ = T_1/T_2 and x_1χ_1 + x_2χ_2 = 1 (eq. [temp]):
//!   [`chis`];
//! * θ_i = M_i/χ_i, the width of the Maxwellian, eq. (24) [eq:24]: [`thetas`];
//! * γ* = ω* ξ*^{1/3}, eq. [omega]: [`Drive::gamma_star`];
//! * Λ_i* = 2γ*χ_i/M_i^β − ξ*/M_i^{λ−1} + χ_i ζ_i*, eq. (18) [eq:18]: [`energy_rate`], so that
//!   d ln T_i/dτ = −Λ_i*/χ_i (eq. [balancei]) and d ln(T_1/T_2)/dτ = Λ_2*/χ_2 − Λ_1*/χ_1 (eq. (21) [eq:21]);
//! * dλ_i/dτ = 4[ζ_i*(1 + λ_i/2) + 2θ_i²Σ_i/(d(d+2))] − 2ξ*λ_i/(M_i^{λ−1}χ_i), eq. (28) [eq:28] with
//!   (3/2)ξ*Λ* dλ_i/dξ* = dλ_i/dτ: [`cumulant_rate`];
//! * ζ* = Σ_i x_i χ_i ζ_i*, eq. [zeta]: [`Rates::cooling_rate`].
//!
//! # Fixed points
//! With a bath and Λ_i* = 0, ξ*/(M_i^{λ−1}χ_i) = 2γ*/M_i^β + ζ_i*, and eq. (28) [eq:28] becomes exactly
//! dλ_i/dτ = 4[ζ_i* − γ*λ_i/M_i^β + 2θ_i²Σ_i/(d(d+2))] ([`steady_cumulant`], derivation in
//! `proofs/eq-lambda1.md`): the steady state of `steady` is the fixed point of the time map of `transient`.
//! Without a bath (the homogeneous cooling state, HCS) the fixed point has ζ_1* = ζ_2* and
//! ζ_i*(1 + λ_i/2) + 2θ_i²Σ_i/(d(d+2)) = 0; the product ζ_i*(1 + λ_i/2) is kept whole by the transient
//! ([`Product::Full`]) and linearised in λ by the steady solver ([`Product::Linearised`]), an explicit option.
//!
//! # Closures
//! ζ_i* and Σ_i come from a [`Closure`] (`closure.rs`), which also owns the Sonine coefficients it adds to the
//! state y = (ln T, ln(T_1/T_2), λ_1, λ_2, …) and the equations that close them: [`FirstSonineLinear`] (the
//! paper's eqs. (31) [eq:31], (31.1) [eq:31.1] with the Appendix A coefficients of `moments::closed`),
//! [`Maxwellian`] (λ_i = 0 in the moments), [`FirstSonineNonlinear`] (eq. (23) [eq:23] without linearisation
//! in λ: `moments::nonlinear`) and [`SecondSonine`] (`sixth.rs`: eq. (23) [eq:23] plus the third Sonine
//! polynomial with coefficients a3_i, to first order in (λ, a3): `moments::sonine2`), which adds the unknowns
//! a3_i and, per species, the sixth-degree moment equation (eq. (16) [eq:16] times c⁶,
//! `moments::sonine2::sixth_degree_equation`, docs/beyond-sonine.md). The closures beyond the first Sonine
//! keep their κ- and d-only coefficient tables, built once per model. `steady::AnyClosure` is the closure chosen at
//! run time; [`Kinetics`] is a model's [`Frame`] (collision parameters and bath) with a closure.

use crate::bath::Bath;
use crate::mixture::CollisionParameters;
use crate::mixture::Mixture;
mod closure;
mod series;
mod sixth;

pub use closure::{
    Closure, ClosureMoments, FirstSonineLinear, FirstSonineNonlinear, Maxwellian, Number, derived_equations,
    first_sonine_residuals, first_sonine_steady, first_sonine_time_map,
};
pub use series::{SeriesMoments, SonineSeries};
pub use sixth::{SecondSonine, Sixth};

/// χ_1, χ_2 from ln(T_1/T_2): χ_1 = τ/(x_1τ + x_2), χ_2 = 1/(x_1τ + x_2) (eq. [temp]: x_1χ_1 + x_2χ_2 = 1).
pub fn chis<D: Number>(x: [f64; 2], ln_tau: D) -> [D; 2] {
    let tau = ln_tau.exp();
    let denom = tau * x[0] + x[1];
    [tau / denom, denom.recip()]
}

/// ln(T_1/T_2) from χ_1 (the inverse of [`chis`]), with χ_2 = (1 − x_1χ_1)/x_2.
pub fn ln_tau(x: [f64; 2], chi1: f64) -> f64 {
    let chi2 = (1.0 - x[0] * chi1) / x[1];
    (chi1 / chi2).ln()
}

/// θ_i = M_i/χ_i, eq. (24) [eq:24].
pub fn thetas<D: Number>(big_m: [f64; 2], chi: [D; 2]) -> [D; 2] {
    [chi[0].recip() * big_m[0], chi[1].recip() * big_m[1]]
}

/// Λ_i* of eq. (18) [eq:18] from its three rates: the drag rate γ*/M_i^β, the noise rate ξ*/M_i^{λ−1} and the
/// reduced partial cooling rate ζ_i* (eq. [zetaired]): Λ_i* = 2χ_i γ*/M_i^β − ξ*/M_i^{λ−1} + χ_i ζ_i*.
pub fn energy_rate<D: Number>(chi: D, drag: D, noise: D, zeta: D) -> D {
    drag * chi * 2.0 - noise + chi * zeta
}

/// The collisional source of the fourth cumulant, ζ_i*(1 + λ_i/2) + 2θ_i²Σ_i/(d(d+2)): the right-hand side of
/// eq. (28) [eq:28] without its bath terms. `zeta_product` is ζ_i*(1 + λ_i/2), whole or linearised
/// ([`Product`]).
fn cumulant_source<D: Number>(dimension: usize, theta: D, zeta_product: D, sigma: D) -> D {
    let dd = dimension as f64 * (dimension as f64 + 2.0);
    zeta_product + theta * theta * (2.0 / dd) * sigma
}

/// dλ_i/dτ of eq. (28) [eq:28] in collision time τ: 4[ζ_i*(1 + λ_i/2) + 2θ_i²Σ_i/(d(d+2))] − 2λ_i ξ*/(M_i^{λ−1}χ_i),
/// for any collision moments ζ_i*, Σ_i (eq. (29) [eq:29]) and noise rate ξ*/M_i^{λ−1} (zero without a bath).
pub fn cumulant_rate<D: Number>(dimension: usize, chi: D, theta: D, lambda: D, noise: D, zeta: D, sigma: D) -> D {
    cumulant_source(dimension, theta, zeta * (lambda * 0.5 + 1.0), sigma) * 4.0 - noise * lambda * 2.0 / chi
}

/// The steady cumulant equation: eq. (28) [eq:28] on Λ_i* = 0 divided by 4,
/// ζ_i* − λ_i γ*/M_i^β + 2θ_i²Σ_i/(d(d+2)) (derivation in `proofs/eq-lambda1.md`; the printed eqs. [lambda1]
/// [lambda1], (lambda2) [lambda2] differ, see `steady::printed`).
pub fn steady_cumulant<D: Number>(dimension: usize, theta: D, lambda: D, drag: D, zeta: D, sigma: D) -> D {
    cumulant_source(dimension, theta, zeta - drag * lambda, sigma)
}

/// The bath in reduced form: the constants of the driven problem, computed once per model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drive {
    /// ω* of eq. [omega] (a constant of the scene).
    pub omega_star: f64,
    /// Bath exponents β, λ of eq. (10) [eq:10].
    pub beta: f64,
    pub lambda: f64,
    /// M_i^β and M_i^{λ−1}.
    pub m_beta: [f64; 2],
    pub m_lambda1: [f64; 2],
    /// ξ* at T = T_0: ξ* = xi_unit · T^{−3/2} (eq. (15) [eq:15]).
    pub xi_unit: f64,
}

impl Drive {
    /// The reduced bath of a mixture.
    pub fn new(bath: &Bath, mixture: &Mixture) -> Drive {
        let big_m = [mixture.reduced_mass_ratio(0), mixture.reduced_mass_ratio(1)];
        Drive {
            omega_star: bath.omega_star(mixture),
            beta: bath.beta,
            lambda: bath.lambda,
            m_beta: big_m.map(|m| m.powf(bath.beta)),
            m_lambda1: big_m.map(|m| m.powf(bath.lambda - 1.0)),
            xi_unit: bath.xi_star(mixture, 1.0),
        }
    }

    /// γ* = ω* ξ*^{1/3}, eq. [omega].
    pub fn gamma_star<D: Number>(&self, xi_star: D) -> D {
        xi_star.cbrt() * self.omega_star
    }

    /// ξ* at temperature T given as ln T (eq. (15) [eq:15]: ξ* ∝ T^{−3/2}).
    pub fn xi_star_at<D: Number>(&self, ln_temperature: D) -> D {
        (ln_temperature * -1.5).exp() * self.xi_unit
    }

    /// (drag rate γ*/M_i^β, noise rate ξ*/M_i^{λ−1}) of both species at ξ*.
    pub fn rates<D: Number>(&self, xi_star: D) -> ([D; 2], [D; 2]) {
        let gamma = self.gamma_star(xi_star);
        ([gamma / self.m_beta[0], gamma / self.m_beta[1]], [xi_star / self.m_lambda1[0], xi_star / self.m_lambda1[1]])
    }
}

/// How the cumulant equation treats the product ζ_i*(1 + λ_i/2) of eq. (28) [eq:28].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Product {
    /// As eq. (28) [eq:28] writes it (the transient).
    Full,
    /// Linear in λ: ζ_i0(1 + λ_i/2) + ζ_ii λ_i + ζ_ij λ_j (the steady solver's HCS; it differs from the full
    /// product at O(λ²)). Defined for the linear closures, whose coefficients it reads.
    Linearised,
}

/// Every rate of eqs. (18) [eq:18], (28) [eq:28] at one state (χ_1, λ, ξ*), generic over the number type.
#[derive(Debug, Clone, Copy)]
pub struct Rates<D> {
    pub dimension: usize,
    pub x: [f64; 2],
    pub chi: [D; 2],
    pub theta: [D; 2],
    pub lambda: [D; 2],
    pub moments: ClosureMoments<D>,
    /// γ*/M_i^β (zero without a bath).
    pub drag: [D; 2],
    /// ξ*/M_i^{λ−1} (zero without a bath).
    pub noise: [D; 2],
}

/// The closure-independent part of the reduced kinetics of one model: the collision parameters and the bath.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub params: CollisionParameters,
    /// The bath; `None` for the undriven (HCS) problem.
    pub drive: Option<Drive>,
}

impl Frame {
    /// χ_1, χ_2 from ln(T_1/T_2) ([`chis`]).
    pub fn chis<D: Number>(&self, ln_tau: D) -> [D; 2] {
        chis(self.params.x, ln_tau)
    }

    /// ln(T_1/T_2) from χ_1.
    pub fn ln_tau(&self, chi1: f64) -> f64 {
        ln_tau(self.params.x, chi1)
    }

    /// ξ* at temperature T given as ln T (eq. (15) [eq:15]); without a bath zero, as ln T · 0.
    pub fn xi_star_at<D: Number>(&self, ln_temperature: D) -> D {
        match self.drive {
            Some(dr) => dr.xi_star_at(ln_temperature),
            None => ln_temperature * 0.0,
        }
    }

    /// The rates at (ln(T_1/T_2), λ, ξ*) with the collision moments `moments(θ)` returns, and what else it
    /// returns with them (the higher-degree moments of a closure); `xi_star` is ignored without a bath.
    pub fn rates_with<D: Number, E>(
        &self,
        ln_tau: D,
        lambda: [D; 2],
        xi_star: D,
        moments: impl FnOnce([D; 2]) -> (ClosureMoments<D>, E),
    ) -> (Rates<D>, E) {
        let chi = self.chis(ln_tau);
        let theta = thetas(self.params.big_m, chi);
        let (moments, extra) = moments(theta);
        let (drag, noise) = match self.drive {
            Some(dr) => dr.rates(xi_star),
            None => ([D::from(0.0); 2], [D::from(0.0); 2]),
        };
        (Rates { dimension: self.params.dimension, x: self.params.x, chi, theta, lambda, moments, drag, noise }, extra)
    }

    /// ξ* from the steady unknown ln ξ* (driven); without a bath the unknown is a placeholder, passed on.
    pub fn steady_xi_star<D: Number>(&self, ln_xi: D) -> D {
        if self.drive.is_some() { ln_xi.exp() } else { ln_xi }
    }

    /// [`Frame::frequency`] of both species.
    pub fn frequencies<D: Number>(&self, theta: [D; 2]) -> [D; 2] {
        [self.frequency(0, theta), self.frequency(1, theta)]
    }

    /// A positive collision-frequency scale of species i at (θ_i, θ_j), used to make residuals relative.
    pub fn frequency<D: Number>(&self, i: usize, theta: [D; 2]) -> D {
        let p = &self.params;
        let j = 1 - i;
        let own = theta[i].sqrt().recip() * (p.x[i] * p.g[i][i] * p.size_factor[i][i]);
        let cross = ((theta[i] + theta[j]) / (theta[i] * theta[j])).sqrt() * (p.x[j] * p.g[i][j] * p.size_factor[i][j]);
        (own + cross) * p.prefactor
    }
}

/// The reduced kinetics of one model: its [`Frame`] and a collision-moment [`Closure`].
#[derive(Debug, Clone, PartialEq)]
pub struct Kinetics<C> {
    pub frame: Frame,
    pub closure: C,
}

impl<C: Closure> Kinetics<C> {
    /// The kinetics of a model with a closure. A collisionless driven model (φ = 0) has ω* = ∞: the methods reject
    /// it with a typed error before they build the kinetics (`steady::System::new`, `transient::Transient::new`).
    pub fn new(params: CollisionParameters, bath: Option<(&Bath, &Mixture)>, closure: C) -> Kinetics<C> {
        Kinetics { frame: Frame { params, drive: bath.map(|(b, m)| Drive::new(b, m)) }, closure }
    }

    /// Length of the time map's state y = (ln T, ln(T_1/T_2), the closure's Sonine coefficients).
    pub fn state_len(&self) -> usize {
        2 + self.closure.sonine_unknowns()
    }

    /// All rates at (ln(T_1/T_2), Sonine coefficients, ξ*); `xi_star` is ignored without a bath.
    pub fn rates<D: Number>(&self, ln_tau: D, sonine: &[D], xi_star: D) -> Rates<D> {
        let p = &self.frame.params;
        self.frame
            .rates_with(ln_tau, [sonine[0], sonine[1]], xi_star, |theta| (self.closure.moments(p, theta, sonine), ()))
            .0
    }

    /// The time map d y/dτ in collision time τ (module docs) into `dy`: the right-hand side of the transient
    /// problem, whose fixed points are the steady states. `y` and `dy` have [`Kinetics::state_len`] components.
    pub fn time_map<D: Number>(&self, y: &[D], dy: &mut [D]) {
        self.closure.time_map(&self.frame, y, dy)
    }

    /// The steady residuals at (ln(T_1/T_2), Sonine coefficients, ln ξ*) into `f` ([`Closure::steady_residuals`]).
    pub fn steady_residuals<D: Number>(&self, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        self.closure.steady_residuals(&self.frame, ln_tau, sonine, ln_xi, f)
    }
}

impl<D: Number> Rates<D> {
    /// The time map at this state: (d ln T/dτ, d ln(T_1/T_2)/dτ, dλ_1/dτ, dλ_2/dτ) = (−Λ*, Λ_2*/χ_2 − Λ_1*/χ_1,
    /// eq. (28) [eq:28] for i = 1, 2), Λ* = x_1Λ_1* + x_2Λ_2* (eqs. (16) [eq:16], (18) [eq:18], (21) [eq:21]).
    pub fn time_map(&self) -> [D; 4] {
        let big_lambda = [self.energy_rate(0), self.energy_rate(1)];
        let total = big_lambda[0] * self.x[0] + big_lambda[1] * self.x[1];
        [
            -total,
            big_lambda[1] / self.chi[1] - big_lambda[0] / self.chi[0],
            self.cumulant_rate(0, Product::Full),
            self.cumulant_rate(1, Product::Full),
        ]
    }

    /// Λ_i* of eq. (18) [eq:18].
    pub fn energy_rate(&self, i: usize) -> D {
        energy_rate(self.chi[i], self.drag[i], self.noise[i], self.moments.zeta[i])
    }

    /// ζ_i*(1 + λ_i/2), whole or linearised.
    fn zeta_product(&self, i: usize, product: Product) -> D {
        let l = self.lambda;
        match product {
            Product::Full => self.moments.zeta[i] * (l[i] * 0.5 + 1.0),
            Product::Linearised => {
                let s = &self.moments.coefficients.species[i];
                s.zeta0 * (l[i] * 0.5 + 1.0) + s.zeta_self * l[i] + s.zeta_other * l[1 - i]
            }
        }
    }

    /// dλ_i/dτ of eq. (28) [eq:28] ([`cumulant_rate`]), with the product ζ_i*(1 + λ_i/2) as chosen.
    pub fn cumulant_rate(&self, i: usize, product: Product) -> D {
        match product {
            Product::Full => cumulant_rate(
                self.dimension,
                self.chi[i],
                self.theta[i],
                self.lambda[i],
                self.noise[i],
                self.moments.zeta[i],
                self.moments.sigma[i],
            ),
            Product::Linearised => {
                cumulant_source(self.dimension, self.theta[i], self.zeta_product(i, product), self.moments.sigma[i])
                    * 4.0
                    - self.noise[i] * self.lambda[i] * 2.0 / self.chi[i]
            }
        }
    }

    /// The HCS cumulant condition, dλ_i/dτ/4 without a bath: ζ_i*(1 + λ_i/2) + 2θ_i²Σ_i/(d(d+2)).
    pub fn hcs_cumulant(&self, i: usize, product: Product) -> D {
        cumulant_source(self.dimension, self.theta[i], self.zeta_product(i, product), self.moments.sigma[i])
    }

    /// The steady cumulant equation on Λ_i* = 0 ([`steady_cumulant`]).
    pub fn steady_cumulant(&self, i: usize) -> D {
        steady_cumulant(
            self.dimension,
            self.theta[i],
            self.lambda[i],
            self.drag[i],
            self.moments.zeta[i],
            self.moments.sigma[i],
        )
    }

    /// ζ* = Σ_i x_i χ_i ζ_i*, eq. [zeta].
    pub fn cooling_rate(&self) -> D {
        self.chi[0] * self.x[0] * self.moments.zeta[0] + self.chi[1] * self.x[1] * self.moments.zeta[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    /// On Λ_1* = Λ_2* = 0 the time map's cumulant rate is 4 × the steady cumulant equation (module docs): the
    /// identity that makes the steady state the time map's fixed point. Checked off the steady state, at a
    /// state where ξ* is chosen so that Λ_1* = 0 and the noise rate of species 2 is replaced to make Λ_2* = 0.
    #[test]
    fn steady_cumulant_is_the_time_map_on_the_energy_shell() {
        let model = Scene::default_scene().to_model().unwrap();
        let k = Kinetics::new(
            model.collision_parameters(),
            model.bath.as_ref().map(|b| (b, &model.mixture)),
            FirstSonineLinear,
        );
        let r = k.rates(0.3f64, &[0.05, -0.02], 0.4);
        for i in 0..2 {
            // The noise rate that makes Λ_i* = 0: ξ*/M^{λ−1} = χ_i (2γ*/M^β + ζ_i*).
            let shell = Rates {
                noise: [
                    r.chi[0] * (2.0 * r.drag[0] + r.moments.zeta[0]),
                    r.chi[1] * (2.0 * r.drag[1] + r.moments.zeta[1]),
                ],
                ..r
            };
            assert!(shell.energy_rate(i).abs() < 1e-14);
            let lhs = shell.cumulant_rate(i, Product::Full);
            let rhs = 4.0 * shell.steady_cumulant(i);
            assert!((lhs - rhs).abs() < 1e-13 * (1.0 + rhs.abs()), "{lhs} vs {rhs}");
            // Off the shell they differ (the identity needs Λ_i* = 0).
            assert!((r.cumulant_rate(i, Product::Full) - 4.0 * r.steady_cumulant(i)).abs() > 1e-3);
        }
    }

    /// The second-Sonine analogue: on the energy shell (Λ_i* = 0) and at dλ_i/dτ = 0 the a3 rate of the time
    /// map is the steady sixth-degree equation, at an arbitrary (non-steady) state; off the shell they differ.
    /// And a3 feeds back: the second-Sonine ζ_i*, Σ_i at a3 ≠ 0 differ from the paper's closure.
    #[test]
    fn steady_sixth_is_the_a3_rate_on_the_energy_shell() {
        let model = Scene::default_scene().to_model().unwrap();
        let k = model.kinetics(SecondSonine::new(&model.collision_parameters()));
        let (r, six) = k.closure.rates(&k.frame, 0.3f64, &[0.05, -0.02, 0.01, -0.03], 0.4);
        let shell = Rates {
            noise: [r.chi[0] * (2.0 * r.drag[0] + r.moments.zeta[0]), r.chi[1] * (2.0 * r.drag[1] + r.moments.zeta[1])],
            ..r
        };
        for i in 0..2 {
            assert!(shell.energy_rate(i).abs() < 1e-14);
            let (lhs, rhs) = (six.a3_rate(&shell, i, 0.0), six.steady_sixth(&shell, i));
            assert!((lhs - rhs).abs() < 1e-13 * (1.0 + rhs.abs()), "{lhs} vs {rhs}");
            assert!(rhs.abs() > 1e-3, "not vacuous");
            assert!((six.a3_rate(&r, i, 0.0) - six.steady_sixth(&r, i)).abs() > 1e-3);
        }
        let linear = model.kinetics(FirstSonineLinear).rates(0.3f64, &[0.05, -0.02], 0.4);
        assert!((linear.moments.zeta[1] - r.moments.zeta[1]).abs() > 1e-6);
        assert!((linear.moments.sigma[1] - r.moments.sigma[1]).abs() > 1e-6);
        assert_eq!(six.zeta_a3[1], r.moments.zeta[1] - linear.moments.zeta[1]);
    }

    /// The two treatments of the HCS product ζ_i*(1 + λ_i/2) differ by the dropped O(λ²) terms
    /// (ζ_ii λ_i + ζ_ij λ_j) λ_i/2 exactly, and the Maxwellian closure is the linear one at λ = 0.
    #[test]
    fn linearised_product_drops_exactly_the_quadratic_terms() {
        let mut scene = Scene::default_scene();
        scene.bath = None;
        let model = scene.to_model().unwrap();
        let k = model.kinetics(FirstSonineLinear);
        for lambda in [[0.1, -0.05], [0.01, -0.005]] {
            let r = k.rates(0.2f64, &lambda, 0.0);
            for i in 0..2 {
                let s = &r.moments.coefficients.species[i];
                let dropped = (s.zeta_self * lambda[i] + s.zeta_other * lambda[1 - i]) * lambda[i] * 0.5;
                let difference = r.hcs_cumulant(i, Product::Full) - r.hcs_cumulant(i, Product::Linearised);
                assert!((difference - dropped).abs() < 1e-15, "{difference} vs {dropped}");
                assert!(dropped.abs() > 0.0);
            }
        }
        let maxwellian = model.kinetics(Maxwellian).rates(0.2f64, &[0.3, 0.3], 0.0);
        let linear = k.rates(0.2f64, &[0.0, 0.0], 0.0);
        assert_eq!(maxwellian.moments.zeta, linear.moments.zeta);
        assert_eq!(maxwellian.moments.sigma, linear.moments.sigma);
    }
}
