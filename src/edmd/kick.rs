//! The bath kick of eqs. (v1)-(v2): every Δt each particle of species i gets
//! v → v e^{-γ_b Δt / m_i^β} + (ξ_b² Δt / m_i^λ)^{1/2} w.
//!
//! The paper's thermostat acts on every particle independently and does not conserve momentum; nothing is
//! subtracted here (observables use velocities relative to the centre-of-mass velocity instead).
//!
//! Distribution of w ([`NoiseKind`]), and what it means for the Fokker-Planck limit eq. (10), which depends on
//! P(w) only through its variance ⟨w_a²⟩:
//! * `gaussian`: standard normal components, variance 1: eq. (10) with the scene's ξ_b².
//! * `uniform`: components uniform on (-√3, √3), variance 1: eq. (10) with the scene's ξ_b².
//! * `paper-uniform`: components uniform on (-1, 1) as Sec. IV.A literally says, variance 1/3: the effective
//!   noise strength of eq. (10) is ξ_b²/3 ([`effective_xi_b2`]).
//!
//! Randomness: the particles are cut into fixed chunks of [`CHUNK`]; chunk k draws from its own ChaCha8 stream
//! (stream k + 1 of the replica's key), so the kicks do not depend on the number of threads.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;

use crate::bath::Bath;
use crate::scene::NoiseKind;

/// Particles per random stream / parallel task.
pub const CHUNK: usize = 2048;

/// Variance of one component of w.
pub fn noise_variance(kind: NoiseKind) -> f64 {
    match kind {
        NoiseKind::Gaussian | NoiseKind::Uniform => 1.0,
        NoiseKind::PaperUniform => 1.0 / 3.0,
    }
}

/// The ξ_b² that enters eq. (10) for this noise: ξ_b² ⟨w_a²⟩.
pub fn effective_xi_b2(bath: &Bath, kind: NoiseKind) -> f64 {
    bath.xi_b2 * noise_variance(kind)
}

/// Per-species factors of one kick: the decay e^{-γ_b Δt/m^β} (eq. eq:5) and the noise amplitude
/// (ξ_b² Δt / m^λ)^{1/2} (eq. v2).
pub fn factors(bath: &Bath, mass: f64, dt: f64) -> (f64, f64) {
    ((-bath.gamma_b * dt / mass.powf(bath.beta)).exp(), (bath.xi_b2 * dt / mass.powf(bath.lambda)).sqrt())
}

/// Exact fixed point of the discrete kick for one species without collisions (or with elastic collisions
/// between equal masses): per component u = a² u + s² ⟨w²⟩, so T_∞ = m s² ⟨w²⟩ / (1 - a²)
/// = ξ_b² Δt ⟨w²⟩ / (m^{λ-1} (1 - e^{-2γ_b Δt/m^β})). For β = 1, λ = 2 and Δt → 0 this is ξ_b² ⟨w²⟩/(2γ_b)
/// × [1 + γ_b Δt/m + O(Δt²)].
pub fn discrete_fixed_point(bath: &Bath, kind: NoiseKind, mass: f64, dt: f64) -> f64 {
    let (a, s) = factors(bath, mass, dt);
    mass * s * s * noise_variance(kind) / (1.0 - a * a)
}

/// Apply one kick to the velocity arrays. `decay[s]`, `amp[s]` per species; `rngs[k]` is chunk k's stream.
pub fn kick(
    dimension: usize,
    v: &mut [Vec<f64>; 3],
    species: &[u16],
    decay: &[f64],
    amp: &[f64],
    kind: NoiseKind,
    rngs: &mut [ChaCha8Rng],
) {
    let [vx, vy, vz] = v;
    let draw = move |rng: &mut ChaCha8Rng| -> f64 {
        match kind {
            NoiseKind::Gaussian => StandardNormal.sample(rng),
            NoiseKind::Uniform => 3f64.sqrt() * (2.0 * rng.random::<f64>() - 1.0),
            NoiseKind::PaperUniform => 2.0 * rng.random::<f64>() - 1.0,
        }
    };
    vx.par_chunks_mut(CHUNK)
        .zip(vy.par_chunks_mut(CHUNK))
        .zip(vz.par_chunks_mut(CHUNK))
        .zip(species.par_chunks(CHUNK))
        .zip(rngs.par_iter_mut())
        .for_each(|((((cx, cy), cz), sp), rng)| {
            for k in 0..sp.len() {
                let s = sp[k] as usize;
                let (a, b) = (decay[s], amp[s]);
                cx[k] = a * cx[k] + b * draw(rng);
                cy[k] = a * cy[k] + b * draw(rng);
                if dimension == 3 {
                    cz[k] = a * cz[k] + b * draw(rng);
                }
            }
        });
}
