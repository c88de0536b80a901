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

/// Distribution of the random vector w of eq. (v2). The Fokker-Planck limit eq. (10) depends on P(w) only
/// through the variance ⟨w_a²⟩ of one component ([`NoiseKind::variance`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NoiseKind {
    /// Standard normal components (unit variance).
    Gaussian,
    /// Uniform components on (-sqrt 3, sqrt 3) (unit variance).
    Uniform,
    /// Uniform components on (-1, 1), the paper's literal text of Sec. IV.A (variance 1/3).
    PaperUniform,
}

impl NoiseKind {
    /// ⟨w_a²⟩, the variance of one component of w.
    pub fn variance(self) -> f64 {
        match self {
            NoiseKind::Gaussian | NoiseKind::Uniform => 1.0,
            NoiseKind::PaperUniform => 1.0 / 3.0,
        }
    }
}

impl Bath {
    /// The Fokker-Planck bath of eq. (10) that the kick rule of eqs. (v1)-(v2) with noise `kind` approaches as
    /// Δt → 0: the same γ_b, β, λ and the noise strength ξ_b² ⟨w_a²⟩.
    pub fn fokker_planck_equivalent(&self, kind: NoiseKind) -> Bath {
        Bath { xi_b2: self.xi_b2 * kind.variance(), ..*self }
    }

    /// The two factors of one kick of species mass m over the interval Δt: the decay e^{-γ_b Δt / m^β}
    /// (eq. (5) [eq:5]) and the noise amplitude (ξ_b² Δt / m^λ)^{1/2} (eq. (v2)), in
    /// v → decay · v + amplitude · w.
    pub fn kick_factors(&self, mass: f64, dt: f64) -> (f64, f64) {
        ((-self.gamma_b * dt / mass.powf(self.beta)).exp(), (self.xi_b2 * dt / mass.powf(self.lambda)).sqrt())
    }

    /// Fixed point of the discrete kick for one species without collisions (or with elastic collisions between
    /// equal masses): per component u = a² u + s² ⟨w²⟩ with (a, s) = [`Bath::kick_factors`], so
    /// T_∞ = m s² ⟨w²⟩ / (1 - a²) = ξ_b² Δt ⟨w²⟩ / (m^{λ-1} (1 - e^{-2γ_b Δt/m^β})).
    /// 1 - a² is evaluated as -expm1(-2γ_b Δt/m^β), which keeps full precision for small Δt.
    pub fn discrete_fixed_point(&self, kind: NoiseKind, mass: f64, dt: f64) -> f64 {
        let (_, s) = self.kick_factors(mass, dt);
        mass * s * s * kind.variance() / -(-2.0 * self.gamma_b * dt / mass.powf(self.beta)).exp_m1()
    }

    /// Relative bias T_∞(Δt) / T_∞(0) - 1 of the discrete kick against its Fokker-Planck limit (elastic case,
    /// [`Bath::discrete_fixed_point`]): x / (1 - e^{-x}) - 1 with x = 2 γ_b Δt / m^β, i.e. γ_b Δt / m^β + O(Δt²).
    /// The λ = 2, β = 1 bath of eq. (35) has T_∞(0) = ξ_b² ⟨w²⟩ m^{1+β-λ} / (2 γ_b) ([`Bath::bare_temperature`]).
    pub fn kick_bias(&self, mass: f64, dt: f64) -> f64 {
        let x = 2.0 * self.gamma_b * dt / mass.powf(self.beta);
        if x < 1e-8 { 0.5 * x } else { x / -(-x).exp_m1() - 1.0 }
    }

