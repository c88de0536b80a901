//! The number types the kinetics, the Newton solver and the right-hand sides are written over: `f64` and the
//! `num_dual` dual numbers (values, Jacobians and sensitivities from the same lines).

use num_dual::DualNum;

/// A real number or a dual number over `f64`.
pub trait Number: DualNum<Primitive = f64> + Copy {}

impl<T: DualNum<Primitive = f64> + Copy> Number for T {}
