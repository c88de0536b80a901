//! Homogeneous steady state (Sec. III.B): chi_1, lambda_1, lambda_2 and xi* from Lambda_1* = Lambda_2* = 0
//! (eq. (18) [eq:18]) and the steady cumulant equations derived from eq. (28) [eq:28], solved by Newton's method with the
//! Jacobian from `num-dual`. Also the undriven homogeneous cooling state (HCS) and the pure-noise bath.
//!
//! The steady cumulant equation used here (derivation in `proofs/eq-lambda1.md`): with Lambda_i* = 0, eq. (28) [eq:28]
//! reduces exactly to
//! `zeta_i* - gamma* lambda_i / M_i^beta + 2 theta_i^2 Sigma_i / (d(d+2)) = 0`, which is linear in lambda once
//! zeta_i* and Sigma_i are (eqs. (31) [eq:31], (31.1) [eq:31.1]). The printed eqs. [lambda1]-[lambda2] differ; they are reachable
//! as [`Approximation::Printed`]. In the HCS (no bath), eq. (28) [eq:28] with xi* = gamma* = 0 linearised in lambda
//! gives `zeta_i0 (1 + lambda_i/2) + zeta_ii lambda_i + zeta_ij lambda_j + 2 theta_i^2 Sigma_i / (d(d+2)) = 0`.
//!
//! Beyond the first Sonine approximation (docs/beyond-sonine.md): [`Approximation::SonineNonlinear`]
//! solves the same equations with zeta_i*, Sigma_i quadratic in lambda (and the HCS product kept whole);
//! [`Approximation::Sonine2`] adds the unknowns a3_1, a3_2 and the sixth-degree moment equations
//! (`kinetics::Sixth::steady_sixth` on Lambda_i* = 0, `Sixth::hcs_sixth` without a bath).
//!
//! # Solver
//! The equations and their unknowns come from the approximation's closure ([`crate::kinetics::Closure`]); the
//! unknowns are (ln tau, the closure's Sonine coefficients, ln xi*) in the order of [`Layout`]. One staged solve
//! serves every closure: Newton on the Maxwellian problem (ln tau and ln xi* driven, ln tau in the HCS, every
//! Sonine coefficient zero), then Newton on the full system from there ([`System::solve_stage`]). The HCS has
//! its own fallbacks (`hcs.rs`).

use serde::Serialize;

use crate::error::{Error, Result};
use crate::kinetics::{
    Closure, Drive, FirstSonineLinear, FirstSonineNonlinear, Maxwellian, SecondSonine, SonineSeries,
};
use crate::mixture::CollisionParameters;
use crate::model::Model;
use crate::moments::Coefficients;
use crate::newton::{NewtonOptions, NewtonReport};

mod closures;
mod hcs;
pub mod printed;
mod series;
mod system;

pub use closures::AnyClosure;
pub use system::{Layout, System};

crate::named::named_enum! {
    /// Which approximation to the scaled distributions (the names of `--approximation`, JSON and Python).
    pub enum Approximation as "approximation" {
        /// lambda_i = 0: Maxwellians at the partial temperatures.
        Maxwellian = 0 => "maxwellian",
        /// First Sonine approximation, linear in lambda (eqs. (31) [eq:31], (31.1) [eq:31.1]), with the audited
        /// equations.
        Sonine = 1 => "sonine",
        /// The paper's printed eqs. [lambda1], [lambda2], [Lambda1=0] (drag term without chi_i) with the printed
        /// Appendix: kept to show the difference the audit makes.
        Printed = 2 => "printed",
        /// First Sonine without linearisation in lambda (`kinetics::FirstSonineNonlinear`): the same
        /// equations with zeta_i*, Sigma_i quadratic in lambda; the HCS keeps the product zeta_i*(1 + lambda_i/2)
        /// whole.
        SonineNonlinear = 3 => "sonine-nonlinear",
        /// Second Sonine (`kinetics::SecondSonine`): unknowns a3_1, a3_2 in addition, with the
        /// sixth-degree moment equations (`kinetics::Sixth::steady_sixth`, HCS: `Sixth::hcs_sixth` linearised).
        Sonine2 = 4 => "sonine2",
        /// The Sonine series to order K (`kinetics::SonineSeries`, `--order K`, default [`DEFAULT_ORDER`]):
        /// unknowns a_2..a_K of both species, one moment equation of degree 2k per species and k = 2..K, every
        /// bilinear collision term kept (K = 2 is `sonine-nonlinear`).
        SonineN = 5 => "sonine-n",
    }
}

