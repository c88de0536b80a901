//! Verlet neighbour list with a skin, kept over many windows, for the bulk re-prediction at each window start.
//!
//! In one kick window a particle moves only |v| Δt (≈ 0.01–0.04 σ in the kicked scenes), so only pairs whose
//! gap is a few |v| Δt wide can collide inside it. The list holds, once each, every pair (i, j) with
//! |r_ij| < σ_ij + s at the time it was built (reference positions X). At a later window start let
//! D_k = |x_k − X_k| (minimum image) and e_k = D_k + |v_k| Δt (velocities after the kick). A pair missing
//! from the list has |r_ij| ≥ σ_ij + s − D_i − D_j now, and free flight inside the window closes the gap by at
//! most (|v_i| + |v_j|) Δt, so it cannot collide in the window if e_i + e_j < s. Particles with
//! e_k < s/2 ("cold") are therefore predicted from their list alone; the few "hot" ones (e_k ≥ s/2) are
//! predicted against all neighbouring cells, and their candidates are also offered to their cold neighbours.
//! When more than N/[`HOT_SHARE`] particles are hot the list is rebuilt (D = 0); when even a fresh list would
//! leave that many particles hot (long windows, dilute gases) it is not used and the caller falls back to the
//! full cell scan.
//!
//! Most listed pairs cannot meet in a given window either: their gap at the build, g_ij = |r_ij| − σ_ij,
//! shrinks by at most D_i + D_j since, and the window closes at most (|v_i| + |v_j|) Δt more, so a pair with
//! g_ij > e_i + e_j is skipped without being solved ([`Verlet::may_meet`]; any other periodic image is farther
//! than L − σ_max − 2 s ≥ 2 σ_max + s, beyond reach). The pairs are kept in [`BANDS`] bands of ascending build
//! gap, so that a window whose largest cold reach is E visits only the bands whose lower edge is within 2 E: in
//! the first windows after a build, when nobody has moved far yet, a fraction of the list.
//!
//! The list is a cache: the predictions are the same with or without it (the same candidate set and the same
//! arithmetic, see `engine.rs`; tested by `neighbour_list_changes_no_trajectory`), so it is not part of a
//! checkpoint.

use rayon::prelude::*;

use super::half_shell::{Forward, PackedGrid};
use super::state::State;

/// Pairs and gaps of one block of cells during a build.
type Block = (Vec<[u32; 2]>, Vec<f64>);

/// The list is rebuilt (or not used) when more than N / HOT_SHARE particles are hot.
pub const HOT_SHARE: usize = 16;

/// Skin width in units of σ_max (0.3, 0.4, 0.5 measured on the dense kicked scene: 0.4 was fastest).
pub const SKIN: f64 = 0.4;

/// Relative safety margin on the hot threshold against rounding in D_k and |v_k|.
const MARGIN: f64 = 1e-6;

/// Bands of build gap the pairs are sorted into (band b starts at gap b s / BANDS).
pub const BANDS: usize = 8;

/// The list (each pair once, in the build grid's cell order, with its gap at the build) and the reference
/// positions it was built at.
#[derive(Debug, Clone, Default)]
pub struct Verlet {
    /// Skin width s (absolute).
    pub skin: f64,
    /// Whether the list is current (built and not yet invalidated).
    pub valid: bool,
    /// Every pair closer than σ_ij + s at the build, once, in the build grid's cell order.
    pub pairs: Vec<[u32; 2]>,
    /// Gap |r_ij| − σ_ij of each listed pair at the build.
    pub gap: Vec<f64>,
    /// End of each band in `pairs`.
    pub band_end: [usize; BANDS],
    /// The largest reach of a cold particle in this window.
    pub reach_max: f64,
    /// e_k of this window for a cold particle, −∞ for a hot one (its pairs are then never taken from the list).
    pub reach: Vec<f64>,
    pub xref: [Vec<f64>; 3],
    /// Hot particles of the current window (ascending).
    pub hot: Vec<u32>,
    /// Number of list builds (diagnostics).
    pub builds: u64,
    /// Never use the list (every window takes the full cell scan; the trajectory is the same).
    pub disabled: bool,
}

impl Verlet {
    pub fn new(skin: f64, n: usize) -> Verlet {
        Verlet { skin, reach: vec![f64::NEG_INFINITY; n], ..Verlet::default() }
    }

    /// Hot threshold on e_k.
    #[inline]
    fn threshold(&self) -> f64 {
        0.5 * self.skin * (1.0 - MARGIN)
    }

