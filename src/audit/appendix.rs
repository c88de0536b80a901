//! Checks of Appendix A (eqs. a11-a13, a17-a19, the 1 <-> 2 rule and the closing paragraph) against the
//! exact evaluation of `moments::exact`, as identities of rational functions tested at random rational
//! points (Schwartz-Zippel; bound and probabilities in docs/exact.md, Sec. 5, and proofs/appendix-*.md).

use super::Check;
#[cfg(feature = "exact")]
use super::{Finding, Verdict};

/// The Appendix checks, in paper order.
#[cfg(feature = "exact")]
pub fn checks() -> Vec<Check> {
    vec![
        Check {
            id: "appendix-a11",
            equation: "a11",
            claim: "zeta_10 = sqrt2 pi^{(d-1)/2}/(d Gamma(d/2)) x1 g11 (sigma1/sigma12)^{d-1} theta1^{-1/2} (1-alpha11^2) + 4 pi^{(d-1)/2}/(d Gamma(d/2)) x2 g12 mu21 ((1+theta)/theta)^{1/2} (1+alpha12) theta2^{-1/2} [1 - mu21(1+alpha12)(1+theta)/2]",
            proof: "proofs/appendix-a11.md",
            run: run_a11,
        },
        Check {
            id: "appendix-a12",
            equation: "a12",
            claim: "zeta_11 = 3 pi^{(d-1)/2}/(16 sqrt2 d Gamma(d/2)) x1 g11 (sigma1/sigma12)^{d-1} theta1^{-1/2}(1-alpha11^2) + pi^{(d-1)/2}/(8 d Gamma(d/2)) x2 g12 mu21 (1+theta)^{-3/2} theta^{-1/2} (1+alpha12) theta2^{-1/2} [2(3+4theta) - 3 mu21(1+alpha12)(1+theta)]",
            proof: "proofs/appendix-a12.md",
            run: run_a12,
        },
        Check {
            id: "appendix-a13",
            equation: "a13",
            claim: "zeta_12 = -pi^{(d-1)/2}/(8 d Gamma(d/2)) x2 g12 mu21 ((1+theta)/theta)^{-3/2} (1+alpha12) theta2^{-1/2} [2 + 3 mu21 (1+alpha12)(1+theta_12)], theta_12 undefined",
            proof: "proofs/appendix-a13.md",
            run: run_a13,
        },
        Check {
            id: "appendix-a17",
            equation: "a17",
            claim: "Sigma_10 as printed in eq. (a17) (self part -(3+2d+2alpha11^2)/2 (1-alpha11^2) theta1^{-5/2}/sqrt2; cross part with braces -2[d+3+(d+2)theta] + k(11+d+(d^2+5d+6)/(d+3) theta) - 8k^2 + 2k^3, k = mu21(1+alpha12)(1+theta))",
            proof: "proofs/appendix-a17.md",
            run: run_a17,
        },
        Check {
            id: "appendix-a18",
            equation: "a18",
            claim: "Sigma_11 as printed in eq. (a18)",
            proof: "proofs/appendix-a18.md",
            run: run_a18,
        },
        Check {
            id: "appendix-a19",
            equation: "a19",
            claim: "Sigma_12 = pi^{(d-1)/2}/(16 Gamma(d/2)) theta1^{-5/2} x2 g12 theta^2 (1+theta_12)^{-5/2} mu21 (1+alpha12) {2[d-1+(d+2)theta_12] + 3k[d-1+(d+2)theta] - 24k^2 + 30k^3}, theta_12 undefined",
            proof: "proofs/appendix-a19.md",
            run: run_a19,
        },
        Check {
            id: "appendix-species-2-rule",
            equation: "a13",
            claim: "zeta_20, zeta_22, zeta_21 and Sigma_20, Sigma_22, Sigma_21 follow from eqs. (a11)-(a13), (a17)-(a19) by interchanging 1 and 2 and setting theta -> 1/theta",
            proof: "proofs/appendix-species-2-rule.md",
            run: run_species_2_rule,
        },
        Check {
            id: "appendix-single-gas",
            equation: "a19",
            claim: "For mechanically equivalent particles eqs. (a11)-(a13), (a17)-(a19) are consistent with the single-gas results (NE98); for d = 3 they agree with the binary-mixture results of GD99",
            proof: "proofs/appendix-single-gas.md",
            run: run_single_gas,
        },
    ]
}

