//! The typed run specification of an MD run, in code units: the engine's [`Config`] (what one replica
//! simulates), the [`Plan`] (how long, when to sample) and the replica count. The scene layer builds it once
//! (`scene::MdRecord::to_run`); the engine never sees a scene record. [`Config::validate`] is the one check
//! of what the engine needs (the scene layer checks only the ranges of its own table).

use serde::Serialize;

use crate::bath::{Bath, NoiseKind};
use crate::error::{Error, Result};
use crate::mixture::{Species, unit_ball_volume};
use crate::model::Model;

use super::T0_PER_CODE_TIME;

/// Run configuration in code units (time τ = σ0 (m0/T0)^{1/2}).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// d = 2 (disks) or 3 (spheres).
    pub dimension: usize,
    pub species: Vec<Species>,
    /// Particles of each species.
    pub counts: Vec<usize>,
    /// α_ij, row-major s × s, symmetric.
    pub alpha: Vec<f64>,
    /// Box edge L, from the counts, the diameters and the volume fraction: L^d = Σ_i N_i v_d (σ_i/2)^d / φ.
    pub box_length: f64,
    /// The bath of eqs. (v1)-(v2); `None` for free evolution.
    pub bath: Option<Bath>,
    /// Window length: the kick interval Δt (eq. (5) [eq:5]) with a bath; without a bath an engine choice (a whole
    /// multiple of the sampling interval, see [`Plan`]).
    pub window: f64,
    /// Distribution of w in eq. (v2).
    pub noise: NoiseKind,
    /// TC collapse guard time t_c (0 disables).
    pub tc: f64,
    /// Temperature of the Gaussian start (every species at the same T).
    pub initial_temperature: f64,
    /// Seed of replica 0; replica r uses the ChaCha key derived from (seed, r).
    pub seed: u64,
    /// Relative overlap |r| < σ_ij (1 - tolerance) at a collision that stops the run with an error.
    pub overlap_tolerance: f64,
}

impl Config {
    /// One species or several, at volume fraction `phi`; no bath; α_ij given row-major.
    pub fn new(
        dimension: usize,
        species: Vec<Species>,
        counts: Vec<usize>,
        alpha: Vec<f64>,
        phi: f64,
        window: f64,
    ) -> Result<Config> {
        let box_length = box_length(dimension, &species, &counts, phi)?;
        let c = Config {
            dimension,
            species,
            counts,
            alpha,
            box_length,
            bath: None,
            window,
            noise: NoiseKind::Gaussian,
            tc: 0.0,
            initial_temperature: 1.0,
            seed: 1,
            overlap_tolerance: 1e-8,
        };
        c.validate()?;
        Ok(c)
    }

    /// Total number of particles.
    pub fn particles(&self) -> usize {
        self.counts.iter().sum()
    }

    /// Number density N / L^d.
    pub fn number_density(&self) -> f64 {
        self.particles() as f64 / self.box_length.powi(self.dimension as i32)
    }

    /// Volume fraction φ = Σ_i N_i v_d (σ_i/2)^d / L^d.
    pub fn volume_fraction(&self) -> f64 {
        let d = self.dimension as i32;
        let v: f64 = self
            .species
            .iter()
            .zip(&self.counts)
            .map(|(s, &n)| n as f64 * unit_ball_volume(self.dimension) * (s.diameter / 2.0).powi(d))
            .sum();
        v / self.box_length.powi(d)
    }

    /// α_ij.
    #[inline]
    pub fn alpha(&self, i: usize, j: usize) -> f64 {
        self.alpha[i * self.species.len() + j]
    }

    /// σ_ij = (σ_i + σ_j)/2.
    pub fn sigma(&self, i: usize, j: usize) -> f64 {
        0.5 * (self.species[i].diameter + self.species[j].diameter)
    }

    /// Largest σ_ij.
    pub fn max_sigma(&self) -> f64 {
        self.species.iter().map(|s| s.diameter).fold(0.0, f64::max)
    }

