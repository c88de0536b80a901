//! Double-double arithmetic (an unevaluated sum hi + lo of two f64, about 106 bits; Dekker 1971, Bailey's
//! QD): the number type the Sonine-series tables (`pair_tables.rs`) are built in, so that the cancellation in
//! their alternating sums costs digits of a 106-bit number, not of the f64 the solvers read
//! (docs/beyond-sonine.md, Sec. 11, measures the result against the exact tables).

use std::ops::{Add, Div, Mul, Neg, Sub};

use super::ring::Scalar;

/// hi + lo with |lo| <= ulp(hi)/2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DoubleDouble {
    pub hi: f64,
    pub lo: f64,
}

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let v = s - a;
    (s, (a - (s - v)) + (b - v))
}

fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

impl DoubleDouble {
    pub fn new(x: f64) -> Self {
        DoubleDouble { hi: x, lo: 0.0 }
    }

    /// The nearest f64.
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

impl Add for DoubleDouble {
    type Output = DoubleDouble;
    fn add(self, o: DoubleDouble) -> DoubleDouble {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        DoubleDouble { hi, lo }
    }
}

impl Neg for DoubleDouble {
    type Output = DoubleDouble;
    fn neg(self) -> DoubleDouble {
        DoubleDouble { hi: -self.hi, lo: -self.lo }
    }
}

impl Sub for DoubleDouble {
    type Output = DoubleDouble;
    fn sub(self, o: DoubleDouble) -> DoubleDouble {
        self + (-o)
    }
}

impl Mul for DoubleDouble {
    type Output = DoubleDouble;
    fn mul(self, o: DoubleDouble) -> DoubleDouble {
        let p = self.hi * o.hi;
        let e = self.hi.mul_add(o.hi, -p);
        let (hi, lo) = quick_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi));
        DoubleDouble { hi, lo }
    }
}

impl Div for DoubleDouble {
    type Output = DoubleDouble;
    fn div(self, o: DoubleDouble) -> DoubleDouble {
        let q1 = self.hi / o.hi;
        let r = self - o * DoubleDouble::new(q1);
        let q2 = r.hi / o.hi;
        let r = r - o * DoubleDouble::new(q2);
        let q3 = r.hi / o.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        DoubleDouble { hi, lo } + DoubleDouble::new(q3)
    }
}

impl Scalar for DoubleDouble {
    fn int(n: i64) -> Self {
        // exact for |n| < 2^106
        let hi = n as f64;
        DoubleDouble { hi, lo: (n - hi as i64) as f64 }
    }
    fn ratio(n: i64, m: i64) -> Self {
        DoubleDouble::int(n) / DoubleDouble::int(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_third_to_double_double_precision() {
        let third = DoubleDouble::ratio(1, 3);
        let back = third * DoubleDouble::int(3) - DoubleDouble::int(1);
        assert!(back.to_f64().abs() < 1e-31, "{back:?}");
        // (1 + 2^-60) - 1 is lost in f64, kept here
        let tiny = DoubleDouble::ratio(1, 1 << 60);
        let x = (DoubleDouble::int(1) + tiny) - DoubleDouble::int(1);
        assert_eq!(x.to_f64(), 2f64.powi(-60));
    }
}
