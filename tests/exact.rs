//! The exact engine (src/moments/exact): identities with Appendix A at random rational points, physical
//! self-checks that do not use the Appendix, the f64 API, and the audit registry's verdicts.
#![cfg(feature = "exact")]

use num_rational::BigRational;

use enskog::audit::{self, Verdict};
use enskog::mixture::CollisionParameters;
use enskog::mixture::appendix_prefactor;
use enskog::moments::closed;
use enskog::moments::exact::{self, ExactParameters, Field, Surd, appendix, sample};

type Q = BigRational;

fn exact_six(e: &exact::SpeciesExpansion<Q>) -> [&Surd<Q>; 6] {
    [
        &e.zeta.constant,
        &e.zeta.lambda_self,
        &e.zeta.lambda_other,
        &e.sigma.constant,
        &e.sigma.lambda_self,
        &e.sigma.lambda_other,
    ]
}

/// All twelve coefficients: exact engine == audited Appendix, as exact rationals, 3 points per d = 2..6.
#[test]
fn exact_equals_audited_appendix_identically() {
    let mut rng = sample::SplitMix(0xE1);
    for d in 2..=6 {
        for _ in 0..3 {
            let (p, theta) = sample::point(&mut rng, d);
            let e = exact::expansion(&p, &theta).unwrap();
            for (i, ei) in e.iter().enumerate() {
                let a = appendix::species(&p, &theta, i);
                for (k, (x, y)) in exact_six(ei).into_iter().zip(a.values()).enumerate() {
                    assert_eq!(x, y, "d = {d}, species {}, coefficient {k}, theta = {theta:?}", i + 1);
                }
            }
        }
    }
}

/// The rational transcription of the Appendix (exact/appendix.rs) is the same as closed.rs (f64), so the
/// rational audit is an audit of the code the solvers use. Tolerance: both are O(10^2)-operation
/// evaluations of the same expressions in double precision, 1e-12 relative to the magnitude of the parts.
#[test]
fn rational_appendix_matches_closed_rs() {
    let mut rng = sample::SplitMix(0xC1);
    for d in 2..=6 {
        for _ in 0..4 {
            let (p, theta) = sample::point(&mut rng, d);
            let pf = collision_f64(&p);
            let thf = [theta[0].to_f64(), theta[1].to_f64()];
            let c = closed::at_theta(&pf, thf).values();
            for i in 0..2 {
                let a = appendix::species(&p, &theta, i);
                for (k, s) in a.values().into_iter().enumerate() {
                    let v = s.value(thf[i], thf[1 - i], pf.prefactor);
                    let scale = magnitude(s, thf[i], thf[1 - i], pf.prefactor);
                    let got = c[6 * i + k];
                    assert!((got - v).abs() <= 1e-12 * scale, "d={d} i={i} k={k}: closed {got} vs {v}");
                }
            }
        }
    }
}

/// |self part| + |cross part| of a surd in f64 (the scale of rounding errors).
fn magnitude(s: &Surd<Q>, ti: f64, tj: f64, prefactor: f64) -> f64 {
    let a = Surd { self_part: s.self_part.to_f64().abs(), cross_part: s.cross_part.to_f64().abs() };
    a.value(ti, tj, prefactor)
}

fn collision_f64(p: &ExactParameters<Q>) -> CollisionParameters {
    let m = |a: &[[Q; 2]; 2]| [[a[0][0].to_f64(), a[0][1].to_f64()], [a[1][0].to_f64(), a[1][1].to_f64()]];
    let mu = m(&p.mu);
    CollisionParameters {
        dimension: p.dimension,
        prefactor: appendix_prefactor(p.dimension),
        x: [p.x[0].to_f64(), p.x[1].to_f64()],
        // M_i = 1/mu_ji
        big_m: [1.0 / mu[1][0], 1.0 / mu[0][1]],
        mu,
        g: m(&p.g),
        size_factor: m(&p.size_factor),
        alpha: m(&p.alpha),
    }
}

