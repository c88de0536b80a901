//! `enskog moments`: the collision moments ζ_i* (eq. zetaired), Σ_i (eq. 29) and the twelve Appendix
//! coefficients (eqs. 31, 31.1) at a state (χ_1, λ_1, λ_2), by the closed forms, Monte Carlo,
//! quasi-Monte Carlo or exact evaluation.

use std::path::PathBuf;
use std::time::Instant;

use clap::{Args, ValueEnum};
use enskog::Error;
use enskog::model::CollisionParameters;
use enskog::moments::{COEFFICIENT_NAMES, Form, closed};

use super::load_scene;

/// How the collision integrals are evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Appendix A closed forms (linear in λ), audited form.
    Closed,
    /// Monte Carlo quadrature (full first-Sonine moments, not linearised).
    Mc,
    /// Randomised quasi-Monte Carlo (Owen-scrambled Sobol).
    Qmc,
    /// Exact rational evaluation.
    Exact,
}

/// Sampling variant of the quadrature methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantArg {
    /// c1, c2 Maxwellian, σ̂ sampled on the hemisphere.
    Plain,
    /// σ̂-integral analytic.
    Hemisphere,
    /// σ̂ analytic + importance sampling of the relative speed.
    Importance,
    /// As importance, with antithetic centre-of-mass deviates.
    Antithetic,
    /// As antithetic, with control variates fitted on a pilot run.
    Control,
    /// As antithetic, with a widened proposal (best for the lambda-coefficients).
    Widened,
}

/// Fewest collision samples per pair for `mc` and `qmc`.
pub const MIN_SAMPLES: u64 = 4096;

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
    pub method: Method,
    /// Collision samples per pair (11, 22, 12) for mc and qmc (at least 4096).
    #[arg(long, default_value_t = 1 << 20)]
    pub samples: u64,
    /// Seed of the random streams and scrambles.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Sampling variant for mc and qmc.
    #[arg(long, value_enum, default_value = "antithetic")]
    pub variant: VariantArg,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Value and standard error (0 for closed and exact).
#[derive(Debug, Clone, Copy)]
struct Pm {
    value: f64,
    error: f64,
}

