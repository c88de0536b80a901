//! The fields every stochastic run reports (MD and DSMC alike): the same names for the same quantities, top
//! level and time series, each estimate with its `_err` (one standard error). The MD and DSMC reports
//! (`report::md`, `report::dsmc`) flatten these into their JSON objects and add what only their method has.

use serde::Serialize;

use crate::model::Model;
use crate::observe::{KickPhaseRows, KickPhases};
use crate::stats::Estimate;
use crate::steady::{Approximation, SteadyState};

/// What every `_err` key means.
pub const ERROR_MEANING: &str = "one standard error";

/// Who ran what, and how its errors were estimated.
#[derive(Debug, Clone, Serialize)]
pub struct RunHeader {
    pub scene: String,
    /// "md" or "dsmc".
    pub method: &'static str,
    /// Stopped before the end (Ctrl-C or a stop request): the estimates use the samples taken so far.
    pub interrupted: bool,
    pub dimension: usize,
    pub particles: usize,
    pub replicas: usize,
    /// How the error bars were estimated (over replicas, over blocks).
    pub error_method: &'static str,
    /// What every `_err` key means: [`ERROR_MEANING`].
    pub error: &'static str,
    pub steady_samples_per_replica: usize,
}

/// The steady-state estimates of a run, flat: `name` and `name_err`.
#[derive(Debug, Clone, Serialize)]
pub struct SteadyColumns {
    pub temperature_ratio: f64,
    pub temperature_ratio_err: f64,
    pub chi1: f64,
    pub chi1_err: f64,
    pub lambda1: f64,
    pub lambda1_err: f64,
    pub lambda2: f64,
    pub lambda2_err: f64,
    /// T / T0.
    pub temperature: f64,
    pub temperature_err: f64,
    pub partial_temperatures: Vec<f64>,
    pub partial_temperatures_err: Vec<f64>,
    /// Sixth-degree Sonine coefficients a3 of each species.
    pub sixth_cumulant1: f64,
    pub sixth_cumulant1_err: f64,
    pub sixth_cumulant2: f64,
    pub sixth_cumulant2_err: f64,
    /// Collisions per particle per t0.
    pub collision_rate: f64,
    pub collision_rate_err: f64,
    /// ξ* of eq. (15) at the measured temperature (with a bath).
    pub xi_star: Option<f64>,
    /// The estimators read just before and just after the kicks (the reported values are kick-cycle
    /// averages); absent without a kick.
    pub kick_phases: Option<KickPhaseRows>,
}

/// The estimates [`SteadyColumns`] is built from, as both engines' reports hold them.
pub struct SteadyEstimates<'a> {
    pub temperature_ratio: &'a Estimate,
    pub chi1: &'a Estimate,
    pub temperature: &'a Estimate,
    pub partial_temperatures: &'a [Estimate],
    pub lambda: &'a [Estimate],
    pub sixth_cumulant: &'a [Estimate],
    pub collision_rate: &'a Estimate,
    pub kick_phases: Option<&'a KickPhases>,
}

/// ξ*(T) of the model's bath (eq. (15)), `None` without one.
pub fn xi_star_of(model: &Model, temperature: f64) -> Option<f64> {
    model.bath.map(|b| b.xi_star(&model.mixture, temperature))
}

impl SteadyColumns {
    /// The flat columns of `e`; ξ* from `model`'s bath.
    pub fn new(e: &SteadyEstimates<'_>, model: &Model) -> SteadyColumns {
        let values = |v: &[Estimate]| v.iter().map(|x| x.value).collect();
        let errors = |v: &[Estimate]| v.iter().map(|x| x.err).collect();
        SteadyColumns {
            temperature_ratio: e.temperature_ratio.value,
            temperature_ratio_err: e.temperature_ratio.err,
            chi1: e.chi1.value,
            chi1_err: e.chi1.err,
            lambda1: e.lambda[0].value,
            lambda1_err: e.lambda[0].err,
            lambda2: e.lambda[1].value,
            lambda2_err: e.lambda[1].err,
            temperature: e.temperature.value,
            temperature_err: e.temperature.err,
            partial_temperatures: values(e.partial_temperatures),
            partial_temperatures_err: errors(e.partial_temperatures),
            sixth_cumulant1: e.sixth_cumulant[0].value,
            sixth_cumulant1_err: e.sixth_cumulant[0].err,
            sixth_cumulant2: e.sixth_cumulant[1].value,
            sixth_cumulant2_err: e.sixth_cumulant[1].err,
            collision_rate: e.collision_rate.value,
            collision_rate_err: e.collision_rate.err,
            xi_star: xi_star_of(model, e.temperature.value),
            kick_phases: e.kick_phases.map(KickPhaseRows::from),
        }
    }
}

