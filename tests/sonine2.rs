//! The second Sonine approximation (src/moments/sonine2.rs): the closed forms of the a3 and sixth-degree
//! terms against the exact engine `moments::exact::sixth` (identically over BigRational, d = 2..6), the
//! f64 path at the Fig. 1 mixture, physical limits, and the single-gas steady states.
//!
//! Schwartz-Zippel as in tests/nonlinear.rs: after clearing denominators every compared quantity is a
//! polynomial of total degree <= 80 in coordinates drawn from sets of 2^30 rationals (the sixth-degree
//! integrands have the same velocity degree 12 as the first-Sonine ones, so the bound of docs/exact.md,
//! Sec. 5, carries over), so a false identity passes one point with probability <= 7.5e-8 and the 15
//! points here (3 per d) with probability <= (7.5e-8)^15 < 1e-106.
#![cfg(feature = "exact")]

use num_rational::BigRational;

use enskog::mixture::appendix_prefactor;
use enskog::model::CollisionParameters;
use enskog::moments::exact::{self, ExactParameters, Field, Surd, sample, sixth};
use enskog::moments::ring::{Exact, Parts, RingParameters};
use enskog::moments::{closed, sonine2};
use enskog::scene::Scene;

type Q = BigRational;

fn same(engine: &Surd<Q>, closed: &Parts<Exact>) -> bool {
    engine.self_part == closed.self_part.0 && engine.cross_part == closed.cross_part.0
}

/// The nine new terms of both species equal the sixth-degree exact engine, self and cross parts
/// separately; and that engine's first-Sonine terms equal the engine of docs/exact.md (two independent
/// codings of the same integrals).
#[test]
fn second_sonine_terms_equal_the_exact_engine_identically() {
    let mut rng = sample::SplitMix(0x5E6);
    for d in 2..=6 {
        for _ in 0..3 {
            let (p, theta) = sample::point(&mut rng, d);
            let e = sixth::expansion(&p, &theta).unwrap();
            let first = exact::expansion(&p, &theta).unwrap();
            let rp = RingParameters::from_exact(&p);
            let th = [Exact(theta[0].clone()), Exact(theta[1].clone())];
            for (i, ei) in e.iter().enumerate() {
                let q = sonine2::parts(&rp, &th, i);
                let pairs = [
                    (&ei.zeta.a3_self, &q.zeta_a3_self),
                    (&ei.zeta.a3_other, &q.zeta_a3_other),
                    (&ei.sigma.a3_self, &q.sigma_a3_self),
                    (&ei.sigma.a3_other, &q.sigma_a3_other),
                    (&ei.sixth.constant, &q.sixth0),
                    (&ei.sixth.lambda_self, &q.sixth_lambda_self),
                    (&ei.sixth.lambda_other, &q.sixth_lambda_other),
                    (&ei.sixth.a3_self, &q.sixth_a3_self),
                    (&ei.sixth.a3_other, &q.sixth_a3_other),
                ];
                for (k, (x, y)) in pairs.into_iter().enumerate() {
                    assert!(!x.is_zero(), "d = {d}: term {k} is zero, the comparison would be vacuous");
                    assert!(same(x, y), "d = {d}, species {}, term {k}: engine {x:?} vs closed {y:?}", i + 1);
                }
                let f = &first[i];
                for (a, b) in [
                    (&ei.zeta.constant, &f.zeta.constant),
                    (&ei.zeta.lambda_self, &f.zeta.lambda_self),
                    (&ei.zeta.lambda_other, &f.zeta.lambda_other),
                    (&ei.sigma.constant, &f.sigma.constant),
                    (&ei.sigma.lambda_self, &f.sigma.lambda_self),
                    (&ei.sigma.lambda_other, &f.sigma.lambda_other),
                ] {
                    assert_eq!(a, b, "d = {d}, species {}", i + 1);
                }
            }
        }
    }
}

/// The comparison can fail: the closed forms at swapped temperatures differ from the engine.
#[test]
fn the_identity_check_rejects_a_wrong_input() {
    let mut rng = sample::SplitMix(0x5E7);
    for d in 2..=6 {
        let (p, theta) = sample::point(&mut rng, d);
        let e = sixth::expansion(&p, &theta).unwrap();
        let rp = RingParameters::from_exact(&p);
        let q = sonine2::parts(&rp, &[Exact(theta[1].clone()), Exact(theta[0].clone())], 0);
        assert!(!same(&e[0].sixth.constant, &q.sixth0), "d = {d}");
        assert!(!same(&e[0].zeta.a3_self, &q.zeta_a3_self), "d = {d}");
    }
}

