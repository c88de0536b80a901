//! The library's errors as Python exceptions, mapped as the CLI maps them to exit codes: bad input (exit 2:
//! unreadable file, TOML/schema error, a value out of range) is `ValueError`; a method that cannot deliver
//! (exit 1: no convergence, unsupported question, numerical trouble, a failed write) is `RuntimeError`
//! (`Error::is_bad_input`). The message is the
//! CLI's (`error: ` stripped).

use std::ffi::CString;

use enskog_core::Error;
use pyo3::exceptions::{PyRuntimeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;

/// The exception of a library error.
pub fn to_py(e: Error) -> PyErr {
    if e.is_bad_input() { PyValueError::new_err(e.to_string()) } else { PyRuntimeError::new_err(e.to_string()) }
}

/// Name the Python argument in a field error (`renames` maps the library's field names to arguments), as the
/// CLI names its flags; other errors pass unchanged.
pub fn rename(e: Error, renames: &[(&str, &str)]) -> Error {
    match e {
        Error::InvalidField { field, reason } => {
            let field = renames.iter().find(|(f, _)| *f == field).map_or(field, |(_, arg)| arg.to_string());
            Error::InvalidField { field, reason }
        }
        other => other,
    }
}

/// `ValueError` for an argument that is not one of the words it takes (`parse` is the library's `FromStr`).
pub fn word<T: std::str::FromStr<Err = String>>(arg: &str, value: &str) -> PyResult<T> {
    value.replace('_', "-").parse::<T>().map_err(|reason| PyValueError::new_err(format!("`{arg}`: {reason}")))
}

/// A warning the CLI prints to stderr (`warning: ...`), as a Python `UserWarning`.
pub fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let text = CString::new(message.replace('\0', " ")).expect("no NUL left");
    PyErr::warn(py, &py.get_type::<PyUserWarning>().into_any(), &text, 1)
}
