//! The paper's printed steady equations, kept to show the difference the audit makes (`proofs/`); the only
//! place where "printed" and "derived" differ. [`Printed`] is the paper's closure with these equations.

use num_dual::DualNum;

use crate::kinetics::{Closure, ClosureMoments, FirstSonineLinear, Frame, Number, Rates};
use crate::kinetics::{first_sonine_steady, first_sonine_time_map};
use crate::mixture::CollisionParameters;

/// Eq. [Lambda1=0] as printed: 2 omega* xi*^{1/3}/M_i^beta - xi*/M_i^{lambda-1} + chi_i zeta_i*, the
/// drag term without the factor chi_i of eq. (18) [eq:18].
pub fn energy_rate<D: DualNum<Primitive = f64> + Copy>(r: &Rates<D>, i: usize) -> D {
    r.drag[i] * 2.0 - r.noise[i] + r.chi[i] * r.moments.zeta[i]
}

/// Eq. [lambda1] (and eq. [lambda2] by 1 <-> 2) as printed, as a residual:
/// (zeta_i0/2 + q Sigma_ii) lambda_i + q Sigma_ij lambda_j - 2 gamma*/M_i^beta + q Sigma_i0, q = 2 theta_i^2/(d(d+2)).
pub fn steady_cumulant<D: DualNum<Primitive = f64> + Copy>(r: &Rates<D>, i: usize) -> D {
    let j = 1 - i;
    let dd = r.dimension as f64 * (r.dimension as f64 + 2.0);
    let q = r.theta[i] * r.theta[i] * (2.0 / dd);
    let s = &r.moments.coefficients.species[i];
    (s.zeta0 * 0.5 + q * s.sigma_self) * r.lambda[i] + q * s.sigma_other * r.lambda[j] - r.drag[i] * 2.0 + q * s.sigma0
}

/// The paper's closure (first Sonine, linear in λ) with the printed steady equations [`energy_rate`],
/// [`steady_cumulant`] in place of the derived ones when driven; the HCS equations are the derived ones. The
/// printed equations are steady only: the time map is that of [`FirstSonineLinear`], and the transient does
/// not offer this closure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Printed;

impl Closure for Printed {
    fn sonine_unknowns(&self) -> usize {
        FirstSonineLinear.sonine_unknowns()
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        FirstSonineLinear.moments(p, theta, sonine)
    }

    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        first_sonine_time_map(self, k, y, dy)
    }

    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        first_sonine_steady(self, k, (ln_tau, sonine, ln_xi), |r, i| (energy_rate(r, i), steady_cumulant(r, i)), f)
    }
}
