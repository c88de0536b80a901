//! Monte Carlo quadrature of order-K collision moments against the tables of the Sonine series
//! (docs/beyond-sonine.md, Sec. 11): the pair integrals int c^{2p} J*_ij with the Sonine gradings S_a, S_b,
//! sampled from the two Maxwellians (`moments::series_monte_carlo`), against
//! common 2 w_ij B_ij^{-1/2} theta_i^{-p} Q_pab(s, kappa_ij) of the f64 tables, at a point with unequal
//! temperatures, masses, sizes, contact values and restitution coefficients.
//!
//! Statistics: R = 32 replicas per estimate; z = (MC - table)/se is compared with the two-sided 1 % quantile
//! of Student's t with R - 1 = 31 degrees of freedom, with a Bonferroni split over the integrals of a test.
//! The smallest deviation each test detects (80 % power, (t + z_0.8) se) is printed and asserted smaller than
//! the wrong-input effect a_4 -> 2 a_4. Sampling from Maxwellians 3 times as wide (importance weights) keeps
//! the whole file at about 8 s in the debug profile.
#![cfg(feature = "quadrature")]

use enskog::mixture::CollisionParameters;
use enskog::moments::pair_tables;
use enskog::moments::ring::RingParameters;
use enskog::moments::series_monte_carlo::{PairMoment, ReplicaEstimate, pair_moment};
use enskog::moments::sonine_n::SonineN;
use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

const REPLICAS: usize = 32;
/// Widening of the sampling Maxwellians: at w = 3 the standard error of the c^8 integrals is 15-50 times
/// smaller than with plain sampling (w = 1) at equal samples (measured on this point).
const WIDEN: f64 = 3.0;

/// d-dimensional point: m1/m2 = 3, sigma1/sigma2 = 1.5, x1 = 0.3, unequal g_ij and alpha_ij.
fn params(d: usize) -> CollisionParameters {
    let m = [3.0, 1.0];
    let sigma: [f64; 2] = [1.5, 1.0];
    let s12 = 0.5 * (sigma[0] + sigma[1]);
    let x = [0.3, 0.7];
    let mbar = x[0] * m[0] + x[1] * m[1];
    let mu = |i: usize, j: usize| m[i] / (m[i] + m[j]);
    let sf = |i: usize, j: usize| (0.5 * (sigma[i] + sigma[j]) / s12).powi(d as i32 - 1);
    CollisionParameters {
        dimension: d,
        prefactor: std::f64::consts::PI.powf((d as f64 - 1.0) / 2.0) / statrs::function::gamma::gamma(d as f64 / 2.0),
        x,
        big_m: [m[0] / mbar, m[1] / mbar],
        mu: [[mu(0, 0), mu(0, 1)], [mu(1, 0), mu(1, 1)]],
        g: [[1.12, 1.07], [1.07, 1.03]],
        size_factor: [[sf(0, 0), sf(0, 1)], [sf(1, 0), sf(1, 1)]],
        alpha: [[0.8, 0.7], [0.7, 0.9]],
    }
}

/// theta_i = m_i/(2 T_i) in reduced units: unequal, theta_1/theta_2 = 0.42.
const THETA: [f64; 2] = [0.84, 2.0];

/// The table value of int c^{2p} J*_ij with the gradings of index ga, gb (0: the factor 1; g >= 1: a_{g+1}).
fn table(p: &CollisionParameters, order: usize, pair: (usize, usize), power: usize, ga: usize, gb: usize) -> f64 {
    table_at(p, 1.0, order, pair, power, ga, gb)
}

