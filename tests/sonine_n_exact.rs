//! The pair integrals of the Sonine series (`moments::pair_tables`) in exact rational arithmetic, against the
//! exact engines: `exact::pair_integrals` (the lambda_i lambda_j terms) and `exact::sixth` (c^2, c^4, c^6 with
//! the gradings 1, lambda, a3) for K <= 3, and the independent any-order engine `exact::series` (original
//! variables, five invariants) for every integral of K = 4, in d = 2 and 3, at random dyadic points.
//!
//! Identity argument (Schwartz-Zippel, as docs/exact.md, Sec. 5): both sides are rational functions of
//! (theta_i, theta_j, kappa) whose cleared numerators have total degree below 200 for K <= 4 (velocity degree
//! <= 24 in the integrand, each power of theta, kappa bounded by it, plus the denominators' degrees); a false
//! identity survives one point drawn from 2^30 values per coordinate with probability <= 200/2^30 < 2e-7.

use enskog::moments::exact::sample::SplitMix;
use enskog::moments::exact::{self, series, sixth};
use enskog::moments::pair_tables::PairTables;
use enskog::moments::ring::{Exact, Scalar};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits;

fn grading_index(degree: usize) -> usize {
    if degree == 0 { 0 } else { degree - 1 }
}

/// int c^{2p} J*_ij |_(a,b) / (common sqrt(B)) from the tables: 2 w theta_i^{-p} Q(s, kappa) / B.
fn from_tables(
    t: &PairTables<Exact>,
    p: usize,
    a: usize,
    b: usize,
    th: [&BigRational; 2],
    kappa: &BigRational,
    w: &BigRational,
) -> BigRational {
    let sum = th[0] + th[1];
    let s = Exact(th[1] / &sum);
    let inv = Exact(&sum / th[1]);
    let q = t.at(p, grading_index(a), grading_index(b)).collapse(&Exact(kappa.clone())).eval(&s, &inv).0;
    let big_b = th[0] * th[1] / &sum;
    let mut ti_p = BigRational::from_integer(BigInt::from(1));
    for _ in 0..p {
        ti_p = ti_p * th[0];
    }
    BigRational::from_integer(BigInt::from(2)) * w * q / (ti_p * big_b)
}

fn point(rng: &mut SplitMix) -> ([BigRational; 2], BigRational, BigRational) {
    // theta in (0, 2^10], kappa in (0, 2], weight in (0, 2^10]
    ([rng.dyadic(20), rng.dyadic(20)], rng.dyadic(29), rng.dyadic(20))
}

#[test]
fn tables_equal_the_exact_engines_up_to_third_order() {
    let mut rng = SplitMix(0x5051_4e45_2026);
    for d in [2, 3] {
        let t = PairTables::<Exact>::build(d, 3);
        for _ in 0..3 {
            let (th, kappa, w) = point(&mut rng);
            let six = sixth::pair_integrals(d, &th[0], &th[1], &kappa, &w);
            let lin = exact::pair_integrals(d, &th[0], &th[1], &kappa, &w);
            let half = BigRational::new(BigInt::from(1), BigInt::from(2));
            let quarter = BigRational::new(BigInt::from(1), BigInt::from(4));
            let tab = |p: usize, a: usize, b: usize| from_tables(&t, p, a, b, [&th[0], &th[1]], &kappa, &w);
            for p in 1..=3 {
                let want = &six[p - 1];
                let got = [tab(p, 0, 0), &half * tab(p, 2, 0), &half * tab(p, 0, 2), tab(p, 3, 0), tab(p, 0, 3)];
                for (g, (x, y)) in got.iter().zip(want.iter()).enumerate() {
                    assert!(*y != BigRational::from_integer(BigInt::from(0)), "not vacuous");
                    assert_eq!(x, y, "d = {d}, psi = c^{}, grading {g}", 2 * p);
                }
            }
            assert_eq!(&quarter * tab(1, 2, 2), lin.c2[3], "d = {d}, c^2, lambda_i lambda_j");
            assert_eq!(&quarter * tab(2, 2, 2), lin.c4[3], "d = {d}, c^4, lambda_i lambda_j");
            // a wrong input is told apart: theta_i <-> theta_j
            let swapped = from_tables(&t, 2, 3, 0, [&th[1], &th[0]], &kappa, &w);
            assert_ne!(swapped, six[1][3]);
        }
    }
}

/// A subset of the fourth-order integrals (every new ingredient: c^8, S_4 of either species, a product of
/// two corrections) at one point per d; the whole K = 4 set is
/// `tables_equal_the_independent_engine_for_every_fourth_order_integral` (ignored: ~200 s).
#[test]
fn tables_equal_the_independent_engine_at_fourth_order() {
    let gradings = [(0, 0), (4, 0), (0, 4), (2, 3), (3, 2)];
    compare_with_independent(0x4b34_2026, &[1, 4], &gradings);
}

