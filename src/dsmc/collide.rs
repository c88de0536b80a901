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
//! Majorant (speed classes; derivation in docs/dsmc.md). |g_ab| <= |v_a| + |v_b| <= B_a + B_b, with B_k the
//! bound of particle k's speed class (half-octave classes of |v|^2 per species, [`Classes`]; the top class
//! bound is the largest speed it has held). The pair majorant w_ij (B_a + B_b) splits into two terms, each
//! the rate of a sub-process that picks one particle with probability proportional to its class bound and
//! the other uniformly: sub-process (i, j) picks a of species i with probability B_a / S_i
//! (S_i = sum_c N_c B_c: a class c with probability N_c B_c / S_i, then a uniform member) and a uniform
//! partner b of species j (b != a for i = j), at total rate c_ij S_i with c_ii = 2 P_ii w_ii / N_i,
//! c_ij = P_ij w_ij / N_i (i != j). Summed over the sub-processes, every unordered pair is proposed at rate
//! w_ij (B_a + B_b) exactly; a candidate is accepted with probability |g|/(B_a + B_b) (the test
//! (u G)^2 < |g|^2 needs no square root), so every pair collides at rate w_ij |g_ab|: thinning a Poisson
//! process is exact. When a collision moves a particle to another class (or raises the top bound), the S_i
//! and the rates are recomputed for the rest of the interval (memorylessness). The classes are rebuilt from
//! the velocities at the start of every step. The collision rule is
//! the direct one (inverse of eq. (3) [eq:3]): v_a' = v_a - mu_ji (1 + alpha_ij)(s.g) s,
//! v_b' = v_b + mu_ij (1 + alpha_ij)(s.g) s.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Exp1, StandardNormal};

use super::spec::Spec;
use super::state::{State, norm2};

/// Pair types in the order 11, 22, 12.
const TYPES: [(usize, usize); 3] = [(0, 0), (1, 1), (0, 1)];

/// The collision step: state-independent constants and the speed-class scratch of each species.
#[derive(Debug, Clone, PartialEq)]
pub struct Collider {
    pub(super) counts: [usize; 2],
    /// P_t w_t per pair type: the candidate rate per unit majorant speed.
    pub(super) pair_rate: [f64; 3],
    /// Candidate rate per unit of S_i of the four sub-processes (weighted species i = p / 2, partner like
    /// for even p, unlike for odd p): 2 P_ii w_ii / N_i and P_12 w_12 / N_i.
    pub(super) coef: [f64; 4],
    /// (1 + alpha_ij) mu_ji, (1 + alpha_ij) mu_ij per type (factors for a and b).
    pub(super) factor: [(f64, f64); 3],
    /// 2/(d-1), the exponent of y = 1 - (s.g_hat)^2 = u^{2/(d-1)}.
    pub(super) exponent: f64,
    classes: [Classes; 2],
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
        Collider {
            counts: spec.counts,
            pair_rate,
            coef,
            factor,
            exponent: 2.0 / (spec.dimension as f64 - 1.0),
            classes: [Classes::new(), Classes::new()],
        }
    }

    /// Expected collisions per unit time of each pair type for a state with the given mean relative speeds
    /// (for checks): P_t w_t <|g|>_t.
    pub fn pair_rate(&self) -> [f64; 3] {
        self.pair_rate
    }

    /// Run the collision process for a time `duration` (code units).
    pub fn advance<const D: usize>(&mut self, state: &mut State<D>, rng: &mut ChaCha8Rng, duration: f64) -> Tally {
        let mut tally = Tally::default();
        if !(state.vmax2[0].is_finite() && state.vmax2[1].is_finite()) {
            // A non-finite velocity: reported by the caller's finiteness check.
            return tally;
        }
        for s in 0..2 {
            self.classes[s].rebuild(&state.v[s], state.vmax2[s]);
        }
        let mut cum = [0.0; 4];
        let mut total = self.rates(&mut cum);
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
            // One uniform chooses the sub-process, the class, the member and the acceptance in turn: each
            // stage rescales the position inside the interval it fell in to a fresh uniform.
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
            // Sub-process p: the weighted particle is of species p / 2, its partner like (p even) or unlike.
            let i = p >> 1;
            let j = if p & 1 == 0 { i } else { 1 - i };
            let (a, frac) = self.classes[i].weighted((u - lo) / self.coef[p]);
            let b = if i == j {
                let mut b = uniform(rng, self.counts[i] - 1);
                if b >= a {
                    b += 1;
                }
                b
            } else {
                uniform(rng, self.counts[j])
            };
            let va = state.v[i][a];
            let vb = state.v[j][b];
            let mut g = [0.0; D];
            for k in 0..D {
                g[k] = va[k] - vb[k];
            }
            let g2 = norm2(&g);
            let ag = frac * (self.classes[i].bound_of(a) + self.classes[j].bound_of(b));
            if ag * ag >= g2 {
                continue;
            }
            let (mut na, mut nb) = (va, vb);
            self.scatter(i, j, &g, g2, &mut na, &mut nb, rng);
            let (ea0, eb0) = (norm2(&va), norm2(&vb));
            let (ea1, eb1) = (norm2(&na), norm2(&nb));
            tally.energy[i] += ea1 - ea0;
            tally.energy[j] += eb1 - eb0;
            state.v[i][a] = na;
            state.v[j][b] = nb;
            tally.collisions += 1;
            state.vmax2[i] = state.vmax2[i].max(ea1);
            state.vmax2[j] = state.vmax2[j].max(eb1);
            let moved_a = self.classes[i].place(a, ea1);
            let moved_b = self.classes[j].place(b, eb1);
            if moved_a || moved_b {
                if moved_a {
                    self.classes[i].resum();
                }
                if moved_b && (j != i || !moved_a) {
                    self.classes[j].resum();
                }
                total = self.rates(&mut cum);
            }
        }
        tally
    }

    /// Cumulative candidate rates of the four sub-processes for the current class sums; returns the total.
    fn rates(&self, cum: &mut [f64; 4]) -> f64 {
        let s = [self.classes[0].sum, self.classes[1].sum];
        let mut acc = 0.0;
        for (p, c) in cum.iter_mut().enumerate() {
            acc += self.coef[p] * s[p >> 1];
            *c = acc;
        }
        acc
    }
}