    /// Whether particle i is hot in this window (its reach is −∞).
    #[inline]
    pub fn is_hot(&self, i: usize) -> bool {
        self.reach[i] == f64::NEG_INFINITY
    }

    /// The listed pairs that may meet in this window are all among the first `in_reach()`: the bands beyond hold
    /// gaps above 2 E(1 + margin) + margin s >= the bound of [`Verlet::may_meet`] for every pair of cold particles
    /// (E = [`Verlet::reach_max`]; rounding is monotone, so the inequality holds in floating point too).
    pub fn in_reach(&self) -> usize {
        let bound = (self.reach_max + self.reach_max) * (1.0 + MARGIN) + MARGIN * self.skin;
        let open = (0..BANDS).filter(|&b| self.edge(b) <= bound).count();
        self.band_end[open - 1]
    }

    /// Lower gap edge of band b: band b holds the pairs with edge(b) <= g_ij < edge(b + 1); edge(0) = −∞.
    fn edge(&self, b: usize) -> f64 {
        if b == 0 { f64::NEG_INFINITY } else { b as f64 * self.skin / BANDS as f64 }
    }

    /// Whether a listed pair of build gap `gap` and reaches `ei`, `ej` (see [`Verlet::reach`]) may meet inside
    /// this window (with a safety margin against rounding); false whenever either particle is hot.
    #[inline(always)]
    pub fn may_meet(&self, gap: f64, ei: f64, ej: f64) -> bool {
        gap <= (ei + ej) * (1.0 + MARGIN) + MARGIN * self.skin
    }

    /// Decide the hot set of this window (velocities after the kick, positions synchronised at the window
    /// start); rebuild the list when needed. Returns whether the list can be used for this window.
    pub fn prepare(&mut self, st: &State, sigma: &[f64], sigma_max: f64, window: f64) -> bool {
        if self.disabled {
            return false;
        }
        let n = st.len();
        let limit = n / HOT_SHARE;
        if self.valid && self.mark(st, window, true, limit) > limit {
            self.valid = false;
        }
        if !self.valid {
            // Would a fresh list be of use? (D = 0: only the speeds count.)
            if self.mark(st, window, false, limit) > limit {
                return false;
            }
            if !self.build(st, sigma, sigma_max) {
                return false;
            }
        }
        true
    }

    /// Fill the hot set with the particles whose e_k reaches the threshold (with D_k when `displaced`, else
    /// D_k = 0); returns its size. Stops once more than `limit` are hot (the set is then incomplete, and the
    /// caller does not use it).
    fn mark(&mut self, st: &State, window: f64, displaced: bool, limit: usize) -> usize {
        let th = self.threshold();
        let l = st.box_length;
        let d = st.dimension;
        self.hot.clear();
        self.reach.resize(st.len(), f64::NEG_INFINITY);
        let mut reach_max = 0.0f64;
        for i in 0..st.len() {
            let v2 = st.v[0][i] * st.v[0][i] + st.v[1][i] * st.v[1][i] + st.v[2][i] * st.v[2][i];
            let mut e = v2.sqrt() * window;
            if displaced {
                let mut d2 = 0.0;
                for a in 0..d {
                    let dx = super::state::minimum_image(st.x[a][i] - self.xref[a][i], l);
                    d2 += dx * dx;
                }
                e += d2.sqrt();
            }
            let hot = e.is_nan() || e >= th;
            self.reach[i] = if hot { f64::NEG_INFINITY } else { e };
            reach_max = if hot { reach_max } else { reach_max.max(e) };
            if hot {
                self.hot.push(i as u32);
                if self.hot.len() > limit {
                    break;
                }
            }
        }
        self.reach_max = reach_max;
        self.hot.len()
    }

