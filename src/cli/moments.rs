//! `enskog moments`: the collision moments ζ_i* (eq. zetaired), Σ_i (eq. 29) and the twelve Appendix
//! coefficients (eqs. 31, 31.1) at a state (χ_1, λ_1, λ_2), by the closed forms, Monte Carlo,
//! quasi-Monte Carlo or exact evaluation.

use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, ValueEnum};
use enskog::moments::Variant;
use enskog::moments::source::{Closed, MomentSource};
use enskog::report::{self, moments::MomentsRecord};
use enskog::state_point::StatePoint;

use super::{flag_names, load_scene, print};

/// How the collision integrals are evaluated (`--method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MomentMethod {
    /// Appendix A closed forms (linear in λ), audited form.
    Closed,
    /// Monte Carlo quadrature (full first-Sonine moments, not linearised).
    Mc,
    /// Randomised quasi-Monte Carlo (Owen-scrambled Sobol).
    Qmc,
    /// Exact rational evaluation.
    Exact,
}

#[derive(Debug, Args)]
pub struct MomentsArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// Temperature ratio χ_1 = T_1/T, in (0, 1/x_1).
    #[arg(long)]
    pub chi1: f64,
    /// Fourth cumulant λ_1 (eq. 26).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lambda1: f64,
    /// Fourth cumulant λ_2 (eq. 26).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub lambda2: f64,
    /// closed | mc | qmc | exact.
    #[arg(long, value_enum, default_value = "closed")]
    pub method: MomentMethod,
    /// Collision samples per pair (11, 22, 12) for mc and qmc (at least 4096).
    #[arg(long, default_value_t = 1 << 20)]
    pub samples: u64,
    /// Seed of the random streams and scrambles.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sampling variant for mc and qmc.
    #[arg(long, value_enum, default_value = "antithetic")]
    pub variant: Variant,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// The library's field names as flags.
const FLAGS: &[(&str, &str)] =
    &[("chi1", "--chi1"), ("lambda1", "--lambda1"), ("lambda2", "--lambda2"), ("samples", "--samples")];

pub fn run(args: &MomentsArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = super::model_of(&scene)?;
    let p = model.collision_parameters();
    let state = StatePoint::new(&p, args.chi1, [args.lambda1, args.lambda2]).map_err(|e| flag_names(e, FLAGS))?;
    let source = source(args)?;
    let start = Instant::now();
    let estimate = source.estimate(&p, &state).map_err(|e| flag_names(e, FLAGS))?;
    let seconds = start.elapsed().as_secs_f64();
    for w in &estimate.warnings {
        eprintln!("warning: {w}");
    }
    if args.json {
        print(&report::json(&MomentsRecord::new(&estimate, seconds))?);
    } else {
        print(&report::moments::text(&estimate, seconds));
    }
    Ok(())
}

/// The source the flags select.
fn source(args: &MomentsArgs) -> enskog::Result<Box<dyn MomentSource>> {
    Ok(match args.method {
        MomentMethod::Closed => Box::new(Closed),
        MomentMethod::Mc | MomentMethod::Qmc => quadrature(args)?,
        MomentMethod::Exact => exact()?,
    })
}

#[cfg(feature = "exact")]
fn exact() -> enskog::Result<Box<dyn MomentSource>> {
    Ok(Box::new(enskog::moments::source::Exact))
}

#[cfg(not(feature = "exact"))]
fn exact() -> enskog::Result<Box<dyn MomentSource>> {
    Err(enskog::Error::Unsupported("exact evaluation is not built in".into()))
}

#[cfg(feature = "quadrature")]
fn quadrature(args: &MomentsArgs) -> enskog::Result<Box<dyn MomentSource>> {
    use enskog::moments::monte_carlo;
    use enskog::moments::qmc;
    use enskog::moments::source::{MonteCarlo, Qmc};
    let variant = args.variant;
    Ok(if args.method == MomentMethod::Mc {
        Box::new(MonteCarlo(monte_carlo::Config { samples: args.samples, seed: args.seed, variant }))
    } else {
        Box::new(Qmc(qmc::Config { samples: args.samples, randomisations: None, seed: args.seed, variant }))
    })
}

#[cfg(not(feature = "quadrature"))]
fn quadrature(_: &MomentsArgs) -> enskog::Result<Box<dyn MomentSource>> {
    Err(enskog::Error::Unsupported("quadrature is not built in (enable the `quadrature` feature)".into()))
}
