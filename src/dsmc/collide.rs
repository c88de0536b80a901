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
//! Majorant: |g_ab| <= |v_a| + |v_b| <= G_ij = vmax_i + vmax_j, with vmax_s a rigorous bound of the speeds of
//! species s (recomputed after every bath step, raised when a collision produces a faster particle).
//! Candidates arrive at total rate R = sum_types P_ij w_ij G_ij (P_ij the number of pairs); a candidate picks
//! a type with probability P_ij w_ij G_ij / R, a uniform pair of that type, and is accepted with probability
//! |g|/G_ij (the test (u G)^2 < |g|^2 needs no square root). Thinning a Poisson process this way is exact;
//! when a bound rises, R is recomputed for the rest of the interval (memorylessness). The collision rule is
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
        Collider { counts: spec.counts, pair_rate, factor, exponent: 2.0 / (spec.dimension as f64 - 1.0) }
    }

    /// Expected collisions per unit time of each pair type for a state with the given mean relative speeds
    /// (for checks): P_t w_t <|g|>_t.
    pub fn pair_rate(&self) -> [f64; 3] {
        self.pair_rate
    }

    /// Run the collision process for a time `duration` (code units).
    pub fn advance<const D: usize>(&self, state: &mut State<D>, rng: &mut ChaCha8Rng, duration: f64) -> Tally {
        let mut tally = Tally::default();
        let mut bound = [state.vmax2[0].sqrt(), state.vmax2[1].sqrt()];
        let mut cum = [0.0; 3];
        let mut gmax = [0.0; 3];
        let mut total = self.rates(bound, &mut cum, &mut gmax);
        // No possible collision, or a non-finite velocity (reported by the caller's finiteness check).
        if !(total > 0.0 && total.is_finite()) {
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
            let ty = if u < cum[0] {
                0
            } else if u < cum[1] {
                1
            } else {
                2
            };
            let lo = if ty == 0 { 0.0 } else { cum[ty - 1] };
            // Uniform in [0, 1) again, from the position inside the chosen type's interval.
            let accept = (u - lo) / (cum[ty] - lo);
            let (i, j) = TYPES[ty];
            let (a, b) = if i == j { self.like_pair(i, rng) } else { pair(rng, self.counts[0], self.counts[1]) };
            let va = state.v[i][a];
            let vb = state.v[j][b];
            let mut g = [0.0; D];
            for k in 0..D {
                g[k] = va[k] - vb[k];
            }
            let g2 = norm2(&g);
            let ag = accept * gmax[ty];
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
            let (fa, fb) = self.factor[ty];
            let mut na = va;
            let mut nb = vb;
            for k in 0..D {
                na[k] -= fa * dv[k];
                nb[k] += fb * dv[k];
            }
            let (ea0, eb0) = (norm2(&va), norm2(&vb));
            let (ea1, eb1) = (norm2(&na), norm2(&nb));
            tally.energy[i] += ea1 - ea0;
            tally.energy[j] += eb1 - eb0;
            state.v[i][a] = na;
            state.v[j][b] = nb;
            tally.collisions += 1;
            let mut raised = false;
            if ea1 > state.vmax2[i] {
                state.vmax2[i] = ea1;
                raised = true;
            }
            if eb1 > state.vmax2[j] {
                state.vmax2[j] = eb1;
                raised = true;
            }
            if raised {
                bound = [state.vmax2[0].sqrt(), state.vmax2[1].sqrt()];
                total = self.rates(bound, &mut cum, &mut gmax);
            }
        }
        tally
    }

    /// Cumulative candidate rates of the three types for speed bounds `bound`; returns the total.
    fn rates(&self, bound: [f64; 2], cum: &mut [f64; 3], gmax: &mut [f64; 3]) -> f64 {
        let mut acc = 0.0;
        for (t, &(i, j)) in TYPES.iter().enumerate() {
            gmax[t] = bound[i] + bound[j];
            let like_ok = i != j || self.counts[i] >= 2;
            if like_ok {
                acc += self.pair_rate[t] * gmax[t];
            }
            cum[t] = acc;
        }
        acc
    }

    /// A uniform unordered pair of distinct particles of species s.
    #[inline]
    fn like_pair(&self, s: usize, rng: &mut ChaCha8Rng) -> (usize, usize) {
        let n = self.counts[s];
        let (a, mut b) = pair(rng, n, n - 1);
        if b >= a {
            b += 1;
        }
        (a, b)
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

/// Uniform integer in 0..n (n < 2^32), unbiased.
#[inline(always)]
#[cfg(test)]
fn index(rng: &mut ChaCha8Rng, n: usize) -> usize {
    loop {
        if let Some(k) = lemire(rng.next_u64() >> 32, n as u64) {
            return k;
        }
    }
}

/// Two independent uniform integers in 0..n and 0..m from the two halves of one 64-bit word (unbiased; a
/// rejected half draws a fresh word for that index only).
#[inline(always)]
fn pair(rng: &mut ChaCha8Rng, n: usize, m: usize) -> (usize, usize) {
    let x = rng.next_u64();
    let a = match lemire(x >> 32, n as u64) {
        Some(a) => a,
        None => loop {
            if let Some(a) = lemire(rng.next_u64() >> 32, n as u64) {
                break a;
            }
        },
    };
    let b = match lemire(x & 0xffff_ffff, m as u64) {
        Some(b) => b,
        None => loop {
            if let Some(b) = lemire(rng.next_u64() >> 32, m as u64) {
                break b;
            }
        },
    };
    (a, b)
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
            seen[index(&mut rng, 7)] += 1;
        }
        assert!(seen.iter().all(|&c| c > 800 && c < 1200), "{seen:?}");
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