/// Number of speed classes per species: class 0 holds |v|^2 >= 3/4 of the reference, class c >= 1 the
/// half-octave below class c - 1 (edges 3/4, 1/2, 3/8, 1/4, ... of the reference), the last one everything
/// below its upper edge.
const CLASSES: usize = 20;

/// Relative margin on the class bounds: the class index is computed from |v|^2 / ref in floating point
/// (two roundings), so a speed may exceed its class edge by a few ulp.
const MARGIN: f64 = 1.0 + 1e-12;

/// The class of a particle with |v|^2 = v2 for class edges set by 1/ref = `inv_ref`: from the exponent and
/// first mantissa bit of x = v2 / ref.
#[inline(always)]
fn class_index(v2: f64, inv_ref: f64) -> usize {
    // For x in [0.75, 2) (bits >> 51) = 2045 (x in [0.75, 1)), 2046 or 2047; each step down is a half
    // octave. NaN or x >= 2 (a raised maximum) also lands in class 0.
    let h = ((v2 * inv_ref).to_bits() >> 51) as usize;
    2045usize.saturating_sub(h).min(CLASSES - 1)
}

/// The speed classes of one species: every particle belongs to one class c, whose bound B_c is >= its speed.
/// The particles are kept sorted by class in one array (class c is `order[start[c]..start[c + 1]]`), so a
/// rebuild is a counting sort and a move to a neighbouring class one swap at the class boundary. Rebuilt from
/// the velocities at the start of every collision step; kept exact through the step.
#[derive(Debug, Clone, PartialEq)]
struct Classes {
    /// The particles, sorted by class.
    order: Vec<u32>,
    /// Class c occupies `order[start[c]..start[c + 1]]`.
    start: [u32; CLASSES + 1],
    /// Class of each particle, and its position in `order`.
    class: Vec<u8>,
    pos: Vec<u32>,
    /// B_c, the speed bound of class c (class 0: the largest |v| it has held since the rebuild).
    bound: [f64; CLASSES],
    /// Squared bound of class 0.
    top2: f64,
    /// 1 / the reference |v|^2 that sets the class edges.
    inv_ref: f64,
    /// S = sum_c N_c B_c.
    sum: f64,
}

