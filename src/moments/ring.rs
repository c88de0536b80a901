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

/// A number type V that can be combined with constants of type T: `f64` constants with dual numbers
/// (the solvers), `Exact` with itself (the identity checks).
pub trait Lift<T>: Scalar + From<T> + Mul<T, Output = Self> + Add<T, Output = Self> {}

impl<T, V: Scalar + From<T> + Mul<T, Output = V> + Add<T, Output = V>> Lift<T> for V {}

/// Largest power of 1/theta_j, 1/t, 1/(1+t) kept in a [`Pair`]'s tables (the pair integrals need <= 4).
const MAX_POWER: usize = 6;

/// The temperatures of one binary collision (i, j): t = theta_i/theta_j and tables of the powers of
/// 1/theta_j, 1/t, 1/(1+t) the homogeneous forms need, computed once per pair and shared by all its integrals.
/// The pair integrals are homogeneous in (theta_i, theta_j), so each is theta_j^h t^{-a} (1+t)^{-b} times a
/// polynomial in t ([`Pair::eval`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Pair<V> {
    pub t: V,
    /// The self pair (theta_j = theta_i, t = 1): polynomials in t reduce to sums of coefficients.
    is_self: bool,
    /// [1/theta_j, 1/t, 1/(1+t)]^k for k = 0..=MAX_POWER.
    powers: [[V; MAX_POWER + 1]; 3],
}

fn power_table<V: Scalar>(x: V) -> [V; MAX_POWER + 1] {
    let mut r: [V; MAX_POWER + 1] = std::array::from_fn(|_| V::int(1));
    for k in 1..=MAX_POWER {
        r[k] = r[k - 1].clone() * x.clone();
    }
    r
}

impl<V: Scalar> Pair<V> {
    /// The i-j pair at (theta_i, theta_j).
    pub fn new(ti: V, tj: V) -> Self {
        let t = ti.clone() / tj.clone();
        let inv_tj = V::int(1) / tj.clone();
        let inv_t = tj.clone() / ti.clone();
        let inv_one_t = tj.clone() / (ti + tj);
        Pair { t, is_self: false, powers: [power_table(inv_tj), power_table(inv_t), power_table(inv_one_t)] }
    }

    /// The i-i pair: theta_j = theta_i, t = 1.
    pub fn self_pair(ti: V) -> Self {
        let inv = V::int(1) / ti;
        Pair {
            t: V::int(1),
            is_self: true,
            powers: [power_table(inv), power_table(V::int(1)), power_table(V::ratio(1, 2))],
        }
    }

    /// theta_j^h t^{-a} (1+t)^{-b} sum_n c[n] t^n (c non-empty; -MAX_POWER <= h <= 0; a, b <= MAX_POWER).
    pub fn eval<T: Scalar>(&self, c: &[T], h: i32, a: u32, b: u32) -> V
    where
        V: Lift<T>,
    {
        debug_assert!(h <= 0 && -h as usize <= MAX_POWER && a as usize <= MAX_POWER && b as usize <= MAX_POWER);
        let [tj, t, one_t] = &self.powers;
        if self.is_self {
            // t = 1: the polynomial is the sum of its coefficients, (1+t)^{-b} = 2^{-b}
            let mut sum = c[0].clone();
            for x in &c[1..] {
                sum = sum + x.clone();
            }
            return tj[(-h) as usize].clone() * (sum * T::ratio(1, 1 << b));
        }
        let n = c.len() - 1;
        let mut acc = V::from(c[n].clone());
        for k in (0..n).rev() {
            acc = acc * self.t.clone() + c[k].clone();
        }
        acc * (tj[(-h) as usize].clone() * t[a as usize].clone() * one_t[b as usize].clone())
    }
}

/// One pair integral in homogeneous form, theta_j^h t^{-a} (1+t)^{-b} sum_n c[n] t^n: the coefficients
/// depend only on kappa_ij and d, so they are computed once per mixture and reused at every temperature.
#[derive(Debug, Clone, PartialEq)]
pub struct PairPoly<T> {
    pub c: Vec<T>,
    pub h: i32,
    pub a: u32,
    pub b: u32,
}

impl<T: Scalar> PairPoly<T> {
    /// The value at the pair's temperatures.
    pub fn eval<V: Lift<T>>(&self, v: &Pair<V>) -> V {
        v.eval(&self.c, self.h, self.a, self.b)
    }
}

/// The collision parameters as constants of type T: weights w_ij = g_ij x_j (sigma_ij/sigma_12)^{d-1}
/// (eq. 17) and kappa_ij = mu_ji (1 + alpha_ij) (self pair: (1 + alpha_ii)/2).
#[derive(Debug, Clone, PartialEq)]
pub struct RingParameters<T> {
    pub dimension: usize,
    pub weight: [[T; 2]; 2],
    pub kappa: [[T; 2]; 2],
}

impl RingParameters<f64> {
    /// From the model's collision parameters.
    pub fn from_collision(p: &crate::mixture::CollisionParameters) -> Self {
        let w = |i: usize, j: usize| p.g[i][j] * p.x[j] * p.size_factor[i][j];
        let k =
            |i: usize, j: usize| if i == j { 0.5 * (1.0 + p.alpha[i][i]) } else { p.mu[j][i] * (1.0 + p.alpha[i][j]) };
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
