//! The Python module `enskog`: the toolkit's methods from Python, with the CLI's JSON records as dicts and
//! series as numpy arrays. No physics here: read the scene, call the library, convert its serialised record.
//!
//! Units everywhere are the paper's (Khalil & Garzo 2014, Sec. IV.A): masses in m0, lengths in sigma0,
//! temperatures in T0, times in t0 = sigma0 sqrt(m0 / (2 T0)).

mod convert;
mod errors;
mod interrupt;
mod scene;

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use enskog_core::dsmc::theory::Theory;
use enskog_core::report::dsmc::DsmcSummary;
use enskog_core::report::md::MdSummary;
use enskog_core::report::simulation::TheoryColumns;
use enskog_core::edmd;
use enskog_core::run::Control;
use enskog_core::moments::source::{Closed, Exact, MomentSource, MonteCarlo, Qmc};
use enskog_core::moments::{monte_carlo, qmc};
use enskog_core::report::moments::MomentsRecord;
use enskog_core::report::steady::SteadyJson;
use enskog_core::state_point::StatePoint;
use enskog_core::steady::{self, Approximation};
use enskog_core::sweep::{self, Parameter};
use enskog_core::transient::{self, Initial, Integrator, Options};
use enskog_core::{Error, audit, dsmc};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;

use errors::{rename, to_py, warn, word};
use scene::{Source, scene_of};

/// The record as a JSON value (the CLI's `--json` is this value printed).
fn value(record: &impl Serialize) -> PyResult<serde_json::Value> {
    serde_json::to_value(record).map_err(|e| to_py(Error::Numerical { method: "JSON report", reason: e.to_string() }))
}

/// The model of a scene; its warnings (the CLI's stderr lines) become Python `UserWarning`s.
fn model_of(py: Python<'_>, scene: &enskog_core::scene::Scene) -> PyResult<enskog_core::model::Model> {
    let model = scene.to_model().map_err(to_py)?;
    for w in model.warnings() {
        warn(py, &w.to_string())?;
    }
    Ok(model)
}

/// Steady state (or homogeneous cooling state without a bath) of a scene: the dict of `enskog steady --json`.
///
/// Args:
///     scene: None (the embedded default scene, Fig. 1 of the paper), a path to a TOML scene file, or a dict
///         with the TOML schema.
///     approximation: "sonine" (the paper, linear in lambda), "maxwellian", "sonine-nonlinear", "sonine2"
///         (second Sonine, adds a3), "sonine-n" (the Sonine series to order K, every bilinear term) or
///         "printed" (the paper's printed equations).
///     order: the order K of "sonine-n" (an int in 2..=8; None: the default 6), as `--order K` of the CLI;
///         with another approximation it must be None.
///
/// Returns:
///     dict with temperature_ratio (T1/T2), chi1, chi2 (T_i/T), lambda1, lambda2 (fourth cumulants, eq. 26),
///     a3 (sonine2, sonine-n), order and sonine_coefficients ([[a_2..a_K], [a_2..a_K]], sonine-n), xi_star, omega_star (reduced noise and drag, None without a bath), temperature
///     (T/T0, None without a bath), partial_temperatures (T_i/T0), zeta1, zeta2 (reduced partial cooling
///     rates), cooling_rate (zeta*), iterations, evaluations, residual (of the Newton solve), approximation.
///
/// Raises:
///     ValueError: bad input (the message of the CLI, naming the scene key). RuntimeError: no solution.
#[pyfunction]
#[pyo3(name = "steady", signature = (scene=None, approximation="sonine", order=None))]
fn py_steady<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    approximation: &str,
    order: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let order = match order.filter(|o| !o.is_none()) {
        None => None,
        // An int, not a bool or a float: the CLI's `--order` takes integers only.
        Some(o) if o.is_instance_of::<pyo3::types::PyInt>() && !o.is_instance_of::<pyo3::types::PyBool>() => {
            let k: i64 = o.extract()?;
            Some(usize::try_from(k).map_err(|_| {
                PyValueError::new_err(format!("`order` must be an integer in 2..={}, got {k}", steady::MAX_ORDER))
            })?)
        }
        Some(o) => {
            return Err(PyValueError::new_err(format!(
                "`order` must be an integer in 2..={} (the Sonine order K of \"sonine-n\"), got {}",
                steady::MAX_ORDER,
                o.repr()?
            )));
        }
    };
    let approximation: Approximation = word("approximation", approximation)?;
    let (scene, _) = scene_of(scene)?;
    let model = model_of(py, &scene)?;
    let options = enskog_core::newton::NewtonOptions::default();
    let s = py.detach(|| steady::solve_order(&model, approximation, order, &options)).map_err(to_py)?;
    convert::plain(py, &value(&SteadyJson::from(&s))?)
}

