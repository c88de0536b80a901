//! The non-linear first Sonine approximation (src/moments/nonlinear.rs): the closed forms of the
//! lambda_i^2 and lambda_i lambda_j terms of zeta_i* (eq. zetaired) and Sigma_i (eq. 29) against the exact
//! engine (src/moments/exact), identically over BigRational, and in f64 at the Fig. 1 mixture.
//!
//! Schwartz-Zippel (docs/exact.md, Sec. 5; docs/beyond-sonine.md, Sec. 3): every compared quantity is a
//! rational function of the sampled coordinates (theta_i, theta_j, alpha_ij, mu, x, g, size factors);
//! after clearing denominators the difference is a polynomial of total degree <= 80, and every coordinate
//! is drawn from a set of 2^30 rationals, so a false identity survives one point with probability
//! <= 80/2^30 = 7.5e-8 and the 15 points used here (3 per d = 2..6) with probability <= (7.5e-8)^15 < 1e-106.
#![cfg(feature = "exact")]

use num_dual::Dual64;
use num_rational::BigRational;

use enskog::mixture::CollisionParameters;
use enskog::moments::exact::{self, ExactParameters, Field, Surd, sample};
use enskog::moments::nonlinear;
use enskog::moments::ring::{Exact, Parts, RingParameters};
use enskog::scene::Scene;

type Q = BigRational;

fn same(engine: &Surd<Q>, closed: &Parts<Exact>) -> bool {
    engine.self_part == closed.self_part.0 && engine.cross_part == closed.cross_part.0
}

/// The four quadratic terms of both species equal the exact engine's lambda_self_sq and lambda_self_other,
/// self and cross parts separately, as exact rationals: 3 random points per d = 2..6.
#[test]
fn quadratic_terms_equal_the_exact_engine_identically() {
    let mut rng = sample::SplitMix(0x2A11);
    for d in 2..=6 {
        for _ in 0..3 {
            let (p, theta) = sample::point(&mut rng, d);
            let e = exact::expansion(&p, &theta).unwrap();
            let rp = RingParameters::from_exact(&p);
            let th = [Exact(theta[0].clone()), Exact(theta[1].clone())];
            for (i, ei) in e.iter().enumerate() {
                let q = nonlinear::quadratic_parts(&rp, &th, i);
                let pairs = [
                    (&ei.zeta.lambda_self_sq, &q.zeta_self_sq),
                    (&ei.zeta.lambda_self_other, &q.zeta_self_other),
                    (&ei.sigma.lambda_self_sq, &q.sigma_self_sq),
                    (&ei.sigma.lambda_self_other, &q.sigma_self_other),
                ];
                for (k, (x, y)) in pairs.into_iter().enumerate() {
                    assert!(!x.is_zero(), "d = {d}: term {k} is zero, the comparison would be vacuous");
                    assert!(same(x, y), "d = {d}, species {}, term {k}: engine {x:?} vs closed {y:?}", i + 1);
                }
            }
        }
    }
}

/// The comparison above can fail: the closed forms at swapped temperatures (a wrong input) differ from
/// the engine at every sampled point.
#[test]
fn the_identity_check_rejects_a_wrong_input() {
    let mut rng = sample::SplitMix(0x2A12);
    for d in 2..=6 {
        let (p, theta) = sample::point(&mut rng, d);
        let e = exact::expansion(&p, &theta).unwrap();
        let rp = RingParameters::from_exact(&p);
        let swapped = [Exact(theta[1].clone()), Exact(theta[0].clone())];
        let q = nonlinear::quadratic_parts(&rp, &swapped, 0);
        assert!(!same(&e[0].zeta.lambda_self_other, &q.zeta_self_other), "d = {d}");
        assert!(!same(&e[0].sigma.lambda_self_sq, &q.sigma_self_sq), "d = {d}");
    }
}

fn to_q(x: f64) -> Q {
    Q::from_float(x).expect("finite")
}

/// f64 parameters converted exactly to rationals (every f64 is a dyadic rational).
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

/// |self part| + |cross part| of an exact surd, in f64 (the scale of the rounding errors).
fn magnitude(s: &Surd<Q>, ti: f64, tj: f64, prefactor: f64) -> f64 {
    Surd { self_part: s.self_part.to_f64().abs(), cross_part: s.cross_part.to_f64().abs() }.value(ti, tj, prefactor)
}

