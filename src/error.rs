//! One error type for the library; the CLI maps it to exit codes.

use thiserror::Error;

/// Everything that can go wrong between a scene file and a result.
#[derive(Debug, Error)]
pub enum Error {
    /// A file (scene, checkpoint, point file) could not be read.
    #[error("cannot read `{path}`: {source}")]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A file (checkpoint, report, figure) could not be written: the run could not deliver.
    #[error("cannot write `{path}`: {source}")]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A checkpoint or point file is not what it claims to be: wrong kind, corrupt (checksum), truncated, or
    /// written for another run.
    #[error("`{path}`: {reason}")]
    Corrupt { path: String, reason: String },
    /// The scene is not valid TOML or does not match the schema (missing or unknown key, wrong type).
    #[error("scene: {0}")]
    Parse(String),
    /// A value is out of its physical range; `field` is the scene key (e.g. `species[1].mass`).
    #[error("scene: `{field}` {reason}")]
    InvalidField { field: String, reason: String },
    /// A solver did not reach its tolerance; the last state is reported, never a NaN.
    #[error("{solver} did not converge after {iterations} iterations (residual {residual:.3e}): {reason}")]
    NoConvergence { solver: &'static str, iterations: usize, residual: f64, reason: String },
    /// The question has no answer in this model (e.g. a collisionless scene in reduced variables).
    #[error("{0}")]
    Unsupported(String),
    /// A numerical method produced a value it cannot vouch for (variance explosion, non-finite value).
    #[error("numerical trouble in {method}: {reason}")]
    Numerical { method: &'static str, reason: String },
}

/// The library's result alias.
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Whether the error is the user's input (an unreadable, invalid or corrupt input file, a bad value: exit
    /// code 2) rather than a run that could not deliver (no convergence, numerical trouble, a failed write:
    /// exit code 1). The one classification the CLI and the Python package share.
    pub fn is_bad_input(&self) -> bool {
        match self {
            Error::Read { .. } | Error::Corrupt { .. } | Error::Parse(_) | Error::InvalidField { .. } => true,
            Error::Write { .. } | Error::NoConvergence { .. } | Error::Unsupported(_) | Error::Numerical { .. } => {
                false
            }
        }
    }

    /// Shorthand for [`Error::InvalidField`].
    pub fn field(field: impl Into<String>, reason: impl Into<String>) -> Self {
        Error::InvalidField { field: field.into(), reason: reason.into() }
    }
}
