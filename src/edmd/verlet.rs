//! Verlet neighbour list with a skin, kept over many windows, for the bulk re-prediction at each window start.
//!
//! In one kick window a particle moves only |v| Δt (≈ 0.01–0.04 σ in the kicked scenes), so only pairs whose
//! gap is a few |v| Δt wide can collide inside it. The list holds every pair (i, j) with
//! |r_ij| < σ_ij + s at the time it was built (reference positions X). At a later window start let
//! D_k = |x_k − X_k| (minimum image) and e_k = D_k + |v_k| Δt (velocities after the kick). A pair missing
//! from the list has |r_ij| ≥ σ_ij + s − D_i − D_j now, and free flight inside the window closes the gap by at
//! most (|v_i| + |v_j|) Δt, so it cannot collide in the window if e_i + e_j < s. Particles with
//! e_k < s/2 ("cold") are therefore predicted from their list alone; the few "hot" ones (e_k ≥ s/2) are
//! predicted against all neighbouring cells, and their candidates are also offered to their cold neighbours.
//! When more than N/[`HOT_SHARE`] particles are hot the list is rebuilt (D = 0); when even a fresh list would
//! leave that many particles hot (long windows, dilute gases) it is not used and the caller falls back to the
//! full cell scan. The list is a cache: the predictions are the same with or without it (the same candidate
//! set and the same arithmetic, see `engine.rs`), so it is not part of a checkpoint.

use rayon::prelude::*;

use super::state::State;

/// Neighbour counts and neighbours of one block of particles during a build.
type Block = (Vec<u32>, Vec<u32>);

/// The list is rebuilt (or not used) when more than N / HOT_SHARE particles are hot.
pub const HOT_SHARE: usize = 16;

/// Skin width in units of σ_max.
pub const SKIN: f64 = 0.3;

/// Relative safety margin on the hot threshold against rounding in D_k and |v_k|.
const MARGIN: f64 = 1e-6;

/// The list (compressed rows: the neighbours of particle i are `nb[start[i]..start[i + 1]]`) and the
/// reference positions it was built at.
#[derive(Debug, Clone, Default)]
pub struct Verlet {
    /// Skin width s (absolute).
    pub skin: f64,
    /// Whether the list is current (built and not yet invalidated).
    pub valid: bool,
    pub start: Vec<u32>,
    pub nb: Vec<u32>,
    pub xref: [Vec<f64>; 3],
    /// Hot particles of the current window (ascending) and the per-particle flag.
    pub hot: Vec<u32>,
    pub is_hot: Vec<bool>,
    /// Number of list builds (diagnostics).
    pub builds: u64,
}

impl Verlet {
    pub fn new(skin: f64, n: usize) -> Verlet {
        Verlet { skin, is_hot: vec![false; n], ..Verlet::default() }
    }

    /// Hot threshold on e_k.
    #[inline]
    fn threshold(&self) -> f64 {
        0.5 * self.skin * (1.0 - MARGIN)
    }

