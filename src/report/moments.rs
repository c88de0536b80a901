//! Report of `enskog moments`: a [`MomentEstimate`] of any source as JSON and as a table.

use std::collections::BTreeMap;

use serde::Serialize;

use super::{Align, Table};
use crate::moments::source::MomentEstimate;
use crate::stats::Estimate;

/// The JSON record: every number an [`Estimate`] object `{value, err, dof}` (`err` one standard error, 0 for
/// the closed forms and the exact engine; `dof` null for a large-sample error). Fields in alphabetical order
/// (the order of the earlier hand-built output).
#[derive(Debug, Clone, Serialize)]
pub struct MomentsRecord {
    #[serde(rename = "Sigma1")]
    pub sigma1: Estimate,
    #[serde(rename = "Sigma2")]
    pub sigma2: Estimate,
    /// The twelve Appendix coefficients by name.
    pub coefficients: BTreeMap<&'static str, Estimate>,
    pub method: &'static str,
    /// Wall time of the evaluation.
    pub seconds: f64,
    pub warnings: Vec<String>,
    pub zeta1: Estimate,
    pub zeta2: Estimate,
}

impl MomentsRecord {
    /// The record of an estimate that took `seconds`.
    pub fn new(e: &MomentEstimate, seconds: f64) -> Self {
        MomentsRecord {
            sigma1: e.sigma[0],
            sigma2: e.sigma[1],
            coefficients: e.named_coefficients().into_iter().collect(),
            method: e.method,
            seconds,
            warnings: e.warnings.clone(),
            zeta1: e.zeta[0],
            zeta2: e.zeta[1],
        }
    }
}

/// The text report: state, method, the twelve coefficients and the four moments with one standard error.
pub fn text(e: &MomentEstimate, seconds: f64) -> String {
    let (chi, lambda) = (e.state.chi(), e.state.lambda());
    let mut out = format!("enskog moments: chi1 = {}, lambda1 = {}, lambda2 = {}\n", chi[0], lambda[0], lambda[1]);
    out.push_str(&format!("method: {}\n\n", e.description));
    let table = || {
        Table::new().indent(2).column("", 10, Align::Left).column("value", 22, Align::Right).column(
            "std. error",
            12,
            Align::Right,
        )
    };
    let cells = |name: &str, x: &Estimate| [name.to_string(), format!("{:.15e}", x.value), format!("{:.3e}", x.err)];
    let mut coefficients = table();
    for (name, x) in e.named_coefficients() {
        coefficients.row(cells(name, &x));
    }
    out.push_str(&coefficients.render());
    out.push('\n');
    let mut moments = table().without_header();
    for (name, x) in [("zeta1*", &e.zeta[0]), ("zeta2*", &e.zeta[1]), ("Sigma1", &e.sigma[0]), ("Sigma2", &e.sigma[1])]
    {
        moments.row(cells(name, x));
    }
    out.push_str(&moments.render());
    out.push_str(&format!("\n  seconds    {seconds:.3}\n"));
    if !e.warnings.is_empty() {
        out.push_str(&format!("  WARNING: {} error bar(s) flagged unreliable (see stderr)\n", e.warnings.len()));
    }
    out
}
