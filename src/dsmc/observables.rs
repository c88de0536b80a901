//! Observables of a DSMC run and their error bars.
//!
//! Per sample every replica records the power sums S_k = sum |c|^{2k} (k = 1, 2, 3) of each species of the
//! velocities relative to the instantaneous centre of mass, as [`crate::observe`] defines them for MD and
//! DSMC alike: with the kick, the cycle average of the interval's last kick interval (the trapezoid of its
//! post- and pre-kick sums, kept as diagnostics); with the exact bath, the mean over the interval's steps of
//! the conditional sums at each step's symmetric point; without a bath, the instant (the rescaling keeps the
//! velocities in the centre-of-mass frame). It also records the change of sum |v|^2 of each species in
//! collisions during the interval and the collision count.
//!
//! From a group of samples (a block, a replica, everything), [`MixtureEstimate::from_pooled`] gives the
//! one-particle moments <v^{2k}>_s of the kinetic equation (pooled means, corrected for the finite-N
//! centre-of-mass frame), and from them:
//! * T_s = m_s <v^2>_s / d (eq. tempi); T = sum_s x_s T_s (eq. temp), x_s = N_s/N; chi_1 = T_1/T;
//! * lambda_s = 2 [d <v^4> / ((d+2) <v^2>^2) - 1]: eq. (26) [eq:26]; lambda_s = 2 a_2 in the Sonine notation;
//! * the sixth-degree cumulant a_3 of f = f_M [1 + a_2 S_2(c^2) + a_3 S_3(c^2)] (Laguerre S_p = L_p^{(d/2-1)}),
//!   a_3 = 1 + 3 a_2 - d^2 <v^6> / ((d+2)(d+4) <v^2>^3); the first-Sonine approximation eq. (23) has a_3 = 0;
//! * zeta_s from the energy lost in collisions, eq. (zetai): zeta_s = -(m_s/2) Delta sum|v|^2 / (t (d/2) N_s T_s)
//!   = -Delta S_1 / (t N_s <v^2>_s); without a bath (rescaled every step) the ratio is taken step by step at
//!   the middle of the step, and reduced with v0 at the middle temperature of the step (T, and the collision
//!   rate with T^{1/2}, decay inside a step before the rescaling restores T); reduced as in eq. (zetaired)
//!   with n (not n_i: the printed n_i is a misprint, see proofs/README.md):
//!   zeta_s* = zeta_s / (n sigma_12^{d-1} v0), v0 = sqrt(2T/m̄); zeta* = sum_s x_s chi_s zeta_s* (eq. zeta).
//!
//! Error bars (one standard error, `stats::Estimate`): every replica's steady samples are cut into `blocks`
//! consecutive blocks; each block gives every quantity above, and the error is the standard error over all
//! R x B block values (dof R B - 1). Replicas are independent by construction (own seed); blocks are
//! independent when much longer than the integrated autocorrelation time, which is measured and reported
//! (`autocorrelation_samples`). The error over the R replica values alone is reported next to it as a check.
//! Central values are the same quantities of the pooled samples.

use serde::Serialize;

use super::spec::{Spec, T0_PER_CODE_TIME};
use super::state::norm2;
use crate::mixture::gamma_half;
use crate::observe::{KickPhases, MixtureEstimate, Phase, PhaseEstimates, Species};
use crate::stats::{Estimate, integrated_autocorrelation_time};

/// One sample of one replica.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SampleRecord {
    /// Code time the sample belongs to (the middle of what it averages).
    pub time: f64,
    /// Power sums sum |c|^2, |c|^4, |c|^6 of each species (the estimator: cycle or step average).
    pub sums: [[f64; 3]; 2],
    /// The same just before the kick that closes the sampled kick interval (= `sums` without a kick).
    pub pre_kick: [[f64; 3]; 2],
    /// The same just after the kick that opened it (= `sums` without a kick).
    pub post_kick: [[f64; 3]; 2],
    /// Change of sum |v|^2 of each species in the collisions of the interval that ends here.
    pub energy: [f64; 2],
    /// Without a bath: sum over the steps of the interval of zeta_s dt (measured step by step).
    pub zeta_steps: [f64; 2],
    pub collisions: u64,
}