/// One point of the replica-averaged time series (the same keys as the steady columns).
#[derive(Debug, Clone, Serialize)]
pub struct SeriesRow {
    /// t / t0.
    pub t: f64,
    pub temperature: f64,
    pub temperature_err: f64,
    pub chi1: f64,
    pub chi1_err: f64,
    pub lambda1: f64,
    pub lambda1_err: f64,
    pub lambda2: f64,
    pub lambda2_err: f64,
    pub xi_star: Option<f64>,
}

impl SeriesRow {
    /// The row at t/t0 = `t` from its estimates; ξ* from `model`'s bath.
    pub fn new(t: f64, temperature: &Estimate, chi1: &Estimate, lambda: &[Estimate], model: &Model) -> SeriesRow {
        SeriesRow {
            t,
            temperature: temperature.value,
            temperature_err: temperature.err,
            chi1: chi1.value,
            chi1_err: chi1.err,
            lambda1: lambda[0].value,
            lambda1_err: lambda[0].err,
            lambda2: lambda[1].value,
            lambda2_err: lambda[1].err,
            xi_star: xi_star_of(model, temperature.value),
        }
    }
}

/// A steady state of the theory the run is compared with.
#[derive(Debug, Clone, Serialize)]
pub struct TheoryState {
    pub approximation: Approximation,
    pub temperature_ratio: f64,
    pub chi1: f64,
    pub lambda1: f64,
    pub lambda2: f64,
    pub temperature: Option<f64>,
    pub xi_star: Option<f64>,
    pub zeta1: f64,
    pub zeta2: f64,
    pub cooling_rate: f64,
}

impl From<&SteadyState> for TheoryState {
    fn from(s: &SteadyState) -> TheoryState {
        TheoryState {
            approximation: s.approximation,
            temperature_ratio: s.temperature_ratio,
            chi1: s.chi[0],
            lambda1: s.lambda[0],
            lambda2: s.lambda[1],
            temperature: s.temperature,
            xi_star: s.xi_star,
            zeta1: s.zeta[0],
            zeta2: s.zeta[1],
            cooling_rate: s.cooling_rate,
        }
    }
}

/// The theory columns of a run: the first Sonine (the paper) and the Maxwellian approximation, each `None`
/// where its steady solve failed, and the noise strength the simulated bath stands for.
#[derive(Debug, Clone, Serialize)]
pub struct TheoryColumns {
    pub sonine: Option<TheoryState>,
    pub maxwellian: Option<TheoryState>,
    /// ξ_b² ⟨w_a²⟩: the noise strength of eq. (10) for the simulated noise.
    pub effective_xi_b2: Option<f64>,
}

impl TheoryColumns {
    pub fn new(sonine: Option<&SteadyState>, maxwellian: Option<&SteadyState>, model: &Model) -> TheoryColumns {
        TheoryColumns {
            sonine: sonine.map(TheoryState::from),
            maxwellian: maxwellian.map(TheoryState::from),
            effective_xi_b2: model.bath.map(|b| b.xi_b2),
        }
    }
}

/// Collisions and speed.
#[derive(Debug, Clone, Serialize)]
pub struct Throughput {
    /// All collisions of all replicas (equilibration included).
    pub collisions: u64,
    pub collisions_per_second: f64,
    pub wall_seconds: f64,
}

impl Throughput {
    pub fn new(collisions: u64, wall_seconds: f64) -> Throughput {
        Throughput { collisions, collisions_per_second: collisions as f64 / wall_seconds, wall_seconds }
    }
}
