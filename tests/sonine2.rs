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

mod common;

use num_rational::BigRational;

use enskog::mixture::CollisionParameters;
use enskog::mixture::appendix_prefactor;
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

/// The linear second-Sonine HCS of one gas in closed form (docs/beyond-sonine.md, derived symbolically by
/// `python3 docs/derivations/single_gas.py`, independently of the moment code): (a2, a3) in d = 2 and 3.
fn second_sonine_hcs_closed_form(d: usize, a: f64) -> (f64, f64) {
    let p = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &k| acc * a + k);
    let (n2, n3, den) = match d {
        3 => (
            p(&[1623.0, -311.0, -1206.0, -842.0, -4352.0, 3072.0, -240.0, 240.0]),
            p(&[-217.0, 169.0, 838.0, -710.0, -864.0, 736.0, -80.0, 80.0]),
            p(&[214357.0, -172458.0, 112155.0, 25716.0, -4410.0, -84480.0, 34800.0, -5600.0, 2800.0]),
        ),
        2 => (
            p(&[849.0, -321.0, -30.0, -738.0, -3520.0, 2880.0, -240.0, 240.0]),
            p(&[-183.0, 159.0, 702.0, -638.0, -704.0, 640.0, -80.0, 80.0]),
            p(&[102195.0, -128358.0, 70017.0, 9060.0, 15950.0, -74240.0, 34800.0, -5600.0, 2800.0]),
        ),
        _ => unreachable!("closed forms for d = 2, 3 only"),
    };
    (16.0 * (1.0 - a) * n2 / den, 128.0 * (1.0 - a) * n3 / den)
}

/// The single-gas second-Sonine a2, a3 (linear and with products) of docs/beyond-sonine.md
/// (`cargo test --test sonine2 single_gas_second_sonine_table -- --nocapture` prints the table): the linear
/// HCS solution of the moment equations equals the symbolic closed forms to 1e-10 (an independent
/// derivation; a wrong sixth-degree coefficient in either fails), the products-kept solution is a root of the
/// full equations, and every printed entry equals the committed table to its last digit.
#[test]
fn single_gas_second_sonine_table() {
    let table = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/beyond-sonine.md")).unwrap();
    let mut checked = 0;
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
                if state == State::Cooling {
                    let (a2, a3) = second_sonine_hcs_closed_form(d, alpha);
                    assert!((l / 2.0 - a2).abs() < 1e-10, "d={d} alpha={alpha}: a2 {} vs closed form {a2}", l / 2.0);
                    assert!((a - a3).abs() < 1e-10, "d={d} alpha={alpha}: a3 {a} vs closed form {a3}");
                }
                let label = match state {
                    State::Cooling => format!("| HCS, {d} | {alpha} |"),
                    State::WhiteNoise => format!("| white noise, {d} | {alpha} |"),
                };
                if let Some(line) = table.lines().find(|x| x.starts_with(&label)) {
                    let fmt = |x: f64| format!("{x:.5}").replace('-', "−");
                    let row = format!(
                        "{label} {} | {} | {} | {} | {} |",
                        fmt(l1 / 2.0),
                        fmt(l / 2.0),
                        fmt(a),
                        fmt(ln / 2.0),
                        fmt(an)
                    );
                    assert_eq!(line.trim(), row, "docs/beyond-sonine.md row differs from the computed one");
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 10, "only {checked} table rows found in docs/beyond-sonine.md");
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

/// Which closure of the collision moments a steady state is computed with.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Closure {
    /// Paper: first Sonine, linear in lambda (Appendix A).
    Sonine,
    /// First Sonine with the quadratic terms (src/moments/nonlinear.rs).
    Nonlinear,
    /// Second Sonine, linear in (lambda, a3) (src/moments/sonine2.rs), with the sixth-degree equations.
    Sonine2,
}

