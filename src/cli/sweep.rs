//! `enskog sweep`: steady-state theory lines against one parameter (Figs. 3-5 of the paper).

use std::path::PathBuf;

use clap::Args;
use enskog::steady::Approximation;
use enskog::sweep::{self, Parameter, SweepPoint};

use super::load_scene;

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// mass-ratio (m1/m2, case I) | size-ratio (sigma1/sigma2, case II) | composition (phi1/phi2, case III) |
    /// volume-fraction | alpha.
    #[arg(long)]
    pub parameter: Parameter,
    /// First value.
    #[arg(long)]
    pub from: f64,
    /// Last value.
    #[arg(long)]
    pub to: f64,
    /// Number of values (both ends included).
    #[arg(long, default_value_t = 41)]
    pub points: usize,
    /// Log-spaced values.
    #[arg(long)]
    pub log: bool,
    /// maxwellian | sonine | printed.
    #[arg(long, default_value = "sonine")]
    pub approximation: Approximation,
    /// Print a JSON list of points instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write T1/T2 and lambda_i against the parameter as SVG and PNG into this folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(args: &SweepArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let values = sweep::values(args.from, args.to, args.points, args.log)?;
    let points = sweep::run(&scene, args.parameter, &values, args.approximation)?;
    if let Some(dir) = &args.plot {
        plot(dir, args, &points)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&points).expect("plain JSON"));
        return Ok(());
    }
    let label = args.parameter.label();
    println!("enskog sweep: steady state against {label} ({:?} approximation)\n", args.approximation);
    println!("{label:>14} {:>14} {:>14} {:>14} {:>14} {:>14}", "T1/T2", "lambda1", "lambda2", "xi*", "T/T0");
    let f = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |x| format!("{x:.8}"));
    for p in &points {
        match &p.error {
            None => println!(
                "{:>14.6e} {:>14} {:>14} {:>14} {:>14} {:>14}",
                p.value,
                f(p.temperature_ratio),
                f(p.lambda1),
                f(p.lambda2),
                f(p.xi_star),
                f(p.temperature)
            ),
            Some(e) => println!("{:>14.6e}   no solution: {e}", p.value),
        }
    }
    Ok(())
}

#[cfg(feature = "plot")]
fn plot(dir: &std::path::Path, args: &SweepArgs, points: &[SweepPoint]) -> enskog::Result<()> {
    use enskog::plot::{Chart, Series, Style, write_chart};
    let series = |label: &str, get: fn(&SweepPoint) -> Option<f64>| Series {
        label: label.to_string(),
        points: points.iter().filter_map(|p| get(p).map(|y| (p.value, y))).collect(),
        style: Style::Line,
    };
    let x = args.parameter.label().to_string();
    let stem = format!("sweep-{}", serde_json::to_value(args.parameter).unwrap().as_str().unwrap_or("parameter"));
    let charts = [
        (
            format!("{stem}-temperature-ratio"),
            Chart {
                title: format!("T1/T2 against {x} (Enskog, {:?})", args.approximation),
                x_label: x.clone(),
                y_label: "T1/T2".into(),
                log_x: args.log,
                log_y: false,
                series: vec![series("T1/T2", |p| p.temperature_ratio)],
            },
        ),
        (
            format!("{stem}-cumulants"),
            Chart {
                title: format!("cumulants against {x} (Enskog, {:?})", args.approximation),
                x_label: x,
                y_label: "lambda_i".into(),
                log_x: args.log,
                log_y: false,
                series: vec![series("lambda1", |p| p.lambda1), series("lambda2", |p| p.lambda2)],
            },
        ),
    ];
    for (name, chart) in charts {
        for path in write_chart(&chart, &dir.join(name))? {
            eprintln!("wrote {}", path.display());
        }
    }
    Ok(())
}

#[cfg(not(feature = "plot"))]
fn plot(_: &std::path::Path, _: &SweepArgs, _: &[SweepPoint]) -> enskog::Result<()> {
    Err(enskog::Error::Unsupported("--plot needs the `plot` feature".into()))
}