/// What a finished replica hands back (and a running one has produced so far).
#[derive(Debug, Clone, PartialEq)]
pub struct ReplicaOutput {
    /// Every sample, equilibration included.
    pub records: Vec<SampleRecord>,
    /// Scaled-speed histograms of the steady samples.
    pub histogram: Histogram,
    pub collisions: u64,
    pub candidates: u64,
    /// Change of sum |v|^2 per species in all the collisions of the replica.
    pub energy: [f64; 2],
    /// Centre-of-mass power sums of the initial state (t = 0, the first point of the time series).
    pub initial: [[f64; 3]; 2],
    /// Lazy engine: speed bounds stated (each may fail with probability <= `lazy::EPSILON`), and touches
    /// that found a speed above its bound (0 for the split engines).
    pub bounds_stated: u64,
    pub bound_violations: u64,
}

/// Histogram bins of the scaled speed x = |v| (m_s / (2 T_s))^{1/2} (T_s of the sample).
pub const SPEED_BINS: usize = 112;
/// Upper edge of the last bin.
pub const SPEED_MAX: f64 = 7.0;

/// Scaled-speed counts of each species.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    pub counts: [Vec<u64>; 2],
    /// Speeds beyond [`SPEED_MAX`].
    pub overflow: [u64; 2],
}

impl Default for Histogram {
    fn default() -> Self {
        Self::new()
    }
}

impl Histogram {
    pub fn new() -> Histogram {
        Histogram { counts: [vec![0; SPEED_BINS], vec![0; SPEED_BINS]], overflow: [0; 2] }
    }

    /// Add every particle of a sample (`sums` are the sample's power sums).
    pub fn add<const D: usize>(&mut self, v: &[Vec<[f64; D]>; 2], sums: &[[f64; 3]; 2]) {
        for s in 0..2 {
            // x^2 = m v^2 / (2 T_s) = d v^2 / (2 <v^2>).
            let scale = D as f64 * v[s].len() as f64 / (2.0 * sums[s][0]);
            let per = SPEED_BINS as f64 / SPEED_MAX;
            for u in &v[s] {
                let x = (norm2(u) * scale).sqrt();
                let b = (x * per) as usize;
                if b < SPEED_BINS {
                    self.counts[s][b] += 1;
                } else {
                    self.overflow[s] += 1;
                }
            }
        }
    }
}

/// The quantities of one group of samples.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Quantities {
    ratio: f64,
    chi1: f64,
    temperature: f64,
    partial: [f64; 2],
    lambda: [f64; 2],
    a3: [f64; 2],
    zeta: [f64; 2],
    cooling_rate: f64,
    /// Collisions per particle per t0.
    rate: f64,
}

const QUANTITIES: usize = 14;

impl Quantities {
    fn flat(&self) -> [f64; QUANTITIES] {
        [
            self.ratio,
            self.chi1,
            self.temperature,
            self.partial[0],
            self.partial[1],
            self.lambda[0],
            self.lambda[1],
            self.a3[0],
            self.a3[1],
            self.zeta[0],
            self.zeta[1],
            self.cooling_rate,
            self.rate,
            0.0,
        ]
    }
}

/// The power sums of a record at one phase of the kick cycle.
fn sums_of(r: &SampleRecord, phase: Phase) -> &[[f64; 3]] {
    match phase {
        Phase::Mean => &r.sums,
        Phase::PreKick => &r.pre_kick,
        Phase::PostKick => &r.post_kick,
    }
}

/// The simulated species of a run.
fn species(spec: &Spec) -> [Species; 2] {
    [0, 1].map(|s| Species { mass: spec.mass[s], count: spec.counts[s] })
}

/// The mixture estimate of the `phase` sums pooled over `groups`.
fn estimate(spec: &Spec, groups: &[&[SampleRecord]], phase: Phase) -> MixtureEstimate {
    let records = groups.iter().flat_map(|g| g.iter());
    MixtureEstimate::from_sum_sets(spec.dimension, &species(spec), records.map(|r| sums_of(r, phase)))
}

