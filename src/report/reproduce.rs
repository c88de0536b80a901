//! The report of a reproduction (`enskog merge`): per figure the CSV and JSON of every row, the figure in
//! the paper's layout (SVG and PNG), and the Markdown tables of docs/reproduction.md: theory, Maxwellian,
//! DSMC and MD side by side, and the decomposition Sonine error = theory - DSMC, Enskog error = DSMC - MD
//! (same kick Delta t), each with one standard error (`Estimate::minus`). With the `sonine-nonlinear` and
//! `sonine2` methods (docs/beyond-sonine.md) a second table sets them beside the first Sonine and DSMC, with
//! a3_i, and the figures draw them as lines. The CSV keeps its 18 columns; a3_i and their errors are in the
//! JSON rows (`a3_1`, `a3_1_err`, `a3_2`, `a3_2_err`, `null` where the method gives none).

use std::fmt::Write;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::error::{Error, Result};
use crate::report::Csv;
use crate::reproduce::compute::case_or_dash;
use crate::reproduce::figure::PresetName;
use crate::reproduce::store::MergedFigure;
use crate::reproduce::{Figure, Method, Preset, Row};
use crate::stats::Estimate;

/// The CSV columns, in order.
pub const COLUMNS: [&str; 18] = [
    "figure",
    "case",
    "phi",
    "alpha",
    "parameter",
    "x",
    "method",
    "temperature_ratio",
    "temperature_ratio_err",
    "lambda1",
    "lambda1_err",
    "lambda2",
    "lambda2_err",
    "temperature",
    "temperature_err",
    "replicas",
    "seed",
    "cpu_seconds",
];

fn num(v: f64) -> String {
    if v.is_finite() { format!("{v:?}") } else { String::new() }
}

/// The CSV of a figure: one row per point and method (per sample time for Figs. 1-2); an error that is not
/// estimated (the MD transient series) is an empty field.
pub fn csv(rows: &[Row]) -> String {
    let mut c = Csv::new(COLUMNS);
    for r in rows {
        c.row([
            r.figure.name().to_string(),
            case_or_dash::name(r.case).to_string(),
            num(r.phi),
            num(r.alpha),
            r.parameter.clone(),
            num(r.x),
            r.method.name().to_string(),
            num(r.temperature_ratio),
            num(r.temperature_ratio_err),
            num(r.lambda1),
            num(r.lambda1_err),
            num(r.lambda2),
            num(r.lambda2_err),
            num(r.temperature),
            num(r.temperature_err),
            r.replicas.to_string(),
            r.seed.to_string(),
            num(r.cpu_seconds),
        ]);
    }
    c.render()
}

/// The JSON of a figure.
#[derive(Debug, Serialize)]
pub struct FigureJson<'a> {
    pub figure: Figure,
    pub preset: PresetName,
    pub fingerprint: String,
    pub error: &'static str,
    pub rows: &'a [Row],
}

/// One quantity of the decomposition at one point.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Split {
    /// theory - DSMC.
    pub sonine: Estimate,
    /// DSMC - MD (same kick).
    pub enskog: Estimate,
    /// DSMC(kick) - DSMC(exact) (0 ± 0 without a `dsmc-exact` row).
    pub kick: Estimate,
}

/// The decomposition at one simulated steady point.
#[derive(Debug, Clone, Serialize)]
pub struct Decomposition {
    pub phi: f64,
    pub alpha: f64,
    pub x: f64,
    pub temperature_ratio: Split,
    pub lambda1: Split,
    pub lambda2: Split,
}

/// The row of `method` at the point (phi, alpha, x).
fn find(rows: &[Row], method: Method, phi: f64, alpha: f64, x: f64) -> Option<&Row> {
    rows.iter().find(|r| r.method == method && r.phi == phi && r.alpha == alpha && r.x == x)
}

/// The decomposition at every steady point that has theory, DSMC and MD rows.
pub fn decomposition(rows: &[Row]) -> Vec<Decomposition> {
    let mut out = Vec::new();
    for d in rows.iter().filter(|r| r.method == Method::Dsmc && r.case.is_some()) {
        let (Some(t), Some(m)) =
            (find(rows, Method::Theory, d.phi, d.alpha, d.x), find(rows, Method::Md, d.phi, d.alpha, d.x))
        else {
            continue;
        };
        // The Sonine error against the exact-bath DSMC when there is one (no kick bias), else the kick DSMC.
        let e = find(rows, Method::DsmcExact, d.phi, d.alpha, d.x).unwrap_or(d);
        let split = |f: &dyn Fn(&Row) -> Estimate| Split {
            sonine: f(t).minus(&f(e)),
            enskog: f(d).minus(&f(m)),
            kick: f(d).minus(&f(e)),
        };
        out.push(Decomposition {
            phi: d.phi,
            alpha: d.alpha,
            x: d.x,
            temperature_ratio: split(&|r| r.temperature_ratio()),
            lambda1: split(&|r| r.lambda(0)),
            lambda2: split(&|r| r.lambda(1)),
        });
    }
    out
}

