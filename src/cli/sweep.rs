//! `enskog sweep`: steady-state theory lines against one parameter (Figs. 3-5 of the paper).

use std::path::PathBuf;

use clap::Args;
use enskog::report;
use enskog::steady::Approximation;
use enskog::sweep::{self, Parameter};

use super::{load_scene, print};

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
    /// maxwellian | sonine | sonine-nonlinear | sonine2 | sonine-n (with --order K) | printed.
    #[arg(long, default_value = "sonine")]
    pub approximation: Approximation,
    /// The Sonine order K of `--approximation sonine-n` (an integer in 2..=8; default 6).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub order: Option<String>,
    /// Print a JSON list of points instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write T1/T2 and lambda_i against the parameter as SVG and PNG into this folder.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

pub fn run(args: &SweepArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let values = sweep::values(args.from, args.to, args.points, args.log)
        .map_err(|e| super::flag_names(e, &[("from/to", "--from/--to"), ("points", "--points"), ("log", "--log")]))?;
    let order = super::steady::parse_order(args.order.as_deref())?;
    let points = sweep::run_order(&scene, args.parameter, &values, args.approximation, order)
        .map_err(|e| super::flag_names(e, &[("order", "--order")]))?;
    if let Some(dir) = &args.plot {
        for path in report::sweep::figures(args.parameter, args.approximation, args.log, &points, dir)? {
            eprintln!("wrote {}", path.display());
        }
    }
    if args.json {
        print(&report::json(&points)?);
    } else {
        print(&report::sweep::text(args.parameter, args.approximation, &points));
    }
    Ok(())
}
