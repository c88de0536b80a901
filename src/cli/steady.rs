//! `enskog steady`.

use std::path::PathBuf;

use clap::Args;
use enskog::Error;
use enskog::newton::NewtonOptions;
use enskog::report::{self, steady::SteadyJson};
use enskog::steady::{self, Approximation};

use super::{flag_names, load_scene, print};

#[derive(Debug, Args, Default)]
pub struct SteadyArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// maxwellian | sonine (the paper, linear in lambda) | sonine-nonlinear | sonine2 (second Sonine, adds a3_i) |
    /// sonine-n (the Sonine series to order --order K) | printed (the paper's printed equations, for comparison).
    #[arg(long, default_value = "sonine")]
    pub approximation: Option<Approximation>,
    /// The Sonine order K of `--approximation sonine-n` (an integer in 2..=8; default 6).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub order: Option<String>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// `--order K` as an integer (`Error::field("--order", ..)` for anything else); its range is checked where it
/// is used (`steady::solve_order`, mapped to `--order`).
pub fn parse_order(order: Option<&str>) -> enskog::Result<Option<usize>> {
    order
        .map(|text| {
            text.trim().parse::<usize>().map_err(|_| {
                Error::field(
                    "--order",
                    format!("must be an integer in 2..={} (the Sonine order K), got {text:?}", steady::MAX_ORDER),
                )
            })
        })
        .transpose()
}

pub fn run(args: &SteadyArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = super::model_of(&scene)?;
    let order = parse_order(args.order.as_deref())?;
    let approximation = args.approximation.unwrap_or(Approximation::Sonine);
    let s = steady::solve_order(&model, approximation, order, &NewtonOptions::default())
        .map_err(|e| flag_names(e, &[("order", "--order")]))?;
    if args.json {
        print(&report::json(&SteadyJson::from(&s))?)
    } else {
        print(&report::steady::text(&model, &s, &report::scene_label(args.scene.as_deref())));
        if let Some(a) = &s.sonine_coefficients {
            let row = |v: &[f64]| v.iter().map(|x| format!("{x:.6e}")).collect::<Vec<_>>().join(", ");
            print(&format!(
                "Sonine series, order K = {}: a_2..a_K of species 1 = [{}]\n                              species 2 = [{}]",
                s.order.unwrap_or(0),
                row(&a[0]),
                row(&a[1])
            ));
        }
    }
    Ok(())
}