/// Steady state against one parameter (the theory lines of Figs. 3-5): `enskog sweep --json` as columns.
///
/// Args:
///     scene: None, a path or a dict (see `steady`).
///     parameter: "mass-ratio" (m1/m2 at fixed m2, case I), "size-ratio" (sigma1/sigma2 at fixed sigma2, case
///         II), "composition" (phi1/phi2, case III), "volume-fraction" (phi) or "alpha" (common coefficient of
///         restitution).
///     start, stop: first and last value of the parameter (dimensionless).
///     points: number of values, both ends included (>= 2).
///     log: log-spaced values (start and stop > 0).
///     approximation: as in `steady`.
///
/// Returns:
///     dict of numpy float64 arrays of shape (points,): value (the parameter), temperature_ratio (T1/T2),
///     lambda1, lambda2, xi_star, temperature (T/T0), a3 (sonine2 only, shape (points, 2)); NaN where the
///     solver failed, with the reason in the list `failure` (None where it succeeded). A field that is null at
///     every point (e.g. xi_star without a bath) stays a list of None.
#[pyfunction]
#[pyo3(name = "sweep", signature = (scene, parameter, start, stop, points=41, log=false, approximation="sonine"))]
#[allow(clippy::too_many_arguments)]
fn py_sweep<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    parameter: &str,
    start: f64,
    stop: f64,
    points: usize,
    log: bool,
    approximation: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let parameter: Parameter = word("parameter", parameter)?;
    let approximation: Approximation = word("approximation", approximation)?;
    let (scene, _) = scene_of(scene)?;
    const ARGS: &[(&str, &str)] = &[("from/to", "start/stop")];
    let values = sweep::values(start, stop, points, log).map_err(|e| to_py(rename(e, ARGS)))?;
    let points = py.detach(|| sweep::run(&scene, parameter, &values, approximation)).map_err(to_py)?;
    convert::columns(py, &value(&points)?)
}

/// Time-dependent approach to the steady state (Figs. 1-2): `enskog transient --json` as columns.
///
/// Args:
///     scene: None, a path or a dict (see `steady`).
///     initial_temperature: T(0), in T0 (> 0).
///     initial_chi1: chi1(0) = T1/T at t = 0, in (0, 1/x1).
///     initial_lambda1, initial_lambda2: lambda_i(0), the fourth cumulants at t = 0.
///     until: end time in t0; None: 40 e-folds of the slowest mode at the steady state (without a bath: far
///         into Haff's law).
///     samples: number of sample times (>= 2): t = 0, then log-spaced over 6 decades up to `until`.
///     method: "radau5" (stiff, default), "bdf" (stiff) or "dop853" (explicit, non-stiff scenes only).
///     approximation: "sonine", "maxwellian", "sonine-nonlinear" or "sonine2" (adds a3, zero at t = 0).
///     rtol, atol: relative and absolute tolerances of the integrator (on ln T, ln(T1/T2), lambda1, lambda2).
///
/// Returns:
///     dict of numpy float64 arrays of shape (samples,): t (in t0), temperature (T/T0), xi_star (eq. 15; a list
///     of None without a bath), chi1, lambda1, lambda2, and a3 (sonine2 only, shape (samples, 2)).
#[pyfunction]
#[pyo3(name = "transient", signature = (scene=None, initial_temperature=1.0, initial_chi1=1.0, initial_lambda1=0.3,
    initial_lambda2=0.3, until=None, samples=25, method="radau5", approximation="sonine", rtol=1e-10, atol=1e-12))]