fn set_alpha(p: &mut ExactParameters<Q>, a: [Q; 3]) {
    let [a11, a12, a22] = a;
    p.alpha = [[a11, a12.clone()], [a12, a22]];
}

/// Elastic collisions at a common temperature: the Maxwellians are the equilibrium, so the sixth-degree
/// moment vanishes at a3 = lambda = 0 (and does not at unequal temperatures); elastic self collisions
/// conserve energy, so the self part of every a3 term of zeta_i* vanishes.
#[test]
fn elastic_limits() {
    let mut rng = sample::SplitMix(0x5E8);
    for d in 2..=6 {
        let (mut p, _) = sample::point(&mut rng, d);
        set_alpha(&mut p, [Q::one(), Q::one(), Q::one()]);
        let tau = rng.dyadic(20);
        let theta = [tau.div(&p.mu[1][0]), tau.div(&p.mu[0][1])];
        let rp = RingParameters::from_exact(&p);
        let th = theta.clone().map(Exact);
        for i in 0..2 {
            let q = sonine2::parts(&rp, &th, i);
            assert!(q.sixth0.self_part.0.is_zero() && q.sixth0.cross_part.0.is_zero(), "d = {d}");
            assert!(q.zeta_a3_self.self_part.0.is_zero(), "d = {d}");
        }
        let hot = [Exact(theta[0].mul(&Q::int(2))), Exact(theta[1].clone())];
        assert!(!sonine2::parts(&rp, &hot, 0).sixth0.cross_part.0.is_zero());
        // inelastic self collisions: the a3 term of the cooling rate has a self part
        let (mut p2, theta2) = sample::point(&mut rng, d);
        let a12 = p2.alpha[0][1].clone();
        set_alpha(&mut p2, [Q::ratio(1, 2), a12, Q::ratio(1, 3)]);
        let q = sonine2::parts(&RingParameters::from_exact(&p2), &theta2.map(Exact), 0);
        assert!(!q.zeta_a3_self.self_part.0.is_zero());
    }
}

fn to_q(x: f64) -> Q {
    Q::from_float(x).expect("finite")
}

fn exact_parameters(p: &CollisionParameters) -> ExactParameters<Q> {
    let e = ExactParameters::from_collision(p);
    let m = |a: &[[f64; 2]; 2]| a.map(|r| r.map(to_q));
    ExactParameters {
        dimension: e.dimension,
        x: e.x.map(to_q),
        mu: m(&e.mu),
        g: m(&e.g),
        size_factor: m(&e.size_factor),
        alpha: m(&e.alpha),
    }
}

/// The f64 closed forms (the code the solvers run) at the Fig. 1 mixture against the rational engine at
/// the same, exactly converted, inputs; tolerance 1e-12 of |self part| + |cross part| (O(10^2) rounded
/// operations on O(1) numbers; the sixth-degree polynomials have coefficients up to ~4e3, whose
/// cancellation the magnitude-based tolerance covers only if it stays below 1e4: checked here).
#[test]
fn f64_closed_forms_match_the_rational_engine_at_fig1() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let ep = exact_parameters(&p);
    for chi1 in [0.4, 0.9, 1.0, 1.3, 0.9 / p.x[0]] {
        let th = closed::thetas(&p, chi1);
        let e = sixth::expansion(&ep, &th.map(to_q)).unwrap();
        let c = sonine2::coefficients(&p, chi1);
        let (lambda, a3) = ([0.08, -0.05], [-0.01, 0.02]);
        let m = sonine2::moments(&p, chi1, lambda, a3);
        for i in 0..2 {
            let (ti, tj) = (th[i], th[1 - i]);
            let v = |s: &Surd<Q>| s.value(ti, tj, p.prefactor);
            let mag = |s: &Surd<Q>| {
                Surd { self_part: s.self_part.to_f64().abs(), cross_part: s.cross_part.to_f64().abs() }.value(
                    ti,
                    tj,
                    p.prefactor,
                )
            };
            let ci = &c[i];
            let x = &e[i];
            for (k, (got, s)) in [
                (ci.zeta_a3_self, &x.zeta.a3_self),
                (ci.zeta_a3_other, &x.zeta.a3_other),
                (ci.sigma_a3_self, &x.sigma.a3_self),
                (ci.sigma_a3_other, &x.sigma.a3_other),
                (ci.sixth0, &x.sixth.constant),
                (ci.sixth_lambda_self, &x.sixth.lambda_self),
                (ci.sixth_lambda_other, &x.sixth.lambda_other),
                (ci.sixth_a3_self, &x.sixth.a3_self),
                (ci.sixth_a3_other, &x.sixth.a3_other),
            ]
            .into_iter()
            .enumerate()
            {
                let (want, tol) = (v(s), 1e-12 * mag(s));
                assert!((got - want).abs() <= tol, "chi1 = {chi1}, species {}, term {k}: {got} vs {want}", i + 1);
            }
            let (li, lj, ai, aj) = (lambda[i], lambda[1 - i], a3[i], a3[1 - i]);
            let w = [1.0, li, lj, ai, aj];
            for (what, got, t) in
                [("zeta", m.zeta[i], &x.zeta), ("Sigma", m.sigma[i], &x.sigma), ("Sigma6", m.sixth[i], &x.sixth)]
            {
                let want: f64 = t.terms().iter().zip(w).map(|(s, c)| c * v(s)).sum();
                let tol: f64 = 1e-12 * t.terms().iter().zip(w).map(|(s, c)| c.abs() * mag(s)).sum::<f64>();
                assert!((got - want).abs() <= tol, "chi1 = {chi1}, species {}, {what}: {got} vs {want}", i + 1);
            }
        }
    }
}