fn pm(e: &Estimate) -> String {
    if e.err > 0.0 { format!("{:+.4} ± {:.4}", e.value, e.err) } else { format!("{:.4}", e.value) }
}

/// The Markdown tables of one figure: values of every method at the simulated points, then the decomposition.
pub fn markdown(fig: &MergedFigure) -> String {
    let mut s = String::new();
    let rows = &fig.rows;
    let _ = writeln!(s, "### {} (± one standard error)\n", fig.figure.name());
    if fig.figure.case().is_none() {
        let _ = writeln!(s, "Transient: see {}.csv (one row per sample time).\n", fig.figure.name());
        return s;
    }
    let param = rows.first().map_or("x", |r| r.parameter.as_str());
    let _ = writeln!(
        s,
        "| phi | alpha | {param} | T1/T2 theory | Maxw. | DSMC exact | DSMC kick | MD | lambda1 theory | DSMC exact | DSMC kick | MD | lambda2 theory | DSMC exact | DSMC kick | MD |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let val = |r: Option<&Row>, f: &dyn Fn(&Row) -> Estimate| r.map_or("-".to_string(), |r| pm(&f(r)));
    for d in rows.iter().filter(|r| r.method == Method::Dsmc) {
        let g = |m| find(rows, m, d.phi, d.alpha, d.x);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            d.phi,
            d.alpha,
            d.x,
            val(g(Method::Theory), &|r| r.temperature_ratio()),
            val(g(Method::Maxwellian), &|r| r.temperature_ratio()),
            val(g(Method::DsmcExact), &|r| r.temperature_ratio()),
            val(g(Method::Dsmc), &|r| r.temperature_ratio()),
            val(g(Method::Md), &|r| r.temperature_ratio()),
            val(g(Method::Theory), &|r| r.lambda(0)),
            val(g(Method::DsmcExact), &|r| r.lambda(0)),
            val(g(Method::Dsmc), &|r| r.lambda(0)),
            val(g(Method::Md), &|r| r.lambda(0)),
            val(g(Method::Theory), &|r| r.lambda(1)),
            val(g(Method::DsmcExact), &|r| r.lambda(1)),
            val(g(Method::Dsmc), &|r| r.lambda(1)),
            val(g(Method::Md), &|r| r.lambda(1)),
        );
    }
    s.push_str(&beyond_first_sonine(rows));
    if !fig.failures.is_empty() {
        let _ = writeln!(s, "\nPoints a method could not deliver ({}):\n", fig.failures.len());
        for (stem, why) in &fig.failures {
            let _ = writeln!(s, "- {stem}: {why}");
        }
    }
    let dec = decomposition(rows);
    if !dec.is_empty() {
        let _ = writeln!(
            s,
            "\nDecomposition: Sonine error = theory - DSMC(exact bath), Enskog error = DSMC - MD (same kick dt), kick = DSMC(kick) - DSMC(exact) (DSMC(kick) runs at MD's N, so this includes the O(1/N) centre-of-mass shift, docs/md.md).\n"
        );
        let _ = writeln!(
            s,
            "| phi | alpha | {param} | T1/T2 Sonine | T1/T2 Enskog | T1/T2 kick | lambda1 Sonine | lambda1 Enskog | lambda2 Sonine | lambda2 Enskog |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
        for d in &dec {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                d.phi,
                d.alpha,
                d.x,
                pm(&d.temperature_ratio.sonine),
                pm(&d.temperature_ratio.enskog),
                pm(&d.temperature_ratio.kick),
                pm(&d.lambda1.sonine),
                pm(&d.lambda1.enskog),
                pm(&d.lambda2.sonine),
                pm(&d.lambda2.enskog),
            );
        }
    }
    s
}