#[allow(clippy::too_many_arguments)]
fn py_transient<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    initial_temperature: f64,
    initial_chi1: f64,
    initial_lambda1: f64,
    initial_lambda2: f64,
    until: Option<f64>,
    samples: usize,
    method: &str,
    approximation: &str,
    rtol: f64,
    atol: f64,
) -> PyResult<Bound<'py, PyAny>> {
    const ARGS: &[(&str, &str)] = &[
        ("initial.temperature", "initial_temperature"),
        ("initial.chi1", "initial_chi1"),
        ("initial.lambda1", "initial_lambda1"),
        ("initial.lambda2", "initial_lambda2"),
    ];
    /// Decades spanned by the log-spaced samples (as the CLI).
    const DECADES: f64 = 6.0;
    let method: Integrator = word("method", method)?;
    let approximation: Approximation = word("approximation", approximation)?;
    let (scene, _) = scene_of(scene)?;
    let model = model_of(py, &scene)?;
    let initial =
        Initial { temperature: initial_temperature, chi1: initial_chi1, lambda: [initial_lambda1, initial_lambda2] };
    initial.validate(&model).map_err(|e| to_py(rename(e, ARGS)))?;
    if samples < 2 {
        return Err(to_py(Error::field("samples", format!("must be >= 2, got {samples}"))));
    }
    let until = match until {
        Some(u) if !(u.is_finite() && u > 0.0) => {
            return Err(to_py(Error::field("until", format!("must be a finite number > 0, got {u}"))));
        }
        Some(u) => u,
        None => transient::default_until(&model, &initial).map_err(to_py)?,
    };
    let options = Options { method, rtol, atol, ..Options::default() };
    let times = transient::log_times(until, samples, DECADES);
    let path = py
        .detach(|| transient::run_with(&model, approximation, &initial, &times, &options))
        .map_err(|e| to_py(rename(e, ARGS)))?;
    convert::columns(py, &value(&path.samples)?)
}

/// Collision moments at a state (chi1, lambda1, lambda2): the dict of `enskog moments --json`.
///
/// Args:
///     scene: None, a path or a dict (see `steady`).
///     chi1: temperature ratio chi1 = T1/T, in (0, 1/x1).
///     lambda1, lambda2: fourth cumulants (eq. 26).
///     method: "closed" (Appendix A closed forms), "mc" (Monte Carlo), "qmc" (randomised quasi-Monte Carlo) or
///         "exact" (rational arithmetic).
///     samples: collision samples per pair for mc and qmc (at least 4096).
///     seed: seed of the random streams and scrambles (mc, qmc).
///     variant: sampling variant of mc and qmc: "plain", "hemisphere", "importance", "antithetic", "control"
///         or "widened".
///
/// Returns:
///     dict with zeta1, zeta2 (reduced partial cooling rates zeta_i* = zeta_i / (n sigma12^(d-1) v0), v0 =
///     sqrt(2 T / m12), m12 = m1 m2 / (m1 + m2); dimensionless), Sigma1, Sigma2 (eq. 29, dimensionless) and
///     coefficients (the twelve Appendix coefficients by name), each {value, err, dof} with err ONE standard
///     error (0 for closed and exact); method; seconds (wall time of the evaluation, in s); warnings.
#[pyfunction]
#[pyo3(name = "moments", signature = (scene, chi1, lambda1=0.0, lambda2=0.0, method="closed", samples=1048576, seed=0,
    variant="antithetic"))]
#[allow(clippy::too_many_arguments)]
fn py_moments<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    chi1: f64,
    lambda1: f64,
    lambda2: f64,
    method: &str,
    samples: u64,
    seed: u64,
    variant: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let variant = monte_carlo::Variant::ALL
        .into_iter()
        .find(|v| serde_json::to_value(v).ok().and_then(|x| x.as_str().map(|s| s == variant.replace('_', "-"))) == Some(true))
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "`variant`: unknown variant `{variant}` (plain | hemisphere | importance | antithetic | control | widened)"
            ))
        })?;
    let source: Box<dyn Fn() -> Box<dyn MomentSource> + Send + Sync> = match method {
        "closed" => Box::new(|| Box::new(Closed)),
        "exact" => Box::new(|| Box::new(Exact)),
        "mc" => Box::new(move || Box::new(MonteCarlo(monte_carlo::Config { samples, seed, variant }))),
        "qmc" => Box::new(move || Box::new(Qmc(qmc::Config { samples, randomisations: None, seed, variant }))),
        other => {
            return Err(PyValueError::new_err(format!(
                "`method`: unknown method `{other}` (closed | mc | qmc | exact)"
            )));
        }
    };
    let (scene, _) = scene_of(scene)?;
    let model = model_of(py, &scene)?;
    let p = model.collision_parameters();
    let state = StatePoint::new(&p, chi1, [lambda1, lambda2]).map_err(to_py)?;
    let (estimate, seconds) = py
        .detach(|| {
            let start = Instant::now();
            source().estimate(&p, &state).map(|e| (e, start.elapsed().as_secs_f64()))
        })
        .map_err(to_py)?;
    for w in &estimate.warnings {
        warn(py, w)?;
    }
    convert::plain(py, &value(&MomentsRecord::new(&estimate, seconds))?)
}

