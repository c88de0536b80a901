//! Appendix A (eqs. a11-a13, a17-a19) in exact arithmetic, in the same [`Surd`] form as the exact engine,
//! so that each printed coefficient can be compared with the engine as an identity of rational functions
//! (proofs/appendix-*.md).
//!
//! Every irrational prefactor of the Appendix is rewritten as a rational multiple of the engine's roots,
//! with t_i = theta_i, t_j = theta_j, t = t_i/t_j, s = t_i + t_j, B = t_i t_j / s:
//!
//! - sqrt(2) t_i^{-1/2} = 2 sqrt(t_i/2) / t_i, and 1/sqrt(2) t_i^{-5/2} = sqrt(t_i/2) / t_i^3;
//! - ((1+t)/t)^{1/2} t_j^{-1/2} = sqrt(B) s/(t_i t_j);  (1+t)^{-3/2} t^{-1/2} t_j^{-1/2} = sqrt(B) t_j/(s t_i);
//! - ((1+t)/t)^{-3/2} t_j^{-1/2} = sqrt(B) t_i/(s t_j);  t_i^{-5/2} (1+t)^{-1/2} = sqrt(B)/t_i^3;
//! - t_i^{-5/2} (1+t)^{-5/2} = sqrt(B) t_j^2/(t_i^3 s^2).
//!
//! The undefined theta_12 of eqs. (a13), (a19) is read as theta = theta_1/theta_2 (audit verdict in
//! proofs/appendix-a13.md, proofs/appendix-a19.md). For species 2 the same lines are used with
//! 1 <-> 2 (so theta -> 1/theta), which is the rule stated after eq. (a13) and after eq. (a19).

use super::field::Field;
use super::{ExactParameters, Surd};

/// The six Appendix coefficients of species i, each without the common factor pi^{(d-1)/2}/Gamma(d/2).
#[derive(Debug, Clone, PartialEq)]
pub struct AppendixSpecies<T> {
    pub zeta0: Surd<T>,
    pub zeta_self: Surd<T>,
    pub zeta_other: Surd<T>,
    pub sigma0: Surd<T>,
    pub sigma_self: Surd<T>,
    pub sigma_other: Surd<T>,
}

impl<T> AppendixSpecies<T> {
    /// In the order (zeta0, zeta_self, zeta_other, sigma0, sigma_self, sigma_other).
    pub fn values(&self) -> [&Surd<T>; 6] {
        [&self.zeta0, &self.zeta_self, &self.zeta_other, &self.sigma0, &self.sigma_self, &self.sigma_other]
    }
}

/// The Appendix coefficients of species i (i = 0: eqs. a11-a13, a17-a19 as printed; i = 1: their image
/// under 1 <-> 2), with the undefined theta_12 of eqs. (a13), (a19) read as theta = theta_i/theta_j: the audit
/// found every printed expression correct with that reading (`proofs/appendix-a13.md`), so the printed and the
/// audited Appendix are these same lines.
pub fn species<T: Field>(p: &ExactParameters<T>, theta: &[T; 2], i: usize) -> AppendixSpecies<T> {
    species_with_theta12(p, theta, i, &theta[i].div(&theta[1 - i]))
}

