//! The report of `enskog md`: the MD estimates next to the Enskog theory, as one `Serialize` struct (the JSON
//! of `--json`) and as a table. Every `_err` key is ONE STANDARD ERROR (the toolkit's convention); the table
//! prints 95 % Student-t intervals and says so. ξ* of eq. (15) is evaluated with the Fokker-Planck bath
//! equivalent to the simulated kick ([`RunSpec::theory`]).

use serde::Serialize;

use crate::observe::KickPhaseRows;
use crate::stats::Estimate;
use crate::steady::{Approximation, SteadyState};

use super::config::{KickInterval, RunSpec};
use super::observables::MdReport;

/// One point of the replica-averaged time series.
#[derive(Debug, Clone, Serialize)]
pub struct SeriesRow {
    /// t / t0.
    pub t: f64,
    pub temperature: f64,
    pub chi1: f64,
    pub lambda: Vec<f64>,
    /// One standard error over the replicas (`null` for one replica).
    pub temperature_err: f64,
    pub chi1_err: f64,
    pub lambda_err: Vec<f64>,
    pub xi_star: Option<f64>,
}

/// The theory the run is compared with.
#[derive(Debug, Clone, Serialize)]
pub struct TheoryRow {
    pub approximation: Approximation,
    pub temperature_ratio: f64,
    pub chi1: f64,
    pub lambda1: f64,
    pub lambda2: f64,
    pub temperature: Option<f64>,
    pub xi_star: Option<f64>,
    /// ξ_b² ⟨w_a²⟩: the noise strength of eq. (10) for the simulated noise.
    pub effective_xi_b2: Option<f64>,
}

/// The JSON object of `enskog md --json` (keys shared with the other stochastic methods).
#[derive(Debug, Clone, Serialize)]
pub struct MdSummary {
    pub scene: String,
    pub particles: usize,
    pub box_length: f64,
    pub replicas: usize,
    pub error_method: &'static str,
    /// What every `_err` key means.
    pub error: &'static str,
    pub temperature_ratio: f64,
    pub temperature_ratio_err: f64,
    pub chi1: f64,
    pub chi1_err: f64,
    pub lambda1: f64,
    pub lambda1_err: f64,
    pub lambda2: f64,
    pub lambda2_err: f64,
    pub temperature: f64,
    pub temperature_err: f64,
    pub partial_temperatures: Vec<f64>,
    pub partial_temperatures_err: Vec<f64>,
    pub sixth_cumulant1: f64,
    pub sixth_cumulant1_err: f64,
    pub sixth_cumulant2: f64,
    pub sixth_cumulant2_err: f64,
    /// The estimators read just before and just after the kicks (the reported values are kick-cycle
    /// averages); absent without a bath.
    pub kick_phases: Option<KickPhaseRows>,
    pub xi_star: Option<f64>,
    pub collision_rate_per_particle_per_t0: f64,
    pub collision_rate_err: f64,
    pub compressibility: f64,
    pub compressibility_err: f64,
    pub collisions: u64,
    pub collisions_per_second: f64,
    pub tc_events: u64,
    pub wall_seconds: f64,
    pub steady_samples_per_replica: usize,
    /// The kick interval, its elastic bias and the expected error bars it was compared with.
    pub kick_interval: KickInterval,
    pub series: Vec<SeriesRow>,
    pub theory: TheoryRow,
}