/// What every method delivers.
struct Outcome {
    coefficients: Vec<(&'static str, Pm)>,
    zeta: [Pm; 2],
    sigma: [Pm; 2],
    note: String,
    warnings: Vec<String>,
}

/// Check the flags; errors name the flag.
fn validate(p: &CollisionParameters, args: &MomentsArgs) -> enskog::Result<()> {
    let upper = 1.0 / p.x[0];
    if !(args.chi1.is_finite() && args.chi1 > 0.0 && args.chi1 < upper) {
        return Err(Error::field(
            "--chi1",
            format!("must be finite and in (0, 1/x1) = (0, {upper}), got {}", args.chi1),
        ));
    }
    for (name, l) in [("--lambda1", args.lambda1), ("--lambda2", args.lambda2)] {
        if !l.is_finite() {
            return Err(Error::field(name, format!("must be finite, got {l}")));
        }
    }
    if matches!(args.method, Method::Mc | Method::Qmc) && args.samples < MIN_SAMPLES {
        return Err(Error::field(
            "--samples",
            format!("must be at least {MIN_SAMPLES} per pair, got {}", args.samples),
        ));
    }
    Ok(())
}

pub fn run(args: &MomentsArgs) -> enskog::Result<()> {
    let scene = load_scene(args.scene.as_ref())?;
    let model = scene.to_model()?;
    let p = model.collision_parameters();
    validate(&p, args)?;
    let lambda = [args.lambda1, args.lambda2];
    let start = Instant::now();
    let outcome = match args.method {
        Method::Closed => {
            let c = closed::coefficients(&p, args.chi1, Form::Audited);
            let exact = |value: f64| Pm { value, error: 0.0 };
            Outcome {
                coefficients: COEFFICIENT_NAMES.iter().copied().zip(c.values().map(exact)).collect(),
                zeta: [exact(c.zeta(0, lambda)), exact(c.zeta(1, lambda))],
                sigma: [exact(c.sigma(0, lambda)), exact(c.sigma(1, lambda))],
                note: "Appendix A closed forms (audited); moments linear in lambda (eqs. 31, 31.1)".into(),
                warnings: Vec::new(),
            }
        }
        Method::Mc | Method::Qmc => quadrature(&p, args, lambda)?,
        Method::Exact => exact(&p, args.chi1, lambda)?,
    };
    let seconds = start.elapsed().as_secs_f64();
    for w in &outcome.warnings {
        eprintln!("warning: {w}");
    }
    if args.json {
        let pm = |e: &Pm| serde_json::json!({"value": e.value, "error": e.error});
        let coefficients: serde_json::Map<String, serde_json::Value> =
            outcome.coefficients.iter().map(|(n, e)| (n.to_string(), pm(e))).collect();
        let value = serde_json::json!({
            "coefficients": coefficients,
            "zeta1": pm(&outcome.zeta[0]),
            "zeta2": pm(&outcome.zeta[1]),
            "Sigma1": pm(&outcome.sigma[0]),
            "Sigma2": pm(&outcome.sigma[1]),
            "seconds": seconds,
            "method": format!("{:?}", args.method).to_lowercase(),
            "warnings": outcome.warnings,
        });
        println!("{}", serde_json::to_string_pretty(&value).expect("plain JSON"));
        return Ok(());
    }
    println!("enskog moments: chi1 = {}, lambda1 = {}, lambda2 = {}", args.chi1, lambda[0], lambda[1]);
    println!("method: {}", outcome.note);
    println!();
    println!("  {:<10} {:>22} {:>12}", "", "value", "std. error");
    for (name, e) in &outcome.coefficients {
        println!("  {name:<10} {:>22.15e} {:>12.3e}", e.value, e.error);
    }
    println!();
    for (name, e) in [
        ("zeta1*", &outcome.zeta[0]),
        ("zeta2*", &outcome.zeta[1]),
        ("Sigma1", &outcome.sigma[0]),
        ("Sigma2", &outcome.sigma[1]),
    ] {
        println!("  {name:<10} {:>22.15e} {:>12.3e}", e.value, e.error);
    }
    println!();
    println!("  seconds    {seconds:.3}");
    if !outcome.warnings.is_empty() {
        println!("  WARNING: {} error bar(s) flagged unreliable (see stderr)", outcome.warnings.len());
    }
    Ok(())
}

/// The exact engine (`enskog::moments::exact`): coefficients and full first-Sonine moments, error 0.
#[cfg(feature = "exact")]
fn exact(p: &CollisionParameters, chi1: f64, lambda: [f64; 2]) -> enskog::Result<Outcome> {
    use enskog::moments::exact;
    let c = exact::try_coefficients(p, chi1)?;
    let m = exact::try_moments(p, chi1, lambda)?;
    let exact = |value: f64| Pm { value, error: 0.0 };
    Ok(Outcome {
        coefficients: COEFFICIENT_NAMES.iter().copied().zip(c.values().map(exact)).collect(),
        zeta: m.zeta.map(exact),
        sigma: m.sigma.map(exact),
        note: "exact evaluation of the collision integrals (enskog::moments::exact); full first-Sonine moments \
               (not linearised)"
            .into(),
        warnings: Vec::new(),
    })
}

#[cfg(not(feature = "exact"))]
fn exact(_: &CollisionParameters, _: f64, _: [f64; 2]) -> enskog::Result<Outcome> {
    Err(Error::Unsupported("exact evaluation is not built in".into()))
}

#[cfg(feature = "quadrature")]
fn quadrature(p: &CollisionParameters, args: &MomentsArgs, lambda: [f64; 2]) -> enskog::Result<Outcome> {
    use enskog::moments::monte_carlo::{self, Estimate, Variant};
    use enskog::moments::qmc;
    let variant = match args.variant {
        VariantArg::Plain => Variant::Plain,
        VariantArg::Hemisphere => Variant::Hemisphere,
        VariantArg::Importance => Variant::Importance,
        VariantArg::Antithetic => Variant::Antithetic,
        VariantArg::Control => Variant::Control,
        VariantArg::Widened => Variant::Widened,
    };
    let r = if args.method == Method::Mc {
        monte_carlo::estimate(
            p,
            args.chi1,
            lambda,
            &monte_carlo::Config { samples: args.samples, seed: args.seed, variant },
        )?
    } else {
        qmc::estimate(
            p,
            args.chi1,
            lambda,
            &qmc::Config { samples: args.samples, randomisations: None, seed: args.seed, variant },
        )?
    };
    let pm = |e: &Estimate| Pm { value: e.value, error: e.error };
    let dof = r.degrees_of_freedom.map_or("normal".to_string(), |k| format!("Student t, {k} dof"));
    Ok(Outcome {
        coefficients: r.named_coefficients().iter().map(|(n, e)| (*n, pm(e))).collect(),
        zeta: [pm(&r.zeta[0]), pm(&r.zeta[1])],
        sigma: [pm(&r.sigma[0]), pm(&r.sigma[1])],
        note: format!(
            "{} ({} variant), {} collision samples per pair, seed {}; full first-Sonine moments (not linearised); error bars: {dof}",
            r.method,
            variant.name(),
            r.samples_per_pair,
            args.seed
        ),
        warnings: r.warnings.clone(),
    })
}

#[cfg(not(feature = "quadrature"))]
fn quadrature(_: &CollisionParameters, _: &MomentsArgs, _: [f64; 2]) -> enskog::Result<Outcome> {
    Err(Error::Unsupported("quadrature is not built in (enable the `quadrature` feature)".into()))
}
