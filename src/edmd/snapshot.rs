//! The bulk re-prediction of the collision candidates at a window start, when no neighbour list covers the
//! window: the synchronised state packed by cell, and a half-shell pair search over it. Every pair of particles
//! in the same or adjacent cells is solved once (the own cell and 13 of the 26 neighbouring cells in d = 3, 4 of
//! 8 in d = 2) and offered to both partners.
//!
//! The pair separation is formed as (x_j − x_i) + shift, which is exactly antisymmetric in i and j, and the
//! relative velocity as v_j − v_i; the contact time of [`pair_time`](super::collision::pair_time) is then the
//! same bit for bit from either side. With the order-independent (time, index) minimum of
//! [`better`](super::batch::better), each particle gets the prediction a full 27-cell scan from its side gives
//! (checked against it in debug builds).

use super::batch::Batch;
use super::cells::Cells;
use super::half_shell::{Forward, PackedGrid};
use super::state::State;

const NONE: u32 = u32::MAX;

/// The window-start state packed by cell (buffers kept across windows; a cache, never part of the trajectory or
/// of a checkpoint).
#[derive(Debug, Clone, Default)]
pub struct Snapshot {
    /// Records of cell k are `rec[start[k]..start[k + 1]]`.
    start: Vec<u32>,
    /// x, y, z, vx, vy, vz, species, particle index (the last two as the bits of the f64): one 64-byte record per
    /// particle, ascending index within a cell.
    rec: Vec<[f64; 8]>,
    /// The x cell coordinate of each record (read per cell by the row walk of the pair search).
    cell_x: Vec<u32>,
    /// The best candidate (window time, partner index) of each record.
    best: Vec<(f64, u32)>,
}

impl Snapshot {
    /// Pack the synchronised state (every t_i = 0) by the particles' cells.
    pub fn fill(&mut self, st: &State, cells: &Cells) {
        let (n, nc) = (st.len(), cells.head.len());
        self.start.clear();
        self.start.resize(nc + 1, 0);
        for c in &cells.coord {
            self.start[cells.index(*c)] += 1;
        }
        // Inclusive prefix sums (the end of each cell), then filled from the back, so each cell ends at its start
        // and keeps its particles in ascending order.
        let mut acc = 0u32;
        for s in &mut self.start[..nc] {
            acc += *s;
            *s = acc;
        }
        self.start[nc] = acc;
        self.rec.resize(n, [0.0; 8]);
        self.cell_x.resize(n, 0);
        for i in (0..n).rev() {
            let c = cells.coord[i];
            let k = cells.index(c);
            self.start[k] -= 1;
            self.cell_x[self.start[k] as usize] = c[0];
            let p = &st.particles[i];
            self.rec[self.start[k] as usize] = [
                p.x[0],
                p.x[1],
                p.x[2],
                p.v[0],
                p.v[1],
                p.v[2],
                f64::from_bits(p.species as u64),
                f64::from_bits(i as u64),
            ];
        }
    }

    /// Solve every pair of the same or adjacent cells once for its contact time in [0, `window`) and keep, per
    /// particle, the earliest (ties to the lower partner index). `sigma` is the contact table (`ns` species).
    pub fn pairs(&mut self, cells: &Cells, l: f64, sigma: &[f64], ns: usize, window: f64) {
        let n = self.rec.len();
        self.best.clear();
        self.best.resize(n, (window, NONE));
        pair_search(&self.rec, &self.cell_x, &mut self.best, &self.start, cells, l, sigma, ns, window);
    }

    /// (particle, window time, partner) of every particle with a candidate inside the window.
    pub fn candidates(&self) -> impl Iterator<Item = (usize, f64, u32)> + '_ {
        self.rec.iter().zip(&self.best).filter(|(_, b)| b.1 != NONE).map(|(r, b)| (r[7].to_bits() as usize, b.0, b.1))
    }
}

super::simd::avx2_dispatch! {
    /// The half-shell search of [`Snapshot::pairs`] over the records `rec` packed by cell (`start`; x cell
    /// coordinate `cell_x`), each pair offered to both sides' running bests `best` (indexed by record).
    #[allow(clippy::too_many_arguments)]
    fn pair_search(
        rec: &[[f64; 8]],
        cell_x: &[u32],
        best: &mut [(f64, u32)],
        start: &[u32],
        cells: &Cells,
        l: f64,
        sigma: &[f64],
        ns: usize,
        window: f64,
    ) {
        let grid = PackedGrid { n: cells.n, l, start };
        let [n0, n1, n2] = cells.n;
        let mut f = Forward::new();
        let mut batch: Batch<(u32, u32)> = Batch::new();
        for z in 0..n2 {
            for y in 0..n1 {
                let rows = grid.rows(y, z);
                let (mut a, end) = (rows.start[0][0] as usize, rows.start[0][n0] as usize);
                // Each non-empty cell of the row once: from its first record to the next cell's.
                while a < end {
                    let x = cell_x[a] as usize;
                    let b = rows.start[0][x + 1] as usize;
                    for p in a..b {
                        for q in p + 1..b {
                            push(&mut batch, rec, p, q, [0.0; 3], sigma, ns);
                            if batch.is_full() {
                                batch.offer_to_both(best, window, |p| rec[p][7].to_bits() as u32);
                            }
                        }
                    }
                    let interior = grid.forward(&rows, x, &mut f);
                    let table: &[[f64; 3]] = if interior { &rows.shift } else { &f.wall };
                    for (&(a2, b2), &id) in f.ranges[..f.len].iter().zip(&f.ids[..f.len]) {
                        let sh = table[id as usize];
                        for p in a..b {
                            for q in a2..b2 {
                                push(&mut batch, rec, p, q, sh, sigma, ns);
                                if batch.is_full() {
                                    batch.offer_to_both(best, window, |p| rec[p][7].to_bits() as u32);
                                }
                            }
                        }
                    }
                    a = b;
                }
            }
        }
        batch.offer_to_both(best, window, |p| rec[p][7].to_bits() as u32);
    }
}

/// Records p and q (q's cell shifted by `shift` from p's) into the batch.
#[inline(always)]
fn push(
    batch: &mut Batch<(u32, u32)>,
    rec: &[[f64; 8]],
    p: usize,
    q: usize,
    shift: [f64; 3],
    sigma: &[f64],
    ns: usize,
) {
    let (a, b) = (&rec[p], &rec[q]);
    let r = [(b[0] - a[0]) + shift[0], (b[1] - a[1]) + shift[1], (b[2] - a[2]) + shift[2]];
    let w = [b[3] - a[3], b[4] - a[4], b[5] - a[5]];
    batch.push(r, w, sigma[a[6].to_bits() as usize * ns + b[6].to_bits() as usize], (p as u32, q as u32));
}