fn set_alpha(p: &mut ExactParameters<Q>, a11: Q, a12: Q, a22: Q) {
    p.alpha = [[a11, a12.clone()], [a12, a22]];
}

/// Elastic collisions at equal temperatures (theta_i = M_i/chi with one chi): the Maxwellians are the
/// equilibrium, so zeta_i0 = 0 and Sigma_i0 = 0 for both species, self and cross parts separately.
#[test]
fn elastic_equal_temperature_is_equilibrium() {
    let mut rng = sample::SplitMix(0xE0);
    for d in 2..=6 {
        let (mut p, _) = sample::point(&mut rng, d);
        set_alpha(&mut p, Q::one(), Q::one(), Q::one());
        let tau = rng.dyadic(20); // 1/chi
        let theta = [tau.div(&p.mu[1][0]), tau.div(&p.mu[0][1])]; // theta_i = M_i / chi, M_i = 1/mu_ji
        let e = exact::expansion(&p, &theta).unwrap();
        for (i, s) in e.iter().enumerate() {
            assert!(s.zeta.constant.is_zero(), "d={d} species {}: zeta_i0 = {:?}", i + 1, s.zeta.constant);
            assert!(s.sigma.constant.is_zero(), "d={d} species {}: Sigma_i0 = {:?}", i + 1, s.sigma.constant);
        }
        // and not at unequal temperatures: the check can fail
        let hot = [theta[0].mul(&Q::int(2)), theta[1].clone()];
        let e = exact::expansion(&p, &hot).unwrap();
        assert!(!e[0].zeta.constant.cross_part.is_zero());
    }
}

/// Elastic self-collisions conserve the pair's energy, so the self part of zeta_i* vanishes at every order
/// in lambda_i, for any theta.
#[test]
fn elastic_self_collisions_conserve_energy_at_all_orders() {
    let mut rng = sample::SplitMix(0xE2);
    for d in 2..=6 {
        let (mut p, theta) = sample::point(&mut rng, d);
        let a12 = p.alpha[0][1].clone();
        set_alpha(&mut p, Q::one(), a12, Q::one());
        let e = exact::expansion(&p, &theta).unwrap();
        for s in &e {
            for t in s.zeta.terms() {
                assert!(t.self_part.is_zero(), "d={d}: {t:?}");
            }
        }
    }
}

/// Energy balance of the 1-2 pair: per collision M1 (c1''^2 - c1^2) + M2 (c2''^2 - c2^2)
/// = -(1 - alpha12^2)(sigma.g)^2, hence (docs/exact.md, Sec. 6)
/// x1 chi1 zeta_1^(12) + x2 chi2 zeta_2^(21) = (2/d) x1 x2 g12 (1 - alpha12^2) common B^{-3/2} at lambda = 0,
/// and every lambda-coefficient of the left side is proportional to (1 - alpha12^2).
#[test]
fn cross_energy_balance() {
    let mut rng = sample::SplitMix(0xEB);
    for d in 2..=6 {
        let (p, theta) = sample::point(&mut rng, d);
        let b = theta[0].mul(&theta[1]).div(&theta[0].add(&theta[1]));
        // chi_i = M_i/theta_i = 1/(mu_ji theta_i)
        let chi = [Q::one().div(&p.mu[1][0].mul(&theta[0])), Q::one().div(&p.mu[0][1].mul(&theta[1]))];
        let combo = |p: &ExactParameters<Q>| {
            let e = exact::expansion(p, &theta).unwrap();
            let f = |i: usize| p.x[i].mul(&chi[i]);
            let (z1, z2) = (&e[0].zeta, &e[1].zeta);
            // cross parts: [const, lambda_1, lambda_2, lambda_1 lambda_2]
            [
                f(0).mul(&z1.constant.cross_part).add(&f(1).mul(&z2.constant.cross_part)),
                f(0).mul(&z1.lambda_self.cross_part).add(&f(1).mul(&z2.lambda_other.cross_part)),
                f(0).mul(&z1.lambda_other.cross_part).add(&f(1).mul(&z2.lambda_self.cross_part)),
                f(0).mul(&z1.lambda_self_other.cross_part).add(&f(1).mul(&z2.lambda_self_other.cross_part)),
            ]
        };
        let inel = |p: &ExactParameters<Q>| Q::one().sub(&p.alpha[0][1].mul(&p.alpha[0][1]));
        let c = combo(&p);
        let want = Q::ratio(2, d as i64).mul(&p.x[0]).mul(&p.x[1]).mul(&p.g[0][1]).mul(&inel(&p)).div(&b.mul(&b));
        assert_eq!(c[0], want, "d = {d}");
        // a second alpha12: the lambda terms scale with (1 - alpha12^2)
        let mut q = p.clone();
        let a = rng.dyadic(30);
        set_alpha(&mut q, p.alpha[0][0].clone(), a, p.alpha[1][1].clone());
        let c2 = combo(&q);
        for k in 1..4 {
            assert!(!c[k].is_zero());
            assert_eq!(c[k].div(&inel(&p)), c2[k].div(&inel(&q)), "d = {d}, term {k}");
        }
        // elastic: zero at every order
        let mut el = p.clone();
        set_alpha(&mut el, p.alpha[0][0].clone(), Q::one(), p.alpha[1][1].clone());
        assert!(combo(&el).iter().all(|t| t.is_zero()));
    }
}

