//! The bath half of the operator splitting: the exact Ornstein-Uhlenbeck step of the Fokker-Planck operator
//! eq. (10) [eq:10] (`Bath::ornstein_uhlenbeck_factors`), the MD kick of eqs. (5) [eq:5], (v1)-(v2)
//! (`Bath::kick_factors`, with the scene's noise kind), and, without a bath, the rescaling to fixed
//! temperature that turns the homogeneous cooling state into a stationary one in scaled variables.
//!
//! The exact step v -> a v + s N(0, 1) per component is the exact transition kernel of eq. (10) over dt for
//! any dt; the only time-step error of `bath_step = "exact"` is the splitting error. Strang splitting
//! B(dt/2) C(dt) B(dt/2), with the half steps of consecutive steps merged (B(dt/2) B(dt/2) = B(dt) exactly,
//! the OU kernels form a semigroup), has a local error O(dt^3) and a global (steady-state) error O(dt^2).
//!
//! Rescaling (no bath): the collision operator is homogeneous of degree one in the velocity scale (rate
//! proportional to |g|, rule linear in the velocities), so a uniform rescaling commutes with it up to a change
//! of the time variable; the shape of the distribution after a given number of collisions per particle does
//! not depend on when the rescaling is done. The stationary scaled distribution is therefore the exact HCS
//! scaling solution for any rescaling interval.

use rand::{Rng, RngExt};
use rand_chacha::ChaCha8Rng;

use super::gaussian::Ziggurat;
use super::state::{State, norm2};
use crate::bath::Bath;
use crate::bath::NoiseKind;

/// Per-species factors (a_s, s_s): v -> a v + s w, w of the given noise kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear {
    pub decay: [f64; 2],
    pub amplitude: [f64; 2],
    pub noise: NoiseKind,
}

impl Linear {
    /// The exact OU step of eq. (10) over `dt` (Gaussian noise).
    pub fn ornstein_uhlenbeck(bath: &Bath, mass: [f64; 2], dt: f64) -> Linear {
        let f = [bath.ornstein_uhlenbeck_factors(mass[0], dt), bath.ornstein_uhlenbeck_factors(mass[1], dt)];
        Linear { decay: [f[0].0, f[1].0], amplitude: [f[0].1, f[1].1], noise: NoiseKind::Gaussian }
    }

    /// The kick of eqs. (v1)-(v2) with interval `dt` and noise `noise`.
    pub fn kick(bath: &Bath, mass: [f64; 2], dt: f64, noise: NoiseKind) -> Linear {
        let f = [bath.kick_factors(mass[0], dt), bath.kick_factors(mass[1], dt)];
        Linear { decay: [f[0].0, f[1].0], amplitude: [f[0].1, f[1].1], noise }
    }

    /// Apply to every particle, then recompute the exact speed bounds.
    pub fn apply<const D: usize>(&self, state: &mut State<D>, rng: &mut ChaCha8Rng) {
        // One loop per noise kind, so the draw is inlined without a branch per component.
        match self.noise {
            NoiseKind::Gaussian => {
                let z = Ziggurat::get();
                self.apply_with(state, rng, |r| z.sample(r))
            }
            NoiseKind::Uniform => self.apply_with(state, rng, |r| 3f64.sqrt() * (2.0 * r.random::<f64>() - 1.0)),
            NoiseKind::PaperUniform => self.apply_with(state, rng, |r| {
                let x = r.next_u64();
                2.0 * ((x >> 11) as f64 * (1.0 / (1u64 << 53) as f64)) - 1.0
            }),
        }
    }

    #[inline(always)]
    fn apply_with<const D: usize>(
        &self,
        state: &mut State<D>,
        rng: &mut ChaCha8Rng,
        draw: impl Fn(&mut ChaCha8Rng) -> f64,
    ) {
        for s in 0..2 {
            let (a, b) = (self.decay[s], self.amplitude[s]);
            let mut vmax2: f64 = 0.0;
            for u in state.v[s].iter_mut() {
                // |v|^2 from the new components in registers (reading back the stored ones stalls).
                let mut v2 = 0.0;
                for c in u.iter_mut() {
                    let x = a * *c + b * draw(rng);
                    *c = x;
                    v2 += x * x;
                }
                vmax2 = vmax2.max(v2);
            }
            state.vmax2[s] = vmax2;
        }
    }
}

