//! Time-dependent states (Sec. IV.B, Figs. 1–2): end state = steady solver, Haff's law, elastic equipartition,
//! integrator independence, universality of χ_1(ξ*), stiff and extreme starts, CLI validation.
//! Measured figures are printed (`cargo test --test transient -- --nocapture`) and quoted in docs/transient.md.

mod common;

use common::{Composition, SceneSpec};
use enskog::model::Model;
use enskog::steady::{self, Approximation};
use enskog::transient::{self, Initial, Integrator, Options, Path, T0_PER_CODE_TIME, Transient};

fn model(toml: &str) -> Model {
    common::model_from_toml(toml)
}

/// A scene in the fig1.toml layout with the given parameters; `bath = None` gives the undriven HCS.
#[allow(clippy::too_many_arguments)]
fn scene(
    d: usize,
    phi: f64,
    m1: f64,
    sigma1: f64,
    composition: &str,
    c1: f64,
    alpha: f64,
    bath: Option<(f64, f64, f64, f64)>,
) -> String {
    SceneSpec {
        dimension: d,
        volume_fraction: phi,
        mass: [m1, 1.0],
        diameter: [sigma1, 0.01],
        composition: match composition {
            "volume_share" => Composition::VolumeShare(c1),
            _ => Composition::MoleFraction(c1),
        },
        alpha: [alpha; 3],
        bath: bath.map(|(g, x, b, l)| [g, x, b, l]),
        contact: (d == 3).then_some("bmcsl"),
    }
    .toml()
}

const MD_BATH: Option<(f64, f64, f64, f64)> = Some((0.1, 0.2, 1.0, 2.0));

fn run(m: &Model, initial: &Initial, until: f64, n: usize, options: &Options) -> Path {
    transient::run(m, initial, &transient::log_times(until, n, 6.0), options).unwrap()
}

fn last(p: &Path) -> transient::Sample {
    *p.samples.last().unwrap()
}

fn sci(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.3e}")).collect();
    format!("[{}]", parts.join(", "))
}

fn print_stats(what: &str, p: &Path) {
    let s = &p.statistics;
    println!(
        "{what}: {:?} {} steps, {} rejected, {} RHS, {} Jacobians, {} LU, {} Newton",
        s.method,
        s.steps,
        s.rejected_steps,
        s.function_evaluations,
        s.jacobian_evaluations,
        s.lu_decompositions,
        s.newton_iterations
    );
}

/// |end − steady| for (χ_1, λ_1, λ_2) and the relative error of ξ*.
fn end_vs_steady(m: &Model, p: &Path) -> [f64; 4] {
    let s = steady::solve(m, Approximation::Sonine).unwrap();
    let e = last(p);
    [
        (e.chi1 - s.chi[0]).abs(),
        (e.lambda1 - s.lambda[0]).abs(),
        (e.lambda2 - s.lambda[1]).abs(),
        (e.xi_star.unwrap() / s.xi_star.unwrap() - 1.0).abs(),
    ]
}

#[test]
fn driven_end_state_is_the_steady_state() {
    let scenes = [
        ("fig1", common::model("fig1")),
        ("phi=0.2 m1/m2=3 alpha=0.8", model(&scene(3, 0.2, 3.0, 0.01, "volume_share", 0.5, 0.8, MD_BATH))),
        ("d=2 sigma1/sigma2=2 alpha=0.7", model(&scene(2, 0.1, 1.0, 0.02, "mole_fraction", 0.3, 0.7, MD_BATH))),
        ("beta=0.5 lambda=1", model(&scene(3, 0.05, 5.0, 0.01, "volume_share", 0.5, 0.85, Some((0.3, 0.5, 0.5, 1.0))))),
    ];
    for (name, m) in &scenes {
        for method in [Integrator::Radau5, Integrator::Bdf] {
            let until = transient::default_until(m, &Initial::PAPER).unwrap();
            let p = run(m, &Initial::PAPER, until, 30, &Options { method, ..Options::default() });
            let err = end_vs_steady(m, &p);
            println!(
                "{name} {method:?}: until t/t0 = {until:.4e}, |d chi1|, |d l1|, |d l2|, |d xi*/xi*| = {}",
                sci(&err)
            );
            print_stats(name, &p);
            for e in err {
                assert!(e <= 1e-8, "{name} {method:?}: end state differs from steady::solve by {err:?}");
            }
        }
    }
}

