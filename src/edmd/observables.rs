//! Observables and statistics of an MD run: per-species temperatures T_i, cumulants λ_i (eq. 26) and a_3, the
//! granular temperature T = Σ_i x_i T_i (eq. temp), the collision rate and the pressure from the collisional
//! virial; steady-state averages with error bars.
//!
//! What a sample is comes from [`crate::observe`], shared with DSMC: power sums of the velocities relative to
//! the instantaneous centre of mass; with a bath, their exact time average over the kick window that ends at
//! the sample time (the sample is labelled with the window's middle), with the pre- and post-kick sums kept as
//! diagnostics; without one, the instant.
//!
//! Averaging rule: a sample enters the steady-state averages iff it was taken at t >= `equilibration`. Each
//! replica gives one value per quantity from its pooled sums ([`MixtureEstimate::from_samples`]: ratios of
//! pooled means, the finite-N correction of the centre-of-mass frame). Error bars are [`Estimate`]s, one
//! standard error with its degrees of freedom: over the R replica values (R - 1 degrees of freedom) when
//! R >= 2, else over 10 consecutive blocks of the single replica's steady samples (9 degrees of freedom;
//! blocks longer than the correlation time are assumed). `Estimate::half_width(0.95)` gives the 95 %
//! Student-t interval.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::observe::{KickPhases, MixtureEstimate, Phase, PhaseEstimates, Phases, Species};
use crate::stats::Estimate;

use super::T0_PER_CODE_TIME;
use super::config::{Config, Plan};
use super::engine::Simulation;

/// One sample of the velocity statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Code time the sample belongs to: the middle of the averaged kick window with a bath, else the instant.
    pub time: f64,
    /// Power sums of each species relative to the centre of mass ([`Simulation::phases`]).
    pub phases: Phases,
    /// Collisions so far (cumulative over the run).
    pub collisions: u64,
    /// Collisional virial Σ J |r| so far.
    pub virial: f64,
}

impl Simulation {
    /// The sample of the current velocities ([`Simulation::phases`]) labelled with `time`.
    pub fn sample_at(&self, time: f64) -> Sample {
        Sample { time, phases: self.phases(), collisions: self.counters.collisions, virial: self.counters.virial }
    }

    /// [`Simulation::sample_at`] at the current window start.
    pub fn sample(&self) -> Sample {
        self.sample_at(self.time())
    }

    /// The kinetic-equation estimates of a set of samples of this simulation ([`MixtureEstimate::from_samples`],
    /// cycle averages).
    pub fn estimate<'a>(&self, samples: impl IntoIterator<Item = &'a Sample>) -> MixtureEstimate {
        let species = self.observed_species();
        MixtureEstimate::from_samples(
            self.config.dimension,
            &species,
            Phase::Mean,
            samples.into_iter().map(|s| &s.phases),
        )
    }

    /// The simulated species (mass, number) of the estimators.
    pub fn observed_species(&self) -> Vec<Species> {
        species_of(&self.config)
    }
}

/// The simulated species of a configuration.
pub fn species_of(config: &Config) -> Vec<Species> {
    config.species.iter().zip(&config.counts).map(|(s, &count)| Species { mass: s.mass, count }).collect()
}

/// Receives the samples of a run (one [`Observer::observe`] call per sample time, the simulation paused
/// there with the velocities of that instant). [`ReplicaSeries`] records them; other observers (e.g. a
/// velocity histogram) implement the same trait and are driven the same way.
pub trait Observer {
    /// Sample index k of the plan, taken at code time `time`.
    fn observe(&mut self, k: u64, time: f64, sim: &Simulation) -> Result<()>;
}

/// One replica's record: every sample (from t = 0) and the run counters.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplicaSeries {
    pub replica: u64,
    pub samples: Vec<Sample>,
    /// Index of the first steady sample (t >= equilibration).
    pub steady_from: usize,
    pub collisions: u64,
    pub tc_events: u64,
    pub kinetic_energy_lost: f64,
    /// Sample index from which samples are steady ([`Plan::steady_from`]).
    pub steady_index: u64,
}

impl ReplicaSeries {
    /// A new record holding the initial sample.
    pub fn start(replica: u64, sim: &Simulation, plan: &Plan) -> ReplicaSeries {
        ReplicaSeries {
            replica,
            samples: vec![sim.sample_at(0.0)],
            steady_from: if plan.steady_from == 0 { 0 } else { usize::MAX },
            collisions: 0,
            tc_events: 0,
            kinetic_energy_lost: 0.0,
            steady_index: plan.steady_from,
        }
    }
}

impl Observer for ReplicaSeries {
    fn observe(&mut self, k: u64, time: f64, sim: &Simulation) -> Result<()> {
        let s = sim.sample_at(time);
        if !s.phases.mean.iter().flatten().all(|x| x.is_finite()) {
            return Err(Error::Numerical {
                method: "event-driven MD",
                reason: format!("non-finite velocity moments at t = {}", s.time),
            });
        }
        self.samples.push(s);
        if k >= self.steady_index && self.steady_from == usize::MAX {
            self.steady_from = self.samples.len() - 1;
        }
        self.collisions = sim.counters.collisions;
        self.tc_events = sim.counters.tc_events;
        self.kinetic_energy_lost = sim.counters.dissipated;
        Ok(())
    }
}

