//! Validation of the homogeneous DSMC (`enskog::dsmc`): limits with known answers, symmetries, the
//! undriven single gas against van Noije-Ernst, the measured cooling rates against the Appendix, and the
//! Fig. 1 mixture against the first-Sonine theory. Every statistical test states the smallest deviation it
//! can detect (`stats::detectable_deviation`, 80 % power at its threshold) and checks that it is smaller
//! than the effect it is meant to see. Long comparisons are `#[ignore]`d; run them with
//! `cargo test --release --test dsmc -- --ignored --nocapture`.

use enskog::dsmc::{self, Report};
use enskog::mixture::gamma_half;
use enskog::moments::closed;
use enskog::scene::Scene;
use enskog::stats::{Estimate, bonferroni_threshold, detectable_deviation};
use enskog::steady::{self, Approximation};

/// A scene from its physics and `[dsmc]` lines.
#[allow(clippy::too_many_arguments)]
fn scene(
    d: usize,
    phi: f64,
    m: [f64; 2],
    x1: f64,
    alpha: f64,
    bath: Option<(f64, f64, f64, f64)>,
    dsmc: &str,
) -> Scene {
    let bath = bath.map_or(String::new(), |(g, xi, b, l)| {
        format!("[bath]\ngamma_b = {g}\nxi_b2 = {xi}\nbeta = {b}\nlambda = {l}\n")
    });
    let contact = if d == 3 {
        "bmcsl"
    } else if d == 2 {
        "disks"
    } else {
        "dilute"
    };
    let text = format!(
        "dimension = {d}\nvolume_fraction = {phi}\n[[species]]\nmass = {}\ndiameter = 0.01\nmole_fraction = {x1}\n\
         [[species]]\nmass = {}\ndiameter = 0.01\nmole_fraction = {}\n[restitution]\nalpha = {alpha}\n{bath}\
         [contact]\nmodel = \"{contact}\"\n[dsmc]\n{dsmc}\n",
        m[0],
        m[1],
        1.0 - x1
    );
    Scene::from_toml(&text).unwrap()
}

fn run(scene: &Scene) -> Report {
    dsmc::run(&scene.dsmc_spec().unwrap()).unwrap()
}

/// Assert |estimate - reference| <= threshold * err, after checking that the test can see `effect`.
fn within(name: &str, e: &Estimate, reference: f64, threshold: f64, effect: f64) {
    let detectable = detectable_deviation(e.err, threshold, 0.8);
    println!(
        "{name}: {:.6} ± {:.6} vs {reference:.6} (z = {:.2}; detectable {detectable:.2e} < effect {effect:.2e})",
        e.value,
        e.err,
        e.z(reference)
    );
    assert!(detectable < effect, "{name}: detectable deviation {detectable:.3e} is not below the effect {effect:.3e}");
    assert!(e.z(reference).abs() <= threshold, "{name}: {:.6} ± {:.6} vs {reference:.6}", e.value, e.err);
}