/// The audit of the paper's algebra: the list of `enskog audit --json`, one dict per printed statement.
///
/// Args:
///     only: run only the checks whose id or equation label contains this text (None: all).
///
/// Returns:
///     list of dicts {id, equation, claim, proof, verdict, detail}; verdict is "verified", "corrected",
///     "inconsistent" or "unverifiable"; proof is the write-up's path in the repository.
#[pyfunction]
#[pyo3(name = "audit", signature = (only=None))]
fn py_audit<'py>(py: Python<'py>, only: Option<&str>) -> PyResult<Bound<'py, PyAny>> {
    let outcomes: Vec<audit::Outcome> = py.detach(|| {
        audit::registry()
            .into_iter()
            .filter(|c| only.is_none_or(|s| c.id.contains(s) || c.equation.contains(s)))
            .map(|c| c.outcome())
            .collect()
    });
    convert::plain(py, &value(&outcomes)?)
}

/// Event-driven MD of the scene's `[md]` table, next to the first-Sonine theory: the dict of `enskog md --json`
/// with its lists as numpy arrays.
///
/// Releases the GIL while it runs; Ctrl-C (KeyboardInterrupt) stops every replica at its next segment.
///
/// Args:
///     scene: None, a path or a dict (see `steady`); it needs an `[md]` table unless the keywords give one.
///     **overrides: keys of the `[md]` table, e.g. particles=500, duration=50.0 (t0), seed=3; an unknown key
///         raises ValueError as it would in the file. Times (dt, equilibration, duration, sample_every, tc) are
///         in t0, initial_temperature in T0.
///
/// Returns:
///     dict with the estimates (temperature_ratio, chi1, lambda1, lambda2, temperature in T0, partial
///     temperatures, collision rate per particle per t0, compressibility p/(nT), each with `_err` = ONE
///     standard error), counters, kick_interval, wall_seconds (s), theory ({sonine, maxwellian}: the steady
///     states with the bath equivalent to the kick, and effective_xi_b2) and series (a dict of arrays over
///     sample times: t in t0, temperature, chi1, lambda1, lambda2, their errors, xi_star).
#[pyfunction]
#[pyo3(name = "md", signature = (scene=None, **overrides))]
fn py_md<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    overrides: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let source = Source::from_py(scene)?;
    let scene = source.load_with("md", &scene::overrides("md", overrides)?).map_err(to_py)?;
    let label = source.label();
    let md = scene.md.clone().ok_or_else(|| {
        to_py(Error::field("md", format!("table `[md]` is missing in `{label}`: `enskog md` needs it")))
    })?;
    let model = model_of(py, &scene)?;
    let spec = md.to_run(&model).map_err(to_py)?;
    let sonine = steady::solve(&spec.theory, Approximation::Sonine).map_err(to_py)?;
    let maxwellian = steady::solve(&spec.theory, Approximation::Maxwellian).ok();
    let (outcome, wall) = interrupt::run(py, |stop: &AtomicBool| {
        let interrupted = || stop.load(Ordering::SeqCst);
        let control = Control { interrupted: &interrupted, ..Control::silent() };
        let started = Instant::now();
        let outcome = edmd::run(&spec, None, &control);
        (outcome, started.elapsed().as_secs_f64())
    })?;
    let report = outcome
        .map_err(to_py)?
        .ok_or_else(|| to_py(Error::Unsupported("md: the run stopped before its end".into())))?;
    let theory = TheoryColumns::new(Some(&sonine), maxwellian.as_ref(), &spec.theory);
    convert::columns(py, &value(&MdSummary::new(&label, &spec, &report, theory, wall, false))?)
}

