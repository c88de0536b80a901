//! The collision step: the Enskog-Boltzmann collision operator eq. (2) [eq:2] of a homogeneous state, as an
//! exact-rate (majorant, "null-collision") jump process over a time interval.
//!
//! Rates (derivation in docs/dsmc.md). In the kinetic equation a particle of species i collides with species
//! j at rate n_j K_ij |g| for relative velocity g, with K_ij = g_ij sigma_ij^{d-1} B_d
//! ([`super::spec::solid_angle_factor`]); given the collision, the apse line s has density (s.g_hat)/B_d on
//! the hemisphere s.g > 0. With N_i simulated particles in a volume V = N/n, an unordered pair (a, b) of
//! species (i, j) collides at rate w_ij |g_ab| with w_ij = K_ij / V for i != j and
//! w_ii = K_ii N_i / ((N_i - 1) V), so that every particle sees exactly the kinetic equation's collision
//! frequency (the N_i - 1 is the like-pair count per particle; the 1/2 for like pairs is the unordered pair).
//!
//! Majorant (per-particle speeds; derivation in docs/dsmc.md). |g_ab| <= |v_a| + |v_b|. The pair majorant
//! w_ij (|v_a| + |v_b|) splits into two terms, each the rate of a sub-process that picks one particle with
//! probability proportional to its speed and the other uniformly: sub-process (i, j) picks a of species i
//! with probability |v_a| / S_i (S_i = sum of the speeds of species i; uniform proposals accepted with
//! probability |v_a| / vmax_i, vmax_i a rigorous bound) and a uniform partner b of species j (b != a for
//! i = j), at total rate c_ij S_i with c_ii = 2 P_ii w_ii / N_i, c_ij = P_ij w_ij / N_i (i != j). Summed
//! over the sub-processes every unordered pair is proposed at rate w_ij (|v_a| + |v_b|) exactly; a candidate
//! is accepted with probability |g|/(|v_a| + |v_b|) (the test (u G)^2 < |g|^2), so every pair collides at
//! rate w_ij |g_ab|: thinning a Poisson process is exact. The S_i are computed in every pass over all
//! particles (bath, rescaling, start) and updated with each collision; the rates are recomputed after every
//! collision for the rest of the interval (memorylessness). The collision rule is
//! the direct one (inverse of eq. (3) [eq:3]): v_a' = v_a - mu_ji (1 + alpha_ij)(s.g) s,
//! v_b' = v_b + mu_ij (1 + alpha_ij)(s.g) s.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Exp1, StandardNormal};

use super::spec::Spec;
use super::state::{State, norm2};

/// Pair types in the order 11, 22, 12.
const TYPES: [(usize, usize); 3] = [(0, 0), (1, 1), (0, 1)];

/// State-independent constants of the collision step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collider {
    counts: [usize; 2],
    /// P_t w_t per pair type: the candidate rate per unit majorant speed.
    pair_rate: [f64; 3],
    /// Candidate rate per unit of S_i = sum of the speeds of species i, of the four sub-processes (weighted
    /// species i = p / 2, partner like for even p, unlike for odd p): 2 P_ii w_ii / N_i and P_12 w_12 / N_i.
    coef: [f64; 4],
    /// (1 + alpha_ij) mu_ji, (1 + alpha_ij) mu_ij per type (factors for a and b).
    factor: [(f64, f64); 3],
    /// 2/(d-1), the exponent of y = 1 - (s.g_hat)^2 = u^{2/(d-1)}.
    exponent: f64,
}

/// What one collision step did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tally {
    pub collisions: u64,
    pub candidates: u64,
    /// Change of the sum of |v|^2 over species s in collisions (times m_s/2: the kinetic energy gained;
    /// negative: lost).
    pub energy: [f64; 2],
}

impl Tally {
    pub fn add(&mut self, other: &Tally) {
        self.collisions += other.collisions;
        self.candidates += other.candidates;
        self.energy[0] += other.energy[0];
        self.energy[1] += other.energy[1];
    }
}

impl Collider {
    pub fn new(spec: &Spec) -> Collider {
        let n = spec.counts.map(|c| c as f64);
        let volume = (n[0] + n[1]) / spec.number_density;
        let mut pair_rate = [0.0; 3];
        let mut factor = [(0.0, 0.0); 3];
        for (t, &(i, j)) in TYPES.iter().enumerate() {
            let k = spec.kernel[i][j];
            pair_rate[t] = if i == j {
                // P_ii w_ii = N_i (N_i - 1)/2 * K N_i / ((N_i - 1) V) = N_i^2 K / (2V).
                n[i] * n[i] * k / (2.0 * volume)
            } else {
                n[i] * n[j] * k / volume
            };
            let (mi, mj) = (spec.mass[i], spec.mass[j]);
            let a = 1.0 + spec.alpha[i][j];
            factor[t] = (a * mj / (mi + mj), a * mi / (mi + mj));
        }
        let per = |rate: f64, count: usize| if count > 0 { rate / count as f64 } else { 0.0 };
        let like = |s: usize| if spec.counts[s] >= 2 { 2.0 * per(pair_rate[s], spec.counts[s]) } else { 0.0 };
        let coef = [like(0), per(pair_rate[2], spec.counts[0]), like(1), per(pair_rate[2], spec.counts[1])];
        Collider { counts: spec.counts, pair_rate, coef, factor, exponent: 2.0 / (spec.dimension as f64 - 1.0) }
    }

