//! Stiff and extreme scenes: every grid point converges to a residual below 1e-12 or returns a typed error.

use enskog::Error;
use enskog::stability::{PointOutcome, extreme_grid};

#[test]
fn every_extreme_point_converges_or_fails_cleanly() {
    let grid = extreme_grid();
    let mut converged = 0;
    for p in &grid {
        match p.solve() {
            PointOutcome::Converged { temperature_ratio, lambda, residual, .. } => {
                assert!(residual < 1e-12, "{p:?}: residual {residual}");
                assert!(temperature_ratio.is_finite() && temperature_ratio > 0.0, "{p:?}");
                assert!(lambda.iter().all(|l| l.is_finite()), "{p:?}");
                converged += 1;
            }
            PointOutcome::Failed(Error::NoConvergence { residual, .. }) => {
                assert!(!residual.is_nan(), "{p:?}: a failure must report a real residual");
            }
            PointOutcome::Failed(Error::Unsupported(msg)) => {
                // Only the collisionless driven scene is outside the reduced theory.
                assert!(p.volume_fraction == 0.0 && p.driven, "{p:?}: {msg}");
            }
            PointOutcome::Failed(e) => panic!("{p:?}: unexpected error kind {e}"),
        }
    }
    // The bulk of the grid is solvable; a regression that breaks convergence broadly must fail here.
    // (The measured count is recorded in docs/stability.md.)
    assert!(converged * 10 >= grid.len() * 7, "only {converged} of {} points converged", grid.len());
}
