//! Monte Carlo and quasi-Monte Carlo quadrature of the collision moments against the Appendix A closed
//! forms (eqs. a11-a13, a17-a19), reproducibility, thread-count independence.
#![cfg(feature = "quadrature")]

use enskog::Error;
use enskog::mixture::CollisionParameters;
use enskog::moments::monte_carlo::{self, Config, Variant};
use enskog::moments::quadrature::Quadrature;
use enskog::moments::sampling::inverse_normal_cdf;
use enskog::moments::{closed, qmc};
use enskog::stats::Estimate;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

/// Family-wise false-alarm rate of the whole suite: the probability that any z-comparison below fails
/// although every estimator is unbiased and every error bar right.
const FWER: f64 = 1e-3;

/// Every z-comparison of the suite, counted per test (each test asserts its own count), for Bonferroni.
const COMPARISONS: usize = EQUAL_THETA + UNEQUAL_THETA + QMC_VS_MC + ELASTIC + VARIANTS + STIFF + EXACT;
const EQUAL_THETA: usize = 3 * 3 * 12;
const UNEQUAL_THETA: usize = 3 * 3 * 12;
const QMC_VS_MC: usize = 3 * 12;
const ELASTIC: usize = 3 * 2 * 2;
const VARIANTS: usize = 5 * 12;
const STIFF: usize = STIFF_POINTS * 12;
const STIFF_POINTS: usize = 6;
/// MC against the exact engine: twelve coefficients, four full moments and the eight quadratic terms
/// (through the full moments) at three points.
const EXACT: usize = 3 * (12 + 4);

/// Two-sided normal threshold for one comparison at the Bonferroni level FWER / COMPARISONS.
fn z_threshold() -> f64 {
    Normal::standard().inverse_cdf(1.0 - FWER / (2.0 * COMPARISONS as f64))
}

/// The same threshold as a Student-t quantile with `dof` degrees of freedom (QMC error bars).
fn t_threshold(dof: usize) -> f64 {
    StudentsT::new(0.0, 1.0, dof as f64).unwrap().inverse_cdf(1.0 - FWER / (2.0 * COMPARISONS as f64))
}

/// Threshold for a result: normal for MC, Student t for QMC.
fn threshold(r: &Quadrature) -> f64 {
    r.degrees_of_freedom.map_or_else(z_threshold, t_threshold)
}

/// z-score of an estimate against a reference; a rounding floor of 1e-12 relative keeps zero-variance
/// estimators (e.g. the antithetic Maxwellian zeta_i0) from dividing by zero.
fn z(e: &Estimate, reference: f64, reference_error: f64) -> f64 {
    let floor = 1e-12 * reference.abs().max(e.value.abs()).max(1e-300);
    (e.value - reference) / (e.err * e.err + reference_error * reference_error + floor * floor).sqrt()
}

/// Collision parameters of a mixture given by masses, diameters, x1, contact values (g11, g22, g12) and
/// restitution (a11, a22, a12).
fn params(d: usize, m: [f64; 2], s: [f64; 2], x1: f64, g: [f64; 3], a: [f64; 3]) -> CollisionParameters {
    use enskog::mixture::{Composition, Mixture, Species};
    let species = [Species { mass: m[0], diameter: s[0] }, Species { mass: m[1], diameter: s[1] }];
    // The density does not enter the reduced collision integrals (g is given).
    let mixture =
        Mixture::new(d, species, Composition::MoleFraction([x1, 1.0 - x1]), 0.0, [[a[0], a[2]], [a[2], a[1]]]);
    CollisionParameters::new(&mixture, [[g[0], g[2]], [g[2], g[1]]])
}

/// chi_1 at which theta_1 = theta_2 (where the printed Appendix sums are known right).
fn chi_equal(p: &CollisionParameters) -> f64 {
    1.0 / (p.x[0] + p.x[1] * p.big_m[1] / p.big_m[0])
}