    /// Expected collisions per unit time of each pair type for a state with the given mean relative speeds
    /// (for checks): P_t w_t <|g|>_t.
    pub fn pair_rate(&self) -> [f64; 3] {
        self.pair_rate
    }

    /// Run the collision process for a time `duration` (code units).
    pub fn advance<const D: usize>(&self, state: &mut State<D>, rng: &mut ChaCha8Rng, duration: f64) -> Tally {
        let mut tally = Tally::default();
        let mut vmax = [state.vmax2[0].sqrt(), state.vmax2[1].sqrt()];
        let mut sum = state.speed_sum;
        let mut cum = [0.0; 4];
        let mut total = self.rates(sum, &mut cum);
        // No possible collision, or a non-finite velocity (reported by the caller's finiteness check).
        if !(total > 0.0 && total.is_finite() && vmax[0].is_finite() && vmax[1].is_finite()) {
            return tally;
        }
        let mut t = 0.0;
        loop {
            let e: f64 = Exp1.sample(rng);
            t += e / total;
            if t > duration {
                break;
            }
            tally.candidates += 1;
            let u = unit(rng.next_u64()) * total;
            let p = if u < cum[0] {
                0
            } else if u < cum[1] {
                1
            } else if u < cum[2] {
                2
            } else {
                3
            };
            let lo = if p == 0 { 0.0 } else { cum[p - 1] };
            // Uniform in [0, 1) again, from the position inside the chosen sub-process's interval.
            let accept = (u - lo) / (cum[p] - lo);
            // Sub-process p: the weighted particle a is of species i = p / 2, its partner like (p even) or not.
            let i = p >> 1;
            let j = if p & 1 == 0 { i } else { 1 - i };
            let (a, va, ea0) = self.speed_weighted(state, i, vmax[i], rng);
            let b = if i == j {
                let mut b = uniform(rng, self.counts[i] - 1);
                if b >= a {
                    b += 1;
                }
                b
            } else {
                uniform(rng, self.counts[j])
            };
            let vb = state.v[j][b];
            let eb0 = norm2(&vb);
            let mut g = [0.0; D];
            for k in 0..D {
                g[k] = va[k] - vb[k];
            }
            let g2 = norm2(&g);
            let (sa, sb) = (ea0.sqrt(), eb0.sqrt());
            let ag = accept * (sa + sb);
            if ag * ag >= g2 {
                continue;
            }
            // Accepted: the apse line s with density (s.g_hat) on the hemisphere.
            let gn = g2.sqrt();
            let y = match D {
                2 => {
                    let w = unit(rng.next_u64());
                    w * w
                }
                3 => unit(rng.next_u64()),
                _ => unit(rng.next_u64()).powf(self.exponent),
            };
            let cos = (1.0 - y).sqrt();
            let sin = y.sqrt();
            let perp = perpendicular(&g, gn, rng);
            // s = cos g_hat + sin e_perp; (s.g) = cos |g|; impulse (s.g) s = cos |g| s.
            let mut dv = [0.0; D];
            for k in 0..D {
                let s = cos * g[k] / gn + sin * perp[k];
                dv[k] = cos * gn * s;
            }
            let ty = if i == j { i } else { 2 };
            let (fa, fb) = if i <= j { self.factor[ty] } else { (self.factor[ty].1, self.factor[ty].0) };
            let mut na = va;
            let mut nb = vb;
            for k in 0..D {
                na[k] -= fa * dv[k];
                nb[k] += fb * dv[k];
            }
            let (ea1, eb1) = (norm2(&na), norm2(&nb));
            tally.energy[i] += ea1 - ea0;
            tally.energy[j] += eb1 - eb0;
            state.v[i][a] = na;
            state.v[j][b] = nb;
            tally.collisions += 1;
            sum[i] += ea1.sqrt() - sa;
            sum[j] += eb1.sqrt() - sb;
            if ea1 > state.vmax2[i] {
                state.vmax2[i] = ea1;
                vmax[i] = ea1.sqrt();
            }
            if eb1 > state.vmax2[j] {
                state.vmax2[j] = eb1;
                vmax[j] = eb1.sqrt();
            }
            total = self.rates(sum, &mut cum);
        }
        state.speed_sum = sum;
        tally
    }