/// As [`species`], with an explicit value for the undefined symbol theta_12 of eqs. (a13), (a19)
/// ((a19) contains (1 + theta_12)^{-5/2}, which is written here as (1+theta)^{-5/2} times the rational
/// ((1+theta)/(1+theta_12))^{5/2} only when theta_12 = theta; any other reading leaves the field and is
/// evaluated by [`sigma_other_f64`]).
pub fn species_with_theta12<T: Field>(
    p: &ExactParameters<T>,
    theta: &[T; 2],
    i: usize,
    theta12: &T,
) -> AppendixSpecies<T> {
    let j = 1 - i;
    let dn = p.dimension as i64;
    let d = T::int(dn);
    let one = T::one();
    let two = T::int(2);
    let (ti, tj) = (&theta[i], &theta[j]);
    let t = ti.div(tj);
    let s = ti.add(tj);
    let one_t = one.add(&t);
    let aii = &p.alpha[i][i];
    let ws = p.weight(i, i);
    let wc = p.weight(i, j);
    let inel = one.sub(&aii.mul(aii)); // 1 - alpha_ii^2
    let kappa = p.mu[j][i].mul(&p.alpha[i][j].add(&one)); // mu_ji (1 + alpha_ij)
    let k = kappa.mul(&one_t); // mu_ji (1 + alpha_ij)(1 + theta)
    let ti3 = ti.powi(3);
    let c = |x: i64| T::int(x);
    let poly = |coef: &[T], x: &T| {
        // sum_n coef[n] x^n
        let mut r = T::zero();
        for cf in coef.iter().rev() {
            r = r.mul(x).add(cf);
        }
        r
    };

    // (a11)
    let zeta0 = Surd {
        self_part: two.mul(&ws).mul(&inel).div(&d.mul(ti)),
        cross_part: c(4).div(&d).mul(&wc).mul(&kappa).mul(&one.sub(&k.div(&two))).mul(&s.div(&ti.mul(tj))),
    };
    // (a12)
    let zeta_self = Surd {
        self_part: c(3).mul(&ws).mul(&inel).div(&c(16).mul(&d).mul(ti)),
        cross_part: one
            .div(&c(8).mul(&d))
            .mul(&wc)
            .mul(&kappa)
            .mul(&tj.div(&s.mul(ti)))
            .mul(&two.mul(&c(3).add(&c(4).mul(&t))).sub(&c(3).mul(&k))),
    };
    // (a13)
    let zeta_other = Surd {
        self_part: T::zero(),
        cross_part: one
            .div(&c(8).mul(&d))
            .neg()
            .mul(&wc)
            .mul(&kappa)
            .mul(&ti.div(&s.mul(tj)))
            .mul(&two.add(&c(3).mul(&kappa).mul(&one.add(theta12)))),
    };
    // (a17)
    let a2 = aii.mul(aii);
    let d2 = T::int(dn * dn + 5 * dn + 6).div(&T::int(dn + 3));
    let sigma0 = Surd {
        self_part: ws.mul(&c(3).add(&two.mul(&d)).add(&two.mul(&a2))).mul(&inel).div(&two.mul(&ti3)).neg(),
        cross_part: wc.mul(&kappa).div(&ti3).mul(
            &two.mul(&d.add(&c(3)).add(&d.add(&two).mul(&t)))
                .neg()
                .add(&k.mul(&c(11).add(&d).add(&d2.mul(&t))))
                .sub(&c(8).mul(&k.powi(2)))
                .add(&two.mul(&k.powi(3))),
        ),
    };
    // (a18)
    let r18 = tj.mul(tj).div(&ti3.mul(&s.mul(&s))); // t_i^{-5/2}(1+t)^{-5/2} / sqrt(B)
    let sigma_self = Surd {
        self_part: ws
            .mul(
                &d.sub(&one)
                    .div(&two)
                    .mul(&one.add(aii))
                    .add(&T::ratio(3, 64).mul(&c(10).mul(&d).add(&c(39)).add(&c(10).mul(&a2))).mul(&inel)),
            )
            .div(&ti3)
            .neg(),
        cross_part: wc.mul(&kappa).mul(&r18).div(&c(16)).mul(
            &two.mul(&poly(
                &[
                    c(45).add(&c(15).mul(&d)),
                    c(114).add(&c(39).mul(&d)),
                    c(88).add(&c(32).mul(&d)),
                    c(16).add(&c(8).mul(&d)),
                ],
                &t,
            ))
            .neg()
            .add(
                &c(3)
                    .mul(&k)
                    .mul(&poly(&[c(55).add(&c(5).mul(&d)), c(9).mul(&c(10).add(&d)), c(4).mul(&c(8).add(&d))], &t)),
            )
            .sub(&c(24).mul(&k.powi(2)).mul(&c(5).add(&c(4).mul(&t))))
            .add(&c(30).mul(&k.powi(3))),
        ),
    };
    // (a19), with (1 + theta_12)^{-5/2} taken as (1 + theta)^{-5/2} (see the function's doc)
    let sigma_other = Surd {
        self_part: T::zero(),
        cross_part: wc.mul(&kappa).mul(&r18).mul(&t.mul(&t)).div(&c(16)).mul(
            &two.mul(&d.sub(&one).add(&d.add(&two).mul(theta12)))
                .add(&c(3).mul(&k).mul(&d.sub(&one).add(&d.add(&two).mul(&t))))
                .sub(&c(24).mul(&k.powi(2)))
                .add(&c(30).mul(&k.powi(3))),
        ),
    };
    AppendixSpecies { zeta0, zeta_self, zeta_other, sigma0, sigma_self, sigma_other }
}

/// Eq. (a19) in floating point, without the common factor, for an arbitrary reading of theta_12
/// (it shows that readings other than theta_12 = theta fail).
pub fn sigma_other_f64(p: &ExactParameters<f64>, theta: &[f64; 2], i: usize, theta12: f64) -> f64 {
    let j = 1 - i;
    let d = p.dimension as f64;
    let (ti, tj) = (theta[i], theta[j]);
    let t = ti / tj;
    let kappa = p.mu[j][i] * (1.0 + p.alpha[i][j]);
    let k = kappa * (1.0 + t);
    let wc = p.weight(i, j);
    ti.powf(-2.5) * wc * t * t * (1.0 + theta12).powf(-2.5) * kappa / 16.0
        * (2.0 * (d - 1.0 + (d + 2.0) * theta12) + 3.0 * k * (d - 1.0 + (d + 2.0) * t) - 24.0 * k * k
            + 30.0 * k.powi(3))
}
