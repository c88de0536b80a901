//! Time-dependent homogeneous states (Sec. III and Sec. IV.B, Figs. 1–2): the approach of T, χ_1, λ_1, λ_2 to
//! the steady state (or, without a bath, to Haff's law), integrated in physical time by a stiff, adaptive,
//! error-controlled implicit solver (feature `ode`).
//!
//! # Equations
//! The time map of [`crate::kinetics`] (written there once, generic over `num_dual::DualNum`): with the
//! collision clock dτ = n σ_12^{d−1} v_0(t) dt, v_0 = sqrt(2T/m̄) (eq. (12) [eq:12]), and χ_i = T_i/T,
//! * d ln T_i/dτ = −Λ_i*/χ_i with Λ_i* of eq. (18) [eq:18];
//! * d ln T/dτ = −Λ*, Λ* = x_1Λ_1* + x_2Λ_2* (eq. (16) [eq:16]); ξ* ∝ T^{−3/2} (eq. (15) [eq:15]), and
//!   d ln(T_1/T_2)/dτ = −Λ_1*/χ_1 + Λ_2*/χ_2 is eq. (21) [eq:21];
//! * dλ_i/dτ from eq. (28) [eq:28] with (3/2)ξ*Λ* dλ_i/dξ* = dλ_i/dτ;
//! * ζ_i* and Σ_i linear in λ (eqs. (31) [eq:31], (31.1) [eq:31.1]) with the Appendix A coefficients
//!   ([`crate::kinetics::FirstSonineLinear`]); [`run_with`] takes another approximation's closure, whose
//!   Sonine coefficients make up the rest of the state: for the second Sonine it grows by a3_1, a3_2 with
//!   da3_i/dτ from the sixth-degree moment equation ([`crate::kinetics::SecondSonine`], docs/transient.md
//!   "Beyond first Sonine").
//!
//! The state is y = (ln T, ln(T_1/T_2), λ_1, λ_2, the closure's further Sonine coefficients), so T > 0 and
//! χ_1 ∈ (0, 1/x_1) hold by construction. One right-hand side ([`Transient::rhs`]) and one Jacobian
//! ([`Transient::jacobian`], the exact derivative of the time map from `num_dual::jacobian`) serve every state
//! size. The integrating crate (`differential-equations`) takes the state as a fixed-size array `[f64; N]`
//! (its `State::zeros()` has no run-time length), so [`run_with`] picks N from the closure's state size
//! (`newton::with_const_len`).
//!
//! # Fixed points
//! With a bath, the fixed point is the steady state of [`steady::solve`] with [`Approximation::Sonine`]
//! exactly: with Λ_i* = 0 the ξ*λ_i term cancels against the ζ_i*λ_i/2 term and the λ equation becomes the
//! steady cumulant equation of `steady`. Without a bath (ξ* = γ* = 0, the homogeneous cooling state), T decays
//! by Haff's law T(t) = T_H (1 + t/t_H)^{−2} while χ_1, λ_i tend to the fixed point of the last three equations;
//! that fixed point keeps the product ζ_i*(1 + λ_i/2) ([`crate::kinetics::Product::Full`]), whose O(λ²) part the
//! steady solver's linearised HCS drops ([`crate::kinetics::Product::Linearised`]),
//! so the two differ at O(λ²) ([`hcs_fixed_point`] returns this module's).
//!
//! # Units
//! Code units are m_0 = σ_0 = T_0 = 1, so the code's time unit is σ_0 sqrt(m_0/T_0). The paper's time unit is
//! t_0 = sqrt(m_0/(2T_0)) σ_0 (Sec. IV.A), hence t/t_0 = √2 · t_code. Every time in this module's public API
//! (sample times, `until`, [`Sample::t`]) is in units of t_0.

use differential_equations::linalg::Matrix;
use differential_equations::prelude::{
    BackwardDifferentiationFormula, ExplicitRungeKutta, IVP, ImplicitRungeKutta, ODE,
};
use nalgebra::{SMatrix, SVector};
use num_dual::jacobian;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::kinetics::{FirstSonineLinear, Kinetics, Number};
use crate::model::Model;
use crate::newton::{self, MAX_UNKNOWNS, NewtonOptions, with_const_len};
use crate::steady::AnyClosure;
use crate::steady::{self, Approximation};