/// E[|a v + s w|^{2k} | v] for k = 1, 2, 3, w ~ N(0, 1) per component in d dimensions, from q = a^2 |v|^2
/// and t = s^2: |a v + s w|^2 / s^2 is a noncentral chi-square with d degrees of freedom and noncentrality
/// q/t, whose cumulants are kappa_n = 2^{n-1} (n-1)! (d + n q/t), so
/// E|x|^2 = q + d t, E|x|^4 = q^2 + (2d + 4) q t + d(d + 2) t^2,
/// E|x|^6 = (dt + q)^3 + 6 t (dt + q)(dt + 2q) + 8 t^2 (dt + 3q) (no division: exact also for t = 0).
#[inline(always)]
pub fn conditional_powers(q: f64, t: f64, d: f64) -> [f64; 3] {
    let m = d * t + q;
    [
        m,
        q * q + (2.0 * d + 4.0) * q * t + d * (d + 2.0) * t * t,
        m * m * m + 6.0 * t * m * (m + q) + 8.0 * t * t * (m + 2.0 * q),
    ]
}

impl Linear {
    /// The exact OU step (Gaussian noise) fused with the sample of the step: returns, per species, the
    /// conditional expectations E[S_k | v] (k = 1, 2, 3; S_k = sum |x - X|^{2k}, X the centre of mass) of the
    /// power sums at the middle of this bath step, i.e. after `mid` (the half step) applied to the velocities
    /// before the step: the symmetric point of the Strang step, where the O(dt^2) scheme is to be sampled.
    ///
    /// After the half step x_i = a_i v_i + s_i w_i, so x_i - X = (a_i v_i - X̄) + (s_i w_i - sum_j μ_j s_j w_j)
    /// with X̄ = sum_j μ_j a_j v_j (μ_j = m_j / M): a Gaussian of per-component variance
    /// t'_i = s_i² (1 - 2μ_i) + sum_j μ_j² s_j² about a known centre, so [`conditional_powers`] applies with
    /// q = |a_i v_i - X̄|² and t = t'_i. These are unbiased estimators of the centre-of-mass-frame power sums at
    /// that point (E[E[S | v]] = E[S]) with the variance of the half step's noise removed (Rao-Blackwell), and
    /// they cost no random numbers.
    #[allow(clippy::needless_range_loop)] // parallel per-species arrays
    pub fn apply_sampled<const D: usize>(
        &self,
        state: &mut State<D>,
        rng: &mut ChaCha8Rng,
        mid: &Linear,
        mass: [f64; 2],
    ) -> [[f64; 3]; 2] {
        debug_assert_eq!(self.noise, NoiseKind::Gaussian);
        let z = Ziggurat::get();
        let d = D as f64;
        let counts = [state.v[0].len() as f64, state.v[1].len() as f64];
        let total = mass[0] * counts[0] + mass[1] * counts[1];
        let mu = [mass[0] / total, mass[1] / total];
        let mut centre = [0.0; D];
        for s in 0..2 {
            let w = mu[s] * mid.decay[s];
            for u in &state.v[s] {
                for k in 0..D {
                    centre[k] += w * u[k];
                }
            }
        }
        let t_mid = [0, 1].map(|s| mid.amplitude[s] * mid.amplitude[s]);
        let shared: f64 = (0..2).map(|s| counts[s] * mu[s] * mu[s] * t_mid[s]).sum();
        let mut sums = [[0.0; 3]; 2];
        for s in 0..2 {
            let (a, b) = (self.decay[s], self.amplitude[s]);
            let am = mid.decay[s];
            let t = t_mid[s] * (1.0 - 2.0 * mu[s]) + shared;
            let mut vmax2: f64 = 0.0;
            let mut acc = [0.0; 3];
            for u in state.v[s].iter_mut() {
                let mut q = 0.0;
                let mut v2 = 0.0;
                for (c, x0) in u.iter_mut().zip(&centre) {
                    let y = am * *c - x0;
                    q += y * y;
                    let x = a * *c + b * z.sample(rng);
                    *c = x;
                    v2 += x * x;
                }
                let p = conditional_powers(q, t, d);
                acc[0] += p[0];
                acc[1] += p[1];
                acc[2] += p[2];
                vmax2 = vmax2.max(v2);
            }
            state.vmax2[s] = vmax2;
            sums[s] = acc;
        }
        sums
    }
}

