//! A small globalised Newton solver. It knows nothing of physics: the caller supplies the residual, written
//! once over any number type ([`Equations`]), and the Jacobian comes from `num-dual`.
//!
//! The unknowns are a run-time number of components ([`solve`]); the iteration itself runs on fixed-size
//! vectors ([`solve_fixed`]), whose length [`with_const_len`] picks from the run-time one. Fixed sizes keep
//! the dual numbers `Copy` (the kinetics is written over `Copy` numbers) and free of heap allocation, and they
//! keep nalgebra's size-specialised arithmetic, so results do not depend on how the size was chosen.

use nalgebra::{Const, DimMin, SMatrix, SVector};
use num_dual::jacobian;

use crate::number::Number;

/// The largest number of unknowns [`solve`] (and `transient`) accept: (ln T or ln ξ*, ln(T_1/T_2)) and up to
/// fourteen Sonine coefficients (the Sonine series to order K = 8 has 2(K - 1)).
pub const MAX_UNKNOWNS: usize = 16;

/// `$body` with the constant `$n: usize` equal to the run-time length `$len` when 1 ≤ `$len` ≤
/// [`MAX_UNKNOWNS`], else `$beyond`.
macro_rules! with_const_len {
    ($len:expr, $n:ident => $body:expr, beyond => $beyond:expr) => {
        match $len {
            1 => {
                const $n: usize = 1;
                $body
            }
            2 => {
                const $n: usize = 2;
                $body
            }
            3 => {
                const $n: usize = 3;
                $body
            }
            4 => {
                const $n: usize = 4;
                $body
            }
            5 => {
                const $n: usize = 5;
                $body
            }
            6 => {
                const $n: usize = 6;
                $body
            }
            7 => {
                const $n: usize = 7;
                $body
            }
            8 => {
                const $n: usize = 8;
                $body
            }
            9 => {
                const $n: usize = 9;
                $body
            }
            10 => {
                const $n: usize = 10;
                $body
            }
            11 => {
                const $n: usize = 11;
                $body
            }
            12 => {
                const $n: usize = 12;
                $body
            }
            13 => {
                const $n: usize = 13;
                $body
            }
            14 => {
                const $n: usize = 14;
                $body
            }
            15 => {
                const $n: usize = 15;
                $body
            }
            16 => {
                const $n: usize = 16;
                $body
            }
            _ => $beyond,
        }
    };
}
#[cfg(feature = "ode")]
pub(crate) use with_const_len;

/// A square system F(x) = 0, evaluable on any [`Number`] type (`f64`, dual numbers for the Jacobian).
pub trait Equations {
    /// The number of unknowns and of equations.
    fn unknowns(&self) -> usize;
    /// F(x) into `f`; `x` and `f` have [`Equations::unknowns`] components and every component of `f` is written.
    fn residuals<D: Number>(&self, x: &[D], f: &mut [D]);
}

/// F(x) and its Jacobian at x, by forward-mode dual numbers.
pub fn value_and_jacobian<const N: usize, E: Equations>(
    equations: &E,
    x: &SVector<f64, N>,
) -> (SVector<f64, N>, SMatrix<f64, N, N>) {
    jacobian(
        |v| {
            let mut f = v;
            equations.residuals(v.as_slice(), f.as_mut_slice());
            f
        },
        x,
    )
}

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Converged when the max-norm of the residual is below this.
    pub tolerance: f64,
    /// Iteration cap.
    pub max_iterations: usize,
    /// Largest max-norm of a Newton step (a trust cap in the unknowns' units).
    pub max_step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions { tolerance: 1e-13, max_iterations: 200, max_step: 2.0 }
    }
}

/// What the solver did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedReport<const N: usize> {
    pub x: SVector<f64, N>,
    /// Max-norm of the residual at `x`.
    pub residual: f64,
    pub iterations: usize,
    /// Residual + Jacobian evaluations.
    pub evaluations: usize,
    pub converged: bool,
    /// Why it stopped when not converged.
    pub reason: &'static str,
}

