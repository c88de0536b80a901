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

use super::slot_grid::SlotGrid;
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
    /// The build's cell grid (a buffer kept across builds).
    grid: SlotGrid,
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
        match (st.dimension == 2, displaced) {
            (true, true) => self.mark_in::<2, true>(st, window, limit),
            (true, false) => self.mark_in::<2, false>(st, window, limit),
            (false, true) => self.mark_in::<3, true>(st, window, limit),
            (false, false) => self.mark_in::<3, false>(st, window, limit),
        }
    }

    /// [`Verlet::mark`] in `D` dimensions, with or without the displacements (both constants, and the arrays cut to
    /// N once, so that the loop carries no bounds checks; the reference positions exist only once a list was built).
    fn mark_in<const D: usize, const DISPLACED: bool>(&mut self, st: &State, window: f64, limit: usize) -> usize {
        let th = self.threshold();
        let l = st.box_length;
        let n = st.len();
        self.hot.clear();
        self.reach.resize(n, f64::NEG_INFINITY);
        let particles = &st.particles[..n];
        let xref = self.xref.each_ref().map(|a| if DISPLACED { &a[..n] } else { &a[..0] });
        let reach = &mut self.reach[..n];
        let mut reach_max = 0.0f64;
        for i in 0..n {
            let (x, v) = (&particles[i].x, &particles[i].v);
            let v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            let mut e = v2.sqrt() * window;
            if DISPLACED {
                let mut d2 = 0.0;
                for a in 0..D {
                    let dx = super::state::minimum_image(x[a] - xref[a][i], l);
                    d2 += dx * dx;
                }
                e += d2.sqrt();
            }
            let hot = e.is_nan() || e >= th;
            reach[i] = if hot { f64::NEG_INFINITY } else { e };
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

    /// Build the list at the current (synchronised) positions on a grid of cells at least σ_max + s wide, so
    /// that every pair closer than σ_ij + s lies in the same or adjacent cells; each pair is met once, through
    /// the forward half shell of a [`SlotGrid`] (or from its overflow particle), and listed once. Returns false (list
    /// unusable) when the box holds fewer than 3 such cells per axis.
    fn build(&mut self, st: &State, sigma: &[f64], sigma_max: f64) -> bool {
        let d = st.dimension;
        let l = st.box_length;
        let s = self.skin;
        let per = (l / (sigma_max + s)).floor() as usize;
        if per < 3 {
            return false;
        }
        let nc = [per, per, if d == 2 { 1 } else { per }];
        let ns = sigma.len().isqrt();
        // Squared cut-off (σ_ij + s)² per species pair, and the largest.
        let cut: Vec<f64> = sigma.iter().map(|sg| (sg + s) * (sg + s)).collect();
        let cut_max = cut.iter().copied().fold(0.0, f64::max);
        let mut grid = std::mem::take(&mut self.grid);
        grid.fill(st, nc, l);
        let search = Search { grid: &grid, sigma, cut: &cut, cut_max, ns };
        // Blocks of whole rows of real cells (y, z), about 256 cells each.
        let rows = nc[1] * nc[2];
        let per_block = 256usize.div_ceil(nc[0]);
        let mut parts: Vec<Block> = (0..rows.div_ceil(per_block))
            .into_par_iter()
            .map(|b| {
                let rows = b * per_block..((b + 1) * per_block).min(rows);
                let guess = 2 * rows.len() * nc[0];
                let mut out = (Vec::with_capacity(guess), Vec::with_capacity(guess));
                match grid.cap {
                    2 => search.rows::<2>(rows, &mut out),
                    3 => search.rows::<3>(rows, &mut out),
                    4 => search.rows::<4>(rows, &mut out),
                    6 => search.rows::<6>(rows, &mut out),
                    8 => search.rows::<8>(rows, &mut out),
                    12 => search.rows::<12>(rows, &mut out),
                    16 => search.rows::<16>(rows, &mut out),
                    24 => search.rows::<24>(rows, &mut out),
                    32 => search.rows::<32>(rows, &mut out),
                    48 => search.rows::<48>(rows, &mut out),
                    _ => search.rows::<64>(rows, &mut out),
                }
                out
            })
            .collect();
        let mut spilled = (Vec::new(), Vec::new());
        search.overflow(st, &mut spilled);
        parts.push(spilled);
        self.grid = grid;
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
            self.xref[a].extend(st.particles.iter().map(|p| p.x[a]));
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

/// The pair search of one build over a [`SlotGrid`].
struct Search<'a> {
    grid: &'a SlotGrid,
    sigma: &'a [f64],
    /// (σ_ij + s)² per species pair, and its largest value.
    cut: &'a [f64],
    cut_max: f64,
    ns: usize,
}

impl Search<'_> {
    /// Bit q set when slot `first + q` lies within the largest cut-off of `p`, for the W = C slots of one cell
    /// or, with `ROW`, the 3 C of a row of three (a loop of fixed length, no branch).
    #[inline(always)]
    fn near<const C: usize, const ROW: bool>(&self, first: usize, p: [f64; 3]) -> u64 {
        let g = self.grid;
        let w = if ROW { 3 * C } else { C };
        let (x, y, z) = (&g.x[0][first..first + w], &g.x[1][first..first + w], &g.x[2][first..first + w]);
        let mut m = 0u64;
        for q in 0..w {
            let r = [x[q] - p[0], y[q] - p[1], z[q] - p[2]];
            m |= ((r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < self.cut_max) as u64) << q;
        }
        m
    }

    /// List particle `i` (at `p`, species row `si`) with the slots of `mask` (bit q: slot `first + q`) that lie
    /// within their own cut-off.
    #[inline(always)]
    fn take(&self, i: u32, p: [f64; 3], si: usize, first: usize, mut mask: u64, out: &mut Block) {
        let g = self.grid;
        while mask != 0 {
            let q = first + mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let r = [g.x[0][q] - p[0], g.x[1][q] - p[1], g.x[2][q] - p[2]];
            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
            let sij = si + g.species[q] as usize;
            if r2 < self.cut[sij] {
                out.0.push([i, g.id[q]]);
                out.1.push(r2.sqrt() - self.sigma[sij]);
            }
        }
    }

    /// Every pair of slotted particles with the first in one of the rows `rows` of real cells (row y + n_y z):
    /// within the cell (slot order) and with the forward half shell, C = [`SlotGrid::cap`] slots per cell.
    fn rows<const C: usize>(&self, rows: std::ops::Range<usize>, out: &mut Block) {
        let g = self.grid;
        let n = g.n;
        for row in rows {
            let start = g.padded([0, row % n[1], row / n[1]]);
            for kp in start..start + n[0] {
                let own = kp * C;
                let (runs, len) = g.forward_runs(kp);
                for s in 0..C {
                    let i = g.id[own + s];
                    if i == u32::MAX {
                        break;
                    }
                    let p = [g.x[0][own + s], g.x[1][own + s], g.x[2][own + s]];
                    let si = g.species[own + s] as usize * self.ns;
                    let later = self.near::<C, false>(own, p) & (u64::MAX << s << 1);
                    self.take(i, p, si, own, later, out);
                    // The next cell, then the rows of three.
                    self.take(i, p, si, runs[0], self.near::<C, false>(runs[0], p), out);
                    for &first in &runs[1..len] {
                        if 3 * C <= 64 {
                            self.take(i, p, si, first, self.near::<C, true>(first, p), out);
                        } else {
                            // A row's 3 C slots do not fit one mask: cell by cell.
                            for cell in (first..first + 3 * C).step_by(C) {
                                self.take(i, p, si, cell, self.near::<C, false>(cell, p), out);
                            }
                        }
                    }
                }
            }
        }
    }

    /// Every pair with an overflow particle: each against all slotted particles of its own and the adjacent
    /// cells, and the overflow particles against each other (minimum image).
    fn overflow(&self, st: &State, out: &mut Block) {
        let g = self.grid;
        let (c, p0, p01) = (g.cap, g.p[0] as i64, (g.p[0] * g.p[1]) as i64);
        let zs: &[i64] = if g.p[2] == 1 { &[0] } else { &[-1, 0, 1] };
        for &(i, kp) in &g.overflow {
            let iu = i as usize;
            let p = st.particles[iu].x;
            let si = st.species(iu) * self.ns;
            for &dz in zs {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let first = (kp as i64 + dz * p01 + dy * p0 + dx) as usize * c;
                        let mut mask = 0u64;
                        for q in 0..c {
                            mask |= ((g.id[first + q] != u32::MAX) as u64) << q;
                        }
                        self.take(i, p, si, first, mask, out);
                    }
                }
            }
        }
        // The overflow particles against each other, sorted by cell (stably: ascending index within a cell), each
        // pair once (from its lower index) between the same or adjacent cells, by minimum image: linear in their
        // number, which is large when small particles crowd cells sized for large ones.
        let mut by_cell = g.overflow.clone();
        by_cell.sort_by_key(|&(_, k)| k);
        let (n, p) = (g.n, g.p);
        let oz = (p[2] > 1) as usize;
        let wrap = |c: usize, d: i64, n: usize| (c as i64 + d).rem_euclid(n as i64) as usize;
        for &(i, kp) in &by_cell {
            let iu = i as usize;
            let c = [kp % p[0] - 1, (kp / p[0]) % p[1] - 1, kp / (p[0] * p[1]) - oz];
            let xi = st.particles[iu].x;
            for &dz in zs {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let k2 = g.padded([wrap(c[0], dx, n[0]), wrap(c[1], dy, n[1]), wrap(c[2], dz, n[2])]);
                        let first = by_cell.partition_point(|&(_, k)| k < k2);
                        for &(j, _) in by_cell[first..].iter().take_while(|&&(_, k)| k == k2).filter(|&&(j, _)| j > i) {
                            let ju = j as usize;
                            let r = st.minimum_image(xi, st.particles[ju].x);
                            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
                            let sij = st.species(iu) * self.ns + st.species(ju);
                            if r2 < self.cut[sij] {
                                out.0.push([i, j]);
                                out.1.push(r2.sqrt() - self.sigma[sij]);
                            }
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// A random (overlapping, which the list does not mind) state of two species in d dimensions; with `cluster`,
    /// every other particle sits in a corner cube of edge 2.5 (cells far beyond any slot capacity).
    fn random_state(d: usize, n: usize, l: f64, seed: u64, cluster: bool) -> State {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let mut coord = |scale: f64, on: bool| -> Vec<f64> {
            (0..n)
                .map(|i| if !on { 0.0 } else if cluster && i % 2 == 0 { 2.5 } else { scale } * rng.random::<f64>())
                .collect()
        };
        let x = [coord(l, true), coord(l, true), coord(l, d == 3)];
        let v = [coord(1.0, true), coord(1.0, true), coord(1.0, d == 3)];
        State::at_start(d, l, x, v, (0..n).map(|i| (i % 2) as u16).collect())
    }

    /// The build lists every pair closer than σ_ij + s exactly once (against all pairs by brute force), with its
    /// gap, sorted into bands whose edges its gaps respect; also when clustered cells overflow their slots. For
    /// any reaches, every pair past [`Verlet::in_reach`] fails [`Verlet::may_meet`], while small reaches do cut
    /// the list short.
    #[test]
    fn bands_hold_every_near_pair_once_and_skip_only_pairs_that_cannot_meet() {
        let sigma = [1.0, 0.85, 0.85, 0.7];
        // Uniform, clustered, and crowded (about 24 particles per build cell: rows of 3 C slots exceed one mask).
        let cases = [
            (3, 700, 11.0, false),
            (2, 500, 24.0, false),
            (3, 600, 11.0, true),
            (2, 400, 24.0, true),
            (3, 3000, 8.0, false),
        ];
        for (d, n, l, cluster) in cases {
            let st = random_state(d, n, l, 7 + d as u64, cluster);
            let mut vl = Verlet::new(SKIN, n);
            // A window short enough that nobody is hot: the list is built.
            assert!(vl.prepare(&st, &sigma, 1.0, 1e-3), "d = {d}");
            // Clustered: the corner cells spill, beyond the largest capacity.
            let spilled = vl.grid.overflow.len();
            assert_eq!(cluster, spilled > n / 20, "d = {d}: {spilled} overflow particles at capacity {}", vl.grid.cap);
            assert!(n < 3000 || 3 * vl.grid.cap > 64, "crowded case at capacity {}", vl.grid.cap);
            let s = vl.skin;
            let mut listed = std::collections::HashMap::new();
            for (k, (&[i, j], &g)) in vl.pairs.iter().zip(&vl.gap).enumerate() {
                assert!(
                    i != j && listed.insert((i.min(j), i.max(j)), g).is_none(),
                    "d = {d}: pair ({i}, {j}) listed twice"
                );
                let b = vl.band_end.iter().position(|&e| k < e).unwrap();
                assert!(g >= vl.edge(b) && (b + 1 == BANDS || g < vl.edge(b + 1)), "d = {d}: gap {g} in band {b}");
            }
            for i in 0..n {
                for j in i + 1..n {
                    let r = st.minimum_image(st.particles[i].x, st.particles[j].x);
                    let sg = sigma[st.species(i) * 2 + st.species(j)];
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