/// t/t_0 per code time unit: t_0 = σ_0 sqrt(m_0/(2T_0)), the code unit is σ_0 sqrt(m_0/T_0).
pub const T0_PER_CODE_TIME: f64 = std::f64::consts::SQRT_2;

/// The initial state of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Initial {
    /// T(0) in T_0.
    pub temperature: f64,
    /// χ_1(0) = T_1/T; must lie in (0, 1/x_1).
    pub chi1: f64,
    /// λ_1(0), λ_2(0) (eq. (26) [eq:26]).
    pub lambda: [f64; 2],
}

impl Initial {
    /// The start of Figs. 1–2: T = T_0, χ_1 = 1, λ_1 = λ_2 = 0.3.
    pub const PAPER: Initial = Initial { temperature: 1.0, chi1: 1.0, lambda: [0.3, 0.3] };

    /// Range checks; errors name the field (`initial.temperature`, `initial.chi1`, `initial.lambda1`, ...).
    pub fn validate(&self, model: &Model) -> Result<()> {
        let t = self.temperature;
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::field("initial.temperature", format!("must be a finite number > 0, got {t}")));
        }
        let x1 = model.mixture.mole_fraction[0];
        let c = self.chi1;
        if !(c.is_finite() && c > 0.0 && c * x1 < 1.0) {
            return Err(Error::field(
                "initial.chi1",
                format!(
                    "must lie in (0, 1/x1) = (0, {:.6e}) so that both partial temperatures are positive, got {c}",
                    1.0 / x1
                ),
            ));
        }
        for (i, l) in self.lambda.iter().enumerate() {
            if !l.is_finite() {
                return Err(Error::field(format!("initial.lambda{}", i + 1), format!("must be finite, got {l}")));
            }
        }
        Ok(())
    }
}

crate::named::named_enum! {
    /// The integrator (all three from the `differential-equations` crate, pure Rust).
    ///
    /// Measured (docs/transient.md, tests/transient.rs): Radau5 completes every scene tried, stiff and extreme
    /// ones included, but has an error floor of ~1e-8 (paths differ from a converged reference by 2e-7 at rtol
    /// 1e-10 and still by 6e-8 at rtol 1e-13). BDF converges with its tolerance (1e-12 agreement with DOP853) where
    /// it runs, but its Newton rate test (as in SciPy's BDF) fails when the right-hand side's rounding noise is not
    /// small against atol, e.g. at an elastic fixed point with atol = 1e-12: then it stops with a typed error.
    pub enum Integrator as "method" {
        /// Radau IIA, 3 stages, order 5 (Hairer–Wanner RADAU5): implicit, L-stable, adaptive, error-controlled,
        /// Newton on the num-dual Jacobian. The default.
        Radau5 = 0 => "radau5",
        /// Variable-order (1–5), variable-step backward differentiation formulae with a Newton corrector on the
        /// num-dual Jacobian: the second, independent stiff method.
        Bdf = 1 => "bdf",
        /// Dormand–Prince 8(5,3), explicit and adaptive: a high-accuracy reference on non-stiff scenes only (on
        /// stiff ones it needs very many steps and may hit the step cap).
        Dop853 = 2 => "dop853",
    }
}

/// Integrator settings. Tolerances apply to every component of y = (ln T, ln(T_1/T_2), λ_1, λ_2): an error of
/// ε in ln T is a relative error ε in T.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Options {
    pub method: Integrator,
    pub rtol: f64,
    pub atol: f64,
    /// Step cap; reaching it is an error, not a silent stop.
    pub max_steps: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options { method: Integrator::Radau5, rtol: 1e-10, atol: 1e-12, max_steps: 200_000 }
    }
}

/// Largest |λ_i| accepted at a sample: far beyond the range of the first Sonine approximation (eq. (23) [eq:23]), where
/// eq. (28) [eq:28] with its retained ζ_i*(1 + λ_i/2) product can diverge in finite time (e.g. the HCS of a heavy,
/// very inelastic tracer, where x_1χ_1 → 1 and θ_2 = M_2/χ_2 grows without bound). Beyond it a run stops with
/// [`Error::Numerical`] instead of integrating into overflow.
pub const LAMBDA_LIMIT: f64 = 100.0;

