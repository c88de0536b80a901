//! The steady equations of one model and approximation, their unknowns ([`Layout`]) and the Newton stages.

use crate::bath::Bath;
use crate::error::{Error, Result};
use crate::kinetics::{Closure, Kinetics, Number};

use super::AnyClosure;
use crate::mixture::CollisionParameters;
use crate::mixture::Mixture;
use crate::model::Model;
use crate::moments::closed;
use crate::newton::{self, Equations, MAX_UNKNOWNS, NewtonOptions, NewtonReport};

use super::{Approximation, Driving, SteadyState};

/// Where the unknowns and the residuals of a steady system sit. Unknowns: ln(T1/T2), the first two Sonine
/// coefficients (lambda_1, lambda_2), ln xi* when driven, then the closure's further Sonine coefficients (the
/// order of the first-Sonine system, which the others extend). Residuals: the balance equations (Lambda_1*,
/// Lambda_2* driven; zeta_1* - zeta_2* in the HCS), then one equation per Sonine coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    pub driven: bool,
    /// Sonine coefficients among the unknowns (zero in the Maxwellian stage).
    pub sonine: usize,
}

impl Layout {
    /// The index of ln(T1/T2).
    pub const LN_TAU: usize = 0;

    /// The number of unknowns (and of residuals).
    pub fn unknowns(&self) -> usize {
        1 + usize::from(self.driven) + self.sonine
    }

    /// The index of ln xi* (driven only): after lambda_1, lambda_2.
    pub fn ln_xi(&self) -> Option<usize> {
        self.driven.then(|| 1 + self.sonine.min(2))
    }

    /// The index of Sonine coefficient k (lambda_1, lambda_2, then the closure's own).
    pub fn sonine_index(&self, k: usize) -> usize {
        if k < 2 { 1 + k } else { 1 + k + usize::from(self.driven) }
    }

    /// The number of balance equations, which come first among the residuals.
    pub fn balance_equations(&self) -> usize {
        1 + usize::from(self.driven)
    }
}

/// The steady-state equations of one model, ready to be evaluated on any dual type: the fixed point of the
/// reduced kinetics ([`crate::kinetics`]), or, for [`Approximation::Printed`], the paper's printed steady
/// equations ([`super::printed`]).
#[derive(Debug, Clone)]
pub struct System {
    pub params: CollisionParameters,
    pub driving: Option<Driving>,
    pub approximation: Approximation,
    kinetics: Kinetics<AnyClosure>,
    bath: Option<(Bath, Mixture)>,
}

/// One Newton stage of a [`System`]: the unknowns of `layout`, the Sonine coefficients it lacks held at zero.
struct Stage<'a> {
    system: &'a System,
    layout: Layout,
}

impl Equations for Stage<'_> {
    fn unknowns(&self) -> usize {
        self.layout.unknowns()
    }

    fn residuals<D: Number>(&self, x: &[D], f: &mut [D]) {
        let full = self.system.layout(true);
        let zero = x[Layout::LN_TAU] * 0.0;
        // On the stack: this runs once per Newton evaluation (the full system has at most MAX_UNKNOWNS).
        let mut sonine = [zero; MAX_UNKNOWNS];
        for (k, s) in sonine[..self.layout.sonine].iter_mut().enumerate() {
            *s = x[self.layout.sonine_index(k)];
        }
        let ln_xi = self.layout.ln_xi().map_or(zero, |i| x[i]);
        let mut all = [zero; MAX_UNKNOWNS];
        self.system.residuals(x[Layout::LN_TAU], &sonine[..full.sonine], ln_xi, &mut all[..full.unknowns()]);
        let n = self.layout.balance_equations();
        f[..n].copy_from_slice(&all[..n]);
        f[n..].copy_from_slice(&all[n..n + self.layout.sonine]);
    }
}

impl System {
    /// Set up the equations; fails for a driven scene without collisions (phi = 0).
    pub fn new(model: &Model, approximation: Approximation) -> Result<System> {
        System::with_order(model, approximation, super::DEFAULT_ORDER)
    }

    /// [`System::new`] with the order K of `sonine-n` (ignored by the other approximations).
    pub fn with_order(model: &Model, approximation: Approximation, order: usize) -> Result<System> {
        if let (Some(b), true) = (model.bath, model.mixture.number_density <= 0.0) {
            return Err(Error::Unsupported(format!(
                "volume_fraction = 0: no collisions, so the reduced variables xi*, omega* are undefined; \
                 each species sits at its bath temperature T_i = xi_b^2 m_i^(1+beta-lambda)/(2 gamma_b) = [{:.6e}, {:.6e}]",
                b.bare_temperature(model.mixture.mass(0)),
                b.bare_temperature(model.mixture.mass(1))
            )));
        }
        let params = model.collision_parameters();
        let closure = approximation.closure_of_order(&params, order)?;
        let kinetics = Kinetics::new(params, model.bath.as_ref().map(|b| (b, &model.mixture)), closure);
        Ok(System {
            params: kinetics.frame.params,
            driving: kinetics.frame.drive,
            approximation,
            kinetics,
            bath: model.bath.map(|b| (b, model.mixture.clone())),
        })
    }

    /// The approximation's closure.
    pub fn closure(&self) -> &AnyClosure {
        &self.kinetics.closure
    }

