//! Subcommands of the `enskog` binary; each parses its flags, reads a scene, calls the library and prints
//! what `enskog::report` renders.

pub mod audit;
#[cfg(feature = "dsmc")]
pub mod dsmc;
#[cfg(feature = "md")]
pub mod md;
pub mod moments;
#[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
pub mod reproduce;
pub mod steady;
#[cfg(any(feature = "md", feature = "dsmc"))]
pub mod stochastic;
pub mod sweep;
#[cfg(feature = "ode")]
pub mod transient;

use std::path::PathBuf;

use enskog::Error;
use enskog::scene::Scene;

/// Exit codes: 2 for bad input (an unreadable, invalid or corrupt input file, a bad value), 1 for a run that
/// could not deliver (no convergence, numerical trouble, a failed write).
pub fn exit_code(e: &Error) -> u8 {
    if e.is_bad_input() { 2 } else { 1 }
}

/// Load a scene from a path, or the embedded default scene when none is given.
pub fn load_scene(path: Option<&PathBuf>) -> enskog::Result<Scene> {
    match path {
        Some(p) => Scene::from_path(p),
        None => Ok(Scene::default_scene()),
    }
}

/// The model of a scene; its warnings (e.g. a volume fraction past the fluid range of the contact closure) go to
/// stderr, so they never mix with the JSON on stdout.
pub fn model_of(scene: &Scene) -> enskog::Result<enskog::model::Model> {
    let model = scene.to_model()?;
    for w in model.warnings() {
        eprintln!("warning: {w}");
    }
    Ok(model)
}

/// Name the command-line flag in a field error: `renames` maps library field names to flags; other errors
/// pass unchanged.
pub fn flag_names(e: Error, renames: &[(&str, &str)]) -> Error {
    match e {
        Error::InvalidField { field, reason } => {
            let field = renames.iter().find(|(f, _)| *f == field).map_or(field, |(_, flag)| flag.to_string());
            Error::InvalidField { field, reason }
        }
        other => other,
    }
}

/// Print a report to stdout; a trailing newline is added when missing (JSON). A reader that has gone (`enskog
/// ... | head`) ends the process quietly with status 0, as Unix filters do; any other write error is reported
/// and ends it with status 1.
pub fn print(text: &str) {
    use std::io::Write;
    let newline = if text.ends_with('\n') { "" } else { "\n" };
    let mut out = std::io::stdout().lock();
    if let Err(e) =
        out.write_all(text.as_bytes()).and_then(|()| out.write_all(newline.as_bytes())).and_then(|()| out.flush())
    {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(1);
    }
}