impl MdSummary {
    /// Assemble the report of a finished run.
    pub fn new(scene: &str, spec: &RunSpec, r: &MdReport, theory: &SteadyState, wall_seconds: f64) -> MdSummary {
        let model = &spec.theory;
        let xi_star = |t: f64| model.bath.map(|b| b.xi_star(&model.mixture, t));
        MdSummary {
            scene: scene.to_string(),
            particles: spec.config.particles(),
            box_length: spec.config.box_length,
            replicas: r.replicas,
            error_method: r.error_method,
            error: "one standard error",
            temperature_ratio: r.temperature_ratio.value,
            temperature_ratio_err: r.temperature_ratio.err,
            chi1: r.chi1.value,
            chi1_err: r.chi1.err,
            lambda1: r.lambda[0].value,
            lambda1_err: r.lambda[0].err,
            lambda2: r.lambda[1].value,
            lambda2_err: r.lambda[1].err,
            temperature: r.temperature.value,
            temperature_err: r.temperature.err,
            partial_temperatures: r.partial_temperatures.iter().map(|x| x.value).collect(),
            partial_temperatures_err: r.partial_temperatures.iter().map(|x| x.err).collect(),
            sixth_cumulant1: r.sixth_cumulant[0].value,
            sixth_cumulant1_err: r.sixth_cumulant[0].err,
            sixth_cumulant2: r.sixth_cumulant[1].value,
            sixth_cumulant2_err: r.sixth_cumulant[1].err,
            kick_phases: r.kick_phases.as_ref().map(KickPhaseRows::from),
            xi_star: xi_star(r.temperature.value),
            collision_rate_per_particle_per_t0: r.collision_rate.value,
            collision_rate_err: r.collision_rate.err,
            compressibility: r.compressibility.value,
            compressibility_err: r.compressibility.err,
            collisions: r.collisions,
            collisions_per_second: r.collisions as f64 / wall_seconds,
            tc_events: r.tc_events,
            wall_seconds,
            steady_samples_per_replica: r.steady_samples,
            kick_interval: spec.kick_interval,
            series: r
                .series
                .iter()
                .map(|p| SeriesRow {
                    t: p.time,
                    temperature: p.temperature.value,
                    chi1: p.chi1.value,
                    lambda: p.lambda.iter().map(|l| l.value).collect(),
                    temperature_err: p.temperature.err,
                    chi1_err: p.chi1.err,
                    lambda_err: p.lambda.iter().map(|l| l.err).collect(),
                    xi_star: xi_star(p.temperature.value),
                })
                .collect(),
            theory: TheoryRow {
                approximation: theory.approximation,
                temperature_ratio: theory.temperature_ratio,
                chi1: theory.chi[0],
                lambda1: theory.lambda[0],
                lambda2: theory.lambda[1],
                temperature: theory.temperature,
                xi_star: theory.xi_star,
                effective_xi_b2: model.bath.map(|b| b.xi_b2),
            },
        }
    }
}

/// The terminal table: MD with 95 % Student-t intervals next to the theory.
pub fn table(scene: &str, spec: &RunSpec, r: &MdReport, th: &SteadyState, wall: f64) -> String {
    use std::fmt::Write;
    let c = &spec.config;
    let pm = |e: &Estimate| format!("{:.6} ± {:.6}", e.value, e.half_width(0.95));
    let mut s = String::new();
    let _ = writeln!(
        s,
        "enskog md: event-driven MD, {} replica(s) of N = {} ({:?} + {:?})",
        r.replicas,
        c.particles(),
        c.counts[0],
        c.counts.get(1).copied().unwrap_or(0)
    );
    let _ = writeln!(s, "scene: {scene}");
    let dt = match spec.kick_interval.dt {
        Some(dt) if spec.kick_interval.auto => format!("{dt:.6} t0 (auto)"),
        Some(dt) => format!("{dt} t0"),
        None => "- (no bath)".to_string(),
    };
    let _ = writeln!(
        s,
        "  d = {}, phi = {}, L = {:.6}, dt = {dt}, noise = {:?}",
        c.dimension, spec.theory.mixture.volume_fraction, c.box_length, c.noise
    );
    if spec.kick_interval.dt.is_some() {
        let k = &spec.kick_interval;
        let _ = writeln!(
            s,
            "  kick strength {:.3}: T1/T2 bias <= {:.1e} relative (measured law), lambda {:+.2e} (elastic); \
             relative error of T1/T2 {:.1e} (expected {:.1e})",
            k.kick_strength,
            k.temperature_ratio_bias,
            k.lambda_bias,
            r.temperature_ratio.err / r.temperature_ratio.value,
            k.expected_temperature_ratio_err
        );
    }
    let _ = writeln!(
        s,
        "  error bars: 95 % Student-t intervals over {} ({} values); the JSON gives one standard error",
        r.error_method,
        r.temperature_ratio.dof.map_or(0, |d| d + 1)
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "                 MD                          Enskog (Sonine)");
    let _ = writeln!(s, "  T1/T2          {:<28}{:.6}", pm(&r.temperature_ratio), th.temperature_ratio);
    let _ = writeln!(s, "  chi1           {:<28}{:.6}", pm(&r.chi1), th.chi[0]);
    let _ = writeln!(s, "  lambda1        {:<28}{:.6}", pm(&r.lambda[0]), th.lambda[0]);
    let _ = writeln!(s, "  lambda2        {:<28}{:.6}", pm(&r.lambda[1]), th.lambda[1]);
    let tt = th.temperature.map_or("-".into(), |t| format!("{t:.6}"));
    let _ = writeln!(s, "  T / T0         {:<28}{tt}", pm(&r.temperature));
    let _ = writeln!(s);
    let _ = writeln!(s, "  p/(nT)         {}", pm(&r.compressibility));
    let _ = writeln!(s, "  collisions per particle per t0  {}", pm(&r.collision_rate));
    let _ = writeln!(
        s,
        "  collisions {} ({:.3e} per second of wall time, {:.1} s); TC guard acted {} times",
        r.collisions,
        r.collisions as f64 / wall,
        wall,
        r.tc_events
    );
    s
}