/// lambda_j enters only through phi_j, linearly: the lambda_j^2 coefficient is identically zero, and the
/// dropped lambda_i^2 (self pair) and lambda_i lambda_j (cross pair) terms are not.
#[test]
fn structure_of_the_dropped_terms() {
    let mut rng = sample::SplitMix(0xD7);
    for d in 2..=6 {
        let (p, theta) = sample::point(&mut rng, d);
        for s in exact::expansion(&p, &theta).unwrap() {
            for x in [&s.zeta, &s.sigma] {
                assert!(x.lambda_other_sq.is_zero());
                assert!(x.lambda_other.self_part.is_zero() && x.lambda_self_other.self_part.is_zero());
                assert!(x.lambda_self_sq.cross_part.is_zero());
                assert!(!x.lambda_self_sq.self_part.is_zero() && !x.lambda_self_other.cross_part.is_zero());
            }
        }
    }
}

/// Single gas in mixture normalisation: m1 = m2 gives M = 2, theta = 2 at chi = 1, and
/// zeta* = pi^{(d-1)/2} (1 - alpha^2) g / (d Gamma(d/2)) at lambda = 0; the engine (not the Appendix)
/// also reproduces the NE98 lambda-coefficients of zeta* and Sigma.
#[test]
fn single_gas_reduction() {
    let mut rng = sample::SplitMix(0x51);
    for d in 2..=6 {
        let alpha = rng.dyadic(30);
        let x1 = rng.dyadic(30);
        let g = rng.dyadic(20);
        let half = Q::ratio(1, 2);
        let one = Q::one();
        let p = ExactParameters {
            dimension: d,
            x: [x1.clone(), one.sub(&x1)],
            mu: [[half.clone(), half.clone()], [half.clone(), half.clone()]],
            g: [[g.clone(), g.clone()], [g.clone(), g.clone()]],
            size_factor: [[one.clone(), one.clone()], [one.clone(), one.clone()]],
            alpha: [[alpha.clone(), alpha.clone()], [alpha.clone(), alpha.clone()]],
        };
        let e = exact::expansion(&p, &[Q::int(2), Q::int(2)]).unwrap();
        let want = enskog::audit::appendix::single_gas::ne98(d, &alpha, &g);
        let v = |s: &Surd<Q>| s.self_part.add(&s.cross_part); // both roots are 1 at theta = 2
        for s in &e {
            assert_eq!(v(&s.zeta.constant), Q::one().sub(&alpha.mul(&alpha)).mul(&g).div(&Q::int(d as i64)));
            assert_eq!(v(&s.zeta.constant), want[0]);
            assert_eq!(v(&s.zeta.lambda_self).add(&v(&s.zeta.lambda_other)), want[1]);
            assert_eq!(v(&s.sigma.constant), want[2]);
            assert_eq!(v(&s.sigma.lambda_self).add(&v(&s.sigma.lambda_other)), want[3]);
            // the dropped lambda^2 term of zeta*: mu_2 has 9 a2^2/1024 (Brilliantov & Poeschel 2006), a2 = lambda/2
            let quad = v(&s.zeta.lambda_self_sq).add(&v(&s.zeta.lambda_self_other)).add(&v(&s.zeta.lambda_other_sq));
            assert_eq!(quad, want[0].mul(&Q::ratio(9, 4096)));
        }
        // f64 API
        let af = alpha.to_f64();
        let pf = CollisionParameters {
            dimension: d,
            prefactor: appendix_prefactor(d),
            x: [x1.to_f64(), 1.0 - x1.to_f64()],
            big_m: [2.0, 2.0],
            mu: [[0.5; 2]; 2],
            g: [[1.0; 2]; 2],
            size_factor: [[1.0; 2]; 2],
            alpha: [[af; 2]; 2],
        };
        let z = exact::coefficients(&pf, 1.0).species[0].zeta0;
        let want = appendix_prefactor(d) * (1.0 - af * af) / d as f64;
        assert!((z - want).abs() <= 1e-14 * want, "d={d}: {z} vs {want}");
    }
}

