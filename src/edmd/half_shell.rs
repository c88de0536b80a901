//! The forward half shell of a cell in a periodic grid whose records are packed by cell (cell k holds records
//! `start[k]..start[k + 1]`): one of each pair ±o of the 26 neighbouring cells in d = 3 (4 of 8 in d = 2), as
//! record ranges with the image shift of each. Walking every cell's own records pairwise and its forward
//! ranges meets every pair of records in the same or adjacent cells exactly once, provided the grid has at
//! least 3 cells per axis (then o and −o never name the same cell). Used by the window-start pair search
//! (`snapshot.rs`); the neighbour-list build has its own layout (`slot_grid.rs`).
//!
//! The forward offsets of a cell at (x, y, z) lie in the row (y, z) itself (x + 1 only) and in the forward rows
//! (y + 1, z) and, in d = 3, (y − 1, z + 1), (y, z + 1), (y + 1, z + 1) (x − 1 to x + 1 in each). A row's forward
//! rows and their y, z image shifts are found once per row ([`PackedGrid::rows`]); per cell only the x
//! neighbours remain ([`PackedGrid::forward`]).

use super::cells::wrap_image;

/// A periodic grid of `n` cells per axis (n[2] = 1 for disks, otherwise n[a] >= 3), box edge `l`, cells in
/// x-fastest order, and the record offsets of the cells (`start`, length n[0] n[1] n[2] + 1).
#[derive(Clone, Copy)]
pub struct PackedGrid<'a> {
    pub n: [usize; 3],
    pub l: f64,
    pub start: &'a [u32],
}

/// The row (y, z) and its forward rows: each row's record offsets (`start` of its cells x = 0..=n[0], so one past
/// the row's last cell) and its image shift (0 along x). Entry 0 is the row itself; entries 1..len the forward
/// rows (1 in d = 2, 4 in d = 3).
pub struct Rows<'a> {
    pub start: [&'a [u32]; 5],
    pub shift: [[f64; 3]; 5],
    pub len: usize,
}

/// The non-empty forward ranges of one cell (at most 13), each with the index of its image shift in the table
/// [`PackedGrid::forward`] names: `ranges[..len]`, `ids[..len]` (scratch kept by the caller: entries from `len`
/// on are left over from earlier cells and never read). `wall` is the shift table of a cell at an x wall.
pub struct Forward {
    pub ranges: [(usize, usize); 16],
    pub ids: [u8; 16],
    pub wall: [[f64; 3]; 13],
    pub len: usize,
}

impl Forward {
    pub fn new() -> Forward {
        Forward { ranges: [(0, 0); 16], ids: [0; 16], wall: [[0.0; 3]; 13], len: 0 }
    }
}

impl Default for Forward {
    fn default() -> Self {
        Forward::new()
    }
}