/// Elastic collisions with the bath (beta = 1, lambda = 2: every bare temperature is xi_b^2/(2 gamma_b) = 1):
/// the stationary state is the Maxwellian at T_i = xi_b^2 m_i^{1+beta-lambda}/(2 gamma_b), lambda_i = a3_i = 0,
/// for any dt (both split operators preserve it). Effects it must see: those of inelasticity (alpha = 0.9
/// gives lambda_2 = -0.045 and lowers T by 70 %; the test resolves 0.02 in lambda and 5 % in T).
#[test]
fn elastic_with_bath_is_maxwellian_at_the_bath_temperature() {
    let s = scene(
        3,
        0.00785,
        [10.0, 1.0],
        0.5,
        1.0,
        Some((0.1, 0.2, 1.0, 2.0)),
        "particles = 4000\ndt = 0.5\nequilibration = 100.0\nduration = 400.0\nreplicas = 2\nseed = 11",
    );
    let r = run(&s);
    let t = bonferroni_threshold(1e-3, 6);
    let bare = enskog::bath::Bath::PAPER_MD.bare_temperature(10.0);
    within("T1", &r.partial_temperatures[0], bare, t, 0.05);
    within("T2", &r.partial_temperatures[1], 1.0, t, 0.05);
    within("lambda1", &r.lambda[0], 0.0, t, 0.02);
    within("lambda2", &r.lambda[1], 0.0, t, 0.02);
    within("a3_1", &r.sixth_cumulant[0], 0.0, t, 0.03);
    within("a3_2", &r.sixth_cumulant[1], 0.0, t, 0.03);
    // Elastic: no energy is lost in collisions (the species exchange energy, on average none at equal T_i).
    assert!(r.cooling_rate.value.abs() < 1e-9, "{:?}", r.cooling_rate);
    within("zeta1*", &r.zeta[0], 0.0, t, 0.01);
    within("zeta2*", &r.zeta[1], 0.0, t, 0.01);
    // The Maxwellian collision frequency per particle, n K <|g|> summed over partners (per t0):
    // <|g_ij|> = (8 T (1/m_i + 1/m_j) / pi)^{1/2} at T_i = T_j = T = 1.
    let spec = s.dsmc_spec().unwrap();
    let x = spec.mole_fraction();
    let g = |i: usize, j: usize| (8.0 * (1.0 / spec.mass[i] + 1.0 / spec.mass[j]) / std::f64::consts::PI).sqrt();
    let nu: f64 = (0..2)
        .map(|i| x[i] * (0..2).map(|j| x[j] * spec.number_density * spec.kernel[i][j] * g(i, j)).sum::<f64>())
        .sum::<f64>()
        / dsmc::T0_PER_CODE_TIME;
    within("collision rate", &r.collision_rate, nu, t, 0.01 * nu);
    // The same comparison fails on a wrong reference 5 % off (the documented negative control).
    assert!(r.partial_temperatures[1].z(1.05).abs() > t, "a 5 % wrong bath temperature must be detected");
}

/// Mechanically equal species (same mass, size, alpha) are one gas: T1/T2 = 1, lambda_1 = lambda_2, and both
/// Effect to see: the T1/T2 - 1 ~ 0.07 of the Fig. 1 mixture and the lambda_1 - lambda_2 ~ 0.03 of a mass
/// ratio 4 (0.02 resolved).
#[test]
fn mechanically_equal_species_are_one_gas() {
    let s = scene(
        3,
        0.1,
        [1.0, 1.0],
        0.3,
        0.8,
        Some((0.1, 0.2, 1.0, 2.0)),
        "particles = 4000\ndt = 0.05\nequilibration = 50.0\nduration = 250.0\nreplicas = 2\nseed = 12",
    );
    let r = run(&s);
    let t = bonferroni_threshold(1e-3, 2);
    within("T1/T2", &r.temperature_ratio, 1.0, t, 0.07);
    within("lambda1 - lambda2", &r.lambda[0].minus(&r.lambda[1]), 0.0, t, 0.02);
}

/// Relabelling species 1 <-> 2 swaps the outputs: T1/T2 -> T2/T1, lambda_1 <-> lambda_2, zeta_1* <-> zeta_2*
/// (independent runs: compared within combined errors). Effects to see: a 1 % change of T1/T2, the 0.03
/// between lambda_1 and lambda_2 (0.02 resolved), 5 % of zeta_1*.
#[test]
fn relabelling_swaps_the_outputs() {
    let run_with = |m: [f64; 2], x1: f64| {
        run(&scene(
            3,
            0.00785,
            m,
            x1,
            0.9,
            Some((0.1, 0.2, 1.0, 2.0)),
            "particles = 4000\ndt = 0.05\nequilibration = 100.0\nduration = 300.0\nreplicas = 2\nseed = 13",
        ))
    };
    let a = run_with([4.0, 1.0], 0.3);
    let b = run_with([1.0, 4.0], 0.7);
    let t = bonferroni_threshold(1e-3, 3);
    let inv = b.temperature_ratio.map(|x| 1.0 / x, 1.0 / b.temperature_ratio.value.powi(2));
    within("T1/T2 vs 1/(T2/T1)", &a.temperature_ratio.minus(&inv), 0.0, t, 0.01);
    within("lambda1 vs swapped lambda2", &a.lambda[0].minus(&b.lambda[1]), 0.0, t, 0.02);
    within("zeta1* vs swapped zeta2*", &a.zeta[0].minus(&b.zeta[1]), 0.0, t, 0.05 * a.zeta[0].value);
}

