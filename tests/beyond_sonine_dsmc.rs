//! The second Sonine approximation against DSMC at the Fig. 1 mixture (docs/beyond-sonine.md,
//! Sec. 8): for the cumulant of the light species, lambda_2 (eq. (26) [eq:26]), DSMC of the kinetic equation
//! is closer to the second Sonine than to the paper's first Sonine.
//!
//! Effect. First Sonine lambda_2 = -0.04089, second Sonine -0.04480 (docs/beyond-sonine.md, Sec. 5); the long
//! DSMC run of docs/dsmc.md gives -0.04599 ± 0.00026, so the first-Sonine error is +0.0051 and the second-Sonine
//! one +0.0012. "Closer to the second" means DSMC lies on the second-Sonine side of the midpoint
//! (-0.04285); the expected distance from it, the effect the test must see, is 0.0031.
//!
//! Decision: z = (midpoint - lambda_2,DSMC)/s.e. > t, t = `bonferroni_threshold(1e-3, 1)` (3.29). The run
//! (4 replicas x 5000 particles, dt = 0.05 t0, 600 t0 sampled) has s.e. ~6.6e-4, so the smallest detectable
//! distance (`stats::detectable_deviation`, 80 % power) is ~2.7e-3 < 3.1e-3 (asserted). The negative
//! control feeds the same decision a wrong input: DSMC of the mixture at alpha = 0.95 (lambda_2 about -0.036,
//! on the first-Sonine side of the alpha = 0.9 midpoint by about 0.007), judged against the alpha = 0.9
//! theories, must be refused; a decision that accepted any DSMC value, or had its sign reversed, fails it.

use enskog::dsmc;
use enskog::scene::{DsmcRecord, Scene};
use enskog::stats::{Estimate, bonferroni_threshold, detectable_deviation};
use enskog::steady::{self, Approximation};

/// The expected distance of DSMC's lambda_2 from the first/second-Sonine midpoint (long run of docs/dsmc.md).
const EFFECT: f64 = 0.0031;

/// Is the estimate significantly closer to `a` than to `b` (on a's side of the midpoint by more than t s.e.)?
fn closer(d: &Estimate, a: f64, b: f64, t: f64) -> (bool, f64) {
    let z = (a - b).signum() * (d.value - 0.5 * (a + b)) / d.err;
    (z > t, z)
}

#[test]
fn dsmc_lambda2_is_closer_to_second_than_to_first_sonine_at_fig1() {
    let mut s = Scene::default_scene(); // scenes/fig1.toml
    s.dsmc = Some(DsmcRecord {
        particles: 5000,
        dt: 0.05,
        equilibration: 100.0,
        duration: 600.0,
        replicas: 4,
        seed: 1212,
        ..Default::default()
    });
    let model = s.to_model().unwrap();
    let first = steady::solve(&model, Approximation::Sonine).unwrap().lambda[1];
    let second = steady::solve(&model, Approximation::Sonine2).unwrap().lambda[1];
    let r = dsmc::run(&s.dsmc_spec().unwrap()).unwrap();
    let d = r.lambda[1];
    let t = bonferroni_threshold(1e-3, 1);
    let detectable = detectable_deviation(d.err, t, 0.8);
    let (yes, z) = closer(&d, second, first, t);
    println!(
        "lambda2: DSMC {:.5} ± {:.5}, first Sonine {first:.5} (error {:+.5}), second Sonine {second:.5} (error {:+.5}); \
         z = {z:.2} > {t:.2}? detectable {detectable:.2e} < effect {EFFECT:.2e}",
        d.value,
        d.err,
        first - d.value,
        second - d.value
    );
    assert!(detectable < EFFECT, "the run cannot resolve the effect: detectable {detectable:.2e}");
    assert!(yes, "DSMC lambda_2 is not closer to the second Sonine (z = {z:.2})");
    // Negative control: DSMC of a wrong input (alpha = 0.95) against the alpha = 0.9 theories is refused.
    let mut w = s.clone();
    w.restitution = enskog::scene::RestitutionRecord { alpha: Some(0.95), a11: None, a22: None, a12: None };
    w.dsmc = Some(DsmcRecord { particles: 4000, duration: 300.0, replicas: 2, seed: 1213, ..s.dsmc.clone().unwrap() });
    let wrong = dsmc::run(&w.dsmc_spec().unwrap()).unwrap().lambda[1];
    let (accepted, z_wrong) = closer(&wrong, second, first, t);
    println!("control (DSMC at alpha = 0.95): lambda2 {:.5} ± {:.5}, z = {z_wrong:.2}", wrong.value, wrong.err);
    assert!(!accepted, "the decision accepted DSMC of the wrong restitution coefficient");
}
