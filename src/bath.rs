//! The Fokker-Planck bath of eq. (10) and its reduced parameters (eqs. 15, gamma, omega).

use crate::mixture::Mixture;

/// Bath parameters: drift gamma_b / m_i^beta and diffusion xi_b^2 / m_i^lambda.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bath {
    pub gamma_b: f64,
    pub xi_b2: f64,
    pub beta: f64,
    pub lambda: f64,
}

impl Bath {
    /// The MD bath of eq. (35): xi_b^2 = 0.2, gamma_b = 0.1, beta = 1, lambda = 2.
    pub const PAPER_MD: Bath = Bath { gamma_b: 0.1, xi_b2: 0.2, beta: 1.0, lambda: 2.0 };

    /// omega* of eq. (omega): gamma_b / m̄^beta (m̄^lambda / (2 xi_b^2))^{1/3} (n sigma_12^{d-1})^{-2/3}.
    /// A constant of the scene (n is fixed).
    pub fn omega_star(&self, mixture: &Mixture) -> f64 {
        let mbar = mixture.reduced_mass();
        self.gamma_b / mbar.powf(self.beta)
            * (mbar.powf(self.lambda) / (2.0 * self.xi_b2)).cbrt()
            * mixture.collision_density().powf(-2.0 / 3.0)
    }

    /// xi* of eq. (15) at granular temperature T: xi_b^2 / (n sigma_12^{d-1} m̄^{lambda-1} T v0), v0 = sqrt(2T/m̄).
    pub fn xi_star(&self, mixture: &Mixture, temperature: f64) -> f64 {
        let mbar = mixture.reduced_mass();
        let v0 = (2.0 * temperature / mbar).sqrt();
        self.xi_b2 / (mixture.collision_density() * mbar.powf(self.lambda - 1.0) * temperature * v0)
    }

    /// The inverse of [`Bath::xi_star`]: T = [xi_b^2 m̄^{3/2-lambda} / (sqrt 2 n sigma_12^{d-1} xi*)]^{2/3}.
    pub fn temperature(&self, mixture: &Mixture, xi_star: f64) -> f64 {
        let mbar = mixture.reduced_mass();
        (self.xi_b2 * mbar.powf(1.5 - self.lambda) / (std::f64::consts::SQRT_2 * mixture.collision_density() * xi_star))
            .powf(2.0 / 3.0)
    }

    /// The collisionless (or elastic, equipartition) bath temperature of species i:
    /// T_i = xi_b^2 m_i^{1 + beta - lambda} / (2 gamma_b), from eq. (balancei) with zeta_i = 0.
    pub fn bare_temperature(&self, mass: f64) -> f64 {
        self.xi_b2 * mass.powf(1.0 + self.beta - self.lambda) / (2.0 * self.gamma_b)
    }
}

/// v0 = sqrt(2 T / m̄), the thermal speed of eq. (12).
pub fn thermal_speed(mixture: &Mixture, temperature: f64) -> f64 {
    (2.0 * temperature / mixture.reduced_mass()).sqrt()
}