/// Without the `exact` feature there is no independent engine, hence no Appendix check.
#[cfg(not(feature = "exact"))]
pub fn checks() -> Vec<Check> {
    Vec::new()
}

/// Random points per dimension used by each registry check (the tests use more).
#[cfg(feature = "exact")]
pub const POINTS_PER_DIMENSION: usize = 2;
/// Dimensions covered.
#[cfg(feature = "exact")]
pub const DIMENSIONS: std::ops::RangeInclusive<usize> = 2..=6;

#[cfg(feature = "exact")]
mod imp {
    use num_rational::BigRational;

    use super::{DIMENSIONS, Finding, POINTS_PER_DIMENSION, Verdict};
    use crate::moments::exact::{self, ExactParameters, Field, Surd, Want, appendix, sample};

    /// Index into (zeta0, zeta_self, zeta_other, sigma0, sigma_self, sigma_other).
    pub const NAMES: [&str; 6] = ["zeta_i0", "zeta_ii", "zeta_ij", "Sigma_i0", "Sigma_ii", "Sigma_ij"];

    fn want(k: usize) -> Want {
        let mut grades = [false; 4];
        grades[k % 3] = true;
        Want { c2: k < 3, c4: k >= 3, grades }
    }

    /// The exact value of coefficient k of species i.
    pub fn exact_coefficient(
        p: &ExactParameters<BigRational>,
        theta: &[BigRational; 2],
        i: usize,
        k: usize,
    ) -> Surd<BigRational> {
        let e = exact::species_expansion_selected(p, theta, i, &want(k)).expect("sampled points are valid");
        let x = if k < 3 { e.zeta } else { e.sigma };
        match k % 3 {
            0 => x.constant,
            1 => x.lambda_self,
            _ => x.lambda_other,
        }
    }

    /// Compare coefficient k of species i with the Appendix at `per_d` random points for each
    /// d in 2..=6; returns the number of points and the first mismatch (point, both values).
    pub fn identity(k: usize, i: usize, per_d: usize, seed: u64) -> (usize, Option<String>) {
        let mut rng = sample::SplitMix(seed);
        let mut n = 0;
        for d in DIMENSIONS {
            for _ in 0..per_d {
                let (p, theta) = sample::point(&mut rng, d);
                let e = exact_coefficient(&p, &theta, i, k);
                let a = appendix::species(&p, &theta, i).values()[k].clone();
                n += 1;
                if e != a {
                    return (
                        n,
                        Some(format!(
                            "d = {d}, theta = ({}, {}), species {}: exact (self, cross) = ({}, {}), Appendix = ({}, {}) [coefficients of common*sqrt(theta_i/2), common*sqrt(theta_i theta_j/(theta_i+theta_j))]",
                            theta[0],
                            theta[1],
                            i + 1,
                            e.self_part,
                            e.cross_part,
                            a.self_part,
                            a.cross_part
                        )),
                    );
                }
            }
        }
        (n, None)
    }

    /// Schwartz-Zippel: total degree bound of the cleared identity and the per-point failure bound.
    pub const DEGREE_BOUND: u64 = 80;

    /// The Schwartz-Zippel bound on the probability that a false identity survives `points` independent
    /// points. Each dimension d is a different identity (a different polynomial), so the bound of a check is
    /// per identity, with the points of that d only; points of other dimensions do not lower it.
    pub fn probability(points: usize) -> f64 {
        (DEGREE_BOUND as f64 / sample::SAMPLE_SET_SIZE as f64).powi(points as i32)
    }