/// As [`table`] with kappa_ij scaled by `kappa_scale` (a wrong input for the negative controls).
fn table_at(
    p: &CollisionParameters,
    kappa_scale: f64,
    order: usize,
    pair: (usize, usize),
    power: usize,
    ga: usize,
    gb: usize,
) -> f64 {
    let (i, j) = pair;
    let t = pair_tables::cached(p.dimension, order);
    let rp = RingParameters::from_collision(p);
    let (s, b) = if i == j {
        (0.5, THETA[i] / 2.0)
    } else {
        (THETA[j] / (THETA[i] + THETA[j]), THETA[i] * THETA[j] / (THETA[i] + THETA[j]))
    };
    let q = t.at(power, ga, gb).collapse(&(rp.kappa[i][j] * kappa_scale)).eval(&s, &(1.0 / s));
    p.prefactor * 2.0 * rp.weight[i][j] * b.powf(-0.5) * THETA[i].powi(-(power as i32)) * q
}

fn t_quantile(two_sided: f64) -> f64 {
    StudentsT::new(0.0, 1.0, (REPLICAS - 1) as f64).unwrap().inverse_cdf(1.0 - two_sided / 2.0)
}

/// The smallest |deviation| detected with 80 % power at two-sided level `level`: (t_c + z_0.8) se.
fn detectable(e: &ReplicaEstimate, level: f64) -> f64 {
    (t_quantile(level) + Normal::new(0.0, 1.0).unwrap().inverse_cdf(0.8)) * e.se
}

fn mc(
    p: &CollisionParameters,
    pair: (usize, usize),
    power: usize,
    w: [Vec<f64>; 2],
    n: u64,
    seed: u64,
) -> ReplicaEstimate {
    pair_moment(p, THETA, &PairMoment { pair, power, weights: w, widen: WIDEN }, n, REPLICAS, seed).unwrap()
}

#[test]
fn maxwellian_energy_moment_matches_table() {
    // p = 1, no grading: the Maxwellian part of the cooling rate, d = 3; a normalisation check of both sides.
    let p = params(3);
    for pair in [(0, 1), (1, 1)] {
        let e = mc(&p, pair, 1, [PairMoment::single(0), PairMoment::single(0)], 20_000, 11);
        let want = table(&p, 2, pair, 1, 0, 0);
        let z = (e.mean - want) / e.se;
        println!("{pair:?}: MC {:.6e} ± {:.1e}, table {want:.6e}, z = {z:.2}", e.mean, e.se);
        assert!(z.abs() < t_quantile(0.01 / 2.0), "pair {pair:?}: z = {z}");
    }
}

/// psi = c^8 (p = 4) with the a_4 grading S_4 (grading index 3) of species i against the factor 1 of j, K = 4,
/// d = 2 and 3: the cross pairs 1-2 and 2-1 and the self pair 2-2. The wrong input is the table at
/// a_4 -> 2 a_4 (twice the value): the test detects (80 % power) deviations of 3-8 % of the value (printed).
/// The integrals where S_4 sits on the partner (S_0 S_4, S_4 S_4) are 10^2-10^6 times smaller than the
/// sampler's standard error at this size (their integrands cancel almost completely) and are not tested
/// here; they enter, with their weights, the full product of `full_order_four_moment_matches_series`.
#[test]
fn c8_with_a4_grading_matches_table() {
    let cases: [(usize, usize); 3] = [(0, 1), (1, 0), (1, 1)];
    let level = 0.01 / (2 * cases.len()) as f64;
    for d in [2, 3] {
        let p = params(d);
        for (n, &pair) in cases.iter().enumerate() {
            let w = [PairMoment::single(4), PairMoment::single(0)];
            let e = mc(&p, pair, 4, w, 150_000, 100 * d as u64 + n as u64);
            let want = table(&p, 4, pair, 4, 3, 0);
            let effect = want.abs();
            let kappa_effect = (table_at(&p, 1.05, 4, pair, 4, 3, 0) - want).abs();
            let z = (e.mean - want) / e.se;
            let smallest = detectable(&e, level);
            println!(
                "d = {d} pair {pair:?} S_4·1: MC {:.6e} ± {:.1e}, table {want:.6e}, z = {z:+.2}; detectable {smallest:.1e} ({:.1} % of the value); kappa + 5 % moves the table by {kappa_effect:.1e}",
                e.mean,
                e.se,
                100.0 * smallest / want.abs(),
            );
            assert!(smallest < effect, "d = {d} {pair:?}: the test cannot see a_4 -> 2 a_4 ({smallest} >= {effect})");
            assert!(z.abs() < t_quantile(level), "d = {d} pair {pair:?}: z = {z}");
        }
    }
}

