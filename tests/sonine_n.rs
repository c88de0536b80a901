//! The Sonine series to order K (`--approximation sonine-n --order K`): collision moments against the closed
//! forms of the non-linear first Sonine (K = 2) and the second Sonine (K = 3, linear part), the solver's limits.

use enskog::moments::{closed, nonlinear, sonine_n, sonine2};
use enskog::scene::Scene;

fn fig1() -> enskog::mixture::CollisionParameters {
    Scene::default_scene().to_model().unwrap().collision_parameters()
}

/// zeta_i*, Sigma_i (and theta^3 Sigma6_i) of the series at chi_1 and Sonine coefficients a[i] = [a_2, ..].
fn series_moments(
    s: &sonine_n::SonineN,
    chi1: f64,
    a: [&[f64]; 2],
) -> ([f64; 2], [f64; 2], [[f64; sonine_n::MAX_SONINE_ORDER]; 2], [f64; 2]) {
    let theta = closed::thetas(&s.params, chi1);
    let m = s.scaled_moments(theta, a);
    let d = s.params.dimension as f64;
    let zeta = [-2.0 / d * m[0][0], -2.0 / d * m[1][0]];
    let sigma = [m[0][1] / (theta[0] * theta[0]), m[1][1] / (theta[1] * theta[1])];
    (zeta, sigma, m, theta)
}

/// K = 2 is the non-linear first Sonine closure: zeta_i*, Sigma_i equal its closed forms (every term quadratic
/// in lambda included) to rounding, at states of steady size and far from them.
#[test]
fn order_two_is_the_nonlinear_first_sonine() {
    let p = fig1();
    let s = sonine_n::SonineN::new(&p, 2).unwrap();
    let nl = nonlinear::Nonlinear::new(&p);
    for (chi1, lambda) in [(1.1, [-0.012, -0.041]), (0.7, [0.3, -0.2]), (1.5, [-0.5, 0.4])] {
        let (zeta, sigma, _, _) = series_moments(&s, chi1, [&[lambda[0] / 2.0], &[lambda[1] / 2.0]]);
        let m = nl.moments(chi1, lambda);
        for i in 0..2 {
            let (dz, ds) = ((zeta[i] - m.zeta[i]).abs(), (sigma[i] - m.sigma[i]).abs());
            println!(
                "chi1 {chi1} species {i}: zeta {} vs {} ({dz:.1e}), Sigma {} vs {} ({ds:.1e})",
                zeta[i], m.zeta[i], sigma[i], m.sigma[i]
            );
            assert!(dz < 1e-12 * (1.0 + m.zeta[i].abs()), "zeta {i}");
            assert!(ds < 1e-12 * (1.0 + m.sigma[i].abs()), "sigma {i}");
        }
    }
}

