//! Report of `enskog steady`: the steady state (or HCS) of [`crate::steady::solve`] as JSON and as text.

use serde::Serialize;

use super::opt;
use crate::model::Model;
use crate::steady::{Approximation, SteadyState};

/// The JSON record of a steady state: flat keys, one per number (fields in alphabetical order, the order of
/// the earlier hand-built output).
#[derive(Debug, Clone, Serialize)]
pub struct SteadyRecord {
    /// a3_1, a3_2 of the second Sonine approximation; absent for the other approximations.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a3: Option<[f64; 2]>,
    pub approximation: Approximation,
    pub chi1: f64,
    pub chi2: f64,
    pub cooling_rate: f64,
    pub evaluations: usize,
    pub iterations: usize,
    pub lambda1: f64,
    pub lambda2: f64,
    pub omega_star: Option<f64>,
    /// T_i/T0 = chi_i T/T0; null without a bath.
    pub partial_temperatures: Option<[f64; 2]>,
    pub residual: f64,
    pub temperature: Option<f64>,
    pub temperature_ratio: f64,
    pub xi_star: Option<f64>,
    pub zeta1: f64,
    pub zeta2: f64,
}

/// The JSON of `enskog steady --json` and of Python's `enskog.steady`: [`SteadyRecord`], then the Sonine series'
/// `order` and `sonine_coefficients` ([[a_2..a_K], [a_2..a_K]]), present for `sonine-n` only.
#[derive(Debug, Clone, Serialize)]
pub struct SteadyJson {
    #[serde(flatten)]
    pub record: SteadyRecord,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub order: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sonine_coefficients: Option<[Vec<f64>; 2]>,
}

impl From<&SteadyState> for SteadyJson {
    fn from(s: &SteadyState) -> Self {
        SteadyJson { record: SteadyRecord::from(s), order: s.order, sonine_coefficients: s.sonine_coefficients.clone() }
    }
}

impl From<&SteadyState> for SteadyRecord {
    fn from(s: &SteadyState) -> Self {
        SteadyRecord {
            a3: s.a3,
            approximation: s.approximation,
            chi1: s.chi[0],
            chi2: s.chi[1],
            cooling_rate: s.cooling_rate,
            evaluations: s.evaluations,
            iterations: s.iterations,
            lambda1: s.lambda[0],
            lambda2: s.lambda[1],
            omega_star: s.omega_star,
            partial_temperatures: s.temperature.map(|t| [s.chi[0] * t, s.chi[1] * t]),
            residual: s.residual,
            temperature: s.temperature,
            temperature_ratio: s.temperature_ratio,
            xi_star: s.xi_star,
            zeta1: s.zeta[0],
            zeta2: s.zeta[1],
        }
    }
}

/// The text report: scene summary, the state, the solver's effort. `scene` names where the scene came from.
pub fn text(model: &Model, s: &SteadyState, scene: &str) -> String {
    let m = &model.mixture;
    let kind = if model.bath.is_some() { "driven steady state" } else { "homogeneous cooling state (no bath)" };
    let mut out = String::new();
    let mut line = |l: String| {
        out.push_str(&l);
        out.push('\n');
    };
    line(format!("enskog steady: {kind}, {:?} approximation", s.approximation));
    line(format!("scene: {scene}"));
    line(format!(
        "  d = {}, phi = {}, m1/m2 = {}, sigma1/sigma2 = {}, x1 = {:.6}, alpha = [{}, {}, {}], g = [{:.6}, {:.6}, {:.6}]",
        m.dimension,
        m.volume_fraction,
        m.mass(0) / m.mass(1),
        m.diameter(0) / m.diameter(1),
        m.mole_fraction[0],
        m.alpha[0][0],
        m.alpha[1][1],
        m.alpha[0][1],
        model.contact[0][0],
        model.contact[1][1],
        model.contact[0][1]
    ));
    line(String::new());
    line(format!("  T1/T2        {:.10}", s.temperature_ratio));
    line(format!("  chi1, chi2   {:.10}, {:.10}", s.chi[0], s.chi[1]));
    line(format!("  lambda1      {:.10}", s.lambda[0]));
    line(format!("  lambda2      {:.10}", s.lambda[1]));
    if let Some(a3) = s.a3 {
        line(format!("  a3_1, a3_2   {:.10}, {:.10}", a3[0], a3[1]));
    }
    line(format!("  xi*          {}", opt(s.xi_star)));
    line(format!("  omega*       {}", opt(s.omega_star)));
    line(format!("  T / T0       {}", opt(s.temperature)));
    line(format!("  zeta1*, zeta2*  {:.10}, {:.10}", s.zeta[0], s.zeta[1]));
    line(String::new());
    line(format!(
        "  solver: Newton with num-dual Jacobian, {} iterations, {} evaluations, residual {:.2e}",
        s.iterations, s.evaluations, s.residual
    ));
    out
}
