//! The typed run specification of a DSMC run, in code units, built once from a validated [`Model`] and the
//! settings of the scene's `[dsmc]` table (`Scene::dsmc_spec`). Nothing here knows the scene file.
//!
//! Units: m0 = sigma0 = T0 = 1, code time tau = sigma0 (m0/T0)^{1/2}; the scene gives times in
//! t0 = tau / sqrt 2 (Sec. IV.A), converted here once (t_code = t/t0 / sqrt 2), exactly as `edmd::Config`
//! does, so DSMC and MD times agree.

use std::f64::consts::PI;

use crate::bath::Bath;
use crate::bath::NoiseKind;
use crate::error::{Error, Result};
use crate::mixture::gamma_half;
use crate::model::Model;

/// t/t0 per code time unit (t0 = sigma0 (m0/(2 T0))^{1/2}).
pub const T0_PER_CODE_TIME: f64 = std::f64::consts::SQRT_2;

/// Largest dimension the DSMC engine is compiled for (one monomorphised engine per d).
pub const MAX_DIMENSION: usize = 8;

/// How the bath of eq. (10) [eq:10] is applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BathStep {
    /// The exact Ornstein-Uhlenbeck transition of eq. (10), applied lazily to each particle over its own
    /// elapsed time (`dsmc/lazy.rs`): no splitting, no time step; `dt` is the bookkeeping window only.
    Exact,
    /// The MD kick of eqs. (v1)-(v2) at the times j dt with this distribution of w, the kicks a particle
    /// missed composed exactly when it is touched (`dsmc/lazy.rs`), as `enskog md` applies them.
    Kick(NoiseKind),
    /// The earlier engine: exact Ornstein-Uhlenbeck step of eq. (10) every dt, Strang-split with a collision
    /// step of length dt (O(dt^2) splitting error; kept for comparison).
    Split,
    /// The earlier engine for the kick: a collision step of length dt, then the kick (Lie splitting).
    KickStep(NoiseKind),
}

impl BathStep {
    /// Whether the bath is the kick of eqs. (v1)-(v2) (either engine).
    pub fn is_kick(self) -> bool {
        matches!(self, BathStep::Kick(_) | BathStep::KickStep(_))
    }
}

/// The scene-independent settings (times in t0), as the `[dsmc]` table gives them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub particles: usize,
    /// In t0.
    pub dt: f64,
    pub bath_step: BathStep,
    /// In t0.
    pub equilibration: f64,
    /// In t0.
    pub duration: f64,
    /// In t0.
    pub sample_every: f64,
    pub replicas: usize,
    pub seed: u64,
    pub initial_temperature: f64,
}

/// Everything a DSMC run needs, in code units.
#[derive(Debug, Clone, PartialEq)]
pub struct Spec {
    pub dimension: usize,
    /// Simulated particles N_i of each species (N_1 = round(x_1 N), clamped to [2, N - 2]).
    pub counts: [usize; 2],
    pub mass: [f64; 2],
    /// alpha_ij.
    pub alpha: [[f64; 2]; 2],
    /// Collision kernel K_ij = g_ij sigma_ij^{d-1} B_d with B_d = pi^{(d-1)/2} / Gamma((d+1)/2) = the integral
    /// of Theta(s.g)(s.g) over the unit sphere divided by |g|: the i-j collision rate per unit volume is
    /// n_i n_j K_ij <|g|> (1/2 for i = j).
    pub kernel: [[f64; 2]; 2],
    /// Number density n of the kinetic equation (the simulated one: particles/volume).
    pub number_density: f64,
    /// n sigma_12^{d-1} (eq. 15 and eq. zetaired).
    pub collision_density: f64,
    /// m̄ = m1 m2/(m1 + m2).
    pub reduced_mass: f64,
    /// `None`: undriven, the homogeneous cooling state in scaled variables.
    pub bath: Option<Bath>,
    pub bath_step: BathStep,
    /// Step (code time).
    pub dt: f64,
    /// Steps per sample.
    pub steps_per_sample: u64,
    /// Samples discarded (equilibration).
    pub equilibration_samples: u64,
    /// Samples kept per replica.
    pub samples: u64,
    pub replicas: usize,
    pub seed: u64,
    /// Temperature of the Maxwellian start; without a bath, the fixed temperature of the scaled HCS.
    pub initial_temperature: f64,
}

/// B_d = pi^{(d-1)/2} / Gamma((d+1)/2): the integral of Theta(s.g) (s.g) over the unit sphere is B_d |g|.
pub fn solid_angle_factor(d: usize) -> f64 {
    PI.powf((d as f64 - 1.0) / 2.0) / gamma_half(d + 1)
}