/// The f64 API: agrees with the audited closed forms; moments() = linear part + dropped terms.
#[test]
fn f64_api() {
    let mut rng = sample::SplitMix(0xF6);
    for d in 2..=6 {
        let (p, _) = sample::point(&mut rng, d);
        let pf = collision_f64(&p);
        for chi1 in [0.3, 0.9, 1.0 / pf.x[0] * 0.8] {
            let e = exact::coefficients(&pf, chi1).values();
            let c = closed::at_chi1(&pf, chi1).values();
            // Tolerance: the engine's running rounding-error bound (Bounded), plus 64 eps of the magnitude of
            // the self and cross parts for the ~50 rounded operations of closed.rs and the final roots.
            let th = closed::thetas(&pf, chi1);
            let b = |m: &[[f64; 2]; 2]| m.map(|r| r.map(exact::Bounded::exact));
            let ep = ExactParameters::from_collision(&pf);
            let pb = ExactParameters::<exact::Bounded> {
                dimension: d,
                x: ep.x.map(exact::Bounded::exact),
                mu: b(&ep.mu),
                g: b(&ep.g),
                size_factor: b(&ep.size_factor),
                alpha: b(&ep.alpha),
            };
            let eb = exact::expansion(&pb, &th.map(exact::Bounded::exact)).unwrap();
            for k in 0..12 {
                let (i, r) = (k / 6, k % 6);
                let x = if r < 3 { &eb[i].zeta } else { &eb[i].sigma };
                let s = [&x.constant, &x.lambda_self, &x.lambda_other][r % 3];
                let (rs, rb) = ((th[i] / 2.0).sqrt(), (th[i] * th[1 - i] / (th[i] + th[1 - i])).sqrt());
                let scale = pf.prefactor * (s.self_part.value.abs() * rs + s.cross_part.value.abs() * rb);
                let bound = pf.prefactor * (s.self_part.error * rs + s.cross_part.error * rb);
                let tol = bound + 64.0 * f64::EPSILON * scale;
                assert!((e[k] - c[k]).abs() <= tol, "d={d} chi1={chi1} {k}: {} vs {} (tol {tol:e})", e[k], c[k]);
            }
            let lambda = [0.05, -0.03];
            let m = exact::moments(&pf, chi1, lambda);
            let x = exact::expansion_f64(&pf, chi1).unwrap();
            let th = closed::thetas(&pf, chi1);
            for i in 0..2 {
                let coef = exact::coefficients(&pf, chi1);
                let (li, lj) = (lambda[i], lambda[1 - i]);
                let v = |s: &Surd<f64>| s.value(th[i], th[1 - i], pf.prefactor);
                let quad = |t: &exact::ExactExpansion<f64>| {
                    li * li * v(&t.lambda_self_sq) + li * lj * v(&t.lambda_self_other) + lj * lj * v(&t.lambda_other_sq)
                };
                let zl = coef.zeta(i, lambda) + quad(&x[i].zeta);
                let sl = coef.sigma(i, lambda) + quad(&x[i].sigma);
                // same rounded terms summed in another order: a few eps of the sum of their magnitudes
                let mag = |t: &exact::ExactExpansion<f64>| {
                    let w = [1.0, li.abs(), lj.abs(), li * li, (li * lj).abs(), lj * lj];
                    t.terms()
                        .iter()
                        .zip(w)
                        .map(|(s, w)| w * v(&Surd { self_part: s.self_part.abs(), cross_part: s.cross_part.abs() }))
                        .sum::<f64>()
                };
                assert!((m.zeta[i] - zl).abs() <= 16.0 * f64::EPSILON * mag(&x[i].zeta));
                assert!((m.sigma[i] - sl).abs() <= 16.0 * f64::EPSILON * mag(&x[i].sigma));
            }
        }
    }
}

