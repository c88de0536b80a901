//! The scalar fields the exact engine runs over: `BigRational` (exact) and `f64` (the same formulas,
//! rounded). Only the four field operations are used, so the f64 evaluation has no truncation error.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};

/// A field: the engine needs nothing else (no square roots, no transcendental functions).
pub trait Field: Clone + std::fmt::Debug + PartialEq {
    fn zero() -> Self;
    fn one() -> Self;
    /// The integer n.
    fn int(n: i64) -> Self;
    /// The fraction n / d (d != 0).
    fn ratio(n: i64, d: i64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    /// Division; callers guarantee o != 0.
    fn div(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    fn is_zero(&self) -> bool;
    /// Whether the value is strictly positive.
    fn is_positive(&self) -> bool;
    /// Nearest f64 (for reports and the square roots of the f64 API).
    fn to_f64(&self) -> f64;
    /// self^n for n >= 0.
    fn powi(&self, n: u32) -> Self {
        let mut r = Self::one();
        for _ in 0..n {
            r = r.mul(self);
        }
        r
    }
}

impl Field for f64 {
    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn int(n: i64) -> Self {
        n as f64
    }
    fn ratio(n: i64, d: i64) -> Self {
        n as f64 / d as f64
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn neg(&self) -> Self {
        -self
    }
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    fn is_positive(&self) -> bool {
        *self > 0.0
    }
    fn to_f64(&self) -> f64 {
        *self
    }
}

impl Field for BigRational {
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        One::one()
    }
    fn int(n: i64) -> Self {
        BigRational::from_integer(BigInt::from(n))
    }
    fn ratio(n: i64, d: i64) -> Self {
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn neg(&self) -> Self {
        -self
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn is_positive(&self) -> bool {
        *self > Zero::zero()
    }
    fn to_f64(&self) -> f64 {
        ToPrimitive::to_f64(self).unwrap_or(f64::NAN)
    }
}

/// An f64 with a running bound on its accumulated rounding error (first-order running error analysis,
/// Higham, *Accuracy and Stability of Numerical Algorithms*, Sec. 3.3): running the engine over
/// `Bounded` gives the same values as over `f64` together with a rigorous-to-first-order bound on
/// |computed − exact| that includes the cancellation in the Gaussian-moment sums. Used by the tests to
/// justify the f64 tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounded {
    pub value: f64,
    /// Bound on |value − exact value of the same formula on exact inputs|.
    pub error: f64,
}

/// Unit roundoff of f64, with a safety factor 2 for the rounding of the bound itself.
const U: f64 = f64::EPSILON;

impl Bounded {
    /// An input known exactly (e.g. an exactly representable parameter).
    pub fn exact(value: f64) -> Self {
        Bounded { value, error: 0.0 }
    }

    fn rounded(value: f64, error: f64) -> Self {
        Bounded { value, error: error + U * value.abs() }
    }
}

impl Field for Bounded {
    fn zero() -> Self {
        Bounded::exact(0.0)
    }
    fn one() -> Self {
        Bounded::exact(1.0)
    }
    fn int(n: i64) -> Self {
        Bounded::exact(n as f64)
    }
    fn ratio(n: i64, d: i64) -> Self {
        Bounded::rounded(n as f64 / d as f64, 0.0)
    }
    fn add(&self, o: &Self) -> Self {
        Bounded::rounded(self.value + o.value, self.error + o.error)
    }
    fn sub(&self, o: &Self) -> Self {
        Bounded::rounded(self.value - o.value, self.error + o.error)
    }
    fn mul(&self, o: &Self) -> Self {
        let e = self.value.abs() * o.error + o.value.abs() * self.error + self.error * o.error;
        Bounded::rounded(self.value * o.value, e)
    }
    fn div(&self, o: &Self) -> Self {
        let q = self.value / o.value;
        let denom = o.value.abs() - o.error;
        let e = if denom > 0.0 { (self.error + q.abs() * o.error) / denom } else { f64::INFINITY };
        Bounded::rounded(q, e)
    }
    fn neg(&self) -> Self {
        Bounded { value: -self.value, error: self.error }
    }
    fn is_zero(&self) -> bool {
        self.value == 0.0 && self.error == 0.0
    }
    fn is_positive(&self) -> bool {
        self.value > 0.0
    }
    fn to_f64(&self) -> f64 {
        self.value
    }
}