/// The order K of `sonine-n` when none is given: at K = 6 T1/T2, lambda_i and a3_i are within 1.4e-4 of K = 8
/// at every state of the convergence study (the Fig. 1 state, the HCS in d = 2, 3, the 48 simulated points of
/// Figs. 3-5), half the smallest DSMC standard error of docs/beyond-sonine.md Sec. 8 (2.7e-4), at 0.9 ms a
/// cold solve (docs/beyond-sonine.md, Sec. 11).
pub const DEFAULT_ORDER: usize = 6;

/// The largest order K of `sonine-n`.
pub const MAX_ORDER: usize = crate::moments::sonine_n::MAX_SONINE_ORDER;

impl Approximation {
    /// The collision-moment closure of the approximation for a model's collision parameters (the closures
    /// beyond the first Sonine build their coefficient tables here).
    pub fn closure(self, p: &CollisionParameters) -> AnyClosure {
        self.closure_of_order(p, DEFAULT_ORDER).expect("the default order is supported")
    }

    /// [`Approximation::closure`] with the order K of `sonine-n` (ignored by the others);
    /// `Error::field("order", ..)` for K outside 2..=[`MAX_ORDER`].
    pub fn closure_of_order(self, p: &CollisionParameters, order: usize) -> Result<AnyClosure> {
        Ok(match self {
            Approximation::Maxwellian => AnyClosure::Maxwellian(Maxwellian),
            Approximation::Sonine => AnyClosure::FirstSonineLinear(FirstSonineLinear),
            Approximation::Printed => AnyClosure::Printed(printed::Printed),
            Approximation::SonineNonlinear => AnyClosure::FirstSonineNonlinear(FirstSonineNonlinear::new(p)),
            Approximation::Sonine2 => AnyClosure::SecondSonine(SecondSonine::new(p)),
            Approximation::SonineN => AnyClosure::SonineSeries(SonineSeries::new(p, order)?),
        })
    }

    /// The approximation whose system runs the Maxwellian stage of the solve: the same equations at zero Sonine
    /// coefficients, on the Maxwellian closure where the closure's higher terms would be evaluated for nothing.
    fn maxwellian_stage(self) -> Approximation {
        match self {
            Approximation::Maxwellian | Approximation::Sonine | Approximation::Printed => self,
            Approximation::SonineNonlinear | Approximation::Sonine2 | Approximation::SonineN => {
                Approximation::Maxwellian
            }
        }
    }

    /// The name of the full Newton solve in errors.
    fn solver(self, driven: bool) -> &'static str {
        match (self, driven) {
            (Approximation::Sonine2, true) => "Newton (second-Sonine steady state)",
            (Approximation::Sonine2, false) => "Newton (second-Sonine HCS)",
            (Approximation::SonineN, true) => "Newton (Sonine series steady state)",
            (Approximation::SonineN, false) => "Newton (Sonine series HCS)",
            (Approximation::Maxwellian, true) => "Newton (Maxwellian steady state)",
            (Approximation::Maxwellian, false) => "Newton (Maxwellian HCS)",
            (Approximation::Sonine | Approximation::Printed | Approximation::SonineNonlinear, true) => {
                "Newton (Sonine steady state)"
            }
            (Approximation::Sonine | Approximation::Printed | Approximation::SonineNonlinear, false) => {
                "Newton (Sonine HCS)"
            }
        }
    }
}