/// Bad input is a typed error, not a panic.
#[test]
fn bad_input_is_an_error() {
    let mut rng = sample::SplitMix(0xBAD);
    let (p, theta) = sample::point(&mut rng, 3);
    let pf = collision_f64(&p);
    assert!(exact::try_coefficients(&pf, -1.0).is_err());
    assert!(exact::try_coefficients(&pf, 2.0 / pf.x[0]).is_err());
    assert!(exact::try_coefficients(&pf, f64::NAN).is_err());
    assert!(exact::try_moments(&pf, 1.0, [f64::INFINITY, 0.0]).is_err());
    assert!(exact::coefficients(&pf, -1.0).values().iter().all(|v| v.is_nan()));
    let mut q = p.clone();
    q.dimension = 1;
    assert!(exact::expansion(&q, &theta).is_err());
    assert!(exact::expansion(&p, &[Q::zero(), theta[1].clone()]).is_err());
}

/// Every Appendix check runs and returns the verdict recorded in its proofs file ("Verdict: **...**").
#[test]
fn appendix_checks_match_their_proofs() {
    let checks = audit::appendix::checks();
    assert_eq!(checks.len(), 8);
    for c in checks {
        let f = (c.run)();
        let path = format!("{}/{}", env!("CARGO_MANIFEST_DIR"), c.proof);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let recorded = text
            .lines()
            .find_map(|l| l.strip_prefix("Verdict: **"))
            .unwrap_or_else(|| panic!("{path}: no verdict line"))
            .trim_end_matches("**")
            .to_string();
        let got = serde_json::to_string(&f.verdict).unwrap().trim_matches('"').to_string();
        assert_eq!(got, recorded, "{}: {}", c.id, f.detail);
        assert!(c.proof.ends_with(&format!("{}.md", c.id)));
        assert_ne!(f.verdict, Verdict::Inconsistent, "{}: {}", c.id, f.detail);
    }
}

macro_rules! check_test {
    ($name:ident, $id:literal) => {
        #[test]
        fn $name() {
            let c = audit::appendix::checks().into_iter().find(|c| c.id == $id).unwrap();
            let f = (c.run)();
            assert_ne!(f.verdict, Verdict::Inconsistent, "{}", f.detail);
        }
    };
}

check_test!(appendix_a11, "appendix-a11");
check_test!(appendix_a12, "appendix-a12");
check_test!(appendix_a13, "appendix-a13");
check_test!(appendix_a17, "appendix-a17");
check_test!(appendix_a18, "appendix-a18");
check_test!(appendix_a19, "appendix-a19");
check_test!(appendix_species_2_rule, "appendix-species-2-rule");
check_test!(appendix_single_gas, "appendix-single-gas");

fn to_exact(x: f64) -> Q {
    Q::from_float(x).expect("finite")
}

