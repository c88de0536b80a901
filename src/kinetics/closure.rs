//! The collision-moment closures: where ζ_i* and Σ_i come from, which Sonine coefficients they add to the state
//! and which equations close them (module docs of [`crate::kinetics`], "Closures").
//!
//! A [`Closure`] owns its unknowns: the state of the time map is y = (ln T, ln(T_1/T_2), s) and the steady
//! unknowns are (ln(T_1/T_2), s, ln ξ*) with s the closure's [`Closure::sonine_unknowns`] Sonine coefficients
//! (λ_1, λ_2 first; a3_1, a3_2 follow for the second Sonine). The closure gives the collision moments at a
//! state, the steady residuals and the time map, generic over the number type; the solvers are written once
//! over any state size. [`AnyClosure`] is the closure chosen at run time.

use super::{Frame, Product, Rates};
use crate::mixture::CollisionParameters;
use crate::moments::nonlinear::Nonlinear;
use crate::moments::{Coefficients, closed};

pub use crate::number::Number;

/// The collision moments at one state and the Appendix coefficients they came from.
#[derive(Debug, Clone, Copy)]
pub struct ClosureMoments<D> {
    /// ζ_i* (eq. [zetaired]).
    pub zeta: [D; 2],
    /// Σ_i (eq. (29) [eq:29]).
    pub sigma: [D; 2],
    /// The twelve coefficients at θ (the linear closures are built from them).
    pub coefficients: Coefficients<D>,
}

/// A closure of the collision moments: its Sonine unknowns, its moments and its equations. Every closure states
/// its time map and steady residuals; those whose Sonine coefficients are λ_1, λ_2 use
/// [`first_sonine_time_map`] and [`first_sonine_steady`].
pub trait Closure {
    /// How many Sonine coefficients the closure adds to (ln T or ln ξ*, ln(T_1/T_2)).
    fn sonine_unknowns(&self) -> usize;

    /// Whether the steady state solves for the Sonine coefficients; `false` when the approximation sets them to
    /// zero in the steady state (the time map still carries them).
    fn steady_sonine(&self) -> bool {
        true
    }

    /// The treatment of the HCS product ζ_i*(1 + λ_i/2) that matches the order of the closure: linearised for
    /// the closures linear in the Sonine coefficients, whole for the non-linear first Sonine.
    fn hcs_product(&self) -> Product {
        Product::Linearised
    }

    /// ζ_i*, Σ_i at (θ_1, θ_2) and the Sonine coefficients `sonine` ([`Closure::sonine_unknowns`] of them).
    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D>;

    /// The time map d y/dτ at y = (ln T, ln(T_1/T_2), Sonine coefficients) into `dy`.
    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]);

    /// The steady residuals at (ln(T_1/T_2), Sonine coefficients, ln ξ*) into `f`: with a bath
    /// (Λ_1*, Λ_2*, then one equation per Sonine coefficient), without one (ζ_1* − ζ_2*, then the same), each
    /// divided by a positive rate scale. `ln_xi` is a placeholder without a bath.
    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]);
}

/// The time map of a closure whose Sonine coefficients are λ_1, λ_2: eqs. (18) [eq:18], (21) [eq:21],
/// (28) [eq:28] ([`Rates::time_map`]) with the closure's moments.
pub fn first_sonine_time_map<C: Closure, D: Number>(closure: &C, k: &Frame, y: &[D], dy: &mut [D]) {
    debug_assert_eq!(closure.sonine_unknowns(), 2);
    let xi = k.xi_star_at(y[0]);
    let sonine = &y[2..];
    let (r, ()) = k.rates_with(y[1], [y[2], y[3]], xi, |theta| (closure.moments(&k.params, theta, sonine), ()));
    dy.copy_from_slice(&r.time_map());
}

/// The steady residuals of a closure whose Sonine coefficients are λ_1, λ_2 ([`first_sonine_residuals`] with
/// the closure's moments and `equations`).
pub fn first_sonine_steady<C: Closure, D: Number>(
    closure: &C,
    k: &Frame,
    (ln_tau, sonine, ln_xi): (D, &[D], D),
    equations: impl Fn(&Rates<D>, usize) -> (D, D),
    f: &mut [D],
) {
    debug_assert_eq!(closure.sonine_unknowns(), 2);
    let xi = k.steady_xi_star(ln_xi);
    let (r, ()) =
        k.rates_with(ln_tau, [sonine[0], sonine[1]], xi, |theta| (closure.moments(&k.params, theta, sonine), ()));
    first_sonine_residuals(k, &r, k.frequencies(r.theta), closure.hcs_product(), equations, f);
}

