//! One interface for every source of the collision moments ζ_i* (eq. (17) [zetaired]) and Σ_i
//! (eq. [eq:29]) and of the twelve Appendix coefficients (eqs. [eq:31], [eq:31.1]): the closed forms of
//! Appendix A ([`Closed`]), Monte Carlo ([`MonteCarlo`]) and randomised quasi-Monte Carlo ([`Qmc`])
//! quadrature, and the exact engine ([`Exact`]). Each evaluates at a validated [`StatePoint`] and returns
//! one [`MomentEstimate`] whose numbers are [`Estimate`]s with one standard error
//! ([`Estimate::exact`], error 0, for the closed forms and the exact engine).
//!
//! To add a method: implement [`MomentSource`] for its settings type; `enskog moments --method` and the
//! report layer need nothing else.

use serde::Serialize;

use super::{Coefficients, SpeciesCoefficients, closed};
use crate::error::Result;
use crate::mixture::CollisionParameters;
use crate::state_point::StatePoint;
use crate::stats::Estimate;

/// The collision moments at one state point, from any source.
#[derive(Debug, Clone, Serialize)]
pub struct MomentEstimate {
    /// "closed", "mc", "qmc" or "exact".
    pub method: &'static str,
    pub state: StatePoint,
    /// The twelve Appendix coefficients (linear in λ).
    pub coefficients: Coefficients<Estimate>,
    /// ζ_i* at the state's λ.
    pub zeta: [Estimate; 2],
    /// Σ_i at the state's λ.
    pub sigma: [Estimate; 2],
    /// True when ζ_i*, Σ_i are the Appendix's linearised values (eqs. [eq:31], [eq:31.1]); false for the full
    /// first-Sonine moments (eq. [eq:23]), with the λ_iλ_j terms the Appendix drops.
    pub linearised: bool,
    /// What was computed and how (one line for reports).
    pub description: String,
    /// Error bars that cannot be trusted, by name (empty when all diagnostics pass).
    pub warnings: Vec<String>,
}

impl MomentEstimate {
    /// The twelve coefficients with their names, in the order of [`super::COEFFICIENT_NAMES`].
    pub fn named_coefficients(&self) -> Vec<(&'static str, Estimate)> {
        super::COEFFICIENT_NAMES.iter().copied().zip(self.coefficients.values()).collect()
    }
}

/// A source of collision moments.
pub trait MomentSource {
    /// The moments and coefficients at `state`.
    fn estimate(&self, p: &CollisionParameters, state: &StatePoint) -> Result<MomentEstimate>;
}

/// Coefficients without error (closed forms, exact engine).
fn exact_coefficients(c: &Coefficients<f64>) -> Coefficients<Estimate> {
    let s = |c: &SpeciesCoefficients<f64>| SpeciesCoefficients {
        zeta0: Estimate::exact(c.zeta0),
        zeta_self: Estimate::exact(c.zeta_self),
        zeta_other: Estimate::exact(c.zeta_other),
        sigma0: Estimate::exact(c.sigma0),
        sigma_self: Estimate::exact(c.sigma_self),
        sigma_other: Estimate::exact(c.sigma_other),
    };
    Coefficients { species: [s(&c.species[0]), s(&c.species[1])] }
}

/// The closed forms of Appendix A (eqs. [a11]-[a13], [a17]-[a19]); the moments linear in λ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Closed;

impl MomentSource for Closed {
    fn estimate(&self, p: &CollisionParameters, state: &StatePoint) -> Result<MomentEstimate> {
        let c = closed::at_chi1(p, state.chi()[0]);
        let lambda = state.lambda();
        Ok(MomentEstimate {
            method: "closed",
            state: *state,
            coefficients: exact_coefficients(&c),
            zeta: [0, 1].map(|i| Estimate::exact(c.zeta(i, lambda))),
            sigma: [0, 1].map(|i| Estimate::exact(c.sigma(i, lambda))),
            linearised: true,
            description: "Appendix A closed forms (audited); moments linear in lambda (eqs. 31, 31.1)".to_string(),
            warnings: Vec::new(),
        })
    }
}

/// The exact engine ([`super::exact`]): coefficients and full first-Sonine moments, error 0.
#[cfg(feature = "exact")]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Exact;

#[cfg(feature = "exact")]
impl MomentSource for Exact {
    fn estimate(&self, p: &CollisionParameters, state: &StatePoint) -> Result<MomentEstimate> {
        let c = super::exact::coefficients_at(p, state)?;
        let m = super::exact::moments_at(p, state)?;
        Ok(MomentEstimate {
            method: "exact",
            state: *state,
            coefficients: exact_coefficients(&c),
            zeta: m.zeta.map(Estimate::exact),
            sigma: m.sigma.map(Estimate::exact),
            linearised: false,
            description: "exact evaluation of the collision integrals (enskog::moments::exact); full first-Sonine \
                          moments (not linearised)"
                .into(),
            warnings: Vec::new(),
        })
    }
}