/// The f64 path is the exact formula rounded: at the f64 inputs (converted back exactly to rationals),
/// |f64 value - exact value| of every surd part is within the running rounding-error bound computed
/// alongside (`Bounded`, first-order running error analysis), 3 points per d = 2..6, theta in [0.1, 10.3].
#[test]
fn f64_engine_within_its_rounding_bound() {
    let mut rng = sample::SplitMix(0xF64);
    let mut worst_ratio: f64 = 0.0;
    for d in 2..=6 {
        for _ in 0..3 {
            let (p, th) = sample::point(&mut rng, d);
            let th = [th[0].div(&Q::int(100)).add(&Q::ratio(1, 10)), th[1].div(&Q::int(100)).add(&Q::ratio(1, 10))];
            let round = |m: &[[Q; 2]; 2]| [[m[0][0].to_f64(), m[0][1].to_f64()], [m[1][0].to_f64(), m[1][1].to_f64()]];
            let pf = ExactParameters::<f64> {
                dimension: d,
                x: [p.x[0].to_f64(), p.x[1].to_f64()],
                mu: round(&p.mu),
                g: round(&p.g),
                size_factor: round(&p.size_factor),
                alpha: round(&p.alpha),
            };
            let thf = [th[0].to_f64(), th[1].to_f64()];
            let back =
                |m: &[[f64; 2]; 2]| [[to_exact(m[0][0]), to_exact(m[0][1])], [to_exact(m[1][0]), to_exact(m[1][1])]];
            let pq = ExactParameters::<Q> {
                dimension: d,
                x: [to_exact(pf.x[0]), to_exact(pf.x[1])],
                mu: back(&pf.mu),
                g: back(&pf.g),
                size_factor: back(&pf.size_factor),
                alpha: back(&pf.alpha),
            };
            let b = |m: &[[f64; 2]; 2]| m.map(|r| r.map(exact::Bounded::exact));
            let pb = ExactParameters::<exact::Bounded> {
                dimension: d,
                x: pf.x.map(exact::Bounded::exact),
                mu: b(&pf.mu),
                g: b(&pf.g),
                size_factor: b(&pf.size_factor),
                alpha: b(&pf.alpha),
            };
            let eq = exact::expansion(&pq, &[to_exact(thf[0]), to_exact(thf[1])]).unwrap();
            let ef = exact::expansion(&pf, &thf).unwrap();
            let eb = exact::expansion(&pb, &thf.map(exact::Bounded::exact)).unwrap();
            for i in 0..2 {
                let parts = |x: &exact::SpeciesExpansion<Q>| {
                    x.zeta
                        .terms()
                        .into_iter()
                        .chain(x.sigma.terms())
                        .flat_map(|s| [s.self_part.to_f64(), s.cross_part.to_f64()])
                        .collect::<Vec<_>>()
                };
                let exact_v = parts(&eq[i]);
                let f: Vec<f64> = ef[i]
                    .zeta
                    .terms()
                    .into_iter()
                    .chain(ef[i].sigma.terms())
                    .flat_map(|s| [s.self_part, s.cross_part])
                    .collect();
                let bd: Vec<exact::Bounded> = eb[i]
                    .zeta
                    .terms()
                    .into_iter()
                    .chain(eb[i].sigma.terms())
                    .flat_map(|s| [s.self_part, s.cross_part])
                    .collect();
                for k in 0..f.len() {
                    assert_eq!(f[k], bd[k].value, "Bounded must compute the same f64 values");
                    let err = (f[k] - exact_v[k]).abs();
                    let bound = bd[k].error + f64::EPSILON * exact_v[k].abs();
                    assert!(
                        err <= bound,
                        "d={d} i={i} part {k}: |{} - {}| = {err:e} > bound {bound:e}",
                        f[k],
                        exact_v[k]
                    );
                    if bound > 0.0 {
                        worst_ratio = worst_ratio.max(err / bound);
                    }
                }
            }
        }
    }
    assert!(worst_ratio > 0.0, "the comparison must see some rounding");
}