/// Direct simulation Monte Carlo of the homogeneous kinetic equation (the scene's `[dsmc]` table, or its
/// defaults), next to the first-Sonine and Maxwellian theory: the dict of `enskog dsmc --json` with its lists
/// as numpy arrays (the same keys as `md` for the same quantities).
///
/// Releases the GIL while it runs; Ctrl-C (KeyboardInterrupt) stops every replica after its current sample.
///
/// Args:
///     scene: None, a path or a dict (see `steady`).
///     **overrides: keys of the `[dsmc]` table, e.g. particles=500, duration=20.0 (t0), replicas=2, seed=3; an
///         unknown key raises ValueError as it would in the file. Times (dt, equilibration, duration,
///         sample_every) are in t0, initial_temperature in T0.
///
/// Returns:
///     dict with the estimates (temperature_ratio, chi1, lambda1, lambda2, temperature in T0, partial
///     temperatures, sixth_cumulant1/2 (a3), zeta1/2 (zeta_i* from collisions), cooling_rate, collision_rate per
///     particle per t0, each with `_err` = ONE standard error), replica_errors, autocorrelation_samples,
///     counters, wall_seconds (s), theory ({sonine, maxwellian}: steady states, None where unsolved, and
///     effective_xi_b2) and series (a dict of arrays over sample times: t in t0, temperature, chi1, lambda1,
///     lambda2, their errors, xi_star, and the first-Sonine path theory_sonine).
#[pyfunction]
#[pyo3(name = "dsmc", signature = (scene=None, **overrides))]
fn py_dsmc<'py>(
    py: Python<'py>,
    scene: Option<&Bound<'py, PyAny>>,
    overrides: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let source = Source::from_py(scene)?;
    let scene = source.load_with("dsmc", &scene::overrides("dsmc", overrides)?).map_err(to_py)?;
    let spec = scene.dsmc_spec().map_err(to_py)?;
    let mut model = scene.to_model().map_err(to_py)?;
    model.bath = spec.fokker_planck_bath();
    let (outcome, wall) = interrupt::run(py, |stop: &AtomicBool| {
        let interrupted = || stop.load(Ordering::SeqCst);
        let control = Control { interrupted: &interrupted, ..Control::silent() };
        let started = Instant::now();
        let outcome = dsmc::run_with(&spec, None, &control);
        (outcome, started.elapsed().as_secs_f64())
    })?;
    let (report, stopped) = outcome.map_err(to_py)?;
    if stopped {
        return Err(to_py(Error::Unsupported("dsmc: the run stopped before its end".into())));
    }
    let theory = Theory::new(&model, &spec, &report);
    convert::columns(py, &value(&DsmcSummary::new(&source.label(), &spec, &report, &theory, wall, false))?)
}

/// Enskog kinetic theory of driven granular binary mixtures (N. Khalil and V. Garzo, J. Chem. Phys. 140,
/// 164901 (2014)): steady and transient states, parameter sweeps, collision moments, the audit of the paper,
/// event-driven MD and DSMC.
///
/// Units are the paper's: masses in m0, lengths in sigma0, temperatures in T0, times in
/// t0 = sigma0 sqrt(m0 / (2 T0)). Every `err` / `_err` is ONE standard error.
///
/// A scene is None (the embedded default: Fig. 1 of the paper), a path to a TOML scene file, or a dict with the
/// TOML schema. Bad input raises ValueError with the CLI's message, naming the key; a method that cannot
/// deliver raises RuntimeError saying why.
#[pymodule]
fn enskog(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("ENSKOG_VERSION"))?;
    // Listed so that the package's `from .enskog import *` (maturin's wrapper with the stubs) keeps __version__.
    m.add(
        "__all__",
        ["__version__", "DEFAULT_SCENE", "steady", "sweep", "transient", "moments", "audit", "md", "dsmc"],
    )?;
    m.add("DEFAULT_SCENE", enskog_core::scene::DEFAULT_SCENE)?;
    // Which sources of the enskog crate this module was built from (see build.rs; "unknown" outside the repo).
    m.add("_source_hash", env!("ENSKOG_SOURCE_HASH"))?;
    m.add_function(wrap_pyfunction!(py_steady, m)?)?;
    m.add_function(wrap_pyfunction!(py_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(py_transient, m)?)?;
    m.add_function(wrap_pyfunction!(py_moments, m)?)?;
    m.add_function(wrap_pyfunction!(py_audit, m)?)?;
    m.add_function(wrap_pyfunction!(py_md, m)?)?;
    m.add_function(wrap_pyfunction!(py_dsmc, m)?)?;
    Ok(())
}