/// Bad input is a typed error naming the field.
#[test]
fn bad_input_is_a_field_error() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let field = |r: enskog::error::Result<_>| match r {
        Err(enskog::error::Error::InvalidField { field, .. }) => field,
        other => panic!("expected a field error, got {other:?}"),
    };
    assert_eq!(field(sonine2::try_moments(&p, 0.0, [0.0; 2], [0.0; 2])), "chi1");
    assert_eq!(field(sonine2::try_moments(&p, 1.0, [0.0, f64::INFINITY], [0.0; 2])), "lambda");
    assert_eq!(field(sonine2::try_moments(&p, 1.0, [0.0; 2], [f64::NAN, 0.0])), "a3");
    assert!(sonine2::try_moments(&p, 1.0, [0.1; 2], [0.01; 2]).is_ok());
}

/// A single gas in mixture form: m1 = m2 (M = 2, theta = 2 at chi = 1), equal sizes, g = 1, one alpha.
pub fn single_gas(d: usize, alpha: f64) -> CollisionParameters {
    CollisionParameters {
        dimension: d,
        prefactor: appendix_prefactor(d),
        x: [0.5, 0.5],
        big_m: [2.0, 2.0],
        mu: [[0.5; 2]; 2],
        g: [[1.0; 2]; 2],
        size_factor: [[1.0; 2]; 2],
        alpha: [[alpha; 2]; 2],
    }
}

/// Which single-gas steady state.
#[derive(Clone, Copy, PartialEq, Debug)]
enum State {
    /// Undriven homogeneous cooling state: Lambda* = zeta* (chi = 1), no drag, no noise.
    Cooling,
    /// White-noise thermostat without drag: the noise n = xi*/M^lambda balances the cooling, theta n = zeta*.
    WhiteNoise,
}

/// Residuals of the fourth- and sixth-degree equations (eq. 16 times c^4, c^6) of the single gas at
/// (lambda, a3), each divided by the Maxwellian moment. `linear` drops the products of (lambda, a3) with
/// the moments' own (lambda, a3) terms, as the "linear" literature versions do.
fn residuals(d: usize, alpha: f64, state: State, lambda: f64, a3: f64, linear: bool) -> [f64; 2] {
    let p = single_gas(d, alpha);
    let theta = 2.0;
    let m = sonine2::moments(&p, 1.0, [lambda; 2], [a3; 2]);
    let m0 = sonine2::moments(&p, 1.0, [0.0; 2], [0.0; 2]);
    let (zeta, sigma, sixth) = (m.zeta[0], m.sigma[0], m.sixth[0]);
    let df = d as f64;
    // degree 4: Lambda* (-2 <c^4>) + 4 gamma <c^4> - (d+2) n <c^2> = Sigma (eqs. 29.1, 29.2, p = 2)
    let m4 = 1.0 + lambda / 2.0;
    let m6 = 1.0 + 1.5 * lambda - a3;
    let c4m = df * (df + 2.0) / (4.0 * theta * theta);
    let big_lambda = if state == State::Cooling { zeta } else { 0.0 };
    let noise = if state == State::WhiteNoise { zeta / theta } else { 0.0 };
    let r4 = match (state, linear) {
        (State::Cooling, false) => -2.0 * zeta * m4 - sigma / c4m,
        (State::Cooling, true) => -2.0 * (zeta + m0.zeta[0] * lambda / 2.0) - sigma / c4m,
        // n <c^2> (d+2) / <c^4>_M = 2 theta n = 2 zeta
        (State::WhiteNoise, _) => -2.0 * zeta - sigma / c4m,
    };
    let r6 = if linear {
        // the same equation with the products (zeta - zeta_0)(m6 - 1), (zeta - zeta_0)(m4 - 1) dropped
        let z0 = m0.zeta[0];
        let l6 = sonine2::sixth_degree_residual(d, theta, 0.0, 0.0, big_lambda, 0.0, 0.0, noise, sixth);
        match state {
            State::Cooling => l6 - 3.0 * z0 * (m6 - 1.0),
            State::WhiteNoise => l6 - 3.0 * z0 * (m4 - 1.0),
        }
    } else {
        sonine2::sixth_degree_residual(d, theta, lambda, a3, big_lambda, 0.0, 0.0, noise, sixth)
    };
    [r4, r6]
}