    pub fn verified(k: usize, i: usize, seed: u64, note: &str, verdict: Verdict) -> Finding {
        let (n, mismatch) = identity(k, i, POINTS_PER_DIMENSION, seed);
        match mismatch {
            None => Finding {
                verdict,
                detail: format!(
                    "{} of species {}: exact rational identity with the engine at {n} random points, {POINTS_PER_DIMENSION} for each d = 2..6 (self and cross parts separately); each d is its own identity, failure probability <= ({}/2^30)^{POINTS_PER_DIMENSION} = {:.1e} per d.{note}",
                    NAMES[k],
                    i + 1,
                    DEGREE_BOUND,
                    probability(POINTS_PER_DIMENSION)
                ),
            },
            Some(m) => Finding {
                verdict: Verdict::Inconsistent,
                detail: format!("{} of species {} differs from the exact value: {m}", NAMES[k], i + 1),
            },
        }
    }

    /// Relative difference of Sigma_12 (cross part) under another reading of theta_12, in f64.
    pub fn a19_alternative(theta12_of: fn(f64) -> f64) -> f64 {
        let mut rng = sample::SplitMix(0xA19);
        let (p, th) = sample::point(&mut rng, 3);
        let pf = to_f64_params(&p);
        let thf = [th[0].to_f64(), th[1].to_f64()];
        let t = thf[0] / thf[1];
        let good = appendix::sigma_other_f64(&pf, &thf, 0, t);
        let other = appendix::sigma_other_f64(&pf, &thf, 0, theta12_of(t));
        (other - good) / good
    }

    /// zeta_12 (cross part) under another reading of theta_12, exactly: (exact value, Appendix value, equal?).
    pub fn a13_alternative(theta12_of: fn(&BigRational) -> BigRational) -> (String, String, bool) {
        let mut rng = sample::SplitMix(0xA13);
        let (p, th) = sample::point(&mut rng, 3);
        let e = exact_coefficient(&p, &th, 0, 2);
        let t12 = theta12_of(&th[0].div(&th[1]));
        let a = appendix::species_with_theta12(&p, &th, 0, &t12).zeta_other;
        (format!("{:.6e}", e.cross_part.to_f64()), format!("{:.6e}", a.cross_part.to_f64()), e == a)
    }

    pub fn to_f64_params(p: &ExactParameters<BigRational>) -> ExactParameters<f64> {
        let m =
            |a: &[[BigRational; 2]; 2]| [[a[0][0].to_f64(), a[0][1].to_f64()], [a[1][0].to_f64(), a[1][1].to_f64()]];
        ExactParameters {
            dimension: p.dimension,
            x: [p.x[0].to_f64(), p.x[1].to_f64()],
            mu: m(&p.mu),
            g: m(&p.g),
            size_factor: m(&p.size_factor),
            alpha: m(&p.alpha),
        }
    }
}

#[cfg(feature = "exact")]
fn run_a11() -> Finding {
    imp::verified(0, 0, 0x11, "", Verdict::Verified)
}

#[cfg(feature = "exact")]
fn run_a12() -> Finding {
    imp::verified(1, 0, 0x12, "", Verdict::Verified)
}

#[cfg(feature = "exact")]
fn run_a13() -> Finding {
    use num_rational::BigRational;
    use num_traits::One;
    let mut f = imp::verified(2, 0, 0x13, " Corrected form: theta_12 -> theta = theta_1/theta_2.", Verdict::Corrected);
    if f.verdict == Verdict::Corrected {
        let (e, inv, inv_equal) = imp::a13_alternative(|t| BigRational::one() / t);
        let (_, one, one_equal) = imp::a13_alternative(|_| BigRational::one());
        if inv_equal || one_equal {
            // Another reading also matches: the correction is not unique.
            f.verdict = Verdict::Inconsistent;
        }
        f.detail.push_str(&format!(
            " Other readings (d = 3 sample point, cross part, compared exactly): exact {e}; theta_12 = 1/theta gives {inv} ({}); theta_12 = 1 gives {one} ({}).",
            if inv_equal { "equal: the reading is not unique" } else { "fails" },
            if one_equal { "equal: the reading is not unique" } else { "fails" },
        ));
    }
    f
}

