//! Scene files (TOML): plain records with unknown keys rejected, validated once into a [`Model`].
//!
//! Units are the paper's (Sec. IV.A): m0 = sigma0 = T0 = 1, time unit t0 = sqrt(m0/(2 T0)) sigma0.

use serde::{Deserialize, Serialize};

use crate::bath::Bath;
use crate::error::{Error, Result};
use crate::mixture::{Mixture, Species, packing_limit};
use crate::model::Model;
use crate::pair_correlation::ContactModel;

/// The embedded default scene: the Fig. 1 mixture of the paper (phi = 0.00785, phi1 = phi2,
/// sigma1 = sigma2 = 0.01, m1/m2 = 10, alpha = 0.9, the MD bath of eq. (35) with beta = 1, lambda = 2).
pub const DEFAULT_SCENE: &str = include_str!("../scenes/fig1.toml");

/// Most steps of a run over all its replicas: MD kick windows or DSMC steps, 2^53 (the integers f64 holds
/// exactly; a run near it would take years). Larger counts would overflow the u64 step counters.
pub const MAX_RUN_STEPS: f64 = 9_007_199_254_740_992.0;

/// A scene as written in the file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Spatial dimension d (integer, d >= 2).
    pub dimension: i64,
    /// Total solid volume fraction phi (d-dimensional definition).
    pub volume_fraction: f64,
    /// Exactly two species.
    pub species: Vec<SpeciesRecord>,
    /// Coefficients of normal restitution.
    pub restitution: RestitutionRecord,
    /// The Fokker-Planck bath of eq. (10); absent for the undriven (homogeneous cooling) scene.
    pub bath: Option<BathRecord>,
    /// Contact values g_ij of the pair correlation function.
    pub contact: Option<ContactRecord>,
    /// Event-driven MD settings (used by `enskog md` only).
    pub md: Option<MdRecord>,
    /// Direct simulation Monte Carlo settings (used by `enskog dsmc` only); absent: the defaults of
    /// [`DsmcRecord::default`].
    pub dsmc: Option<DsmcRecord>,
}

/// One species.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeciesRecord {
    /// Mass m_i in units of m0.
    pub mass: f64,
    /// Diameter sigma_i in units of sigma0.
    pub diameter: f64,
    /// phi_i / phi (give this or `mole_fraction` for every species).
    pub volume_share: Option<f64>,
    /// x_i = n_i / n.
    pub mole_fraction: Option<f64>,
}

/// Coefficients of restitution: a common `alpha`, or `a11`, `a22`, `a12` individually.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RestitutionRecord {
    pub alpha: Option<f64>,
    pub a11: Option<f64>,
    pub a22: Option<f64>,
    pub a12: Option<f64>,
}

/// Bath parameters of eqs. (v1)-(v2) and (10).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BathRecord {
    /// Drag strength gamma_b.
    pub gamma_b: f64,
    /// Noise strength xi_b^2.
    pub xi_b2: f64,
    /// Mass exponent of the drag, beta.
    pub beta: f64,
    /// Mass exponent of the noise, lambda.
    pub lambda: f64,
}

/// Choice of contact values.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRecord {
    pub model: ContactModel,
}

/// Distribution of the random vector w of eq. (v2) (defined with the bath, where its Fokker-Planck equivalent lives).
pub use crate::bath::NoiseKind;

/// The kick interval of the `[md]` table: a number (in t0) or `"auto"`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum KickIntervalRecord {
    /// Delta t in t0.
    Value(f64),
    /// `"auto"`: the largest Delta t whose kick bias stays below a stated fraction of the run's expected error
    /// bar ([`crate::edmd::config::auto_kick_interval`]).
    Word(AutoWord),
}

/// The word `auto`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AutoWord {
    Auto,
}