/// Remove the centre-of-mass velocity, then rescale every velocity by sqrt(target / T),
/// T = sum_s m_s sum |v|^2 / (d N): the granular temperature (eq. temp) becomes `target`. Collisions conserve
/// the total momentum, and the rescaling would amplify it (and its rounding errors) by e^{zeta t / 2}, so
/// without a bath the velocities are kept in the centre-of-mass frame. The speed bounds are recomputed.
/// Returns T before the rescaling.
#[allow(clippy::needless_range_loop)] // parallel per-species arrays
pub fn rescale<const D: usize>(state: &mut State<D>, mass: [f64; 2], target: f64) -> f64 {
    let n = (state.v[0].len() + state.v[1].len()) as f64;
    let mut p = [0.0; D];
    let mut total_mass = 0.0;
    for s in 0..2 {
        for u in &state.v[s] {
            for k in 0..D {
                p[k] += mass[s] * u[k];
            }
        }
        total_mass += mass[s] * state.v[s].len() as f64;
    }
    let vcm = p.map(|x| x / total_mass);
    let mut e = 0.0;
    for s in 0..2 {
        let mut es = 0.0;
        for u in state.v[s].iter_mut() {
            for k in 0..D {
                u[k] -= vcm[k];
            }
            es += norm2(u);
        }
        e += mass[s] * es;
    }
    let t = e / (D as f64 * n);
    let f = (target / t).sqrt();
    for s in 0..2 {
        let mut vmax2: f64 = 0.0;
        for u in state.v[s].iter_mut() {
            for c in u.iter_mut() {
                *c *= f;
            }
            vmax2 = vmax2.max(norm2(u));
        }
        state.vmax2[s] = vmax2;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// The closed-form conditional moments against the sample moments of |a v + s w|^2 over 10^6 draws of w
    /// (d = 3, a = 0.9, s = 0.4, |v|^2 = 2): each within 4.5 standard errors, the smallest deviation seen is
    /// a few 10^-3 relative; the noncentral term with a wrong coefficient (2d + 2 for 2d + 4) must fail.
    #[test]
    fn conditional_powers_match_sampled_moments() {
        let z = Ziggurat::get();
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let (a, s) = (0.9, 0.4);
        let v = [1.0, -0.8, 0.6];
        let r: f64 = v.iter().map(|c| c * c).sum();
        let n = 1_000_000;
        let mut vals = [Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n)];
        for _ in 0..n {
            let x2: f64 = v.iter().map(|c| (a * c + s * z.sample(&mut rng)).powi(2)).sum();
            vals[0].push(x2);
            vals[1].push(x2 * x2);
            vals[2].push(x2 * x2 * x2);
        }
        let exact = conditional_powers(a * a * r, s * s, 3.0);
        for k in 0..3 {
            let e = crate::stats::Estimate::from_independent(&vals[k]);
            assert!(e.z(exact[k]).abs() < 4.5, "k = {}: {e:?} vs {}", k + 1, exact[k]);
        }
        let (q, t, d) = (a * a * r, s * s, 3.0);
        let wrong = q * q + (2.0 * d + 2.0) * q * t + d * (d + 2.0) * t * t;
        let e = crate::stats::Estimate::from_independent(&vals[1]);
        assert!(e.z(wrong).abs() > 4.5, "{e:?} vs wrong {wrong}");
        // t = 0: the deterministic power.
        assert_eq!(conditional_powers(2.0, 0.0, 3.0), [2.0, 4.0, 8.0]);
    }
}
