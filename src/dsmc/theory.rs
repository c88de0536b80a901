//! The theory a DSMC run is compared with: the steady states of the first Sonine (the paper) and Maxwellian
//! approximations, the Appendix cooling rates at the measured state, and the first-Sonine transient from the
//! run's start at its sample times (feature `ode`).

use crate::model::Model;
use crate::moments::closed;
use crate::steady::{self, Approximation, SteadyState};

use super::observables::Report;
use super::spec::Spec;

/// One point of the theory path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TheoryPoint {
    pub temperature: f64,
    pub chi1: f64,
    pub lambda: [f64; 2],
}

/// The theory columns of a DSMC run.
#[derive(Debug, Clone)]
pub struct Theory {
    pub sonine: Option<SteadyState>,
    pub maxwellian: Option<SteadyState>,
    /// ζ_i* of the Appendix (eq. (31)) at the measured χ_1, λ_1, λ_2.
    pub zeta_at_measured: [f64; 2],
    /// ζ_i0: the Maxwellian part (λ = 0) at the measured χ_1.
    pub zeta0_at_measured: [f64; 2],
    /// The model with the bath the run stands for (ξ_b²⟨w²⟩ for a kick).
    pub model: Model,
    /// The first-Sonine transient (Figs. 1-2) from the DSMC start (T(0) = initial temperature, χ_1 = 1,
    /// λ = 0) at the DSMC sample times; driven scenes with feature `ode` only.
    pub path: Option<Vec<TheoryPoint>>,
}

impl Theory {
    /// The theory of `model` (the scene's, with the bath of [`Spec::fokker_planck_bath`]) for the run `spec`
    /// that gave `report`.
    pub fn new(model: &Model, spec: &Spec, report: &Report) -> Theory {
        let p = model.collision_parameters();
        let lambda = [report.lambda[0].value, report.lambda[1].value];
        let c = closed::at_chi1(&p, report.chi1.value);
        Theory {
            sonine: steady::solve(model, Approximation::Sonine).ok(),
            maxwellian: steady::solve(model, Approximation::Maxwellian).ok(),
            zeta_at_measured: [c.zeta(0, lambda), c.zeta(1, lambda)],
            zeta0_at_measured: [c.zeta(0, [0.0; 2]), c.zeta(1, [0.0; 2])],
            model: model.clone(),
            path: path(model, spec, report),
        }
    }
}

#[cfg(feature = "ode")]
fn path(model: &Model, spec: &Spec, report: &Report) -> Option<Vec<TheoryPoint>> {
    use crate::transient::{self, Initial, Options};
    model.bath?;
    let times: Vec<f64> = report.series.iter().map(|p| p.time).collect();
    let initial = Initial { temperature: spec.initial_temperature, chi1: 1.0, lambda: [0.0; 2] };
    let path = transient::run(model, &initial, &times, &Options::default()).ok()?;
    Some(
        path.samples
            .iter()
            .map(|s| TheoryPoint { temperature: s.temperature, chi1: s.chi1, lambda: [s.lambda1, s.lambda2] })
            .collect(),
    )
}

#[cfg(not(feature = "ode"))]
fn path(_: &Model, _: &Spec, _: &Report) -> Option<Vec<TheoryPoint>> {
    None
}