/// The `[md]` table.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MdRecord {
    /// Total number of particles, split by the composition.
    pub particles: usize,
    /// Kick interval Delta t, in t0, or `"auto"`.
    pub dt: KickIntervalRecord,
    /// Simulated time discarded first, in t0.
    pub equilibration: f64,
    /// Simulated time sampled after equilibration, in t0.
    pub duration: f64,
    /// Sampling interval, in t0.
    pub sample_every: f64,
    /// Independent seeded runs.
    pub replicas: usize,
    /// Seed of the first replica's stream.
    pub seed: u64,
    /// Distribution of w.
    pub noise: NoiseKind,
    /// Temperature of the Gaussian start, in T0.
    pub initial_temperature: f64,
    /// Collapse guard of the TC model, in t0: a collision of a particle that already collided less than `tc`
    /// ago is elastic. Optional (default 1e-6 t0); 0 disables the guard.
    #[serde(default = "default_tc")]
    pub tc: f64,
}

fn default_tc() -> f64 {
    1e-6
}

/// How `enskog dsmc` applies the bath.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BathStepKind {
    /// The exact Ornstein-Uhlenbeck transition of the Fokker-Planck operator eq. (10), applied to each particle
    /// over its own elapsed time (no splitting, no time step; `dt` is bookkeeping only).
    Exact,
    /// The paper's MD kick rule, eqs. (v1)-(v2), at the times j `dt`, with the noise kind `noise` (as
    /// `enskog md`); the kicks a particle missed are composed exactly when it is touched.
    Kick,
    /// The earlier engine: the exact Ornstein-Uhlenbeck step every `dt`, Strang-split with collisions.
    Split,
    /// The earlier engine for the kick: a collision step of `dt`, then the kick.
    KickStep,
}

/// The `[dsmc]` table. Every key is optional; a missing key takes the value of [`DsmcRecord::default`].
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DsmcRecord {
    /// Simulated particles per replica, split by the composition (a statistical parameter only).
    #[serde(default = "dsmc_default::particles")]
    pub particles: usize,
    /// In t0: the kick interval (kick, kick-step), the bath step (split), the bookkeeping window of the
    /// speed bounds (exact: no effect on accuracy); without a bath, the rescaling interval.
    #[serde(default = "dsmc_default::dt")]
    pub dt: f64,
    /// How the bath is applied.
    #[serde(default = "dsmc_default::bath_step")]
    pub bath_step: BathStepKind,
    /// Simulated time discarded first, in t0.
    #[serde(default = "dsmc_default::equilibration")]
    pub equilibration: f64,
    /// Simulated time sampled after equilibration, in t0, per replica.
    #[serde(default = "dsmc_default::duration")]
    pub duration: f64,
    /// Sampling interval, in t0 (rounded to a whole number of steps).
    #[serde(default = "dsmc_default::sample_every")]
    pub sample_every: f64,
    /// Independent replicas (one ChaCha8 stream each).
    #[serde(default = "dsmc_default::replicas")]
    pub replicas: usize,
    /// Base seed; replica r uses `run::replica_seed(seed, [r])`.
    #[serde(default = "dsmc_default::seed")]
    pub seed: u64,
    /// Distribution of w for `bath_step = "kick"`.
    #[serde(default = "dsmc_default::noise")]
    pub noise: NoiseKind,
    /// Temperature of the Maxwellian start (every species), in T0; without a bath, the fixed temperature of
    /// the scaled homogeneous cooling state.
    #[serde(default = "dsmc_default::initial_temperature")]
    pub initial_temperature: f64,
}

/// Defaults of the `[dsmc]` table: they give the Fig. 1 steady state to 1-sigma errors <= 3e-4 on T1/T2 and
/// <= 5e-4 on lambda_i (docs/dsmc.md).
mod dsmc_default {
    use super::{BathStepKind, NoiseKind};
    pub fn particles() -> usize {
        10_000
    }
    pub fn dt() -> f64 {
        0.05
    }
    pub fn bath_step() -> BathStepKind {
        BathStepKind::Exact
    }
    pub fn equilibration() -> f64 {
        50.0
    }
    pub fn duration() -> f64 {
        2100.0
    }
    pub fn sample_every() -> f64 {
        1.0
    }
    pub fn replicas() -> usize {
        4
    }
    pub fn seed() -> u64 {
        2014
    }
    pub fn noise() -> NoiseKind {
        NoiseKind::Gaussian
    }
    pub fn initial_temperature() -> f64 {
        1.0
    }
}