    /// Range and consistency checks; errors name the field.
    pub fn validate(&self) -> Result<()> {
        let s = self.species.len();
        if !(self.dimension == 2 || self.dimension == 3) {
            return Err(Error::field(
                "dimension",
                format!("event-driven MD supports d = 2 and 3, got {}", self.dimension),
            ));
        }
        if s == 0 || self.counts.len() != s || self.alpha.len() != s * s {
            return Err(Error::field("species", "needs one count per species and an s x s restitution matrix"));
        }
        if s > u16::MAX as usize {
            return Err(Error::field("species", "too many species"));
        }
        for (k, sp) in self.species.iter().enumerate() {
            if !(sp.mass.is_finite() && sp.mass > 0.0) {
                return Err(Error::field(format!("species[{}].mass", k + 1), "must be positive and finite"));
            }
            if !(sp.diameter.is_finite() && sp.diameter > 0.0) {
                return Err(Error::field(format!("species[{}].diameter", k + 1), "must be positive and finite"));
            }
        }
        for i in 0..s {
            for j in 0..s {
                let a = self.alpha(i, j);
                if !(a > 0.0 && a <= 1.0) || a != self.alpha(j, i) {
                    return Err(Error::field(
                        "restitution",
                        format!("alpha_{}{} = {a} must be in (0, 1] and symmetric", i + 1, j + 1),
                    ));
                }
            }
        }
        if self.particles() < 2 {
            return Err(Error::field("md.particles", "must be >= 2"));
        }
        if !(self.window.is_finite() && self.window > 0.0) {
            let key = if self.bath.is_some() { "md.dt" } else { "md.sample_every" };
            return Err(Error::field(key, format!("must be positive, got {}", self.window)));
        }
        if !(self.tc.is_finite() && self.tc >= 0.0) {
            return Err(Error::field("md.tc", "must be >= 0"));
        }
        if !(self.initial_temperature.is_finite() && self.initial_temperature > 0.0) {
            return Err(Error::field("md.initial_temperature", "must be positive"));
        }
        if self.box_length < 3.0 * self.max_sigma() {
            return Err(Error::field(
                "md.particles",
                format!(
                    "gives a box of edge L = {:.4} < 3 sigma_max = {:.4}: the cell lists need at least 3 cells per side; use more particles",
                    self.box_length,
                    3.0 * self.max_sigma()
                ),
            ));
        }
        Ok(())
    }
}

fn box_length(d: usize, species: &[Species], counts: &[usize], phi: f64) -> Result<f64> {
    if !(phi > 0.0 && phi < 1.0) {
        return Err(Error::field("volume_fraction", format!("event-driven MD needs 0 < phi < 1, got {phi}")));
    }
    if species.len() != counts.len() {
        return Err(Error::field("species", "one count per species"));
    }
    let vol: f64 = species
        .iter()
        .zip(counts)
        .map(|(s, &n)| n as f64 * unit_ball_volume(d) * (s.diameter / 2.0).powi(d as i32))
        .sum();
    Ok((vol / phi).powf(1.0 / d as f64))
}

/// When samples are taken relative to the windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Sampling {
    /// With a bath (window = Δt): one sample at the end of every k-th window (before the kick).
    EveryWindows(u64),
    /// Without a bath: s samples per window, equally spaced, the last at the window end. Velocities are
    /// read between events, so a sample never ends a window and never forces a re-prediction.
    PerWindow(u64),
}

/// How long to run and when to sample, in windows and samples (integers, so sample times are exact).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Plan {
    /// Windows in total (equilibration included).
    pub total_windows: u64,
    /// Samples after the one at t = 0.
    pub samples: u64,
    /// Sample k (t = k × sampling interval) enters the steady-state averages iff k >= steady_from.
    pub steady_from: u64,
    pub sampling: Sampling,
}

impl Plan {
    /// From the `[md]` times in t0 and the window (code units). With a bath `sample_every` must be a whole
    /// number of kicks; without one the window is a whole number of sampling intervals. Equilibration and
    /// duration are rounded to whole sampling intervals, the total to whole windows (rounded up).
    pub fn new(window: f64, bath: bool, equilibration: f64, duration: f64, sample_every: f64) -> Result<Plan> {
        let every_code = sample_every / T0_PER_CODE_TIME;
        let sampling = if bath {
            let every = (every_code / window).round();
            if every < 1.0 || (every * window - every_code).abs() > 1e-6 * every_code {
                return Err(Error::field(
                    "md.sample_every",
                    format!("must be a whole multiple of md.dt = {} (got {sample_every})", window * T0_PER_CODE_TIME),
                ));
            }
            Sampling::EveryWindows(every as u64)
        } else {
            let per = (window / every_code).round().max(1.0);
            if (per * every_code - window).abs() > 1e-9 * window {
                return Err(Error::field(
                    "md.sample_every",
                    "without a bath the window must be a whole number of sampling intervals",
                ));
            }
            Sampling::PerWindow(per as u64)
        };
        let steady_from = (equilibration / sample_every).round() as u64;
        let duration_samples = (duration / sample_every).round() as u64;
        if duration_samples < 2 {
            return Err(Error::field("md.duration", "must cover at least two samples (2 * md.sample_every)"));
        }
        let samples = steady_from + duration_samples;
        let total_windows = match sampling {
            Sampling::EveryWindows(k) => samples * k,
            Sampling::PerWindow(s) => samples.div_ceil(s),
        };
        let samples = match sampling {
            Sampling::EveryWindows(_) => samples,
            Sampling::PerWindow(s) => total_windows * s,
        };
        Ok(Plan { total_windows, samples, steady_from, sampling })
    }
}

