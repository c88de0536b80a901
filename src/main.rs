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
    /// Event-driven MD of the scene's `[md]` table, next to the steady-state theory.
    #[cfg(feature = "md")]
    Md(cli::md::MdArgs),
    /// Print the default scene (a starting point for your own scene files).
    Scene,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let outcome = match cli.command {
        None => cli::steady::run(&cli::steady::SteadyArgs::default()),
        Some(Command::Steady(args)) => cli::steady::run(&args),
        #[cfg(feature = "md")]
        Some(Command::Md(args)) => cli::md::run(&args),
        Some(Command::Scene) => {
            print!("{}", enskog::scene::DEFAULT_SCENE);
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