/// The state at one sample time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time in t_0 = σ_0 sqrt(m_0/(2T_0)).
    pub t: f64,
    /// T/T_0.
    pub temperature: f64,
    /// ξ* of eq. (15) [eq:15]; `None` (JSON null) without a bath.
    pub xi_star: Option<f64>,
    /// χ_1 = T_1/T.
    pub chi1: f64,
    pub lambda1: f64,
    pub lambda2: f64,
    /// a3_1, a3_2 of the second Sonine ([`run_with`] with [`Approximation::Sonine2`]); `None` and absent from
    /// JSON otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a3: Option<[f64; 2]>,
}

/// What the integrator did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Statistics {
    pub method: Integrator,
    /// Accepted steps.
    pub steps: usize,
    pub rejected_steps: usize,
    /// Right-hand-side evaluations (counted here).
    pub function_evaluations: usize,
    /// Jacobian evaluations, each one num-dual pass (counted here).
    pub jacobian_evaluations: usize,
    /// LU decompositions as reported by the crate (its BDF reports none).
    pub lu_decompositions: usize,
    /// Newton iterations as reported by the crate (its BDF reports none).
    pub newton_iterations: usize,
}

/// A computed path.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Path {
    pub samples: Vec<Sample>,
    pub statistics: Statistics,
}

/// The transient equations of one model, ready to be evaluated on any dual type: the time map of the reduced
/// kinetics ([`crate::kinetics::Kinetics::time_map`]) on the collision clock.
#[derive(Debug, Clone)]
pub struct Transient {
    kinetics: Kinetics<AnyClosure>,
    /// n σ_12^{d−1} sqrt(2/m̄): the collision clock is dτ/dt_code = clock · T^{1/2}.
    clock: f64,
}

impl Transient {
    /// Set up the equations (the paper's closure); a scene without collisions (φ = 0) has no collision clock
    /// and is unsupported.
    pub fn new(model: &Model) -> Result<Transient> {
        Transient::with_closure(model, AnyClosure::FirstSonineLinear(FirstSonineLinear))
    }

    /// [`Transient::new`] with the collision moments of another approximation: `maxwellian`, `sonine`,
    /// `sonine-nonlinear`, `sonine2` (whose state has the two more components a3_i). The printed equations are
    /// steady-only (`Error::field("approximation")`).
    pub fn with_approximation(model: &Model, approximation: Approximation) -> Result<Transient> {
        Transient::with_order(model, approximation, None)
    }

    /// [`Transient::with_approximation`] with the order K of `sonine-n` (`None`: `steady::DEFAULT_ORDER`; an
    /// order with another approximation is `Error::field("order", ..)`). Its state carries a_3..a_K of both
    /// species after lambda_i (zero at t = 0).
    pub fn with_order(model: &Model, approximation: Approximation, order: Option<usize>) -> Result<Transient> {
        if let (Some(k), false) = (order, approximation == Approximation::SonineN) {
            return Err(Error::field(
                "order",
                format!("applies to the approximation sonine-n only, got order {k} with {approximation}"),
            ));
        }
        match approximation {
            Approximation::Printed => Err(Error::field(
                "approximation",
                "`printed` is the paper's printed steady equations, which have no time map; use maxwellian | \
                 sonine | sonine-nonlinear | sonine2",
            )),
            Approximation::Maxwellian
            | Approximation::Sonine
            | Approximation::SonineNonlinear
            | Approximation::Sonine2
            | Approximation::SonineN => Transient::with_closure(
                model,
                approximation
                    .closure_of_order(&model.collision_parameters(), order.unwrap_or(steady::DEFAULT_ORDER))?,
            ),
        }
    }

    fn with_closure(model: &Model, closure: AnyClosure) -> Result<Transient> {
        let m = &model.mixture;
        if m.number_density <= 0.0 {
            return Err(Error::Unsupported(
                "volume_fraction = 0: no collisions, so the collision clock n sigma_12^(d-1) v0 and xi* are undefined"
                    .to_string(),
            ));
        }
        Ok(Transient {
            kinetics: model.kinetics(closure),
            clock: m.collision_density() * (2.0 / m.reduced_mass()).sqrt(),
        })
    }

