//! Report of `enskog sweep`: the steady state against one parameter (the theory lines of Figs. 3-5) as a
//! table and as figures (feature `plot`). The JSON report is the list of [`SweepPoint`]s itself.

use std::path::{Path, PathBuf};

use super::{Align, Table};
use crate::error::Result;
use crate::steady::Approximation;
use crate::sweep::{Parameter, SweepPoint};

/// The text report; a point where the solver failed prints its reason.
pub fn text(parameter: Parameter, approximation: Approximation, points: &[SweepPoint]) -> String {
    let label = parameter.label();
    let mut out = format!("enskog sweep: steady state against {label} ({approximation:?} approximation)\n\n");
    let mut table = Table::new().column(label, 14, Align::Right);
    for name in ["T1/T2", "lambda1", "lambda2", "xi*", "T/T0"] {
        table = table.column(name, 14, Align::Right);
    }
    let f = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |x| format!("{x:.8}"));
    for p in points {
        match &p.error {
            None => table.row([
                format!("{:.6e}", p.value),
                f(p.temperature_ratio),
                f(p.lambda1),
                f(p.lambda2),
                f(p.xi_star),
                f(p.temperature),
            ]),
            Some(e) => table.line(format!("{:>14.6e}   no solution: {e}", p.value)),
        };
    }
    out.push_str(&table.render());
    out
}

/// T1/T2 and the cumulants against the parameter, as SVG and PNG in `dir` (files `sweep-PARAMETER-...`);
/// returns the files written.
#[cfg(feature = "plot")]
pub fn figures(
    parameter: Parameter,
    approximation: Approximation,
    log_x: bool,
    points: &[SweepPoint],
    dir: &Path,
) -> Result<Vec<PathBuf>> {
    use super::plot::{Chart, Series, Style, write_chart};
    let series = |label: &str, get: fn(&SweepPoint) -> Option<f64>| Series {
        label: label.to_string(),
        points: points.iter().filter_map(|p| get(p).map(|y| (p.value, y))).collect(),
        style: Style::Line,
    };
    let x = parameter.label().to_string();
    let stem = format!("sweep-{}", parameter.name());
    let charts = [
        (
            format!("{stem}-temperature-ratio"),
            Chart {
                title: format!("T1/T2 against {x} (Enskog, {approximation:?})"),
                x_label: x.clone(),
                y_label: "T1/T2".into(),
                log_x,
                log_y: false,
                series: vec![series("T1/T2", |p| p.temperature_ratio)],
            },
        ),
        (
            format!("{stem}-cumulants"),
            Chart {
                title: format!("cumulants against {x} (Enskog, {approximation:?})"),
                x_label: x,
                y_label: "lambda_i".into(),
                log_x,
                log_y: false,
                series: vec![series("lambda1", |p| p.lambda1), series("lambda2", |p| p.lambda2)],
            },
        ),
    ];
    let mut files = Vec::new();
    for (name, chart) in charts {
        files.extend(write_chart(&chart, &dir.join(name))?);
    }
    Ok(files)
}

/// Without the `plot` feature there are no figures.
#[cfg(not(feature = "plot"))]
pub fn figures(_: Parameter, _: Approximation, _: bool, _: &[SweepPoint], _: &Path) -> Result<Vec<PathBuf>> {
    Err(crate::error::Error::Unsupported("figures need the `plot` feature".into()))
}