    /// Build the list at the current (synchronised) positions on a temporary grid of cells at least
    /// σ_max + s wide, so that every pair closer than σ_ij + s lies in the same or adjacent cells; each pair is
    /// met once, through the forward half shell ([`PackedGrid::forward`]), and listed once. Returns false (list
    /// unusable) when the box holds fewer than 3 such cells per axis.
    fn build(&mut self, st: &State, sigma: &[f64], sigma_max: f64) -> bool {
        let n = st.len();
        let d = st.dimension;
        let l = st.box_length;
        let s = self.skin;
        let per = (l / (sigma_max + s)).floor() as usize;
        if per < 3 {
            return false;
        }
        let nc = [per, per, if d == 2 { 1 } else { per }];
        let inv_w = per as f64 / l;
        let ncell = nc[0] * nc[1] * nc[2];
        let index = |i: usize| {
            let mut k = 0;
            for a in (0..d).rev() {
                // floor by truncation and a correction below zero (`f64::floor` is a libm call on baseline x86-64).
                let q = st.x[a][i] * inv_w;
                let t = q as i64;
                let c = (t - (q < t as f64) as i64).clamp(0, nc[a] as i64 - 1) as usize;
                k = k * nc[a] + c;
            }
            k
        };
        let (cstart, order) = super::cells::counting_sort((0..n).map(index), ncell);
        let ns = sigma.len().isqrt();
        // x, y, z and species per record, in cell order.
        let rec: Vec<[f64; 4]> =
            order.iter().map(|&i| [st.x[0][i], st.x[1][i], st.x[2][i], st.species[i] as f64]).collect();
        // Squared cut-off (σ_ij + s)² per species pair.
        let cut: Vec<f64> = sigma.iter().map(|sg| (sg + s) * (sg + s)).collect();
        let grid = PackedGrid { n: nc, l, start: &cstart };
        const CELLS: usize = 256;
        let parts: Vec<Block> = (0..ncell.div_ceil(CELLS))
            .into_par_iter()
            .map(|b| {
                let (k0, k1) = (b * CELLS, ((b + 1) * CELLS).min(ncell));
                let rows = cstart[k1] as usize - cstart[k0] as usize;
                let mut pairs = Vec::with_capacity(rows * 2);
                let mut gap = Vec::with_capacity(rows * 2);
                let mut f = Forward::new();
                for k in k0..k1 {
                    let (a, e) = (cstart[k] as usize, cstart[k + 1] as usize);
                    if a == e {
                        continue;
                    }
                    let c = [k % nc[0], (k / nc[0]) % nc[1], k / (nc[0] * nc[1])];
                    grid.forward(c, k, &mut f);
                    for p in a..e {
                        let rp = rec[p];
                        let ip = order[p] as u32;
                        let si = rp[3] as usize * ns;
                        let mut test = |q: usize, sh: [f64; 3]| {
                            let rq = &rec[q];
                            let r = [(rq[0] - rp[0]) + sh[0], (rq[1] - rp[1]) + sh[1], (rq[2] - rp[2]) + sh[2]];
                            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                            let sij = si + rq[3] as usize;
                            if r2 < cut[sij] {
                                pairs.push([ip, order[q] as u32]);
                                gap.push(r2.sqrt() - sigma[sij]);
                            }
                        };
                        for q in p + 1..e {
                            test(q, [0.0; 3]);
                        }
                        for (&(a2, e2), &sh) in f.ranges[..f.len].iter().zip(&f.shifts[..f.len]) {
                            for q in a2..e2 {
                                test(q, sh);
                            }
                        }
                    }
                }
                (pairs, gap)
            })
            .collect();
        // Into bands of ascending gap (a stable counting sort: cell order within a band).
        let edge: [f64; BANDS] = std::array::from_fn(|b| self.edge(b));
        let band = |g: f64| edge[1..].iter().map(|&e| (g >= e) as usize).sum::<usize>();
        let mut end = [0usize; BANDS];
        for (_, gap) in &parts {
            for &g in gap {
                end[band(g)] += 1;
            }
        }
        for b in 1..BANDS {
            end[b] += end[b - 1];
        }
        let total = end[BANDS - 1];
        let mut at: [usize; BANDS] = std::array::from_fn(|b| if b == 0 { 0 } else { end[b - 1] });
        self.pairs.clear();
        self.pairs.resize(total, [0; 2]);
        self.gap.clear();
        self.gap.resize(total, 0.0);
        for (pairs, gap) in &parts {
            for (&pr, &g) in pairs.iter().zip(gap) {
                let k = &mut at[band(g)];
                self.pairs[*k] = pr;
                self.gap[*k] = g;
                *k += 1;
            }
        }
        self.band_end = end;
        for a in 0..3 {
            self.xref[a].clear();
            self.xref[a].extend_from_slice(&st.x[a]);
        }
        // The hot set of a fresh list (D = 0) is the one `prepare` marked just before.
        self.valid = true;
        self.builds += 1;
        true
    }