/// Steady-state quantities of one stretch of samples.
#[derive(Debug, Clone, PartialEq)]
struct Averages {
    mean: MixtureEstimate,
    pre_kick: MixtureEstimate,
    post_kick: MixtureEstimate,
    /// Collisions per particle per code time unit.
    rate: f64,
    /// p / (n T).
    compressibility: f64,
}

/// `samples[0]` opens the stretch (its counters are the start); the rest are averaged.
fn averages(samples: &[Sample], config: &Config) -> Averages {
    let k = samples.len() - 1;
    let body = &samples[1..];
    let species = species_of(config);
    let d = config.dimension;
    let at = |phase| MixtureEstimate::from_samples(d, &species, phase, body.iter().map(|s| &s.phases));
    let mean = at(Phase::Mean);
    let (a, b) = (&samples[0], &samples[k]);
    let dt = b.time - a.time;
    let n = config.particles() as f64;
    let coll = (b.collisions - a.collisions) as f64;
    let virial = b.virial - a.virial;
    Averages {
        rate: 2.0 * coll / (n * dt),
        compressibility: 1.0 + virial / (d as f64 * n * mean.temperature * dt),
        mean,
        pre_kick: at(Phase::PreKick),
        post_kick: at(Phase::PostKick),
    }
}

/// The result of all replicas; every [`Estimate`] carries one standard error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MdReport {
    /// "replicas" (over replica averages) or "blocks" (over 10 blocks of one replica).
    pub error_method: &'static str,
    pub replicas: usize,
    pub temperature_ratio: Estimate,
    pub chi1: Estimate,
    /// T / T0.
    pub temperature: Estimate,
    pub partial_temperatures: Vec<Estimate>,
    pub lambda: Vec<Estimate>,
    /// Sixth-degree Sonine coefficients a_3 of each species.
    pub sixth_cumulant: Vec<Estimate>,
    /// The same estimators read just before and just after the kicks (with a bath): the phase diagnostics.
    pub kick_phases: Option<KickPhases>,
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

/// One point of the replica-averaged time series: the estimators of the sums pooled over the replicas at that
/// time, with one standard error over the replicas' own values (R - 1 degrees of freedom; infinite for one
/// replica).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeriesPoint {
    /// t / t0.
    pub time: f64,
    pub temperature: Estimate,
    /// χ1 = T1/T of each replica.
    pub chi1: Estimate,
    pub lambda: Vec<Estimate>,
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
        let blocks = super::config::ERROR_BLOCKS;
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
    let est = |f: &dyn Fn(&Averages) -> f64| Estimate::from_independent(&groups.iter().map(f).collect::<Vec<_>>());
    let phase = |f: &dyn Fn(&Averages) -> &MixtureEstimate| PhaseEstimates {
        temperature_ratio: est(&|a| f(a).temperature_ratio()),
        temperature: est(&|a| f(a).temperature),
        lambda: (0..ns).map(|s| est(&|a| f(a).species[s].lambda)).collect(),
    };
    let kick_phases = config
        .bath
        .is_some()
        .then(|| KickPhases { pre_kick: phase(&|a| &a.pre_kick), post_kick: phase(&|a| &a.post_kick) });
    Ok(MdReport {
        error_method: method,
        replicas: runs.len(),
        temperature_ratio: est(&|a| a.mean.temperature_ratio()),
        chi1: est(&|a| a.mean.chi1()),
        temperature: est(&|a| a.mean.temperature),
        partial_temperatures: (0..ns).map(|s| est(&|a| a.mean.species[s].temperature)).collect(),
        lambda: (0..ns).map(|s| est(&|a| a.mean.species[s].lambda)).collect(),
        sixth_cumulant: (0..ns).map(|s| est(&|a| a.mean.species[s].a3)).collect(),
        kick_phases,
        collision_rate: est(&|a| a.rate / T0_PER_CODE_TIME),
        compressibility: est(&|a| a.compressibility),
        collisions: runs.iter().map(|r| r.collisions).sum(),
        tc_events: runs.iter().map(|r| r.tc_events).sum(),
        steady_samples: len,
        series: series(config, runs),
    })
}

/// The replica-averaged time series from t = 0 (see [`SeriesPoint`]).
fn series(config: &Config, runs: &[ReplicaSeries]) -> Vec<SeriesPoint> {
    let species = species_of(config);
    let (d, ns) = (config.dimension, species.len());
    let npts = runs.iter().map(|r| r.samples.len()).min().unwrap_or(0);
    (0..npts)
        .map(|k| {
            let one = |r: &ReplicaSeries| {
                MixtureEstimate::from_samples(d, &species, Phase::Mean, std::iter::once(&r.samples[k].phases))
            };
            let per: Vec<MixtureEstimate> = runs.iter().map(one).collect();
            let all =
                MixtureEstimate::from_samples(d, &species, Phase::Mean, runs.iter().map(|r| &r.samples[k].phases));
            let over = |f: &dyn Fn(&MixtureEstimate) -> f64| Estimate {
                value: f(&all),
                ..Estimate::from_independent(&per.iter().map(f).collect::<Vec<_>>())
            };
            SeriesPoint {
                time: runs[0].samples[k].time * T0_PER_CODE_TIME,
                temperature: over(&|e| e.temperature),
                chi1: over(&|e| e.chi1()),
                lambda: (0..ns).map(|i| over(&|e| e.species[i].lambda)).collect(),
            }
        })
        .collect()
}