#[cfg(feature = "exact")]
fn run_a17() -> Finding {
    imp::verified(3, 0, 0x17, " Note (d^2+5d+6)/(d+3) = d+2.", Verdict::Verified)
}

#[cfg(feature = "exact")]
fn run_a18() -> Finding {
    imp::verified(4, 0, 0x18, "", Verdict::Verified)
}

#[cfg(feature = "exact")]
fn run_a19() -> Finding {
    let mut f = imp::verified(
        5,
        0,
        0x19,
        " Corrected form: theta_12 -> theta = theta_1/theta_2 (both occurrences).",
        Verdict::Corrected,
    );
    if f.verdict == Verdict::Corrected {
        let inv = imp::a19_alternative(|t| 1.0 / t);
        let one = imp::a19_alternative(|_| 1.0);
        // The f64 evaluation of the surd form carries rounding errors of ~1e-15 relative; a reading that agrees
        // to 1e-9 would be indistinguishable from the exact value.
        let fails = |r: f64| r.abs() > 1e-9;
        if !(fails(inv) && fails(one)) {
            f.verdict = Verdict::Inconsistent;
        }
        f.detail.push_str(&format!(
            " Other readings (d = 3 sample point, compared with threshold 1e-9): relative error {inv:.3e} for theta_12 = 1/theta ({}), {one:.3e} for theta_12 = 1 ({}).",
            if fails(inv) { "fails" } else { "agrees: the reading is not unique" },
            if fails(one) { "fails" } else { "agrees: the reading is not unique" },
        ));
    }
    f
}

#[cfg(feature = "exact")]
fn run_species_2_rule() -> Finding {
    // species 2 from the exact engine (computed directly, no relabelling) against the image of the
    // species-1 lines under 1 <-> 2, theta -> 1/theta, one coefficient per dimension block.
    let mut total = 0;
    for k in 0..6 {
        let (n, mismatch) = imp::identity(k, 1, POINTS_PER_DIMENSION, 0x2000 + k as u64);
        total += n;
        if let Some(m) = mismatch {
            return Finding { verdict: Verdict::Inconsistent, detail: format!("{} of species 2: {m}", imp::NAMES[k]) };
        }
    }
    Finding {
        verdict: Verdict::Verified,
        detail: format!(
            "All six species-2 coefficients equal the 1 <-> 2, theta -> 1/theta image of the audited species-1 lines (theta_12 -> theta, which becomes 1/theta) as exact identities: {total} coefficient-point pairs, {POINTS_PER_DIMENSION} per coefficient and d = 2..6; each (coefficient, d) is its own identity, failure probability <= ({}/2^30)^{POINTS_PER_DIMENSION} = {:.1e} per identity (the test exact_equals_audited_appendix_identically adds 3 points per d).",
            imp::DEGREE_BOUND,
            imp::probability(POINTS_PER_DIMENSION)
        ),
    }
}

#[cfg(feature = "exact")]
fn run_single_gas() -> Finding {
    match single_gas::check() {
        Ok(n) => Finding {
            verdict: Verdict::Verified,
            detail: format!(
                "Mechanically equivalent species (m1 = m2, sigma1 = sigma2, alpha11 = alpha22 = alpha12, chi1 = 1, so theta1 = theta2 = 2): zeta_10, zeta_11 + zeta_12, Sigma_10, Sigma_11 + Sigma_12 of the Appendix equal the NE98 single-gas values mu_2 = A(1-alpha^2)(1 + 3a2/16), mu_4 = A[(1-alpha^2)(d+3/2+alpha^2) + a2((3/32)(1-alpha^2)(10d+39+10alpha^2) + (d-1)(1+alpha))], A = pi^{{(d-1)/2}}/(sqrt2 Gamma(d/2)), a2 = lambda/2, exactly at {n} random (alpha, x1, g) points, d = 2..6. GD99 (d = 3 binary mixture) could not be consulted: the d = 3 instances are instead verified against the exact engine by appendix-a11..a19; agreement with GD99's printed formulas is not checked."
            ),
        },
        Err(m) => Finding { verdict: Verdict::Inconsistent, detail: m },
    }
}