    /// Whether the model is driven (has a bath).
    pub fn driven(&self) -> bool {
        self.kinetics.frame.drive.is_some()
    }

    /// The number of components of the state y = (ln T, ln(T_1/T_2), the closure's Sonine coefficients).
    pub fn state_len(&self) -> usize {
        self.kinetics.state_len()
    }

    /// d y/dτ in collision time τ into `dy` (both of [`Transient::state_len`] components); the equations of the
    /// module docs.
    pub fn reduced_rhs<D: Number>(&self, y: &[D], dy: &mut [D]) {
        self.kinetics.time_map(y, dy)
    }

    /// d y/dt in code time into `dy`: the collision clock n σ_12^{d−1} v_0 times [`Transient::reduced_rhs`].
    pub fn rhs<D: Number>(&self, y: &[D], dy: &mut [D]) {
        let rate = (y[0] * 0.5).exp() * self.clock;
        self.reduced_rhs(y, dy);
        for v in dy.iter_mut() {
            *v *= rate;
        }
    }

    /// Jacobian of d y/dt (code time) by forward-mode dual numbers; `N` is [`Transient::state_len`].
    pub fn jacobian<const N: usize>(&self, y: &[f64; N]) -> SMatrix<f64, N, N> {
        debug_assert_eq!(N, self.state_len());
        let (_, j) = jacobian(
            |v: SVector<_, N>| {
                let mut dy = v;
                self.rhs(v.as_slice(), dy.as_mut_slice());
                dy
            },
            &SVector::from(*y),
        );
        j
    }

    /// The state vector of an initial condition (the closure's higher Sonine coefficients zero).
    pub fn state(&self, initial: &Initial) -> Vec<f64> {
        let mut y = vec![0.0; self.state_len()];
        y[..4].copy_from_slice(&[
            initial.temperature.ln(),
            self.kinetics.frame.ln_tau(initial.chi1),
            initial.lambda[0],
            initial.lambda[1],
        ]);
        y
    }

    /// The reported sample of a state at time t (in t_0).
    pub fn sample(&self, t: f64, y: &[f64]) -> Sample {
        let temperature = y[0].exp();
        Sample {
            t,
            temperature,
            xi_star: self.kinetics.frame.drive.map(|d| d.xi_unit * temperature.powf(-1.5)),
            chi1: self.kinetics.frame.chis(y[1])[0],
            lambda1: y[2],
            lambda2: y[3],
            a3: y.get(4..6).and_then(|a3| <[f64; 2]>::try_from(a3).ok()),
        }
    }

    /// A one-line description of a state for error messages.
    fn describe(&self, t: f64, y: &[f64]) -> String {
        let chi = self.kinetics.frame.chis(y[1]);
        let p = &self.kinetics.frame.params;
        let mut text = format!(
            "t/t0 = {t:.6e}, T = {:.6e}, chi1 = {:.6e}, x1 chi1 = {:.6e}, theta = [{:.3e}, {:.3e}], lambda = [{:.3e}, {:.3e}]",
            y[0].exp(),
            chi[0],
            p.x[0] * chi[0],
            p.big_m[0] / chi[0],
            p.big_m[1] / chi[1],
            y[2],
            y[3]
        );
        if y.len() > 4 {
            let higher: Vec<String> = y[4..].iter().map(|v| format!("{v:.3e}")).collect();
            text += &format!(", a3 = [{}]", higher.join(", "));
        }
        text
    }
}

/// The system as the integrator sees it, counting its own right-hand-side and Jacobian evaluations (the
/// counts do not depend on what the integrating crate chooses to report).
struct Counted<'a> {
    system: &'a Transient,
    functions: std::cell::Cell<usize>,
    jacobians: std::cell::Cell<usize>,
}