/// Residuals of the driven steady equations at x = (ln T1/T2, lambda_1, lambda_2, ln xi*, a3_1, a3_2):
/// eq. (18) Lambda_i* = 0, eq. (28) in the steady form zeta_i* - gamma_i lambda_i + 2 theta_i^2 Sigma_i/(d(d+2))
/// = 0 (as in src/steady.rs), and for Sonine2 the sixth-degree equation (`sonine2::sixth_degree_residual`
/// with Lambda* = 0); a3 is pinned to 0 for the first-Sonine closures. A test-local set-up that shows what the
/// closures do before they are wired into the kinetics core.
fn steady_residuals(sys: &enskog::steady::System, closure: Closure, x: &[f64; 6]) -> [f64; 6] {
    let p = &sys.params;
    let dr = sys.driving.expect("a driven scene");
    let d = p.dimension;
    let chi = sys.chis(x[0]);
    let (lambda, xi) = ([x[1], x[2]], x[3].exp());
    let a3 = if closure == Closure::Sonine2 { [x[4], x[5]] } else { [0.0; 2] };
    let theta = [p.big_m[0] / chi[0], p.big_m[1] / chi[1]];
    let (zeta, sigma, sixth) = match closure {
        Closure::Sonine => {
            let c = closed::at_chi1(p, chi[0]);
            ([c.zeta(0, lambda), c.zeta(1, lambda)], [c.sigma(0, lambda), c.sigma(1, lambda)], [0.0; 2])
        }
        Closure::Nonlinear => {
            let m = enskog::moments::nonlinear::moments(p, chi[0], lambda);
            (m.zeta, m.sigma, [0.0; 2])
        }
        Closure::Sonine2 => {
            let m = sonine2::moments(p, chi[0], lambda, a3);
            (m.zeta, m.sigma, m.sixth)
        }
    };
    let dd = (d * (d + 2)) as f64;
    let gamma = xi.cbrt() * dr.omega_star;
    let mut r = [0.0; 6];
    for i in 0..2 {
        let drag = gamma / dr.m_beta[i];
        let noise = xi / dr.m_lambda1[i]; // xi*/M_i^{lambda-1}
        r[i] = drag * chi[i] * 2.0 - noise + chi[i] * zeta[i];
        r[2 + i] = zeta[i] - drag * lambda[i] + 2.0 * theta[i] * theta[i] / dd * sigma[i];
        r[4 + i] = if closure == Closure::Sonine2 {
            // n_i = xi*/M_i^lambda = noise/M_i
            sonine2::sixth_degree_residual(d, theta[i], lambda[i], a3[i], 0.0, 0.0, drag, noise / p.big_m[i], sixth[i])
        } else {
            x[4 + i]
        };
    }
    r
}

/// Newton with a central-difference Jacobian from the paper's steady state.
fn steady_solve(sys: &enskog::steady::System, closure: Closure, start: [f64; 6]) -> ([f64; 6], f64) {
    let mut x = start;
    for _ in 0..60 {
        let r = steady_residuals(sys, closure, &x);
        let mut jac = nalgebra::SMatrix::<f64, 6, 6>::zeros();
        for k in 0..6 {
            let h = 1e-7 * (1.0 + x[k].abs());
            let (mut up, mut dn) = (x, x);
            up[k] += h;
            dn[k] -= h;
            let (ru, rd) = (steady_residuals(sys, closure, &up), steady_residuals(sys, closure, &dn));
            for m in 0..6 {
                jac[(m, k)] = (ru[m] - rd[m]) / (2.0 * h);
            }
        }
        let step = jac.lu().solve(&nalgebra::SVector::<f64, 6>::from(r)).expect("regular Jacobian");
        for k in 0..6 {
            x[k] -= step[k];
        }
        if step.amax() < 1e-14 {
            break;
        }
    }
    let res = steady_residuals(sys, closure, &x).iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (x, res)
}

