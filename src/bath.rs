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

/// Exact Ornstein-Uhlenbeck step of the Fokker-Planck operator eq. (10) [eq:10] over a time `dt` (code units)
/// for one species of mass m: the Langevin equation dv = -(gamma_b/m^beta) v dt + (xi_b^2/m^lambda)^{1/2} dW
/// has, per Cartesian component, v(dt) = a v(0) + s N(0, 1) with a = e^{-gamma_b dt/m^beta} and
/// s^2 = xi_b^2 m^{beta-lambda} (1 - a^2) / (2 gamma_b) (the variance of the Ito integral
/// (xi_b^2/m^lambda)^{1/2} int_0^dt e^{-(gamma_b/m^beta)(dt - t')} dW_t'). Returns (a, s). With gamma_b = 0 the
/// limit is pure diffusion, s^2 = xi_b^2 dt / m^lambda. Derivation and checks in docs/dsmc.md.
pub fn ornstein_uhlenbeck_factors(bath: &Bath, mass: f64, dt: f64) -> (f64, f64) {
    let rate = bath.gamma_b / mass.powf(bath.beta);
    let diffusion = bath.xi_b2 / mass.powf(bath.lambda);
    let a = (-rate * dt).exp();
    // (1 - e^{-2 r dt}) / (2 r) -> dt as r -> 0; -expm1 keeps it accurate for small r dt.
    let x = 2.0 * rate * dt;
    let window = if x > 1e-12 { -(-x).exp_m1() / (2.0 * rate) } else { dt * (1.0 - 0.5 * x) };
    (a, (diffusion * window).sqrt())
}

/// Per-species factors of one kick of eqs. (5) [eq:5], (v1)-(v2) [v1, v2]: the decay e^{-gamma_b dt/m^beta}
/// (= 1 - epsilon_i) and the noise amplitude (xi_b^2 dt / m^lambda)^{1/2} that multiplies w.
pub fn kick_factors(bath: &Bath, mass: f64, dt: f64) -> (f64, f64) {
    ((-bath.gamma_b * dt / mass.powf(bath.beta)).exp(), (bath.xi_b2 * dt / mass.powf(bath.lambda)).sqrt())
}

/// Variance of one component of the kick vector w of eq. (v2) [v2] for each noise kind.
pub fn noise_variance(kind: crate::scene::NoiseKind) -> f64 {
    use crate::scene::NoiseKind;
    match kind {
        NoiseKind::Gaussian | NoiseKind::Uniform => 1.0,
        NoiseKind::PaperUniform => 1.0 / 3.0,
    }
}

/// The Fokker-Planck equivalent of a kick with noise `kind`: eq. (10) [eq:10] depends on P(w) only through
/// its variance, so the bath it approximates has xi_b^2 <w_a^2>.
pub fn effective_xi_b2(bath: &Bath, kind: crate::scene::NoiseKind) -> f64 {
    bath.xi_b2 * noise_variance(kind)
}

/// The bath of eq. (10) [eq:10] that a kick with noise `kind` approximates (xi_b^2 -> xi_b^2 <w_a^2>).
pub fn fokker_planck_equivalent(bath: &Bath, kind: crate::scene::NoiseKind) -> Bath {
    Bath { xi_b2: effective_xi_b2(bath, kind), ..*bath }
}

/// Exact fixed point of the discrete kick for one species without collisions: per component
/// u = a^2 u + s^2 <w^2>, so T = m s^2 <w^2> / (1 - a^2) = xi_b^2 dt <w^2> / (m^{lambda-1} (1 - e^{-2 gamma_b dt/m^beta})).
pub fn discrete_fixed_point(bath: &Bath, kind: crate::scene::NoiseKind, mass: f64, dt: f64) -> f64 {
    let (a, s) = kick_factors(bath, mass, dt);
    mass * s * s * noise_variance(kind) / (1.0 - a * a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ornstein_uhlenbeck_step_is_exact() {
        let b = Bath { gamma_b: 0.3, xi_b2: 0.7, beta: 1.0, lambda: 1.5 };
        let (m, dt) = (2.5, 0.37);
        let (a, s) = ornstein_uhlenbeck_factors(&b, m, dt);
        // Stationary variance s^2 / (1 - a^2) = xi_b^2 m^{beta - lambda} / (2 gamma_b) for any dt.
        let stationary = b.xi_b2 * m.powf(b.beta - b.lambda) / (2.0 * b.gamma_b);
        assert!((s * s / (1.0 - a * a) / stationary - 1.0).abs() < 1e-13);
        // Semigroup: two half steps are one full step (a_h^2 = a, s_h^2 (1 + a_h^2) = s^2).
        let (ah, sh) = ornstein_uhlenbeck_factors(&b, m, 0.5 * dt);
        assert!((ah * ah - a).abs() < 1e-15);
        assert!((sh * sh * (1.0 + ah * ah) - s * s).abs() < 1e-14);
        // gamma_b = 0: pure diffusion, s^2 = xi_b^2 dt / m^lambda.
        let free = Bath { gamma_b: 0.0, ..b };
        let (a0, s0) = ornstein_uhlenbeck_factors(&free, m, dt);
        assert_eq!(a0, 1.0);
        assert!((s0 * s0 - b.xi_b2 * dt / m.powf(b.lambda)).abs() < 1e-15);
        // The kick's fixed point tends to the Fokker-Planck one as dt -> 0 (first order in gamma_b dt/m^beta).
        let kick = discrete_fixed_point(&b, crate::scene::NoiseKind::Gaussian, m, 1e-4);
        let fp = b.bare_temperature(m);
        assert!((kick / fp - 1.0 - b.gamma_b * 1e-4 / m).abs() < 1e-8, "{kick} vs {fp}");
        assert!((effective_xi_b2(&b, crate::scene::NoiseKind::PaperUniform) - b.xi_b2 / 3.0).abs() < 1e-15);
    }
}
