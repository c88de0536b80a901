//! Exact evaluation of the collision moments zeta_i* (eq. zetaired) and Sigma_i (eq. 29) in the first
//! Sonine approximation (eq. 23), independent of Appendix A. Derivation: `docs/exact.md`.
//!
//! For one pair (i, j), with c1 = R + a g, c2 = R - b g, a = theta_j/(theta_i+theta_j),
//! b = theta_i/(theta_i+theta_j) and sigma = e1 (rotational symmetry), the weak form of J*_ij (eq. 17) is
//!
//! int psi J*_ij = [pi^{(d-1)/2}/Gamma(d/2)] * 2 w_ij sqrt(B) * < Theta(g1) g1 P_i P_j [psi(c1'') - psi(c1)] >,
//!
//! with w_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1}, B = theta_i theta_j/(theta_i+theta_j), and <.> a
//! Gaussian moment functional whose values are rational functions of A = theta_i + theta_j, B and d.
//! The only irrational numbers are therefore the common factor pi^{(d-1)/2}/Gamma(d/2) and one square
//! root per pair: sqrt(theta_i/2) for the self pair (theta_j = theta_i), sqrt(B_12) for the cross pair.
//! Every result is carried as a [`Surd`]: two field elements multiplying these two roots. Over
//! `BigRational` it is exact; over `f64` the same sequence of field operations is merely rounded.

pub mod appendix;
pub mod field;
mod kinematics;
mod poly;
pub mod series;
pub mod sixth;

pub use field::{Bounded, Field};
use kinematics::{Kinematics, kinematics};
use poly::{GaussianMoments, Poly};

use super::{Coefficients, Moments, SpeciesCoefficients};
use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;
use crate::state_point::StatePoint;

/// A value common * (self_part * sqrt(theta_i / 2) + cross_part * sqrt(theta_i theta_j / (theta_i + theta_j))),
/// common = pi^{(d-1)/2} / Gamma(d/2), for species i (j the other species).
#[derive(Debug, Clone, PartialEq)]
pub struct Surd<T> {
    /// Coefficient of sqrt(theta_i / 2): the i-i collisions.
    pub self_part: T,
    /// Coefficient of sqrt(theta_i theta_j / (theta_i + theta_j)): the i-j collisions.
    pub cross_part: T,
}

impl<T: Field> Surd<T> {
    pub fn zero() -> Self {
        Surd { self_part: T::zero(), cross_part: T::zero() }
    }

    pub fn is_zero(&self) -> bool {
        self.self_part.is_zero() && self.cross_part.is_zero()
    }

    /// The value in floating point, given theta_i, theta_j and the common prefactor.
    pub fn value(&self, theta_i: f64, theta_j: f64, prefactor: f64) -> f64 {
        let root_self = (theta_i / 2.0).sqrt();
        let root_cross = (theta_i * theta_j / (theta_i + theta_j)).sqrt();
        prefactor * (self.self_part.to_f64() * root_self + self.cross_part.to_f64() * root_cross)
    }
}

/// The full Sonine-expanded polynomial in (lambda_i, lambda_j) of one moment of species i. The exact
/// moment with the distributions (eq. 23) is exactly this quadratic; the paper keeps the first three terms
/// (eqs. 31, 31.1) and drops the last three. `lambda_other_sq` is identically zero (lambda_j enters only
/// through phi_j in J*_ij, linearly); it is kept to make that visible.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactExpansion<T> {
    pub constant: Surd<T>,
    pub lambda_self: Surd<T>,
    pub lambda_other: Surd<T>,
    pub lambda_self_sq: Surd<T>,
    pub lambda_self_other: Surd<T>,
    pub lambda_other_sq: Surd<T>,
}

impl<T: Field> ExactExpansion<T> {
    fn zero() -> Self {
        ExactExpansion {
            constant: Surd::zero(),
            lambda_self: Surd::zero(),
            lambda_other: Surd::zero(),
            lambda_self_sq: Surd::zero(),
            lambda_self_other: Surd::zero(),
            lambda_other_sq: Surd::zero(),
        }
    }