/// The Fig. 1 mixture (scenes/fig1.toml), at temperature ratios across (0, 1/x1) and lambda of the size
/// the steady states have: the f64 closed forms (the code the solvers run) against the rational engine at
/// the same, exactly converted, inputs. Tolerance 1e-12 of the magnitude of the parts: the closed forms
/// are O(10^2) rounded operations on O(1) numbers, the rational side is exact up to the final conversion.
#[test]
fn f64_closed_forms_match_the_rational_engine_at_fig1() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let ep = exact_parameters(&p);
    for chi1 in [0.4, 0.9, 1.0, 1.3, 0.9 / p.x[0]] {
        let th = enskog::moments::closed::thetas(&p, chi1);
        let e = exact::expansion(&ep, &th.map(to_q)).unwrap();
        let q = nonlinear::quadratic_coefficients(&p, chi1);
        let lambda = [0.08, -0.05];
        let full = nonlinear::moments(&p, chi1, lambda);
        for i in 0..2 {
            let (ti, tj) = (th[i], th[1 - i]);
            let v = |s: &Surd<Q>| s.value(ti, tj, p.prefactor);
            let mag = |s: &Surd<Q>| magnitude(s, ti, tj, p.prefactor);
            let check = |got: f64, s: &Surd<Q>, what: &str| {
                let (want, tol) = (v(s), 1e-12 * mag(s));
                assert!((got - want).abs() <= tol, "chi1 = {chi1}, species {}, {what}: {got} vs {want}", i + 1);
            };
            check(q[i].zeta_self_sq, &e[i].zeta.lambda_self_sq, "zeta lambda_i^2");
            check(q[i].zeta_self_other, &e[i].zeta.lambda_self_other, "zeta lambda_i lambda_j");
            check(q[i].sigma_self_sq, &e[i].sigma.lambda_self_sq, "Sigma lambda_i^2");
            check(q[i].sigma_self_other, &e[i].sigma.lambda_self_other, "Sigma lambda_i lambda_j");
            // the full moments: all six terms of the exact expansion at these lambda
            let (li, lj) = (lambda[i], lambda[1 - i]);
            let w = [1.0, li, lj, li * li, li * lj, lj * lj];
            for (what, got, x) in [("zeta", full.zeta[i], &e[i].zeta), ("Sigma", full.sigma[i], &e[i].sigma)] {
                let want: f64 = x.terms().iter().zip(w).map(|(s, c)| c * v(s)).sum();
                let tol: f64 = 1e-12 * x.terms().iter().zip(w).map(|(s, c)| c.abs() * mag(s)).sum::<f64>();
                assert!((got - want).abs() <= tol, "chi1 = {chi1}, species {}, full {what}: {got} vs {want}", i + 1);
            }
        }
    }
}

/// The dual-number path: d/dchi1 and d/dlambda_i of the moments from one Dual64 evaluation agree with central
/// differences (step 1e-5: truncation O(h^2) ~ 1e-10, rounding O(eps/h) ~ 1e-11, relative to the O(1)
/// scale of the moments; tolerance 1e-7 of that scale).
#[test]
fn dual_derivatives_match_central_differences() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let (chi1, lambda) = (1.1, [0.06, -0.04]);
    let h = 1e-5;
    for var in 0..3 {
        let seed = |k: usize| if k == var { Dual64::from_re(0.0).derivative() } else { Dual64::from_re(0.0) };
        let c = Dual64::from_re(chi1) + seed(0);
        let l = [Dual64::from_re(lambda[0]) + seed(1), Dual64::from_re(lambda[1]) + seed(2)];
        let m = nonlinear::moments(&p, c, l);
        let at = |dx: f64| {
            let mut x = [chi1, lambda[0], lambda[1]];
            x[var] += dx;
            nonlinear::moments(&p, x[0], [x[1], x[2]])
        };
        let (up, dn) = (at(h), at(-h));
        for i in 0..2 {
            let fd_z = (up.zeta[i] - dn.zeta[i]) / (2.0 * h);
            let fd_s = (up.sigma[i] - dn.sigma[i]) / (2.0 * h);
            let scale_z = 1.0 + m.zeta[i].re.abs();
            let scale_s = 1.0 + m.sigma[i].re.abs();
            assert!((m.zeta[i].eps - fd_z).abs() <= 1e-7 * scale_z, "var {var} zeta_{i}: {} vs {fd_z}", m.zeta[i].eps);
            assert!(
                (m.sigma[i].eps - fd_s).abs() <= 1e-7 * scale_s,
                "var {var} Sigma_{i}: {} vs {fd_s}",
                m.sigma[i].eps
            );
        }
    }
}

/// Bad input is a typed error naming the field, not a NaN.
#[test]
fn bad_input_is_a_field_error() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let field = |r: enskog::error::Result<_>| match r {
        Err(enskog::error::Error::InvalidField { field, .. }) => field,
        other => panic!("expected a field error, got {other:?}"),
    };
    assert_eq!(field(nonlinear::try_moments(&p, -0.5, [0.0, 0.0])), "chi1");
    assert_eq!(field(nonlinear::try_moments(&p, 1.01 / p.x[0], [0.0, 0.0])), "chi1");
    assert_eq!(field(nonlinear::try_moments(&p, 1.0, [f64::NAN, 0.0])), "lambda");
    assert!(nonlinear::try_moments(&p, 1.0, [0.1, 0.1]).is_ok());
}