/// The full order-4 product: sum_j int c^{2p} J*_ij at a_2, a_3, a_4 of both species (the moments the kinetics
/// uses, `SonineN::scaled_moments`), p = 4, d = 2 and 3, both species; wrong input a_4 -> 2 a_4 (both species),
/// which moves the moment by 10-20 times the smallest deviation the test detects (printed).
#[test]
fn full_order_four_moment_matches_series() {
    for d in [2, 3] {
        full_order_four(d);
    }
}

fn full_order_four(d: usize) {
    let p = params(d);
    let order = 4;
    let a: [[f64; 3]; 2] = [[-0.05, 0.03, 0.08], [0.04, -0.06, -0.1]];
    let series = SonineN::new(&p, order).unwrap();
    let value = |a: [[f64; 3]; 2]| series.scaled_moments(THETA, [&a[0], &a[1]]);
    let got = value(a);
    let mut doubled = a;
    doubled[0][2] *= 2.0;
    doubled[1][2] *= 2.0;
    let wrong = value(doubled);
    let level = 0.01 / 8.0;
    for i in 0..2 {
        let j = 1 - i;
        let full = |s: usize| {
            let mut w = vec![1.0, 0.0];
            w.extend_from_slice(&a[s]);
            w
        };
        let own = mc(&p, (i, i), 4, [full(i), full(i)], 150_000, 7 + 10 * d as u64 + i as u64);
        let other = mc(&p, (i, j), 4, [full(i), full(j)], 150_000, 17 + 10 * d as u64 + i as u64);
        let mean = own.mean + other.mean;
        let se = (own.se * own.se + other.se * other.se).sqrt();
        let e = ReplicaEstimate { mean, se, replicas: REPLICAS };
        let scale = THETA[i].powi(4);
        let want = got[i][3] / scale;
        let effect = ((wrong[i][3] - got[i][3]) / scale).abs();
        let z = (mean - want) / se;
        let smallest = detectable(&e, level);
        println!(
            "d = {d} species {}: MC {mean:.6e} ± {se:.1e}, series {want:.6e}, z = {z:+.2}; detectable {smallest:.1e}, a_4 -> 2 a_4: {effect:.1e}",
            i + 1
        );
        assert!(smallest < effect, "d = {d} species {}: the test cannot see a_4 -> 2 a_4", i + 1);
        assert!(z.abs() < t_quantile(level), "d = {d} species {}: z = {z}", i + 1);
    }
}

#[test]
fn bad_sampler_settings_name_their_field() {
    let p = params(3);
    let m = PairMoment { pair: (0, 1), power: 4, weights: [PairMoment::single(4), PairMoment::single(0)], widen: 0.5 };
    let field = |r: enskog::Result<ReplicaEstimate>| match r {
        Err(enskog::Error::InvalidField { field, .. }) => field,
        other => panic!("expected an InvalidField error, got {other:?}"),
    };
    assert_eq!(field(pair_moment(&p, THETA, &m, 100, REPLICAS, 1)), "widen");
    let m = PairMoment { widen: 1.0, ..m };
    assert_eq!(field(pair_moment(&p, THETA, &m, 100, 2, 1)), "replicas");
    assert_eq!(field(pair_moment(&p, THETA, &m, 0, REPLICAS, 1)), "samples");
    assert_eq!(field(pair_moment(&p, THETA, &PairMoment { power: 0, ..m }, 100, REPLICAS, 1)), "power");
}