/// Solve the two single-gas equations for (lambda, a3) by Newton with a finite-difference Jacobian
/// (the residuals are polynomials of degree <= 2; converged to 1e-14).
fn solve(d: usize, alpha: f64, state: State, linear: bool, with_a3: bool) -> (f64, f64) {
    let (mut l, mut a) = (0.0, 0.0);
    for _ in 0..50 {
        let r = residuals(d, alpha, state, l, a, linear);
        let h = 1e-6;
        let rl = residuals(d, alpha, state, l + h, a, linear);
        let ra = residuals(d, alpha, state, l, a + h, linear);
        let (j11, j21) = ((rl[0] - r[0]) / h, (rl[1] - r[1]) / h);
        let (j12, j22) = ((ra[0] - r[0]) / h, (ra[1] - r[1]) / h);
        let (dl, da) = if with_a3 {
            let det = j11 * j22 - j12 * j21;
            ((r[0] * j22 - r[1] * j12) / det, (j11 * r[1] - j21 * r[0]) / det)
        } else {
            (r[0] / j11, 0.0)
        };
        l -= dl;
        a -= da;
        if dl.abs() + da.abs() < 1e-15 {
            break;
        }
    }
    (l, a)
}

/// First Sonine, linearised, single gas: a2 = lambda/2 equals the closed forms of van Noije & Ernst,
/// Granular Matter 1, 57 (1998): a2 = 16(1-alpha)(1-2alpha^2)/(9 + 24d - alpha(41 - 8d) + 30(1-alpha)alpha^2)
/// (cooling) and 16(1-alpha)(1-2alpha^2)/(73 + 56d - 24 d alpha - 105 alpha + 30(1-alpha)alpha^2) (white
/// noise). This checks the moment equations the second-Sonine solve below uses.
#[test]
fn single_gas_first_sonine_reproduces_van_noije_ernst() {
    for d in 2..=5 {
        let df = d as f64;
        for alpha in [0.3, 0.5, 0.7, 0.9, 0.99] {
            let num = 16.0 * (1.0 - alpha) * (1.0 - 2.0 * alpha * alpha);
            let hcs = num / (9.0 + 24.0 * df - alpha * (41.0 - 8.0 * df) + 30.0 * (1.0 - alpha) * alpha * alpha);
            let wn =
                num / (73.0 + 56.0 * df - 24.0 * df * alpha - 105.0 * alpha + 30.0 * (1.0 - alpha) * alpha * alpha);
            let (l, _) = solve(d, alpha, State::Cooling, true, false);
            assert!((l / 2.0 - hcs).abs() <= 1e-10 * (1.0 + hcs.abs()), "d={d} alpha={alpha}: {} vs {hcs}", l / 2.0);
            let (l, _) = solve(d, alpha, State::WhiteNoise, true, false);
            assert!((l / 2.0 - wn).abs() <= 1e-10 * (1.0 + wn.abs()), "d={d} alpha={alpha} WN: {} vs {wn}", l / 2.0);
        }
    }
}