/// Monte Carlo quadrature ([`super::monte_carlo`]).
#[cfg(feature = "quadrature")]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MonteCarlo(pub super::monte_carlo::Config);

#[cfg(feature = "quadrature")]
impl MomentSource for MonteCarlo {
    fn estimate(&self, p: &CollisionParameters, state: &StatePoint) -> Result<MomentEstimate> {
        Ok(from_quadrature(super::monte_carlo::estimate_at(p, state, &self.0)?, state, self.0.seed))
    }
}

/// Randomised quasi-Monte Carlo quadrature ([`super::qmc`]).
#[cfg(feature = "quadrature")]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Qmc(pub super::qmc::Config);

#[cfg(feature = "quadrature")]
impl MomentSource for Qmc {
    fn estimate(&self, p: &CollisionParameters, state: &StatePoint) -> Result<MomentEstimate> {
        Ok(from_quadrature(super::qmc::estimate_at(p, state, &self.0)?, state, self.0.seed))
    }
}

#[cfg(feature = "quadrature")]
fn from_quadrature(r: super::quadrature::Quadrature, state: &StatePoint, seed: u64) -> MomentEstimate {
    let dof = r.degrees_of_freedom.map_or("normal".to_string(), |k| format!("Student t, {k} dof"));
    MomentEstimate {
        method: r.method,
        state: *state,
        coefficients: r.coefficients,
        zeta: r.zeta,
        sigma: r.sigma,
        linearised: false,
        description: format!(
            "{} ({} variant), {} collision samples per pair, seed {seed}; full first-Sonine moments (not \
             linearised); error bars: {dof}",
            r.method,
            r.variant.name(),
            r.samples_per_pair,
        ),
        warnings: r.warnings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Scene;

    #[test]
    fn closed_source_gives_the_closed_forms_without_error() {
        let p = Scene::default_scene().to_model().unwrap().collision_parameters();
        let state = StatePoint::new(&p, 0.9, [0.1, -0.05]).unwrap();
        let e = Closed.estimate(&p, &state).unwrap();
        let c = closed::at_chi1(&p, 0.9);
        for ((_, got), want) in e.named_coefficients().iter().zip(c.values()) {
            assert_eq!((got.value, got.err), (want, 0.0));
        }
        assert_eq!(e.zeta[1].value, c.zeta(1, [0.1, -0.05]));
        assert_eq!(e.sigma[0].value, c.sigma(0, [0.1, -0.05]));
        assert!(e.linearised && e.warnings.is_empty());
    }

    /// The trait adds nothing to the numbers: each source gives, bit for bit, what its own entry point gives.
    #[cfg(all(feature = "quadrature", feature = "exact"))]
    #[test]
    fn sources_agree_bit_for_bit_with_their_entry_points() {
        use crate::moments::{exact, monte_carlo, qmc};
        let p = Scene::default_scene().to_model().unwrap().collision_parameters();
        let (chi1, lambda) = (0.9, [0.1, -0.05]);
        let state = StatePoint::new(&p, chi1, lambda).unwrap();
        let bits = |e: &MomentEstimate| -> Vec<u64> {
            e.coefficients.values().iter().chain(&e.zeta).chain(&e.sigma).map(|x| x.value.to_bits()).collect()
        };
        let mc = monte_carlo::Config { samples: 8192, seed: 3, variant: monte_carlo::Variant::Antithetic };
        let a = MonteCarlo(mc).estimate(&p, &state).unwrap();
        let b = monte_carlo::estimate(&p, chi1, lambda, &mc).unwrap();
        let direct: Vec<u64> =
            b.coefficients.values().iter().chain(&b.zeta).chain(&b.sigma).map(|x| x.value.to_bits()).collect();
        assert_eq!(bits(&a), direct);
        assert_eq!(a.zeta[0].err, b.zeta[0].err);
        let q = qmc::Config { samples: 8192, randomisations: None, seed: 3, variant: monte_carlo::Variant::Hemisphere };
        let a = Qmc(q).estimate(&p, &state).unwrap();
        let b = qmc::estimate(&p, chi1, lambda, &q).unwrap();
        assert_eq!(a.sigma[1], b.sigma[1]);
        assert_eq!(a.sigma[1].dof, b.degrees_of_freedom);
        let a = Exact.estimate(&p, &state).unwrap();
        let c = exact::try_coefficients(&p, chi1).unwrap();
        let m = exact::try_moments(&p, chi1, lambda).unwrap();
        let direct: Vec<u64> = c.values().iter().chain(&m.zeta).chain(&m.sigma).map(|x| x.to_bits()).collect();
        assert_eq!(bits(&a), direct);
        assert!(a.named_coefficients().iter().all(|(_, e)| e.err == 0.0));
    }
}