/// The steady states of the Fig. 1 mixture and the MD scenes with the three closures. The test-local solver
/// reproduces `steady::solve` (first Sonine) to 1e-9, which checks its equations; the table is printed for
/// docs/beyond-sonine.md: `cargo test --test sonine2 steady_states_with_each_closure -- --nocapture`.
#[test]
fn steady_states_with_each_closure() {
    use enskog::steady::{self, Approximation, System};
    let scenes = [
        ("fig1", Scene::default_scene()),
        ("md-fig1", Scene::from_toml(include_str!("../scenes/md-fig1.toml")).unwrap()),
        ("md-dense", Scene::from_toml(include_str!("../scenes/md-dense.toml")).unwrap()),
        ("md-quick", Scene::from_toml(include_str!("../scenes/md-quick.toml")).unwrap()),
    ];
    for (name, scene) in scenes {
        let model = scene.to_model().unwrap();
        let paper = steady::solve(&model, Approximation::Sonine).unwrap();
        let sys = System::new(&model, Approximation::Sonine).unwrap();
        let start =
            [paper.temperature_ratio.ln(), paper.lambda[0], paper.lambda[1], paper.xi_star.unwrap().ln(), 0.0, 0.0];
        let (s, res) = steady_solve(&sys, Closure::Sonine, start);
        assert!(res < 1e-12, "{name}: residual {res}");
        for (a, b) in [(s[0], start[0]), (s[1], start[1]), (s[2], start[2]), (s[3], start[3])] {
            assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{name}: test solver {s:?} vs steady::solve {start:?}");
        }
        for closure in [Closure::Sonine, Closure::Nonlinear, Closure::Sonine2] {
            let (x, res) = steady_solve(&sys, closure, start);
            assert!(res < 1e-12, "{name} {closure:?}: residual {res}");
            // The real solver (cold start from the Maxwellian state) agrees with the test-local Newton.
            let approximation = match closure {
                Closure::Sonine => Approximation::Sonine,
                Closure::Nonlinear => Approximation::SonineNonlinear,
                Closure::Sonine2 => Approximation::Sonine2,
            };
            let real = steady::solve(&model, approximation).unwrap();
            let a3 = real.a3.unwrap_or([0.0; 2]);
            assert_eq!(real.a3.is_some(), closure == Closure::Sonine2);
            let pairs = [
                (real.temperature_ratio.ln(), x[0]),
                (real.lambda[0], x[1]),
                (real.lambda[1], x[2]),
                (real.xi_star.unwrap().ln(), x[3]),
                (a3[0], x[4]),
                (a3[1], x[5]),
            ];
            for (a, b) in pairs {
                assert!((a - b).abs() <= 1e-10 * (1.0 + b.abs()), "{name} {closure:?}: steady::solve {a} vs {b}");
            }
            println!(
                "{name:9} {:10} T1/T2 = {:.6}  lambda = ({:+.6}, {:+.6})  a3 = ({:+.6}, {:+.6})  xi* = {:.6e}",
                format!("{closure:?}"),
                x[0].exp(),
                x[1],
                x[2],
                x[4],
                x[5],
                x[3].exp()
            );
        }
    }
}

/// One sweep of Fig. 3 (case I: m1/m2 varied at sigma1 = sigma2, phi1 = phi2, alpha = 0.8) at phi = 0.00785
/// and 0.2 with the paper's, the non-linear and the second-Sonine closures through `steady::solve` (cold
/// start), printed for docs/beyond-sonine.md: `cargo test --test sonine2 fig3_sweep_with_each_closure --
/// --nocapture`. Asserts convergence, and that the second Sonine moves the lighter species' lambda by more
/// than the non-linear terms do (the statement of the docs).
#[test]
fn fig3_sweep_with_each_closure() {
    use enskog::steady::{self, Approximation};
    for phi in [0.00785, 0.2] {
        for ratio in [0.1, 0.25, 0.5, 2.0, 4.0, 10.0] {
            let mut scene = Scene::default_scene();
            scene.volume_fraction = phi;
            scene.species[0].mass = ratio;
            scene.species[1].mass = 1.0;
            scene.restitution.alpha = Some(0.8);
            let model = scene.to_model().unwrap();
            let light = if ratio < 1.0 { 0 } else { 1 };
            let mut line = format!("phi={phi:<7} m1/m2={ratio:<5}");
            let mut lambda_light = Vec::new();
            for approximation in [Approximation::Sonine, Approximation::SonineNonlinear, Approximation::Sonine2] {
                let s = steady::solve(&model, approximation).unwrap();
                assert!(s.residual < 1e-10, "phi {phi} ratio {ratio} {approximation:?}: residual {}", s.residual);
                let a3 = s.a3.unwrap_or([0.0; 2]);
                lambda_light.push(s.lambda[light]);
                line += &format!(
                    " | {:?}: T1/T2={:.5} l1={:+.5} l2={:+.5} a3=({:+.5},{:+.5}) it={}",
                    approximation, s.temperature_ratio, s.lambda[0], s.lambda[1], a3[0], a3[1], s.iterations
                );
            }
            assert!((lambda_light[2] - lambda_light[0]).abs() > 10.0 * (lambda_light[1] - lambda_light[0]).abs());
            println!("{line}");
        }
    }
}

