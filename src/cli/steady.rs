//! `enskog steady`.

use std::path::PathBuf;

use clap::Args;
use enskog::steady::{self, Approximation};

use super::{load_scene, opt};

#[derive(Debug, Args, Default)]
pub struct SteadyArgs {
    /// Scene file (TOML); the embedded default scene (Fig. 1) when omitted.
    pub scene: Option<PathBuf>,
    /// maxwellian | sonine | printed (the paper's printed equations, for comparison).
    #[arg(long, default_value = "sonine")]
    pub approximation: Option<Approximation>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &SteadyArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = scene.to_model()?;
    let approximation = args.approximation.unwrap_or(Approximation::Sonine);
    let s = steady::solve(&model, approximation)?;
    if args.json {
        let value = serde_json::json!({
            "approximation": s.approximation,
            "temperature_ratio": s.temperature_ratio,
            "chi1": s.chi[0],
            "chi2": s.chi[1],
            "lambda1": s.lambda[0],
            "lambda2": s.lambda[1],
            "xi_star": s.xi_star,
            "omega_star": s.omega_star,
            "temperature": s.temperature,
            "partial_temperatures": s.temperature.map(|t| [s.chi[0] * t, s.chi[1] * t]),
            "zeta1": s.zeta[0],
            "zeta2": s.zeta[1],
            "cooling_rate": s.cooling_rate,
            "iterations": s.iterations,
            "evaluations": s.evaluations,
            "residual": s.residual,
        });
        println!("{}", serde_json::to_string_pretty(&value).expect("plain JSON"));
        return Ok(());
    }
    let source = args
        .scene
        .as_ref()
        .map_or("embedded default scene (Fig. 1 of Khalil & Garzo 2014)".to_string(), |p| p.display().to_string());
    let m = &model.mixture;
    let kind = if model.bath.is_some() { "driven steady state" } else { "homogeneous cooling state (no bath)" };
    println!("enskog steady: {kind}, {:?} approximation", approximation);
    println!("scene: {source}");
    println!(
        "  d = {}, phi = {}, m1/m2 = {}, sigma1/sigma2 = {}, x1 = {:.6}, alpha = [{}, {}, {}], g = [{:.6}, {:.6}, {:.6}]",
        m.dimension,
        m.volume_fraction,
        m.mass(0) / m.mass(1),
        m.diameter(0) / m.diameter(1),
        m.mole_fraction[0],
        m.alpha[0][0],
        m.alpha[1][1],
        m.alpha[0][1],
        model.contact[0][0],
        model.contact[1][1],
        model.contact[0][1]
    );
    println!();
    println!("  T1/T2        {:.10}", s.temperature_ratio);
    println!("  chi1, chi2   {:.10}, {:.10}", s.chi[0], s.chi[1]);
    println!("  lambda1      {:.10}", s.lambda[0]);
    println!("  lambda2      {:.10}", s.lambda[1]);
    println!("  xi*          {}", opt(s.xi_star));
    println!("  omega*       {}", opt(s.omega_star));
    println!("  T / T0       {}", opt(s.temperature));
    println!("  zeta1*, zeta2*  {:.10}, {:.10}", s.zeta[0], s.zeta[1]);
    println!();
    println!(
        "  solver: Newton with num-dual Jacobian, {} iterations, {} evaluations, residual {:.2e}",
        s.iterations, s.evaluations, s.residual
    );
    Ok(())
}
