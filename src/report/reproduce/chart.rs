//! The paper's layout: Figs. 3-5 three columns (φ) by three rows (T₁/T₂, λ₁, λ₂), lines for the theory
//! (solid α = 0.8, dashed α = 0.9, as the paper), symbols with 1-s.e. error bars for DSMC (exact bath: filled
//! circles; MD kick: open triangles) and MD (open squares), set slightly apart on x; Figs. 1-2 the transient
//! paths (T₁/T₂, λᵢ against ξ*; T/T₀ against t/t₀), the simulations as the same symbols, thinned along x.
//! Every panel has a title; the legend and the caption sit
//! in a strip under the panels, so they cover no data.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::caption::{TRANSIENT_SYMBOL_GAP, caption, dashed, symbolic};
use super::*;
use crate::report::plot::{FAMILY, register_font};
use crate::reproduce::Case;

/// One panel: title, axis labels, layers.
struct Panel {
    title: String,
    x: String,
    y: String,
    layers: Vec<Layer>,
}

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
    Dotted,
    Circle,
    Triangle,
    Square,
}

const BLUE: RGBColor = RGBColor(0, 114, 178);
const ORANGE: RGBColor = RGBColor(213, 94, 0);
const GREY: RGBColor = RGBColor(120, 120, 120);
/// The approximations beyond the first Sonine (docs/beyond-sonine.md).
const GREEN: RGBColor = RGBColor(0, 158, 115);
const PURPLE: RGBColor = RGBColor(204, 121, 167);
/// The Sonine series to the default order, thin and on top.
const BLACK_LINE: RGBColor = RGBColor(0, 0, 0);

fn series_label() -> String {
    format!("Sonine series, K = {}", crate::steady::DEFAULT_ORDER)
}

fn quantity(r: &Row, q: usize) -> (f64, f64) {
    match q {
        0 => (r.temperature_ratio, r.temperature_ratio_err),
        1 => (r.lambda1, r.lambda1_err),
        2 => (r.lambda2, r.lambda2_err),
        _ => (r.temperature, r.temperature_err),
    }
}

const NAMES: [&str; 4] = ["T1/T2", "lambda1", "lambda2", "T/T0"];

/// The panels of a transient figure (Figs. 1-2).
fn transient_panels(fig: &MergedFigure, preset: &Preset) -> Result<(usize, usize, Vec<Panel>)> {
    let style = |m: Method| match m {
        Method::Theory => (Kind::Solid, BLUE, 2),
        Method::SonineNonlinear => (Kind::Dashed, PURPLE, 4),
        Method::Sonine2 => (Kind::Solid, GREEN, 3),
        Method::SonineN => (Kind::Solid, BLACK_LINE, 1),
        Method::Dsmc => (Kind::Triangle, ORANGE, 2),
        Method::DsmcExact => (Kind::Circle, ORANGE, 2),
        Method::Md | Method::Maxwellian => (Kind::Square, GREY, 2),
    };
    let label = |m: Method| match m {
        Method::Theory => "first Sonine (paper)".to_string(),
        Method::SonineNonlinear => "non-linear first Sonine".to_string(),
        Method::Sonine2 => "second Sonine".to_string(),
        Method::SonineN => series_label(),
        Method::Dsmc => "DSMC, MD kick".to_string(),
        Method::DsmcExact => "DSMC, exact bath".to_string(),
        Method::Md | Method::Maxwellian => "MD".to_string(),
    };
    // The approximations beyond the first Sonine first and wider, the theory on top of them.
    let methods = [
        Method::SonineNonlinear,
        Method::Sonine2,
        Method::Theory,
        Method::SonineN,
        Method::Dsmc,
        Method::DsmcExact,
        Method::Md,
    ];
    let layer = |m: Method, q: usize, xi: bool| -> Result<Layer> {
        let (kind, color, width) = style(m);
        let mut points = Vec::new();
        for r in fig.rows.iter().filter(|r| r.method == m) {
            let (y, e) = quantity(r, q);
            let x = if xi { crate::reproduce::transient_xi_star(preset, r.temperature)? } else { r.x };
            points.push((x, y, e));
        }
        if m.is_simulation() {
            points = thinned_apart(points, m);
        }
        Ok(Layer { label: label(m), kind, color, width, points })
    };
    let title = "m₁/m₂ = 10, φ = 0.00785, α = 0.9";
    let mut out = Vec::new();
    if fig.figure == Figure::Fig1 {
        for (q, name) in NAMES.iter().enumerate().take(3) {
            let layers = methods.iter().map(|&m| layer(m, q, true)).collect::<Result<Vec<_>>>()?;
            out.push(Panel { title: title.into(), x: symbolic("xi*"), y: symbolic(name), layers });
        }
        return Ok((1, 3, out));
    }
    let layers = methods.iter().map(|&m| layer(m, 3, false)).collect::<Result<Vec<_>>>()?;
    out.push(Panel { title: title.into(), x: symbolic("t/t0"), y: symbolic(NAMES[3]), layers });
    Ok((1, 1, out))
}