    /// The six terms in the order constant, l_i, l_j, l_i^2, l_i l_j, l_j^2.
    pub fn terms(&self) -> [&Surd<T>; 6] {
        [
            &self.constant,
            &self.lambda_self,
            &self.lambda_other,
            &self.lambda_self_sq,
            &self.lambda_self_other,
            &self.lambda_other_sq,
        ]
    }
}

/// zeta_i* and Sigma_i of one species.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeciesExpansion<T> {
    pub zeta: ExactExpansion<T>,
    pub sigma: ExactExpansion<T>,
}

/// Inputs of the exact engine, over a field. Same meaning as [`CollisionParameters`], with the masses
/// entering only through mu_ij = m_i/(m_i+m_j) (so mu_12 + mu_21 = 1 is the caller's business: the
/// engine treats mu_12 and mu_21 as independent, which the audit exploits).
#[derive(Debug, Clone, PartialEq)]
pub struct ExactParameters<T> {
    pub dimension: usize,
    pub x: [T; 2],
    /// mu[i][j] = m_i / (m_i + m_j).
    pub mu: [[T; 2]; 2],
    pub g: [[T; 2]; 2],
    /// (sigma_ij / sigma_12)^{d-1}.
    pub size_factor: [[T; 2]; 2],
    pub alpha: [[T; 2]; 2],
}

impl<T: Field> ExactParameters<T> {
    /// Check the ranges the integrals need (d >= 2; weights may be any field elements).
    pub fn validate(&self) -> Result<()> {
        if self.dimension < 2 {
            return Err(Error::field("dimension", format!("must be at least 2, got {}", self.dimension)));
        }
        Ok(())
    }

    /// w_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1}, the weight of J*_ij (eq. 17).
    pub fn weight(&self, i: usize, j: usize) -> T {
        self.g[i][j].mul(&self.x[j]).mul(&self.size_factor[i][j])
    }
}

impl ExactParameters<f64> {
    /// From the model's collision parameters.
    pub fn from_collision(p: &CollisionParameters) -> Self {
        ExactParameters { dimension: p.dimension, x: p.x, mu: p.mu, g: p.g, size_factor: p.size_factor, alpha: p.alpha }
    }
}

/// The four lambda-gradings of int psi J*_ij for psi = c^2 and psi = c^4, as coefficients of
/// common * sqrt(B_ij): [1, lambda_i, lambda_j, lambda_i lambda_j].
#[derive(Debug, Clone)]
pub struct PairIntegrals<T> {
    pub c2: [T; 4],
    pub c4: [T; 4],
}

/// int psi J*_ij for psi = c^2, c^4 (divided by common * sqrt(B)), for temperatures theta_i, theta_j,
/// kappa = mu_ji (1 + alpha_ij) and weight w_ij (docs/exact.md, Sec. 3).
pub fn pair_integrals<T: Field>(d: usize, theta_i: &T, theta_j: &T, kappa: &T, weight: &T) -> PairIntegrals<T> {
    pair_integrals_selected(d, theta_i, theta_j, kappa, weight, &Want::ALL)
}

/// Which pair integrals to compute (the others are returned as zero): psi = c^2, psi = c^4, and the
/// gradings [1, lambda_i, lambda_j, lambda_i lambda_j].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Want {
    pub c2: bool,
    pub c4: bool,
    pub grades: [bool; 4],
}

impl Want {
    pub const ALL: Want = Want { c2: true, c4: true, grades: [true; 4] };
}