/// Single gas (m1 = m2, theta = 2 at chi = 1): the lambda^2 terms of zeta* sum to (9/4096) zeta_0, the
/// 9 a_2^2/1024 of mu_2 (Brilliantov & Poeschel 2006, a_2 = lambda/2), exactly, from the closed forms.
#[test]
fn single_gas_quadratic_cooling_term() {
    let mut rng = sample::SplitMix(0x2A13);
    for d in 2..=6 {
        let alpha = rng.dyadic(30);
        let g = rng.dyadic(20);
        let x1 = rng.dyadic(30);
        let (one, half) = (Q::one(), Q::ratio(1, 2));
        let p = ExactParameters {
            dimension: d,
            x: [x1.clone(), one.sub(&x1)],
            mu: [[half.clone(), half.clone()], [half.clone(), half.clone()]],
            g: [[g.clone(), g.clone()], [g.clone(), g.clone()]],
            size_factor: [[one.clone(), one.clone()], [one.clone(), one.clone()]],
            alpha: [[alpha.clone(), alpha.clone()], [alpha.clone(), alpha.clone()]],
        };
        let rp = RingParameters::from_exact(&p);
        let th = [Exact(Q::int(2)), Exact(Q::int(2))];
        let zeta0 = one.sub(&alpha.mul(&alpha)).mul(&g).div(&Q::int(d as i64)); // both roots are 1 at theta = 2
        for i in 0..2 {
            let q = nonlinear::quadratic_parts(&rp, &th, i);
            let v = |s: &Parts<Exact>| s.self_part.0.add(&s.cross_part.0);
            assert_eq!(v(&q.zeta_self_sq).add(&v(&q.zeta_self_other)), zeta0.mul(&Q::ratio(9, 4096)), "d = {d}");
        }
    }
}

/// The mixture with its species relabelled (1 <-> 2), at the same physical state.
pub fn relabelled(p: &CollisionParameters) -> CollisionParameters {
    let sw = |m: &[[f64; 2]; 2]| [[m[1][1], m[1][0]], [m[0][1], m[0][0]]];
    CollisionParameters {
        dimension: p.dimension,
        prefactor: p.prefactor,
        x: [p.x[1], p.x[0]],
        big_m: [p.big_m[1], p.big_m[0]],
        mu: sw(&p.mu),
        g: sw(&p.g),
        size_factor: sw(&p.size_factor),
        alpha: sw(&p.alpha),
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-13 * (a.abs() + b.abs())
}

/// Relabelling the species maps the quadratic coefficients of species 1 onto those of species 2.
#[test]
fn relabelling_swaps_the_species() {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let r = relabelled(&p);
    for chi1 in [0.5, 1.0, 1.4] {
        let chi2 = p.chi2(chi1);
        let (a, b) = (nonlinear::quadratic_coefficients(&p, chi1), nonlinear::quadratic_coefficients(&r, chi2));
        for i in 0..2 {
            let (x, y) = (a[i], b[1 - i]);
            assert!(
                close(x.zeta_self_sq, y.zeta_self_sq) && close(x.zeta_self_other, y.zeta_self_other),
                "{x:?} {y:?}"
            );
            assert!(close(x.sigma_self_sq, y.sigma_self_sq) && close(x.sigma_self_other, y.sigma_self_other));
        }
    }
}

/// Mechanically equal species (same mass, size, alpha, g) at chi = 1 and equal lambda: both species have
/// the same zeta* and Sigma, whatever the mole fractions (the mixture is one gas).
#[test]
fn equal_species_are_one_gas() {
    for d in 2..=5 {
        let p = CollisionParameters {
            dimension: d,
            prefactor: enskog::mixture::appendix_prefactor(d),
            x: [0.3, 0.7],
            big_m: [2.0, 2.0],
            mu: [[0.5; 2]; 2],
            g: [[1.2; 2]; 2],
            size_factor: [[1.0; 2]; 2],
            alpha: [[0.75; 2]; 2],
        };
        let m = nonlinear::moments(&p, 1.0, [0.07, 0.07]);
        assert!(close(m.zeta[0], m.zeta[1]) && close(m.sigma[0], m.sigma[1]), "d = {d}: {m:?}");
        // and differs once the species differ (the check can fail)
        let m = nonlinear::moments(&p, 1.0, [0.07, -0.07]);
        assert!(!close(m.zeta[0], m.zeta[1]));
    }
}