impl Spec {
    /// Convert once: counts from the composition, times from t0 to code units, kernels from the model.
    pub fn new(model: &Model, s: &Settings) -> Result<Spec> {
        let m = &model.mixture;
        let d = m.dimension;
        if d > MAX_DIMENSION {
            return Err(Error::field("dimension", format!("DSMC is compiled for 2 <= d <= {MAX_DIMENSION}, got {d}")));
        }
        if s.particles < 4 {
            return Err(Error::field("dsmc.particles", format!("must be >= 4, got {}", s.particles)));
        }
        if s.replicas == 0 {
            return Err(Error::field("dsmc.replicas", "must be >= 1"));
        }
        for (k, v) in [
            ("dsmc.dt", s.dt),
            ("dsmc.sample_every", s.sample_every),
            ("dsmc.initial_temperature", s.initial_temperature),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::field(k, format!("must be a positive finite number, got {v}")));
            }
        }
        for (k, v) in [("dsmc.equilibration", s.equilibration), ("dsmc.duration", s.duration)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::field(k, format!("must be a finite number >= 0, got {v}")));
            }
        }
        let n1 = ((m.mole_fraction[0] * s.particles as f64).round() as usize).clamp(2, s.particles - 2);
        let counts = [n1, s.particles - n1];
        let bd = solid_angle_factor(d);
        let mut kernel = [[0.0; 2]; 2];
        for (i, row) in kernel.iter_mut().enumerate() {
            for (j, k) in row.iter_mut().enumerate() {
                *k = model.contact[i][j] * m.sigma(i, j).powi(d as i32 - 1) * bd;
            }
        }
        let steps_per_sample = (s.sample_every / s.dt).round().max(1.0) as u64;
        let sample_time = steps_per_sample as f64 * s.dt;
        let samples = (s.duration / sample_time).round() as u64;
        if samples == 0 {
            return Err(Error::field("dsmc.duration", "gives no sample: it must be >= sample_every"));
        }
        let equilibration_samples = (s.equilibration / sample_time).ceil() as u64;
        if model.bath.is_none() && s.bath_step.is_kick() {
            return Err(Error::field("dsmc.bath_step", "\"kick\" needs a [bath] table"));
        }
        Ok(Spec {
            dimension: d,
            counts,
            mass: [m.mass(0), m.mass(1)],
            alpha: m.alpha,
            kernel,
            number_density: m.number_density,
            collision_density: m.collision_density(),
            reduced_mass: m.reduced_mass(),
            bath: model.bath,
            bath_step: s.bath_step,
            dt: s.dt / T0_PER_CODE_TIME,
            steps_per_sample,
            equilibration_samples,
            samples,
            replicas: s.replicas,
            seed: s.seed,
            initial_temperature: s.initial_temperature,
        })
    }

    /// Total simulated particles N.
    pub fn particles(&self) -> usize {
        self.counts[0] + self.counts[1]
    }

    /// The simulated mole fractions N_i / N (equal to the scene's x_i up to the rounding of N_1).
    pub fn mole_fraction(&self) -> [f64; 2] {
        let n = self.particles() as f64;
        [self.counts[0] as f64 / n, self.counts[1] as f64 / n]
    }

    /// Code time between samples.
    pub fn sample_time(&self) -> f64 {
        self.steps_per_sample as f64 * self.dt
    }

    /// Samples per replica, equilibration included.
    pub fn total_samples(&self) -> u64 {
        self.equilibration_samples + self.samples
    }

    /// The bath of eq. (10) [eq:10] the run approximates: the scene's, with xi_b^2 <w^2> for a kick.
    pub fn fokker_planck_bath(&self) -> Option<Bath> {
        self.bath.map(|b| match self.bath_step {
            BathStep::Exact | BathStep::Split => b,
            BathStep::Kick(kind) | BathStep::KickStep(kind) => b.fokker_planck_equivalent(kind),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solid_angle_factor_in_two_and_three_dimensions() {
        // d = 2: integral of cos over a half circle = 2; d = 3: pi (the hard-sphere cross section pi sigma^2).
        assert!((solid_angle_factor(2) - 2.0).abs() < 1e-14);
        assert!((solid_angle_factor(3) - PI).abs() < 1e-14);
        // d = 4: pi^{3/2} / Gamma(5/2) = 4 pi / 3.
        assert!((solid_angle_factor(4) - 4.0 * PI / 3.0).abs() < 1e-13);
    }
}
