//! The Sonine series against DSMC at the Fig. 1 mixture (docs/beyond-sonine.md, Sec. 11): for a3 of the light
//! species, DSMC of the kinetic equation is closer to the series at the default order (K = 6) than to the
//! second Sonine (`sonine2`, linear in lambda and a3).
//!
//! Effect. a3_2 = -0.00871 (series, K = 6) against -0.00780 (sonine2); the long DSMC run of Sec. 8 gives
//! -0.00860 ± 0.00011, 0.000345 from the midpoint (-0.008255) on the series' side: the effect to be seen.
//!
//! Decision: z = (distance from the midpoint towards the series)/s.e. > t, t the one-sided 5 % Student-t
//! quantile with the estimate's degrees of freedom (`bonferroni_t_threshold(0.1, 1, dof)`, two-sided 10 %).
//! The run (4 replicas x 10^4 particles, dt = 0.05 t0, 1500 t0 sampled, the Sec. 8 settings) has
//! s.e. ~1.1e-4, so the smallest detectable distance at 80 % power (`detectable_deviation`) is ~2.8e-4 < 3.45e-4
//! (asserted). Negative control: DSMC of a wrong input (alpha = 0.95, a3_2 about half as large) judged against
//! the alpha = 0.9 theories must be refused.
//!
//! About 80 CPU-s: `cargo test --test sonine_n_dsmc -- --ignored --nocapture`.

use enskog::dsmc;
use enskog::scene::{DsmcRecord, Scene};
use enskog::stats::{Estimate, bonferroni_t_threshold, detectable_deviation};
use enskog::steady::{self, Approximation};

const EFFECT: f64 = 0.000345;

fn closer(d: &Estimate, a: f64, b: f64, t: f64) -> (bool, f64) {
    let z = (a - b).signum() * (d.value - 0.5 * (a + b)) / d.err;
    (z > t, z)
}

#[test]
#[ignore]
fn dsmc_a3_of_the_light_species_is_closer_to_the_series_than_to_sonine2() {
    let mut s = Scene::default_scene();
    s.dsmc = Some(DsmcRecord {
        particles: 10000,
        dt: 0.05,
        equilibration: 100.0,
        duration: 1500.0,
        replicas: 4,
        seed: 2626,
        ..Default::default()
    });
    let model = s.to_model().unwrap();
    let series = steady::solve(&model, Approximation::SonineN).unwrap().a3.unwrap()[1];
    let second = steady::solve(&model, Approximation::Sonine2).unwrap().a3.unwrap()[1];
    let r = dsmc::run(&s.dsmc_spec().unwrap()).unwrap();
    let d = r.sixth_cumulant[1];
    let t = bonferroni_t_threshold(0.1, 1, d.dof);
    let detectable = detectable_deviation(d.err, t, 0.8);
    let (yes, z) = closer(&d, series, second, t);
    println!(
        "a3_2: DSMC {:.5} ± {:.5} (dof {:?}), series K = 6 {series:.5}, sonine2 {second:.5}; z = {z:.2} > {t:.2}? \
         detectable {detectable:.2e} < effect {EFFECT:.2e}",
        d.value, d.err, d.dof
    );
    assert!(detectable < EFFECT, "the run cannot resolve the effect: detectable {detectable:.2e}");
    assert!(yes, "DSMC a3_2 is not closer to the series (z = {z:.2})");
    let mut w = s.clone();
    w.restitution = enskog::scene::RestitutionRecord { alpha: Some(0.95), a11: None, a22: None, a12: None };
    w.dsmc = Some(DsmcRecord { particles: 5000, duration: 300.0, replicas: 2, seed: 2627, ..s.dsmc.clone().unwrap() });
    let wrong = dsmc::run(&w.dsmc_spec().unwrap()).unwrap().sixth_cumulant[1];
    let (accepted, z_wrong) = closer(&wrong, series, second, t);
    println!("control (DSMC at alpha = 0.95): a3_2 {:.5} ± {:.5}, z = {z_wrong:.2}", wrong.value, wrong.err);
    assert!(!accepted, "the decision accepted DSMC of the wrong restitution coefficient");
}
