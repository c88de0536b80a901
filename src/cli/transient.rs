//! `enskog transient`: the approach to the steady state (Figs. 1–2 of the paper), times in t0.

use std::path::PathBuf;

use clap::Args;
use enskog::Error;
use enskog::report;
use enskog::steady::Approximation;
use enskog::transient::{self, Initial, Integrator, Options};

use super::{flag_names, load_scene, print};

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
    pub method: Integrator,
    /// Collision moments: sonine (the paper, linear in lambda) | maxwellian | sonine-nonlinear | sonine2 (adds
    /// a3_1, a3_2, zero at t = 0).
    #[arg(long, default_value = "sonine")]
    pub approximation: Approximation,
    /// The Sonine order K of `--approximation sonine-n` (an integer in 2..=8; default 6); a_3..a_K start at 0.
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub order: Option<String>,
    /// Relative tolerance of the integrator (on ln T, ln(T1/T2), lambda1, lambda2).
    #[arg(long, default_value_t = 1e-10)]
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    #[arg(long, default_value_t = 1e-12)]
    pub atol: f64,
    /// Print the samples as a JSON list of {t, temperature, xi_star, chi1, lambda1, lambda2} (and a3 with sonine2).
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
    let model = super::model_of(&scene)?;
    let initial = Initial {
        temperature: args.initial_temperature,
        chi1: args.initial_chi1,
        lambda: [args.initial_lambda1, args.initial_lambda2],
    };
    initial.validate(&model).map_err(|e| flag_names(e, FLAGS))?;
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
    let order = super::steady::parse_order(args.order.as_deref())?;
    let options = Options { method: args.method, rtol: args.rtol, atol: args.atol, ..Options::default() };
    let times = transient::log_times(until, args.samples, DECADES);
    let path = transient::run_order(&model, args.approximation, order, &initial, &times, &options)
        .map_err(|e| flag_names(e, FLAGS))?;
    if let Some(dir) = &args.plot {
        let dense_times = transient::log_times(until, PLOT_SAMPLES, DECADES);
        let dense = transient::run_order(&model, args.approximation, order, &initial, &dense_times, &options)?;
        for f in report::transient::figures(&dense, model.bath.is_some(), dir)? {
            eprintln!("wrote {}", f.display());
        }
    }
    if args.json {
        print(&report::json(&path.samples)?);
    } else {
        let scene = report::scene_label(args.scene.as_deref());
        print(&report::transient::text(&model, &initial, until, &options, &path, &scene));
    }
    Ok(())
}

/// The command-line flags of the library's field names.
const FLAGS: &[(&str, &str)] = &[
    ("initial.temperature", "--initial-temperature"),
    ("initial.chi1", "--initial-chi1"),
    ("initial.lambda1", "--initial-lambda1"),
    ("initial.lambda2", "--initial-lambda2"),
    ("rtol", "--rtol"),
    ("atol", "--atol"),
    ("until", "--until"),
    ("approximation", "--approximation"),
    ("order", "--order"),
];