/// Every integral of K = 4 (p = 1..4, a, b in {0, 2, 3, 4}): `cargo test --test sonine_n_exact -- --ignored`
/// (about 100 s per dimension at load 3).
#[test]
#[ignore]
fn tables_equal_the_independent_engine_for_every_fourth_order_integral() {
    let degrees = [0usize, 2, 3, 4];
    let gradings: Vec<(usize, usize)> = degrees.iter().flat_map(|&a| degrees.iter().map(move |&b| (a, b))).collect();
    compare_with_independent(0x4b34_2027, &[1, 2, 3, 4], &gradings);
}

fn compare_with_independent(seed: u64, powers: &[usize], gradings: &[(usize, usize)]) {
    let mut rng = SplitMix(seed);
    for d in [2, 3] {
        let t = PairTables::<Exact>::build(d, 4);
        let (th, kappa, w) = point(&mut rng);
        let started = std::time::Instant::now();
        let reference = series::pair_integrals(d, [&th[0], &th[1]], &kappa, &w, powers, gradings);
        println!("d = {d}: independent engine {:?}", started.elapsed());
        let mut compared = 0;
        for (pi, &p) in powers.iter().enumerate() {
            for (g, &(a, b)) in gradings.iter().enumerate() {
                let got = from_tables(&t, p, a, b, [&th[0], &th[1]], &kappa, &w);
                assert!(reference[pi][g] != BigRational::from_integer(BigInt::from(0)), "not vacuous");
                assert_eq!(got, reference[pi][g], "d = {d}, p = {p}, (a, b) = ({a}, {b})");
                compared += 1;
            }
        }
        assert_eq!(compared, powers.len() * gradings.len());
        // a wrong input is told apart: kappa halved
        let wrong = series::pair_integrals(d, [&th[0], &th[1]], &(&kappa / BigInt::from(2)), &w, &[4], &[(4, 0)]);
        assert_ne!(from_tables(&t, 4, 4, 0, [&th[0], &th[1]], &kappa, &w), wrong[0][0]);
    }
}

/// Q_pab depends on v only through s = v^2: the coefficients of odd total degree in (v, k1) vanish exactly.
#[test]
fn odd_parts_vanish_exactly() {
    for d in [2, 3] {
        let t = PairTables::<Exact>::build(d, 4);
        let zero = Exact::int(0);
        let mut checked = 0;
        for q in &t.q {
            for c in q.odd_part() {
                assert_eq!(c, zero);
                checked += 1;
            }
        }
        assert!(checked > 1000);
    }
}

/// The f64 tables and their f64 evaluation against the exact tables at K = 8 (d = 3), at dyadic (s, kappa):
/// the largest deviation relative to the largest |Q| of the same p (prints the table; ignored: the exact
/// K = 8 tables take minutes). `cargo test --test sonine_n_exact f64_precision -- --ignored --nocapture`.
#[test]
#[ignore]
fn f64_precision_at_order_eight() {
    let order = 8;
    let started = std::time::Instant::now();
    let exact_tables = PairTables::<Exact>::build(3, order);
    println!("exact K = 8 tables: {:?}", started.elapsed());
    let f = enskog::moments::pair_tables::cached(3, order);
    for (s_num, kappa_num) in [(1u64, 3u64), (1, 1), (9, 2), (31, 3)] {
        // s = s_num/32, kappa = kappa_num/2
        let s = BigRational::new(BigInt::from(s_num), BigInt::from(32));
        let kappa = BigRational::new(BigInt::from(kappa_num), BigInt::from(2));
        let (sf, kf) = (s_num as f64 / 32.0, kappa_num as f64 / 2.0);
        let mut worst = vec![0.0f64; order];
        let mut scale = vec![0.0f64; order];
        let mut values = vec![Vec::new(); order];
        for p in 1..=order {
            for a in 0..order {
                for b in 0..order {
                    let e = exact_tables
                        .at(p, a, b)
                        .collapse(&Exact(kappa.clone()))
                        .eval(&Exact(s.clone()), &Exact(BigRational::from_integer(BigInt::from(1)) / &s))
                        .0;
                    let e = num_traits::ToPrimitive::to_f64(&e).unwrap();
                    let g = if std::env::var("EXACT_TABLES").is_ok() {
                        let t = exact_tables.at(p, a, b);
                        let conv = enskog::moments::pair_tables::Dense {
                            nk: t.nk,
                            c: t.c.iter().map(|x| num_traits::ToPrimitive::to_f64(&x.0).unwrap()).collect(),
                        };
                        conv.collapse(&kf).eval(&sf, &(1.0 / sf))
                    } else {
                        f.at(p, a, b).collapse(&kf).eval(&sf, &(1.0 / sf))
                    };
                    values[p - 1].push((e, g));
                    scale[p - 1] = scale[p - 1].max(e.abs());
                }
            }
        }
        for p in 0..order {
            for (e, g) in &values[p] {
                worst[p] = worst[p].max((e - g).abs() / scale[p]);
            }
        }
        println!(
            "s = {sf}, kappa = {kf}: max |f64 - exact| / max|Q| per p = {:?}",
            worst.iter().map(|w| format!("{w:.1e}")).collect::<Vec<_>>()
        );
    }
}
