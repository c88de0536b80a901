//! Subcommands of the `enskog` binary; each reads a scene, calls the library and prints.

pub mod audit;
#[cfg(feature = "dsmc")]
pub mod dsmc;
#[cfg(feature = "md")]
pub mod md;
pub mod moments;
pub mod steady;
pub mod sweep;
#[cfg(feature = "ode")]
pub mod transient;

use std::path::PathBuf;

use enskog::Error;
use enskog::scene::Scene;

/// Exit codes: 2 for bad input (scene, arguments), 1 for a method that could not deliver.
pub fn exit_code(e: &Error) -> u8 {
    match e {
        Error::Io { .. } | Error::Parse(_) | Error::InvalidField { .. } => 2,
        Error::NoConvergence { .. } | Error::Unsupported(_) | Error::Numerical { .. } => 1,
    }
}

/// Load a scene from a path, or the embedded default scene when none is given.
pub fn load_scene(path: Option<&PathBuf>) -> enskog::Result<Scene> {
    match path {
        Some(p) => Scene::from_path(p),
        None => Ok(Scene::default_scene()),
    }
}

/// Format an optional number for tables.
pub fn opt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.10}"))
}
