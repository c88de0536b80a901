//! Everything a run needs, in code units, built once from a validated scene (or directly, in tests).

use crate::bath::Bath;
use crate::error::{Error, Result};
use crate::mixture::unit_ball_volume;
use crate::model::Model;
use crate::scene::{MdRecord, NoiseKind};

use super::T0_PER_CODE_TIME;

/// Mass and diameter of one species (code units m0, σ0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeciesParams {
    pub mass: f64,
    pub diameter: f64,
}

/// Run configuration in code units (time τ = σ0 (m0/T0)^{1/2}).
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// d = 2 (disks) or 3 (spheres).
    pub dimension: usize,
    pub species: Vec<SpeciesParams>,
    /// Particles of each species.
    pub counts: Vec<usize>,
    /// α_ij, row-major s × s, symmetric.
    pub alpha: Vec<f64>,
    /// Box edge L, from the counts, the diameters and the volume fraction: L^d = Σ_i N_i v_d (σ_i/2)^d / φ.
    pub box_length: f64,
    /// The bath of eqs. (v1)-(v2); `None` for free evolution.
    pub bath: Option<Bath>,
    /// Kick interval Δt (eq. eq:5) with a bath; the window length (sampling interval) without.
    pub window: f64,
    /// Distribution of w in eq. (v2).
    pub noise: NoiseKind,
    /// TC collapse guard time t_c (0 disables).
    pub tc: f64,
    /// Temperature of the Gaussian start (every species at the same T).
    pub initial_temperature: f64,
    /// Seed of replica 0; replica r uses the ChaCha key derived from (seed, r).
    pub seed: u64,
    /// Relative overlap |r| < σ_ij (1 - tolerance) at a collision that stops the run with an error.
    pub overlap_tolerance: f64,
}

impl Config {
    /// One species or several, at volume fraction `phi`; no bath; α_ij given row-major.
    pub fn new(
        dimension: usize,
        species: Vec<SpeciesParams>,
        counts: Vec<usize>,
        alpha: Vec<f64>,
        phi: f64,
        window: f64,
    ) -> Result<Config> {
        let box_length = box_length(dimension, &species, &counts, phi)?;
        let c = Config {
            dimension,
            species,
            counts,
            alpha,
            box_length,
            bath: None,
            window,
            noise: NoiseKind::Gaussian,
            tc: 0.0,
            initial_temperature: 1.0,
            seed: 1,
            overlap_tolerance: 1e-8,
        };
        c.validate()?;
        Ok(c)
    }

    /// From a validated model and its `[md]` table: N_1 = round(x_1 N), N_2 = N - N_1; times converted from t0
    /// to code units (t_code = t/t0 / √2).
    pub fn from_scene(model: &Model, md: &MdRecord) -> Result<Config> {
        md.validate()?;
        let m = &model.mixture;
        let d = m.dimension;
        if !(d == 2 || d == 3) {
            return Err(Error::field("dimension", format!("event-driven MD supports d = 2 and d = 3, got {d}")));
        }
        let n1 = (m.mole_fraction[0] * md.particles as f64).round() as usize;
        let n1 = n1.clamp(1, md.particles - 1);
        let counts = vec![n1, md.particles - n1];
        let species = (0..2).map(|i| SpeciesParams { mass: m.mass(i), diameter: m.diameter(i) }).collect::<Vec<_>>();
        let alpha = vec![m.alpha[0][0], m.alpha[0][1], m.alpha[1][0], m.alpha[1][1]];
        let box_length = box_length(d, &species, &counts, m.volume_fraction)?;
        let window = if model.bath.is_some() { md.dt } else { md.sample_every } / T0_PER_CODE_TIME;
        let c = Config {
            dimension: d,
            species,
            counts,
            alpha,
            box_length,
            bath: model.bath,
            window,
            noise: md.noise,
            tc: md.tc / T0_PER_CODE_TIME,
            initial_temperature: md.initial_temperature,
            seed: md.seed,
            overlap_tolerance: 1e-8,
        };
        c.validate()?;
        Ok(c)
    }