    /// Follow a renumbering of the particles: new particle a is old particle `order[a]`.
    pub fn permute(&mut self, order: &[usize]) {
        if !self.valid {
            return;
        }
        let n = order.len();
        let mut inv = vec![0u32; n];
        for (a, &o) in order.iter().enumerate() {
            inv[o] = a as u32;
        }
        for o in self.pairs.iter_mut().flatten() {
            *o = inv[*o as usize];
        }
        for a in 0..3 {
            let p: Vec<f64> = order.iter().map(|&i| self.xref[a][i]).collect();
            self.xref[a] = p;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// A random (overlapping, which the list does not mind) state of two species in d dimensions.
    fn random_state(d: usize, n: usize, l: f64, seed: u64) -> State {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut coord = |scale: f64, on: bool| -> Vec<f64> {
            (0..n).map(|_| if on { scale * rng.random::<f64>() } else { 0.0 }).collect()
        };
        let x = [coord(l, true), coord(l, true), coord(l, d == 3)];
        let v = [coord(1.0, true), coord(1.0, true), coord(1.0, d == 3)];
        State {
            dimension: d,
            box_length: l,
            x,
            v,
            species: (0..n).map(|i| (i % 2) as u16).collect(),
            t: vec![0.0; n],
            collisions: vec![0; n],
            last_collision: vec![f64::NEG_INFINITY; n],
        }
    }

    /// The build lists every pair closer than σ_ij + s exactly once (against all pairs by brute force), with its
    /// gap, sorted into bands whose edges its gaps respect; and for any reaches, every pair past
    /// [`Verlet::in_reach`] fails [`Verlet::may_meet`], while small reaches do cut the list short.
    #[test]
    fn bands_hold_every_near_pair_once_and_skip_only_pairs_that_cannot_meet() {
        let sigma = [1.0, 0.85, 0.85, 0.7];
        for (d, n, l) in [(3, 700, 11.0), (2, 500, 24.0)] {
            let st = random_state(d, n, l, 7 + d as u64);
            let mut vl = Verlet::new(SKIN, n);
            // A window short enough that nobody is hot: the list is built.
            assert!(vl.prepare(&st, &sigma, 1.0, 1e-3), "d = {d}");
            let s = vl.skin;
            let mut listed = std::collections::HashMap::new();
            for (k, (&[i, j], &g)) in vl.pairs.iter().zip(&vl.gap).enumerate() {
                assert!(listed.insert((i.min(j), i.max(j)), g).is_none(), "d = {d}: pair ({i}, {j}) listed twice");
                let b = vl.band_end.iter().position(|&e| k < e).unwrap();
                assert!(g >= vl.edge(b) && (b + 1 == BANDS || g < vl.edge(b + 1)), "d = {d}: gap {g} in band {b}");
            }
            for i in 0..n {
                for j in i + 1..n {
                    let r =
                        st.minimum_image([st.x[0][i], st.x[1][i], st.x[2][i]], [st.x[0][j], st.x[1][j], st.x[2][j]]);
                    let sg = sigma[st.species[i] as usize * 2 + st.species[j] as usize];
                    let dist = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
                    match listed.get(&(i as u32, j as u32)) {
                        Some(&g) => assert!((g - (dist - sg)).abs() < 1e-12, "d = {d}: gap of ({i}, {j})"),
                        None => assert!(dist >= sg + s - 1e-12, "d = {d}: ({i}, {j}) at {dist} not listed"),
                    }
                }
            }
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(d as u64);
            let mut cut_short = 0;
            for round in 0..40 {
                // Reaches below s/2, one particle in ten hot; the largest cold reach varies from round to round.
                let top = 0.5 * s * (round as f64 + 1.0) / 40.0;
                vl.reach_max = 0.0;
                for e in vl.reach.iter_mut() {
                    *e = if rng.random::<f64>() < 0.1 { f64::NEG_INFINITY } else { top * rng.random::<f64>() };
                    vl.reach_max = vl.reach_max.max(*e);
                }
                let open = vl.in_reach();
                cut_short += (open < vl.pairs.len()) as usize;
                for (&[i, j], &g) in vl.pairs[open..].iter().zip(&vl.gap[open..]) {
                    assert!(
                        !vl.may_meet(g, vl.reach[i as usize], vl.reach[j as usize]),
                        "d = {d}: pair ({i}, {j}) of gap {g} skipped at reach max {}",
                        vl.reach_max
                    );
                }
            }
            assert!(cut_short >= 20, "d = {d}: the bands cut the list short in only {cut_short} of 40 rounds");
        }
    }
}