impl Classes {
    fn new() -> Classes {
        Classes {
            order: Vec::new(),
            start: [0; CLASSES + 1],
            class: Vec::new(),
            pos: Vec::new(),
            bound: [0.0; CLASSES],
            top2: 0.0,
            inv_ref: 0.0,
            sum: 0.0,
        }
    }

    /// The class of a particle with |v|^2 = v2: from the exponent and first mantissa bit of v2 / ref.
    #[inline(always)]
    fn class_of(&self, v2: f64) -> usize {
        class_index(v2, self.inv_ref)
    }

    /// Sort every particle of `v` into its class; `vmax2` (>= every |v|^2) sets the class edges.
    fn rebuild<const D: usize>(&mut self, v: &[[f64; D]], vmax2: f64) {
        let reference = if vmax2 > 0.0 { vmax2 } else { 1.0 };
        self.inv_ref = 1.0 / reference;
        self.top2 = vmax2;
        self.bound[0] = vmax2.sqrt() * MARGIN;
        for c in 1..CLASSES {
            // Upper edge of class c in units of ref: the float whose top 13 bits are 2046 - c.
            let edge = f64::from_bits(((2046 - c) as u64) << 51);
            self.bound[c] = (edge * reference).sqrt() * MARGIN;
        }
        let n = v.len();
        self.class.resize(n, 0);
        self.pos.resize(n, 0);
        self.order.resize(n, 0);
        let mut count = [0u32; CLASSES];
        for (u, slot) in v.iter().zip(self.class.iter_mut()) {
            let c = class_index(norm2(u), self.inv_ref);
            *slot = c as u8;
            count[c] += 1;
        }
        let mut next = [0u32; CLASSES];
        let mut acc = 0;
        for c in 0..CLASSES {
            self.start[c] = acc;
            next[c] = acc;
            acc += count[c];
        }
        self.start[CLASSES] = acc;
        for (k, (&c, pos)) in self.class.iter().zip(self.pos.iter_mut()).enumerate() {
            let p = &mut next[c as usize];
            self.order[*p as usize] = k as u32;
            *pos = *p;
            *p += 1;
        }
        self.resum();
    }

    /// Recompute S = sum_c N_c B_c.
    #[inline]
    fn resum(&mut self) {
        let mut s = 0.0;
        for c in 0..CLASSES {
            s += (self.start[c + 1] - self.start[c]) as f64 * self.bound[c];
        }
        self.sum = s;
    }

    /// B of particle k's class.
    #[inline(always)]
    fn bound_of(&self, k: usize) -> f64 {
        self.bound[self.class[k] as usize]
    }

    /// A particle chosen with probability B_{c(k)} / S from x uniform in [0, S), and the position inside
    /// its share rescaled to [0, 1) (a fresh uniform).
    #[inline(always)]
    fn weighted(&self, x: f64) -> (usize, f64) {
        let mut x = x;
        let mut c = 0;
        loop {
            let (lo, hi) = (self.start[c] as usize, self.start[c + 1] as usize);
            let n = hi - lo;
            let w = n as f64 * self.bound[c];
            if x < w || c == CLASSES - 1 {
                if n == 0 {
                    // Only reachable by rounding at the very end of the scan: take the last particle of the
                    // last non-empty class.
                    return (self.order[self.order.len() - 1] as usize, 0.5);
                }
                let y = x / self.bound[c];
                let k = (y as usize).min(n - 1);
                return (self.order[lo + k] as usize, (y - k as f64).clamp(0.0, 1.0));
            }
            x -= w;
            c += 1;
        }
    }

    /// Swap the particles at positions p and q of `order`.
    #[inline(always)]
    fn swap(&mut self, p: usize, q: usize) {
        let (a, b) = (self.order[p], self.order[q]);
        self.order[p] = b;
        self.order[q] = a;
        self.pos[b as usize] = p as u32;
        self.pos[a as usize] = q as u32;
    }

