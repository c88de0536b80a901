//! The steady state (or HCS) of the Sonine series to order K: Newton on the full system from the Maxwellian
//! state (driven) or from the paper's HCS, and where that fails, continuation in the order: the state of order
//! k - 1 with a_k = 0 starts order k, from the non-linear first Sonine (k = 2) up.

use crate::error::Result;
use crate::model::Model;
use crate::newton::{NewtonOptions, NewtonReport};

use super::{Approximation, Layout, SteadyState, System, check, solve_with};

/// The state of order K ([`super::solve_order`] with `sonine-n`).
pub(super) fn solve(model: &Model, order: usize, options: &NewtonOptions) -> Result<SteadyState> {
    let system = System::with_order(model, Approximation::SonineN, order)?;
    let driven = system.driving.is_some();
    let solver = Approximation::SonineN.solver(driven);
    let (start, mut iterations, mut evaluations) = first_start(model, &system, options)?;
    let mut full = system.solve_stage(true, &start, options);
    if !full.converged && order > 2 {
        let (x, it, ev) = continuation(model, order, options)?;
        iterations += full.iterations + it;
        evaluations += full.evaluations + ev;
        full = system.solve_stage(true, &x, options);
    }
    let full = check(full, solver)?;
    let layout = system.layout(true);
    Ok(system.state(&layout, &full.x, iterations + full.iterations, evaluations + full.evaluations, full.residual))
}

/// The start of the full system and the effort spent on it: driven, the Maxwellian stage (ln tau, ln xi*,
/// Sonine coefficients zero); HCS, the paper's HCS (its lambda_i, the higher coefficients zero).
fn first_start(model: &Model, system: &System, options: &NewtonOptions) -> Result<(Vec<f64>, usize, usize)> {
    let layout = system.layout(true);
    let mut x0 = vec![0.0; layout.unknowns()];
    match layout.ln_xi() {
        Some(ln_xi) => {
            let stage = System::new(model, Approximation::Maxwellian)?;
            let (ln_tau, ln_xi0) = stage.maxwellian_start();
            let loose = NewtonOptions { tolerance: options.tolerance.max(1e-6), ..*options };
            let max =
                check(stage.solve_stage(false, &[ln_tau, ln_xi0], &loose), Approximation::Maxwellian.solver(true))?;
            x0[Layout::LN_TAU] = max.x[0];
            x0[ln_xi] = max.x[1];
            Ok((x0, max.iterations, max.evaluations))
        }
        None => {
            let paper = solve_with(model, Approximation::Sonine, options)?;
            x0[Layout::LN_TAU] = paper.temperature_ratio.ln();
            x0[layout.sonine_index(0)] = paper.lambda[0];
            x0[layout.sonine_index(1)] = paper.lambda[1];
            Ok((x0, paper.iterations, paper.evaluations))
        }
    }
}

/// Orders 2, 3, .., K - 1 in turn, each from the previous state with its new coefficients zero; returns the
/// start of order K (the state of order K - 1 extended by zeros) and the effort.
fn continuation(model: &Model, order: usize, options: &NewtonOptions) -> Result<(Vec<f64>, usize, usize)> {
    let two = System::with_order(model, Approximation::SonineN, 2)?;
    let (mut x, mut iterations, mut evaluations) = first_start(model, &two, options)?;
    for k in 2..order {
        let system = System::with_order(model, Approximation::SonineN, k)?;
        let r: NewtonReport =
            check(system.solve_stage(true, &x, options), Approximation::SonineN.solver(system.driving.is_some()))?;
        iterations += r.iterations;
        evaluations += r.evaluations;
        x = r.x;
        x.extend([0.0, 0.0]);
    }
    Ok((x, iterations, evaluations))
}