/// The symbols of a transient, thinned so that consecutive ones are at least `TRANSIENT_SYMBOL_GAP` of the x
/// range apart (the late samples pile up at the steady ξ*), and set apart by method (exact DSMC, kick DSMC, MD)
/// so that their error bars do not overlap.
fn thinned_apart(points: Vec<(f64, f64, f64)>, m: Method) -> Vec<(f64, f64, f64)> {
    let r = range(points.iter().map(|p| p.0));
    let span = r.end - r.start;
    let shift = symbol_offset(m) * span;
    let mut out: Vec<(f64, f64, f64)> = Vec::new();
    for p in points {
        if out.last().is_none_or(|l| (p.0 + shift - l.0).abs() >= TRANSIENT_SYMBOL_GAP * span) {
            out.push((p.0 + shift, p.1, p.2));
        }
    }
    out
}

/// Where a simulation's symbol sits beside its abscissa, as a fraction of the x range: exact DSMC left, kick
/// DSMC on it, MD right, so that the error bars of one abscissa do not overlap.
fn symbol_offset(m: Method) -> f64 {
    match m {
        Method::DsmcExact => -0.006,
        Method::Dsmc => 0.0,
        _ => 0.006,
    }
}

/// The panels of a steady figure (Figs. 3-5): rows T₁/T₂, λ₁, λ₂, columns φ.
fn steady_panels(fig: &MergedFigure, preset: &Preset, case: Case) -> (usize, usize, Vec<Panel>) {
    let rows = &fig.rows;
    let param = symbolic(case.parameter().label());
    let span = {
        let a = preset.abscissa(case);
        a.to - a.from
    };
    let mut out = Vec::new();
    for (q, name) in NAMES.iter().enumerate().take(3) {
        for &phi in &preset.volume_fractions {
            let mut layers = Vec::new();
            for &alpha in &preset.alphas {
                let dashed = dashed(alpha);
                let line = if dashed { Kind::Dashed } else { Kind::Solid };
                let pick = |m: Method, shift: f64| -> Vec<(f64, f64, f64)> {
                    rows.iter()
                        .filter(|r| r.method == m && r.phi == phi && r.alpha == alpha)
                        .map(|r| {
                            let (y, e) = quantity(r, q);
                            (r.x + shift * span, y, e)
                        })
                        .collect()
                };
                let color = if dashed { BLUE } else { ORANGE };
                let a = format!("α = {alpha}");
                let mut push = |label: String, kind, color, width, points| {
                    layers.push(Layer { label, kind, color, width, points });
                };
                push(format!("second Sonine, {a}"), line, GREEN, 3, pick(Method::Sonine2, 0.0));
                push(format!("first Sonine (paper), {a}"), line, color, 2, pick(Method::Theory, 0.0));
                push(format!("{}, {a}", series_label()), line, BLACK_LINE, 1, pick(Method::SonineN, 0.0));
                let maxwellian = if q == 0 { pick(Method::Maxwellian, 0.0) } else { Vec::new() };
                push(format!("Maxwellian, {a}"), Kind::Dotted, GREY, 2, maxwellian);
                // Symbols of one abscissa set apart by 1.2 % of the range: exact DSMC, kick DSMC, MD.
                let d = if dashed { 0.006 } else { -0.006 };
                push(
                    format!("DSMC exact bath, {a}"),
                    Kind::Circle,
                    color,
                    2,
                    pick(Method::DsmcExact, d + symbol_offset(Method::DsmcExact)),
                );
                push(
                    format!("DSMC MD kick, {a}"),
                    Kind::Triangle,
                    color,
                    2,
                    pick(Method::Dsmc, d + symbol_offset(Method::Dsmc)),
                );
                push(format!("MD, {a}"), Kind::Square, color, 2, pick(Method::Md, d + symbol_offset(Method::Md)));
            }
            let title = format!("case {case}, φ = {phi}");
            out.push(Panel { title, x: param.clone(), y: symbolic(name), layers });
        }
    }
    (3, preset.volume_fractions.len(), out)
}

