//! `enskog transient`: the approach to the steady state (Figs. 1–2 of the paper), times in t0.

use std::path::PathBuf;

use clap::Args;
use enskog::Error;
use enskog::transient::{self, Initial, Method, Options, Path};

use super::load_scene;

#[derive(Debug, Args)]
pub struct TransientArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// T(0) in T0.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub initial_temperature: f64,
    /// chi1(0) = T1/T at t = 0, in (0, 1/x1).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub initial_chi1: f64,
    /// lambda1(0), the fourth cumulant of species 1 (eq. 26).
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub initial_lambda1: f64,
    /// lambda2(0).
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub initial_lambda2: f64,
    /// End time in t0 = sigma0 sqrt(m0/(2 T0)); default: 40 e-folds of the slowest mode at the steady state
    /// (without a bath: far into Haff's law).
    #[arg(long, allow_negative_numbers = true)]
    pub until: Option<f64>,
    /// Number of sample times: t = 0, then log-spaced over 6 decades up to --until.
    #[arg(long, default_value_t = 25)]
    pub samples: usize,
    /// radau5 (default, stiff) | bdf (stiff, second method) | dop853 (explicit, non-stiff scenes only).
    #[arg(long, default_value = "radau5")]
    pub method: Method,
    /// Relative tolerance of the integrator (on ln T, ln(T1/T2), lambda1, lambda2).
    #[arg(long, default_value_t = 1e-10)]
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    #[arg(long, default_value_t = 1e-12)]
    pub atol: f64,
    /// Print the samples as a JSON list of {t, temperature, xi_star, chi1, lambda1, lambda2}.
    #[arg(long)]
    pub json: bool,
    /// Write Fig. 1 (chi1, lambda1, lambda2 vs xi*) and Fig. 2 (T/T0 vs t/t0) as SVG and PNG into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

/// Decades spanned by the log-spaced samples.
const DECADES: f64 = 6.0;
/// Samples of the plotted path.
const PLOT_SAMPLES: usize = 400;

pub fn run(args: &TransientArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = scene.to_model()?;
    let initial = Initial {
        temperature: args.initial_temperature,
        chi1: args.initial_chi1,
        lambda: [args.initial_lambda1, args.initial_lambda2],
    };
    // Name the command-line flags in errors.
    initial.validate(&model).map_err(rename_fields)?;
    if args.samples < 2 {
        return Err(Error::field("--samples", format!("must be >= 2, got {}", args.samples)));
    }
    let until = match args.until {
        Some(u) if !(u.is_finite() && u > 0.0) => {
            return Err(Error::field("--until", format!("must be a finite number > 0, got {u}")));
        }
        Some(u) => u,
        None => transient::default_until(&model, &initial)?,
    };
    let options = Options { method: args.method, rtol: args.rtol, atol: args.atol, ..Options::default() };
    let path = transient::run(&model, &initial, &transient::log_times(until, args.samples, DECADES), &options)
        .map_err(rename_fields)?;
    if let Some(dir) = &args.plot {
        let dense = transient::run(&model, &initial, &transient::log_times(until, PLOT_SAMPLES, DECADES), &options)?;
        let files = plots::write(&dense, model.bath.is_some(), dir)?;
        for f in files {
            eprintln!("wrote {}", f.display());
        }
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&path.samples).expect("plain JSON"));
        return Ok(());
    }
    print_table(args, &model, until, &path);
    Ok(())
}

fn rename_fields(e: Error) -> Error {
    match e {
        Error::InvalidField { field, reason } => {
            let flag = match field.as_str() {
                "initial.temperature" => "--initial-temperature",
                "initial.chi1" => "--initial-chi1",
                "initial.lambda1" => "--initial-lambda1",
                "initial.lambda2" => "--initial-lambda2",
                "rtol" => "--rtol",
                "atol" => "--atol",
                "until" => "--until",
                _ => return Error::InvalidField { field, reason },
            };
            Error::InvalidField { field: flag.to_string(), reason }
        }
        other => other,
    }
}