#[test]
fn steady_state_is_a_fixed_point_of_the_rhs() {
    // The right-hand side vanishes at steady::solve's state to rounding: the two formulations are one model.
    let m = common::model("fig1");
    let s = steady::solve(&m, Approximation::Sonine).unwrap();
    let sys = Transient::new(&m).unwrap();
    let y = [s.temperature.unwrap().ln(), s.temperature_ratio.ln(), s.lambda[0], s.lambda[1]];
    let r = time_map(&sys, &y);
    println!("reduced rhs at the steady state: {}", sci(&r));
    for &v in &r {
        assert!(v.abs() < 1e-13, "rhs at the steady state is {r:?}");
    }
}

#[test]
fn time_unit_and_energy_balance() {
    // The initial slope dT/d(t/t0) from a tiny first step equals eq. [balance] written in physical variables,
    // divided by sqrt 2 (t/t0 = sqrt2 t_code): checks the reduction to eq. (18) [eq:18] and the time unit together.
    let m = common::model("fig1");
    let b = m.bath.unwrap();
    let mix = &m.mixture;
    let init = Initial { temperature: 2.0, chi1: 1.3, lambda: [0.1, -0.05] };
    let chi = [init.chi1, (1.0 - mix.mole_fraction[0] * init.chi1) / mix.mole_fraction[1]];
    let c = enskog::moments::closed::at_chi1(&m.collision_parameters(), init.chi1);
    let zeta = [c.zeta(0, init.lambda), c.zeta(1, init.lambda)];
    let nu = mix.collision_density() * (2.0 * init.temperature / mix.reduced_mass()).sqrt();
    let mut dtdt = 0.0; // eq. [balance], code time
    for i in 0..2 {
        let x = mix.mole_fraction[i];
        let mi = mix.mass(i);
        let ti = chi[i] * init.temperature;
        dtdt +=
            -2.0 * b.gamma_b * x * ti / mi.powf(b.beta) + b.xi_b2 * x * mi.powf(1.0 - b.lambda) - nu * zeta[i] * x * ti;
    }
    let expected = dtdt / T0_PER_CODE_TIME;
    let h = 1e-7;
    let p = transient::run(&m, &init, &[0.0, h], &Options::default()).unwrap();
    let slope = (p.samples[1].temperature - p.samples[0].temperature) / h;
    println!("dT/d(t/t0) at t = 0: eq. (balance) {expected:.10e}, integrated {slope:.10e}");
    assert!((slope / expected - 1.0).abs() < 1e-5, "slope {slope} vs eq. (balance) {expected}");
}

fn hcs_model() -> Model {
    model(&scene(3, 0.00785, 10.0, 0.01, "volume_share", 0.5, 0.9, None))
}