    /// The largest kick interval Δt whose elastic bias [`Bath::kick_bias`] stays at or below `bias` for every
    /// mass in `masses` (the lightest species has the largest bias for β > 0): the inverse of
    /// x / (1 - e^{-x}) = 1 + bias by bisection on x.
    pub fn largest_kick_interval(&self, masses: &[f64], bias: f64) -> f64 {
        let worst = masses.iter().map(|m| m.powf(self.beta)).fold(f64::INFINITY, f64::min);
        let f = |x: f64| if x < 1e-8 { 0.5 * x } else { x / -(-x).exp_m1() - 1.0 };
        let (mut lo, mut hi) = (0.0, 1.0);
        while f(hi) < bias {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(mid) <= bias { lo = mid } else { hi = mid }
        }
        lo * worst / (2.0 * self.gamma_b)
    }

    /// Exact Ornstein-Uhlenbeck step of the Fokker-Planck operator eq. (10) [eq:10] over a time `dt` (code units)
    /// for one species of mass m: the Langevin equation dv = -(γ_b/m^β) v dt + (ξ_b²/m^λ)^{1/2} dW has, per
    /// Cartesian component, v(dt) = a v(0) + s N(0, 1) with a = e^{-γ_b dt/m^β} and
    /// s² = ξ_b² m^{β-λ} (1 - a²) / (2 γ_b) (the variance of the Itô integral). Returns (a, s). With γ_b = 0 the
    /// limit is pure diffusion, s² = ξ_b² dt / m^λ. Derivation and checks in docs/dsmc.md.
    pub fn ornstein_uhlenbeck_factors(&self, mass: f64, dt: f64) -> (f64, f64) {
        let rate = self.gamma_b / mass.powf(self.beta);
        let diffusion = self.xi_b2 / mass.powf(self.lambda);
        let a = (-rate * dt).exp();
        // (1 - e^{-2 r dt}) / (2 r) -> dt as r -> 0; -expm1 keeps it accurate for small r dt.
        let x = 2.0 * rate * dt;
        let window = if x > 1e-12 { -(-x).exp_m1() / (2.0 * rate) } else { dt * (1.0 - 0.5 * x) };
        (a, (diffusion * window).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ornstein_uhlenbeck_step_is_exact() {
        let b = Bath { gamma_b: 0.3, xi_b2: 0.7, beta: 1.0, lambda: 1.5 };
        let (m, dt) = (2.5, 0.37);
        let (a, s) = b.ornstein_uhlenbeck_factors(m, dt);
        // Stationary variance s^2 / (1 - a^2) = xi_b^2 m^{beta - lambda} / (2 gamma_b) for any dt.
        let stationary = b.xi_b2 * m.powf(b.beta - b.lambda) / (2.0 * b.gamma_b);
        assert!((s * s / (1.0 - a * a) / stationary - 1.0).abs() < 1e-13);
        // Semigroup: two half steps are one full step (a_h^2 = a, s_h^2 (1 + a_h^2) = s^2).
        let (ah, sh) = b.ornstein_uhlenbeck_factors(m, 0.5 * dt);
        assert!((ah * ah - a).abs() < 1e-15);
        assert!((sh * sh * (1.0 + ah * ah) - s * s).abs() < 1e-14);
        // gamma_b = 0: pure diffusion, s^2 = xi_b^2 dt / m^lambda.
        let free = Bath { gamma_b: 0.0, ..b };
        let (a0, s0) = free.ornstein_uhlenbeck_factors(m, dt);
        assert_eq!(a0, 1.0);
        assert!((s0 * s0 - b.xi_b2 * dt / m.powf(b.lambda)).abs() < 1e-15);
        // The kick's fixed point tends to the Fokker-Planck one as dt -> 0 (first order in gamma_b dt/m^beta).
        let kick = b.discrete_fixed_point(NoiseKind::Gaussian, m, 1e-4);
        let fp = b.bare_temperature(m);
        assert!((kick / fp - 1.0 - b.gamma_b * 1e-4 / m).abs() < 1e-8, "{kick} vs {fp}");
        assert!((b.fokker_planck_equivalent(NoiseKind::PaperUniform).xi_b2 - b.xi_b2 / 3.0).abs() < 1e-15);
    }
}
