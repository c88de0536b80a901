//! Collision moments: the partial cooling rates zeta_i* (eq. zetaired) and the fourth-degree moments Sigma_i
//! (eq. 29), in the first-Sonine approximation (eq. 23), through the twelve coefficients of Appendix A.
//!
//! Sources of the coefficients: [`closed`] (the Appendix, generic over dual numbers) and, behind features,
//! Monte Carlo / quasi-Monte Carlo quadrature and exact rational evaluation; [`source::MomentSource`] is the
//! one interface over all four, at a validated `StatePoint` (`state_point.rs`).

pub mod closed;
#[cfg(feature = "exact")]
pub mod exact;
#[cfg(feature = "quadrature")]
pub mod monte_carlo;
pub mod nonlinear;
mod pair_integrals;
#[cfg(feature = "quadrature")]
pub mod qmc;
#[cfg(feature = "quadrature")]
pub mod quadrature;
pub mod ring;
#[cfg(feature = "quadrature")]
pub mod sampling;
#[cfg(feature = "quadrature")]
pub mod series_monte_carlo;
pub mod variant;
pub use variant::Variant;
pub mod double_double;
pub mod pair_tables;
pub mod sonine2;
pub mod sonine_n;
pub mod source;

use serde::Serialize;

/// The six Appendix coefficients of one species i (j is the other species):
/// zeta_i* = zeta0 + zeta_self lambda_i + zeta_other lambda_j (eq. 31),
/// Sigma_i = sigma0 + sigma_self lambda_i + sigma_other lambda_j (eq. 31.1).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct SpeciesCoefficients<D> {
    pub zeta0: D,
    pub zeta_self: D,
    pub zeta_other: D,
    pub sigma0: D,
    pub sigma_self: D,
    pub sigma_other: D,
}

/// The twelve coefficients: `species[0]` holds zeta10, zeta11, zeta12, Sigma10, Sigma11, Sigma12;
/// `species[1]` holds zeta20, zeta22, zeta21, Sigma20, Sigma22, Sigma21.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Coefficients<D> {
    pub species: [SpeciesCoefficients<D>; 2],
}

/// The names used in reports and JSON, in the order of [`Coefficients::values`].
pub const COEFFICIENT_NAMES: [&str; 12] = [
    "zeta10", "zeta11", "zeta12", "Sigma10", "Sigma11", "Sigma12", "zeta20", "zeta22", "zeta21", "Sigma20", "Sigma22",
    "Sigma21",
];

impl<D: Copy + std::ops::Add<Output = D> + std::ops::Mul<Output = D>> Coefficients<D> {
    /// zeta_i* at cumulants (lambda_1, lambda_2), linear as in eq. (31).
    pub fn zeta(&self, i: usize, lambda: [D; 2]) -> D {
        let c = &self.species[i];
        c.zeta0 + c.zeta_self * lambda[i] + c.zeta_other * lambda[1 - i]
    }

    /// Sigma_i at cumulants (lambda_1, lambda_2), linear as in eq. (31.1).
    pub fn sigma(&self, i: usize, lambda: [D; 2]) -> D {
        let c = &self.species[i];
        c.sigma0 + c.sigma_self * lambda[i] + c.sigma_other * lambda[1 - i]
    }
}

impl<D: Copy> Coefficients<D> {
    /// The twelve values in the order of [`COEFFICIENT_NAMES`].
    pub fn values(&self) -> [D; 12] {
        let [a, b] = self.species;
        [
            a.zeta0,
            a.zeta_self,
            a.zeta_other,
            a.sigma0,
            a.sigma_self,
            a.sigma_other,
            b.zeta0,
            b.zeta_self,
            b.zeta_other,
            b.sigma0,
            b.sigma_self,
            b.sigma_other,
        ]
    }

    /// Inverse of [`Coefficients::values`].
    pub fn from_values(v: [D; 12]) -> Self {
        let s = |k: usize| SpeciesCoefficients {
            zeta0: v[k],
            zeta_self: v[k + 1],
            zeta_other: v[k + 2],
            sigma0: v[k + 3],
            sigma_self: v[k + 4],
            sigma_other: v[k + 5],
        };
        Coefficients { species: [s(0), s(6)] }
    }
}

/// The moments themselves at a state (chi_1, lambda_1, lambda_2): zeta_i* and Sigma_i.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Moments {
    pub zeta: [f64; 2],
    pub sigma: [f64; 2],
}