/// A random mixture in d dimensions, drawn from a seeded stream.
fn random_params(d: usize, rng: &mut ChaCha8Rng) -> CollisionParameters {
    let m2 = 10f64.powf(rng.random_range(-0.7..0.7));
    let s2 = 2f64.powf(rng.random_range(-1.0..1.0));
    let x1 = rng.random_range(0.2..0.8);
    let g = [rng.random_range(1.0..2.0), rng.random_range(1.0..2.0), rng.random_range(1.0..2.0)];
    let a = [rng.random_range(0.5..1.0), rng.random_range(0.5..1.0), rng.random_range(0.5..1.0)];
    params(d, [1.0, m2], [1.0, s2], x1, g, a)
}

fn mc(p: &CollisionParameters, chi1: f64, samples: u64, seed: u64, variant: Variant) -> Quadrature {
    monte_carlo::estimate(p, chi1, [0.1, -0.15], &Config { samples, seed, variant }).unwrap()
}

/// Compare the twelve coefficients with the audited closed form; returns the failures and the count.
fn compare_closed(p: &CollisionParameters, chi1: f64, r: &Quadrature, label: &str) -> (Vec<String>, usize) {
    let c = closed::at_chi1(p, chi1).values();
    let zt = threshold(r);
    let mut bad = Vec::new();
    let mut n = 0;
    for ((name, e), cv) in r.named_coefficients().iter().zip(c.iter()) {
        n += 1;
        let zz = z(e, *cv, 0.0);
        if zz.abs() > zt {
            bad.push(format!(
                "{label} d={} theta={:?} {name}: quadrature {} +- {} closed {cv} z = {zz:.2} (threshold {zt:.2})",
                p.dimension, r.theta, e.value, e.err
            ));
        }
    }
    (bad, n)
}

#[test]
fn inverse_normal_cdf_matches_statrs() {
    let n = Normal::standard();
    for k in 1..2000 {
        let p = k as f64 / 2000.0;
        let (a, b) = (inverse_normal_cdf(p), n.inverse_cdf(p));
        assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "p = {p}: {a} vs {b}");
    }
    for e in [1e-5, 1e-10, 1e-20, 1e-50, 1e-100, 1e-300] {
        let a = inverse_normal_cdf(e);
        assert!((n.cdf(a) / e - 1.0).abs() < 1e-9, "p = {e}: x = {a}, cdf = {}", n.cdf(a));
        if e >= 1e-10 {
            // 1 - e carries a rounding error of about 1e-16, which moves x by about 1e-16 / (e x).
            let (hi, lo) = (inverse_normal_cdf(1.0 - e), inverse_normal_cdf(e));
            assert!((hi + lo).abs() < 1e-15 / e, "symmetry at p = {e}: {hi} vs {lo}");
        }
    }
}