    /// Decide the hot set of this window (velocities after the kick, positions synchronised at the window
    /// start); rebuild the list when needed. Returns whether the list can be used for this window.
    pub fn prepare(&mut self, st: &State, sigma: &[f64], sigma_max: f64, window: f64) -> bool {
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
        self.is_hot.resize(st.len(), false);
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
            self.is_hot[i] = hot;
            if hot {
                self.hot.push(i as u32);
                if self.hot.len() > limit {
                    break;
                }
            }
        }
        self.hot.len()
    }

    /// Build the list at the current (synchronised) positions on a temporary grid of cells at least
    /// σ_max + s wide, so that every pair closer than σ_ij + s lies in adjacent cells. Returns false (list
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
        let w = [l / nc[0] as f64, l / nc[1] as f64, l / nc[2] as f64];
        let ncell = nc[0] * nc[1] * nc[2];
        let cell_of = |i: usize| -> [usize; 3] {
            let mut c = [0usize; 3];
            for a in 0..d {
                c[a] = ((st.x[a][i] / w[a]).floor() as i64).clamp(0, nc[a] as i64 - 1) as usize;
            }
            c
        };
        let index = |c: [usize; 3]| (c[2] * nc[1] + c[1]) * nc[0] + c[0];
        let coords: Vec<[usize; 3]> = (0..n).map(cell_of).collect();
        let (cstart, order) = super::cells::counting_sort(coords.iter().map(|c| index(*c)), ncell);
        let rec: Vec<[f64; 4]> = order.iter().map(|&i| [st.x[0][i], st.x[1][i], st.x[2][i], i as f64]).collect();
        let ns = sigma.len().isqrt();
        // Squared cut-off (σ_ij + s)² per species pair.
        let cut: Vec<f64> = sigma.iter().map(|sg| (sg + s) * (sg + s)).collect();
        let zr = if d == 2 { 1 } else { 3 };
        const BLOCK: usize = 512;
        let parts: Vec<Block> = (0..n.div_ceil(BLOCK))
            .into_par_iter()
            .map(|b| {
                let mut counts = Vec::with_capacity(BLOCK);
                let mut nb = Vec::with_capacity(BLOCK * 8);
                // The neighbour-cell scan of the binning helper (cells.rs), on this coarser grid.
                for (i, &c) in coords.iter().enumerate().take(((b + 1) * BLOCK).min(n)).skip(b * BLOCK) {
                    let before = nb.len();
                    let pi = [st.x[0][i], st.x[1][i], st.x[2][i]];
                    let si = st.species[i] as usize * ns;
                    let (cc, shift) = super::cells::neighbour_axes(c, nc, l, zr);
                    // Non-empty cells first, compacted without branches (as in the event scans).
                    let mut ranges = [(0usize, 0usize); 27];
                    let mut bases = [[0.0f64; 3]; 27];
                    let mut m = 0;
                    for kz in 0..zr {
                        for ky in 0..3 {
                            for kx in 0..3 {
                                let cell = index([cc[0][kx], cc[1][ky], cc[2][kz]]);
                                let (a, e) = (cstart[cell] as usize, cstart[cell + 1] as usize);
                                ranges[m] = (a, e);
                                bases[m] = [shift[0][kx] - pi[0], shift[1][ky] - pi[1], shift[2][kz] - pi[2]];
                                m += (e > a) as usize;
                            }
                        }
                    }
                    for (&(a, e), base) in ranges[..m].iter().zip(&bases[..m]) {
                        for q in &rec[a..e] {
                            let j = q[3] as usize;
                            let r = [q[0] + base[0], q[1] + base[1], q[2] + base[2]];
                            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                            if r2 < cut[si + st.species[j] as usize] && j != i {
                                nb.push(j as u32);
                            }
                        }
                    }
                    counts.push((nb.len() - before) as u32);
                }
                (counts, nb)
            })
            .collect();
        self.start.clear();
        self.start.reserve(n + 1);
        self.start.push(0);
        self.nb.clear();
        let mut total = 0u32;
        for (counts, nb) in &parts {
            for &c in counts {
                total += c;
                self.start.push(total);
            }
            self.nb.extend_from_slice(nb);
        }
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
        let mut start = Vec::with_capacity(n + 1);
        let mut nb = Vec::with_capacity(self.nb.len());
        start.push(0u32);
        for &o in order {
            for &j in &self.nb[self.start[o] as usize..self.start[o + 1] as usize] {
                nb.push(inv[j as usize]);
            }
            start.push(nb.len() as u32);
        }
        self.start = start;
        self.nb = nb;
        for a in 0..3 {
            let p: Vec<f64> = order.iter().map(|&i| self.xref[a][i]).collect();
            self.xref[a] = p;
        }
    }

    /// Neighbours of particle i.
    #[inline]
    pub fn neighbours(&self, i: usize) -> &[u32] {
        &self.nb[self.start[i] as usize..self.start[i + 1] as usize]
    }
}