/// van Noije & Ernst, Granular Matter 1, 57 (1998), eq. for the first-Sonine a2 of the HCS of one gas.
fn van_noije_ernst_a2(d: f64, alpha: f64) -> f64 {
    16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha)
        / (9.0 + 24.0 * d - alpha * (41.0 - 8.0 * d) + 30.0 * alpha * alpha * (1.0 - alpha))
}

/// The undriven single gas (two mechanically equal species), d = 2 and 3, alpha = 0.8, in scaled variables,
/// against van Noije & Ernst's first-Sonine values: a2 (= lambda/2) and zeta* = zeta_0 (1 + 3 a2/16) with
/// zeta_0 = sqrt 2 pi^{(d-1)/2} g (1 - alpha^2)/(d Gamma(d/2)) for v0 = sqrt(2T/m) (the mixture's v0 uses
/// m̄ = m/2: zeta*_mixture = zeta*_vNE / sqrt 2; g the contact value). a2 is held against the toolkit's second
/// Sonine (`Approximation::Sonine2`) with an allowance for the truncation fixed by the theory alone, not by the
/// run: the size of the last correction, |a2(second) - a2(first)| (1.5e-3 in d = 3, 2.8e-3 in d = 2 at
/// alpha = 0.8), added to the statistical band; for zeta*, where a2 enters only through 3 a2/16, 0.5 %.
/// Independently of the truncation, zeta*
/// must equal zeta_0 (1 + 3 a2/16) at the *measured* a2 within 0.3 % (the linear relation; a3 and a2^2 terms
/// are smaller). Effect to see: a2 itself, the departure from the Maxwellian.
#[test]
fn homogeneous_cooling_state_of_one_gas_matches_van_noije_ernst() {
    for d in [2usize, 3] {
        let s = scene(
            d,
            0.00785,
            [1.0, 1.0],
            0.5,
            0.8,
            None,
            &format!(
                "particles = 4000\ndt = 0.05\nequilibration = 20.0\nduration = 200.0\nsample_every = 0.5\nreplicas = 2\nseed = {}",
                20 + d
            ),
        );
        let r = run(&s);
        let model = s.to_model().unwrap();
        let df = d as f64;
        let a2_ref = van_noije_ernst_a2(df, 0.8);
        // Both species are the same gas: pool their a2 and a3.
        let pool = |e: &[Estimate; 2], f: f64| Estimate {
            value: f * (e[0].value + e[1].value),
            err: f * e[0].err.hypot(e[1].err),
            dof: None,
        };
        let a2 = pool(&r.lambda, 0.25);
        let a3 = pool(&r.sixth_cumulant, 0.5);
        let zeta0 =
            std::f64::consts::SQRT_2 * std::f64::consts::PI.powf((df - 1.0) / 2.0) * model.contact[0][0] * (1.0 - 0.64)
                / (df * gamma_half(d))
                / std::f64::consts::SQRT_2;
        let zeta_ref = zeta0 * (1.0 + 3.0 * a2_ref / 16.0);
        let t = bonferroni_threshold(1e-3, 6);
        let band = |e: &Estimate, allowance: f64| Estimate { err: e.err.hypot(allowance / t), ..*e };
        println!(
            "d = {d}: a2 = {:.5} ± {:.5} (vNE {a2_ref:.5}, DSMC - vNE = {:+.1} %), a3 = {:.5} ± {:.5}, zeta* = {:.5} ± {:.5} (vNE {zeta_ref:.5})",
            a2.value,
            a2.err,
            100.0 * (a2.value - a2_ref) / a2_ref.abs(),
            a3.value,
            a3.err,
            r.cooling_rate.value,
            r.cooling_rate.err
        );
        let second = 0.5 * steady::solve(&model, Approximation::Sonine2).unwrap().lambda[0];
        let allowance = (second - a2_ref).abs();
        println!("d = {d}: second-Sonine a2 {second:.5}, allowance {allowance:.5}");
        within(&format!("d={d} a2"), &band(&a2, allowance), second, t, a2_ref.abs());
        within(&format!("d={d} zeta*"), &band(&r.cooling_rate, 0.005 * zeta_ref), zeta_ref, t, 0.02 * zeta_ref);
        let linear = zeta0 * (1.0 + 3.0 * a2.value / 16.0);
        within(
            &format!("d={d} zeta* vs zeta0 (1 + 3 a2/16) at the measured a2"),
            &band(&r.cooling_rate, 0.003 * linear),
            linear,
            t,
            0.02 * linear,
        );
        // The toolkit's own first-Sonine HCS of the same scene agrees with vNE (a consistency check).
        let th = steady::solve(&model, Approximation::Sonine).unwrap();
        assert!((0.5 * th.lambda[0] - a2_ref).abs() < 1e-3 * a2_ref.abs(), "{} vs {a2_ref}", 0.5 * th.lambda[0]);
    }
}

