//! One job -> its rows: the method applied to the scene of the point. Steady points give one row; the
//! transient points of Figs. 1-2 give one row per sample time (x = t/t0).

use serde::{Deserialize, Serialize};

use super::figure::{Case, Figure, Job, Method, Preset, RunSize, scene};
use crate::error::{Error, Result};
use crate::scene::{BathStepKind, DsmcRecord, KickIntervalRecord, MdRecord, Scene};
use crate::stats::Estimate;
use crate::steady::{self, Approximation};

/// One row of a reproduction (the CSV columns; `_err` = one standard error, 0 for theory).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Row {
    pub figure: Figure,
    /// `-` in CSV and JSON for the transient Figs. 1-2.
    #[serde(with = "case_or_dash")]
    pub case: Option<Case>,
    pub phi: f64,
    pub alpha: f64,
    pub parameter: String,
    pub x: f64,
    pub method: Method,
    pub temperature_ratio: f64,
    #[serde(deserialize_with = "nan_or")]
    pub temperature_ratio_err: f64,
    pub lambda1: f64,
    #[serde(deserialize_with = "nan_or")]
    pub lambda1_err: f64,
    pub lambda2: f64,
    #[serde(deserialize_with = "nan_or")]
    pub lambda2_err: f64,
    pub temperature: f64,
    #[serde(deserialize_with = "nan_or")]
    pub temperature_err: f64,
    pub replicas: usize,
    pub seed: u64,
    /// CPU seconds of the whole job (the same on every row of a transient job).
    #[serde(deserialize_with = "nan_or")]
    pub cpu_seconds: f64,
    /// Sixth-degree Sonine coefficients a3_i (docs/beyond-sonine.md, Sec. 1) where the method gives them:
    /// `sonine2` (steady and transient) and steady `dsmc`/`dsmc-exact` (measured, `dsmc::Report::sixth_cumulant`);
    /// NaN (JSON `null`) otherwise, and in point files written before these fields existed.
    #[serde(default = "nan", deserialize_with = "nan_or")]
    pub a3_1: f64,
    #[serde(default = "nan", deserialize_with = "nan_or")]
    pub a3_1_err: f64,
    #[serde(default = "nan", deserialize_with = "nan_or")]
    pub a3_2: f64,
    #[serde(default = "nan", deserialize_with = "nan_or")]
    pub a3_2_err: f64,
}

/// A case in CSV and JSON: its name, `-` for none (the transient).
pub mod case_or_dash {
    use serde::{Deserialize, Deserializer, Serializer};

    use crate::reproduce::figure::Case;

    /// The text of a case column.
    pub fn name(case: Option<Case>) -> &'static str {
        case.map_or("-", Case::name)
    }
    pub fn serialize<S: Serializer>(case: &Option<Case>, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(name(*case))
    }
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Case>, D::Error> {
        let text = std::borrow::Cow::<str>::deserialize(d)?;
        if text == "-" {
            return Ok(None);
        }
        Case::from_name(&text).map(Some).ok_or_else(|| {
            serde::de::Error::unknown_variant(&text, &["-", Case::NAMES[0], Case::NAMES[1], Case::NAMES[2]])
        })
    }
}

fn nan() -> f64 {
    f64::NAN
}

/// `null` (how serde_json writes a NaN) reads back as NaN.
fn nan_or<'de, D: serde::Deserializer<'de>>(d: D) -> std::result::Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

impl Row {
    /// Degrees of freedom of the row's errors, from how its method forms them: MD over its R replicas
    /// (R - 1; 10 blocks of one replica, 9); steady DSMC over R x `dsmc::BLOCKS` blocks; every transient
    /// series point over the R replicas; `None` (no statistical error) for theory.
    pub fn dof(&self) -> Option<usize> {
        let r = self.replicas;
        match self.method {
            Method::Md if r >= 2 => Some(r - 1),
            Method::Md => Some(9),
            Method::Dsmc | Method::DsmcExact if self.case.is_none() => Some(r.saturating_sub(1)),
            Method::Dsmc | Method::DsmcExact => Some((r * crate::dsmc::BLOCKS).saturating_sub(1)),
            Method::Theory | Method::Maxwellian | Method::SonineNonlinear | Method::Sonine2 | Method::SonineN => None,
        }
    }
    fn estimate(&self, value: f64, err: f64) -> Estimate {
        Estimate { value, err, dof: self.dof() }
    }
    pub fn temperature_ratio(&self) -> Estimate {
        self.estimate(self.temperature_ratio, self.temperature_ratio_err)
    }
    pub fn lambda(&self, i: usize) -> Estimate {
        if i == 0 {
            self.estimate(self.lambda1, self.lambda1_err)
        } else {
            self.estimate(self.lambda2, self.lambda2_err)
        }
    }
    /// a3_i (`i` = 0, 1); value NaN where the method gives none.
    pub fn a3(&self, i: usize) -> Estimate {
        if i == 0 { self.estimate(self.a3_1, self.a3_1_err) } else { self.estimate(self.a3_2, self.a3_2_err) }
    }
}