/// At theta_1 = theta_2 the printed Appendix is known right: MC must agree in d = 2, 3, 4.
#[test]
fn monte_carlo_matches_closed_form_at_equal_theta() {
    let mut rng = ChaCha8Rng::seed_from_u64(20140101);
    let mut bad = Vec::new();
    let mut n = 0;
    for d in [2, 3, 4] {
        for k in 0..3 {
            let p = random_params(d, &mut rng);
            let chi1 = chi_equal(&p);
            let r = mc(&p, chi1, 1 << 18, 100 + k, Variant::Antithetic);
            let (b, c) = compare_closed(&p, chi1, &r, "equal theta");
            bad.extend(b);
            n += c;
        }
    }
    assert_eq!(n, EQUAL_THETA);
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Away from theta_1 = theta_2: a significant disagreement here is a finding about the Appendix.
#[test]
fn monte_carlo_matches_closed_form_at_unequal_theta() {
    let mut rng = ChaCha8Rng::seed_from_u64(20140202);
    let mut bad = Vec::new();
    let mut n = 0;
    for d in [2, 3, 4] {
        for k in 0..3 {
            let p = random_params(d, &mut rng);
            let eq = chi_equal(&p);
            let chi1 = (eq * rng.random_range(0.3..2.0)).min(0.9 / p.x[0]);
            let r = mc(&p, chi1, 1 << 18, 200 + k, Variant::Antithetic);
            let (b, c) = compare_closed(&p, chi1, &r, "unequal theta");
            bad.extend(b);
            n += c;
        }
    }
    assert_eq!(n, UNEQUAL_THETA);
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Randomised QMC and MC estimate the same integrals (z-scores of the difference).
#[test]
fn qmc_agrees_with_monte_carlo() {
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let mut n = 0;
    let mut bad = Vec::new();
    for d in [2, 3, 5] {
        let p = random_params(d, &mut rng);
        let chi1 = chi_equal(&p) * 0.8;
        let a = mc(&p, chi1, 1 << 17, 5, Variant::Importance);
        let q = qmc::estimate(
            &p,
            chi1,
            [0.1, -0.15],
            &qmc::Config { samples: 1 << 17, randomisations: None, seed: 5, variant: Variant::Importance },
        )
        .unwrap();
        let zt = threshold(&q);
        for ((name, e), (_, f)) in a.named_coefficients().iter().zip(q.named_coefficients().iter()) {
            n += 1;
            let zz = z(e, f.value, f.err);
            if zz.abs() > zt {
                bad.push(format!(
                    "d={d} {name}: mc {} +- {}, qmc {} +- {}, z = {zz:.2}",
                    e.value, e.err, f.value, f.err
                ));
            }
        }
    }
    assert_eq!(n, QMC_VS_MC);
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The four sampling variants are unbiased estimators of the same integrals.
#[test]
fn variants_agree() {
    let p = params(3, [1.0, 2.5], [1.0, 1.3], 0.35, [1.3, 1.6, 1.4], [0.85, 0.75, 0.8]);
    let chi1 = chi_equal(&p) * 1.2;
    let reference = mc(&p, chi1, 1 << 19, 9, Variant::Antithetic);
    let mut n = 0;
    let mut bad = Vec::new();
    for v in [Variant::Plain, Variant::Hemisphere, Variant::Importance, Variant::Control, Variant::Widened] {
        let r = mc(&p, chi1, 1 << 18, 10, v);
        for ((name, e), (_, f)) in r.named_coefficients().iter().zip(reference.named_coefficients().iter()) {
            n += 1;
            let zz = z(e, f.value, f.err);
            if zz.abs() > z_threshold() {
                bad.push(format!("{v:?} {name}: {} +- {} vs {} +- {}, z = {zz:.2}", e.value, e.err, f.value, f.err));
            }
        }
    }
    assert_eq!(n, VARIANTS);
    assert!(bad.is_empty(), "{bad:#?}");
}

/// Elastic collisions at equal temperatures: no cooling, zeta_i0 = 0 (d = 2, 3, 4; two variants).
#[test]
fn elastic_equal_temperature_does_not_cool() {
    let mut n = 0;
    for d in [2, 3, 4] {
        let p = params(d, [1.0, 4.0], [1.0, 1.5], 0.3, [1.2, 1.7, 1.4], [1.0, 1.0, 1.0]);
        // Equal temperatures T1 = T2 = T: chi1 = chi2 = 1.
        for v in [Variant::Hemisphere, Variant::Antithetic] {
            let r = mc(&p, 1.0, 1 << 16, 3, v);
            for s in 0..2 {
                n += 1;
                let e = r.coefficients.species[s].zeta0;
                // Scale of the rounding floor: the like-pair contribution, of order one.
                assert!(
                    e.value.abs() <= z_threshold() * e.err + 1e-12,
                    "d={d} {v:?} zeta{}0 = {} +- {}",
                    s + 1,
                    e.value,
                    e.err
                );
            }
        }
    }
    assert_eq!(n, ELASTIC);
}

/// The full (non-linearised) moments are the bilinear form of the parts: exact identity per sample.
#[test]
fn full_moments_are_the_bilinear_form_of_the_parts() {
    let p = params(3, [1.0, 2.0], [1.0, 1.2], 0.4, [1.2, 1.5, 1.3], [0.9, 0.7, 0.8]);
    let lambda = [0.3, -0.4];
    let r = monte_carlo::estimate(&p, 0.9, lambda, &Config { samples: 1 << 14, seed: 2, variant: Variant::Hemisphere })
        .unwrap();
    for s in 0..2 {
        let c = &r.coefficients.species[s];
        let q = &r.quadratic[s];
        let (li, lj) = (lambda[s], lambda[1 - s]);
        let zeta = c.zeta0.value
            + c.zeta_self.value * li
            + c.zeta_other.value * lj
            + q.zeta_self_self.value * li * li
            + q.zeta_self_other.value * li * lj;
        let sigma = c.sigma0.value
            + c.sigma_self.value * li
            + c.sigma_other.value * lj
            + q.sigma_self_self.value * li * li
            + q.sigma_self_other.value * li * lj;
        assert!(
            (zeta - r.zeta[s].value).abs() < 1e-10 * (1.0 + zeta.abs()),
            "zeta{}: {zeta} vs {}",
            s + 1,
            r.zeta[s].value
        );
        assert!(
            (sigma - r.sigma[s].value).abs() < 1e-10 * (1.0 + sigma.abs()),
            "Sigma{}: {sigma} vs {}",
            s + 1,
            r.sigma[s].value
        );
    }
}

fn bits(r: &Quadrature) -> Vec<u64> {
    let mut v: Vec<u64> =
        r.named_coefficients().iter().flat_map(|(_, e)| [e.value.to_bits(), e.err.to_bits()]).collect();
    v.extend(r.zeta.iter().chain(r.sigma.iter()).flat_map(|e| [e.value.to_bits(), e.err.to_bits()]));
    v
}

/// Fixed chunking and one ChaCha stream per chunk: bit-identical on 1 and 2 threads.
#[test]
fn results_do_not_depend_on_the_thread_count() {
    let p = params(3, [1.0, 3.0], [1.0, 1.4], 0.4, [1.2, 1.5, 1.3], [0.9, 0.7, 0.8]);
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let a = mc(&p, 0.8, 1 << 16, 11, Variant::Importance);
            let c = mc(&p, 0.8, 1 << 16, 11, Variant::Control);
            let b = qmc::estimate(
                &p,
                0.8,
                [0.1, -0.15],
                &qmc::Config { samples: 1 << 14, randomisations: None, seed: 11, variant: Variant::Hemisphere },
            )
            .unwrap();
            (bits(&a), bits(&b), bits(&c))
        })
    };
    assert_eq!(run(1), run(2));
}