/// Blocks of the error estimate of a single replica (`observables`): it needs 2 × ERROR_BLOCKS + 1 steady samples.
pub const ERROR_BLOCKS: usize = 10;

impl Plan {
    /// Steady samples per replica (the sample at `steady_from` included).
    pub fn steady_samples(&self) -> u64 {
        self.samples + 1 - self.steady_from
    }

    /// Whether the steady samples suffice for the error bars of `replicas` replicas (one replica: block errors
    /// over [`ERROR_BLOCKS`] blocks; several: between replicas), checked before anything runs.
    pub fn check_errors(&self, replicas: usize) -> Result<()> {
        let need = 2 * ERROR_BLOCKS as u64 + 1;
        if replicas == 1 && self.steady_samples() < need {
            return Err(Error::field(
                "md.duration",
                format!(
                    "one replica needs >= {need} steady samples for block errors, the duration gives {}: lengthen \
                     md.duration, sample more often or run md.replicas >= 2",
                    self.steady_samples()
                ),
            ));
        }
        Ok(())
    }

    /// Code time of sample k for windows of length `window`.
    pub fn sample_time(&self, k: u64, window: f64) -> f64 {
        match self.sampling {
            Sampling::EveryWindows(e) => (k * e) as f64 * window,
            Sampling::PerWindow(s) => (k / s) as f64 * window + (k % s) as f64 * (window / s as f64),
        }
    }
}

/// Everything an MD run needs, typed, in code units: built once by the scene layer.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    pub config: Config,
    pub plan: Plan,
    /// Independent replicas (replica r: ChaCha key from seed + r).
    pub replicas: usize,
    /// The model of the scene with the Fokker-Planck bath equivalent to the simulated kick
    /// ([`Bath::fokker_planck_equivalent`]): the model the theory must be evaluated for.
    pub theory: Model,
    /// How the kick interval was chosen.
    pub kick_interval: KickInterval,
}

/// The kick interval of a run and the biases it implies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KickInterval {
    /// Δt in t0 (`None` without a bath).
    pub dt: Option<f64>,
    /// Chosen by `dt = "auto"`.
    pub auto: bool,
    /// The largest kick strength ε_s over the species ([`kick_strength`], at the theory's steady T_s).
    pub kick_strength: f64,
    /// Relative bias of the cycle-averaged T1/T2 bounded by the measured law [`KICK_RATIO_BIAS`] × ε.
    pub temperature_ratio_bias: f64,
    /// Relative bias of T of the discrete kick against eq. (10), elastic case, lightest species.
    pub temperature_bias: f64,
    /// Bias of λ_i of the discrete kick against eq. (10), elastic case (0 for Gaussian noise).
    pub lambda_bias: f64,
    /// Bias of the cycle-averaged λ_i bounded by the measured law [`KICK_LAMBDA_BIAS`] × ε² (Gaussian noise).
    pub lambda_strength_bias: f64,
    /// The expected relative standard errors of T and T1/T2 and the standard error of λ_i of the run
    /// ([`expected_errors`]) that `"auto"` compares the biases with.
    pub expected_temperature_err: f64,
    pub expected_temperature_ratio_err: f64,
    pub expected_lambda_err: f64,
}

/// The fraction of the run's expected error bar that `dt = "auto"` allows the kick bias to reach.
pub const AUTO_BIAS_FRACTION: f64 = 0.2;

/// The measured bound on the kick's bias of the cycle-averaged T1/T2 against the exact Fokker–Planck bath,
/// |Δ(T1/T2)| / (T1/T2) <= KICK_RATIO_BIAS × max_s ε_s (docs/observables.md, Sec. 4: DSMC at the Fig. 1 state
/// and a dense σ = 0.01 state, Δt = 0.005 … 0.1 t0, ε up to 0.24; the largest measured ratio, 0.072 ± 0.003 at
/// ε = 0.24, plus two of its errors, rounded up).
pub const KICK_RATIO_BIAS: f64 = 0.08;