fn quantities(spec: &Spec, groups: &[&[SampleRecord]]) -> Quantities {
    let n: usize = groups.iter().map(|g| g.len()).sum();
    let mut energy = [0.0; 2];
    let mut zeta_steps = [0.0; 2];
    let mut collisions = 0u64;
    for r in groups.iter().flat_map(|g| g.iter()) {
        for s in 0..2 {
            energy[s] += r.energy[s];
            zeta_steps[s] += r.zeta_steps[s];
        }
        collisions += r.collisions;
    }
    let e = estimate(spec, groups, Phase::Mean);
    let d = spec.dimension as f64;
    let time = n as f64 * spec.sample_time();
    let x = spec.mole_fraction();
    let mut q = Quantities {
        ratio: e.temperature_ratio(),
        chi1: e.chi1(),
        temperature: e.temperature,
        ..Quantities::default()
    };
    for (s, c) in e.species.iter().enumerate() {
        q.partial[s] = c.temperature;
        q.lambda[s] = c.lambda;
        q.a3[s] = c.a3;
        // N_s <v^2>_s = N_s d T_s / m_s.
        let total_v2 = spec.counts[s] as f64 * d * c.temperature / spec.mass[s];
        q.zeta[s] = match spec.bath {
            Some(_) => -energy[s] / (time * total_v2),
            None => zeta_steps[s] / time,
        };
    }
    let v0 = (2.0 * q.temperature / spec.reduced_mass).sqrt();
    let scale = spec.collision_density * v0;
    for s in 0..2 {
        q.zeta[s] /= scale;
    }
    q.cooling_rate = (0..2).map(|s| x[s] * q.partial[s] / q.temperature * q.zeta[s]).sum();
    q.rate = 2.0 * collisions as f64 / (spec.particles() as f64 * time) / T0_PER_CODE_TIME;
    q
}

/// One point of the replica-averaged time series (equilibration included).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeriesPoint {
    /// t / t0.
    pub time: f64,
    pub temperature: Estimate,
    pub chi1: Estimate,
    pub lambda: [Estimate; 2],
}

/// The scaled speed distribution of each species: P(x) dx with x = |v| (m_s/(2 T_s))^{1/2}, normalised to
/// one over all speeds, next to the Maxwellian 2 x^{d-1} e^{-x^2}/Gamma(d/2) and the first-Sonine form
/// (eq. 23 [eq:23]) at the measured lambda_s.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpeedDistribution {
    /// Bin centres.
    pub x: Vec<f64>,
    pub density: [Vec<Estimate>; 2],
    pub maxwellian: Vec<f64>,
    /// First Sonine at the measured lambda_s.
    pub sonine: [Vec<f64>; 2],
}

/// Maxwellian scaled-speed density in d dimensions, 2 x^{d-1} e^{-x^2} / Gamma(d/2).
pub fn maxwellian_speed_density(d: usize, x: f64) -> f64 {
    2.0 * x.powi(d as i32 - 1) * (-x * x).exp() / gamma_half(d)
}

/// First-Sonine scaled-speed density (eq. 23 [eq:23] with theta c^2 = x^2).
pub fn sonine_speed_density(d: usize, lambda: f64, x: f64) -> f64 {
    let df = d as f64;
    let x2 = x * x;
    maxwellian_speed_density(d, x) * (1.0 + 0.25 * lambda * (x2 * x2 - (df + 2.0) * x2 + df * (df + 2.0) / 4.0))
}

/// The summary of all replicas.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// "blocks" (R x B block values) — see the module documentation.
    pub error_method: &'static str,
    pub replicas: usize,
    pub blocks_per_replica: usize,
    pub steady_samples_per_replica: usize,
    pub temperature_ratio: Estimate,
    pub chi1: Estimate,
    /// T / T0.
    pub temperature: Estimate,
    pub partial_temperatures: [Estimate; 2],
    pub lambda: [Estimate; 2],
    /// Sixth-degree Sonine coefficients a_3 of each species.
    pub sixth_cumulant: [Estimate; 2],
    /// zeta_s* measured from the energy lost in collisions.
    pub zeta: [Estimate; 2],
    /// zeta* = sum_s x_s chi_s zeta_s*.
    pub cooling_rate: Estimate,
    /// Collisions per particle per t0.
    pub collision_rate: Estimate,
    /// The estimators read just before and just after the kicks (kick bath only): the phase diagnostics.
    pub kick_phases: Option<KickPhases>,
    /// The same quantities with errors from the R replica values only (R - 1 dof): a check of the blocks.
    pub replica_errors: ReplicaErrors,
    /// Integrated autocorrelation time, in samples, of the per-sample T1/T2, lambda_1 and lambda_2 (replica 0).
    pub autocorrelation_samples: [f64; 3],
    pub collisions: u64,
    pub candidates: u64,
    /// Exact-in-time engine: an upper bound on the probability that any speed bound of the run failed
    /// (bounds stated times `lazy::EPSILON`; 0 for the split engines), and the touches that found a speed
    /// above its bound (a detected failure; 0 expected).
    pub majorant_miss_probability: f64,
    pub bound_violations: u64,
    pub series: Vec<SeriesPoint>,
    pub speed: SpeedDistribution,
}

