//! The exact engine for the second Sonine approximation: the distributions
//!
//!   phi_i = phi_M,i [1 + (lambda_i/4) S(theta_i c^2) + a3_i S3(theta_i c^2)],
//!
//! S as in eq. (23) [eq:23] (S = 2 L_2^{(d/2-1)}) and S3 = L_3^{(d/2-1)}, the third Sonine (associated
//! Laguerre) polynomial, S3(x) = -x^3/6 + (d+4)/4 x^2 - (d+2)(d+4)/8 x + d(d+2)(d+4)/48 (the convention of
//! Brilliantov & Poeschel, *Kinetic Theory of Granular Gases* (2004), and of Santos & Montanero, Granular
//! Matter 11, 157 (2009)), and the moments psi = c^2, c^4, c^6 of J*_ij (eq. (17) [eq:17]) to first order in
//! (lambda_i, a3_i, lambda_j, a3_j) (docs/beyond-sonine.md, Sec. 2). With a3 = 0 the c^2 and c^4 parts are
//! the engine of `mod.rs`; the reduction (centre of mass, sigma = e1, Gaussian moments (M1)-(M3) of
//! docs/exact.md, Sec. 2) is the same, and every integrand stays within velocity degree 12
//! (c^6: 6, S3: 6), the range of the moment table.

use super::field::Field;
use super::kinematics::{Kinematics, kinematics};
use super::poly::{GaussianMoments, Poly};
use super::{ExactParameters, Surd, check_theta};
use crate::error::Result;

/// One moment of species i to first order in the second-Sonine coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearExpansion<T> {
    pub constant: Surd<T>,
    pub lambda_self: Surd<T>,
    pub lambda_other: Surd<T>,
    pub a3_self: Surd<T>,
    pub a3_other: Surd<T>,
}

impl<T: Field> LinearExpansion<T> {
    /// The five terms in the order constant, lambda_i, lambda_j, a3_i, a3_j.
    pub fn terms(&self) -> [&Surd<T>; 5] {
        [&self.constant, &self.lambda_self, &self.lambda_other, &self.a3_self, &self.a3_other]
    }
}

/// zeta_i* (eq. zetaired), Sigma_i (eq. 29) and the sixth-degree moment Sigma6_i = sum_j int c^6 J*_ij.
#[derive(Debug, Clone, PartialEq)]
pub struct SixthExpansion<T> {
    pub zeta: LinearExpansion<T>,
    pub sigma: LinearExpansion<T>,
    pub sixth: LinearExpansion<T>,
}

/// Gradings of one pair integral: [1, lambda_i, lambda_j, a3_i, a3_j].
const GRADES: usize = 5;

