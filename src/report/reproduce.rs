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
fn find<'a>(rows: &'a [Row], method: Method, phi: f64, alpha: f64, x: f64) -> Option<&'a Row> {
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
    if !rows.iter().any(|r| r.case.is_some() && matches!(r.method, Method::SonineNonlinear | Method::Sonine2)) {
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
         second Sonine (s2) and DSMC (exact bath when run, else kick).\n"
    );
    let _ = writeln!(s, "| phi | alpha | {param} | quantity | theory | nl | s2 | DSMC | theory - DSMC | s2 - DSMC |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    type Pick = fn(&Row) -> Estimate;
    let quantities: [(&str, Pick); 5] = [
        ("T1/T2", |r| r.temperature_ratio()),
        ("lambda1", |r| r.lambda(0)),
        ("lambda2", |r| r.lambda(1)),
        ("a3_1", |r| r.a3(0)),
        ("a3_2", |r| r.a3(1)),
    ];
    // Per quantity and approximation (theory, nl, s2): sum of (A - DSMC), sum of z^2, points.
    let mut summary = [[(0.0, 0.0, 0usize); 3]; 5];
    for dsmc in sims {
        let g = |m| find(rows, m, dsmc.phi, dsmc.alpha, dsmc.x);
        for (k, (name, f)) in quantities.iter().enumerate() {
            // The first Sonine (linear or not) has a3 = 0 by construction.
            let first: &dyn Fn(&Row) -> Estimate = &|r| if k < 3 { f(r) } else { Estimate::exact(0.0) };
            let diffs = [
                g(Method::Theory).map(|r| first(r).minus(&f(dsmc))),
                g(Method::SonineNonlinear).map(|r| first(r).minus(&f(dsmc))),
                g(Method::Sonine2).map(|r| f(r).minus(&f(dsmc))),
            ];
            for (acc, d) in summary[k].iter_mut().zip(diffs) {
                if let Some(d) = d.filter(|d| d.value.is_finite() && d.err.is_finite() && d.err > 0.0) {
                    *acc = (acc.0 + d.value, acc.1 + (d.value / d.err).powi(2), acc.2 + 1);
                }
            }
            let _ = writeln!(
                s,
                "| {} | {} | {} | {name} | {} | {} | {} | {} | {} | {} |",
                dsmc.phi,
                dsmc.alpha,
                dsmc.x,
                cell(g(Method::Theory).map(first)),
                cell(g(Method::SonineNonlinear).map(first)),
                cell(g(Method::Sonine2).map(f)),
                cell(Some(f(dsmc))),
                cell(diffs[0]),
                cell(diffs[2]),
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
        "| quantity | points | theory - DSMC | chi^2/n | nl - DSMC | chi^2/n | s2 - DSMC | chi^2/n |\n|---|---|---|---|---|---|---|---|"
    );
    for ((name, _), acc) in quantities.iter().zip(&summary) {
        let col = |(sum, chi2, n): (f64, f64, usize)| {
            if n == 0 { "- | -".to_string() } else { format!("{:+.4} | {:.2}", sum / n as f64, chi2 / n as f64) }
        };
        let n = acc.iter().map(|a| a.2).max().unwrap_or(0);
        let _ = writeln!(s, "| {name} | {n} | {} | {} | {} |", col(acc[0]), col(acc[1]), col(acc[2]));
    }
    s
}

/// A table cell: `-` for a missing row or a quantity the method does not give (NaN).
fn cell(e: Option<Estimate>) -> String {
    e.filter(|e| e.value.is_finite()).map_or("-".to_string(), |e| pm(&e))
}

/// Write `DIR/FIG.csv`, `DIR/FIG.json`, `DIR/FIG.md`, `DIR/FIG.svg`, `DIR/FIG.png`; returns the paths.
pub fn write_figure(fig: &MergedFigure, preset: &Preset, dir: &Path) -> Result<Vec<PathBuf>> {
    let io = |p: &Path, e: std::io::Error| Error::Io { path: p.display().to_string(), source: e };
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
    std::fs::write(&md_path, markdown(fig)).map_err(|e| io(&md_path, e))?;
    out.push(md_path);
    #[cfg(feature = "plot")]
    out.extend(figure_chart::write(fig, preset, &dir.join(name))?);
    Ok(out)
}

#[cfg(feature = "plot")]
mod figure_chart {
    //! The paper's layout: Figs. 3-5 three columns (phi) by three rows (T1/T2, lambda1, lambda2), lines for
    //! the theory (solid alpha = 0.8, dashed alpha = 0.9, as the paper), symbols with 1-s.e. error bars for
    //! DSMC (circles) and MD (squares); Figs. 1-2 the transient paths (T1/T2, lambda_i against xi*; T/T0
    //! against t/t0).

    use std::path::{Path, PathBuf};

    use plotters::coord::Shift;
    use plotters::prelude::*;

    use super::*;
    use crate::report::plot::{FAMILY, register_font};

    type Panel = (String, String, Vec<Layer>);

    /// One layer of a panel.
    struct Layer {
        label: String,
        kind: Kind,
        color: RGBColor,
        /// Line width in pixels (symbols: their outline).
        width: u32,
        /// (x, y, err) with err NaN when not estimated.
        points: Vec<(f64, f64, f64)>,
    }

    #[derive(Clone, Copy, PartialEq)]
    enum Kind {
        Solid,
        Dashed,
        Circle,
        Square,
    }

    const BLUE: RGBColor = RGBColor(0, 114, 178);
    const ORANGE: RGBColor = RGBColor(213, 94, 0);
    const GREY: RGBColor = RGBColor(120, 120, 120);
    /// The approximations beyond the first Sonine (docs/beyond-sonine.md).
    const GREEN: RGBColor = RGBColor(0, 158, 115);
    const PURPLE: RGBColor = RGBColor(204, 121, 167);

    fn quantity(r: &Row, q: usize) -> (f64, f64) {
        match q {
            0 => (r.temperature_ratio, r.temperature_ratio_err),
            1 => (r.lambda1, r.lambda1_err),
            2 => (r.lambda2, r.lambda2_err),
            _ => (r.temperature, r.temperature_err),
        }
    }

    const NAMES: [&str; 4] = ["T1/T2", "lambda1", "lambda2", "T/T0"];

    fn panels(fig: &MergedFigure, preset: &Preset) -> Result<(usize, usize, Vec<Panel>)> {
        let rows = &fig.rows;
        if fig.figure.case().is_none() {
            let style = |m: Method| match m {
                Method::Theory => (Kind::Solid, BLUE),
                Method::SonineNonlinear => (Kind::Dashed, PURPLE),
                Method::Sonine2 => (Kind::Solid, GREEN),
                Method::Dsmc => (Kind::Dashed, ORANGE),
                Method::DsmcExact => (Kind::Dashed, GREY),
                Method::Md | Method::Maxwellian => (Kind::Square, GREY),
            };
            // The approximations beyond the first Sonine first and wider, the theory on top of them.
            let methods =
                [Method::SonineNonlinear, Method::Sonine2, Method::Theory, Method::Dsmc, Method::DsmcExact, Method::Md];
            let layer = |m: Method, q: usize, xi: bool| -> Result<Layer> {
                let (kind, color) = style(m);
                let mut points = Vec::new();
                for r in rows.iter().filter(|r| r.method == m) {
                    let (y, e) = quantity(r, q);
                    let x = if xi { crate::reproduce::transient_xi_star(preset, r.temperature)? } else { r.x };
                    points.push((x, y, e));
                }
                let width = match m {
                    Method::SonineNonlinear => 5,
                    Method::Sonine2 => 3,
                    _ => 2,
                };
                Ok(Layer { label: m.to_string(), kind, color, width, points })
            };
            if fig.figure == Figure::Fig1 {
                let mut out = Vec::new();
                for (q, name) in NAMES.iter().enumerate().take(3) {
                    let layers = methods.iter().map(|&m| layer(m, q, true)).collect::<Result<Vec<_>>>()?;
                    out.push(("xi*".to_string(), name.to_string(), layers));
                }
                return Ok((1, 3, out));
            }
            let layers = methods.iter().map(|&m| layer(m, 3, false)).collect::<Result<Vec<_>>>()?;
            return Ok((1, 1, vec![("t/t0".to_string(), NAMES[3].to_string(), layers)]));
        }
        let param = rows.first().map_or("x".to_string(), |r| r.parameter.clone());
        let mut out = Vec::new();
        for (q, name) in NAMES.iter().enumerate().take(3) {
            for &phi in &preset.volume_fractions {
                let mut layers = Vec::new();
                for &alpha in &preset.alphas {
                    let dashed = alpha > 0.85;
                    let pick = |m: Method| -> Vec<(f64, f64, f64)> {
                        rows.iter()
                            .filter(|r| r.method == m && r.phi == phi && r.alpha == alpha)
                            .map(|r| {
                                let (y, e) = quantity(r, q);
                                (r.x, y, e)
                            })
                            .collect()
                    };
                    let color = if dashed { BLUE } else { ORANGE };
                    // Beyond the first Sonine: own colours, solid/dashed by alpha as the theory, drawn
                    // first; the non-linear one wide, so the theory line stays visible on top where the two
                    // coincide (they differ by ~1e-5 here, docs/beyond-sonine.md).
                    for (m, short, color, width) in
                        [(Method::SonineNonlinear, "nl", PURPLE, 5), (Method::Sonine2, "s2", GREEN, 3)]
                    {
                        layers.push(Layer {
                            label: format!("{short} a={alpha}"),
                            kind: if dashed { Kind::Dashed } else { Kind::Solid },
                            color,
                            width,
                            points: pick(m),
                        });
                    }
                    layers.push(Layer {
                        label: format!("theory a={alpha}"),
                        kind: if dashed { Kind::Dashed } else { Kind::Solid },
                        color,
                        width: 2,
                        points: pick(Method::Theory),
                    });
                    layers.push(Layer {
                        label: format!("maxw. a={alpha}"),
                        width: 2,
                        kind: Kind::Dashed,
                        color: GREY,
                        points: if q == 0 { pick(Method::Maxwellian) } else { Vec::new() },
                    });
                    layers.push(Layer {
                        label: format!("DSMC a={alpha}"),
                        width: 2,
                        kind: Kind::Circle,
                        color,
                        points: pick(Method::Dsmc),
                    });
                    layers.push(Layer {
                        label: format!("MD a={alpha}"),
                        width: 2,
                        kind: Kind::Square,
                        color,
                        points: pick(Method::Md),
                    });
                }
                out.push((format!("{param} (phi = {phi})"), name.to_string(), layers));
            }
        }
        Ok((3, preset.volume_fractions.len(), out))
    }

    pub fn write(fig: &MergedFigure, preset: &Preset, stem: &Path) -> Result<Vec<PathBuf>> {
        register_font();
        let (rows, cols, panels) = panels(fig, preset)?;
        let size = (420 * cols as u32, 330 * rows as u32);
        let svg = stem.with_extension("svg");
        let png = stem.with_extension("png");
        let fail = |p: &Path, e: String| Error::Io { path: p.display().to_string(), source: std::io::Error::other(e) };
        {
            let root = SVGBackend::new(&svg, size).into_drawing_area();
            draw(&root, fig.figure, rows, cols, &panels).map_err(|e| fail(&svg, e))?;
            root.present().map_err(|e| fail(&svg, e.to_string()))?;
        }
        {
            let root = BitMapBackend::new(&png, size).into_drawing_area();
            draw(&root, fig.figure, rows, cols, &panels).map_err(|e| fail(&png, e))?;
            root.present().map_err(|e| fail(&png, e.to_string()))?;
        }
        Ok(vec![svg, png])
    }

    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        figure: Figure,
        rows: usize,
        cols: usize,
        panels: &[Panel],
    ) -> std::result::Result<(), String> {
        let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(fail)?;
        let root = root.titled(figure.name(), (FAMILY, 22)).map_err(fail)?;
        let areas = root.split_evenly((rows, cols));
        for (k, (area, (xl, yl, layers))) in areas.iter().zip(panels).enumerate() {
            let all: Vec<(f64, f64)> = layers
                .iter()
                .flat_map(|l| {
                    l.points.iter().flat_map(|&(x, y, e)| {
                        let e = if e.is_finite() { e } else { 0.0 };
                        [(x, y - e), (x, y + e)]
                    })
                })
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            if all.is_empty() {
                continue;
            }
            let range = |v: &mut dyn Iterator<Item = f64>| {
                let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
                let pad = if hi > lo { 0.06 * (hi - lo) } else { 0.05 * lo.abs().max(1e-3) };
                (lo - pad)..(hi + pad)
            };
            let xr = range(&mut all.iter().map(|p| p.0));
            let yr = range(&mut all.iter().map(|p| p.1));
            let mut ctx = ChartBuilder::on(area)
                .margin(8)
                .x_label_area_size(36)
                .y_label_area_size(56)
                .build_cartesian_2d(xr, yr)
                .map_err(fail)?;
            ctx.configure_mesh()
                .x_desc(xl.as_str())
                .y_desc(yl.as_str())
                .label_style((FAMILY, 12))
                .axis_desc_style((FAMILY, 14))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(fail)?;
            for l in layers {
                let shape = ShapeStyle { color: l.color.to_rgba(), filled: true, stroke_width: l.width };
                let pts: Vec<(f64, f64)> = l.points.iter().map(|&(x, y, _)| (x, y)).collect();
                if pts.is_empty() {
                    continue;
                }
                let anno = match l.kind {
                    Kind::Solid => ctx.draw_series(LineSeries::new(pts, shape)).map_err(fail)?,
                    Kind::Dashed => ctx.draw_series(DashedLineSeries::new(pts, 8, 5, shape)).map_err(fail)?,
                    Kind::Circle | Kind::Square => {
                        let bar = ShapeStyle { stroke_width: 1, ..shape };
                        let bars = l
                            .points
                            .iter()
                            .filter(|p| p.2.is_finite() && p.2 > 0.0)
                            .map(|&(x, y, e)| PathElement::new(vec![(x, y - e), (x, y + e)], bar));
                        ctx.draw_series(bars).map_err(fail)?;
                        if l.kind == Kind::Circle {
                            ctx.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, shape))).map_err(fail)?
                        } else {
                            let hollow = ShapeStyle { filled: false, stroke_width: 2, ..shape };
                            ctx.draw_series(
                                pts.into_iter()
                                    .map(|p| EmptyElement::at(p) + Rectangle::new([(-4, -4), (4, 4)], hollow)),
                            )
                            .map_err(fail)?
                        }
                    }
                };
                if k == 0 {
                    let (kind, color, width) = (l.kind, l.color.to_rgba(), l.width);
                    anno.label(l.label.clone()).legend(move |(x, y)| {
                        let s = ShapeStyle { color, filled: true, stroke_width: width };
                        match kind {
                            Kind::Circle => Circle::new((x + 10, y), 4, s).into_dyn(),
                            Kind::Square => Rectangle::new([(x + 6, y - 4), (x + 14, y + 4)], s).into_dyn(),
                            _ => PathElement::new(vec![(x, y), (x + 20, y)], s).into_dyn(),
                        }
                    });
                }
            }
            if k == 0 {
                ctx.configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .label_font((FAMILY, 10))
                    .position(SeriesLabelPosition::UpperRight)
                    .draw()
                    .map_err(fail)?;
            }
        }
        Ok(())
    }
}