impl<const N: usize> ODE<f64, [f64; N]> for Counted<'_> {
    fn diff(&self, _t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        self.functions.set(self.functions.get() + 1);
        self.system.rhs(y, dydt);
    }

    fn jacobian(&self, _t: f64, y: &[f64; N], j: &mut Matrix<f64>) {
        self.jacobians.set(self.jacobians.get() + 1);
        let jac = self.system.jacobian(y);
        for r in 0..N {
            for c in 0..N {
                j[(r, c)] = jac[(r, c)];
            }
        }
    }
}

/// Integrate from `initial` and report the state at `times` (in t_0, sorted ascending, ≥ 0; the last one is
/// the end of the run). A failed or non-finite integration is an error naming the time reached.
pub fn run(model: &Model, initial: &Initial, times: &[f64], options: &Options) -> Result<Path> {
    run_with(model, Approximation::Sonine, initial, times, options)
}

/// [`run`] with the collision moments of `approximation` ([`Transient::with_approximation`]). For
/// [`Approximation::Sonine2`] the state carries a3_1, a3_2 (zero at t = 0) and each sample reports them; with a
/// bath the end state is the steady state of `steady::solve` with the same approximation (the time map's
/// fixed point, `kinetics::Sixth::steady_sixth`).
pub fn run_with(
    model: &Model,
    approximation: Approximation,
    initial: &Initial,
    times: &[f64],
    options: &Options,
) -> Result<Path> {
    run_order(model, approximation, None, initial, times, options)
}

/// [`run_with`] with the order K of `sonine-n` ([`Transient::with_order`]).
pub fn run_order(
    model: &Model,
    approximation: Approximation,
    order: Option<usize>,
    initial: &Initial,
    times: &[f64],
    options: &Options,
) -> Result<Path> {
    initial.validate(model)?;
    check_options(options)?;
    let system = Transient::with_order(model, approximation, order)?;
    check_times(times)?;
    let y0 = system.state(initial);
    with_const_len!(y0.len(), N => {
        let y0: [f64; N] = y0.as_slice().try_into().expect("the state has N components");
        let (states, statistics) = integrate(&system, y0, times, options)?;
        Ok(Path { samples: states.iter().map(|(t, y)| system.sample(*t, y)).collect(), statistics })
    }, beyond => Err(Error::Unsupported(format!(
        "a state of {} components (at most {MAX_UNKNOWNS})",
        y0.len()
    ))))
}

fn check_times(times: &[f64]) -> Result<()> {
    if times.is_empty() {
        return Err(Error::field("times", "needs at least one sample time"));
    }
    for (k, t) in times.iter().enumerate() {
        if !(t.is_finite() && *t >= 0.0) {
            return Err(Error::field("times", format!("sample {k} is {t}; times must be finite and >= 0")));
        }
        if k > 0 && *t <= times[k - 1] {
            return Err(Error::field(
                "times",
                format!("must increase strictly; sample {k} is {t} after {}", times[k - 1]),
            ));
        }
    }
    let until = *times.last().expect("non-empty");
    if until <= 0.0 {
        return Err(Error::field("until", format!("must be > 0, got {until}")));
    }
    Ok(())
}

