//! The homogeneous cooling state (no bath) after the Maxwellian stage: the full system from the Maxwellian
//! state, or from the paper's HCS, and the fallbacks where Newton does not converge.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::newton::{NewtonOptions, NewtonReport};

use super::{Approximation, Layout, SteadyState, System, check, solve_with};

/// Where the full HCS system starts, and what follows when Newton fails there.
enum Route {
    /// From the Maxwellian state; on failure, from the roots of the HCS equations reduced to ln(T1/T2), which
    /// is exact where the cumulant equations are linear in lambda.
    Scan,
    /// From the Maxwellian state; on failure, from the paper's HCS (which differs by the O(lambda^2) terms).
    FromPaperOnFailure,
    /// From the paper's HCS, the higher Sonine coefficients zero.
    FromPaper,
}

impl Approximation {
    /// The route of the full HCS system; `None` where the steady state has no Sonine unknowns (the Maxwellian
    /// state is the answer).
    fn hcs_route(self) -> Option<Route> {
        match self {
            Approximation::Maxwellian => None,
            Approximation::Sonine | Approximation::Printed => Some(Route::Scan),
            Approximation::SonineNonlinear => Some(Route::FromPaperOnFailure),
            Approximation::Sonine2 | Approximation::SonineN => Some(Route::FromPaper),
        }
    }
}

/// The full HCS system of `system` after the Maxwellian stage `max`.
pub(super) fn solve(
    model: &Model,
    system: &System,
    max: &NewtonReport,
    options: &NewtonOptions,
) -> Result<SteadyState> {
    let layout = system.layout(true);
    let solver = system.approximation.solver(false);
    let from_maxwellian = || {
        let mut x0 = vec![0.0; layout.unknowns()];
        x0[Layout::LN_TAU] = max.x[Layout::LN_TAU];
        system.solve_stage(true, &x0, options)
    };
    let full = match system.approximation.hcs_route() {
        None => return Ok(system.state(&system.layout(false), &max.x, max.iterations, max.evaluations, max.residual)),
        Some(Route::FromPaper) => {
            let paper = solve_with(model, Approximation::Sonine, options)?;
            let full = check(system.solve_stage(true, &paper_start(&paper, &layout), options), solver)?;
            let (iterations, evaluations) = (paper.iterations + full.iterations, paper.evaluations + full.evaluations);
            return Ok(system.state(&layout, &full.x, iterations, evaluations, full.residual));
        }
        Some(Route::FromPaperOnFailure) => {
            let full = from_maxwellian();
            if full.converged { full } else { restart_from_paper(model, system, &layout, full, options)? }
        }
        Some(Route::Scan) => {
            let full = from_maxwellian();
            if full.converged { full } else { restart_from_scan(system, max.x[Layout::LN_TAU], full, options)? }
        }
    };
    let full = check(full, solver)?;
    let (iterations, evaluations) = (max.iterations + full.iterations, max.evaluations + full.evaluations);
    Ok(system.state(&layout, &full.x, iterations, evaluations, full.residual))
}

/// The unknowns of `layout` at the paper's HCS: its ln(T1/T2) and lambda_i, the higher Sonine coefficients zero.
fn paper_start(paper: &SteadyState, layout: &Layout) -> Vec<f64> {
    let mut x0 = vec![0.0; layout.unknowns()];
    x0[Layout::LN_TAU] = paper.temperature_ratio.ln();
    x0[layout.sonine_index(0)] = paper.lambda[0];
    x0[layout.sonine_index(1)] = paper.lambda[1];
    x0
}

/// Newton again from the paper's HCS after the failed solve `failed`; where that fails too the closure's HCS
/// branch has probably ended in a fold (docs/beyond-sonine.md, "Where the non-linear closure has no HCS state").
fn restart_from_paper(
    model: &Model,
    system: &System,
    layout: &Layout,
    failed: NewtonReport,
    options: &NewtonOptions,
) -> Result<NewtonReport> {
    let paper = solve_with(model, Approximation::Sonine, options)?;
    let again = system.solve_stage(true, &paper_start(&paper, layout), options);
    if !again.converged {
        return Err(Error::NoConvergence {
            solver: "Newton (Sonine HCS)",
            iterations: failed.iterations + again.iterations,
            residual: again.residual,
            reason: format!(
                "{}; the non-linear closure probably has no HCS root here: Newton stalls at a positive \
                 residual, as past the fold of its branch, where the linear closure gives lambda = \
                 ({:.3}, {:.3}) (the Sonine expansion has broken down; see docs/beyond-sonine.md)",
                again.reason, paper.lambda[0], paper.lambda[1]
            ),
        });
    }
    Ok(NewtonReport { iterations: failed.iterations + again.iterations, ..again })
}