/// The first Sonine (`theory`), its non-linear version and the second Sonine beside DSMC (exact bath when
/// present, else the kick) at the simulated steady points, with a3_i: empty unless a `sonine-nonlinear` or
/// `sonine2` row is there.
fn beyond_first_sonine(rows: &[Row]) -> String {
    let mut s = String::new();
    if !rows
        .iter()
        .any(|r| r.case.is_some() && matches!(r.method, Method::SonineNonlinear | Method::Sonine2 | Method::SonineN))
    {
        return s;
    }
    // One reference row per simulated steady point: the exact-bath DSMC when run there, else the kick DSMC.
    let sims: Vec<&Row> = rows
        .iter()
        .filter(|r| r.case.is_some())
        .filter(|r| {
            r.method == Method::DsmcExact
                || (r.method == Method::Dsmc && find(rows, Method::DsmcExact, r.phi, r.alpha, r.x).is_none())
        })
        .collect();
    if sims.is_empty() {
        return s;
    }
    let param = rows.first().map_or("x", |r| r.parameter.as_str());
    let _ = writeln!(
        s,
        "\nBeyond the first Sonine (docs/beyond-sonine.md): first Sonine (theory), non-linear first Sonine (nl), \
         second Sonine (s2), the Sonine series to the default order (sN) and DSMC (exact bath when run, else \
         kick).\n"
    );
    let _ = writeln!(
        s,
        "| phi | alpha | {param} | quantity | theory | nl | s2 | sN | DSMC | theory - DSMC | s2 - DSMC | sN - DSMC |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    type Pick = fn(&Row) -> Estimate;
    let quantities: [(&str, Pick); 5] = [
        ("T1/T2", |r| r.temperature_ratio()),
        ("lambda1", |r| r.lambda(0)),
        ("lambda2", |r| r.lambda(1)),
        ("a3_1", |r| r.a3(0)),
        ("a3_2", |r| r.a3(1)),
    ];
    // Per quantity and approximation (theory, nl, s2): sum of (A - DSMC), sum of z^2, points.
    let mut summary = [[(0.0, 0.0, 0usize); 4]; 5];
    for dsmc in sims {
        let g = |m| find(rows, m, dsmc.phi, dsmc.alpha, dsmc.x);
        for (k, (name, f)) in quantities.iter().enumerate() {
            // The first Sonine (linear or not) has a3 = 0 by construction.
            let first: &dyn Fn(&Row) -> Estimate = &|r| if k < 3 { f(r) } else { Estimate::exact(0.0) };
            let diffs = [
                g(Method::Theory).map(|r| first(r).minus(&f(dsmc))),
                g(Method::SonineNonlinear).map(|r| first(r).minus(&f(dsmc))),
                g(Method::Sonine2).map(|r| f(r).minus(&f(dsmc))),
                g(Method::SonineN).map(|r| f(r).minus(&f(dsmc))),
            ];
            for (acc, d) in summary[k].iter_mut().zip(diffs) {
                if let Some(d) = d.filter(|d| d.value.is_finite() && d.err.is_finite() && d.err > 0.0) {
                    *acc = (acc.0 + d.value, acc.1 + (d.value / d.err).powi(2), acc.2 + 1);
                }
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {name} | {} | {} | {} | {} | {} | {} | {} | {} |",
                dsmc.phi,
                dsmc.alpha,
                dsmc.x,
                cell(g(Method::Theory).map(first)),
                cell(g(Method::SonineNonlinear).map(first)),
                cell(g(Method::Sonine2).map(f)),
                cell(g(Method::SonineN).map(f)),
                cell(Some(f(dsmc))),
                cell(diffs[0]),
                cell(diffs[2]),
                cell(diffs[3]),
            );
        }
    }
    let _ = writeln!(
        s,
        "\nSummary over the simulated points: mean of (approximation - DSMC) and chi^2/n = mean of \
         ((approximation - DSMC)/s.e.)^2 (about 1 if the approximation is right within the DSMC error).\n"
    );
    let _ = writeln!(
        s,
        "| quantity | points | theory - DSMC | chi^2/n | nl - DSMC | chi^2/n | s2 - DSMC | chi^2/n | sN - DSMC | chi^2/n |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for ((name, _), acc) in quantities.iter().zip(&summary) {
        let col = |(sum, chi2, n): (f64, f64, usize)| {
            if n == 0 { "- | -".to_string() } else { format!("{:+.4} | {:.2}", sum / n as f64, chi2 / n as f64) }
        };
        let n = acc.iter().map(|a| a.2).max().unwrap_or(0);
        let _ = writeln!(s, "| {name} | {n} | {} | {} | {} | {} |", col(acc[0]), col(acc[1]), col(acc[2]), col(acc[3]));
    }
    s
}

/// A table cell: `-` for a missing row or a quantity the method does not give (NaN).
fn cell(e: Option<Estimate>) -> String {
    e.filter(|e| e.value.is_finite()).map_or("-".to_string(), |e| pm(&e))
}

/// Write `DIR/FIG.csv`, `DIR/FIG.json`, `DIR/FIG.md`, `DIR/FIG.svg`, `DIR/FIG.png`; returns the paths.
pub fn write_figure(fig: &MergedFigure, preset: &Preset, dir: &Path) -> Result<Vec<PathBuf>> {
    let io = |p: &Path, e: std::io::Error| Error::Write { path: p.display().to_string(), source: e };
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let name = fig.figure.name();
    let mut out = Vec::new();
    let csv_path = dir.join(format!("{name}.csv"));
    std::fs::write(&csv_path, csv(&fig.rows)).map_err(|e| io(&csv_path, e))?;
    out.push(csv_path);
    let json_path = dir.join(format!("{name}.json"));
    let json = crate::report::json(&FigureJson {
        figure: fig.figure,
        preset: preset.name,
        fingerprint: preset.fingerprint(),
        error: "one standard error",
        rows: &fig.rows,
    })?;
    std::fs::write(&json_path, json).map_err(|e| io(&json_path, e))?;
    out.push(json_path);
    let md_path = dir.join(format!("{name}.md"));
    let text = format!("{}\n\n{}", caption::caption(fig.figure, preset, &fig.methods), markdown(fig));
    std::fs::write(&md_path, text).map_err(|e| io(&md_path, e))?;
    out.push(md_path);
    #[cfg(feature = "plot")]
    out.extend(chart::write(fig, preset, &dir.join(name))?);
    Ok(out)
}

pub mod caption;
#[cfg(feature = "plot")]
mod chart;
