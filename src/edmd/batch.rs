//! Pair predictions solved in batches without branches: the scans gather their candidate pairs (separation,
//! relative velocity, contact distance, who they are), and [`Batch::times`] gives every contact time at once.
//! Whether a pair approaches is a coin toss, so the early exits of [`pair_time`](super::collision::pair_time)
//! mispredict about every other pair; here every lane is computed and masked instead. The times are those of
//! [`contact_time`](super::collision::contact_time) operation for operation, so a scan that keeps the same
//! order-independent minimum ([`better`]) predicts the same events bit for bit.

/// Whether candidate (t, j) beats the running best (`best_t`, `best_j`): earlier, or as early with the lower
/// index, and inside the window. The one minimum every scan uses, so the prediction never depends on the order in
/// which the candidates are met.
#[inline(always)]
pub fn better(t: f64, j: u32, best_t: f64, best_j: u32, window: f64) -> bool {
    t < best_t || (t == best_t && j < best_j && t < window)
}

/// Pairs per batch.
pub const LANES: usize = 16;

/// Up to [`LANES`] candidate pairs: separation r = x_j − x_i (+ image shift), relative velocity w = v_j − v_i,
/// contact distance σ_ij and an identifier of the pair. A scan that runs often keeps one batch as scratch
/// (lanes from `len` on hold whatever an earlier batch left there and are masked), so it is not zeroed per scan.
#[derive(Debug, Clone)]
pub struct Batch<Id: Copy + Default> {
    r: [[f64; LANES]; 3],
    w: [[f64; LANES]; 3],
    sigma: [f64; LANES],
    pub id: [Id; LANES],
    pub len: usize,
}

impl<Id: Copy + Default> Batch<Id> {
    #[inline(always)]
    pub fn new() -> Batch<Id> {
        Batch { r: [[0.0; LANES]; 3], w: [[0.0; LANES]; 3], sigma: [0.0; LANES], id: [Id::default(); LANES], len: 0 }
    }

    /// Add a pair (the batch must not be full).
    #[inline(always)]
    pub fn push(&mut self, r: [f64; 3], w: [f64; 3], sigma: f64, id: Id) {
        let k = self.len;
        for a in 0..3 {
            self.r[a][k] = r[a];
            self.w[a][k] = w[a];
        }
        self.sigma[k] = sigma;
        self.id[k] = id;
        self.len += 1;
    }

    #[inline(always)]
    pub fn is_full(&self) -> bool {
        self.len == LANES
    }

    /// The contact time of every pair of the batch, `now` added (∞ where the pair never touches): an approaching
    /// pair (b = r·w < 0) that overlaps touches at once; otherwise the smaller root c / (√(b² − w²c) − b),
    /// c = r² − σ², when the discriminant is positive. Entries from `len` on are ∞.
    #[inline(always)]
    pub fn times(&self, now: f64) -> [f64; LANES] {
        let mut times = [f64::INFINITY; LANES];
        // Lanes up to the next multiple of 4 (vector width); the rest of the batch is never read.
        let lanes = ((self.len + 3) & !3).min(LANES);
        for (k, out) in times.iter_mut().enumerate().take(lanes) {
            let (r0, r1, r2) = (self.r[0][k], self.r[1][k], self.r[2][k]);
            let (w0, w1, w2) = (self.w[0][k], self.w[1][k], self.w[2][k]);
            let b = r0 * w0 + r1 * w1 + r2 * w2;
            let sg = self.sigma[k];
            let c = r0 * r0 + r1 * r1 + r2 * r2 - sg * sg;
            let ww = w0 * w0 + w1 * w1 + w2 * w2;
            let disc = b * b - ww * c;
            let root = c / (disc.max(0.0).sqrt() - b);
            let t = if c <= 0.0 { 0.0 } else { root };
            let valid = (b < 0.0) & ((c <= 0.0) | (disc > 0.0)) & (k < self.len);
            *out = if valid { now + t } else { f64::INFINITY };
        }
        times
    }
}

impl Batch<(u32, u32)> {
    /// Offer every pair (a, b) of the batch with a contact inside the window (pairs solved at window time 0) to
    /// both sides, then empty the batch: `best` is indexed by a and b, and `name` gives the index a side is known
    /// by as the other's partner.
    #[inline(always)]
    pub fn offer_to_both(&mut self, best: &mut [(f64, u32)], window: f64, name: impl Fn(usize) -> u32) {
        let times = self.times(0.0);
        for (&t, &(a, b)) in times.iter().zip(&self.id).take(self.len) {
            if t < window {
                let (a, b) = (a as usize, b as usize);
                let (na, nb) = (name(a), name(b));
                if better(t, nb, best[a].0, best[a].1, window) {
                    best[a] = (t, nb);
                }
                if better(t, na, best[b].0, best[b].1, window) {
                    best[b] = (t, na);
                }
            }
        }
        self.len = 0;
    }
}

impl<Id: Copy + Default> Default for Batch<Id> {
    fn default() -> Self {
        Batch::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::edmd::collision::pair_time;
    use rand::{RngExt, SeedableRng};

    /// Every lane's time equals `now + pair_time` bit for bit where `pair_time` finds a contact within a long
    /// horizon, and is ∞ where it finds none: random pairs (half approaching, some overlapping, some grazing
    /// misses), batches of every length.
    #[test]
    fn batch_times_equal_the_scalar_kernel() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut checked = [0usize; 3];
        for len in 0..=LANES {
            for _ in 0..200 {
                let mut b: Batch<u32> = Batch::new();
                let mut want = Vec::new();
                for k in 0..len {
                    let r: [f64; 3] = std::array::from_fn(|_| 2.4 * rng.random::<f64>() - 1.2);
                    let w: [f64; 3] = std::array::from_fn(|_| 2.0 * rng.random::<f64>() - 1.0);
                    let sg = 0.5 + 0.5 * rng.random::<f64>();
                    b.push(r, w, sg, k as u32);
                    want.push(pair_time(r, w, sg, 1e300));
                }
                let now = 0.25;
                let got = b.times(now);
                for k in 0..LANES {
                    match want.get(k).copied().flatten() {
                        Some(t) => {
                            assert_eq!(got[k].to_bits(), (now + t).to_bits(), "lane {k} of {len}");
                            checked[(t == 0.0) as usize] += 1;
                        }
                        None => {
                            assert_eq!(got[k], f64::INFINITY, "lane {k} of {len}");
                            checked[2] += 1;
                        }
                    }
                }
            }
        }
        // Contacts ahead, overlapping approaching pairs and misses all occurred.
        assert!(checked.iter().all(|&c| c > 100), "{checked:?}");
    }
}
