//! The `enskog` command line. No physics here: parse arguments, load the scene, call the library, print.

mod cli;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Enskog kinetic theory of driven granular binary mixtures (Khalil & Garzó, J. Chem. Phys. 2014).
///
/// With no subcommand, solves the steady state of the embedded default scene (the paper's Fig. 1 mixture)
/// and prints a summary.
#[derive(Debug, Parser)]
#[command(name = "enskog", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Steady state (or homogeneous cooling state): T1/T2, chi1, lambda1, lambda2, xi*, omega*, T.
    Steady(cli::steady::SteadyArgs),
    /// Collision moments zeta_i*, Sigma_i and the twelve Appendix coefficients at (chi1, lambda1, lambda2).
    Moments(cli::moments::MomentsArgs),
    /// Time-dependent approach to the steady state (Figs. 1-2): T, xi*, chi1, lambda1, lambda2 against t/t0.
    #[cfg(feature = "ode")]
    Transient(cli::transient::TransientArgs),
    /// Steady state against one parameter: the theory lines of Figs. 3-5.
    Sweep(cli::sweep::SweepArgs),
    /// Audit the paper's algebra: run every check and print the verdict table.
    Audit(cli::audit::AuditArgs),
    /// Event-driven MD of the scene's `[md]` table, next to the steady-state theory.
    #[cfg(feature = "md")]
    Md(cli::md::MdArgs),
    /// Direct simulation Monte Carlo of the homogeneous kinetic equation (the scene's `[dsmc]` table), next to
    /// the theory.
    #[cfg(feature = "dsmc")]
    Dsmc(cli::dsmc::DsmcArgs),
    /// Figs. 1-5 of the paper end to end (theory, Maxwellian, DSMC, MD), point by point into --out.
    #[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
    Reproduce(cli::reproduce::ReproduceArgs),
    /// Merge the point files of `enskog reproduce` directories: CSV, JSON, tables and figures per figure.
    #[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
    Merge(cli::reproduce::MergeArgs),
    /// Print the default scene (a starting point for your own scene files).
    Scene,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match cli.command {
        None => cli::steady::run(&cli::steady::SteadyArgs::default()),
        Some(Command::Steady(args)) => cli::steady::run(&args),
        Some(Command::Moments(args)) => cli::moments::run(&args),
        #[cfg(feature = "ode")]
        Some(Command::Transient(args)) => cli::transient::run(&args),
        Some(Command::Sweep(args)) => cli::sweep::run(&args),
        Some(Command::Audit(args)) => cli::audit::run(&args),
        #[cfg(feature = "md")]
        Some(Command::Md(args)) => cli::md::run(&args),
        #[cfg(feature = "dsmc")]
        Some(Command::Dsmc(args)) => cli::dsmc::run(&args),
        #[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
        Some(Command::Reproduce(args)) => cli::reproduce::run(&args),
        #[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
        Some(Command::Merge(args)) => cli::reproduce::merge(&args),
        Some(Command::Scene) => {
            cli::print(enskog::scene::DEFAULT_SCENE);
            Ok(())
        }
    };
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(cli::exit_code(&e))
        }
    }
}
