//! The state point (χ_1, λ_1, λ_2) at which the collision moments are evaluated, validated once.
//!
//! χ_i = T_i/T are the temperature ratios, tied by x_1 χ_1 + x_2 χ_2 = 1 (eq. [temp]); λ_i are the
//! fourth cumulants of the first-Sonine distributions (eq. [eq:26]); θ_i = M_i/χ_i are the reduced
//! inverse temperatures that enter the Appendix (eqs. [a11]-[a19]) and every collision integral. A [`StatePoint`]
//! exists only with χ_1 ∈ (0, 1/x_1), finite λ and finite positive θ, so the moment sources
//! (`moments::source`) need no checks of their own. Errors name the field: `chi1`, `lambda1`,
//! `lambda2` (or `theta1`, `theta2` for [`StatePoint::from_theta`]); the CLI maps them to its flags.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::mixture::CollisionParameters;

/// A validated state point: χ_1, χ_2, λ_1, λ_2 and θ_i = M_i/χ_i.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StatePoint {
    chi: [f64; 2],
    lambda: [f64; 2],
    theta: [f64; 2],
}

impl StatePoint {
    /// The state at temperature ratio χ_1 (χ_2 from x_1 χ_1 + x_2 χ_2 = 1, eq. [temp]) and cumulants λ.
    pub fn new(p: &CollisionParameters, chi1: f64, lambda: [f64; 2]) -> Result<StatePoint> {
        let upper = 1.0 / p.x[0];
        if !(chi1.is_finite() && chi1 > 0.0 && chi1 < upper) {
            return Err(Error::field("chi1", format!("must be finite and in (0, 1/x1) = (0, {upper}), got {chi1}")));
        }
        check_lambda(lambda)?;
        let chi = [chi1, p.chi2(chi1)];
        let theta = [p.big_m[0] / chi[0], p.big_m[1] / chi[1]];
        if !(theta[0].is_finite() && theta[1].is_finite() && theta[0] > 0.0 && theta[1] > 0.0) {
            return Err(Error::field("chi1", format!("gives non-finite theta_i = M_i/chi_i = {theta:?}")));
        }
        Ok(StatePoint { chi, lambda, theta })
    }

    /// The state at given (θ_1, θ_2), for stiff ratios θ_1/θ_2 given directly; χ_i = M_i/θ_i then need not
    /// satisfy x_1 χ_1 + x_2 χ_2 = 1 (the collision integrals depend on θ only).
    pub fn from_theta(p: &CollisionParameters, theta: [f64; 2], lambda: [f64; 2]) -> Result<StatePoint> {
        for (k, t) in theta.iter().enumerate() {
            if !(t.is_finite() && *t > 0.0) {
                return Err(Error::field(format!("theta{}", k + 1), format!("must be finite and positive, got {t}")));
            }
        }
        check_lambda(lambda)?;
        Ok(StatePoint { chi: [p.big_m[0] / theta[0], p.big_m[1] / theta[1]], lambda, theta })
    }

    /// (χ_1, χ_2).
    pub fn chi(&self) -> [f64; 2] {
        self.chi
    }

    /// (λ_1, λ_2).
    pub fn lambda(&self) -> [f64; 2] {
        self.lambda
    }

    /// (θ_1, θ_2) = (M_1/χ_1, M_2/χ_2).
    pub fn theta(&self) -> [f64; 2] {
        self.theta
    }
}

fn check_lambda(lambda: [f64; 2]) -> Result<()> {
    for (k, l) in lambda.iter().enumerate() {
        if !l.is_finite() {
            return Err(Error::field(format!("lambda{}", k + 1), format!("must be finite, got {l}")));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    fn parameters() -> CollisionParameters {
        Scene::default_scene().to_model().unwrap().collision_parameters()
    }

    fn field(r: Result<StatePoint>) -> String {
        match r {
            Err(Error::InvalidField { field, .. }) => field,
            other => panic!("expected a field error, got {other:?}"),
        }
    }

    #[test]
    fn carries_theta_and_the_second_temperature_ratio() {
        let p = parameters();
        let s = StatePoint::new(&p, 0.9, [0.1, -0.05]).unwrap();
        assert_eq!(s.chi()[1], (1.0 - p.x[0] * 0.9) / p.x[1]);
        assert_eq!(s.theta(), [p.big_m[0] / 0.9, p.big_m[1] / s.chi()[1]]);
        assert_eq!(s.lambda(), [0.1, -0.05]);
        let t = StatePoint::from_theta(&p, s.theta(), s.lambda()).unwrap();
        assert!((t.chi()[0] - 0.9).abs() < 1e-15 && (t.chi()[1] - s.chi()[1]).abs() < 1e-15);
    }

    #[test]
    fn errors_name_the_field() {
        let p = parameters();
        let upper = 1.0 / p.x[0];
        for chi1 in [0.0, -1.0, upper, 2.0 * upper, f64::NAN, f64::INFINITY] {
            assert_eq!(field(StatePoint::new(&p, chi1, [0.0, 0.0])), "chi1", "chi1 = {chi1}");
        }
        assert_eq!(field(StatePoint::new(&p, 1.0, [f64::NAN, 0.0])), "lambda1");
        assert_eq!(field(StatePoint::new(&p, 1.0, [0.0, f64::NEG_INFINITY])), "lambda2");
        assert_eq!(field(StatePoint::from_theta(&p, [0.0, 1.0], [0.0, 0.0])), "theta1");
        assert_eq!(field(StatePoint::from_theta(&p, [1.0, f64::NAN], [0.0, 0.0])), "theta2");
        assert_eq!(field(StatePoint::from_theta(&p, [1.0, 1.0], [0.0, f64::NAN])), "lambda2");
    }
}