/// Values of a row before its bookkeeping columns.
struct Values {
    x: f64,
    ratio: Estimate,
    lambda: [Estimate; 2],
    temperature: Estimate,
    a3: [Estimate; 2],
}

/// No a3 from this method.
const NO_A3: [Estimate; 2] = [Estimate { value: f64::NAN, err: f64::NAN, dof: None }; 2];

/// a3 of a theory state: exact where the approximation has it, else none.
fn a3_of(a3: Option<[f64; 2]>) -> [Estimate; 2] {
    a3.map_or(NO_A3, |[a, b]| [Estimate::exact(a), Estimate::exact(b)])
}

/// Compute a job. `interrupted` is polled by the simulations; `Ok(None)` when they stopped early (nothing is
/// written, the job is redone by the next run).
pub fn compute(job: &Job, preset: &Preset, interrupted: &(dyn Fn() -> bool + Sync)) -> Result<Option<Vec<Row>>> {
    let p = &job.point;
    let scene = scene(p, preset)?;
    let seed = job.seed(preset);
    let transient = p.case.is_none();
    let start = cpu_seconds();
    let (values, replicas): (Vec<Values>, usize) = match (job.method, transient) {
        (Method::Maxwellian, true) => {
            return Err(Error::Unsupported("the Maxwellian approximation has no transient here".into()));
        }
        (Method::Theory | Method::Maxwellian | Method::SonineNonlinear | Method::Sonine2 | Method::SonineN, false) => {
            let approx = theory_approximation(job.method)?;
            let s = steady::solve(&scene.to_model()?, approx)?;
            let t = s.temperature.ok_or_else(|| Error::Unsupported("driven scene without a steady T".into()))?;
            (
                vec![Values {
                    x: p.x,
                    ratio: Estimate::exact(s.temperature_ratio),
                    lambda: [Estimate::exact(s.lambda[0]), Estimate::exact(s.lambda[1])],
                    temperature: Estimate::exact(t),
                    a3: a3_of(s.a3),
                }],
                0,
            )
        }
        (Method::Theory | Method::SonineNonlinear | Method::Sonine2 | Method::SonineN, true) => {
            (theory_transient(&scene, preset, theory_approximation(job.method)?)?, 0)
        }
        (Method::Dsmc | Method::DsmcExact, _) => {
            let size = run_size(job, preset).ok_or_else(|| Error::Unsupported("a DSMC job has a size".into()))?;
            // The exact-in-time engine (METHODS_REVISION 4): the kick composed exactly at MD's kick times for
            // `dsmc`, the exact Ornstein-Uhlenbeck transition for `dsmc-exact` (its `dt` is bookkeeping only).
            let step = if job.method == Method::Dsmc { BathStepKind::Kick } else { BathStepKind::Exact };
            match stopped_is_none(dsmc(&scene, preset, &size, seed, step, transient, interrupted), interrupted)? {
                Some(v) => (v, size.replicas),
                None => return Ok(None),
            }
        }
        (Method::Md, _) => {
            let size = run_size(job, preset).ok_or_else(|| Error::Unsupported("an MD job has a size".into()))?;
            match stopped_is_none(md(&scene, preset, &size, seed, transient, interrupted), interrupted)? {
                Some(v) => (v, size.replicas),
                None => return Ok(None),
            }
        }
    };
    let cpu = cpu_seconds().zip(start).map_or(f64::NAN, |(b, a)| b - a);
    Ok(Some(
        values
            .into_iter()
            .map(|v| Row {
                figure: p.figure,
                case: p.case,
                phi: p.phi,
                alpha: p.alpha,
                parameter: p.parameter.clone(),
                x: if transient { v.x } else { p.x },
                method: job.method,
                temperature_ratio: v.ratio.value,
                temperature_ratio_err: v.ratio.err,
                lambda1: v.lambda[0].value,
                lambda1_err: v.lambda[0].err,
                lambda2: v.lambda[1].value,
                lambda2_err: v.lambda[1].err,
                temperature: v.temperature.value,
                temperature_err: v.temperature.err,
                replicas,
                seed,
                cpu_seconds: cpu,
                a3_1: v.a3[0].value,
                a3_1_err: v.a3[0].err,
                a3_2: v.a3[1].value,
                a3_2_err: v.a3[1].err,
            })
            .collect(),
    ))
}