/// Prints the single-gas second-Sonine a2, a3 (linear and with products) for docs/beyond-sonine.md:
/// `cargo test --test sonine2 single_gas_second_sonine_table -- --nocapture`.
#[test]
fn single_gas_second_sonine_table() {
    for state in [State::Cooling, State::WhiteNoise] {
        for d in [2, 3] {
            for alpha in [0.3, 0.5, 0.7, 0.8, 0.9, 0.95] {
                let (l1, _) = solve(d, alpha, state, true, false);
                let (l, a) = solve(d, alpha, state, true, true);
                let (ln, an) = solve(d, alpha, state, false, true);
                println!(
                    "{state:?} d={d} alpha={alpha}: first a2 = {:.5}; second (linear) a2 = {:.5} a3 = {:.5}; second (products kept) a2 = {:.5} a3 = {:.5}",
                    l1 / 2.0,
                    l / 2.0,
                    a,
                    ln / 2.0,
                    an
                );
                let r = residuals(d, alpha, state, ln, an, false);
                assert!(r[0].abs() < 1e-12 && r[1].abs() < 1e-12);
            }
        }
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-13 * (a.abs() + b.abs())
}

/// Relabelling the species (1 <-> 2) maps the second-Sonine moments of species 1 onto species 2.
#[test]
fn relabelling_swaps_the_species() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let sw = |m: &[[f64; 2]; 2]| [[m[1][1], m[1][0]], [m[0][1], m[0][0]]];
    let r = CollisionParameters {
        x: [p.x[1], p.x[0]],
        big_m: [p.big_m[1], p.big_m[0]],
        mu: sw(&p.mu),
        g: sw(&p.g),
        size_factor: sw(&p.size_factor),
        alpha: sw(&p.alpha),
        ..p
    };
    let (lambda, a3) = ([0.04, -0.02], [0.01, -0.005]);
    for chi1 in [0.5, 1.0, 1.4] {
        let a = sonine2::moments(&p, chi1, lambda, a3);
        let b = sonine2::moments(&r, p.chi2(chi1), [lambda[1], lambda[0]], [a3[1], a3[0]]);
        for i in 0..2 {
            assert!(close(a.zeta[i], b.zeta[1 - i]) && close(a.sigma[i], b.sigma[1 - i]), "{a:?} {b:?}");
            assert!(close(a.sixth[i], b.sixth[1 - i]), "{a:?} {b:?}");
        }
    }
}

/// Mechanically equal species at chi = 1 and equal (lambda, a3): one gas, so both species have the same
/// moments whatever the mole fractions; and they differ once the coefficients differ.
#[test]
fn equal_species_are_one_gas() {
    for d in 2..=5 {
        let p = CollisionParameters { x: [0.3, 0.7], g: [[1.2; 2]; 2], ..single_gas(d, 0.75) };
        let m = sonine2::moments(&p, 1.0, [0.07; 2], [-0.02; 2]);
        assert!(close(m.zeta[0], m.zeta[1]) && close(m.sigma[0], m.sigma[1]) && close(m.sixth[0], m.sixth[1]));
        let m = sonine2::moments(&p, 1.0, [0.07; 2], [-0.02, 0.02]);
        assert!(!close(m.sixth[0], m.sixth[1]));
    }
}

/// The dual-number path of the second-Sonine moments: one Dual64 evaluation per variable against central
/// differences (step 1e-5; truncation ~1e-10, rounding ~1e-11 of the O(10) scale; tolerance 1e-7 of it).
#[test]
fn dual_derivatives_match_central_differences() {
    use num_dual::Dual64;
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let x0 = [1.1, 0.06, -0.04, 0.01, -0.02]; // chi1, lambda_1, lambda_2, a3_1, a3_2
    let eval = |x: [f64; 5]| sonine2::moments(&p, x[0], [x[1], x[2]], [x[3], x[4]]);
    let h = 1e-5;
    for var in 0..5 {
        let x: [Dual64; 5] =
            std::array::from_fn(
                |k| if k == var { Dual64::from_re(x0[k]).derivative() } else { Dual64::from_re(x0[k]) },
            );
        let m = sonine2::moments(&p, x[0], [x[1], x[2]], [x[3], x[4]]);
        let shift = |dx: f64| {
            let mut y = x0;
            y[var] += dx;
            eval(y)
        };
        let (up, dn) = (shift(h), shift(-h));
        for i in 0..2 {
            for (got, u, l, v) in [
                (m.zeta[i].eps, up.zeta[i], dn.zeta[i], m.zeta[i].re),
                (m.sigma[i].eps, up.sigma[i], dn.sigma[i], m.sigma[i].re),
                (m.sixth[i].eps, up.sixth[i], dn.sixth[i], m.sixth[i].re),
            ] {
                let fd = (u - l) / (2.0 * h);
                assert!((got - fd).abs() <= 1e-7 * (1.0 + v.abs()), "var {var}, species {i}: {got} vs {fd}");
            }
        }
    }
}