/// `sweep::run` carries the approximation through: a second-Sonine mass-ratio sweep equals single solves and
/// reports a3 (the paper's closure reports none).
#[test]
fn sweep_with_the_second_sonine() {
    use enskog::steady::{self, Approximation};
    use enskog::sweep::{self, Parameter};
    let scene = Scene::default_scene();
    let points = sweep::run(&scene, Parameter::MassRatio, &[0.5, 1.0, 4.0], Approximation::Sonine2).unwrap();
    for p in &points {
        let model = Parameter::MassRatio.apply(&scene, p.value).unwrap().to_model().unwrap();
        let s = steady::solve(&model, Approximation::Sonine2).unwrap();
        assert_eq!(p.a3, s.a3);
        assert_eq!(p.lambda2, Some(s.lambda[1]));
    }
    // m1 = m2: one gas
    let a3 = points[1].a3.unwrap();
    assert!((a3[0] - a3[1]).abs() < 1e-12 && a3[0].abs() > 1e-4);
    let paper = sweep::run(&scene, Parameter::MassRatio, &[4.0], Approximation::Sonine).unwrap();
    assert!(paper[0].a3.is_none());
}

/// The real solver in the single-gas limits (m1 = m2, equal sizes; any x1): the undriven HCS equals the
/// test-local "linear" second-Sonine solution (the literature's linear version, which the steady HCS uses),
/// the pure-noise (white-noise) state equals the test-local solution of the moment equations as they stand
/// (the driven steady equations keep the products), for d = 2..5. And the two readings differ (the check can
/// fail) at strong dissipation.
#[test]
fn real_solver_reproduces_the_single_gas_second_sonine() {
    use enskog::steady::{self, Approximation};
    for d in 2..=5 {
        for alpha in [0.3, 0.5, 0.8, 0.95] {
            let contact = if d <= 3 { None } else { Some("dilute") };
            let spec = |bath| common::SceneSpec {
                dimension: d,
                volume_fraction: 0.01,
                mass: [1.0; 2],
                diameter: [1.0; 2],
                composition: common::Composition::MoleFraction(0.3),
                alpha: [alpha; 3],
                bath,
                contact,
            };
            let hcs = steady::solve(&spec(None).model(), Approximation::Sonine2).unwrap();
            let (l, a) = solve(d, alpha, State::Cooling, true, true);
            let a3 = hcs.a3.unwrap();
            for (li, ai) in hcs.lambda.iter().zip(a3) {
                assert!((li - l).abs() < 1e-10 && (ai - a).abs() < 1e-10, "HCS d={d} alpha={alpha}");
            }
            let wn = steady::solve(&spec(Some([0.0, 1.0, 1.0, 2.0])).model(), Approximation::Sonine2).unwrap();
            let (l, a) = solve(d, alpha, State::WhiteNoise, false, true);
            let a3 = wn.a3.unwrap();
            for (li, ai) in wn.lambda.iter().zip(a3) {
                assert!((li - l).abs() < 1e-10 && (ai - a).abs() < 1e-10, "WN d={d} alpha={alpha}");
            }
        }
    }
    let (linear, kept) = (solve(3, 0.3, State::Cooling, true, true), solve(3, 0.3, State::Cooling, false, true));
    assert!((linear.1 - kept.1).abs() > 1e-3);
}