/// Newton from each root of the HCS equations reduced to ln(T1/T2) (then from up to four poles) after the failed
/// solve `failed`, until one converges; the iterations of every attempt are counted.
fn restart_from_scan(
    system: &System,
    ln_tau_max: f64,
    failed: NewtonReport,
    options: &NewtonOptions,
) -> Result<NewtonReport> {
    let (roots, poles) = brackets(system, ln_tau_max);
    let n_roots = roots.len();
    let mut full = failed;
    for start in roots.into_iter().chain(poles.iter().take(4).cloned()) {
        let again = system.solve_stage(true, &start, options);
        full = NewtonReport { iterations: full.iterations + again.iterations, ..again };
        if full.converged {
            break;
        }
    }
    if !full.converged && n_roots == 0 {
        return Err(Error::NoConvergence {
            solver: "Newton (Sonine HCS)",
            iterations: full.iterations,
            residual: full.residual,
            reason: format!(
                "the first-Sonine HCS equations have no root for T1/T2 in [e^-40, e^40] (the reduced \
                 equation in T1/T2 changes sign only through {} poles of lambda(T1/T2)): the Sonine \
                 approximation breaks down here",
                poles.len()
            ),
        });
    }
    Ok(full)
}

/// lambda(ln tau) from the HCS cumulant equations, which are linear in lambda for the closures of
/// [`Route::Scan`], and the HCS residual there.
fn profile(system: &System, ln_tau: f64) -> Option<(f64, [f64; 2])> {
    let residuals = |lambda: [f64; 2]| {
        let mut f = [0.0; 3];
        system.residuals(ln_tau, &lambda, 0.0, &mut f);
        f
    };
    let (b0, b1, b2) = (residuals([0.0; 2]), residuals([1.0, 0.0]), residuals([0.0, 1.0]));
    let a = nalgebra::Matrix2::new(b1[1] - b0[1], b2[1] - b0[1], b1[2] - b0[2], b2[2] - b0[2]);
    let l = a.lu().solve(&nalgebra::Vector2::new(-b0[1], -b0[2]))?;
    let lambda = [l[0], l[1]];
    let h = residuals(lambda)[0];
    (h.is_finite() && lambda.iter().all(|v| v.is_finite())).then_some((h, lambda))
}

/// Scan ln(T1/T2) in [-40, 40] for sign changes of the reduced HCS equation and bisect each, nearest to the
/// Maxwellian root `ln_tau_max` first. Returns the starts (ln tau, lambda_1, lambda_2) at (roots, poles): a
/// sign change through a pole of lambda(tau) is not a root, but Newton may still find a root pair next to it
/// that the scan stepped over.
fn brackets(system: &System, ln_tau_max: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let grid: Vec<(f64, f64)> =
        (-160..=160).filter_map(|k| profile(system, k as f64 * 0.25).map(|(h, _)| (k as f64 * 0.25, h))).collect();
    let mut brackets: Vec<(f64, f64, f64)> =
        grid.windows(2).filter(|w| w[0].1.signum() != w[1].1.signum()).map(|w| (w[0].0, w[1].0, w[0].1)).collect();
    brackets.sort_by(|a, b| (a.0 - ln_tau_max).abs().total_cmp(&(b.0 - ln_tau_max).abs()));
    let (mut roots, mut poles) = (Vec::new(), Vec::new());
    for (mut lo, mut hi, mut f_lo) in brackets {
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            match profile(system, mid) {
                Some((f, _)) if f.signum() == f_lo.signum() => {
                    lo = mid;
                    f_lo = f;
                }
                Some(_) => hi = mid,
                None => break,
            }
            if hi - lo < 1e-15 * (1.0 + lo.abs()) {
                break;
            }
        }
        let ln_tau = 0.5 * (lo + hi);
        match profile(system, ln_tau) {
            Some((h, lambda)) if h.abs() < 1e-9 => roots.push(vec![ln_tau, lambda[0], lambda[1]]),
            Some((_, lambda)) => poles.push(vec![ln_tau, lambda[0], lambda[1]]),
            None => {}
        }
    }
    (roots, poles)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinetics::Closure;
    use crate::scene::Scene;

    /// The HCS has a full system exactly where the closure solves for its Sonine coefficients (as driven).
    #[test]
    fn a_route_exactly_where_the_closure_has_steady_unknowns() {
        let p = Scene::default_scene().to_model().unwrap().collision_parameters();
        for a in [
            Approximation::Maxwellian,
            Approximation::Sonine,
            Approximation::Printed,
            Approximation::SonineNonlinear,
            Approximation::Sonine2,
            Approximation::SonineN,
        ] {
            assert_eq!(a.hcs_route().is_some(), a.closure(&p).steady_sonine(), "{a:?}");
        }
    }
}