/// The measured bound on the kick's bias of the cycle-averaged λ_i with Gaussian noise, |Δλ| <=
/// KICK_LAMBDA_BIAS × ε² (docs/observables.md, Sec. 4: Δλ_2 = 0.50 ε² at both dense points, ε = 0.12 and 0.24,
/// within the errors of the Fig. 1 points; the bound adds two errors of the ε = 0.12 point).
pub const KICK_LAMBDA_BIAS: f64 = 0.65;

/// The kick strength of a species of mass m at temperature T: the variance one kick's noise adds over the
/// thermal variance, ε = ξ_b² ⟨w²⟩ Δt / (m^{λ−1} T) (Sec. II asks v^(ξ) ≪ (2T/m)^{1/2}, i.e. ε ≪ 1). In the
/// elastic case T = T_bath and ε/2 = γ_b Δt / m^β, the first-order elastic bias [`Bath::kick_bias`].
pub fn kick_strength(bath: &Bath, kind: NoiseKind, mass: f64, temperature: f64, dt: f64) -> f64 {
    bath.xi_b2 * kind.variance() * dt / (mass.powf(bath.lambda - 1.0) * temperature)
}

/// The largest kick strength over the species at their steady temperatures `temperatures`.
pub fn largest_kick_strength(config: &Config, bath: &Bath, temperatures: &[f64], dt: f64) -> f64 {
    config
        .species
        .iter()
        .zip(temperatures)
        .map(|(s, &t)| kick_strength(bath, config.noise, s.mass, t, dt))
        .fold(0.0, f64::max)
}

/// Bias of λ_i of the discrete kick, elastic and collisionless: after many kicks v = Σ_k a^k s w_k, whose
/// components have the excess kurtosis γ2(w) (1 - a²)/(1 + a²) = γ2(w) tanh(γ_b Δt / m^β); for independent
/// components eq. (26) gives λ = 2 γ2 / (d + 2). γ2(w) = 0 (Gaussian), -6/5 (either uniform noise).
pub fn kick_lambda_bias(bath: &Bath, kind: NoiseKind, dimension: usize, mass: f64, dt: f64) -> f64 {
    let g2 = match kind {
        NoiseKind::Gaussian => 0.0,
        NoiseKind::Uniform | NoiseKind::PaperUniform => -1.2,
    };
    2.0 * g2 * (bath.gamma_b * dt / mass.powf(bath.beta)).tanh() / (dimension as f64 + 2.0)
}

/// Expected errors of a run of `replicas` × `duration` (code time, as `sample_every`): the relative standard
/// errors of T, sqrt(2/(d n)) f, and of T1/T2, sqrt(2/(d n_1) + 2/(d n_2)) f, and the standard error of λ_i,
/// sqrt(v_λ / n_min) f, with f = sqrt(τ_int / (R D)), v_λ = N Var(λ̂) of the Gaussian (delta method on the
/// sample moments of c²), and τ_int = m_min^β / γ_b the integrated autocorrelation time of the collisionless
/// bath (T relaxes as e^{-2 γ_b t / m^β}), floored at the sampling interval. Collisions only shorten τ_int,
/// so these overstate the errors (measured: by about 2 on T1/T2 at the Fig. 1 state, docs/observables.md);
/// the run reports them next to its measured error bars.
pub fn expected_errors(
    config: &Config,
    bath: &Bath,
    replicas: usize,
    duration: f64,
    sample_every: f64,
) -> ExpectedErrors {
    let d = config.dimension as f64;
    let n = config.particles() as f64;
    let n_min = config.counts.iter().copied().min().unwrap_or(1).max(1) as f64;
    let m_min = config.species.iter().map(|s| s.mass).fold(f64::INFINITY, f64::min);
    let tau = if bath.gamma_b > 0.0 { m_min.powf(bath.beta) / bath.gamma_b } else { f64::INFINITY };
    let tau = tau.max(sample_every);
    let time_factor = (tau / (replicas as f64 * duration)).min(1.0).sqrt();
    // Moments of X = c²/σ² for a Gaussian in d dimensions: E X^k = d (d+2) ... (d+2k-2).
    let e = |k: usize| (0..k).map(|j| d + 2.0 * j as f64).product::<f64>();
    let (m1, m2, m3, m4) = (e(1), e(2), e(3), e(4));
    let var_r = (m4 - m2 * m2) / m1.powi(4) - 4.0 * m2 * (m3 - m1 * m2) / m1.powi(5)
        + 4.0 * m2 * m2 * (m2 - m1 * m1) / m1.powi(6);
    let v_lambda = (2.0 * d / (d + 2.0)).powi(2) * var_r;
    let ratio: f64 = config.counts.iter().map(|&c| 2.0 / (d * c.max(1) as f64)).sum();
    ExpectedErrors {
        temperature: (2.0 / (d * n)).sqrt() * time_factor,
        temperature_ratio: ratio.sqrt() * time_factor,
        lambda: (v_lambda / n_min).sqrt() * time_factor,
    }
}