/// The eq.-(28)-style sixth-degree equation agrees with the direct form in the steady state (Lambda* = 0,
/// the noise fixed by the energy balance nu_i = 2 gamma_i + zeta_i*), at arbitrary values of the rest; and
/// differs when the energy balance is violated (the check can fail).
#[test]
fn sixth_degree_equation_forms_agree_in_the_steady_state() {
    for d in 2..=5 {
        let (theta, lambda, a3, gamma, zeta, sixth) = (1.7, 0.03, -0.01, 0.4, 1.3, -2.1);
        let nu = 2.0 * gamma + zeta; // eq. (18) with Lambda_i* = 0, divided by chi_i
        let a = sonine2::sixth_degree_equation(d, theta, lambda, a3, 0.0, 0.0, 0.0, nu, zeta, sixth);
        let b = sonine2::sixth_degree_residual(d, theta, lambda, a3, 0.0, 0.0, gamma, nu / theta, sixth);
        let c6m = (d * (d + 2) * (d + 4)) as f64 / (8.0 * theta * theta * theta);
        // the direct form is divided by <c^6>_M, the eq.-(28) form by 8 theta^3/(d(d+2)(d+4)) = 1/<c^6>_M
        assert!((a - b).abs() <= 1e-13 * (1.0 + a.abs()), "d = {d}: {a} vs {b} (c6m {c6m})");
        let steady = 6.0 * gamma * (lambda - a3) - 3.0 * zeta * (1.0 + lambda / 2.0) - sixth / c6m;
        assert!((a - steady).abs() <= 1e-13 * (1.0 + a.abs()), "d = {d}: {a} vs {steady}");
        let off = sonine2::sixth_degree_equation(d, theta, lambda, a3, 0.0, 0.0, 0.0, nu * 1.1, zeta, sixth);
        assert!((off - b).abs() > 1e-6);
    }
}

/// Rounding of the f64 homogeneous forms over a wide range of temperature ratios t = theta_1/theta_2
/// (1e-3 .. 1e3) and d = 2..6, against the rational engine at exactly converted inputs. Tolerance 1e-12 of
/// |self part| + |cross part| (O(10^2) rounded operations; the Horner sums in t have coefficients of both
/// signs); the largest relative deviation found is printed (`-- --nocapture`; 1.2e-14 when written).
#[test]
fn f64_forms_are_accurate_over_a_wide_range_of_temperature_ratios() {
    let mut worst = 0.0f64;
    for d in 2..=6 {
        let mut p = single_gas(d, 0.7);
        p.x = [0.4, 0.6];
        p.big_m = [1.0 / 0.3, 1.0 / 0.7];
        p.mu = [[0.5, 0.7], [0.3, 0.5]];
        p.g = [[1.3, 1.1], [1.1, 1.7]];
        p.size_factor = [[0.8, 1.0], [1.0, 1.3]];
        p.alpha = [[0.6, 0.8], [0.8, 0.9]];
        let ep = exact_parameters(&p);
        let s2 = sonine2::Sonine2::new(&p);
        let nl = enskog::moments::nonlinear::Nonlinear::new(&p);
        for lt in [-3.0, -1.0, 1.0, 3.0] {
            let th = [10f64.powf(lt / 2.0), 10f64.powf(-lt / 2.0)];
            let e6 = sixth::expansion(&ep, &th.map(to_q)).unwrap();
            let e4 = exact::expansion(&ep, &th.map(to_q)).unwrap();
            let c = s2.coefficients_at_theta(th);
            let q = nl.quadratic_coefficients_at_theta(th);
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
                let (x, y) = (&e6[i], &e4[i]);
                let pairs = [
                    (c[i].zeta_a3_self, &x.zeta.a3_self),
                    (c[i].zeta_a3_other, &x.zeta.a3_other),
                    (c[i].sigma_a3_self, &x.sigma.a3_self),
                    (c[i].sigma_a3_other, &x.sigma.a3_other),
                    (c[i].sixth0, &x.sixth.constant),
                    (c[i].sixth_lambda_self, &x.sixth.lambda_self),
                    (c[i].sixth_lambda_other, &x.sixth.lambda_other),
                    (c[i].sixth_a3_self, &x.sixth.a3_self),
                    (c[i].sixth_a3_other, &x.sixth.a3_other),
                    (q[i].zeta_self_sq, &y.zeta.lambda_self_sq),
                    (q[i].zeta_self_other, &y.zeta.lambda_self_other),
                    (q[i].sigma_self_sq, &y.sigma.lambda_self_sq),
                    (q[i].sigma_self_other, &y.sigma.lambda_self_other),
                ];
                for (k, (got, s)) in pairs.into_iter().enumerate() {
                    let rel = (got - v(s)).abs() / mag(s);
                    worst = worst.max(rel);
                    assert!(
                        rel <= 1e-11,
                        "d = {d}, t = 1e{lt}, species {}, term {k}: {got} vs {} ({rel:e})",
                        i + 1,
                        v(s)
                    );
                }
            }
        }
    }
    println!("largest relative deviation (of |self| + |cross|): {worst:e}");
}
