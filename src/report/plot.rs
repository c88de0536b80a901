//! SVG and PNG line charts (feature `plot`), drawn with `plotters` and an embedded font.
//!
//! The PNG backend rasterises text with `ab_glyph` from the embedded DejaVu Sans
//! (`assets/fonts/DejaVuSans.ttf`, Bitstream Vera licence with public-domain DejaVu changes, see
//! `assets/fonts/DejaVuSans-LICENSE.txt`), so figures render the same on a machine without system fonts.
//! The SVG backend writes text as `<text>` elements in the `sans-serif` family.
//!
//! ```no_run
//! use enskog::report::plot::{Chart, Series, Style, write_chart};
//! let chart = Chart {
//!     title: "Haff's law".into(),
//!     x_label: "t/t0".into(),
//!     y_label: "T/T0".into(),
//!     log_x: true,
//!     log_y: true,
//!     series: vec![Series {
//!         label: "T(t)".into(),
//!         points: (1..100).map(|k| (k as f64, (1.0 + k as f64).powi(-2))).collect(),
//!         style: Style::Line,
//!     }],
//! };
//! let files = write_chart(&chart, std::path::Path::new("out/haff")).unwrap();
//! assert_eq!(files.len(), 2); // out/haff.svg, out/haff.png
//! ```

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::error::{Error, Result};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Solid line through the points, in order.
    Line,
    /// Dashed line through the points, in order.
    Dashed,
    /// Markers only.
    Points,
    /// Error bars: a vertical segment between each pair of points (2k, 2k + 1), in the colour of the series
    /// before it (which they belong to); never in the legend.
    Bars,
}

/// One labelled data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

/// A chart: axes (linear or logarithmic) and the series drawn on them.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub log_y: bool,
    pub series: Vec<Series>,
}

/// The embedded font (DejaVu Sans 2.37).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
/// The family name the embedded font is registered under.
pub(crate) const FAMILY: &str = "sans-serif";
/// Line colours, distinguishable on white (Okabe-Ito, without yellow).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(230, 159, 0),
    RGBColor(0, 0, 0),
];
/// Size of the figures in pixels.
const SIZE: (u32, u32) = (960, 640);

pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold, FontStyle::Italic, FontStyle::Oblique] {
            // The bytes are a valid TrueType font: failure here is a build defect, not bad input.
            if plotters::style::register_font(FAMILY, style, FONT).is_err() {
                panic!("the embedded font assets/fonts/DejaVuSans.ttf does not parse");
            }
        }
    });
}

/// Write `stem.svg` and `stem.png` (creating the parent directory) and return both paths.
///
/// Points with a non-finite coordinate, or a non-positive one on a logarithmic axis, are left out; a chart with
/// no drawable point at all is an [`Error::InvalidField`] naming `chart.series`.
pub fn write_chart(chart: &Chart, stem: &Path) -> Result<Vec<PathBuf>> {
    register_font();
    let drawable =
        |&(x, y): &(f64, f64)| x.is_finite() && y.is_finite() && (!chart.log_x || x > 0.0) && (!chart.log_y || y > 0.0);
    let series: Vec<(&Series, Vec<(f64, f64)>)> =
        chart.series.iter().map(|s| (s, s.points.iter().copied().filter(drawable).collect())).collect();
    let all: Vec<(f64, f64)> = series.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    if all.is_empty() {
        return Err(Error::field(
            "chart.series",
            format!("`{}` has no drawable point (finite, and positive on a log axis)", chart.title),
        ));
    }
    let x = axis_range(all.iter().map(|p| p.0), chart.log_x);
    let y = axis_range(all.iter().map(|p| p.1), chart.log_y);
    let corner = legend_corner(&all, x, y, chart.log_x, chart.log_y);
    if let Some(parent) = stem.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|source| io_error(parent, source))?;
    }
    let svg = with_extension(stem, "svg");
    let png = with_extension(stem, "png");
    {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        render(&root, chart, &series, x, y, corner.clone()).map_err(|e| draw_error(&svg, e))?;
        root.present().map_err(|e| draw_error(&svg, e.to_string()))?;
    }
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        render(&root, chart, &series, x, y, corner).map_err(|e| draw_error(&png, e))?;
        root.present().map_err(|e| draw_error(&png, e.to_string()))?;
    }
    Ok(vec![svg, png])
}

fn with_extension(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

fn io_error(path: &Path, source: std::io::Error) -> Error {
    Error::Write { path: path.display().to_string(), source }
}

fn draw_error(path: &Path, message: String) -> Error {
    io_error(path, std::io::Error::other(message))
}

/// Data range of one axis with a margin: 5 % of the span on a linear axis, a factor on a log axis.
fn axis_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if log {
        let (l, h) = (lo.log10(), hi.log10());
        let pad = ((h - l) * 0.05).max(0.05);
        (10f64.powf(l - pad), 10f64.powf(h + pad))
    } else {
        let span = hi - lo;
        let pad = if span > 0.0 { span * 0.05 } else { lo.abs().max(1.0) * 0.05 };
        (lo - pad, hi + pad)
    }
}