/// The single-gas reduction (closing paragraph of Appendix A) against NE98, in exact arithmetic.
#[cfg(feature = "exact")]
pub mod single_gas {
    use num_rational::BigRational;

    use crate::moments::exact::{ExactParameters, Field, appendix, sample};

    type Q = BigRational;

    /// NE98 in this code's units: zeta* = -(2/d) theta I(2), Sigma = I(4) with I(p) = 2^{-(1+p)/2}(-mu_p)
    /// (c = c_thermal/sqrt2, v0 = sqrt2 v_thermal), g the contact value. Returns, without the common
    /// factor, (zeta0, zeta_lambda, sigma0, sigma_lambda) for lambda = lambda_1 = lambda_2.
    pub fn ne98(d: usize, alpha: &Q, g: &Q) -> [Q; 4] {
        let dd = Q::int(d as i64);
        let one = Q::one();
        let inel = one.sub(&alpha.mul(alpha));
        // common/sqrt2 * 2^{-5/2} = common / 8; zeta: (sqrt2/d) mu_2 = common (1-a^2)/d (1 + 3 a2/16)
        let zeta0 = inel.mul(g).div(&dd);
        let zeta_l = zeta0.mul(&Q::ratio(3, 32)); // a2 = lambda/2
        let mu4_0 = inel.mul(&dd.add(&Q::ratio(3, 2)).add(&alpha.mul(alpha)));
        let mu4_1 = Q::ratio(3, 32)
            .mul(&inel)
            .mul(&Q::int(10).mul(&dd).add(&Q::int(39)).add(&Q::int(10).mul(&alpha.mul(alpha))))
            .add(&dd.sub(&one).mul(&one.add(alpha)));
        let sigma0 = mu4_0.mul(g).mul(&Q::ratio(-1, 8));
        let sigma_l = mu4_1.mul(g).mul(&Q::ratio(-1, 16));
        [zeta0, zeta_l, sigma0, sigma_l]
    }

    /// Run at `n` points per d; Ok(number of points) or the first mismatch.
    pub fn check() -> Result<usize, String> {
        let mut rng = sample::SplitMix(0x5196);
        let half = Q::ratio(1, 2);
        let mut n = 0;
        for d in 2..=6 {
            for _ in 0..2 {
                let alpha = rng.dyadic(30);
                let x1 = rng.dyadic(30);
                let g = rng.dyadic(20);
                let one = Q::one();
                let p = ExactParameters {
                    dimension: d,
                    x: [x1.clone(), one.sub(&x1)],
                    mu: [[half.clone(), half.clone()], [half.clone(), half.clone()]],
                    g: [[g.clone(), g.clone()], [g.clone(), g.clone()]],
                    size_factor: [[one.clone(), one.clone()], [one.clone(), one.clone()]],
                    alpha: [[alpha.clone(), alpha.clone()], [alpha.clone(), alpha.clone()]],
                };
                let theta = [Q::int(2), Q::int(2)];
                let want = ne98(d, &alpha, &g);
                for i in 0..2 {
                    let a = appendix::species(&p, &theta, i);
                    // theta_i = 2: sqrt(theta_i/2) = 1 and sqrt(theta_i theta_j/(theta_i+theta_j)) = 1
                    let v = |s: &crate::moments::exact::Surd<Q>| s.self_part.add(&s.cross_part);
                    let got = [
                        v(&a.zeta0),
                        v(&a.zeta_self).add(&v(&a.zeta_other)),
                        v(&a.sigma0),
                        v(&a.sigma_self).add(&v(&a.sigma_other)),
                    ];
                    n += 1;
                    for (k, name) in ["zeta0", "zeta_lambda", "Sigma0", "Sigma_lambda"].iter().enumerate() {
                        if got[k] != want[k] {
                            return Err(format!(
                                "d = {d}, alpha = {alpha}, x1 = {x1}, g = {g}, species {}: {name} Appendix {} vs NE98 {}",
                                i + 1,
                                got[k],
                                want[k]
                            ));
                        }
                    }
                }
            }
        }
        Ok(n)
    }
}
