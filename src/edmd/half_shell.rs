//! The forward half shell of a cell in a periodic grid whose records are packed by cell (cell k holds records
//! `start[k]..start[k + 1]`): one of each pair ±o of the 26 neighbouring cells in d = 3 (4 of 8 in d = 2), as
//! record ranges with the image shift of each. Walking every cell's own records pairwise and its forward
//! ranges meets every pair of records in the same or adjacent cells exactly once, provided the grid has at
//! least 3 cells per axis (then o and −o never name the same cell). Used by the window-start pair search
//! (`snapshot.rs`); the neighbour-list build has its own layout (`slot_grid.rs`).

use super::cells::neighbour_axes;

/// Cell offsets of the forward half shell in d = 3.
const FORWARD_3D: [[i64; 3]; 13] = [
    [1, 0, 0],
    [-1, 1, 0],
    [0, 1, 0],
    [1, 1, 0],
    [-1, -1, 1],
    [0, -1, 1],
    [1, -1, 1],
    [-1, 0, 1],
    [0, 0, 1],
    [1, 0, 1],
    [-1, 1, 1],
    [0, 1, 1],
    [1, 1, 1],
];

/// The forward half shell in d = 2.
const FORWARD_2D: [[i64; 3]; 4] = [[1, 0, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0]];

/// A periodic grid of `n` cells per axis (n[2] = 1 for disks, otherwise n[a] >= 3), box edge `l`, cells in
/// x-fastest order, and the record offsets of the cells (`start`, length n[0] n[1] n[2] + 1).
#[derive(Clone, Copy)]
pub struct PackedGrid<'a> {
    pub n: [usize; 3],
    pub l: f64,
    pub start: &'a [u32],
}

/// The non-empty forward ranges of one cell (at most 13) and their image shifts: `ranges[..len]` (scratch kept by
/// the caller: entries from `len` on are left over from earlier cells and never read).
pub struct Forward {
    pub ranges: [(usize, usize); 13],
    pub shifts: [[f64; 3]; 13],
    pub len: usize,
}

impl Forward {
    pub fn new() -> Forward {
        Forward { ranges: [(0, 0); 13], shifts: [[0.0; 3]; 13], len: 0 }
    }
}

impl Default for Forward {
    fn default() -> Self {
        Forward::new()
    }
}

impl PackedGrid<'_> {
    /// The forward half shell of cell `c` (linear index `k`). Away from the x walls a row of three cells
    /// (x − 1 to x + 1) is one record range (five ranges in d = 3, two in d = 2); next to them the ranges go cell
    /// by cell. The non-empty ranges are compacted without branches (most are empty, and an unpredictable branch
    /// per empty range costs more than the pairs).
    #[inline(always)]
    pub fn forward(&self, c: [usize; 3], k: usize, f: &mut Forward) {
        let two = self.n[2] == 1;
        let [n0, n1, _] = self.n;
        let start = self.start;
        let (coord, shift) = neighbour_axes(c, self.n, self.l, if two { 1 } else { 3 });
        f.len = 0;
        let mut put = |kk: usize, width: usize, sh: [f64; 3]| {
            let (a, b) = (start[kk] as usize, start[kk + width] as usize);
            f.ranges[f.len] = (a, b);
            f.shifts[f.len] = sh;
            f.len += (b > a) as usize;
        };
        let row = |y: usize, z: usize| (coord[2][z] * n1 + coord[1][y]) * n0;
        if c[0] >= 1 && c[0] + 2 <= n0 {
            put(k + 1, 1, [0.0; 3]);
            put(row(2, if two { 0 } else { 1 }) + c[0] - 1, 3, [0.0, shift[1][2], 0.0]);
            if !two {
                for y in 0..3 {
                    put(row(y, 2) + c[0] - 1, 3, [0.0, shift[1][y], shift[2][2]]);
                }
            }
        } else {
            let forward: &[[i64; 3]] = if two { &FORWARD_2D } else { &FORWARD_3D };
            for o in forward {
                let (x, y, z) = ((o[0] + 1) as usize, (o[1] + 1) as usize, if two { 0 } else { (o[2] + 1) as usize });
                put(row(y, z) + coord[0][x], 1, [shift[0][x], shift[1][y], shift[2][z]]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every unordered pair of distinct cells at most one cell apart per axis (periodically) is met exactly once
    /// through the forward shells, on the smallest grids (3 cells per axis) and on a larger one, in d = 2 and 3.
    #[test]
    fn forward_shells_meet_each_adjacent_cell_pair_once() {
        for n in [[3, 3, 3], [4, 3, 5], [3, 3, 1], [6, 4, 1]] {
            let total = n[0] * n[1] * n[2];
            // One record per cell: record k is cell k.
            let start: Vec<u32> = (0..=total as u32).collect();
            let grid = PackedGrid { n, l: 1.0, start: &start };
            let mut met = vec![0u32; total * total];
            let mut f = Forward::new();
            for k in 0..total {
                let c = [k % n[0], (k / n[0]) % n[1], k / (n[0] * n[1])];
                grid.forward(c, k, &mut f);
                for &(a, b) in &f.ranges[..f.len] {
                    for q in a..b {
                        let (lo, hi) = (k.min(q), k.max(q));
                        met[lo * total + hi] += 1;
                    }
                }
            }
            let near = |a: usize, b: usize, m: usize| {
                let d = (a + m - b) % m;
                d <= 1 || d == m - 1
            };
            for a in 0..total {
                for b in a + 1..total {
                    let ca = [a % n[0], (a / n[0]) % n[1], a / (n[0] * n[1])];
                    let cb = [b % n[0], (b / n[0]) % n[1], b / (n[0] * n[1])];
                    let adjacent = (0..3).all(|x| near(ca[x], cb[x], n[x]));
                    assert_eq!(met[a * total + b], adjacent as u32, "cells {ca:?} {cb:?} on grid {n:?}");
                }
            }
        }
    }
}
