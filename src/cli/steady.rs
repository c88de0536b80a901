//! `enskog steady`.

use std::path::PathBuf;

use clap::Args;
use enskog::report::{self, steady::SteadyRecord};
use enskog::steady::{self, Approximation};

use super::{load_scene, print};

#[derive(Debug, Args, Default)]
pub struct SteadyArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// maxwellian | sonine (the paper, linear in lambda) | sonine-nonlinear | sonine2 (second Sonine, adds a3_i) |
    /// printed (the paper's printed equations, for comparison).
    #[arg(long, default_value = "sonine")]
    pub approximation: Option<Approximation>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &SteadyArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = super::model_of(&scene)?;
    let s = steady::solve(&model, args.approximation.unwrap_or(Approximation::Sonine))?;
    if args.json {
        print(&report::json(&SteadyRecord::from(&s))?);
    } else {
        print(&report::steady::text(&model, &s, &report::scene_label(args.scene.as_deref())));
    }
    Ok(())
}