/// Errors of the main quantities over replicas only.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReplicaErrors {
    pub temperature_ratio: f64,
    pub chi1: f64,
    pub temperature: f64,
    pub lambda: [f64; 2],
    pub sixth_cumulant: [f64; 2],
    pub zeta: [f64; 2],
}

/// Blocks per replica for the error bars.
pub const BLOCKS: usize = 10;

/// Combine the replicas (see the module documentation).
pub fn summarise(spec: &Spec, outputs: &[ReplicaOutput]) -> crate::Result<Report> {
    use crate::error::Error;
    if outputs.is_empty() {
        return Err(Error::Unsupported("dsmc: no replica was run".into()));
    }
    let skip = spec.equilibration_samples as usize;
    let steady: Vec<&[SampleRecord]> = outputs.iter().map(|o| &o.records[skip.min(o.records.len())..]).collect();
    let len = steady.iter().map(|s| s.len()).min().unwrap_or(0);
    if len == 0 {
        return Err(Error::field("dsmc.duration", "gives no steady sample"));
    }
    let blocks = BLOCKS.min(len);
    let per = len / blocks;
    let pooled = quantities(spec, &steady.iter().map(|s| &s[..len]).collect::<Vec<_>>());
    let block_values: Vec<[f64; QUANTITIES]> = steady
        .iter()
        .flat_map(|s| (0..blocks).map(move |b| &s[b * per..(b + 1) * per]))
        .map(|b| quantities(spec, &[b]).flat())
        .collect();
    let replica_values: Vec<[f64; QUANTITIES]> = steady.iter().map(|s| quantities(spec, &[&s[..len]]).flat()).collect();
    let central = pooled.flat();
    let est = |values: &[[f64; QUANTITIES]], k: usize| {
        let e = Estimate::from_independent(&values.iter().map(|v| v[k]).collect::<Vec<_>>());
        Estimate { value: central[k], ..e }
    };
    let b = |k| est(&block_values, k);
    let r = |k| est(&replica_values, k).err;
    // Autocorrelation of per-sample quantities (replica 0).
    let s0 = steady[0];
    let d = spec.dimension as f64;
    let per_sample = |f: &dyn Fn(&SampleRecord) -> f64| s0.iter().map(f).collect::<Vec<f64>>();
    let lam = |r: &SampleRecord, s: usize| {
        let ns = spec.counts[s] as f64;
        let (m2, m4) = (r.sums[s][0] / ns, r.sums[s][1] / ns);
        2.0 * (d * m4 / ((d + 2.0) * m2 * m2) - 1.0)
    };
    let ratio_series = per_sample(&|r| {
        r.sums[0][0] * spec.mass[0] / spec.counts[0] as f64 / (r.sums[1][0] * spec.mass[1] / spec.counts[1] as f64)
    });
    let autocorrelation = [
        integrated_autocorrelation_time(&ratio_series),
        integrated_autocorrelation_time(&per_sample(&|r| lam(r, 0))),
        integrated_autocorrelation_time(&per_sample(&|r| lam(r, 1))),
    ];
    let series = series(spec, outputs);
    let blocks_of = |read: Phase| -> Vec<MixtureEstimate> {
        steady
            .iter()
            .flat_map(|s| (0..blocks).map(move |b| &s[b * per..(b + 1) * per]))
            .map(|b| estimate(spec, &[b], read))
            .collect()
    };
    let phase = |read: Phase| {
        let values = blocks_of(read);
        let central = estimate(spec, &steady.iter().map(|s| &s[..len]).collect::<Vec<_>>(), read);
        let e = |f: &dyn Fn(&MixtureEstimate) -> f64| Estimate {
            value: f(&central),
            ..Estimate::from_independent(&values.iter().map(f).collect::<Vec<_>>())
        };
        PhaseEstimates {
            temperature_ratio: e(&|m| m.temperature_ratio()),
            temperature: e(&|m| m.temperature),
            lambda: vec![e(&|m| m.species[0].lambda), e(&|m| m.species[1].lambda)],
        }
    };
    let kick_phases = spec
        .bath_step
        .is_kick()
        .then(|| KickPhases { pre_kick: phase(Phase::PreKick), post_kick: phase(Phase::PostKick) });
    let speed = speed_distribution(spec, outputs, [pooled.lambda[0], pooled.lambda[1]]);
    Ok(Report {
        error_method: "blocks",
        replicas: outputs.len(),
        blocks_per_replica: blocks,
        steady_samples_per_replica: len,
        temperature_ratio: b(0),
        chi1: b(1),
        temperature: b(2),
        partial_temperatures: [b(3), b(4)],
        lambda: [b(5), b(6)],
        sixth_cumulant: [b(7), b(8)],
        zeta: [b(9), b(10)],
        cooling_rate: b(11),
        collision_rate: b(12),
        kick_phases,
        replica_errors: ReplicaErrors {
            temperature_ratio: r(0),
            chi1: r(1),
            temperature: r(2),
            lambda: [r(5), r(6)],
            sixth_cumulant: [r(7), r(8)],
            zeta: [r(9), r(10)],
        },
        autocorrelation_samples: autocorrelation,
        collisions: outputs.iter().map(|o| o.collisions).sum(),
        candidates: outputs.iter().map(|o| o.candidates).sum(),
        majorant_miss_probability: outputs.iter().map(|o| o.bounds_stated as f64).sum::<f64>() * super::lazy::EPSILON,
        bound_violations: outputs.iter().map(|o| o.bound_violations).sum(),
        series,
        speed,
    })
}