/// The run size of a simulation job (`None` for a theory method): its preset's steady or transient size;
/// `dsmc` (the kick) at MD's particle number ([`at_md_particles`]).
pub fn run_size(job: &Job, preset: &Preset) -> Option<RunSize> {
    let (md, dsmc) = if job.point.case.is_none() {
        (&preset.transient_md, &preset.transient_dsmc)
    } else {
        (&preset.md, &preset.dsmc)
    };
    match job.method {
        Method::Dsmc => Some(at_md_particles(dsmc, md)),
        Method::DsmcExact => Some(*dsmc),
        Method::Md => Some(*md),
        Method::Theory | Method::Maxwellian | Method::SonineNonlinear | Method::Sonine2 | Method::SonineN => None,
    }
}

/// Sample times of a transient, in t0.
fn times(size: &RunSize) -> Vec<f64> {
    let n = (size.duration / size.sample_every).round() as usize;
    (0..=n).map(|k| k as f64 * size.sample_every).collect()
}

/// The approximation of a theory method.
fn theory_approximation(method: Method) -> Result<Approximation> {
    method.approximation().ok_or_else(|| Error::Unsupported(format!("`{method}` is not a theory method")))
}

/// The transient eqs. (21) [eq:21], (28) [eq:28] with the collision moments of `approximation` (first Sonine
/// for `theory`; `transient::run_with`, which for the second Sonine adds the sixth-degree equations with
/// a3_i(0) = 0) from the simulations' start: T = T0, chi1 = 1, lambda_i = 0 (a Maxwellian at T0; the paper's
/// lambda_i(0) = 0.3 is not a Maxwellian start the simulations could share).
fn theory_transient(scene: &Scene, preset: &Preset, approximation: Approximation) -> Result<Vec<Values>> {
    use crate::transient::{self, Initial, Options};
    let model = scene.to_model()?;
    let initial = Initial { temperature: 1.0, chi1: 1.0, lambda: [0.0, 0.0] };
    let path = transient::run_with(&model, approximation, &initial, &times(&preset.transient_md), &Options::default())?;
    let x1 = model.mixture.mole_fraction[0];
    Ok(path
        .samples
        .iter()
        .map(|s| Values {
            x: s.t,
            ratio: Estimate::exact(s.chi1 * (1.0 - x1) / (1.0 - x1 * s.chi1)),
            lambda: [Estimate::exact(s.lambda1), Estimate::exact(s.lambda2)],
            temperature: Estimate::exact(s.temperature),
            a3: a3_of(s.a3),
        })
        .collect())
}

/// The DSMC run that is compared with MD (`dsmc`, the kick): MD's particle number, and as many replicas as keep
/// the particle-time of `size`, so that the Enskog error DSMC(kick) - MD compares the same N, the same kick
/// and the same estimator (`crate::observe`). `dsmc-exact`, the reference of the Sonine error, keeps its own
/// (larger) N.
fn at_md_particles(size: &RunSize, md: &RunSize) -> RunSize {
    let replicas = (size.particles * size.replicas).div_ceil(md.particles).max(2);
    RunSize { particles: md.particles, replicas, ..*size }
}

/// A simulation that failed while being interrupted (e.g. stopped before its first steady sample) was
/// stopped, not unable to deliver: nothing is written and the job is redone by the next run.
fn stopped_is_none<T>(r: Result<Option<T>>, interrupted: &(dyn Fn() -> bool + Sync)) -> Result<Option<T>> {
    match r {
        Err(_) if interrupted() => Ok(None),
        r => r,
    }
}

