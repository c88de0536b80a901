//! Simulations estimate the N → ∞ kinetic equation (`enskog::observe`, docs/observables.md): small-N MD and
//! kicked DSMC at a coarse kick interval, Δt = 0.05 t0, reproduce large-N DSMC with the exact bath at the Fig. 1
//! state (φ = 0.00785, σ = 0.01, m1/m2 = 10, α = 0.9, the bath of eq. (35)).
//!
//! Reference: the exact-bath DSMC of docs/observables.md at N = 4000 (two runs), 10⁴ and 10⁵ (dt = 0.02 t0),
//! weighted mean:
//! T1/T2 = [`REFERENCE`] ± [`REFERENCE_ERR`]
//! (`cargo run --release --example observables_scan`).
//!
//! Decision: |T1/T2 − reference| <= t σ, σ the two errors in quadrature, t the two-sided 99 % Student-t
//! quantile with the run's degrees of freedom (R − 1 for MD's R replicas). Each test states the smallest
//! deviation it detects with 80 % power, (t + z_0.8) σ, and asserts it is below 0.008 (the artefact of the
//! former estimators at this state: MD 0.9359 and kicked DSMC 0.9317 at N = 1000, Δt ≤ 0.05 t0, against
//! 0.924). Both tests also apply the decision to the former estimator's reading of the same run and see it
//! rejected: the laboratory frame, the pre-kick instant and MD's per-sample λ ratios for MD; the pre-kick
//! reading for DSMC.

use enskog::edmd::{MdReplica, Observer, Simulation, observables::summarise};
use enskog::scene::Scene;
use enskog::stats::{Estimate, detectable_deviation, two_sided_quantile};

/// Exact-bath DSMC at N >= 4000 (docs/observables.md, particle-number scan), pooled.
const REFERENCE: f64 = 0.92440;
const REFERENCE_ERR: f64 = 0.00018;
/// The former estimators' artefact at this state, which the tests must be able to see.
const ARTEFACT: f64 = 0.008;

fn fig1_with(table: &str) -> Scene {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/fig1.toml")).unwrap();
    Scene::from_toml(&format!("{text}\n{table}\n")).unwrap()
}

/// The decision of the module doc; returns (pass, detectable deviation).
fn decide(name: &str, e: &Estimate) -> (bool, f64) {
    let sigma = e.err.hypot(REFERENCE_ERR);
    let t = two_sided_quantile(0.99, e.dof);
    let detectable = detectable_deviation(sigma, t, 0.8);
    let z = (e.value - REFERENCE) / sigma;
    eprintln!(
        "{name}: T1/T2 {:.5} ± {:.5} ({:?} dof) vs {REFERENCE:.5} ± {REFERENCE_ERR:.5}: z = {z:+.2}, t = {t:.2}, \
         detectable {detectable:.4}",
        e.value, e.err, e.dof
    );
    (z.abs() <= t, detectable)
}

/// The former MD estimator, read from the same run: laboratory-frame T_i at the pre-kick instant (T1/T2 the
/// ratio of the replica's time averages), λ_i the mean of per-sample ratios with the Gaussian factor
/// (N_i d + 2)/(N_i d).
#[derive(Default)]
struct FormerEstimator {
    steady_from: u64,
    sums: [f64; 2],
    lambda: [f64; 2],
    samples: usize,
}

impl Observer for FormerEstimator {
    fn observe(&mut self, k: u64, _: f64, sim: &Simulation) -> enskog::Result<()> {
        if k < self.steady_from {
            return Ok(());
        }
        let d = sim.config.dimension;
        let (mut s2, mut s4, mut n) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        for i in 0..sim.len() {
            let s = sim.state.species(i);
            let v2: f64 = (0..d).map(|a| sim.state.particles[i].v[a].powi(2)).sum();
            s2[s] += v2;
            s4[s] += v2 * v2;
            n[s] += 1.0;
        }
        for s in 0..2 {
            let (m2, m4) = (s2[s] / n[s], s4[s] / n[s]);
            self.sums[s] += sim.config.species[s].mass * m2 / d as f64;
            let kd = n[s] * d as f64;
            self.lambda[s] += 2.0 * (d as f64 * m4 / ((d as f64 + 2.0) * m2 * m2) * (kd + 2.0) / kd - 1.0);
        }
        self.samples += 1;
        Ok(())
    }
}

