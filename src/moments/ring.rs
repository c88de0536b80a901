//! The arithmetic the closed forms beyond the first Sonine approximation are written in
//! (`nonlinear.rs`, `sonine2.rs`): a commutative ring with exact small rationals. Two kinds of numbers
//! satisfy it: every `num_dual::DualNum<Primitive = f64>` (values and derivatives for Newton and the ODE),
//! and, with feature `exact`, [`Exact`], a `BigRational` (the identity checks against the exact engine,
//! docs/beyond-sonine.md). The formulas are therefore written once and verified on the very lines the
//! solvers run.

use std::ops::{Add, Div, Mul, Neg, Sub};

use num_dual::DualNum;

/// Ring operations by value plus the constants n and n/m.
pub trait Scalar:
    Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// The integer n.
    fn int(n: i64) -> Self;
    /// The fraction n/m (m != 0).
    fn ratio(n: i64, m: i64) -> Self;
    /// self^n, n >= 1.
    fn pow(self, n: u32) -> Self {
        let mut r = self.clone();
        for _ in 1..n {
            r = r * self.clone();
        }
        r
    }
}

impl<D: DualNum<Primitive = f64>> Scalar for D {
    fn int(n: i64) -> Self {
        D::from(n as f64)
    }
    fn ratio(n: i64, m: i64) -> Self {
        D::from(n as f64 / m as f64)
    }
}

/// The inputs of one binary collision (i, j) that the pair integrals depend on: theta_i, theta_j,
/// s = theta_i + theta_j, kappa = mu_ji (1 + alpha_ij), and the dimension d (docs/exact.md, Sec. 2).
#[derive(Debug, Clone, PartialEq)]
pub struct Pair<T> {
    pub ti: T,
    pub tj: T,
    pub s: T,
    pub kappa: T,
    pub d: T,
}

impl<T: Scalar> Pair<T> {
    pub fn new(ti: T, tj: T, kappa: T, dimension: usize) -> Self {
        let s = ti.clone() + tj.clone();
        Pair { ti, tj, s, kappa, d: T::int(dimension as i64) }
    }
}

/// The collision parameters over a [`Scalar`]: weights w_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1}
/// (eq. 17) and kappa_ij = mu_ji (1 + alpha_ij) (self pair: (1 + alpha_ii)/2).
#[derive(Debug, Clone, PartialEq)]
pub struct RingParameters<T> {
    pub dimension: usize,
    pub weight: [[T; 2]; 2],
    pub kappa: [[T; 2]; 2],
}

impl<T: Scalar> RingParameters<T> {
    /// The pair (i, j) at temperatures theta.
    pub fn pair(&self, theta: &[T; 2], i: usize, j: usize) -> Pair<T> {
        Pair::new(theta[i].clone(), theta[j].clone(), self.kappa[i][j].clone(), self.dimension)
    }
}

impl<D: DualNum<Primitive = f64>> RingParameters<D> {
    /// From the model's collision parameters (constants lifted to D).
    pub fn from_collision(p: &crate::model::CollisionParameters) -> Self {
        let w = |i: usize, j: usize| D::from(p.g[i][j] * p.x[j] * p.size_factor[i][j]);
        let k = |i: usize, j: usize| D::from(p.mu[j][i] * (1.0 + p.alpha[i][j]));
        RingParameters {
            dimension: p.dimension,
            weight: [[w(0, 0), w(0, 1)], [w(1, 0), w(1, 1)]],
            kappa: [[k(0, 0), k(0, 1)], [k(1, 0), k(1, 1)]],
        }
    }
}

/// A value common * (self_part sqrt(theta_i/2) + cross_part sqrt(theta_i theta_j/(theta_i + theta_j))),
/// common = pi^{(d-1)/2}/Gamma(d/2): the form of every collision moment of species i (docs/exact.md,
/// Sec. 2), with the i-i collisions in `self_part` and the i-j collisions in `cross_part`.
#[derive(Debug, Clone, PartialEq)]
pub struct Parts<T> {
    pub self_part: T,
    pub cross_part: T,
}

impl<D: DualNum<Primitive = f64>> Parts<D> {
    /// The value at (theta_i, theta_j) with the common prefactor.
    pub fn value(&self, theta_i: D, theta_j: D, prefactor: f64) -> D {
        let root_self = (theta_i.clone() * 0.5).sqrt();
        let root_cross = (theta_i.clone() * theta_j.clone() / (theta_i + theta_j)).sqrt();
        (self.self_part.clone() * root_self + self.cross_part.clone() * root_cross) * prefactor
    }
}

#[cfg(feature = "exact")]
pub use exact::Exact;

#[cfg(feature = "exact")]
mod exact {
    use std::ops::{Add, Div, Mul, Neg, Sub};

    use num_bigint::BigInt;
    use num_rational::BigRational;

    use super::{RingParameters, Scalar};
    use crate::moments::exact::ExactParameters;

    /// An exact rational as a [`Scalar`] (a newtype, so that it cannot collide with the dual numbers).
    #[derive(Debug, Clone, PartialEq)]
    pub struct Exact(pub BigRational);

    macro_rules! op {
        ($tr:ident, $f:ident) => {
            impl $tr for Exact {
                type Output = Exact;
                fn $f(self, o: Exact) -> Exact {
                    Exact(self.0.$f(o.0))
                }
            }
        };
    }
    op!(Add, add);
    op!(Sub, sub);
    op!(Mul, mul);
    op!(Div, div);

    impl Neg for Exact {
        type Output = Exact;
        fn neg(self) -> Exact {
            Exact(-self.0)
        }
    }

    impl Scalar for Exact {
        fn int(n: i64) -> Self {
            Exact(BigRational::from_integer(BigInt::from(n)))
        }
        fn ratio(n: i64, m: i64) -> Self {
            Exact(BigRational::new(BigInt::from(n), BigInt::from(m)))
        }
    }

    impl RingParameters<Exact> {
        /// From the exact engine's parameters (the same weights and kappa as `exact::expansion`).
        pub fn from_exact(p: &ExactParameters<BigRational>) -> Self {
            let one = BigRational::from_integer(BigInt::from(1));
            let w = |i: usize, j: usize| Exact(p.weight(i, j));
            let k = |i: usize, j: usize| {
                if i == j {
                    Exact((&p.alpha[i][i] + &one) / BigRational::from_integer(BigInt::from(2)))
                } else {
                    Exact(&p.mu[j][i] * (&p.alpha[i][j] + &one))
                }
            };
            RingParameters {
                dimension: p.dimension,
                weight: [[w(0, 0), w(0, 1)], [w(1, 0), w(1, 1)]],
                kappa: [[k(0, 0), k(0, 1)], [k(1, 0), k(1, 1)]],
            }
        }
    }
}