/// K = 3, linear part: the terms linear in (a_2, a_3) of zeta_i*, Sigma_i and Sigma6_i equal `sonine2`'s closed
/// forms (which are first order in (lambda, a3)); the bilinear terms are what sonine2 leaves out.
#[test]
fn order_three_linear_part_is_the_second_sonine() {
    let p = fig1();
    let s = sonine_n::SonineN::new(&p, 3).unwrap();
    let chi1 = 1.05;
    let eps = 1e-6;
    let base = series_moments(&s, chi1, [&[0.0, 0.0], &[0.0, 0.0]]);
    let c = sonine2::coefficients(&p, chi1);
    let lin = closed::at_chi1(&p, chi1);
    let d = p.dimension as f64;
    for (k, which) in [(0usize, "a2_1"), (1, "a3_1"), (2, "a2_2"), (3, "a3_2")] {
        let mut a = [[0.0; 2], [0.0; 2]];
        a[k / 2][k % 2] = eps;
        let (zeta, sigma, m, theta) = series_moments(&s, chi1, [&a[0], &a[1]]);
        for i in 0..2 {
            let own = k / 2 == i;
            let grade2 = k % 2 == 0;
            // reference slopes per unit a_k: lambda = 2 a_2
            let (rz, rs, r6) = match (own, grade2) {
                (true, true) => {
                    (2.0 * lin.species[i].zeta_self, 2.0 * lin.species[i].sigma_self, 2.0 * c[i].sixth_lambda_self)
                }
                (false, true) => {
                    (2.0 * lin.species[i].zeta_other, 2.0 * lin.species[i].sigma_other, 2.0 * c[i].sixth_lambda_other)
                }
                (true, false) => (c[i].zeta_a3_self, c[i].sigma_a3_self, c[i].sixth_a3_self),
                (false, false) => (c[i].zeta_a3_other, c[i].sigma_a3_other, c[i].sixth_a3_other),
            };
            let t3 = theta[i].powi(3);
            let slopes =
                [(zeta[i] - base.0[i]) / eps, (sigma[i] - base.1[i]) / eps, (m[i][2] - base.2[i][2]) / t3 / eps];
            for (got, want) in slopes.iter().zip([rz, rs, r6]) {
                println!("{which} species {i}: {got} vs {want}");
                assert!((got - want).abs() < 1e-6 * (1.0 + want.abs()), "{which} species {i}: {got} vs {want}");
            }
        }
    }
    let six0 = [base.2[0][2] / base.3[0].powi(3), base.2[1][2] / base.3[1].powi(3)];
    for i in 0..2 {
        assert!((six0[i] - c[i].sixth0).abs() < 1e-12 * c[i].sixth0.abs(), "{} vs {}", six0[i], c[i].sixth0);
        assert!((base.0[i] - lin.species[i].zeta0).abs() < 1e-12 * lin.species[i].zeta0.abs());
    }
    let _ = d;
}

use enskog::newton::NewtonOptions;
use enskog::steady::{self, Approximation};

fn solve(scene: &Scene, order: usize) -> enskog::Result<steady::SteadyState> {
    steady::solve_order(&scene.to_model().unwrap(), Approximation::SonineN, Some(order), &NewtonOptions::default())
}

/// K = 2 solves the equations of `sonine-nonlinear`: the same state to 1e-12, driven and in the HCS.
#[test]
fn order_two_state_is_the_nonlinear_state() {
    let mut hcs = Scene::default_scene();
    hcs.bath = None;
    for scene in [Scene::default_scene(), hcs] {
        let model = scene.to_model().unwrap();
        let nl = steady::solve(&model, Approximation::SonineNonlinear).unwrap();
        let s = solve(&scene, 2).unwrap();
        println!("{:?} {:?} / {:?} {:?}", nl.temperature_ratio, nl.lambda, s.temperature_ratio, s.lambda);
        assert!((nl.temperature_ratio - s.temperature_ratio).abs() < 1e-12);
        for i in 0..2 {
            assert!((nl.lambda[i] - s.lambda[i]).abs() < 1e-12);
        }
        assert_eq!(s.sonine_coefficients.as_ref().unwrap()[0], vec![s.lambda[0] / 2.0]);
    }
}

/// The series converges at the Fig. 1 state: from K = 3 on each order moves lambda_2 and T1/T2 by less than the
/// order before, and |a_K^(2)| falls with K (the tables of docs/beyond-sonine.md, Sec. 11).
#[test]
fn fig1_series_converges() {
    let scene = Scene::default_scene();
    let states: Vec<_> = (2..=8).map(|k| solve(&scene, k).unwrap()).collect();
    for w in states.windows(3) {
        let (a, b, c) = (&w[0], &w[1], &w[2]);
        assert!((c.lambda[1] - b.lambda[1]).abs() < (b.lambda[1] - a.lambda[1]).abs());
        assert!((c.temperature_ratio - b.temperature_ratio).abs() < (b.temperature_ratio - a.temperature_ratio).abs());
    }
    for (k, s) in (2..).zip(&states).skip(1) {
        let a = &s.sonine_coefficients.as_ref().unwrap()[1];
        let previous = &states[k - 3].sonine_coefficients.as_ref().unwrap()[1];
        assert!(a[k - 2].abs() < previous[k - 3].abs(), "K = {k}");
    }
}