/// MD at N = 500, Δt = 0.05 t0: 16 replicas of 400 t0 (after 50 t0), on all cores (about 60 CPU-s). The same
/// decision must also reject the Maxwellian theory (T1/T2 0.9337, 0.009 from the reference), which needs a
/// detectable deviation below that effect (asserted).
#[test]
fn small_n_kicked_md_reproduces_large_n_exact_dsmc() {
    let scene = fig1_with(
        "[md]\nparticles = 500\ndt = 0.05\nequilibration = 50.0\nduration = 400.0\nsample_every = 0.5\n\
         replicas = 16\nseed = 21\nnoise = \"gaussian\"\ninitial_temperature = 1.0",
    );
    let spec = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
    let runs: Vec<(enskog::edmd::ReplicaSeries, FormerEstimator)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..spec.replicas as u64)
            .map(|r| {
                let spec = &spec;
                s.spawn(move || {
                    let mut m = MdReplica::start(spec, r).unwrap();
                    let mut former = FormerEstimator { steady_from: spec.plan.steady_from, ..Default::default() };
                    while !m.advance_observed(&mut former).unwrap() {}
                    (m.series, former)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let series: Vec<_> = runs.iter().map(|(s, _)| s.clone()).collect();
    let report = summarise(&spec.config, &series).unwrap();
    let (pass, detectable) = decide("MD (cycle average, centre of mass)", &report.temperature_ratio);
    let former = Estimate::from_independent(&runs.iter().map(|(_, f)| f.sums[0] / f.sums[1]).collect::<Vec<_>>());
    let (former_pass, _) = decide("MD, former estimator (lab frame, pre-kick)", &former);
    let former_lambda: Vec<Estimate> = (0..2)
        .map(|s| {
            Estimate::from_independent(&runs.iter().map(|(_, f)| f.lambda[s] / f.samples as f64).collect::<Vec<_>>())
        })
        .collect();
    eprintln!(
        "lambda: {:.5} ± {:.5}, {:.5} ± {:.5} (former: {:.5}, {:.5}); pre-kick T1/T2 {:.5}",
        report.lambda[0].value,
        report.lambda[0].err,
        report.lambda[1].value,
        report.lambda[1].err,
        former_lambda[0].value,
        former_lambda[1].value,
        report.kick_phases.as_ref().unwrap().pre_kick.temperature_ratio.value
    );
    assert!(detectable < ARTEFACT, "the run cannot see the former artefact: detectable {detectable:.4}");
    assert!(pass, "small-N kicked MD misses the kinetic equation's T1/T2");
    assert!(!former_pass, "the former MD estimator was not rejected");
    let model = scene.to_model().unwrap();
    let maxwellian =
        enskog::steady::solve(&model, enskog::steady::Approximation::Maxwellian).unwrap().temperature_ratio;
    let t = two_sided_quantile(0.99, report.temperature_ratio.dof);
    let z = (report.temperature_ratio.value - maxwellian) / report.temperature_ratio.err;
    eprintln!("Maxwellian theory {maxwellian:.5}: z = {z:+.2}");
    assert!(detectable < (maxwellian - REFERENCE).abs(), "the run cannot see the Maxwellian's error");
    assert!(z.abs() > t, "MD did not reject the Maxwellian theory");
}

/// Kicked DSMC at N = 500, Δt = 0.05 t0: 24 replicas of 400 t0 (about 6 CPU-s).
#[test]
fn small_n_kicked_dsmc_reproduces_large_n_exact_dsmc() {
    let scene = fig1_with(
        "[dsmc]\nparticles = 500\ndt = 0.05\nbath_step = \"kick\"\nequilibration = 50.0\nduration = 400.0\n\
         sample_every = 0.5\nreplicas = 24\nseed = 22",
    );
    let r = enskog::dsmc::run(&scene.dsmc_spec().unwrap()).unwrap();
    // Errors over the 24 replica values (23 dof), the MD test's statistics.
    let e = Estimate { err: r.replica_errors.temperature_ratio, dof: Some(r.replicas - 1), ..r.temperature_ratio };
    let (pass, detectable) = decide("DSMC kick (cycle average, centre of mass)", &e);
    let pre = r.kick_phases.as_ref().unwrap().pre_kick.temperature_ratio;
    let (pre_pass, _) = decide("DSMC kick, pre-kick reading", &Estimate { err: e.err, dof: e.dof, ..pre });
    assert!(detectable < ARTEFACT, "the run cannot see the former artefact: detectable {detectable:.4}");
    assert!(pass, "small-N kicked DSMC misses the kinetic equation's T1/T2");
    assert!(!pre_pass, "the pre-kick reading was not rejected");
}