/// The Fig. 1 mixture (scenes/fig1.toml physics, exact OU bath, dt = 0.1 t0: its splitting error on T1/T2, 3e-4, is far below 0.5 %): the first-Sonine T1/T2 is
/// within 0.5 % of DSMC (the claim), the measured partial cooling rates zeta_i* agree with the
/// Appendix at the measured (chi_1, lambda_1, lambda_2) within the size of the neglected terms (taken as a
/// quarter of the first-Sonine correction zeta_i(lambda) - zeta_i(0) itself, i.e. terms quadratic in the
/// cumulants and the sixth-degree cumulants), and the DSMC resolves that correction. The lambda_i
/// differences are printed (a finding, not asserted: docs/dsmc.md).
#[test]
fn fig1_mixture_against_first_sonine_and_the_appendix() {
    let mut s = Scene::default_scene();
    s.dsmc = Some(enskog::scene::DsmcRecord {
        particles: 6000,
        dt: 0.1,
        equilibration: 100.0,
        duration: 500.0,
        replicas: 2,
        seed: 14,
        ..Default::default()
    });
    let r = run(&s);
    let model = s.to_model().unwrap();
    let th = steady::solve(&model, Approximation::Sonine).unwrap();
    let t = bonferroni_threshold(1e-2, 5);
    // T1/T2 within 0.5 % of DSMC: the test is |theory - DSMC| <= 0.005 DSMC + statistical band.
    let rel = (th.temperature_ratio - r.temperature_ratio.value) / r.temperature_ratio.value;
    let detectable = detectable_deviation(r.temperature_ratio.err / r.temperature_ratio.value, t, 0.8);
    println!(
        "T1/T2: DSMC {:.5} ± {:.5}, Sonine {:.5}: relative difference {rel:.2e} (detectable {detectable:.1e})",
        r.temperature_ratio.value, r.temperature_ratio.err, th.temperature_ratio
    );
    assert!(detectable < 0.005, "the run cannot resolve 0.5 %");
    assert!(rel.abs() <= 0.005 + t * r.temperature_ratio.err / r.temperature_ratio.value);
    for i in 0..2 {
        println!(
            "lambda{}: DSMC {:.5} ± {:.5}, Sonine {:.5}, difference {:.5}",
            i + 1,
            r.lambda[i].value,
            r.lambda[i].err,
            th.lambda[i],
            th.lambda[i] - r.lambda[i].value
        );
    }
    let c = closed::at_chi1(&model.collision_parameters(), r.chi1.value);
    let lambda = [r.lambda[0].value, r.lambda[1].value];
    for i in 0..2 {
        let app = c.zeta(i, lambda);
        let app0 = c.zeta(i, [0.0; 2]);
        let correction = (app - app0).abs();
        let e = &r.zeta[i];
        let band = Estimate { err: e.err.hypot(0.25 * correction / t), ..*e };
        within(&format!("zeta{}* vs Appendix", i + 1), &band, app, t, correction);
        // The DSMC sees the first-Sonine correction: zeta_i* differs from the Maxwellian part.
        assert!(
            detectable_deviation(e.err, t, 0.8) < correction,
            "zeta{}*: the run cannot resolve the correction",
            i + 1
        );
        assert!(e.z(app0).abs() > t, "zeta{}*: the lambda correction {correction:.2e} is not resolved", i + 1);
    }
}

