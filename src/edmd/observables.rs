//! Observables and statistics: per-species temperatures T_i and cumulants λ_i (eq. 26) from velocities relative
//! to the centre-of-mass velocity, the granular temperature T = Σ_i x_i T_i (eq. temp), the collision rate and
//! the pressure from the collisional virial; steady-state averages with error bars.
//!
//! Averaging rule: samples are taken at window ends (before the kick) every `sample_every`; a sample enters
//! the steady-state averages iff it was taken at t >= `equilibration`. Each replica gives one time average per
//! quantity (ratios such as T1/T2 and χ1 are ratios of the replica's time averages; λ_i is the time average of
//! the per-sample λ_i). Error bars are 95 % Student-t confidence half-widths: over the R replica averages
//! (R - 1 degrees of freedom) when R >= 2, else over 10 consecutive blocks of the single replica's steady
//! samples (9 degrees of freedom; blocks longer than the correlation time are assumed).

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, StudentsT};

use crate::error::{Error, Result};
use crate::scene::MdRecord;

use super::T0_PER_CODE_TIME;
use super::config::Config;
use super::engine::Simulation;

/// One snapshot of the velocity statistics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sample {
    /// Time in code units.
    pub time: f64,
    /// T_i = m_i ⟨c²⟩_i / d, c = v - V_cm.
    pub temperature: Vec<f64>,
    /// λ_i = 2 [d ⟨c⁴⟩_i / ((d + 2) ⟨c²⟩_i²) - 1] (eq. 26), with the ratio of sample moments multiplied by
    /// (N_i d + 2)/(N_i d), which removes its finite-N_i bias exactly for Gaussian velocities.
    pub lambda: Vec<f64>,
    /// T = Σ_i x_i T_i.
    pub mixture_temperature: f64,
    /// Collisions so far (cumulative over the run).
    pub collisions: u64,
    /// Collisional virial Σ J |r| so far.
    pub virial: f64,
}

impl Simulation {
    /// Snapshot of the current velocities (valid at any time: velocities only change at events and kicks).
    pub fn sample(&self) -> Sample {
        let d = self.config.dimension;
        let ns = self.config.species.len();
        let n = self.len();
        let mut vcm = [0.0; 3];
        let mut mt = 0.0;
        for i in 0..n {
            let m = self.mass_of(i);
            mt += m;
            for (a, c) in vcm.iter_mut().enumerate() {
                *c += m * self.state.v[a][i];
            }
        }
        vcm.iter_mut().for_each(|c| *c /= mt);
        let mut s2 = vec![0.0; ns];
        let mut s4 = vec![0.0; ns];
        let mut cnt = vec![0usize; ns];
        for i in 0..n {
            let s = self.state.species[i] as usize;
            let c2: f64 = (0..d).map(|a| (self.state.v[a][i] - vcm[a]).powi(2)).sum();
            s2[s] += c2;
            s4[s] += c2 * c2;
            cnt[s] += 1;
        }
        let mut temperature = vec![0.0; ns];
        let mut lambda = vec![0.0; ns];
        let mut tmix = 0.0;
        for s in 0..ns {
            let k = cnt[s].max(1) as f64;
            let (m2, m4) = (s2[s] / k, s4[s] / k);
            temperature[s] = self.config.species[s].mass * m2 / d as f64;
            // Finite-sample correction (N_i d + 2)/(N_i d): for N_i isotropic Gaussian vectors
            // E[N_i S4/S2²] = N_i (d+2)/(N_i d + 2) exactly, so the plain ratio is biased by -4/(N_i d + 2).
            let kd = k * d as f64;
            lambda[s] = 2.0 * (d as f64 * m4 / ((d as f64 + 2.0) * m2 * m2) * (kd + 2.0) / kd - 1.0);
            tmix += cnt[s] as f64 / n as f64 * temperature[s];
        }
        Sample {
            time: self.time(),
            temperature,
            lambda,
            mixture_temperature: tmix,
            collisions: self.counters.collisions,
            virial: self.counters.virial,
        }
    }
}

/// How many windows to run and when to sample, from the `[md]` table (times in t0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Plan {
    /// Windows before the first steady sample.
    pub equilibration_windows: u64,
    /// Total windows.
    pub total_windows: u64,
    /// Windows between samples.
    pub sample_every: u64,
}

impl Plan {
    /// With a bath the window is Δt and `sample_every` must be a whole number of kicks; without a bath the
    /// window is `sample_every`. Equilibration and duration are rounded to whole windows.
    pub fn from_record(md: &MdRecord, config: &Config) -> Result<Plan> {
        let w = config.window * T0_PER_CODE_TIME;
        let every = (md.sample_every / w).round();
        if every < 1.0 || (every * w - md.sample_every).abs() > 1e-6 * md.sample_every {
            return Err(Error::field(
                "md.sample_every",
                format!("must be a whole multiple of md.dt = {w} (got {})", md.sample_every),
            ));
        }
        let eq = (md.equilibration / w).round() as u64;
        let dur = (md.duration / w).round() as u64;
        let every = every as u64;
        if dur < 2 * every {
            return Err(Error::field("md.duration", "must cover at least two samples (2 * md.sample_every)"));
        }
        Ok(Plan { equilibration_windows: eq, total_windows: eq + dur, sample_every: every })
    }
}