/// Integrate `system` from y0 at t = 0 through `times` (in t_0, checked); the state at each time.
#[allow(clippy::type_complexity)]
fn integrate<const N: usize>(
    system: &Transient,
    y0: [f64; N],
    times: &[f64],
    options: &Options,
) -> Result<(Vec<(f64, [f64; N])>, Statistics)> {
    let mut f0 = [0.0; N];
    system.rhs(&y0, &mut f0);
    if !f0.iter().all(|v| v.is_finite()) {
        return Err(Error::Numerical {
            method: "transient",
            reason: format!("the right-hand side is not finite at the initial state {y0:?}: {f0:?}"),
        });
    }
    let counted = Counted { system, functions: 0.into(), jacobians: 0.into() };
    let mut statistics = Statistics {
        method: options.method,
        steps: 0,
        rejected_steps: 0,
        function_evaluations: 0,
        jacobian_evaluations: 0,
        lu_decompositions: 0,
        newton_iterations: 0,
    };
    // Each sample is the end point of its own integration segment, so it carries the integrator's step accuracy
    // (Radau5's dense output is only of order 3 and, at rtol = 1e-10, adds errors of ~1e-6 between steps).
    let mut samples = Vec::with_capacity(times.len());
    let (mut t, mut y) = (0.0, y0);
    let mut steps_left = options.max_steps;
    for &requested in times {
        let target = requested / T0_PER_CODE_TIME;
        if target > t {
            let last_good = || system.describe(t * T0_PER_CODE_TIME, &y);
            let (end, stats) = segment(&counted, t, target, y, options, steps_left).map_err(|e| match e {
                Error::Numerical { method, reason } => {
                    Error::Numerical { method, reason: format!("{reason}; last sample: {}", last_good()) }
                }
                other => other,
            })?;
            steps_left = steps_left.saturating_sub(stats.steps + stats.rejected_steps).max(1);
            statistics.steps += stats.steps;
            statistics.rejected_steps += stats.rejected_steps;
            statistics.lu_decompositions += stats.lu_decompositions;
            statistics.newton_iterations += stats.newton_iterations;
            if !end.iter().all(|v| v.is_finite()) {
                return Err(Error::Numerical {
                    method: method_name(options.method),
                    reason: format!(
                        "the state became non-finite ({end:?}) before t/t0 = {requested:.6e}; last sample: {}",
                        last_good()
                    ),
                });
            }
            if let Some(i) = (0..2).find(|&i| end[2 + i].abs() > LAMBDA_LIMIT) {
                return Err(Error::Numerical {
                    method: method_name(options.method),
                    reason: format!(
                        "lambda{} = {:.3e} at t/t0 = {requested:.6e} is beyond |lambda| <= {LAMBDA_LIMIT}: the first Sonine \
                         approximation (eq. 23) has broken down and the cumulant equation (28) diverges ({})",
                        i + 1,
                        end[2 + i],
                        system.describe(requested, &end)
                    ),
                });
            }
            (t, y) = (target, end);
        }
        samples.push((requested, y));
    }
    statistics.function_evaluations = counted.functions.get();
    statistics.jacobian_evaluations = counted.jacobians.get();
    Ok((samples, statistics))
}

fn method_name(m: Integrator) -> &'static str {
    match m {
        Integrator::Bdf => "BDF (transient)",
        Integrator::Radau5 => "Radau5 (transient)",
        Integrator::Dop853 => "DOP853 (transient)",
    }
}