    /// Particle k now has |v|^2 = v2: move it to its class (raising B_0 if it is the fastest so far), one
    /// class boundary at a time. Returns whether S changed (the caller then calls [`Classes::resum`]).
    #[inline(always)]
    fn place(&mut self, k: usize, v2: f64) -> bool {
        let new = self.class_of(v2);
        let mut changed = false;
        if new == 0 && v2 > self.top2 {
            self.top2 = v2;
            self.bound[0] = v2.sqrt() * MARGIN;
            changed = true;
        }
        let mut c = self.class[k] as usize;
        if c != new {
            changed = true;
            while c < new {
                // Last slot of class c, then class c + 1 starts one earlier.
                let last = self.start[c + 1] as usize - 1;
                self.swap(self.pos[k] as usize, last);
                self.start[c + 1] -= 1;
                c += 1;
            }
            while c > new {
                // First slot of class c, then class c starts one later (k is the last of class c - 1).
                let first = self.start[c] as usize;
                self.swap(self.pos[k] as usize, first);
                self.start[c] += 1;
                c -= 1;
            }
            self.class[k] = new as u8;
        }
        changed
    }

    /// Every particle is in its class, inside its bound, and the bookkeeping is consistent.
    #[cfg(test)]
    fn check<const D: usize>(&self, v: &[[f64; D]]) {
        let mut s = 0.0;
        for c in 0..CLASSES {
            let (lo, hi) = (self.start[c] as usize, self.start[c + 1] as usize);
            s += (hi - lo) as f64 * self.bound[c];
            for p in lo..hi {
                let k = self.order[p] as usize;
                assert_eq!(self.pos[k] as usize, p);
                assert_eq!(self.class[k] as usize, c);
                assert_eq!(self.class_of(norm2(&v[k])), c);
                assert!(norm2(&v[k]).sqrt() <= self.bound[c], "particle {k} above its class bound");
            }
        }
        assert_eq!(self.start[CLASSES] as usize, v.len());
        assert!((s - self.sum).abs() <= 1e-9 * s, "S = {} against {s}", self.sum);
    }
}

/// Uniform in [0, 1) from the top 53 bits.
#[inline(always)]
pub(super) fn unit(x: u64) -> f64 {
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

impl Collider {
    /// The collision of an accepted pair (species i, j; velocities `va`, `vb`, relative velocity g = va − vb,
    /// g2 = |g|²), in place: the apse line s drawn with density (s·ĝ) on the hemisphere, then the rule inverse
    /// to eq. (3) [eq:3] with the pair's factors μ(1 + α). The one collision rule of every DSMC engine.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(super) fn scatter<const D: usize>(
        &self,
        i: usize,
        j: usize,
        g: &[f64; D],
        g2: f64,
        va: &mut [f64; D],
        vb: &mut [f64; D],
        rng: &mut ChaCha8Rng,
    ) {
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
        let perp = perpendicular(g, gn, rng);
        let ty = if i == j { i } else { 2 };
        let (fa, fb) = if i <= j { self.factor[ty] } else { (self.factor[ty].1, self.factor[ty].0) };
        // s = cos ĝ + sin e_perp; (s·g) = cos |g|; impulse (s·g) s = cos |g| s.
        for k in 0..D {
            let s = cos * g[k] / gn + sin * perp[k];
            let dv = cos * gn * s;
            va[k] -= fa * dv;
            vb[k] += fb * dv;
        }
    }
}

/// Uniform integer in 0..n (0 < n < 2^32), unbiased.
#[inline(always)]
pub(super) fn uniform(rng: &mut ChaCha8Rng, n: usize) -> usize {
    loop {
        if let Some(k) = lemire(rng.next_u64() >> 32, n as u64) {
            return k;
        }
    }
}

/// A uniform unit vector perpendicular to g (|g| = gn > 0): a Gaussian vector with its g-component removed.
#[inline]
pub(super) fn perpendicular<const D: usize>(g: &[f64; D], gn: f64, rng: &mut ChaCha8Rng) -> [f64; D] {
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

    /// After many collisions every particle is still inside its class bound (the majorant stays rigorous)
    /// and the class bookkeeping is consistent.
    #[test]
    fn classes_stay_rigorous_through_a_step() {
        let mut scene = crate::scene::Scene::default_scene();
        scene.dsmc = Some(crate::scene::DsmcRecord { particles: 500, ..Default::default() });
        let spec = scene.dsmc_spec().unwrap();
        let mut collider = Collider::new(&spec);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut state: State<3> = State::maxwellian(spec.counts, spec.mass, 1.0, &mut rng);
        let tally = collider.advance(&mut state, &mut rng, 5.0);
        assert!(tally.collisions > 2000, "{tally:?}");
        for s in 0..2 {
            collider.classes[s].check(&state.v[s]);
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