#[test]
fn hcs_follows_haffs_law() {
    let m = hcs_model();
    let fp = transient::hcs_fixed_point(&m).unwrap();
    let hcs = steady::solve(&m, Approximation::Sonine).unwrap();
    println!(
        "HCS fixed point: chi1 {:.12}, lambda {}, zeta* {:.12}; steady solver (linearised): chi1 {:.12}, lambda {}, zeta* {:.12}",
        fp.chi1,
        sci(&fp.lambda),
        fp.cooling_rate,
        hcs.chi[0],
        sci(&hcs.lambda),
        hcs.cooling_rate
    );
    // The two fixed points differ only through the dropped O(lambda^2) term.
    let l2 = fp.lambda.iter().map(|l| l * l).fold(0.0, f64::max);
    assert!((fp.chi1 - hcs.chi[0]).abs() < 10.0 * l2, "chi1 differs by more than O(lambda^2)");
    assert!((fp.cooling_rate / hcs.cooling_rate - 1.0).abs() < 10.0 * l2);
    assert!(fp.chi1 != hcs.chi[0], "the O(lambda^2) difference should be visible");

    let until = 1e8;
    let p = run(&m, &Initial::PAPER, until, 161, &Options::default());
    print_stats("HCS", &p);
    // Haff's law T = T_H (1 + t/t_H)^-2 means T^-1/2 = a + s t with s = (1/2) n sigma12^(d-1) sqrt(2/mbar) zeta*
    // (theory, from the fixed point's cooling rate) and a = T_H^-1/2. Late window: t/t0 from 1e4 to 1e8, where the
    // (chi1, lambda) transient has decayed (it decays like (t/t_H)^(-2 r/zeta*)).
    let theory = transient::haff_slope(&m, fp.cooling_rate).unwrap();
    let late: Vec<_> = p.samples.iter().filter(|s| s.t >= 1e4).collect();
    let local: Vec<f64> = late
        .windows(2)
        .map(|w| (w[1].temperature.powf(-0.5) - w[0].temperature.powf(-0.5)) / (w[1].t - w[0].t) / theory - 1.0)
        .collect();
    let worst_slope = local.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // One free constant: a from the first late sample; then T is predicted over four decades.
    let a = late[0].temperature.powf(-0.5) - theory * late[0].t;
    let t_h = a / theory;
    let worst = late.iter().map(|s| ((a + theory * s.t).powi(-2) / s.temperature - 1.0).abs()).fold(0.0, f64::max);
    println!(
        "Haff over t/t0 in [1e4, 1e8]: local slope of T^-1/2 / theory - 1 within {worst_slope:.2e}; theory slope \
         {theory:.12e} per t0; t_H = {t_h:.6e} t0, T_H = {:.6e}; T predicted with the theory's rate to {worst:.2e} \
         (relaxation rate / zeta* = {:.4})",
        a.powi(-2),
        fp.relaxation_rate / fp.cooling_rate
    );
    assert!(worst_slope < 1e-6, "local Haff slope deviates from theory by {worst_slope}");
    assert!(worst < 1e-6, "T deviates from Haff's law with the theory's rate by {worst}");
    let e = last(&p);
    let d = [(e.chi1 - fp.chi1).abs(), (e.lambda1 - fp.lambda[0]).abs(), (e.lambda2 - fp.lambda[1]).abs()];
    println!("HCS end state vs fixed point: {}", sci(&d));
    assert!(d.iter().all(|v| *v < 1e-9));
    assert!(e.xi_star.is_none());
}

#[test]
fn elastic_driven_mixture_reaches_equipartition() {
    // alpha = 1, beta = 1, lambda = 2: each species' bath temperature xi_b^2 m^(1+beta-lambda)/(2 gamma_b) is the
    // same, T = xi_b^2/(2 gamma_b) = 1.25 here, chi1 = 1 and lambda_i = 0 (Maxwellians).
    let m = model(&scene(3, 0.1, 4.0, 0.015, "volume_share", 0.4, 1.0, Some((0.08, 0.2, 1.0, 2.0))));
    let expected = 0.2 / (2.0 * 0.08);
    for start in [
        Initial { temperature: 0.1, chi1: 1.5, lambda: [0.3, -0.2] },
        Initial { temperature: 20.0, chi1: 0.4, lambda: [-0.1, 0.4] },
    ] {
        let until = transient::default_until(&m, &start).unwrap();
        let p = run(&m, &start, until, 30, &Options::default());
        let e = last(&p);
        let d = [e.temperature / expected - 1.0, e.chi1 - 1.0, e.lambda1, e.lambda2];
        println!("elastic from T = {}: T/expected - 1, chi1 - 1, lambda1, lambda2 = {}", start.temperature, sci(&d));
        print_stats("elastic", &p);
        assert!(d.iter().all(|v| v.abs() < 1e-9), "{d:?}");
    }
}

