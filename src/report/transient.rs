//! Report of `enskog transient`: the sampled path of [`crate::transient::run`] as a table, and Figs. 1-2 of the
//! paper (feature `plot`). The JSON report is the list of [`crate::transient::Sample`]s itself.

use std::path::{Path as FsPath, PathBuf};

use super::{Align, Table};
use crate::error::Result;
use crate::model::Model;
#[cfg(feature = "plot")]
use crate::transient::Sample;
use crate::transient::{Initial, Options, Path};

/// The text report: start, the sample table, the integrator's statistics. `scene` names the scene's source.
pub fn text(model: &Model, initial: &Initial, until: f64, options: &Options, path: &Path, scene: &str) -> String {
    let kind = if model.bath.is_some() { "driven, towards the steady state" } else { "undriven (HCS, Haff's law)" };
    let mut out = format!("enskog transient: {kind}\nscene: {scene}\n");
    out.push_str(&format!(
        "start: T = {}, chi1 = {}, lambda1 = {}, lambda2 = {}; until t/t0 = {until:.6e}; time unit t0 = sigma0 sqrt(m0/(2 T0))\n\n",
        initial.temperature, initial.chi1, initial.lambda[0], initial.lambda[1]
    ));
    let mut table = Table::new()
        .column("t/t0", 14, Align::Right)
        .column("T/T0", 16, Align::Right)
        .column("xi*", 14, Align::Right)
        .column("chi1", 14, Align::Right)
        .column("lambda1", 14, Align::Right)
        .column("lambda2", 14, Align::Right);
    let sixth = path.samples.iter().any(|s| s.a3.is_some());
    if sixth {
        table = table.column("a3_1", 14, Align::Right).column("a3_2", 14, Align::Right);
    }
    for s in &path.samples {
        let xi = s.xi_star.map_or_else(|| "-".to_string(), |x| format!("{x:.8e}"));
        let mut row = vec![
            format!("{:.6e}", s.t),
            format!("{:.10e}", s.temperature),
            xi,
            format!("{:.10}", s.chi1),
            format!("{:.10}", s.lambda1),
            format!("{:.10}", s.lambda2),
        ];
        if sixth {
            let a3 = s.a3.unwrap_or([f64::NAN; 2]);
            row.extend([format!("{:.10}", a3[0]), format!("{:.10}", a3[1])]);
        }
        table.row(row);
    }
    out.push_str(&table.render());
    let st = &path.statistics;
    out.push_str(&format!(
        "\nintegrator: {:?}, rtol {:.1e}, atol {:.1e}: {} steps ({} rejected), {} RHS evaluations, {} Jacobian evaluations \
         (num-dual), {} LU decompositions, {} Newton iterations\n",
        st.method,
        options.rtol,
        options.atol,
        st.steps,
        st.rejected_steps,
        st.function_evaluations,
        st.jacobian_evaluations,
        st.lu_decompositions,
        st.newton_iterations
    ));
    out
}

/// Fig. 1 (chi1, lambda1, lambda2 against xi*, or against t/t0 without a bath) and Fig. 2 (T/T0 against t/t0)
/// of a path, as SVG and PNG in `dir`; returns the files written.
#[cfg(feature = "plot")]
pub fn figures(path: &Path, driven: bool, dir: &FsPath) -> Result<Vec<PathBuf>> {
    use super::plot::{Chart, Series, Style, write_chart};
    let abscissa = |s: &Sample| if driven { s.xi_star.unwrap_or(f64::NAN) } else { s.t };
    let series = |label: &str, f: fn(&Sample) -> f64| Series {
        label: label.to_string(),
        points: path.samples.iter().map(|s| (abscissa(s), f(s))).collect(),
        style: Style::Dashed,
    };
    let x_label = if driven { "ξ*" } else { "t/t0" };
    let mut files = Vec::new();
    files.extend(write_chart(
        &Chart {
            title: format!("Fig. 1: temperature ratio χ1 against {x_label} (theory)"),
            x_label: x_label.to_string(),
            y_label: "χ1".to_string(),
            log_x: true,
            log_y: false,
            series: vec![series("χ1", |s| s.chi1)],
        },
        &dir.join("fig1-chi1"),
    )?);
    files.extend(write_chart(
        &Chart {
            title: format!("Fig. 1: cumulants λ1, λ2 against {x_label} (theory)"),
            x_label: x_label.to_string(),
            y_label: "λi".to_string(),
            log_x: true,
            log_y: false,
            series: vec![series("λ1", |s| s.lambda1), series("λ2", |s| s.lambda2)],
        },
        &dir.join("fig1-lambda"),
    )?);
    files.extend(write_chart(
        &Chart {
            title: "Fig. 2: granular temperature T(t)/T0 (theory)".to_string(),
            x_label: "t/t0".to_string(),
            y_label: "T/T0".to_string(),
            log_x: true,
            log_y: !driven,
            series: vec![Series {
                label: "T/T0".to_string(),
                points: path.samples.iter().filter(|s| s.t > 0.0).map(|s| (s.t, s.temperature)).collect(),
                style: Style::Line,
            }],
        },
        &dir.join("fig2-temperature"),
    )?);
    Ok(files)
}

/// Without the `plot` feature there are no figures.
#[cfg(not(feature = "plot"))]
pub fn figures(_: &Path, _: bool, _: &FsPath) -> Result<Vec<PathBuf>> {
    Err(crate::error::Error::Unsupported("figures need the `plot` feature".to_string()))
}