pub fn write(fig: &MergedFigure, preset: &Preset, stem: &Path) -> Result<Vec<PathBuf>> {
    register_font();
    let (rows, cols, panels) = match fig.figure.case() {
        Some(case) => steady_panels(fig, preset, case),
        None => transient_panels(fig, preset)?,
    };
    let text = caption(fig.figure, preset, &fig.methods);
    let width = 440 * cols as u32;
    let strip = legend_height(&panels, width, &text);
    let size = (width, 330 * rows as u32 + strip);
    let svg = stem.with_extension("svg");
    let png = stem.with_extension("png");
    let fail = |p: &Path, e: String| Error::Write { path: p.display().to_string(), source: std::io::Error::other(e) };
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        draw(&root, fig.figure, (rows, cols, strip), &panels, &text).map_err(|e| fail(&svg, e))?;
        root.present().map_err(|e| fail(&svg, e.to_string()))?;
    }
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        draw(&root, fig.figure, (rows, cols, strip), &panels, &text).map_err(|e| fail(&png, e))?;
        root.present().map_err(|e| fail(&png, e.to_string()))?;
    }
    Ok(vec![svg, png])
}

/// The legend entries (first occurrence of each label with data, in layer order).
fn legend(panels: &[Panel]) -> Vec<&Layer> {
    let mut out: Vec<&Layer> = Vec::new();
    for l in panels.iter().flat_map(|p| &p.layers).filter(|l| !l.points.is_empty()) {
        if !out.iter().any(|o| o.label == l.label) {
            out.push(l);
        }
    }
    out
}

