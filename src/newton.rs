//! A small globalised Newton solver over fixed-size vectors. It knows nothing of physics: the caller supplies
//! the residual and its Jacobian (in this crate, from `num-dual`).

use nalgebra::{Const, DimMin, SMatrix, SVector};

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
pub struct NewtonReport<const N: usize> {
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
pub fn solve<const N: usize>(
    mut eval: impl FnMut(&SVector<f64, N>) -> Option<(SVector<f64, N>, SMatrix<f64, N, N>)>,
    x0: SVector<f64, N>,
    options: &NewtonOptions,
) -> NewtonReport<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    let finite = |v: &SVector<f64, N>| v.iter().all(|a| a.is_finite());
    let mut x = x0;
    let mut evaluations = 1;
    let Some((mut f, mut jac)) = eval(&x).filter(|(f, _)| finite(f)) else {
        return NewtonReport {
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
            return NewtonReport { x, residual: norm, iterations: iteration, evaluations, converged: true, reason: "" };
        }
        let Some(mut step) = jac.lu().solve(&(-f)) else {
            return NewtonReport {
                x,
                residual: norm,
                iterations: iteration,
                evaluations,
                converged: false,
                reason: "singular Jacobian",
            };
        };
        if !finite(&step) {
            return NewtonReport {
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
                return NewtonReport {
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
    NewtonReport {
        x,
        residual: norm,
        iterations: options.max_iterations,
        evaluations,
        converged,
        reason: if converged { "" } else { "iteration cap reached" },
    }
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
        let r = solve(eval, Vector2::new(-1.2, 1.0), &NewtonOptions::default());
        assert!(r.converged, "{r:?}");
        assert!((r.x - Vector2::new(1.0, 1.0)).amax() < 1e-12);
    }

    #[test]
    fn reports_failure_without_nan() {
        // x^2 + 1 = 0 has no real root.
        let eval = |v: &nalgebra::Vector1<f64>| {
            Some((nalgebra::Vector1::new(v[0] * v[0] + 1.0), nalgebra::Matrix1::new(2.0 * v[0])))
        };
        let r = solve(eval, nalgebra::Vector1::new(0.5), &NewtonOptions::default());
        assert!(!r.converged);
        assert!(r.residual.is_finite() && r.x[0].is_finite());
    }
}
