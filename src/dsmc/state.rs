//! The simulated particles: velocities of each species in their own array (species-major, one fixed-size
//! `[f64; D]` per particle, so a random pair touches two cache lines), and the running speed bound of each
//! species that makes the collision majorant rigorous.

use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Velocities of the N_1 + N_2 simulated particles in d = D dimensions.
#[derive(Debug, Clone, PartialEq)]
pub struct State<const D: usize> {
    /// `v[s][k]`: velocity of particle k of species s.
    pub v: [Vec<[f64; D]>; 2],
    /// Upper bound of |v|^2 over species s (exact after [`State::refresh_bounds`], raised by collisions).
    pub vmax2: [f64; 2],
}

impl<const D: usize> State<D> {
    /// Maxwellian start: every component N(0, T/m_s).
    pub fn maxwellian(counts: [usize; 2], mass: [f64; 2], temperature: f64, rng: &mut ChaCha8Rng) -> State<D> {
        let mut v: [Vec<[f64; D]>; 2] = [Vec::with_capacity(counts[0]), Vec::with_capacity(counts[1])];
        for s in 0..2 {
            let sd = (temperature / mass[s]).sqrt();
            for _ in 0..counts[s] {
                let mut u = [0.0; D];
                for c in u.iter_mut() {
                    let z: f64 = StandardNormal.sample(rng);
                    *c = sd * z;
                }
                v[s].push(u);
            }
        }
        let mut state = State { v, vmax2: [0.0; 2] };
        state.refresh_bounds();
        state
    }

    /// Recompute the exact speed bounds.
    pub fn refresh_bounds(&mut self) {
        for s in 0..2 {
            self.vmax2[s] = self.v[s].iter().map(norm2).fold(0.0, f64::max);
        }
    }

    /// Centre-of-mass velocity V = sum_s m_s sum_k v_k / M.
    #[allow(clippy::needless_range_loop)] // parallel per-species arrays
    pub fn centre_of_mass(&self, mass: [f64; 2]) -> [f64; D] {
        let mut p = [0.0; D];
        let mut total = 0.0;
        for s in 0..2 {
            let mut ps = [0.0; D];
            for u in &self.v[s] {
                for k in 0..D {
                    ps[k] += u[k];
                }
            }
            for k in 0..D {
                p[k] += mass[s] * ps[k];
            }
            total += mass[s] * self.v[s].len() as f64;
        }
        p.map(|x| x / total)
    }

    /// Power sums sum |v - V|^{2k} (k = 1, 2, 3) of both species relative to the centre of mass.
    pub fn peculiar_sums(&self, mass: [f64; 2]) -> [[f64; 3]; 2] {
        let vcm = self.centre_of_mass(mass);
        [0, 1].map(|s| {
            let mut p = [0.0; 3];
            for u in &self.v[s] {
                let mut w = 0.0;
                for k in 0..D {
                    w += (u[k] - vcm[k]) * (u[k] - vcm[k]);
                }
                p[0] += w;
                p[1] += w * w;
                p[2] += w * w * w;
            }
            p
        })
    }

    /// Every component finite.
    pub fn is_finite(&self) -> bool {
        self.v.iter().all(|vs| vs.iter().all(|u| u.iter().all(|c| c.is_finite())))
    }
}

/// |u|^2.
#[inline(always)]
pub fn norm2<const D: usize>(u: &[f64; D]) -> f64 {
    let mut s = 0.0;
    for c in u {
        s += c * c;
    }
    s
}