/// Solve F(x) = 0 from `x0`. `eval` returns (F, dF/dx) or `None` where x is outside the domain.
/// Globalised by a backtracking line search on |F|^2 and a cap on the step length.
pub fn solve_fixed<const N: usize>(
    mut eval: impl FnMut(&SVector<f64, N>) -> Option<(SVector<f64, N>, SMatrix<f64, N, N>)>,
    x0: SVector<f64, N>,
    options: &NewtonOptions,
) -> FixedReport<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let finite = |v: &SVector<f64, N>| v.iter().all(|a| a.is_finite());
    let mut x = x0;
    let mut evaluations = 1;
    let Some((mut f, mut jac)) = eval(&x).filter(|(f, _)| finite(f)) else {
        return FixedReport {
            x,
            residual: f64::INFINITY,
            iterations: 0,
            evaluations,
            converged: false,
            reason: "start outside the domain",
        };
    };
    let mut norm = f.amax();
    for iteration in 0..options.max_iterations {
        if norm < options.tolerance {
            return FixedReport { x, residual: norm, iterations: iteration, evaluations, converged: true, reason: "" };
        }
        let Some(mut step) = jac.lu().solve(&(-f)) else {
            return FixedReport {
                x,
                residual: norm,
                iterations: iteration,
                evaluations,
                converged: false,
                reason: "singular Jacobian",
            };
        };
        if !finite(&step) {
            return FixedReport {
                x,
                residual: norm,
                iterations: iteration,
                evaluations,
                converged: false,
                reason: "non-finite Newton step",
            };
        }
        let length = step.amax();
        if length > options.max_step {
            step *= options.max_step / length;
        }
        // Backtracking on phi(t) = |F(x + t step)|^2 / 2 with Armijo constant 1e-4.
        let phi0 = 0.5 * f.norm_squared();
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            let trial = x + step * t;
            evaluations += 1;
            if let Some((ft, jt)) = eval(&trial).filter(|(ft, _)| finite(ft)) {
                let phi = 0.5 * ft.norm_squared();
                if phi <= (1.0 - 2e-4 * t) * phi0 || ft.amax() < options.tolerance {
                    accepted = Some((trial, ft, jt));
                    break;
                }
            }
            t *= 0.5;
        }
        match accepted {
            Some((xn, fn_, jn)) => {
                x = xn;
                f = fn_;
                jac = jn;
                norm = f.amax();
            }
            None => {
                let reason = if norm < 1e3 * options.tolerance {
                    "line search stalled at round-off level"
                } else {
                    "line search failed"
                };
                return FixedReport {
                    x,
                    residual: norm,
                    iterations: iteration + 1,
                    evaluations,
                    converged: false,
                    reason,
                };
            }
        }
    }
    let converged = norm < options.tolerance;
    FixedReport {
        x,
        residual: norm,
        iterations: options.max_iterations,
        evaluations,
        converged,
        reason: if converged { "" } else { "iteration cap reached" },
    }
}

/// What the solver did.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonReport {
    pub x: Vec<f64>,
    /// Max-norm of the residual at `x`.
    pub residual: f64,
    pub iterations: usize,
    /// Residual + Jacobian evaluations.
    pub evaluations: usize,
    pub converged: bool,
    /// Why it stopped when not converged.
    pub reason: &'static str,
}

impl<const N: usize> From<FixedReport<N>> for NewtonReport {
    fn from(r: FixedReport<N>) -> NewtonReport {
        NewtonReport {
            x: r.x.as_slice().to_vec(),
            residual: r.residual,
            iterations: r.iterations,
            evaluations: r.evaluations,
            converged: r.converged,
            reason: r.reason,
        }
    }
}

/// Solve `equations` = 0 from `x0` ([`solve_fixed`] with the num-dual Jacobian). More than [`MAX_UNKNOWNS`]
/// unknowns (or none) is reported as not converged, at `x0`.
pub fn solve<E: Equations>(equations: &E, x0: &[f64], options: &NewtonOptions) -> NewtonReport {
    assert_eq!(x0.len(), equations.unknowns(), "one start value per unknown");
    with_const_len!(x0.len(), N => {
        let eval = |x: &SVector<f64, N>| Some(value_and_jacobian(equations, x));
        solve_fixed(eval, SVector::<f64, N>::from_column_slice(x0), options).into()
    }, beyond => NewtonReport {
        x: x0.to_vec(),
        residual: f64::INFINITY,
        iterations: 0,
        evaluations: 0,
        converged: false,
        reason: "the number of unknowns is outside 1 ..= newton::MAX_UNKNOWNS",
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    #[test]
    fn solves_rosenbrock_gradient_system() {
        // F = (10 (y - x^2), 1 - x): root (1, 1); a classic test for globalisation.
        let eval = |v: &Vector2<f64>| {
            let (x, y) = (v[0], v[1]);
            Some((Vector2::new(10.0 * (y - x * x), 1.0 - x), Matrix2::new(-20.0 * x, 10.0, -1.0, 0.0)))
        };
        let r = solve_fixed(eval, Vector2::new(-1.2, 1.0), &NewtonOptions::default());
        assert!(r.converged, "{r:?}");
        assert!((r.x - Vector2::new(1.0, 1.0)).amax() < 1e-12);
    }

    #[test]
    fn reports_failure_without_nan() {
        // x^2 + 1 = 0 has no real root.
        let eval = |v: &nalgebra::Vector1<f64>| {
            Some((nalgebra::Vector1::new(v[0] * v[0] + 1.0), nalgebra::Matrix1::new(2.0 * v[0])))
        };
        let r = solve_fixed(eval, nalgebra::Vector1::new(0.5), &NewtonOptions::default());
        assert!(!r.converged);
        assert!(r.residual.is_finite() && r.x[0].is_finite());
    }
}