impl PackedGrid<'_> {
    /// The row (y, z) and its forward rows.
    #[inline(always)]
    pub fn rows(&self, y: usize, z: usize) -> Rows<'_> {
        let [n0, n1, n2] = self.n;
        let row = |y: usize, z: usize| {
            let b = (z * n1 + y) * n0;
            &self.start[b..b + n0 + 1]
        };
        let (yp, syp) = wrap_image(y as i64 + 1, n1 as i64, self.l);
        let mut r = Rows { start: [row(y, z); 5], shift: [[0.0; 3]; 5], len: 2 };
        r.start[1] = row(yp, z);
        r.shift[1] = [0.0, syp, 0.0];
        if n2 > 1 {
            let (ym, sym) = wrap_image(y as i64 - 1, n1 as i64, self.l);
            let (zp, szp) = wrap_image(z as i64 + 1, n2 as i64, self.l);
            for (m, (yy, sy)) in [(ym, sym), (y, 0.0), (yp, syp)].into_iter().enumerate() {
                r.start[2 + m] = row(yy, zp);
                r.shift[2 + m] = [0.0, sy, szp];
            }
            r.len = 5;
        }
        r
    }

    /// The forward half shell of the cell at x in the row `rows` describes. Returns whether the cell is away from
    /// the x walls: then a forward row's three cells (x − 1 to x + 1) are one record range and the shift of range
    /// `ids[m]` is `rows.shift[ids[m]]`; next to a wall the ranges go cell by cell and the shift is
    /// `wall[ids[m]]`. The non-empty ranges are compacted without branches (most are empty, and an
    /// unpredictable branch per empty range costs more than the pairs).
    #[inline(always)]
    pub fn forward(&self, rows: &Rows, x: usize, f: &mut Forward) -> bool {
        let n0 = self.n[0];
        let interior = x >= 1 && x + 2 <= n0;
        let mut len = 0;
        let mut put = |s: &[u32], lo: usize, hi: usize, id: usize| {
            let (a, b) = (s[lo] as usize, s[hi] as usize);
            f.ranges[len & 15] = (a, b);
            f.ids[len & 15] = id as u8;
            len += (b > a) as usize;
        };
        if interior {
            put(rows.start[0], x + 1, x + 2, 0);
            for r in 1..rows.len {
                put(rows.start[r], x - 1, x + 2, r);
            }
            f.len = len;
            return true;
        }
        // Next to a wall: the x neighbours wrapped, their shifts in the wall table, the ranges cell by cell.
        let xs: [(usize, f64); 3] = std::array::from_fn(|o| wrap_image(x as i64 + o as i64 - 1, n0 as i64, self.l));
        put(rows.start[0], xs[2].0, xs[2].0 + 1, 0);
        for r in 1..rows.len {
            for (o, &(xo, _)) in xs.iter().enumerate() {
                put(rows.start[r], xo, xo + 1, 1 + 3 * (r - 1) + o);
            }
        }
        f.len = len;
        f.wall[0] = [xs[2].1, 0.0, 0.0];
        for r in 1..rows.len {
            for (o, &(_, sx)) in xs.iter().enumerate() {
                f.wall[1 + 3 * (r - 1) + o] = [sx, rows.shift[r][1], rows.shift[r][2]];
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every unordered pair of distinct cells at most one cell apart per axis (periodically) is met exactly once
    /// through the forward shells, with the image shift that brings the met cell next to the cell, on the
    /// smallest grids (3 cells per axis) and on larger ones, in d = 2 and 3.
    #[test]
    fn forward_shells_meet_each_adjacent_cell_pair_once() {
        for n in [[3, 3, 3], [4, 3, 5], [5, 6, 4], [3, 3, 1], [6, 4, 1]] {
            let total = n[0] * n[1] * n[2];
            // One record per cell: record k is cell k.
            let start: Vec<u32> = (0..=total as u32).collect();
            let grid = PackedGrid { n, l: 1.0, start: &start };
            let cell = |k: usize| [k % n[0], (k / n[0]) % n[1], k / (n[0] * n[1])];
            let mut met = vec![0u32; total * total];
            let mut f = Forward::new();
            for k in 0..total {
                let c = cell(k);
                let rows = grid.rows(c[1], c[2]);
                let interior = grid.forward(&rows, c[0], &mut f);
                for (&(a, b), &id) in f.ranges[..f.len].iter().zip(&f.ids[..f.len]) {
                    let sh = if interior { rows.shift[id as usize] } else { f.wall[id as usize] };
                    for q in a..b {
                        let (lo, hi) = (k.min(q), k.max(q));
                        met[lo * total + hi] += 1;
                        // The shifted centre of q lies within one cell of k's centre on every axis.
                        let cq = cell(q);
                        for x in 0..3 {
                            let d = (cq[x] as f64 - c[x] as f64) / n[x] as f64 + sh[x];
                            assert!(d.abs() <= 1.0 / n[x] as f64 + 1e-12, "cells {c:?} {cq:?} on {n:?}: shift {sh:?}");
                        }
                    }
                }
            }
            let near = |a: usize, b: usize, m: usize| {
                let d = (a + m - b) % m;
                d <= 1 || d == m - 1
            };
            for a in 0..total {
                for b in a + 1..total {
                    let (ca, cb) = (cell(a), cell(b));
                    let adjacent = (0..3).all(|x| near(ca[x], cb[x], n[x]));
                    assert_eq!(met[a * total + b], adjacent as u32, "cells {ca:?} {cb:?} on grid {n:?}");
                }
            }
        }
    }
}