/// The replica-averaged series from t = 0 (equilibration included): at each sample time the estimators of the
/// sums pooled over the replicas, with one standard error over the replicas' own values (R - 1 dof).
fn series(spec: &Spec, outputs: &[ReplicaOutput]) -> Vec<SeriesPoint> {
    let sp = species(spec);
    let npts = outputs.iter().map(|o| o.records.len()).min().unwrap_or(0);
    let at = |sums: &[[[f64; 3]; 2]], time: f64| {
        let pool =
            |sets: &[[[f64; 3]; 2]]| MixtureEstimate::from_sum_sets(spec.dimension, &sp, sets.iter().map(|x| &x[..]));
        let per: Vec<MixtureEstimate> = sums.chunks(1).map(pool).collect();
        let all = pool(sums);
        let e = |f: &dyn Fn(&MixtureEstimate) -> f64| Estimate {
            value: f(&all),
            ..Estimate::from_independent(&per.iter().map(f).collect::<Vec<_>>())
        };
        SeriesPoint {
            time: time * T0_PER_CODE_TIME,
            temperature: e(&|m| m.temperature),
            chi1: e(&|m| m.chi1()),
            lambda: [e(&|m| m.species[0].lambda), e(&|m| m.species[1].lambda)],
        }
    };
    let start = at(&outputs.iter().map(|o| o.initial).collect::<Vec<_>>(), 0.0);
    std::iter::once(start)
        .chain(
            (0..npts).map(|k| {
                at(&outputs.iter().map(|o| o.records[k].sums).collect::<Vec<_>>(), outputs[0].records[k].time)
            }),
        )
        .collect()
}

fn speed_distribution(spec: &Spec, outputs: &[ReplicaOutput], lambda: [f64; 2]) -> SpeedDistribution {
    let d = spec.dimension;
    let width = SPEED_MAX / SPEED_BINS as f64;
    let x: Vec<f64> = (0..SPEED_BINS).map(|b| (b as f64 + 0.5) * width).collect();
    let density = [0usize, 1].map(|s| {
        let totals: Vec<f64> = outputs
            .iter()
            .map(|o| (o.histogram.counts[s].iter().sum::<u64>() + o.histogram.overflow[s]) as f64)
            .collect();
        let grand: f64 = totals.iter().sum();
        (0..SPEED_BINS)
            .map(|b| {
                let pooled = outputs.iter().map(|o| o.histogram.counts[s][b]).sum::<u64>() as f64;
                let value = pooled / (grand * width);
                if outputs.len() >= 2 {
                    let per: Vec<f64> = outputs
                        .iter()
                        .zip(&totals)
                        .map(|(o, t)| o.histogram.counts[s][b] as f64 / (t * width))
                        .collect();
                    Estimate { value, ..Estimate::from_independent(&per) }
                } else {
                    // One replica: counting error only (samples are correlated; an underestimate).
                    Estimate::normal(value, pooled.sqrt() / (grand * width))
                }
            })
            .collect()
    });
    SpeedDistribution {
        maxwellian: x.iter().map(|&x| maxwellian_speed_density(d, x)).collect(),
        sonine: [0, 1].map(|s| x.iter().map(|&x| sonine_speed_density(d, lambda[s], x)).collect()),
        x,
        density,
    }
}