/// Same seed, same numbers; another seed, other numbers.
#[test]
fn reproducible_from_the_seed() {
    let p = params(2, [1.0, 0.5], [1.0, 0.7], 0.6, [1.1, 1.2, 1.3], [0.8, 0.95, 0.6]);
    let a = mc(&p, 1.1, 1 << 15, 42, Variant::Plain);
    let b = mc(&p, 1.1, 1 << 15, 42, Variant::Plain);
    let c = mc(&p, 1.1, 1 << 15, 43, Variant::Plain);
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&c));
    let q = |seed| {
        qmc::estimate(
            &p,
            1.1,
            [0.1, -0.15],
            &qmc::Config { samples: 1 << 13, randomisations: None, seed, variant: Variant::Antithetic },
        )
        .unwrap()
    };
    assert_eq!(bits(&q(1)), bits(&q(1)));
    assert_ne!(bits(&q(1)), bits(&q(2)));
}

/// Stiff and extreme cases: theta_1/theta_2 = 1e4 and 1e-4, alpha -> 0, d = 6. Either the estimate agrees
/// with the closed form (a11 and, at theta_1 = theta_2, all), or its error bar is flagged.
#[test]
fn stiff_cases_are_unbiased_or_flagged() {
    let mut n = 0;
    let mut bad = Vec::new();
    let cases: [(usize, [f64; 3], f64, &str); STIFF_POINTS] = [
        (3, [0.9, 0.9, 0.9], 1e4, "theta1/theta2 = 1e4"),
        (3, [0.9, 0.9, 0.9], 1e-4, "theta1/theta2 = 1e-4"),
        (3, [1e-3, 1e-3, 1e-3], 1.0, "alpha = 1e-3"),
        (2, [1e-3, 0.5, 1e-3], 1.0, "alpha11 = alpha12 = 1e-3, d = 2"),
        (6, [0.8, 0.7, 0.9], 1.0, "d = 6"),
        (6, [0.8, 0.7, 0.9], 30.0, "d = 6, theta1/theta2 = 30"),
    ];
    for (k, (d, a, ratio, label)) in cases.iter().enumerate() {
        let p = params(*d, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], *a);
        // theta_1/theta_2 = ratio with x1 chi1 + x2 chi2 = 1.
        let (m1, m2) = (p.big_m[0], p.big_m[1]);
        let chi1 = 1.0 / (p.x[0] + p.x[1] * ratio * m2 / m1);
        let r = mc(&p, chi1, 1 << 18, 300 + k as u64, Variant::Antithetic);
        let c = closed::at_chi1(&p, chi1).values();
        for ((name, e), cv) in r.named_coefficients().iter().zip(c.iter()) {
            n += 1;
            let zz = z(e, *cv, 0.0);
            let flagged = r.warnings.iter().any(|w| w.starts_with(&format!("{name}:")));
            if zz.abs() > z_threshold() && !flagged {
                bad.push(format!("{label}: {name} mc {} +- {} closed {cv} z = {zz:.2}", e.value, e.err));
            }
            assert!(e.value.is_finite() && e.err.is_finite(), "{label}: {name} not finite");
        }
    }
    assert_eq!(n, STIFF);
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn bad_input_is_a_typed_error_naming_the_field() {
    let p = params(3, [1.0, 3.0], [1.0, 1.4], 0.4, [1.2, 1.5, 1.3], [0.9, 0.7, 0.8]);
    let cfg = Config { samples: 1 << 14, seed: 0, variant: Variant::Importance };
    let field = |r: enskog::Result<Quadrature>| match r {
        Err(Error::InvalidField { field, .. }) => field,
        other => panic!("expected InvalidField, got {other:?}"),
    };
    assert_eq!(field(monte_carlo::estimate(&p, 0.0, [0.0, 0.0], &cfg)), "chi1");
    assert_eq!(field(monte_carlo::estimate(&p, 1.0 / 0.4, [0.0, 0.0], &cfg)), "chi1");
    assert_eq!(field(monte_carlo::estimate(&p, f64::NAN, [0.0, 0.0], &cfg)), "chi1");
    assert_eq!(field(monte_carlo::estimate(&p, 1.0, [f64::INFINITY, 0.0], &cfg)), "lambda1");
    assert_eq!(field(monte_carlo::estimate(&p, 1.0, [0.0, f64::NAN], &cfg)), "lambda2");
    let small = Config { samples: monte_carlo::MIN_SAMPLES - 1, ..cfg };
    assert_eq!(field(monte_carlo::estimate(&p, 1.0, [0.0, 0.0], &small)), "samples");
    let q = qmc::Config { samples: 100, randomisations: None, seed: 0, variant: Variant::Plain };
    assert_eq!(field(qmc::estimate(&p, 1.0, [0.0, 0.0], &q)), "samples");
}