/// Results do not depend on the number of threads: the same seed on a 1-thread pool gives the same numbers
/// bit for bit.
#[test]
fn results_are_independent_of_the_thread_count() {
    let s = scene(
        3,
        0.00785,
        [4.0, 1.0],
        0.5,
        0.9,
        Some((0.1, 0.2, 1.0, 2.0)),
        "particles = 500\ndt = 0.1\nequilibration = 5.0\nduration = 10.0\nreplicas = 3\nseed = 15",
    );
    let spec = s.dsmc_spec().unwrap();
    let a = dsmc::run(&spec).unwrap();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let b = pool.install(|| dsmc::run(&spec).unwrap());
    assert_eq!(a, b);
    let c = dsmc::run(&Spec { seed: 16, ..spec }).unwrap();
    assert_ne!(a.temperature_ratio.value, c.temperature_ratio.value);
}

use enskog::dsmc::Spec;

/// An interrupted run loses nothing: stop the run when a replica has 7 of its 14 samples (the others stop
/// at their next sample boundary, or before their first), save a checkpoint, load it and continue; the report equals that of the
/// uninterrupted run bit for bit, for the exact bath, the kick and the scaled HCS; with one random stream
/// shifted by one word it does not (the comparison can fail). A checkpoint of another run is refused.
#[test]
fn a_run_continued_from_a_checkpoint_equals_the_uninterrupted_run() {
    use enskog::dsmc::checkpoint;
    use enskog::run::{Control, Slot, encode_slot};
    use std::sync::atomic::{AtomicU64, Ordering};
    let dir = std::env::temp_dir().join(format!("enskog-dsmc-ckpt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (k, (bath, table)) in [
        (Some((0.1, 0.2, 1.0, 2.0)), "bath_step = \"exact\""),
        (Some((0.1, 0.2, 1.0, 2.0)), "bath_step = \"kick\"\nnoise = \"uniform\""),
        (Some((0.1, 0.2, 1.0, 2.0)), "bath_step = \"kick\""),
        (Some((0.1, 0.2, 1.0, 2.0)), "bath_step = \"split\""),
        (Some((0.1, 0.2, 1.0, 2.0)), "bath_step = \"kick-step\"\nnoise = \"uniform\""),
        (None, "bath_step = \"exact\""),
    ]
    .into_iter()
    .enumerate()
    {
        let s = scene(
            3,
            0.00785,
            [4.0, 1.0],
            0.5,
            0.9,
            bath,
            &format!(
                "particles = 400\ndt = 0.1\nequilibration = 2.0\nduration = 12.0\nreplicas = 3\nseed = 17\n{table}"
            ),
        );
        let spec = s.dsmc_spec().unwrap();
        let whole = dsmc::run(&spec).unwrap();
        // Stop when 20 of the 3 x 14 samples are done (the replicas stop at their next sample boundary).
        let done = AtomicU64::new(0);
        let path = dir.join(format!("run{k}.dsmc-ckpt"));
        let control = Control {
            progress: &|w| done.store(w, Ordering::SeqCst),
            interrupted: &|| done.load(Ordering::SeqCst) >= 20,
            checkpoint: Some(&path),
            ..Control::silent()
        };
        // The partial report may be impossible (a replica stopped before its first steady sample): only the
        // checkpoint matters here.
        if let Ok((_, stopped)) = dsmc::run_with(&spec, None, &control) {
            assert!(stopped, "case {k}: nothing was interrupted");
        }
        let restored = checkpoint::load(&path, &spec).unwrap();
        assert!(restored.iter().any(|s| matches!(s, Slot::Stopped(_))), "case {k}: no replica was saved running");
        // The file round trip: the loaded replicas encode to the bytes of the file's parts.
        let bytes = std::fs::read(&path).unwrap();
        let parts =
            enskog::codec::open(&bytes, b"ENSKDSM4", "DSMC checkpoint", checkpoint::fingerprint(&spec), "f").unwrap();
        for (slot, part) in restored.iter().zip(&parts) {
            assert_eq!(encode_slot(slot), part.bytes, "case {k}: the file round trip");
        }
        let (report, interrupted) = dsmc::run_with(&spec, Some(restored), &Control::silent()).unwrap();
        assert!(!interrupted);
        assert_eq!(report, whole, "case {k}: resumed run differs from the uninterrupted one");
        // Negative control: the same checkpoint with one stream advanced by one word must not reproduce it.
        let mut shifted = checkpoint::load(&path, &spec).unwrap();
        let (index, slot) =
            shifted.iter_mut().enumerate().find(|(_, s)| matches!(s, Slot::Stopped(_))).expect("a running replica");
        if let Slot::Stopped(engine) = slot {
            let mut running = engine.running();
            running.rng.set_word_pos(running.rng.get_word_pos() + 1);
            *engine = dsmc::AnyEngine::restore(&spec, index as u64, engine.output_so_far(), running).unwrap();
        }
        let (report, _) = dsmc::run_with(&spec, Some(shifted), &Control::silent()).unwrap();
        assert_ne!(report, whole, "case {k}: the control passed");
        // Another seed is another run.
        let other = Spec { seed: 18, ..spec.clone() };
        assert!(checkpoint::load(&path, &other).is_err());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Bad `[dsmc]` values and unknown keys are errors naming the key.
#[test]
fn bad_dsmc_tables_name_the_key() {
    for (line, key) in [
        ("particles = 2", "dsmc.particles"),
        ("dt = 0.0", "dsmc.dt"),
        ("dt = -1.0", "dsmc.dt"),
        ("replicas = 0", "dsmc.replicas"),
        ("duration = -5.0", "dsmc.duration"),
        ("initial_temperature = 0.0", "dsmc.initial_temperature"),
        ("sample_every = 0.01\ndt = 0.1", "dsmc.sample_every"),
    ] {
        let s = scene(3, 0.00785, [4.0, 1.0], 0.5, 0.9, Some((0.1, 0.2, 1.0, 2.0)), line);
        let e = s.dsmc_spec().unwrap_err();
        assert!(e.to_string().contains(key), "{line}: {e}");
    }
    let text = format!("{}\n[dsmc]\nparticle = 100\n", enskog::scene::DEFAULT_SCENE);
    let e = Scene::from_toml(&text).unwrap_err();
    assert!(e.to_string().contains("particle"), "{e}");
    let undriven = scene(3, 0.00785, [4.0, 1.0], 0.5, 0.9, None, "bath_step = \"kick\"");
    assert!(undriven.dsmc_spec().unwrap_err().to_string().contains("dsmc.bath_step"));
}

/// MD and DSMC with the same bath (the kick rule, same Delta t and noise) at phi = 0.00785 (m1/m2 = 4,
/// scenes/md-quick.toml physics): the Enskog equation (molecular chaos) and the MD agree on T1/T2 and
/// lambda_i within combined error bars, at equal N (2000) and with the same estimators (`enskog::observe`), with
/// Student-t thresholds of the differences' degrees of freedom (MD: R - 1 = 7). Effect to see: a failure of
/// molecular chaos of 1 % in T1/T2 or 0.005 in lambda_2 (the first-Sonine error there is 0.003). Long (MD 8 x
/// 2000 particles x 700 t0, a few minutes in release): `cargo test --release --test dsmc -- --ignored
/// --nocapture md_and_dsmc`.
#[cfg(feature = "md")]
#[test]
#[ignore = "long: event-driven MD of 8 x 2000 particles over 700 t0"]
fn md_and_dsmc_agree_at_phi_0_00785() {
    use enskog::edmd::run as run_md;
    use enskog::run::Control;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/md-quick.toml");
    let mut s = Scene::from_path(&path).unwrap();
    let mut md = s.md.clone().unwrap();
    md.particles = 2000;
    md.replicas = 8;
    md.equilibration = 200.0;
    md.duration = 500.0;
    let model = s.to_model().unwrap();
    let spec = md.to_run(&model).unwrap();
    let m = run_md(&spec, None, &Control::silent()).unwrap().expect("not interrupted");
    s.dsmc = Some(enskog::scene::DsmcRecord {
        particles: md.particles,
        replicas: 20,
        dt: spec.kick_interval.dt.expect("md-quick has a bath"),
        bath_step: enskog::scene::BathStepKind::Kick,
        noise: md.noise,
        duration: 1000.0,
        seed: 31,
        ..Default::default()
    });
    let r = run(&s);
    let check = |name: &str, d: Estimate, effect: f64| {
        let t = enskog::stats::bonferroni_t_threshold(1e-2, 3, d.dof);
        within(name, &d, 0.0, t, effect);
    };
    check("DSMC - MD, T1/T2", r.temperature_ratio.minus(&m.temperature_ratio), 0.01 * r.temperature_ratio.value);
    check("DSMC - MD, lambda1", r.lambda[0].minus(&m.lambda[0]), 0.005);
    check("DSMC - MD, lambda2", r.lambda[1].minus(&m.lambda[1]), 0.005);
    println!(
        "MD: T1/T2 {:.5} ± {:.5}, lambda {:.5} ± {:.5} / {:.5} ± {:.5}; DSMC(kick, N = {}): {:.5} ± {:.5}, {:.5} ± {:.5} / {:.5} ± {:.5}",
        m.temperature_ratio.value,
        m.temperature_ratio.err,
        m.lambda[0].value,
        m.lambda[0].err,
        m.lambda[1].value,
        m.lambda[1].err,
        md.particles,
        r.temperature_ratio.value,
        r.temperature_ratio.err,
        r.lambda[0].value,
        r.lambda[0].err,
        r.lambda[1].value,
        r.lambda[1].err
    );
}

/// The exact-in-time engine (`bath_step = "exact"`, no dt given) at the Fig. 1 state against the time-step
/// free value of the split engine measured in docs/dsmc.md (A(0) = 0.92459 ± 0.00022 on T1/T2, from the dt²
/// fit; λ1 = −0.0122, λ2 = −0.0453 ± 0.0003 from its dt ≤ 0.1 runs), and its bookkeeping window: `dt` = 0.05
/// and 0.5 t0 agree within their combined errors. Effects it must see: against the reference, the splitting
/// error of the old engine at dt = 0.4 t0 (−0.0042 on T1/T2); between the windows, the −0.0069 that the same
/// change of dt makes in the split engine (c dt², c = −0.0277 t0⁻²). λ_i are resolved to 0.006 (a guard
/// against gross errors only: their splitting errors are below what runs of this length resolve).
#[test]
fn exact_in_time_engine_agrees_with_the_split_engine_without_a_time_step() {
    let record = |dt: f64, seed: u64| enskog::scene::DsmcRecord {
        particles: 6000,
        dt,
        equilibration: 30.0,
        duration: 800.0,
        sample_every: 0.5,
        replicas: 2,
        seed,
        ..Default::default()
    };
    let mut s = Scene::default_scene();
    s.dsmc = Some(enskog::scene::DsmcRecord { ..record(0.05, 31) });
    let fine = run(&s);
    s.dsmc = Some(record(0.5, 32));
    let coarse = run(&s);
    let t = bonferroni_threshold(1e-3, 6);
    let with_ref = |e: &Estimate, ref_err: f64| Estimate { err: e.err.hypot(ref_err), ..*e };
    within("T1/T2 (dt 0.05)", &with_ref(&fine.temperature_ratio, 0.00022), 0.92459, t, 0.0042);
    within("lambda1 (dt 0.05)", &with_ref(&fine.lambda[0], 0.0003), -0.0122, t, 0.006);
    within("lambda2 (dt 0.05)", &with_ref(&fine.lambda[1], 0.0003), -0.0453, t, 0.006);
    within("T1/T2 window 0.05 - 0.5", &fine.temperature_ratio.minus(&coarse.temperature_ratio), 0.0, t, 0.0069);
    within("lambda1 window 0.05 - 0.5", &fine.lambda[0].minus(&coarse.lambda[0]), 0.0, t, 0.006);
    within("lambda2 window 0.05 - 0.5", &fine.lambda[1].minus(&coarse.lambda[1]), 0.0, t, 0.006);
    for r in [&fine, &coarse] {
        assert_eq!(r.bound_violations, 0);
        assert!(r.majorant_miss_probability < 1e-6, "{}", r.majorant_miss_probability);
    }
}