/// [`pair_integrals`] restricted to the integrals in `want` (the audit checks compute only what they use).
pub fn pair_integrals_selected<T: Field>(
    d: usize,
    theta_i: &T,
    theta_j: &T,
    kappa: &T,
    weight: &T,
    want: &Want,
) -> PairIntegrals<T> {
    let s = theta_i.add(theta_j);
    let a = theta_j.div(&s);
    let b = theta_i.div(&s);
    let big_a = s.clone();
    let big_b = theta_i.mul(theta_j).div(&s);
    let gauss = GaussianMoments::new(d, &big_a, &big_b);
    let Kinematics { c1sq, c2sq, delta } = kinematics(&a, &b, kappa);
    let two = T::int(2);
    let q2 = delta.clone();
    let q4 = c1sq.mul(&delta).scale(&two).add(&delta.mul(&delta));
    // (1/4) S(theta c^2), S(y) = y^2 - (d+2) y + d(d+2)/4  (eq. 23)
    let dd = T::int(d as i64);
    let sonine = |theta: &T, csq: &Poly<T>| {
        let quarter = T::ratio(1, 4);
        csq.mul(csq)
            .scale(&theta.mul(theta).mul(&quarter))
            .add(&csq.scale(&dd.add(&two).mul(theta).mul(&quarter).neg()))
            .add(&Poly::constant(dd.mul(&dd.add(&two)).mul(&T::ratio(1, 16))))
    };
    let si = sonine(theta_i, &c1sq);
    let sj = sonine(theta_j, &c2sq);
    let factor = two.mul(weight);
    let zeros = || [T::zero(), T::zero(), T::zero(), T::zero()];
    let grade = |q: &Poly<T>, g: &[bool; 4]| {
        let qsi = if g[1] || g[3] { q.mul(&si) } else { Poly { terms: Vec::new() } };
        [
            if g[0] { gauss.of_poly(q).mul(&factor) } else { T::zero() },
            if g[1] { gauss.of_poly(&qsi).mul(&factor) } else { T::zero() },
            if g[2] { gauss.of_product(q, &sj).mul(&factor) } else { T::zero() },
            if g[3] { gauss.of_product(&qsi, &sj).mul(&factor) } else { T::zero() },
        ]
    };
    let c2 = if want.c2 { grade(&q2, &want.grades) } else { zeros() };
    let c4 = if want.c4 { grade(&q4, &want.grades) } else { zeros() };
    PairIntegrals { c2, c4 }
}

/// The exact Sonine expansion of zeta_i* and Sigma_i for both species at temperatures (theta_1, theta_2).
pub fn expansion<T: Field>(p: &ExactParameters<T>, theta: &[T; 2]) -> Result<[SpeciesExpansion<T>; 2]> {
    p.validate()?;
    check_theta(theta)?;
    Ok([species_expansion(p, theta, 0, &Want::ALL), species_expansion(p, theta, 1, &Want::ALL)])
}

fn check_theta<T: Field>(theta: &[T; 2]) -> Result<()> {
    for (k, t) in theta.iter().enumerate() {
        if !t.is_positive() {
            return Err(Error::field(
                format!("theta_{}", k + 1),
                format!("must be positive (theta_i = M_i/chi_i), got {}", t.to_f64()),
            ));
        }
    }
    Ok(())
}

/// The expansion of species i alone, computing only the pair integrals in `want` (others are zero).
pub fn species_expansion_selected<T: Field>(
    p: &ExactParameters<T>,
    theta: &[T; 2],
    i: usize,
    want: &Want,
) -> Result<SpeciesExpansion<T>> {
    p.validate()?;
    check_theta(theta)?;
    if i > 1 {
        return Err(Error::field("species", format!("a binary mixture has species 0 and 1, got {i}")));
    }
    Ok(species_expansion(p, theta, i, want))
}