    /// A particle of species s with probability |v_a| / S_s: uniform proposals accepted with probability
    /// |v_a| / vmax_s (the acceptance uniform has 32 bits: the weight is rounded by at most 2^-33 vmax_s).
    /// Returns the index, its velocity and |v_a|^2.
    #[inline(always)]
    fn speed_weighted<const D: usize>(
        &self,
        state: &State<D>,
        s: usize,
        vmax: f64,
        rng: &mut ChaCha8Rng,
    ) -> (usize, [f64; D], f64) {
        let n = self.counts[s] as u64;
        let scale = vmax * (1.0 / (1u64 << 32) as f64);
        loop {
            let x = rng.next_u64();
            let Some(a) = lemire(x >> 32, n) else { continue };
            let v = state.v[s][a];
            let v2 = norm2(&v);
            let r = ((x & 0xffff_ffff) as f64 + 0.5) * scale;
            if r * r < v2 {
                return (a, v, v2);
            }
        }
    }

    /// Cumulative candidate rates of the four sub-processes for the speed sums `sum`; returns the total.
    fn rates(&self, sum: [f64; 2], cum: &mut [f64; 4]) -> f64 {
        let mut acc = 0.0;
        for (p, c) in cum.iter_mut().enumerate() {
            acc += self.coef[p] * sum[p >> 1];
            *c = acc;
        }
        acc
    }
}

/// Uniform in [0, 1) from the top 53 bits.
#[inline(always)]
fn unit(x: u64) -> f64 {
    (x >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Lemire's multiply-and-reject on a 32-bit word: `Some(uniform in 0..n)` (n < 2^32), or `None` (reject,
/// probability < n / 2^32) so that the accepted values are exactly uniform.
#[inline(always)]
fn lemire(x: u64, n: u64) -> Option<usize> {
    let m = x * n;
    let low = m & 0xffff_ffff;
    if low >= n || low >= ((1u64 << 32) - n) % n { Some((m >> 32) as usize) } else { None }
}

/// Uniform integer in 0..n (0 < n < 2^32), unbiased.
#[inline(always)]
fn uniform(rng: &mut ChaCha8Rng, n: usize) -> usize {
    loop {
        if let Some(k) = lemire(rng.next_u64() >> 32, n as u64) {
            return k;
        }
    }
}

/// A uniform unit vector perpendicular to g (|g| = gn > 0): a Gaussian vector with its g-component removed.
#[inline]
fn perpendicular<const D: usize>(g: &[f64; D], gn: f64, rng: &mut ChaCha8Rng) -> [f64; D] {
    loop {
        let mut z = [0.0; D];
        for c in z.iter_mut() {
            *c = StandardNormal.sample(rng);
        }
        let mut dot = 0.0;
        for k in 0..D {
            dot += z[k] * g[k];
        }
        let p = dot / (gn * gn);
        for k in 0..D {
            z[k] -= p * g[k];
        }
        let zn = norm2(&z);
        if zn > 1e-24 {
            let r = zn.sqrt().recip();
            for c in z.iter_mut() {
                *c *= r;
            }
            return z;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn index_is_in_range_and_covers() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut seen = [0u32; 7];
        for _ in 0..7000 {
            seen[uniform(&mut rng, 7)] += 1;
        }
        assert!(seen.iter().all(|&c| c > 800 && c < 1200), "{seen:?}");
    }

    /// After many collisions the running speed sums and bounds that set the candidate rates still match
    /// the velocities (the rates stay those of the kinetic equation).
    #[test]
    fn speed_sums_and_bounds_follow_the_collisions() {
        let mut scene = crate::scene::Scene::default_scene();
        scene.dsmc = Some(crate::scene::DsmcRecord { particles: 500, ..Default::default() });
        let spec = scene.dsmc_spec().unwrap();
        let collider = Collider::new(&spec);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut state: State<3> = State::maxwellian(spec.counts, spec.mass, 1.0, &mut rng);
        let tally = collider.advance(&mut state, &mut rng, 5.0);
        assert!(tally.collisions > 2000, "{tally:?}");
        let carried = (state.speed_sum, state.vmax2);
        state.refresh_bounds();
        for s in 0..2 {
            let rel = (carried.0[s] - state.speed_sum[s]).abs() / state.speed_sum[s];
            assert!(rel < 1e-12, "species {s}: speed sum off by {rel:e}");
            assert!(carried.1[s] >= state.vmax2[s], "species {s}: bound below the fastest particle");
        }
    }

    #[test]
    fn perpendicular_is_unit_and_orthogonal() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let g = [0.3, -1.2, 2.0];
        let gn = norm2(&g).sqrt();
        for _ in 0..100 {
            let p = perpendicular(&g, gn, &mut rng);
            assert!((norm2(&p) - 1.0).abs() < 1e-12);
            assert!((p[0] * g[0] + p[1] * g[1] + p[2] * g[2]).abs() < 1e-12);
        }
    }
}