/// int psi J*_ij for psi = c^2, c^4, c^6 and the five gradings, divided by common * sqrt(B_ij).
pub fn pair_integrals<T: Field>(d: usize, theta_i: &T, theta_j: &T, kappa: &T, weight: &T) -> [[T; GRADES]; 3] {
    let s = theta_i.add(theta_j);
    let a = theta_j.div(&s);
    let b = theta_i.div(&s);
    let big_b = theta_i.mul(theta_j).div(&s);
    let gauss = GaussianMoments::new(d, &s, &big_b);
    let Kinematics { c1sq, c2sq, delta } = kinematics(&a, &b, kappa);
    let two = T::int(2);
    let three = T::int(3);
    let c1sq2 = c1sq.mul(&c1sq);
    let delta2 = delta.mul(&delta);
    let psi = [
        delta.clone(),
        c1sq.mul(&delta).scale(&two).add(&delta2),
        // (c1^2 + Delta)^3 - c1^6
        c1sq2.mul(&delta).scale(&three).add(&c1sq.mul(&delta2).scale(&three)).add(&delta2.mul(&delta)),
    ];
    let dd = T::int(d as i64);
    // (1/4) S(theta c^2), eq. (23)
    let sonine2 = |theta: &T, csq: &Poly<T>| {
        let quarter = T::ratio(1, 4);
        csq.mul(csq)
            .scale(&theta.mul(theta).mul(&quarter))
            .add(&csq.scale(&dd.add(&two).mul(theta).mul(&quarter).neg()))
            .add(&Poly::constant(dd.mul(&dd.add(&two)).mul(&T::ratio(1, 16))))
    };
    // S3(theta c^2) = -y^3/6 + (d+4)/4 y^2 - (d+2)(d+4)/8 y + d(d+2)(d+4)/48, y = theta c^2
    let sonine3 = |theta: &T, csq: &Poly<T>| {
        let y = csq.scale(theta);
        let y2 = y.mul(&y);
        let d4 = dd.add(&T::int(4));
        let d2 = dd.add(&two);
        y2.mul(&y)
            .scale(&T::ratio(-1, 6))
            .add(&y2.scale(&d4.mul(&T::ratio(1, 4))))
            .add(&y.scale(&d2.mul(&d4).mul(&T::ratio(-1, 8))))
            .add(&Poly::constant(dd.mul(&d2).mul(&d4).mul(&T::ratio(1, 48))))
    };
    let (si, sj) = (sonine2(theta_i, &c1sq), sonine2(theta_j, &c2sq));
    let (ti3, tj3) = (sonine3(theta_i, &c1sq), sonine3(theta_j, &c2sq));
    let factor = two.mul(weight);
    psi.map(|q| {
        [
            gauss.of_poly(&q),
            gauss.of_product(&q, &si),
            gauss.of_product(&q, &sj),
            gauss.of_product(&q, &ti3),
            gauss.of_product(&q, &tj3),
        ]
        .map(|x| x.mul(&factor))
    })
}

/// The expansion of both species at temperatures (theta_1, theta_2).
pub fn expansion<T: Field>(p: &ExactParameters<T>, theta: &[T; 2]) -> Result<[SixthExpansion<T>; 2]> {
    p.validate()?;
    check_theta(theta)?;
    Ok([species(p, theta, 0), species(p, theta, 1)])
}

fn species<T: Field>(p: &ExactParameters<T>, theta: &[T; 2], i: usize) -> SixthExpansion<T> {
    let j = 1 - i;
    let d = p.dimension;
    let one = T::one();
    // self pair: theta_j = theta_i, mu_ii = 1/2, and both distributions carry (lambda_i, a3_i)
    let kappa_s = p.alpha[i][i].add(&one).mul(&T::ratio(1, 2));
    let ps = pair_integrals(d, &theta[i], &theta[i], &kappa_s, &p.weight(i, i));
    let kappa_c = p.mu[j][i].mul(&p.alpha[i][j].add(&one));
    let pc = pair_integrals(d, &theta[i], &theta[j], &kappa_c, &p.weight(i, j));
    let build = |s: &[T; GRADES], c: &[T; GRADES], f: &T| LinearExpansion {
        constant: Surd { self_part: s[0].mul(f), cross_part: c[0].mul(f) },
        lambda_self: Surd { self_part: s[1].add(&s[2]).mul(f), cross_part: c[1].mul(f) },
        lambda_other: Surd { self_part: T::zero(), cross_part: c[2].mul(f) },
        a3_self: Surd { self_part: s[3].add(&s[4]).mul(f), cross_part: c[3].mul(f) },
        a3_other: Surd { self_part: T::zero(), cross_part: c[4].mul(f) },
    };
    // zeta_i* = -(2/d) theta_i sum_j int c^2 J*_ij; Sigma_i, Sigma6_i = sum_j int c^4, c^6 J*_ij
    let fz = T::ratio(-2, d as i64).mul(&theta[i]);
    SixthExpansion {
        zeta: build(&ps[0], &pc[0], &fz),
        sigma: build(&ps[1], &pc[1], &one),
        sixth: build(&ps[2], &pc[2], &one),
    }
}
