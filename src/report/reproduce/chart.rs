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
    let fail = |p: &Path, e: String| Error::Write { path: p.display().to_string(), source: std::io::Error::other(e) };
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
                            pts.into_iter().map(|p| EmptyElement::at(p) + Rectangle::new([(-4, -4), (4, 4)], hollow)),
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