fn dsmc(
    scene: &Scene,
    preset: &Preset,
    size: &RunSize,
    seed: u64,
    bath_step: BathStepKind,
    transient: bool,
    interrupted: &(dyn Fn() -> bool + Sync),
) -> Result<Option<Vec<Values>>> {
    let mut s = scene.clone();
    s.dsmc = Some(DsmcRecord {
        particles: size.particles,
        dt: preset.kick_dt,
        bath_step,
        equilibration: size.equilibration,
        duration: size.duration,
        sample_every: size.sample_every,
        replicas: size.replicas,
        seed,
        noise: preset.noise,
        initial_temperature: 1.0,
    });
    let spec = s.dsmc_spec()?;
    let control = crate::run::Control { interrupted, ..crate::run::Control::silent() };
    let (r, stopped) = crate::dsmc::run_with(&spec, None, &control)?;
    if stopped {
        return Ok(None);
    }
    Ok(Some(if transient {
        let x1 = spec.mole_fraction()[0];
        r.series
            .iter()
            .map(|p| Values {
                x: p.time,
                ratio: ratio_of_chi(p.chi1, x1),
                lambda: p.lambda,
                temperature: p.temperature,
                a3: NO_A3,
            })
            .collect()
    } else {
        // x of a steady row is the point's (set by `compute`).
        vec![Values {
            x: 0.0,
            ratio: r.temperature_ratio,
            lambda: r.lambda,
            temperature: r.temperature,
            a3: r.sixth_cumulant,
        }]
    }))
}

/// T1/T2 = chi1 x2 / (1 - x1 chi1) (x1 chi1 + x2 chi2 = 1), with the delta-method error.
fn ratio_of_chi(chi1: Estimate, x1: f64) -> Estimate {
    let f = |c: f64| c * (1.0 - x1) / (1.0 - x1 * c);
    let d = (1.0 - x1) / (1.0 - x1 * chi1.value).powi(2);
    Estimate { value: f(chi1.value), err: chi1.err * d.abs(), dof: chi1.dof }
}

fn md(
    scene: &Scene,
    preset: &Preset,
    size: &RunSize,
    seed: u64,
    transient: bool,
    interrupted: &(dyn Fn() -> bool + Sync),
) -> Result<Option<Vec<Values>>> {
    let record = MdRecord {
        particles: size.particles,
        dt: KickIntervalRecord::Value(preset.kick_dt),
        // A transient keeps every sample: a minimal equilibration of one sampling interval.
        equilibration: size.equilibration,
        duration: size.duration,
        sample_every: size.sample_every,
        replicas: size.replicas,
        seed,
        noise: preset.noise,
        initial_temperature: 1.0,
        tc: 1e-6,
    };
    let spec = record.to_run(&scene.to_model()?)?;
    let control = crate::run::Control { interrupted, ..crate::run::Control::silent() };
    let Some(r) = crate::edmd::run(&spec, None, &control)? else {
        return Ok(None);
    };
    Ok(Some(if transient {
        let x1 = spec.theory.mixture.mole_fraction[0];
        r.series
            .iter()
            .map(|p| Values {
                x: p.time,
                ratio: ratio_of_chi(p.chi1, x1),
                lambda: [p.lambda[0], p.lambda[1]],
                temperature: p.temperature,
                a3: NO_A3,
            })
            .collect()
    } else {
        vec![Values {
            x: 0.0,
            ratio: r.temperature_ratio,
            lambda: [r.lambda[0], r.lambda[1]],
            temperature: r.temperature,
            a3: NO_A3,
        }]
    }))
}

/// CPU time (user + system) of this process from /proc/self/stat, in seconds; `None` where it cannot be read.
pub fn cpu_seconds() -> Option<f64> {
    cpu_seconds_of(&std::fs::read_to_string("/proc/self/stat").ok()?)
}

/// CPU seconds from the text of a /proc/PID/stat file: fields 14 and 15 (utime, stime, clock ticks of
/// USER_HZ = 100, the Linux ABI value), counted after the parenthesised command name; `None` for text not
/// of that form.
pub fn cpu_seconds_of(stat: &str) -> Option<f64> {
    let after = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = after.split_whitespace().collect();
    let utime: u64 = fields.get(11)?.parse().ok()?;
    let stime: u64 = fields.get(12)?.parse().ok()?;
    Some((utime as f64 + stime as f64) / 100.0)
}