impl Default for DsmcRecord {
    fn default() -> Self {
        DsmcRecord {
            particles: dsmc_default::particles(),
            dt: dsmc_default::dt(),
            bath_step: dsmc_default::bath_step(),
            equilibration: dsmc_default::equilibration(),
            duration: dsmc_default::duration(),
            sample_every: dsmc_default::sample_every(),
            replicas: dsmc_default::replicas(),
            seed: dsmc_default::seed(),
            noise: dsmc_default::noise(),
            initial_temperature: dsmc_default::initial_temperature(),
        }
    }
}

impl DsmcRecord {
    /// Range checks of the `[dsmc]` table; errors name `dsmc.KEY`.
    pub fn validate(&self) -> Result<()> {
        if self.particles < 4 {
            return Err(Error::field("dsmc.particles", format!("must be >= 4, got {}", self.particles)));
        }
        if self.particles > u32::MAX as usize {
            return Err(Error::field("dsmc.particles", format!("must be <= {}, got {}", u32::MAX, self.particles)));
        }
        if self.replicas == 0 {
            return Err(Error::field("dsmc.replicas", "must be >= 1"));
        }
        for (k, v) in [
            ("dsmc.dt", self.dt),
            ("dsmc.sample_every", self.sample_every),
            ("dsmc.initial_temperature", self.initial_temperature),
        ] {
            finite(k, v)?;
            if v <= 0.0 {
                return Err(Error::field(k, format!("must be positive, got {v}")));
            }
        }
        for (k, v) in [("dsmc.equilibration", self.equilibration), ("dsmc.duration", self.duration)] {
            finite(k, v)?;
            if v < 0.0 {
                return Err(Error::field(k, format!("must be >= 0, got {v}")));
            }
        }
        if self.sample_every < self.dt {
            return Err(Error::field(
                "dsmc.sample_every",
                format!(
                    "must be >= dsmc.dt = {} (samples are taken between steps), got {}",
                    self.dt, self.sample_every
                ),
            ));
        }
        if self.duration < self.sample_every {
            return Err(Error::field(
                "dsmc.duration",
                format!(
                    "must cover at least one sample (>= sample_every = {}), got {}",
                    self.sample_every, self.duration
                ),
            ));
        }
        // The step and sample counts of `dsmc::Spec::new`, as f64.
        let steps_per_sample = (self.sample_every / self.dt).round().max(1.0);
        let sample_time = steps_per_sample * self.dt;
        let samples = (self.duration / sample_time).round() + (self.equilibration / sample_time).ceil();
        let steps = samples * steps_per_sample * self.replicas as f64;
        if !(steps <= MAX_RUN_STEPS) {
            return Err(Error::field(
                "dsmc.duration",
                format!(
                    "gives {steps:e} steps over all replicas (equilibration + duration at dt = {}, {} replicas), \
                     more than {MAX_RUN_STEPS:e}",
                    self.dt, self.replicas
                ),
            ));
        }
        Ok(())
    }
}

impl Scene {
    /// Parse a scene from TOML text; `origin` names the source in error messages.
    pub fn from_toml(text: &str) -> Result<Scene> {
        toml::from_str(text).map_err(|e| Error::Parse(e.to_string().trim_end().to_string()))
    }

    /// Read and parse a scene file.
    pub fn from_path(path: &std::path::Path) -> Result<Scene> {
        let text =
            std::fs::read_to_string(path).map_err(|source| Error::Read { path: path.display().to_string(), source })?;
        Self::from_toml(&text)
    }

    /// The embedded default scene (Fig. 1 of the paper).
    pub fn default_scene() -> Scene {
        Self::from_toml(DEFAULT_SCENE).expect("the embedded scene is valid")
    }