fn species_expansion<T: Field>(p: &ExactParameters<T>, theta: &[T; 2], i: usize, want: &Want) -> SpeciesExpansion<T> {
    let j = 1 - i;
    let d = p.dimension;
    let one = T::one();
    // self pair: mu_ii = 1/2, theta_j = theta_i, lambda_j = lambda_i
    let kappa_s = p.alpha[i][i].add(&one).mul(&T::ratio(1, 2));
    // the self pair's lambda_i coefficient needs both single gradings, lambda_i^2 the double one
    let mut want_s = *want;
    if want.grades[1] || want.grades[2] {
        want_s.grades[1] = true;
        want_s.grades[2] = true;
    }
    let ps = pair_integrals_selected(d, &theta[i], &theta[i], &kappa_s, &p.weight(i, i), &want_s);
    let kappa_c = p.mu[j][i].mul(&p.alpha[i][j].add(&one));
    let pc = pair_integrals_selected(d, &theta[i], &theta[j], &kappa_c, &p.weight(i, j), want);
    let build = |s: &[T; 4], c: &[T; 4], f: &T| {
        let mut e = ExactExpansion::zero();
        e.constant = Surd { self_part: s[0].mul(f), cross_part: c[0].mul(f) };
        e.lambda_self = Surd { self_part: s[1].add(&s[2]).mul(f), cross_part: c[1].mul(f) };
        e.lambda_other = Surd { self_part: T::zero(), cross_part: c[2].mul(f) };
        e.lambda_self_sq = Surd { self_part: s[3].mul(f), cross_part: T::zero() };
        e.lambda_self_other = Surd { self_part: T::zero(), cross_part: c[3].mul(f) };
        e
    };
    // zeta_i* = -(2/d) theta_i sum_j int c^2 J*_ij (eq. zetaired); Sigma_i = sum_j int c^4 J*_ij (eq. 29)
    let fz = T::ratio(-2, d as i64).mul(&theta[i]);
    SpeciesExpansion { zeta: build(&ps.c2, &pc.c2, &fz), sigma: build(&ps.c4, &pc.c4, &one) }
}

/// The f64 exact expansion at temperature ratio chi_1 (chi_2 from x1 chi1 + x2 chi2 = 1).
pub fn expansion_f64(p: &CollisionParameters, chi1: f64) -> Result<[SpeciesExpansion<f64>; 2]> {
    let theta = StatePoint::new(p, chi1, [0.0; 2])?.theta();
    expansion(&ExactParameters::from_collision(p), &theta)
}

/// The twelve coefficients of eqs. (31), (31.1) from the exact engine, or an error for chi_1 outside
/// (0, 1/x1).
pub fn try_coefficients(p: &CollisionParameters, chi1: f64) -> Result<Coefficients<f64>> {
    coefficients_at(p, &StatePoint::new(p, chi1, [0.0; 2])?)
}

/// The twelve coefficients of eqs. (31), (31.1) from the exact engine at a validated state point (they do not
/// depend on its lambda).
pub fn coefficients_at(p: &CollisionParameters, state: &StatePoint) -> Result<Coefficients<f64>> {
    let theta = state.theta();
    let ep = ExactParameters::from_collision(p);
    // the linear coefficients need no lambda_i lambda_j grading
    let want = Want { c2: true, c4: true, grades: [true, true, true, false] };
    let e = [species_expansion_selected(&ep, &theta, 0, &want)?, species_expansion_selected(&ep, &theta, 1, &want)?];
    let mut species = [SpeciesCoefficients::default(); 2];
    for i in 0..2 {
        let (ti, tj) = (theta[i], theta[1 - i]);
        let v = |s: &Surd<f64>| s.value(ti, tj, p.prefactor);
        let (z, s) = (&e[i].zeta, &e[i].sigma);
        species[i] = SpeciesCoefficients {
            zeta0: v(&z.constant),
            zeta_self: v(&z.lambda_self),
            zeta_other: v(&z.lambda_other),
            sigma0: v(&s.constant),
            sigma_self: v(&s.lambda_self),
            sigma_other: v(&s.lambda_other),
        };
    }
    Ok(Coefficients { species })
}

/// The twelve coefficients of eqs. (31), (31.1) (zeta_i0, zeta_ii, zeta_ij, Sigma_i0, Sigma_ii, Sigma_ij)
/// from the exact engine in floating point. For chi_1 outside (0, 1/x1) every value is NaN; use
/// [`try_coefficients`] for a typed error.
pub fn coefficients(p: &CollisionParameters, chi1: f64) -> Coefficients<f64> {
    try_coefficients(p, chi1).unwrap_or_else(|_| Coefficients::from_values([f64::NAN; 12]))
}