/// A scene as TOML: dimension, phi, masses, diameters, volume share of species 1, alpha, bath or none.
fn scene_text(d: usize, phi: f64, mass: [f64; 2], diameter: [f64; 2], share1: f64, alpha: f64, bath: bool) -> Scene {
    let bath = if bath { "[bath]\ngamma_b = 0.1\nxi_b2 = 0.2\nbeta = 1.0\nlambda = 2.0\n" } else { "" };
    let text = format!(
        "dimension = {d}\nvolume_fraction = {phi}\n[[species]]\nmass = {}\ndiameter = {}\nvolume_share = {share1}\n\
         [[species]]\nmass = {}\ndiameter = {}\nvolume_share = {}\n[restitution]\nalpha = {alpha}\n{bath}\
         ",
        mass[0],
        diameter[0],
        mass[1],
        diameter[1],
        1.0 - share1
    );
    Scene::from_toml(&text).unwrap()
}

/// Elastic collisions with the bath: every a_k = 0 and T1 = T2 (the Maxwellian at the bath temperature is the
/// steady state), d = 2 and 3, K = 3 and 6; at alpha = 0.9 the coefficients are not zero (not vacuous).
#[test]
fn elastic_limit_has_no_sonine_coefficients() {
    for d in [2, 3] {
        for k in [3, 6] {
            let s = solve(&scene_text(d, 0.1, [4.0, 1.0], [0.01, 0.012], 0.4, 1.0, true), k).unwrap();
            assert!((s.temperature_ratio - 1.0).abs() < 1e-12, "{}", s.temperature_ratio);
            for a in s.sonine_coefficients.as_ref().unwrap().iter().flatten() {
                assert!(a.abs() < 1e-12, "d = {d}, K = {k}: {a}");
            }
            let inelastic = solve(&scene_text(d, 0.1, [4.0, 1.0], [0.01, 0.012], 0.4, 0.9, true), k).unwrap();
            assert!(inelastic.sonine_coefficients.unwrap()[1].iter().all(|a| a.abs() > 1e-8));
        }
    }
}

/// Mechanically equal species are one gas: T1 = T2 and equal a_k for both species at any composition, the same
/// state at x1 = 0.2 and 0.7, driven and in the HCS, d = 2 and 3.
#[test]
fn equal_species_are_one_gas() {
    for d in [2, 3] {
        for bath in [true, false] {
            let states: Vec<_> = [0.2, 0.7]
                .iter()
                .map(|&x1| solve(&scene_text(d, 0.05, [1.0, 1.0], [0.01, 0.01], x1, 0.5, bath), 5).unwrap())
                .collect();
            for s in &states {
                assert!((s.temperature_ratio - 1.0).abs() < 1e-10, "d = {d}: {}", s.temperature_ratio);
                let a = s.sonine_coefficients.as_ref().unwrap();
                for (x, y) in a[0].iter().zip(&a[1]) {
                    assert!((x - y).abs() < 1e-10, "d = {d}, bath {bath}: {x} vs {y}");
                }
            }
            let (a, b) = (
                &states[0].sonine_coefficients.as_ref().unwrap()[0],
                &states[1].sonine_coefficients.as_ref().unwrap()[0],
            );
            for (x, y) in a.iter().zip(b.iter()) {
                assert!((x - y).abs() < 1e-10, "d = {d}, bath {bath}: x1 changes a_k: {x} vs {y}");
            }
            assert!(a[0].abs() > 1e-4, "not vacuous: a_2 = {}", a[0]);
        }
    }
}

/// The tracer limit x1 -> 0 is continuous: x1 = 1e-7 and 1e-5 agree to O(x1) in T1/T2 and every a_k, K = 4.
#[test]
fn tracer_limit_is_continuous() {
    for d in [2, 3] {
        let at = |x1: f64| solve(&scene_text(d, 0.1, [5.0, 1.0], [0.012, 0.01], x1, 0.8, true), 4).unwrap();
        let (a, b) = (at(1e-7), at(1e-5));
        assert!((a.temperature_ratio / b.temperature_ratio - 1.0).abs() < 1e-4);
        let (ca, cb) = (a.sonine_coefficients.unwrap(), b.sonine_coefficients.unwrap());
        for i in 0..2 {
            for (x, y) in ca[i].iter().zip(&cb[i]) {
                assert!((x - y).abs() < 1e-4 * (1.0 + x.abs()), "d = {d}, species {i}: {x} vs {y}");
            }
        }
    }
}