    /// Validate every field and build the physical model.
    pub fn to_model(&self) -> Result<Model> {
        if self.dimension < 2 {
            return Err(Error::field("dimension", format!("must be an integer >= 2, got {}", self.dimension)));
        }
        if self.dimension > 64 {
            return Err(Error::field(
                "dimension",
                format!("{} is beyond what the closed forms support (<= 64)", self.dimension),
            ));
        }
        let d = self.dimension as usize;
        finite("volume_fraction", self.volume_fraction)?;
        let limit = packing_limit(d);
        if !(self.volume_fraction >= 0.0 && self.volume_fraction < limit) {
            return Err(Error::field(
                "volume_fraction",
                format!("must lie in [0, {limit:.4}) (densest packing in d = {d}), got {}", self.volume_fraction),
            ));
        }
        if self.species.len() != 2 {
            return Err(Error::field(
                "species",
                format!("needs exactly two [[species]] entries, got {}", self.species.len()),
            ));
        }
        let mut species = [Species { mass: 1.0, diameter: 1.0 }; 2];
        for (i, s) in self.species.iter().enumerate() {
            let key = |k: &str| format!("species[{}].{k}", i + 1);
            finite(&key("mass"), s.mass)?;
            finite(&key("diameter"), s.diameter)?;
            if s.mass <= 0.0 {
                return Err(Error::field(key("mass"), format!("must be positive, got {}", s.mass)));
            }
            if s.diameter <= 0.0 {
                return Err(Error::field(key("diameter"), format!("must be positive, got {}", s.diameter)));
            }
            species[i] = Species { mass: s.mass, diameter: s.diameter };
        }
        let composition = self.composition()?;
        let alpha = self.restitution.matrix()?;
        let mixture = Mixture::new(d, species, composition, self.volume_fraction, alpha);
        derived_finite(&mixture)?;
        let contact_model = match &self.contact {
            Some(c) => c.model,
            None => ContactModel::default_for(d).ok_or_else(|| {
                Error::field("contact.model", format!("has no default in d = {d}: set `[contact] model = \"dilute\"`"))
            })?,
        };
        contact_model.check(&mixture)?;
        let bath = match &self.bath {
            Some(b) => Some(b.validate()?),
            None => None,
        };
        if let Some(md) = &self.md {
            md.validate()?;
        }
        if let Some(dsmc) = &self.dsmc {
            dsmc.validate()?;
        }
        Model::new(mixture, contact_model, bath)
    }