/// The full (not linearised) zeta_i*, Sigma_i with the Sonine distributions (eq. 23) at (chi_1, lambda),
/// including the lambda_i^2 and lambda_i lambda_j terms the paper drops.
pub fn try_moments(p: &CollisionParameters, chi1: f64, lambda: [f64; 2]) -> Result<Moments> {
    moments_at(p, &StatePoint::new(p, chi1, lambda)?)
}

/// [`try_moments`] at a validated state point.
pub fn moments_at(p: &CollisionParameters, state: &StatePoint) -> Result<Moments> {
    let (theta, lambda) = (state.theta(), state.lambda());
    let e = expansion(&ExactParameters::from_collision(p), &theta)?;
    let mut zeta = [0.0; 2];
    let mut sigma = [0.0; 2];
    for i in 0..2 {
        let (ti, tj) = (theta[i], theta[1 - i]);
        let (li, lj) = (lambda[i], lambda[1 - i]);
        let powers = [1.0, li, lj, li * li, li * lj, lj * lj];
        let eval = |x: &ExactExpansion<f64>| {
            x.terms().iter().zip(powers).map(|(s, pw)| pw * s.value(ti, tj, p.prefactor)).sum::<f64>()
        };
        zeta[i] = eval(&e[i].zeta);
        sigma[i] = eval(&e[i].sigma);
    }
    Ok(Moments { zeta, sigma })
}

/// [`try_moments`] with NaN for invalid input.
pub fn moments(p: &CollisionParameters, chi1: f64, lambda: [f64; 2]) -> Moments {
    try_moments(p, chi1, lambda).unwrap_or(Moments { zeta: [f64::NAN; 2], sigma: [f64::NAN; 2] })
}

/// Deterministic random rational parameter points for the identity checks (Schwartz-Zippel sampling,
/// docs/exact.md Sec. 5): every coordinate is n / 2^e with n uniform in a range of 2^30 integers.
pub mod sample {
    use num_bigint::BigInt;
    use num_rational::BigRational;

    use super::ExactParameters;

    /// SplitMix64: a small, fixed, platform-independent generator (no dependency on `rand`).
    #[derive(Debug, Clone)]
    pub struct SplitMix(pub u64);

    impl SplitMix {
        pub fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }

        /// n / 2^shift with n uniform in [1, 2^30]: a sample set S of 2^30 distinct rationals.
        pub fn dyadic(&mut self, shift: u32) -> BigRational {
            let n = (self.next_u64() >> 34) + 1; // 1..=2^30
            BigRational::new(BigInt::from(n), BigInt::from(1u64) << shift)
        }
    }

    /// Size of the sample set of each coordinate.
    pub const SAMPLE_SET_SIZE: u64 = 1 << 30;

    /// A random point: theta_i in (0, 2^10], alpha_ij, mu_21, x_1 in (0, 1] (mu_12 = 1 - mu_21,
    /// x_2 = 1 - x_1), g_ij and size factors in (0, 2^10].
    pub fn point(rng: &mut SplitMix, d: usize) -> (ExactParameters<BigRational>, [BigRational; 2]) {
        let one = BigRational::from_integer(BigInt::from(1));
        let theta = [rng.dyadic(20), rng.dyadic(20)];
        let a11 = rng.dyadic(30);
        let a12 = rng.dyadic(30);
        let a22 = rng.dyadic(30);
        let mu21 = rng.dyadic(30);
        let x1 = rng.dyadic(30);
        let (g11, g12, g22) = (rng.dyadic(20), rng.dyadic(20), rng.dyadic(20));
        let g = [[g11, g12.clone()], [g12, g22]];
        let sf = [[rng.dyadic(20), one.clone()], [one.clone(), rng.dyadic(20)]];
        let p = ExactParameters {
            dimension: d,
            x: [x1.clone(), &one - &x1],
            mu: [[one.clone() / BigInt::from(2), &one - &mu21], [mu21, one.clone() / BigInt::from(2)]],
            g,
            size_factor: sf,
            alpha: [[a11, a12.clone()], [a12, a22]],
        };
        (p, theta)
    }
}