/// First step: 1e-3 of the fastest local time scale, bounded by the infinity norm of the Jacobian (which is
/// at least its spectral radius), and at most the segment.
fn first_step<const N: usize>(system: &Transient, y0: &[f64; N], span: f64) -> f64 {
    let norm = system.jacobian(y0).row_iter().map(|r| r.iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    if norm > 0.0 { (1e-3 / norm).min(span) } else { span * 1e-6 }
}

/// One integration from (t0, y0) to t1 (code time); returns the end state and the crate's step counts.
fn segment<const N: usize>(
    counted: &Counted<'_>,
    t0: f64,
    t1: f64,
    y0: [f64; N],
    options: &Options,
    max_steps: usize,
) -> Result<([f64; N], Statistics)> {
    let ivp = IVP::ode(counted, t0, t1, y0);
    let outcome = match options.method {
        Integrator::Radau5 => ivp
            .method(
                ImplicitRungeKutta::radau5()
                    .rtol(options.rtol)
                    .atol(options.atol)
                    .h0(first_step(counted.system, &y0, t1 - t0))
                    .max_steps(max_steps),
            )
            .solve(),
        Integrator::Bdf => {
            // The crate's automatic first step for BDF fails ("step size too small" at t = 0) on the stiff starts
            // of the tests (e.g. T(0) = 1e±4 T_steady); start instead at 1e-3 of the fastest local time scale,
            // bounded by the infinity norm of the Jacobian (>= its spectral radius).
            let h0 = first_step(counted.system, &y0, t1 - t0);
            ivp.method(
                BackwardDifferentiationFormula::adaptive()
                    .rtol(options.rtol)
                    .atol(options.atol)
                    .h0(h0)
                    .max_steps(max_steps),
            )
            .solve()
        }
        Integrator::Dop853 => ivp
            .method(
                ExplicitRungeKutta::dop853()
                    .rtol(options.rtol)
                    .atol(options.atol)
                    .h0(first_step(counted.system, &y0, t1 - t0))
                    .max_steps(max_steps),
            )
            .solve(),
    };
    let solution = outcome.map_err(|e| integrator_error(method_name(options.method), max_steps, e))?;
    let end = *solution.y.last().ok_or_else(|| Error::Numerical {
        method: method_name(options.method),
        reason: format!(
            "returned no state for the segment t/t0 in [{:.6e}, {:.6e}]",
            t0 * T0_PER_CODE_TIME,
            t1 * T0_PER_CODE_TIME
        ),
    })?;
    let stats = Statistics {
        method: options.method,
        steps: solution.steps.accepted,
        rejected_steps: solution.steps.rejected,
        function_evaluations: 0,
        jacobian_evaluations: 0,
        lu_decompositions: solution.evals.decompositions,
        newton_iterations: solution.evals.newton,
    };
    Ok((end, stats))
}

fn check_options(o: &Options) -> Result<()> {
    for (k, v) in [("rtol", o.rtol), ("atol", o.atol)] {
        if !(v.is_finite() && v > 0.0 && v < 1.0) {
            return Err(Error::field(k, format!("must lie in (0, 1), got {v}")));
        }
    }
    if o.max_steps == 0 {
        return Err(Error::field("max_steps", "must be >= 1"));
    }
    Ok(())
}

fn integrator_error<const N: usize>(
    name: &'static str,
    max_steps: usize,
    e: differential_equations::error::Error<f64, [f64; N]>,
) -> Error {
    use differential_equations::error::Error as E;
    let at = |t: f64, y: &[f64; N]| {
        format!("at t/t0 = {:.6e}, y = (ln T, ln T1/T2, l1, l2[, a3_1, a3_2]) = {y:?}", t * T0_PER_CODE_TIME)
    };
    let reason = match &e {
        E::BadInput { msg } => format!("bad input: {msg}"),
        E::MaxSteps { t, y } => format!("step cap {max_steps} reached {}", at(*t, y)),
        E::StepSize { t, y } => format!("step size underflow {}", at(*t, y)),
        E::Stiffness { t, y } => format!("stiffness detected {}", at(*t, y)),
        E::LinearAlgebra { t, y, msg } => format!("singular Newton matrix ({msg}) {}", at(*t, y)),
        other => format!("{other:?}"),
    };
    Error::Numerical { method: name, reason }
}

/// `n` sample times: t = 0, then n − 1 log-spaced from `until`·10^{−decades} to `until` (all in t_0).
pub fn log_times(until: f64, n: usize, decades: f64) -> Vec<f64> {
    let mut times = vec![0.0];
    if n >= 2 {
        let k = n - 1;
        for j in 0..k {
            let e = if k == 1 { 0.0 } else { -decades * (1.0 - j as f64 / (k - 1) as f64) };
            times.push(until * 10f64.powf(e));
        }
    }
    times
}

/// The HCS fixed point of the (χ_1, λ_1, λ_2) equations and its cooling rate (no bath).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HcsFixedPoint {
    pub chi1: f64,
    pub lambda: [f64; 2],
    /// ζ* = x_1χ_1ζ_1* + x_2χ_2ζ_2* (eq. zeta): d ln T/dτ = −ζ*.
    pub cooling_rate: f64,
    /// Slowest relaxation rate (per unit collision time τ) of (χ_1, λ_1, λ_2) towards the fixed point.
    pub relaxation_rate: f64,
}

/// The fixed point of this module's HCS equations, by Newton from the steady solver's (linearised) HCS; it
/// differs from that one at O(λ²) (module docs).
pub fn hcs_fixed_point(model: &Model) -> Result<HcsFixedPoint> {
    if model.bath.is_some() {
        return Err(Error::Unsupported("hcs_fixed_point: the model has a bath".to_string()));
    }
    let system = Transient::new(model)?;
    let start = steady::solve(model, Approximation::Sonine)?;
    let map = HcsMap(&system);
    let x0 = [start.temperature_ratio.ln(), start.lambda[0], start.lambda[1]];
    let r = newton::solve(&map, &x0, &NewtonOptions::default());
    if !r.converged {
        return Err(Error::NoConvergence {
            solver: "Newton (transient HCS fixed point)",
            iterations: r.iterations,
            residual: r.residual,
            reason: r.reason.to_string(),
        });
    }
    let (_, j) = newton::value_and_jacobian(&map, &SVector::<f64, 3>::from_column_slice(&r.x));
    let rate = slowest_rate(&j)?;
    let y = [0.0, r.x[0], r.x[1], r.x[2]];
    let mut dy = [0.0; 4];
    system.reduced_rhs(&y, &mut dy);
    Ok(HcsFixedPoint {
        chi1: system.kinetics.frame.chis(r.x[0])[0],
        lambda: [r.x[1], r.x[2]],
        cooling_rate: -dy[0],
        relaxation_rate: rate,
    })
}