    fn composition(&self) -> Result<crate::mixture::Composition> {
        use crate::mixture::Composition;
        let shares: Vec<Option<f64>> = self.species.iter().map(|s| s.volume_share).collect();
        let moles: Vec<Option<f64>> = self.species.iter().map(|s| s.mole_fraction).collect();
        type Pick = (Vec<Option<f64>>, &'static str, fn([f64; 2]) -> Composition);
        let (values, name, make): Pick = match (shares.iter().all(|v| v.is_some()), moles.iter().all(|v| v.is_some())) {
            (true, false) if moles.iter().all(|v| v.is_none()) => (shares, "volume_share", Composition::VolumeShare),
            (false, true) if shares.iter().all(|v| v.is_none()) => (moles, "mole_fraction", Composition::MoleFraction),
            _ => {
                return Err(Error::field(
                    "species[].volume_share",
                    "give either `volume_share` or `mole_fraction` for every species (one of the two, consistently)",
                ));
            }
        };
        let v = [values[0].unwrap(), values[1].unwrap()];
        for (i, x) in v.iter().enumerate() {
            let key = format!("species[{}].{name}", i + 1);
            finite(&key, *x)?;
            if !(*x > 0.0 && *x < 1.0) {
                return Err(Error::field(key, format!("must lie in (0, 1), got {x}")));
            }
        }
        if ((v[0] + v[1]) - 1.0).abs() > 1e-9 {
            return Err(Error::field(
                format!("species[].{name}"),
                format!("must sum to 1, got {} + {} = {}", v[0], v[1], v[0] + v[1]),
            ));
        }
        Ok(make(v))
    }
}

/// The quantities the model derives from the masses and sizes must be finite: extreme but finite inputs
/// (masses near f64::MAX or below 1e-300, diameters whose d-th power underflows) can make them 0/0 or inf.
fn derived_finite(m: &Mixture) -> Result<()> {
    let masses = [m.reduced_mass(), m.reduced_mass_ratio(0), m.reduced_mass_ratio(1)];
    if !masses.iter().all(|v| v.is_finite() && *v > 0.0) {
        return Err(Error::field(
            "species[].mass",
            format!(
                "m1 = {}, m2 = {} give a reduced mass {} and M_i = ({}, {}) outside the f64 range",
                m.mass(0),
                m.mass(1),
                masses[0],
                masses[1],
                masses[2]
            ),
        ));
    }
    let x = m.mole_fraction;
    if !x.iter().all(|v| v.is_finite() && *v > 0.0 && *v < 1.0) {
        return Err(Error::field(
            "species[].diameter",
            format!(
                "sigma1 = {}, sigma2 = {} give mole fractions ({}, {}) outside (0, 1) in f64 (the particle volumes \
                 under- or overflow)",
                m.diameter(0),
                m.diameter(1),
                x[0],
                x[1]
            ),
        ));
    }
    if !(m.number_density.is_finite() && m.number_density >= 0.0) {
        return Err(Error::field(
            "volume_fraction",
            format!("gives a number density n = {} outside the f64 range", m.number_density),
        ));
    }
    Ok(())
}

impl Scene {
    /// The typed DSMC run specification of this scene: the model, and the `[dsmc]` table (or its defaults)
    /// converted once to code units. The DSMC code never sees the record.
    #[cfg(feature = "dsmc")]
    pub fn dsmc_spec(&self) -> Result<crate::dsmc::Spec> {
        let model = self.to_model()?;
        let record = self.dsmc.clone().unwrap_or_default();
        record.validate()?;
        let bath_step = match record.bath_step {
            BathStepKind::Exact => crate::dsmc::BathStep::Exact,
            BathStepKind::Kick => crate::dsmc::BathStep::Kick(record.noise),
            BathStepKind::Split => crate::dsmc::BathStep::Split,
            BathStepKind::KickStep => crate::dsmc::BathStep::KickStep(record.noise),
        };
        crate::dsmc::Spec::new(
            &model,
            &crate::dsmc::Settings {
                particles: record.particles,
                dt: record.dt,
                bath_step,
                equilibration: record.equilibration,
                duration: record.duration,
                sample_every: record.sample_every,
                replicas: record.replicas,
                seed: record.seed,
                initial_temperature: record.initial_temperature,
            },
        )
    }
}

impl RestitutionRecord {
    /// The symmetric matrix alpha_ij.
    pub fn matrix(&self) -> Result<[[f64; 2]; 2]> {
        let pick = |name: &str, own: Option<f64>| -> Result<f64> {
            match (own, self.alpha) {
                (Some(v), _) => Ok(v),
                (None, Some(v)) => Ok(v),
                (None, None) => Err(Error::field(
                    format!("restitution.{name}"),
                    "is missing (give `alpha` for a common value, or all of a11, a22, a12)",
                )),
            }
        };
        let a11 = pick("a11", self.a11)?;
        let a22 = pick("a22", self.a22)?;
        let a12 = pick("a12", self.a12)?;
        for (name, v) in [("a11", a11), ("a22", a22), ("a12", a12)] {
            let key = if self.alpha.is_some() && self.a11.is_none() && self.a22.is_none() && self.a12.is_none() {
                "restitution.alpha".to_string()
            } else {
                format!("restitution.{name}")
            };
            finite(&key, v)?;
            if !(v > 0.0 && v <= 1.0) {
                return Err(Error::field(key, format!("must lie in (0, 1], got {v}")));
            }
        }
        Ok([[a11, a12], [a12, a22]])
    }
}

impl BathRecord {
    fn validate(&self) -> Result<Bath> {
        for (k, v) in [("gamma_b", self.gamma_b), ("xi_b2", self.xi_b2), ("beta", self.beta), ("lambda", self.lambda)] {
            finite(&format!("bath.{k}"), v)?;
        }
        if self.gamma_b < 0.0 {
            return Err(Error::field("bath.gamma_b", format!("must be >= 0, got {}", self.gamma_b)));
        }
        if self.xi_b2 <= 0.0 {
            return Err(Error::field(
                "bath.xi_b2",
                format!("must be > 0 (omit [bath] for the undriven scene), got {}", self.xi_b2),
            ));
        }
        Ok(Bath { gamma_b: self.gamma_b, xi_b2: self.xi_b2, beta: self.beta, lambda: self.lambda })
    }
}

impl MdRecord {
    /// Range checks of the `[md]` table.
    pub fn validate(&self) -> Result<()> {
        if self.particles < 2 {
            return Err(Error::field("md.particles", format!("must be >= 2, got {}", self.particles)));
        }
        if self.replicas == 0 {
            return Err(Error::field("md.replicas", "must be >= 1"));
        }
        if let KickIntervalRecord::Value(dt) = self.dt {
            finite("md.dt", dt)?;
            if dt <= 0.0 {
                return Err(Error::field("md.dt", format!("must be positive (or \"auto\"), got {dt}")));
            }
        }
        for (k, v) in [("md.sample_every", self.sample_every), ("md.initial_temperature", self.initial_temperature)] {
            finite(k, v)?;
            if v <= 0.0 {
                return Err(Error::field(k, format!("must be positive, got {v}")));
            }
        }
        for (k, v) in [("md.equilibration", self.equilibration), ("md.duration", self.duration), ("md.tc", self.tc)] {
            finite(k, v)?;
            if v < 0.0 {
                return Err(Error::field(k, format!("must be >= 0, got {v}")));
            }
        }
        Ok(())
    }
}

#[cfg(feature = "md")]
impl MdRecord {
    /// The typed run specification of this table for `model` (the validated scene): N_1 = round(x_1 N),
    /// N_2 = N - N_1; times converted from t0 to code units (t_code = t/t0 / √2); the kick interval resolved
    /// (`"auto"`, [`crate::edmd::config::auto_kick_interval`]); the window without a bath chosen by
    /// [`crate::edmd::config::free_window`]; the theory's model with the bath the kick rule approaches
    /// ([`Bath::fokker_planck_equivalent`]).
    pub fn to_run(&self, model: &Model) -> Result<crate::edmd::RunSpec> {
        use crate::edmd::T0_PER_CODE_TIME;
        use crate::edmd::config::{self, Config, KickInterval, Plan, RunSpec};
        self.validate()?;
        let m = &model.mixture;
        let n1 = ((m.mole_fraction[0] * self.particles as f64).round() as usize).clamp(1, self.particles - 1);
        let mut cfg = Config::new(
            m.dimension,
            vec![m.species[0], m.species[1]],
            vec![n1, self.particles - n1],
            vec![m.alpha[0][0], m.alpha[0][1], m.alpha[1][0], m.alpha[1][1]],
            m.volume_fraction,
            self.sample_every / T0_PER_CODE_TIME,
        )?;
        cfg.noise = self.noise;
        cfg.tc = self.tc / T0_PER_CODE_TIME;
        cfg.initial_temperature = self.initial_temperature;
        cfg.seed = self.seed;
        cfg.bath = model.bath;
        let duration = self.duration / T0_PER_CODE_TIME;
        let every = self.sample_every / T0_PER_CODE_TIME;
        let mut theory = model.clone();
        theory.bath = model.bath.map(|b| b.fokker_planck_equivalent(self.noise));
        // The theory's steady partial temperatures: what the kick strength of `"auto"` is measured against.
        let temperatures = |auto: bool| -> Result<Vec<f64>> {
            match crate::steady::solve(&theory, crate::steady::Approximation::Sonine) {
                Ok(st) => Ok(st.temperature.map_or(vec![], |t| st.chi.iter().map(|c| c * t).collect())),
                Err(e) if auto => Err(Error::field(
                    "md.dt",
                    format!("\"auto\" needs the theory's steady temperatures, which failed ({e}); give md.dt in t0"),
                )),
                Err(_) => Ok(vec![]),
            }
        };
        let (window, auto, temps) = match (&model.bath, self.dt) {
            (Some(b), KickIntervalRecord::Word(AutoWord::Auto)) => {
                let temps = temperatures(true)?;
                (config::auto_kick_interval(&cfg, b, &temps, self.replicas, duration, every), true, temps)
            }
            (Some(_), KickIntervalRecord::Value(dt)) => (dt / T0_PER_CODE_TIME, false, temperatures(false)?),
            (None, _) => (config::free_window(&cfg, every), false, vec![]),
        };
        cfg.window = window;
        cfg.validate()?;
        if !cfg.box_length.is_finite() {
            return Err(Error::field(
                "volume_fraction",
                format!("{} gives an MD box of length {} (in f64)", m.volume_fraction, cfg.box_length),
            ));
        }
        // An upper bound of the kick windows of `Plan::new` over all replicas, as f64.
        let samples = (self.equilibration / self.sample_every).round() + (self.duration / self.sample_every).round();
        let steps = (samples + 1.0) * (every / window).max(window / every).max(1.0) * self.replicas as f64;
        if !(steps <= MAX_RUN_STEPS) {
            return Err(Error::field(
                "md.duration",
                format!(
                    "gives about {steps:e} kick windows over all replicas (equilibration + duration at a window of \
                     {} t0, {} replicas), more than {MAX_RUN_STEPS:e}",
                    window * T0_PER_CODE_TIME,
                    self.replicas
                ),
            ));
        }
        let plan = Plan::new(window, model.bath.is_some(), self.equilibration, self.duration, self.sample_every)?;
        plan.check_errors(self.replicas)?;
        let kick_interval = match &model.bath {
            Some(b) => {
                let m_min = cfg.species.iter().map(|s| s.mass).fold(f64::INFINITY, f64::min);
                let errors = config::expected_errors(&cfg, b, self.replicas, duration, every);
                let strength =
                    if temps.is_empty() { f64::NAN } else { config::largest_kick_strength(&cfg, b, &temps, window) };
                KickInterval {
                    dt: Some(window * T0_PER_CODE_TIME),
                    auto,
                    kick_strength: strength,
                    temperature_ratio_bias: config::KICK_RATIO_BIAS * strength,
                    temperature_bias: b.kick_bias(m_min, window),
                    lambda_bias: config::kick_lambda_bias(b, self.noise, cfg.dimension, m_min, window),
                    lambda_strength_bias: config::KICK_LAMBDA_BIAS * strength * strength,
                    expected_temperature_err: errors.temperature,
                    expected_temperature_ratio_err: errors.temperature_ratio,
                    expected_lambda_err: errors.lambda,
                }
            }
            None => KickInterval {
                dt: None,
                auto: false,
                kick_strength: 0.0,
                temperature_ratio_bias: 0.0,
                temperature_bias: 0.0,
                lambda_bias: 0.0,
                lambda_strength_bias: 0.0,
                expected_temperature_err: f64::NAN,
                expected_temperature_ratio_err: f64::NAN,
                expected_lambda_err: f64::NAN,
            },
        };
        Ok(RunSpec { config: cfg, plan, replicas: self.replicas, theory, kick_interval })
    }
}

fn finite(field: &str, v: f64) -> Result<()> {
    if v.is_finite() { Ok(()) } else { Err(Error::field(field, format!("must be a finite number, got {v}"))) }
}