/// `enskog moments`: JSON layout, error bars, exit codes.
#[cfg(feature = "cli")]
mod cli {
    use std::process::Command;

    fn run(args: &[&str]) -> std::process::Output {
        Command::new(env!("CARGO_BIN_EXE_enskog")).arg("moments").args(args).output().expect("the binary runs")
    }

    #[test]
    fn json_has_every_coefficient_with_an_error_bar() {
        for (method, zero_errors) in [("closed", true), ("mc", false), ("qmc", false)] {
            let out = run(&[
                "--chi1",
                "0.9",
                "--lambda1",
                "0.1",
                "--lambda2",
                "-0.05",
                "--method",
                method,
                "--samples",
                "8192",
                "--json",
            ]);
            assert!(out.status.success(), "{method}: {}", String::from_utf8_lossy(&out.stderr));
            let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            for name in enskog::moments::COEFFICIENT_NAMES {
                let c = &v["coefficients"][name];
                assert!(c["value"].as_f64().unwrap().is_finite(), "{method} {name}");
                let e = c["err"].as_f64().unwrap();
                assert!(if zero_errors { e == 0.0 } else { e >= 0.0 && e.is_finite() }, "{method} {name}: error {e}");
            }
            for key in ["zeta1", "zeta2", "Sigma1", "Sigma2"] {
                assert!(v[key]["value"].as_f64().unwrap().is_finite(), "{method} {key}");
                // Error bars are one standard error (`err`) with their degrees of freedom: R - 1 = 15 for QMC's
                // default 16 randomisations, null (large-sample normal) otherwise.
                let e = v[key]["err"].as_f64().unwrap();
                assert!(if zero_errors { e == 0.0 } else { e > 0.0 && e.is_finite() }, "{method} {key}: err {e}");
                let dof = v[key]["dof"].as_u64();
                assert_eq!(dof, if method == "qmc" { Some(15) } else { None }, "{method} {key}");
            }
            assert!(v["seconds"].as_f64().unwrap() >= 0.0);
        }
    }