    /// The unknowns of the full system (`full`) or of the Maxwellian stage (no Sonine coefficients).
    pub fn layout(&self, full: bool) -> Layout {
        let sonine = if full { self.kinetics.closure.sonine_unknowns() } else { 0 };
        Layout { driven: self.driving.is_some(), sonine }
    }

    /// chi_1, chi_2 from ln(T1/T2) ([`crate::kinetics::chis`]).
    pub fn chis<D: Number>(&self, ln_tau: D) -> [D; 2] {
        self.kinetics.frame.chis(ln_tau)
    }

    /// The residuals of the full system at (ln tau, Sonine coefficients, ln xi*) into `f` (in the order of
    /// [`Layout`]; `ln_xi` is a placeholder for the HCS): [`Closure::steady_residuals`].
    pub fn residuals<D: Number>(&self, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        self.kinetics.steady_residuals(ln_tau, sonine, ln_xi, f)
    }

    /// Newton on the full system (`full`) or on its Maxwellian stage, from `x0` (in the order of [`Layout`]).
    pub fn solve_stage(&self, full: bool, x0: &[f64], options: &NewtonOptions) -> NewtonReport {
        newton::solve(&Stage { system: self, layout: self.layout(full) }, x0, options)
    }

    /// Maxwellian start: tau = 1 and xi* from Lambda* = 0 at chi = 1, lambda = 0 (a cubic in xi*^{1/3}).
    /// Returns (ln tau, ln xi*) (ln xi* = 0 for the HCS).
    pub fn maxwellian_start(&self) -> (f64, f64) {
        let Some(dr) = self.driving else { return (0.0, 0.0) };
        let p = &self.params;
        let c = closed::at_theta(p, [p.big_m[0], p.big_m[1]]);
        // sum_i x_i (2 omega* u / M_i^beta - u^3 / M_i^{lambda-1} + zeta_i0) = a u - b u^3 + c0 = 0.
        let a: f64 = (0..2).map(|i| p.x[i] * 2.0 * dr.omega_star / p.big_m[i].powf(dr.beta)).sum();
        let b: f64 = (0..2).map(|i| p.x[i] / p.big_m[i].powf(dr.lambda - 1.0)).sum();
        let c0: f64 = (0..2).map(|i| p.x[i] * c.species[i].zeta0).sum::<f64>().max(0.0);
        // f(u) = a u - b u^3 + c0 is concave for u > 0 and decreasing beyond sqrt(a/(3b)): Newton from the right.
        let mut u = 2.0 * (a / b).sqrt().max((c0 / b).cbrt()).max(1e-300);
        for _ in 0..200 {
            let f = a * u - b * u.powi(3) + c0;
            let df = a - 3.0 * b * u * u;
            let next = u - f / df;
            if !(next.is_finite() && next > 0.0) || (next - u).abs() <= 1e-15 * u {
                break;
            }
            u = next;
        }
        (0.0, 3.0 * u.ln())
    }

    /// Assemble the reported state from the unknowns `x` of `layout`.
    pub(super) fn state(
        &self,
        layout: &Layout,
        x: &[f64],
        iterations: usize,
        evaluations: usize,
        residual: f64,
    ) -> SteadyState {
        let ln_tau = x[Layout::LN_TAU];
        let sonine: Vec<f64> = (0..layout.sonine).map(|k| x[layout.sonine_index(k)]).collect();
        let lambda = if layout.sonine >= 2 { [sonine[0], sonine[1]] } else { [0.0; 2] };
        let chi = self.chis(ln_tau);
        let c = closed::at_chi1(&self.params, chi[0]);
        let series = match (&self.kinetics.closure, layout.sonine > 0) {
            (AnyClosure::SonineSeries(c), true) => Some(c),
            _ => None,
        };
        let zeta = match self.approximation {
            // The closures linear in lambda: their linear forms at chi_1 (eq. (31) [eq:31]), from the reported
            // coefficients.
            Approximation::Maxwellian | Approximation::Sonine | Approximation::Printed => {
                [c.zeta(0, lambda), c.zeta(1, lambda)]
            }
            Approximation::SonineNonlinear | Approximation::Sonine2 | Approximation::SonineN => {
                self.kinetics.rates(ln_tau, &sonine, 1.0).moments.zeta
            }
        };
        let xi_star = layout.ln_xi().map(|i| x[i].exp());
        let temperature = match (&self.bath, xi_star) {
            (Some((b, m)), Some(xi)) => Some(b.temperature(m, xi)),
            _ => None,
        };
        SteadyState {
            approximation: self.approximation,
            temperature_ratio: ln_tau.exp(),
            chi,
            lambda,
            a3: sonine.get(2..4).and_then(|a3| <[f64; 2]>::try_from(a3).ok()),
            order: series.map(|c| c.order()),
            sonine_coefficients: series.map(|c| {
                let a = c.coefficients(&sonine);
                [a[0][..c.order() - 1].to_vec(), a[1][..c.order() - 1].to_vec()]
            }),
            xi_star,
            omega_star: self.driving.map(|d| d.omega_star),
            temperature,
            zeta,
            cooling_rate: self.params.x[0] * chi[0] * zeta[0] + self.params.x[1] * chi[1] * zeta[1],
            coefficients: c,
            iterations,
            evaluations,
            residual,
        }
    }
}
