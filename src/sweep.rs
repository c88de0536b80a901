//! Parameter sweeps of the steady state: the theory lines of Figs. 3-5 (cases I-III of Sec. IV.C) for any scene.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::named::named_enum;
use crate::newton::NewtonOptions;
use crate::scene::Scene;
use crate::steady::{self, Approximation};

named_enum! {
    /// The swept quantity (the five dimensionless parameters of Sec. IV.C).
    pub enum Parameter as "parameter" {
        /// m1/m2 at fixed m2 (case I, Fig. 3).
        MassRatio = 1 => "mass-ratio",
        /// sigma1/sigma2 at fixed sigma2 (case II, Fig. 4).
        SizeRatio = 2 => "size-ratio",
        /// phi1/phi2 (case III, Fig. 5); the scene must give `volume_share`.
        Composition = 3 => "composition",
        /// Total solid fraction phi.
        VolumeFraction = 4 => "volume-fraction",
        /// Common coefficient of restitution alpha.
        Alpha = 5 => "alpha",
    }
}

impl Parameter {
    /// The label used in reports.
    pub fn label(&self) -> &'static str {
        match self {
            Parameter::MassRatio => "m1/m2",
            Parameter::SizeRatio => "sigma1/sigma2",
            Parameter::Composition => "phi1/phi2",
            Parameter::VolumeFraction => "phi",
            Parameter::Alpha => "alpha",
        }
    }

    /// The scene with this parameter set to `value` (validated later, by `Scene::to_model`).
    pub fn apply(&self, scene: &Scene, value: f64) -> Result<Scene> {
        let mut s = scene.clone();
        if s.species.len() != 2 {
            return Err(Error::field("species", "needs exactly two [[species]] entries"));
        }
        match self {
            Parameter::MassRatio => s.species[0].mass = value * s.species[1].mass,
            Parameter::SizeRatio => s.species[0].diameter = value * s.species[1].diameter,
            Parameter::Composition => {
                if s.species.iter().any(|sp| sp.volume_share.is_none()) {
                    return Err(Error::field("species[].volume_share", "a composition sweep needs `volume_share`"));
                }
                // share2 = 1 - share1 (not 1/(1 + value)): the shares sum to 1 to the rounding of one subtraction.
                let share1 = value / (1.0 + value);
                s.species[0].volume_share = Some(share1);
                s.species[1].volume_share = Some(1.0 - share1);
            }
            Parameter::VolumeFraction => s.volume_fraction = value,
            Parameter::Alpha => {
                s.restitution = crate::scene::RestitutionRecord { alpha: Some(value), a11: None, a22: None, a12: None }
            }
        }
        Ok(s)
    }
}

/// One point of a sweep; `error` is set (and the numbers absent) where the solver could not deliver.
#[derive(Debug, Clone, Serialize)]
pub struct SweepPoint {
    pub value: f64,
    pub temperature_ratio: Option<f64>,
    pub lambda1: Option<f64>,
    pub lambda2: Option<f64>,
    /// a3_1, a3_2 of the second Sonine (`--approximation sonine2`); absent from JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a3: Option<[f64; 2]>,
    /// [[a_2, .., a_K], [a_2, .., a_K]] of `--approximation sonine-n`; absent from JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sonine_coefficients: Option<[Vec<f64>; 2]>,
    pub xi_star: Option<f64>,
    pub temperature: Option<f64>,
    /// In JSON `failure` (the reason): `err`/`_err` keys are reserved for standard errors.
    #[serde(rename = "failure")]
    pub error: Option<String>,
}

/// `points` values from `from` to `to`, log-spaced when `log` (both ends included).
pub fn values(from: f64, to: f64, points: usize, log: bool) -> Result<Vec<f64>> {
    if !(from.is_finite() && to.is_finite()) {
        return Err(Error::field("from/to", "must be finite"));
    }
    if points < 2 {
        return Err(Error::field("points", format!("must be >= 2, got {points}")));
    }
    if log && !(from > 0.0 && to > 0.0) {
        return Err(Error::field("log", "a log-spaced sweep needs positive ends"));
    }
    Ok((0..points)
        .map(|k| {
            let t = k as f64 / (points - 1) as f64;
            if log { (from.ln() + t * (to.ln() - from.ln())).exp() } else { from + t * (to - from) }
        })
        .collect())
}

/// Solve the steady state at every value. An invalid value (e.g. alpha > 1) is an error of the whole sweep; a
/// value where the solver fails is kept as a point with its reason.
pub fn run(
    scene: &Scene,
    parameter: Parameter,
    values: &[f64],
    approximation: Approximation,
) -> Result<Vec<SweepPoint>> {
    run_order(scene, parameter, values, approximation, None)
}

/// [`run`] with the order K of `sonine-n` (`None`: `steady::DEFAULT_ORDER`); a bad order, or an order with
/// another approximation, is an error of the whole sweep (`Error::field("order", ..)`).
pub fn run_order(
    scene: &Scene,
    parameter: Parameter,
    values: &[f64],
    approximation: Approximation,
    order: Option<usize>,
) -> Result<Vec<SweepPoint>> {
    match (approximation, order) {
        (Approximation::SonineN, Some(k)) => {
            crate::moments::sonine_n::check_order(k)?;
        }
        (_, Some(k)) => {
            return Err(Error::field(
                "order",
                format!("applies to the approximation sonine-n only, got order {k} with {approximation}"),
            ));
        }
        (_, None) => {}
    }
    values
        .iter()
        .map(|&value| {
            let model = parameter.apply(scene, value)?.to_model()?;
            Ok(match steady::solve_order(&model, approximation, order, &NewtonOptions::default()) {
                Ok(s) => SweepPoint {
                    value,
                    temperature_ratio: Some(s.temperature_ratio),
                    lambda1: Some(s.lambda[0]),
                    lambda2: Some(s.lambda[1]),
                    a3: s.a3,
                    sonine_coefficients: s.sonine_coefficients,
                    xi_star: s.xi_star,
                    temperature: s.temperature,
                    error: None,
                },
                Err(e) => SweepPoint {
                    value,
                    temperature_ratio: None,
                    lambda1: None,
                    lambda2: None,
                    a3: None,
                    sonine_coefficients: None,
                    xi_star: None,
                    temperature: None,
                    error: Some(e.to_string()),
                },
            })
        })
        .collect()
}