    /// Total number of particles.
    pub fn particles(&self) -> usize {
        self.counts.iter().sum()
    }

    /// Number density N / L^d.
    pub fn number_density(&self) -> f64 {
        self.particles() as f64 / self.box_length.powi(self.dimension as i32)
    }

    /// α_ij.
    #[inline]
    pub fn alpha(&self, i: usize, j: usize) -> f64 {
        self.alpha[i * self.species.len() + j]
    }

    /// σ_ij = (σ_i + σ_j)/2.
    pub fn sigma(&self, i: usize, j: usize) -> f64 {
        0.5 * (self.species[i].diameter + self.species[j].diameter)
    }

    /// Largest σ_ij.
    pub fn max_sigma(&self) -> f64 {
        self.species.iter().map(|s| s.diameter).fold(0.0, f64::max)
    }

    /// Range and consistency checks; errors name the field.
    pub fn validate(&self) -> Result<()> {
        let s = self.species.len();
        if !(self.dimension == 2 || self.dimension == 3) {
            return Err(Error::field(
                "dimension",
                format!("event-driven MD supports d = 2 and 3, got {}", self.dimension),
            ));
        }
        if s == 0 || self.counts.len() != s || self.alpha.len() != s * s {
            return Err(Error::field("species", "needs one count per species and an s x s restitution matrix"));
        }
        if s > u16::MAX as usize {
            return Err(Error::field("species", "too many species"));
        }
        for (k, sp) in self.species.iter().enumerate() {
            if !(sp.mass.is_finite() && sp.mass > 0.0) {
                return Err(Error::field(format!("species[{}].mass", k + 1), "must be positive and finite"));
            }
            if !(sp.diameter.is_finite() && sp.diameter > 0.0) {
                return Err(Error::field(format!("species[{}].diameter", k + 1), "must be positive and finite"));
            }
        }
        for i in 0..s {
            for j in 0..s {
                let a = self.alpha(i, j);
                if !(a > 0.0 && a <= 1.0) || a != self.alpha(j, i) {
                    return Err(Error::field(
                        "restitution",
                        format!("alpha_{}{} = {a} must be in (0, 1] and symmetric", i + 1, j + 1),
                    ));
                }
            }
        }
        if self.particles() < 2 {
            return Err(Error::field("md.particles", "must be >= 2"));
        }
        if !(self.window.is_finite() && self.window > 0.0) {
            let key = if self.bath.is_some() { "md.dt" } else { "md.sample_every" };
            return Err(Error::field(key, format!("must be positive, got {}", self.window)));
        }
        if !(self.tc.is_finite() && self.tc >= 0.0) {
            return Err(Error::field("md.tc", "must be >= 0"));
        }
        if !(self.initial_temperature.is_finite() && self.initial_temperature > 0.0) {
            return Err(Error::field("md.initial_temperature", "must be positive"));
        }
        if self.box_length < 3.0 * self.max_sigma() {
            return Err(Error::field(
                "md.particles",
                format!(
                    "gives a box of edge L = {:.4} < 3 sigma_max = {:.4}: the cell lists need at least 3 cells per side; use more particles",
                    self.box_length,
                    3.0 * self.max_sigma()
                ),
            ));
        }
        Ok(())
    }
}

fn box_length(d: usize, species: &[SpeciesParams], counts: &[usize], phi: f64) -> Result<f64> {
    if !(phi > 0.0 && phi < 1.0) {
        return Err(Error::field("volume_fraction", format!("event-driven MD needs 0 < phi < 1, got {phi}")));
    }
    if species.len() != counts.len() {
        return Err(Error::field("species", "one count per species"));
    }
    let vol: f64 = species
        .iter()
        .zip(counts)
        .map(|(s, &n)| n as f64 * unit_ball_volume(d) * (s.diameter / 2.0).powi(d as i32))
        .sum();
    Ok((vol / phi).powf(1.0 / d as f64))
}