/// A Newton that cannot converge says so (NoConvergence, no NaN): an iteration cap of one.
#[test]
fn non_convergence_is_an_error() {
    let model = Scene::default_scene().to_model().unwrap();
    let options = NewtonOptions { max_iterations: 1, ..NewtonOptions::default() };
    match steady::solve_order(&model, Approximation::SonineN, Some(5), &options) {
        Err(enskog::Error::NoConvergence { .. }) => {}
        other => panic!("{other:?}"),
    }
}

/// The transient of the series ends at its steady state (the steady equations are the time map's fixed point):
/// Fig. 1, K = 5, from the Maxwellian start, T1/T2 and every a_k to 1e-8; the start is far from it (a_2^(2)
/// moves by more than 1e-2).
#[cfg(feature = "ode")]
#[test]
fn transient_ends_at_the_steady_state() {
    use enskog::transient::{self, Initial, Options};
    let model = Scene::default_scene().to_model().unwrap();
    let initial = Initial { temperature: 1.0, chi1: 1.0, lambda: [0.0, 0.0] };
    let until = transient::default_until(&model, &initial).unwrap();
    let times = transient::log_times(until, 5, 6.0);
    let path =
        transient::run_order(&model, Approximation::SonineN, Some(5), &initial, &times, &Options::default()).unwrap();
    let end = path.samples.last().unwrap();
    let s = solve(&Scene::default_scene(), 5).unwrap();
    let chi2 = |chi1: f64| (1.0 - model.mixture.mole_fraction[0] * chi1) / model.mixture.mole_fraction[1];
    assert!((end.chi1 / chi2(end.chi1) - s.temperature_ratio).abs() < 1e-8);
    assert!((end.lambda2 - s.lambda[1]).abs() < 1e-8 && (end.lambda1 - s.lambda[0]).abs() < 1e-8);
    assert!((end.a3.unwrap()[1] - s.a3.unwrap()[1]).abs() < 1e-8);
    assert!(s.lambda[1].abs() > 2e-2);
}

/// The num-dual Jacobian of the series' steady residuals equals central differences (K = 4, driven, 8 unknowns).
#[test]
fn automatic_jacobian_matches_central_differences() {
    use enskog::steady::System;
    let model = Scene::default_scene().to_model().unwrap();
    let sys = System::with_order(&model, Approximation::SonineN, 4).unwrap();
    const N: usize = 8;
    // (ln tau, lambda_1, lambda_2, ln xi*, a3_1, a3_2, a4_1, a4_2)
    let x = [-0.07, -0.012, -0.045, -0.4, -0.001, -0.008, -0.0002, -0.002];
    let f = |v: &[f64]| {
        let mut out = [0.0; N];
        let sonine = [v[1], v[2], v[4], v[5], v[6], v[7]];
        sys.residuals(v[0], &sonine, v[3], &mut out);
        out
    };
    let (_, jac) = num_dual::jacobian(
        |v: nalgebra::SVector<num_dual::DualSVec64<N>, N>| {
            let mut out = [num_dual::DualSVec64::<N>::from_re(0.0); N];
            let sonine = [v[1], v[2], v[4], v[5], v[6], v[7]];
            sys.residuals(v[0], &sonine, v[3], &mut out);
            nalgebra::SVector::from(out)
        },
        &nalgebra::SVector::from(x),
    );
    let h = 1e-6;
    for k in 0..N {
        let (mut up, mut down) = (x, x);
        up[k] += h;
        down[k] -= h;
        let (fu, fd) = (f(&up), f(&down));
        for r in 0..N {
            let fd_slope = (fu[r] - fd[r]) / (2.0 * h);
            assert!(
                (jac[(r, k)] - fd_slope).abs() < 1e-6 * (1.0 + fd_slope.abs()),
                "({r}, {k}): {} vs {fd_slope}",
                jac[(r, k)]
            );
        }
    }
}