/// The corner of the plot whose quarter (in axis coordinates) holds the fewest data points: where the legend
/// covers the least data.
fn legend_corner(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64), log_x: bool, log_y: bool) -> SeriesLabelPosition {
    let unit = |v: f64, (lo, hi): (f64, f64), log: bool| {
        if log { (v.ln() - lo.ln()) / (hi.ln() - lo.ln()) } else { (v - lo) / (hi - lo) }
    };
    let mut count = [0usize; 4]; // upper right, upper left, lower right, lower left
    for &(px, py) in points {
        let (u, v) = (unit(px, x, log_x), unit(py, y, log_y));
        let right = u >= 0.5;
        let upper = v >= 0.5;
        count[match (upper, right) {
            (true, true) => 0,
            (true, false) => 1,
            (false, true) => 2,
            (false, false) => 3,
        }] += 1;
    }
    let best = (0..4).min_by_key(|&k| count[k]).unwrap_or(0);
    [
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft,
    ][best]
        .clone()
}

/// Dispatch on the four linear/log axis combinations.
fn render<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &Chart,
    series: &[(&Series, Vec<(f64, f64)>)],
    x: (f64, f64),
    y: (f64, f64),
    corner: SeriesLabelPosition,
) -> std::result::Result<(), String> {
    match (chart.log_x, chart.log_y) {
        (false, false) => draw(root, chart, series, x.0..x.1, y.0..y.1, corner),
        (true, false) => draw(root, chart, series, (x.0..x.1).log_scale(), y.0..y.1, corner),
        (false, true) => draw(root, chart, series, x.0..x.1, (y.0..y.1).log_scale(), corner),
        (true, true) => draw(root, chart, series, (x.0..x.1).log_scale(), (y.0..y.1).log_scale(), corner),
    }
}

fn draw<DB, X, Y>(
    root: &DrawingArea<DB, Shift>,
    chart: &Chart,
    series: &[(&Series, Vec<(f64, f64)>)],
    x: X,
    y: Y,
    corner: SeriesLabelPosition,
) -> std::result::Result<(), String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(fail)?;
    let mut ctx = ChartBuilder::on(root)
        .caption(&chart.title, (FAMILY, 26))
        .margin(16)
        .x_label_area_size(54)
        .y_label_area_size(84)
        .build_cartesian_2d(x, y)
        .map_err(fail)?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style((FAMILY, 16))
        .axis_desc_style((FAMILY, 20))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(fail)?;
    // Colours follow the series that are not error bars; bars take the colour of the series before them.
    let mut k: usize = 0;
    for (s, points) in series.iter() {
        let color = PALETTE[(if s.style == Style::Bars { k.saturating_sub(1) } else { k }) % PALETTE.len()].to_rgba();
        let shape = ShapeStyle { color, filled: true, stroke_width: 2 };
        let anno = match s.style {
            Style::Bars => {
                for pair in points.chunks_exact(2) {
                    ctx.draw_series(LineSeries::new(pair.iter().copied(), ShapeStyle { stroke_width: 1, ..shape }))
                        .map_err(fail)?;
                }
                continue;
            }
            Style::Line => ctx.draw_series(LineSeries::new(points.iter().copied(), shape)).map_err(fail)?,
            Style::Dashed => {
                ctx.draw_series(DashedLineSeries::new(points.iter().copied(), 10, 6, shape)).map_err(fail)?
            }
            Style::Points => ctx
                .draw_series(points.iter().map(|&p| Circle::new(p, 4, ShapeStyle { stroke_width: 1, ..shape })))
                .map_err(fail)?,
        };
        k += 1;
        if !s.label.is_empty() {
            let style = s.style;
            anno.label(s.label.clone()).legend(move |(lx, ly)| match style {
                Style::Points => Circle::new((lx + 10, ly), 4, shape).into_dyn(),
                _ => PathElement::new(vec![(lx, ly), (lx + 20, ly)], shape).into_dyn(),
            });
        }
    }
    if series.iter().any(|(s, _)| !s.label.is_empty()) {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FAMILY, 16))
            .position(corner)
            .draw()
            .map_err(fail)?;
    }
    Ok(())
}

/// Tick labels: plain decimals for moderate magnitudes, scientific notation otherwise.
fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".to_string()
    } else if (1e-3..1e4).contains(&a) {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    } else {
        format!("{v:.1e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_svg_and_png_and_rejects_empty_charts() {
        let dir = std::env::temp_dir().join(format!("enskog-plot-{}", std::process::id()));
        let chart = Chart {
            title: "test χ₁ ξ* λ".into(),
            x_label: "ξ*".into(),
            y_label: "χ₁".into(),
            log_x: true,
            log_y: false,
            series: vec![
                Series { label: "line".into(), points: vec![(0.1, 1.0), (1.0, 2.0), (10.0, 1.5)], style: Style::Line },
                Series { label: "dashed".into(), points: vec![(0.1, 0.5), (10.0, 1.0)], style: Style::Dashed },
                Series { label: "points".into(), points: vec![(0.5, 1.2), (-1.0, 3.0)], style: Style::Points },
            ],
        };
        let files = write_chart(&chart, &dir.join("sub").join("chart")).unwrap();
        assert_eq!(files.len(), 2);
        for f in &files {
            assert!(std::fs::metadata(f).unwrap().len() > 1000, "{} is too small", f.display());
        }
        let png = std::fs::read(&files[1]).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let empty = Chart { series: vec![], ..chart };
        assert!(matches!(write_chart(&empty, &dir.join("empty")), Err(Error::InvalidField { .. })));
        std::fs::remove_dir_all(&dir).ok();
    }
}