/// The steady (or HCS) state and how it was found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SteadyState {
    pub approximation: Approximation,
    /// T1/T2.
    pub temperature_ratio: f64,
    /// chi_i = T_i / T.
    pub chi: [f64; 2],
    /// Fourth cumulants lambda_i (eq. (26) [eq:26]).
    pub lambda: [f64; 2],
    /// Sixth-degree Sonine coefficients a3_i (second Sonine only; `None` and absent from JSON otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a3: Option<[f64; 2]>,
    /// The order K of `sonine-n` (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub order: Option<usize>,
    /// [[a_2, .., a_K] of species 1, the same of species 2] for `sonine-n` (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sonine_coefficients: Option<[Vec<f64>; 2]>,
    /// Reduced noise xi* (eq. (15) [eq:15]); `None` for the HCS.
    pub xi_star: Option<f64>,
    /// Reduced drag omega* (eq. omega); `None` for the HCS.
    pub omega_star: Option<f64>,
    /// Steady granular temperature T in T0; `None` for the HCS (it decays by Haff's law).
    pub temperature: Option<f64>,
    /// Reduced partial cooling rates zeta_i* (eq. [zetaired]) at the state, from the approximation's closure.
    pub zeta: [f64; 2],
    /// Total reduced cooling rate zeta* = sum_i x_i chi_i zeta_i* (eq. zeta).
    pub cooling_rate: f64,
    /// The twelve Appendix coefficients at the state.
    #[serde(skip)]
    pub coefficients: Coefficients<f64>,
    pub iterations: usize,
    pub evaluations: usize,
    /// Max-norm of the (relative) residual at the solution.
    pub residual: f64,
}

/// Solve the steady state of the model (the HCS when the model has no bath).
pub fn solve(model: &Model, approximation: Approximation) -> Result<SteadyState> {
    solve_with(model, approximation, &NewtonOptions::default())
}

/// [`solve`] with explicit solver settings: the Maxwellian stage, then the full system (module docs).
pub fn solve_with(model: &Model, approximation: Approximation, options: &NewtonOptions) -> Result<SteadyState> {
    solve_order(model, approximation, None, options)
}

/// [`solve_with`] with the order K of `sonine-n` (`None`: [`DEFAULT_ORDER`]); an order with another
/// approximation is `Error::field("order", ..)`. The Sonine series runs its own route (`series.rs`).
pub fn solve_order(
    model: &Model,
    approximation: Approximation,
    order: Option<usize>,
    options: &NewtonOptions,
) -> Result<SteadyState> {
    if approximation == Approximation::SonineN {
        return series::solve(model, order.unwrap_or(DEFAULT_ORDER), options);
    }
    if let Some(k) = order {
        return Err(Error::field(
            "order",
            format!("applies to the approximation sonine-n only, got order {k} with {approximation}"),
        ));
    }
    let system = System::new(model, approximation)?;
    let stage_approximation = approximation.maxwellian_stage();
    let own_stage = stage_approximation == approximation;
    let stage_system = if own_stage { None } else { Some(System::new(model, stage_approximation)?) };
    let stage_system = stage_system.as_ref().unwrap_or(&system);
    let driven = system.driving.is_some();
    let solves_sonine = system.closure().steady_sonine();
    // As a start for the full system the Maxwellian state need not be polished (driven).
    let stage_options = match (driven, solves_sonine) {
        (true, true) => NewtonOptions { tolerance: options.tolerance.max(1e-6), ..*options },
        (true, false) | (false, _) => *options,
    };
    let (ln_tau, ln_xi) = system.maxwellian_start();
    let start = if driven { vec![ln_tau, ln_xi] } else { vec![ln_tau] };
    let max = check(stage_system.solve_stage(false, &start, &stage_options), Approximation::Maxwellian.solver(driven))?;
    if !driven {
        return hcs::solve(model, &system, &max, options);
    }
    if !solves_sonine {
        return Ok(system.state(&system.layout(false), &max.x, max.iterations, max.evaluations, max.residual));
    }
    let layout = system.layout(true);
    let mut x0 = vec![0.0; layout.unknowns()];
    x0[Layout::LN_TAU] = max.x[Layout::LN_TAU];
    x0[layout.ln_xi().expect("driven")] = max.x[system.layout(false).ln_xi().expect("driven")];
    let full = check(system.solve_stage(true, &x0, options), approximation.solver(true))?;
    let (iterations, evaluations) = (max.iterations + full.iterations, max.evaluations + full.evaluations);
    Ok(system.state(&layout, &full.x, iterations, evaluations, full.residual))
}

pub(crate) fn check(r: NewtonReport, solver: &'static str) -> Result<NewtonReport> {
    if r.converged {
        Ok(r)
    } else {
        Err(Error::NoConvergence {
            solver,
            iterations: r.iterations,
            residual: r.residual,
            reason: r.reason.to_string(),
        })
    }
}

/// Bath exponents and omega*, the fixed inputs of the driven problem (one struct with the transient's).
pub type Driving = Drive;