/// max over samples of |Δ ln T|, |Δχ_1|, |Δλ_1|, |Δλ_2| between two paths on the same sample times.
fn path_difference(a: &Path, b: &Path) -> f64 {
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(x, y)| {
            [
                (x.temperature / y.temperature).ln().abs(),
                (x.chi1 - y.chi1).abs(),
                (x.lambda1 - y.lambda1).abs(),
                (x.lambda2 - y.lambda2).abs(),
            ]
            .into_iter()
            .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

#[test]
fn integrators_and_tolerances_agree() {
    // Reference: BDF at rtol 1e-13. Criterion fixed in advance: a method's path (max over 60 log-spaced samples of
    // |d ln T|, |d chi1|, |d lambda_i|) lies within 100 x its effective local tolerance of the reference; the factor
    // 100 allows for the global accumulation of local errors over the ~40 e-folds of the run. The effective local
    // tolerance is rtol for BDF and DOP853, and 0.1 rtol^(2/3) for Radau5, which transforms its tolerances as
    // Hairer-Wanner's RADAU5 does.
    let m = common::model("fig1");
    let until = transient::default_until(&m, &Initial::PAPER).unwrap();
    let at = |method, tol: f64| {
        run(&m, &Initial::PAPER, until, 60, &Options { method, rtol: tol, atol: tol * 1e-2, ..Options::default() })
    };
    let reference = at(Integrator::Bdf, 1e-13);
    print_stats("bdf 1e-13 (reference)", &reference);
    for (method, tol, effective) in [
        (Integrator::Bdf, 1e-10, 1e-10),
        (Integrator::Bdf, 1e-12, 1e-12),
        (Integrator::Dop853, 1e-10, 1e-10),
        (Integrator::Dop853, 1e-13, 1e-13),
        (Integrator::Radau5, 1e-8, 0.1 * 1e-8f64.powf(2.0 / 3.0)),
        (Integrator::Radau5, 1e-10, 0.1 * 1e-10f64.powf(2.0 / 3.0)),
    ] {
        let p = at(method, tol);
        let d = path_difference(&p, &reference);
        println!(
            "{method:?} rtol {tol:e}: max path difference to the reference {d:.3e} (bound {:.1e})",
            100.0 * effective
        );
        print_stats(&format!("{method:?} {tol:e}"), &p);
        assert!(d <= 100.0 * effective, "{method:?} at rtol {tol:e} differs from the reference by {d:e}");
    }
}

#[test]
fn radau5_has_an_error_floor_near_1e_8() {
    // A finding, pinned so that a fixed crate shows up: differential-equations 0.7.0's Radau5 does not converge
    // below ~1e-8 on the Fig. 1 path, while BDF and DOP853 (independent methods) agree with each other to 1e-11.
    // If this fails because Radau5 got better, update docs/transient.md and the Integrator docs.
    let m = common::model("fig1");
    let until = transient::default_until(&m, &Initial::PAPER).unwrap();
    let at = |method, tol: f64| {
        run(&m, &Initial::PAPER, until, 60, &Options { method, rtol: tol, atol: tol * 1e-2, ..Options::default() })
    };
    let bdf = at(Integrator::Bdf, 1e-13);
    let dop = at(Integrator::Dop853, 1e-13);
    let radau = at(Integrator::Radau5, 1e-13);
    let (d_ref, d_radau) = (path_difference(&bdf, &dop), path_difference(&radau, &bdf));
    println!("rtol 1e-13: BDF vs DOP853 {d_ref:.3e}, Radau5 vs BDF {d_radau:.3e}");
    assert!(d_ref < 1e-11, "the two reference methods disagree: {d_ref}");
    assert!(d_radau > 1e-9, "Radau5 now converges below 1e-9 ({d_radau}): update the docs");
}

/// chi1 at a given xi* on a path, by linear interpolation in ln xi* between samples where xi* is monotonic.
fn chi1_at(p: &Path, xi: f64) -> Option<f64> {
    p.samples.windows(2).find_map(|w| {
        let (a, b) = (w[0].xi_star?, w[1].xi_star?);
        if (a - xi) * (b - xi) <= 0.0 && a != b {
            let f = (xi.ln() - a.ln()) / (b.ln() - a.ln());
            Some(w[0].chi1 + f * (w[1].chi1 - w[0].chi1))
        } else {
            None
        }
    })
}

#[test]
fn paths_collapse_onto_a_universal_chi1_of_xi() {
    // Sec. IV.B: after a transient of a few collision times, chi1 depends on time only through xi*. Five starts
    // differ in T (all hotter than the steady state, so xi* rises towards xi_s), chi1 (spread 1.0) and lambda_i.
    // Measure: S(f) = max over paths of |chi1 - chi1_ref| at equal xi* = f xi_s (interpolated in ln xi*).
    // Prediction: off the slow manifold deviations decay at the fast rate r_f, along it the distance to the
    // fixed point, delta = ln(xi_s/xi*), decays at the slow rate r_s (the T mode). So at equal xi*,
    // S ~ delta^(r_f/r_s), with r_s, r_f the two slowest decay rates of the Jacobian at the steady state. We
    // check the exponent between f = 0.4 and f = 0.75, where S is far above the integrator's ~1e-7 floor and
    // delta is moderate; 25 % allows for the rates changing along the path (T from 1.8 to 1.2 T_s there).
    let m = common::model("fig1");
    let s = steady::solve(&m, Approximation::Sonine).unwrap();
    let xi_s = s.xi_star.unwrap();
    let sys = Transient::new(&m).unwrap();
    let y_s = [s.temperature.unwrap().ln(), s.temperature_ratio.ln(), s.lambda[0], s.lambda[1]];
    let j = sys.jacobian(&y_s);
    let mut rates: Vec<f64> =
        nalgebra::DMatrix::from_column_slice(4, 4, j.as_slice()).complex_eigenvalues().iter().map(|z| -z.re).collect();
    rates.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let (r_s, r_f) = (rates[0], rates[1]);
    let until = transient::default_until(&m, &Initial::PAPER).unwrap();
    let starts = [
        Initial::PAPER,
        Initial { temperature: 3.0, chi1: 0.6, lambda: [-0.2, 0.1] },
        Initial { temperature: 2.0, chi1: 1.6, lambda: [0.0, 0.0] },
        Initial { temperature: 5.0, chi1: 1.2, lambda: [0.4, -0.3] },
        Initial { temperature: 1.5, chi1: 0.9, lambda: [0.1, 0.5] },
    ];
    let paths: Vec<Path> = starts.iter().map(|i| run(&m, i, until, 400, &Options::default())).collect();
    let spread = |f: f64| {
        let chis: Vec<f64> = paths.iter().map(|p| chi1_at(p, f * xi_s).expect("every path crosses this xi*")).collect();
        let s_max = chis.iter().map(|c| (c - chis[0]).abs()).fold(0.0, f64::max);
        (s_max, (chis[0] - s.chi[0]).abs())
    };
    for f in [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9, 0.95] {
        let (sp, dist) = spread(f);
        println!("universality: xi*/xi_s = {f}: max |d chi1| across paths {sp:.3e}, |chi1 - chi1_s| {dist:.3e}");
    }
    let (s1, s2) = (spread(0.4).0, spread(0.75).0);
    let exponent = (s1 / s2).ln() / ((1.0f64 / 0.4).ln() / (1.0f64 / 0.75).ln()).ln();
    println!(
        "universality: rates at the steady state {}; measured exponent of S(delta) {exponent:.3}, predicted \
         r_f/r_s = {:.3}",
        sci(&rates),
        r_f / r_s
    );
    assert!(s2 > 1e-5, "S(0.75) = {s2} is too close to the integrator floor for the measurement");
    assert!((exponent / (r_f / r_s) - 1.0).abs() < 0.25, "collapse exponent {exponent} vs predicted {}", r_f / r_s);
}

#[test]
fn stiff_and_extreme_starts_stay_finite() {
    // m1/m2 = 1e3, alpha = 0.05, x1 = 1e-6, and starts at 1e-4 and 1e4 times the steady temperature: each method
    // either reaches the steady state (to 1e-8) with finite samples, or stops with a typed error; Radau5, the
    // default, must reach it.
    let m = model(&scene(3, 0.00785, 1000.0, 0.01, "mole_fraction", 1e-6, 0.05, MD_BATH));
    let s = steady::solve(&m, Approximation::Sonine).unwrap();
    let t_s = s.temperature.unwrap();
    for factor in [1e-4, 1e4] {
        let start = Initial { temperature: factor * t_s, ..Initial::PAPER };
        let until = transient::default_until(&m, &start).unwrap();
        for method in [Integrator::Radau5, Integrator::Bdf] {
            match transient::run(
                &m,
                &start,
                &transient::log_times(until, 30, 6.0),
                &Options { method, ..Options::default() },
            ) {
                Ok(p) => {
                    assert!(p.samples.iter().all(|s| {
                        [s.temperature, s.chi1, s.lambda1, s.lambda2, s.xi_star.unwrap()].iter().all(|v| v.is_finite())
                    }));
                    let err = end_vs_steady(&m, &p);
                    println!(
                        "extreme T(0) = {factor:e} T_s, {method:?}: until {until:.3e} t0, end vs steady {}",
                        sci(&err)
                    );
                    print_stats("extreme", &p);
                    assert!(p.statistics.steps > 0 && p.statistics.jacobian_evaluations > 0);
                    assert!(err.iter().all(|e| *e <= 1e-8), "{err:?}");
                }
                Err(e) => {
                    println!("extreme T(0) = {factor:e} T_s, {method:?}: typed error: {e}");
                    assert!(method != Integrator::Radau5, "the default method failed: {e}");
                    assert!(matches!(e, enskog::Error::Numerical { .. }), "{e:?}");
                }
            }
        }
    }
    // The undriven extreme, HCS with m1/m2 = 1e3, alpha = 0.05, x1 = 1e-6: a finding. The heavy tracer keeps its
    // energy (x1 chi1 -> 1, theta_2 = M_2/chi_2 grows) and lambda_2 of eq. (28) [eq:28] diverges in finite time; the
    // steady solver finds no HCS either. Both stiff methods must stop with a typed error that shows the last
    // sampled state, never return NaN samples.
    let hcs = model(&scene(3, 0.00785, 1000.0, 0.01, "mole_fraction", 1e-6, 0.05, None));
    assert!(steady::solve(&hcs, Approximation::Sonine).is_err(), "the steady solver now finds an HCS: update docs");
    for method in [Integrator::Radau5, Integrator::Bdf] {
        let r = transient::run(
            &hcs,
            &Initial::PAPER,
            &transient::log_times(1e6, 40, 6.0),
            &Options { method, ..Options::default() },
        );
        match r {
            Err(e @ enskog::Error::Numerical { .. }) => {
                println!("extreme HCS, {method:?}: {e}");
                assert!(e.to_string().contains("last sample") || e.to_string().contains("Sonine"), "{e}");
            }
            other => panic!("extreme HCS, {method:?}: expected a typed numerical error, got {other:?}"),
        }
    }
}

#[test]
fn explicit_method_hitting_its_step_cap_is_a_typed_error() {
    // DOP853 on the extreme tracer start: explicit methods need ~stiffness x time steps; with a small step cap it
    // must stop with a typed error naming the cap, never return NaN.
    let m = model(&scene(3, 0.00785, 1000.0, 0.01, "mole_fraction", 1e-6, 0.05, MD_BATH));
    let t_s = steady::solve(&m, Approximation::Sonine).unwrap().temperature.unwrap();
    let start = Initial { temperature: 1e-4 * t_s, ..Initial::PAPER };
    let r = transient::run(
        &m,
        &start,
        &[0.0, 1e4],
        &Options { method: Integrator::Dop853, max_steps: 50, ..Options::default() },
    );
    let e = r.expect_err("50 explicit steps cannot cover the stiff start");
    println!("DOP853 with a 50-step cap: {e}");
    assert!(e.to_string().contains("step cap 50"), "{e}");
}

#[test]
fn bad_input_is_a_typed_error_naming_the_field() {
    let m = common::model("fig1");
    let run1 = |i: Initial| transient::run(&m, &i, &[0.0, 1.0], &Options::default()).unwrap_err();
    let field = |e: enskog::Error| match e {
        enskog::Error::InvalidField { field, .. } => field,
        other => panic!("expected InvalidField, got {other:?}"),
    };
    assert_eq!(field(run1(Initial { temperature: -1.0, ..Initial::PAPER })), "initial.temperature");
    assert_eq!(field(run1(Initial { temperature: f64::INFINITY, ..Initial::PAPER })), "initial.temperature");
    assert_eq!(field(run1(Initial { chi1: 2.0, ..Initial::PAPER })), "initial.chi1"); // x1 = 1/2
    assert_eq!(field(run1(Initial { chi1: 0.0, ..Initial::PAPER })), "initial.chi1");
    assert_eq!(field(run1(Initial { lambda: [f64::NAN, 0.0], ..Initial::PAPER })), "initial.lambda1");
    assert_eq!(field(run1(Initial { lambda: [0.0, f64::NEG_INFINITY], ..Initial::PAPER })), "initial.lambda2");
    let e = transient::run(&m, &Initial::PAPER, &[0.0, 2.0, 1.0], &Options::default()).unwrap_err();
    assert_eq!(field(e), "times");
    let e = transient::run(&m, &Initial::PAPER, &[0.0, 1.0], &Options { rtol: 0.0, ..Options::default() }).unwrap_err();
    assert_eq!(field(e), "rtol");
    // A collisionless scene has no collision clock.
    let dry = model(&scene(3, 0.0, 2.0, 0.01, "mole_fraction", 0.5, 0.9, MD_BATH));
    assert!(matches!(
        transient::run(&dry, &Initial::PAPER, &[0.0, 1.0], &Options::default()),
        Err(enskog::Error::Unsupported(_))
    ));
}

mod cli {
    use std::process::Command;

    fn enskog(args: &[&str]) -> std::process::Output {
        Command::new(env!("CARGO_BIN_EXE_enskog")).args(args).output().unwrap()
    }

    #[test]
    fn flags_are_validated_with_exit_code_2() {
        for (args, flag) in [
            (vec!["transient", "--initial-temperature", "-1"], "--initial-temperature"),
            (vec!["transient", "--initial-temperature", "0"], "--initial-temperature"),
            (vec!["transient", "--initial-chi1", "2"], "--initial-chi1"),
            (vec!["transient", "--initial-lambda1", "nan"], "--initial-lambda1"),
            (vec!["transient", "--initial-lambda2", "inf"], "--initial-lambda2"),
            (vec!["transient", "--until", "-5"], "--until"),
            (vec!["transient", "--samples", "1"], "--samples"),
            (vec!["transient", "--rtol", "2"], "--rtol"),
        ] {
            let out = enskog(&args);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
            assert!(err.contains(flag), "{args:?}: error does not name {flag}: {err}");
        }
    }

    #[test]
    fn json_is_a_list_of_samples_and_table_and_plots_are_written() {
        let out = enskog(&["transient", "--samples", "7", "--json"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let list = v.as_array().expect("a JSON list");
        assert_eq!(list.len(), 7);
        for s in list {
            let keys: Vec<&str> = s.as_object().unwrap().keys().map(|k| k.as_str()).collect();
            for k in ["t", "temperature", "xi_star", "chi1", "lambda1", "lambda2"] {
                assert!(keys.contains(&k), "missing {k} in {s}");
            }
        }
        // The defaults are the paper's start: T = T0, chi1 = 1, lambda_i = 0.3, xi* ~ 0.1 (Sec. IV.B).
        assert_eq!(list[0]["t"], 0.0);
        assert_eq!(list[0]["temperature"], 1.0);
        assert_eq!(list[0]["lambda1"], 0.3);
        assert!((list[0]["xi_star"].as_f64().unwrap() - 0.1).abs() < 0.002);
        let last = &list[6];
        let steady = enskog(&["steady", "--json"]);
        let s: serde_json::Value = serde_json::from_slice(&steady.stdout).unwrap();
        assert!((last["chi1"].as_f64().unwrap() - s["chi1"].as_f64().unwrap()).abs() < 1e-8);

        let dir = std::env::temp_dir().join(format!("enskog-transient-cli-{}", std::process::id()));
        let out = enskog(&["transient", "--samples", "5", "--plot", dir.to_str().unwrap()]);
        let table = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success());
        assert!(table.contains("t/t0") && table.contains("Jacobian evaluations"), "{table}");
        for stem in ["fig1-chi1", "fig1-lambda", "fig2-temperature"] {
            for ext in ["svg", "png"] {
                let f = dir.join(format!("{stem}.{ext}"));
                assert!(std::fs::metadata(&f).map(|m| m.len() > 1000).unwrap_or(false), "{} missing", f.display());
            }
        }
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// The closures beyond the first Sonine in the transient problem (library entry point
/// `transient::run_with`; the CLI has no approximation flag for `transient`): with a bath the end state is the
/// steady state of `steady::solve` with the same approximation (χ_1, λ_i, ξ* and, for the second Sonine, a3_i),
/// with Radau5 and BDF; the time map vanishes there to rounding; and the end states of the three closures
/// differ (the check can fail: comparing the second-Sonine run with the paper's steady state fails).
#[test]
fn beyond_sonine_end_state_is_the_steady_state() {
    let scenes = [
        ("fig1", common::model("fig1")),
        ("phi=0.2 m1/m2=3 alpha=0.8", model(&scene(3, 0.2, 3.0, 0.01, "volume_share", 0.5, 0.8, MD_BATH))),
        ("d=2 sigma1/sigma2=2 alpha=0.7", model(&scene(2, 0.1, 1.0, 0.02, "mole_fraction", 0.3, 0.7, MD_BATH))),
    ];
    for (name, m) in &scenes {
        for approximation in [Approximation::SonineNonlinear, Approximation::Sonine2] {
            let s = steady::solve(m, approximation).unwrap();
            let sys = Transient::with_approximation(m, approximation).unwrap();
            let a3 = s.a3.unwrap_or([0.0; 2]);
            let y = [s.temperature.unwrap().ln(), s.temperature_ratio.ln(), s.lambda[0], s.lambda[1], a3[0], a3[1]];
            // a3 is a state only for the second Sonine (the closure's Sonine unknowns).
            let r = time_map(&sys, &y[..sys.state_len()]);
            for &v in &r {
                assert!(v.abs() < 1e-12, "{name} {approximation:?}: time map at the steady state {r:?}");
            }
            for method in [Integrator::Radau5, Integrator::Bdf] {
                // The paper's closure gives the relaxation time; twice its default length covers the others.
                let until = 2.0 * transient::default_until(m, &Initial::PAPER).unwrap();
                let times = transient::log_times(until, 30, 6.0);
                let p = transient::run_with(
                    m,
                    approximation,
                    &Initial::PAPER,
                    &times,
                    &Options { method, ..Options::default() },
                )
                .unwrap();
                let e = last(&p);
                let ea3 = e.a3.unwrap_or([0.0; 2]);
                assert_eq!(e.a3.is_some(), approximation == Approximation::Sonine2);
                let err = [
                    (e.chi1 - s.chi[0]).abs(),
                    (e.lambda1 - s.lambda[0]).abs(),
                    (e.lambda2 - s.lambda[1]).abs(),
                    (e.xi_star.unwrap() / s.xi_star.unwrap() - 1.0).abs(),
                    (ea3[0] - a3[0]).abs(),
                    (ea3[1] - a3[1]).abs(),
                ];
                println!(
                    "{name} {approximation:?} {method:?}: |d chi1|, |d l1|, |d l2|, |d xi*/xi*|, |d a3_i| = {}",
                    sci(&err)
                );
                print_stats(name, &p);
                for v in err {
                    assert!(v <= 1e-8, "{name} {approximation:?} {method:?}: end state vs steady::solve {err:?}");
                }
                if approximation == Approximation::Sonine2 {
                    let paper = steady::solve(m, Approximation::Sonine).unwrap();
                    assert!((e.lambda2 - paper.lambda[1]).abs() > 1e-4, "{name}: sonine2 end state is the paper's");
                }
            }
        }
    }
}

/// Without a bath the non-linear closure's steady HCS keeps the product ζ_i*(1 + λ_i/2) whole, as the
/// transient does, so the run's (χ_1, λ) tend to the steady solver's HCS exactly; and `printed` has no time map.
#[test]
fn beyond_sonine_hcs_and_bad_approximation() {
    let mut sc = common::scene("fig1");
    sc.bath = None;
    let m = sc.to_model().unwrap();
    let s = steady::solve(&m, Approximation::SonineNonlinear).unwrap();
    let sys = Transient::with_approximation(&m, Approximation::SonineNonlinear).unwrap();
    let r = time_map(&sys, &[0.0, s.temperature_ratio.ln(), s.lambda[0], s.lambda[1]]);
    for v in &r[1..] {
        assert!(v.abs() < 1e-12, "HCS time map at the non-linear steady HCS: {r:?}");
    }
    let until = transient::default_until(&m, &Initial::PAPER).unwrap();
    let p = transient::run_with(
        &m,
        Approximation::SonineNonlinear,
        &Initial::PAPER,
        &transient::log_times(until, 20, 6.0),
        &Options::default(),
    )
    .unwrap();
    let e = last(&p);
    let err = [(e.chi1 - s.chi[0]).abs(), (e.lambda1 - s.lambda[0]).abs(), (e.lambda2 - s.lambda[1]).abs()];
    println!("HCS non-linear: |d chi1|, |d l1|, |d l2| = {}", sci(&err));
    for v in err {
        assert!(v <= 1e-7, "HCS non-linear end state vs steady::solve {err:?}");
    }
    let bad = transient::run_with(&m, Approximation::Printed, &Initial::PAPER, &[0.0, 1.0], &Options::default());
    assert!(matches!(bad, Err(enskog::Error::InvalidField { .. })), "{bad:?}");
}

/// d y/dτ at y (the closure's state).
fn time_map(sys: &Transient, y: &[f64]) -> Vec<f64> {
    let mut dy = vec![0.0; y.len()];
    sys.reduced_rhs(y, &mut dy);
    dy
}