    #[test]
    fn bad_flags_exit_2_and_name_the_flag() {
        for (args, flag) in [
            (vec!["--chi1", "2.5"], "--chi1"),
            (vec!["--chi1", "0"], "--chi1"),
            (vec!["--chi1", "0.9", "--lambda2", "inf"], "--lambda2"),
            (vec!["--chi1", "0.9", "--method", "mc", "--samples", "100"], "--samples"),
        ] {
            let out = run(&args);
            assert_eq!(out.status.code(), Some(2), "{args:?}");
            assert!(
                String::from_utf8_lossy(&out.stderr).contains(flag),
                "{args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }

    #[cfg(feature = "exact")]
    #[test]
    fn exact_method_prints_zero_error_bars() {
        let out = run(&["--chi1", "0.9", "--lambda1", "0.1", "--method", "exact", "--json"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for name in enskog::moments::COEFFICIENT_NAMES {
            assert_eq!(v["coefficients"][name]["err"].as_f64(), Some(0.0));
            assert!(v["coefficients"][name]["value"].as_f64().unwrap().is_finite());
        }
    }

    #[cfg(not(feature = "exact"))]
    #[test]
    fn exact_is_reported_as_not_built_in() {
        let out = run(&["--chi1", "0.9", "--method", "exact"]);
        assert_eq!(out.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&out.stderr).contains("exact evaluation is not built in"));
    }
}

/// MC against the exact engine away from theta_1 = theta_2: the twelve coefficients and the full
/// (non-linearised) moments at lambda, which include the lambda_i^2 and lambda_i lambda_j terms.
#[cfg(feature = "exact")]
#[test]
fn monte_carlo_matches_the_exact_engine_including_the_quadratic_terms() {
    use enskog::moments::exact;
    let mut rng = ChaCha8Rng::seed_from_u64(4242);
    let mut n = 0;
    let mut bad = Vec::new();
    for d in [2, 3, 4] {
        let p = random_params(d, &mut rng);
        let chi1 = (chi_equal(&p) * rng.random_range(0.3..2.0)).min(0.9 / p.x[0]);
        // Large cumulants so that the quadratic terms matter.
        let lambda = [0.4, -0.3];
        let r =
            monte_carlo::estimate(&p, chi1, lambda, &Config { samples: 1 << 18, seed: 400, variant: Variant::Widened })
                .unwrap();
        let c = exact::try_coefficients(&p, chi1).unwrap().values();
        let m = exact::try_moments(&p, chi1, lambda).unwrap();
        let reference = c.iter().copied().chain(m.zeta).chain(m.sigma);
        let estimates = r.named_coefficients().into_iter().chain([
            ("zeta1", r.zeta[0]),
            ("zeta2", r.zeta[1]),
            ("Sigma1", r.sigma[0]),
            ("Sigma2", r.sigma[1]),
        ]);
        for ((name, e), x) in estimates.zip(reference) {
            n += 1;
            let zz = z(&e, x, 0.0);
            if zz.abs() > z_threshold() {
                bad.push(format!(
                    "d={d} theta={:?} {name}: mc {} +- {} exact {x} z = {zz:.2}",
                    r.theta, e.value, e.err
                ));
            }
        }
    }
    assert_eq!(n, EXACT);
    assert!(bad.is_empty(), "{bad:#?}");
}