fn print_table(args: &TransientArgs, model: &enskog::model::Model, until: f64, path: &Path) {
    let source = args
        .scene
        .as_ref()
        .map_or("embedded default scene (Fig. 1 of Khalil & Garzo 2014)".to_string(), |p| p.display().to_string());
    let kind = if model.bath.is_some() { "driven, towards the steady state" } else { "undriven (HCS, Haff's law)" };
    println!("enskog transient: {kind}");
    println!("scene: {source}");
    println!(
        "start: T = {}, chi1 = {}, lambda1 = {}, lambda2 = {}; until t/t0 = {until:.6e}; time unit t0 = sigma0 sqrt(m0/(2 T0))",
        args.initial_temperature, args.initial_chi1, args.initial_lambda1, args.initial_lambda2
    );
    println!();
    println!("{:>14} {:>16} {:>14} {:>14} {:>14} {:>14}", "t/t0", "T/T0", "xi*", "chi1", "lambda1", "lambda2");
    for s in &path.samples {
        let xi = s.xi_star.map_or_else(|| "-".to_string(), |x| format!("{x:.8e}"));
        println!(
            "{:>14.6e} {:>16.10e} {:>14} {:>14.10} {:>14.10} {:>14.10}",
            s.t, s.temperature, xi, s.chi1, s.lambda1, s.lambda2
        );
    }
    let st = &path.statistics;
    println!();
    println!(
        "integrator: {:?}, rtol {:.1e}, atol {:.1e}: {} steps ({} rejected), {} RHS evaluations, {} Jacobian evaluations \
         (num-dual), {} LU decompositions, {} Newton iterations",
        st.method,
        args.rtol,
        args.atol,
        st.steps,
        st.rejected_steps,
        st.function_evaluations,
        st.jacobian_evaluations,
        st.lu_decompositions,
        st.newton_iterations
    );
}

#[cfg(feature = "plot")]
mod plots {
    use std::path::{Path as FsPath, PathBuf};

    use enskog::plot::{Chart, Series, Style, write_chart};
    use enskog::transient::Path;

    /// Fig. 1 (chi1, lambda1, lambda2 against xi*, or against t/t0 without a bath) and Fig. 2 (T/T0 vs t/t0).
    pub fn write(path: &Path, driven: bool, dir: &FsPath) -> enskog::Result<Vec<PathBuf>> {
        let late = || path.samples.iter().filter(|s| s.t > 0.0);
        let abscissa = |s: &enskog::transient::Sample| if driven { s.xi_star.unwrap_or(f64::NAN) } else { s.t };
        let series = |label: &str, f: fn(&enskog::transient::Sample) -> f64, samples: Vec<_>| Series {
            label: label.to_string(),
            points: samples.iter().map(|s| (abscissa(s), f(s))).collect(),
            style: Style::Dashed,
        };
        let all: Vec<_> = path.samples.clone();
        let x_label = if driven { "ξ*" } else { "t/t0" };
        let mut files = Vec::new();
        files.extend(write_chart(
            &Chart {
                title: format!("Fig. 1: temperature ratio χ1 against {x_label} (theory)"),
                x_label: x_label.to_string(),
                y_label: "χ1".to_string(),
                log_x: true,
                log_y: false,
                series: vec![series("χ1", |s| s.chi1, all.clone())],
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
                series: vec![series("λ1", |s| s.lambda1, all.clone()), series("λ2", |s| s.lambda2, all)],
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
                    points: late().map(|s| (s.t, s.temperature)).collect(),
                    style: Style::Line,
                }],
            },
            &dir.join("fig2-temperature"),
        )?);
        Ok(files)
    }
}

#[cfg(not(feature = "plot"))]
mod plots {
    use std::path::{Path as FsPath, PathBuf};

    pub fn write(_: &enskog::transient::Path, _: bool, _: &FsPath) -> enskog::Result<Vec<PathBuf>> {
        Err(enskog::Error::Unsupported("--plot needs the `plot` feature".to_string()))
    }
}