/// What [`expected_errors`] returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExpectedErrors {
    /// Relative standard error of T.
    pub temperature: f64,
    /// Relative standard error of T1/T2.
    pub temperature_ratio: f64,
    /// Standard error of λ_i.
    pub lambda: f64,
}

/// `dt = "auto"`: the largest Δt (code units), a whole fraction of `sample_every`, whose biases on T1/T2 (the
/// measured law [`KICK_RATIO_BIAS`] × ε at the steady `temperatures` of the theory), on λ_i (the measured
/// [`KICK_LAMBDA_BIAS`] × ε², and [`kick_lambda_bias`] for non-Gaussian noise) and on T (the elastic
/// [`Bath::kick_bias`] of the lightest species, which bounds the measured inelastic bias of T at both states
/// of docs/observables.md) all stay at or below [`AUTO_BIAS_FRACTION`] of the run's expected errors
/// ([`expected_errors`]).
pub fn auto_kick_interval(
    config: &Config,
    bath: &Bath,
    temperatures: &[f64],
    replicas: usize,
    duration: f64,
    sample_every: f64,
) -> f64 {
    let errors = expected_errors(config, bath, replicas, duration, sample_every);
    let masses: Vec<f64> = config.species.iter().map(|s| s.mass).collect();
    // ε is linear in Δt: ε(Δt) = Δt ε(1).
    let per_unit = largest_kick_strength(config, bath, temperatures, 1.0);
    let mut dt = if per_unit > 0.0 {
        let ratio = AUTO_BIAS_FRACTION * errors.temperature_ratio / (KICK_RATIO_BIAS * per_unit);
        let lambda = (AUTO_BIAS_FRACTION * errors.lambda / KICK_LAMBDA_BIAS).sqrt() / per_unit;
        ratio.min(lambda)
    } else {
        f64::INFINITY
    };
    if bath.gamma_b > 0.0 {
        dt = dt.min(bath.largest_kick_interval(&masses, AUTO_BIAS_FRACTION * errors.temperature));
    }
    if config.noise != NoiseKind::Gaussian && bath.gamma_b > 0.0 {
        // |λ bias| = 2.4/(d+2) tanh(γ_b Δt / m^β) <= f err_λ.
        let m_min = masses.iter().map(|m| m.powf(bath.beta)).fold(f64::INFINITY, f64::min);
        let y = AUTO_BIAS_FRACTION * errors.lambda * (config.dimension as f64 + 2.0) / 2.4;
        if y < 1.0 {
            dt = dt.min(y.atanh() * m_min / bath.gamma_b);
        }
    }
    // Whole kicks per sampling interval (code units), at least one.
    let k = (sample_every / dt).ceil().max(1.0);
    sample_every / k
}

/// The window without a bath: the whole number of sampling intervals `sample_every` (code units) closest to
/// the time 6 σ_max / v_rms in which a particle at the initial rms speed v_rms = (d T_0 / m_min)^{1/2} crosses
/// about six cells (ten or more collisions per particle at liquid densities). A window end (synchronisation,
/// renumbering, bulk re-prediction) costs about one re-prediction per particle, so short windows pay it often:
/// md-elastic (φ = 0.2) ran 7-10 % faster with 6 σ_max / v_rms than with 2 σ_max / v_rms, and no faster with
/// 16 σ_max / v_rms (a longer horizon admits more candidates and queue entries).
pub fn free_window(config: &Config, sample_every: f64) -> f64 {
    let m_min = config.species.iter().map(|s| s.mass).fold(f64::INFINITY, f64::min);
    let v_rms = (config.dimension as f64 * config.initial_temperature / m_min).sqrt();
    let target = 6.0 * config.max_sigma() / v_rms;
    (target / sample_every).round().max(1.0) * sample_every
}
