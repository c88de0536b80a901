//! The report of `enskog md`: the MD estimates next to the Enskog theory, as one `Serialize` struct (the JSON
//! of `--json`) and as a table. Every `_err` key is ONE STANDARD ERROR (the toolkit's convention); the table
//! prints 95 % Student-t intervals and says so. ξ* of eq. (15) is evaluated with the Fokker-Planck bath
//! equivalent to the simulated kick ([`RunSpec::theory`]).

use serde::Serialize;

use crate::edmd::config::{KickInterval, RunSpec};
use crate::edmd::observables::MdReport;
use crate::stats::Estimate;
use crate::steady::SteadyState;

use super::simulation::{
    ERROR_MEANING, RunHeader, SeriesRow, SteadyColumns, SteadyEstimates, TheoryColumns, Throughput,
};

/// The JSON object of `enskog md --json`: the fields every stochastic run reports ([`super::simulation`])
/// and those only MD has.
#[derive(Debug, Clone, Serialize)]
pub struct MdSummary {
    #[serde(flatten)]
    pub run: RunHeader,
    #[serde(flatten)]
    pub steady: SteadyColumns,
    pub box_length: f64,
    /// p / (n T) from the collisional virial.
    pub compressibility: f64,
    pub compressibility_err: f64,
    /// Times the inelastic-collapse guard (TC model) acted.
    pub tc_events: u64,
    #[serde(flatten)]
    pub throughput: Throughput,
    /// The kick interval, its elastic bias and the expected error bars it was compared with.
    pub kick_interval: KickInterval,
    pub series: Vec<SeriesRow>,
    pub theory: TheoryColumns,
}

impl MdSummary {
    /// Assemble the report of a run (`interrupted`: the samples taken so far).
    pub fn new(
        scene: &str,
        spec: &RunSpec,
        r: &MdReport,
        theory: TheoryColumns,
        wall_seconds: f64,
        interrupted: bool,
    ) -> MdSummary {
        let model = &spec.theory;
        MdSummary {
            run: RunHeader {
                scene: scene.to_string(),
                method: "md",
                interrupted,
                dimension: spec.config.dimension,
                particles: spec.config.particles(),
                replicas: r.replicas,
                error_method: r.error_method,
                error: ERROR_MEANING,
                steady_samples_per_replica: r.steady_samples,
            },
            steady: SteadyColumns::new(
                &SteadyEstimates {
                    temperature_ratio: &r.temperature_ratio,
                    chi1: &r.chi1,
                    temperature: &r.temperature,
                    partial_temperatures: &r.partial_temperatures,
                    lambda: &r.lambda,
                    sixth_cumulant: &r.sixth_cumulant,
                    collision_rate: &r.collision_rate,
                    kick_phases: r.kick_phases.as_ref(),
                },
                model,
            ),
            box_length: spec.config.box_length,
            compressibility: r.compressibility.value,
            compressibility_err: r.compressibility.err,
            tc_events: r.tc_events,
            throughput: Throughput::new(r.collisions, wall_seconds),
            kick_interval: spec.kick_interval,
            series: r
                .series
                .iter()
                .map(|p| SeriesRow::new(p.time, &p.temperature, &p.chi1, &p.lambda, model))
                .collect(),
            theory,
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
