//! Thermostats: what acts on the velocities at the end of every window. [`Thermostat`] is the trait; the
//! paper's kick of eqs. (v1)-(v2) ([`PaperKick`]: every Δt each particle of species i gets
//! v → v e^{-γ_b Δt / m_i^β} + (ξ_b² Δt / m_i^λ)^{1/2} w) and [`NoThermostat`] (free evolution) implement it.
//! Another thermostat (e.g. the exact Ornstein-Uhlenbeck step of `bath`) is one more implementation, chosen in
//! [`thermostat_for`].
//!
//! The paper's thermostat acts on every particle independently and does not conserve momentum; nothing is
//! subtracted here (observables take the velocities in the bath's rest frame, see `observables`). The kick
//! factors, the noise kinds and their Fokker-Planck equivalents are physics of the bath and live in
//! [`crate::bath`].
//!
//! Randomness: the particles are cut into fixed chunks of [`CHUNK`]; chunk k draws from its own ChaCha8 stream
//! (stream k + 1 of the replica's key), so the kicks do not depend on the number of threads.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use crate::bath::NoiseKind;
use crate::error::{Error, Result};

use super::config::Config;
use super::state::{Particle, State};

/// Particles per random stream / parallel task.
pub const CHUNK: usize = 2048;

/// What acts on the velocities at each window end (every particle synchronised, before the queue rebuild).
pub trait Thermostat: std::fmt::Debug + Send + Sync {
    /// Act on the velocities; returns whether they changed (then every prediction must be renewed).
    fn apply(&mut self, state: &mut State) -> bool;
    /// Word positions of the random streams (for a bit-exact checkpoint).
    fn stream_positions(&self) -> Vec<u128>;
    /// Restore the positions written by [`Thermostat::stream_positions`].
    fn restore_streams(&mut self, positions: &[u128]) -> Result<()>;
    fn clone_box(&self) -> Box<dyn Thermostat>;
}

impl Clone for Box<dyn Thermostat> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// Free evolution between windows.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoThermostat;

impl Thermostat for NoThermostat {
    fn apply(&mut self, _: &mut State) -> bool {
        false
    }
    fn stream_positions(&self) -> Vec<u128> {
        Vec::new()
    }
    fn restore_streams(&mut self, positions: &[u128]) -> Result<()> {
        if positions.is_empty() { Ok(()) } else { Err(streams_mismatch()) }
    }
    fn clone_box(&self) -> Box<dyn Thermostat> {
        Box::new(*self)
    }
}

/// The kick of eqs. (v1)-(v2) every window Δt, factors from [`crate::bath::Bath::kick_factors`].
#[derive(Debug, Clone)]
pub struct PaperKick {
    pub dimension: usize,
    /// e^{-γ_b Δt / m_s^β} and (ξ_b² Δt / m_s^λ)^{1/2} per species.
    pub decay: Vec<f64>,
    pub amplitude: Vec<f64>,
    pub noise: NoiseKind,
    /// Chunk streams (stream k + 1 of the replica key).
    pub rngs: Vec<ChaCha8Rng>,
}

impl Thermostat for PaperKick {
    fn apply(&mut self, state: &mut State) -> bool {
        kick(self.dimension, &mut state.particles, &self.decay, &self.amplitude, self.noise, &mut self.rngs);
        true
    }
    fn stream_positions(&self) -> Vec<u128> {
        self.rngs.iter().map(|r| r.get_word_pos()).collect()
    }
    fn restore_streams(&mut self, positions: &[u128]) -> Result<()> {
        if positions.len() != self.rngs.len() {
            return Err(streams_mismatch());
        }
        for (r, &p) in self.rngs.iter_mut().zip(positions) {
            r.set_word_pos(p);
        }
        Ok(())
    }
    fn clone_box(&self) -> Box<dyn Thermostat> {
        Box::new(self.clone())
    }
}

fn streams_mismatch() -> Error {
    Error::Numerical { method: "checkpoint", reason: "random streams do not match the thermostat".into() }
}

/// The thermostat of a configuration: the paper's kick with a bath, none without.
pub fn thermostat_for(config: &Config, replica: u64) -> Box<dyn Thermostat> {
    match &config.bath {
        Some(b) => {
            let (decay, amplitude) = config.species.iter().map(|s| b.kick_factors(s.mass, config.window)).unzip();
            let rngs = (0..config.particles().div_ceil(CHUNK))
                .map(|c| super::streams::replica_rng(config.seed, replica, c as u64 + 1))
                .collect();
            Box::new(PaperKick { dimension: config.dimension, decay, amplitude, noise: config.noise, rngs })
        }
        None => Box::new(NoThermostat),
    }
}

/// Apply one kick to the velocity arrays. `decay[s]`, `amp[s]` per species; `rngs[k]` is chunk k's stream.
pub fn kick(
    dimension: usize,
    particles: &mut [Particle],
    decay: &[f64],
    amp: &[f64],
    kind: NoiseKind,
    rngs: &mut [ChaCha8Rng],
) {
    match kind {
        NoiseKind::Gaussian => kick_with::<Gaussian>(dimension, particles, decay, amp, rngs),
        NoiseKind::Uniform => kick_with::<Uniform>(dimension, particles, decay, amp, rngs),
        NoiseKind::PaperUniform => kick_with::<PaperUniform>(dimension, particles, decay, amp, rngs),
    }
}

/// One noise law: a draw of unit variance (Gaussian, uniform) or the paper's uniform on [−1, 1].
trait Noise {
    fn draw(rng: &mut ChaCha8Rng) -> f64;
}

struct Gaussian;
struct Uniform;
struct PaperUniform;

impl Noise for Gaussian {
    #[inline(always)]
    fn draw(rng: &mut ChaCha8Rng) -> f64 {
        StandardNormal.sample(rng)
    }
}

impl Noise for Uniform {
    #[inline(always)]
    fn draw(rng: &mut ChaCha8Rng) -> f64 {
        3f64.sqrt() * (2.0 * rng.random::<f64>() - 1.0)
    }
}

impl Noise for PaperUniform {
    #[inline(always)]
    fn draw(rng: &mut ChaCha8Rng) -> f64 {
        2.0 * rng.random::<f64>() - 1.0
    }
}

/// [`kick`] for one noise law `N` (monomorphised, so that the draw is inlined into the loop: the velocity update
/// then costs little beyond the random numbers).
fn kick_with<N: Noise>(
    dimension: usize,
    particles: &mut [Particle],
    decay: &[f64],
    amp: &[f64],
    rngs: &mut [ChaCha8Rng],
) {
    particles.par_chunks_mut(CHUNK).zip(rngs.par_iter_mut()).for_each(|(chunk, rng)| {
        // d = 3 and d = 2 as two loops: no test on the dimension per particle.
        if dimension == 3 {
            for p in chunk {
                let (a, b) = (decay[p.species as usize], amp[p.species as usize]);
                p.v[0] = a * p.v[0] + b * N::draw(rng);
                p.v[1] = a * p.v[1] + b * N::draw(rng);
                p.v[2] = a * p.v[2] + b * N::draw(rng);
            }
        } else {
            for p in chunk {
                let (a, b) = (decay[p.species as usize], amp[p.species as usize]);
                p.v[0] = a * p.v[0] + b * N::draw(rng);
                p.v[1] = a * p.v[1] + b * N::draw(rng);
            }
        }
    });
}