/// The steady equations of species i derived from eqs. (18) [eq:18], (28) [eq:28]: Λ_i* = 0 and eq. (28) on
/// it ([`Rates::energy_rate`], [`Rates::steady_cumulant`]).
pub fn derived_equations<D: Number>(r: &Rates<D>, i: usize) -> (D, D) {
    (r.energy_rate(i), r.steady_cumulant(i))
}

/// The first four (driven) or three (HCS) steady residuals of [`Closure::steady_residuals`] at the rates `r`:
/// driven, Λ_i* over ξ*/M_i^{λ−1} + χ_i ν_i and the steady cumulant equation over ν_i + γ*/M_i^β; without a
/// bath, (ζ_1* − ζ_2*)/(ν_1 + ν_2) and eq. (28) [eq:28] without the bath over ν_i, the product as `product`
/// asks. ν_i is [`Frame::frequencies`]. `equations(r, i)` gives the energy and cumulant equations of species i:
/// [`derived_equations`], or the paper's printed ones (`steady::printed`).
pub fn first_sonine_residuals<D: Number>(
    k: &Frame,
    r: &Rates<D>,
    nu: [D; 2],
    product: Product,
    equations: impl Fn(&Rates<D>, usize) -> (D, D),
    f: &mut [D],
) {
    match k.drive {
        Some(_) => {
            for i in 0..2 {
                let (e, c) = equations(r, i);
                f[i] = e / (r.noise[i] + r.chi[i] * nu[i]);
                f[2 + i] = c / (nu[i] + r.drag[i]);
            }
        }
        None => {
            f[0] = (r.moments.zeta[0] - r.moments.zeta[1]) / (nu[0] + nu[1]);
            for i in 0..2 {
                f[1 + i] = r.hcs_cumulant(i, product) / nu[i];
            }
        }
    }
}

/// The moments of Maxwellians at the partial temperatures (λ_i = 0 in eqs. (31) [eq:31], (31.1) [eq:31.1]):
/// ζ_i* = ζ_i0, Σ_i = Σ_i0. The steady state has λ_i = 0; the time map carries λ_i, which the moments ignore.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Maxwellian;

impl Closure for Maxwellian {
    fn sonine_unknowns(&self) -> usize {
        2
    }

    fn steady_sonine(&self) -> bool {
        false
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], _: &[D]) -> ClosureMoments<D> {
        let c = closed::at_theta(p, theta);
        ClosureMoments {
            zeta: [c.species[0].zeta0, c.species[1].zeta0],
            sigma: [c.species[0].sigma0, c.species[1].sigma0],
            coefficients: c,
        }
    }

    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        first_sonine_time_map(self, k, y, dy)
    }

    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        first_sonine_steady(self, k, (ln_tau, sonine, ln_xi), derived_equations, f)
    }
}

/// First Sonine approximation (eq. (23) [eq:23]) linear in λ: eqs. (31) [eq:31], (31.1) [eq:31.1] with the
/// Appendix A coefficients (`moments::closed`), as audited. The paper's closure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FirstSonineLinear;

impl Closure for FirstSonineLinear {
    fn sonine_unknowns(&self) -> usize {
        2
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        let c = closed::at_theta(p, theta);
        let lambda = [sonine[0], sonine[1]];
        ClosureMoments {
            zeta: [c.zeta(0, lambda), c.zeta(1, lambda)],
            sigma: [c.sigma(0, lambda), c.sigma(1, lambda)],
            coefficients: c,
        }
    }

    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        first_sonine_time_map(self, k, y, dy)
    }

    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        first_sonine_steady(self, k, (ln_tau, sonine, ln_xi), derived_equations, f)
    }
}

/// First Sonine approximation (eq. (23) [eq:23]) without linearisation: ζ_i*, Σ_i exactly quadratic in λ
/// (`moments::nonlinear`, docs/beyond-sonine.md Sec. 1), with the coefficient tables of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstSonineNonlinear(Box<Nonlinear>);

impl FirstSonineNonlinear {
    /// The closure of a model (builds its κ- and d-only tables).
    pub fn new(p: &CollisionParameters) -> FirstSonineNonlinear {
        FirstSonineNonlinear(Box::new(Nonlinear::new(p)))
    }
}

impl Closure for FirstSonineNonlinear {
    fn sonine_unknowns(&self) -> usize {
        2
    }

    /// Whole: the point of the closure is to keep the O(λ²) terms.
    fn hcs_product(&self) -> Product {
        Product::Full
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        let c = closed::at_theta(p, theta);
        let m = self.0.moments_at_theta(&c, theta, [sonine[0], sonine[1]]);
        ClosureMoments { zeta: m.zeta, sigma: m.sigma, coefficients: c }
    }

    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        first_sonine_time_map(self, k, y, dy)
    }

    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        first_sonine_steady(self, k, (ln_tau, sonine, ln_xi), derived_equations, f)
    }
}