/// One replica's record: every sample (from t = 0) and the run counters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplicaSeries {
    pub replica: u64,
    pub samples: Vec<Sample>,
    /// Index of the first steady sample (t >= equilibration).
    pub steady_from: usize,
    pub collisions: u64,
    pub tc_events: u64,
    pub kinetic_energy_lost: f64,
}

/// Run replica `replica` through `plan`, calling `progress(windows_done)` after each window.
pub fn run_replica(config: &Config, plan: &Plan, replica: u64, progress: &mut dyn FnMut(u64)) -> Result<ReplicaSeries> {
    let mut sim = Simulation::new(config.clone(), replica)?;
    let mut series = ReplicaSeries::start(replica, &sim);
    continue_replica(&mut sim, &mut series, plan, progress, &mut |_, _| Ok(false))?;
    Ok(series)
}

impl ReplicaSeries {
    /// A new record holding the initial sample.
    pub fn start(replica: u64, sim: &Simulation) -> ReplicaSeries {
        ReplicaSeries {
            replica,
            samples: vec![sim.sample()],
            steady_from: usize::MAX,
            collisions: 0,
            tc_events: 0,
            kinetic_energy_lost: 0.0,
        }
    }
}

/// Continue a replica to the end of the plan; `hook(sim, series)` runs after each sample (checkpoints) and
/// returns true to stop early. Returns true when the replica is complete.
pub fn continue_replica(
    sim: &mut Simulation,
    series: &mut ReplicaSeries,
    plan: &Plan,
    progress: &mut dyn FnMut(u64),
    hook: &mut dyn FnMut(&Simulation, &ReplicaSeries) -> Result<bool>,
) -> Result<bool> {
    if sim.windows == 0 && plan.equilibration_windows == 0 {
        series.steady_from = 0;
    }
    while sim.windows < plan.total_windows {
        sim.propagate()?;
        let sample = if sim.windows.is_multiple_of(plan.sample_every) { Some(sim.sample()) } else { None };
        sim.finish();
        progress(sim.windows);
        if let Some(s) = sample {
            if !s.mixture_temperature.is_finite() {
                return Err(Error::Numerical {
                    method: "event-driven MD",
                    reason: format!("non-finite temperature at t = {}", s.time),
                });
            }
            series.samples.push(s);
            if sim.windows >= plan.equilibration_windows && series.steady_from == usize::MAX {
                series.steady_from = series.samples.len() - 1;
            }
            series.collisions = sim.counters.collisions;
            series.tc_events = sim.counters.tc_events;
            series.kinetic_energy_lost = sim.counters.dissipated;
            if hook(sim, series)? && sim.windows < plan.total_windows {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

/// A mean with its 95 % confidence half-width.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub mean: f64,
    /// 95 % Student-t half-width.
    pub err: f64,
    /// Standard error of the mean.
    pub std_err: f64,
    /// Number of independent values (replicas or blocks).
    pub n: usize,
}

impl Estimate {
    /// Student-t interval from independent values.
    pub fn from_values(v: &[f64]) -> Estimate {
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n as f64;
        if n < 2 {
            return Estimate { mean, err: f64::NAN, std_err: f64::NAN, n };
        }
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let se = (var / n as f64).sqrt();
        let t = StudentsT::new(0.0, 1.0, (n - 1) as f64).map(|d| d.inverse_cdf(0.975)).unwrap_or(f64::NAN);
        Estimate { mean, err: t * se, std_err: se, n }
    }
}

/// Steady-state quantities of one stretch of samples.
#[derive(Debug, Clone, PartialEq)]
struct Averages {
    ratio: f64,
    chi1: f64,
    temperature: f64,
    partial: Vec<f64>,
    lambda: Vec<f64>,
    /// Collisions per particle per code time unit.
    rate: f64,
    /// p / (n T).
    compressibility: f64,
}

fn averages(samples: &[Sample], config: &Config) -> Averages {
    let k = samples.len() - 1;
    let body = &samples[1..];
    let ns = config.species.len();
    let mean = |f: &dyn Fn(&Sample) -> f64| body.iter().map(f).sum::<f64>() / k as f64;
    let partial: Vec<f64> = (0..ns).map(|s| mean(&|x: &Sample| x.temperature[s])).collect();
    let lambda = (0..ns).map(|s| mean(&|x: &Sample| x.lambda[s])).collect();
    let temperature = mean(&|x: &Sample| x.mixture_temperature);
    let (a, b) = (&samples[0], &samples[k]);
    let dt = b.time - a.time;
    let n = config.particles() as f64;
    let coll = (b.collisions - a.collisions) as f64;
    let virial = b.virial - a.virial;
    Averages {
        ratio: if ns >= 2 { partial[0] / partial[1] } else { 1.0 },
        chi1: partial[0] / temperature,
        temperature,
        partial,
        lambda,
        rate: 2.0 * coll / (n * dt),
        compressibility: 1.0 + virial / (config.dimension as f64 * n * temperature * dt),
    }
}

/// The result of all replicas.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MdReport {
    /// "replicas" (Student-t over replica averages) or "blocks" (Student-t over 10 blocks of one replica).
    pub error_method: &'static str,
    pub replicas: usize,
    pub temperature_ratio: Estimate,
    pub chi1: Estimate,
    /// T / T0.
    pub temperature: Estimate,
    pub partial_temperatures: Vec<Estimate>,
    pub lambda: Vec<Estimate>,
    /// Collisions per particle per t0.
    pub collision_rate: Estimate,
    /// p / (n T) from the collisional virial.
    pub compressibility: Estimate,
    /// All collisions of all replicas (whole runs, equilibration included).
    pub collisions: u64,
    pub tc_events: u64,
    /// Steady samples per replica.
    pub steady_samples: usize,
    /// Time series averaged over replicas: (t/t0, T/T0, T1/T2, λ_1, λ_2, ...).
    pub series: Vec<SeriesPoint>,
}

/// One point of the replica-averaged time series.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeriesPoint {
    /// t / t0.
    pub time: f64,
    pub temperature: f64,
    pub chi1: f64,
    pub lambda: Vec<f64>,
}

/// Combine replicas into estimates (see the module documentation for the rule).
pub fn summarise(config: &Config, runs: &[ReplicaSeries]) -> Result<MdReport> {
    if runs.is_empty() {
        return Err(Error::Unsupported("no replica was run".into()));
    }
    let steady: Vec<&[Sample]> = runs
        .iter()
        .map(|r| if r.steady_from == usize::MAX { &r.samples[..0] } else { &r.samples[r.steady_from..] })
        .collect();
    let len = steady.iter().map(|s| s.len()).min().unwrap_or(0);
    let (method, groups): (&'static str, Vec<Averages>) = if runs.len() >= 2 {
        if len < 2 {
            return Err(Error::field("md.duration", "gives fewer than 2 steady samples per replica"));
        }
        ("replicas", steady.iter().map(|s| averages(s, config)).collect())
    } else {
        let s = steady[0];
        let blocks = 10;
        if s.len() < 2 * blocks + 1 {
            return Err(Error::field(
                "md.duration",
                format!("one replica needs >= {} steady samples for block errors, got {}", 2 * blocks + 1, s.len()),
            ));
        }
        let per = (s.len() - 1) / blocks;
        ("blocks", (0..blocks).map(|b| averages(&s[b * per..=(b + 1) * per], config)).collect())
    };
    let ns = config.species.len();
    let est = |f: &dyn Fn(&Averages) -> f64| Estimate::from_values(&groups.iter().map(f).collect::<Vec<_>>());
    let npts = runs.iter().map(|r| r.samples.len()).min().unwrap_or(0);
    let series = (0..npts)
        .map(|k| {
            let r = runs.len() as f64;
            let t = runs.iter().map(|s| s.samples[k].mixture_temperature).sum::<f64>() / r;
            let t1 = runs.iter().map(|s| s.samples[k].temperature[0]).sum::<f64>() / r;
            SeriesPoint {
                time: runs[0].samples[k].time * T0_PER_CODE_TIME,
                temperature: t,
                chi1: t1 / t,
                lambda: (0..ns).map(|s| runs.iter().map(|x| x.samples[k].lambda[s]).sum::<f64>() / r).collect(),
            }
        })
        .collect();
    Ok(MdReport {
        error_method: method,
        replicas: runs.len(),
        temperature_ratio: est(&|a| a.ratio),
        chi1: est(&|a| a.chi1),
        temperature: est(&|a| a.temperature),
        partial_temperatures: (0..ns).map(|s| est(&|a| a.partial[s])).collect(),
        lambda: (0..ns).map(|s| est(&|a| a.lambda[s])).collect(),
        collision_rate: est(&|a| a.rate / T0_PER_CODE_TIME),
        compressibility: est(&|a| a.compressibility),
        collisions: runs.iter().map(|r| r.collisions).sum(),
        tc_events: runs.iter().map(|r| r.tc_events).sum(),
        steady_samples: len,
        series,
    })
}

/// Run all replicas of a scene's `[md]` table one after the other and summarise.
pub fn run_replicas(config: &Config, md: &MdRecord, progress: &mut dyn FnMut(u64)) -> Result<MdReport> {
    let plan = Plan::from_record(md, config)?;
    let mut runs = Vec::with_capacity(md.replicas);
    for r in 0..md.replicas as u64 {
        let base = r * plan.total_windows;
        runs.push(run_replica(config, &plan, r, &mut |w| progress(base + w))?);
    }
    summarise(config, &runs)
}