/// The (χ_1, λ_1, λ_2) part of the time map of the paper's closure without a bath, as equations in
/// (ln(T_1/T_2), λ_1, λ_2) (it does not depend on ln T).
struct HcsMap<'a>(&'a Transient);

impl newton::Equations for HcsMap<'_> {
    fn unknowns(&self) -> usize {
        3
    }

    fn residuals<D: Number>(&self, x: &[D], f: &mut [D]) {
        let y = [x[0] * 0.0, x[0], x[1], x[2]];
        let mut dy = y;
        self.0.reduced_rhs(&y, &mut dy);
        f.copy_from_slice(&dy[1..]);
    }
}

/// min |Re μ| over the eigenvalues μ of a Jacobian that must be stable (all Re μ < 0).
fn slowest_rate<const N: usize>(j: &SMatrix<f64, N, N>) -> Result<f64> {
    let eig = nalgebra::DMatrix::from_column_slice(N, N, j.as_slice()).complex_eigenvalues();
    let mut slowest = f64::INFINITY;
    for mu in eig.iter() {
        if !(mu.re.is_finite() && mu.re < 0.0) {
            return Err(Error::Numerical {
                method: "transient (linear stability)",
                reason: format!("the fixed point is not linearly stable: eigenvalue {mu}"),
            });
        }
        slowest = slowest.min(-mu.re);
    }
    Ok(slowest)
}

/// e-folds of the slowest mode that the default run length covers.
pub const DEFAULT_EFOLDS: f64 = 40.0;

/// A default run length (in t_0) long enough to reach the steady state: [`DEFAULT_EFOLDS`] e-folds of the
/// slowest linear mode at the steady state (driven), or, without a bath, until the collision clock τ has run
/// 20/r e-folds of the slowest (χ_1, λ) mode r of the HCS, τ = (2/ζ*) ln(1 + t/t_H), t_H = 2/(ν(0) ζ*),
/// capped at ln(1 + t/t_H) = 30.
pub fn default_until(model: &Model, initial: &Initial) -> Result<f64> {
    let system = Transient::new(model)?;
    match model.bath {
        Some(_) => {
            let s = steady::solve(model, Approximation::Sonine)?;
            let temperature = s.temperature.expect("driven steady state has a temperature");
            let y = [temperature.ln(), s.temperature_ratio.ln(), s.lambda[0], s.lambda[1]];
            let rate = slowest_rate(&system.jacobian(&y))?; // per code time
            Ok(DEFAULT_EFOLDS / rate * T0_PER_CODE_TIME)
        }
        None => {
            let fp = hcs_fixed_point(model)?;
            let nu0 = system.clock * initial.temperature.sqrt();
            let t_h = 2.0 / (nu0 * fp.cooling_rate);
            let log = (0.5 * DEFAULT_EFOLDS * fp.cooling_rate / fp.relaxation_rate).min(30.0);
            Ok(t_h * log.exp_m1() * T0_PER_CODE_TIME)
        }
    }
}

/// Haff's law of the HCS: T(t) = T_H (1 + t/t_H)^{−2}, i.e. T^{−1/2} linear in t with slope
/// (1/2) n σ_12^{d−1} sqrt(2/m̄) ζ* (per code time). Returns that slope per t_0.
pub fn haff_slope(model: &Model, cooling_rate: f64) -> Result<f64> {
    let system = Transient::new(model)?;
    Ok(0.5 * system.clock * cooling_rate / T0_PER_CODE_TIME)
}