const LEGEND_COLUMN: u32 = 250;
const LINE: u32 = 18;
/// Characters per caption line at the caption's font size (≈ 6.5 px per character).
fn caption_lines(text: &str, width: u32) -> Vec<String> {
    let per_line = ((width.saturating_sub(20)) / 7).max(40) as usize;
    let mut lines = vec![String::new()];
    for word in text.split(' ') {
        let last = lines.last_mut().expect("one line");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > per_line {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

fn legend_height(panels: &[Panel], width: u32, text: &str) -> u32 {
    let per_row = (width / LEGEND_COLUMN).max(1) as usize;
    let entries = legend(panels).len();
    let legend_rows = entries.div_ceil(per_row) as u32;
    16 + LINE * legend_rows + 8 + 16 * caption_lines(text, width).len() as u32 + 8
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: Figure,
    (rows, cols, strip): (usize, usize, u32),
    panels: &[Panel],
    text: &str,
) -> std::result::Result<(), String> {
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(fail)?;
    let (_, height) = root.dim_in_pixel();
    let (top, bottom) = root.split_vertically(height - strip);
    let top = top
        .titled(&format!("Fig. {} of Khalil & Garzó (2014), reproduced", figure.seed_component()), (FAMILY, 22))
        .map_err(fail)?;
    for (area, panel) in top.split_evenly((rows, cols)).iter().zip(panels) {
        draw_panel(area, panel)?;
    }
    draw_strip(&bottom, &legend(panels), text)
}

fn range(v: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    let pad = if hi > lo { 0.06 * (hi - lo) } else { 0.05 * lo.abs().max(1e-3) };
    (lo - pad)..(hi + pad)
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> std::result::Result<(), String> {
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let all: Vec<(f64, f64)> = panel
        .layers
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
        return Ok(());
    }
    let mut ctx = ChartBuilder::on(area)
        .caption(&panel.title, (FAMILY, 15))
        .margin(8)
        .x_label_area_size(38)
        .y_label_area_size(60)
        .build_cartesian_2d(range(all.iter().map(|p| p.0)), range(all.iter().map(|p| p.1)))
        .map_err(fail)?;
    ctx.configure_mesh()
        .x_desc(panel.x.as_str())
        .y_desc(panel.y.as_str())
        .label_style((FAMILY, 12))
        .axis_desc_style((FAMILY, 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(fail)?;
    for l in panel.layers.iter().filter(|l| !l.points.is_empty()) {
        let shape = ShapeStyle { color: l.color.to_rgba(), filled: true, stroke_width: l.width };
        let pts: Vec<(f64, f64)> = l.points.iter().map(|&(x, y, _)| (x, y)).collect();
        match l.kind {
            Kind::Solid => ctx.draw_series(LineSeries::new(pts, shape)).map_err(fail)?,
            Kind::Dashed => ctx.draw_series(DashedLineSeries::new(pts, 8, 5, shape)).map_err(fail)?,
            Kind::Dotted => ctx.draw_series(DashedLineSeries::new(pts, 2, 4, shape)).map_err(fail)?,
            Kind::Circle | Kind::Triangle | Kind::Square => {
                let bar = ShapeStyle { stroke_width: 1, ..shape };
                let bars = l
                    .points
                    .iter()
                    .filter(|p| p.2.is_finite() && p.2 > 0.0)
                    .map(|&(x, y, e)| PathElement::new(vec![(x, y - e), (x, y + e)], bar));
                ctx.draw_series(bars).map_err(fail)?;
                ctx.draw_series(pts.into_iter().map(|p| EmptyElement::at(p) + glyph(l.kind, shape))).map_err(fail)?
            }
        };
    }
    Ok(())
}

/// The marker of a symbol layer, centred at (0, 0) in pixels.
fn glyph<DB: DrawingBackend>(kind: Kind, shape: ShapeStyle) -> DynElement<'static, DB, (i32, i32)> {
    let hollow = ShapeStyle { filled: false, stroke_width: 2, ..shape };
    match kind {
        Kind::Circle => Circle::new((0, 0), 4, ShapeStyle { filled: true, ..shape }).into_dyn(),
        Kind::Triangle => PathElement::new(vec![(0, -5), (5, 4), (-5, 4), (0, -5)], hollow).into_dyn(),
        _ => Rectangle::new([(-4, -4), (4, 4)], hollow).into_dyn(),
    }
}

fn draw_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[&Layer],
    text: &str,
) -> std::result::Result<(), String> {
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (width, _) = area.dim_in_pixel();
    let per_row = (width / LEGEND_COLUMN).max(1) as usize;
    let font = (FAMILY, 13).into_font().color(&BLACK);
    for (k, l) in entries.iter().enumerate() {
        let x = 20 + (k % per_row) as i32 * LEGEND_COLUMN as i32;
        let y = 16 + (k / per_row) as i32 * LINE as i32;
        let shape = ShapeStyle { color: l.color.to_rgba(), filled: true, stroke_width: l.width };
        match l.kind {
            Kind::Circle | Kind::Triangle | Kind::Square => {
                area.draw(&(EmptyElement::at((x + 12, y)) + glyph(l.kind, shape))).map_err(fail)?
            }
            Kind::Solid => area.draw(&PathElement::new(vec![(x, y), (x + 26, y)], shape)).map_err(fail)?,
            Kind::Dashed | Kind::Dotted => {
                let (on, off) = if l.kind == Kind::Dashed { (8, 5) } else { (2, 4) };
                let mut s = 0;
                while s < 26 {
                    area.draw(&PathElement::new(vec![(x + s, y), (x + (s + on).min(26), y)], shape)).map_err(fail)?;
                    s += on + off;
                }
            }
        }
        area.draw(&Text::new(l.label.clone(), (x + 34, y - 7), font.clone())).map_err(fail)?;
    }
    let legend_rows = entries.len().div_ceil(per_row) as i32;
    let top = 16 + LINE as i32 * legend_rows + 4;
    let small = (FAMILY, 12).into_font().color(&RGBColor(40, 40, 40));
    for (k, line) in caption_lines(text, width).into_iter().enumerate() {
        area.draw(&Text::new(line, (20, top + 16 * k as i32), small.clone())).map_err(fail)?;
    }
    Ok(())
}
