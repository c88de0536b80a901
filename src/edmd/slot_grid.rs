//! A periodic grid of cells with a fixed number of slots each, padded by one layer of ghost cells (the periodic
//! images of the opposite faces, positions shifted by ±L), for the neighbour-list build (`verlet.rs`).
//!
//! With fixed slots and ghosts every neighbouring row of three cells is one run of 3 C slots at a fixed offset
//! from the cell, with no image shift to apply: a pair search tests all of them without a loop of varying length
//! (whose exits the branch predictor misses at about one particle per cell) and without branches on the result
//! (empty slots sit at [`FAR`]). A cell holding more than C particles keeps the first C in its slots; the rest
//! are *overflow* particles, which the search treats on their own. The capacity is chosen per fill: the smallest
//! that leaves at most N / [`OVERFLOW_SHARE`] of them, but no more than [`MEAN_FACTOR`] times the mean occupancy
//! (a cluster then overflows instead of widening every cell).

use super::state::State;

/// Coordinate of an empty slot: farther than any cut-off from every particle (and from its images).
pub const FAR: f64 = 1e30;

/// The capacity is the smallest that leaves at most N / OVERFLOW_SHARE particles without a slot.
pub const OVERFLOW_SHARE: usize = 64;

/// The capacity is at most the smallest one at or above MEAN_FACTOR times the mean occupancy of a cell.
pub const MEAN_FACTOR: f64 = 4.0;

/// Capacities the search is compiled for (per cell).
pub const CAPACITIES: [usize; 11] = [2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64];

/// The slot grid of one list build (buffers kept across builds).
#[derive(Debug, Clone, Default)]
pub struct SlotGrid {
    /// Real cells per axis (n[2] = 1 for disks).
    pub n: [usize; 3],
    /// Padded cells per axis: n + 2 (the z axis of disks stays 1).
    pub p: [usize; 3],
    /// Slots per cell.
    pub cap: usize,
    /// Slot coordinates, C consecutive slots per padded cell (x-fastest padded order); [`FAR`] when empty.
    pub x: [Vec<f64>; 3],
    /// Particle of each slot (ghost slots name the particle they image).
    pub id: Vec<u32>,
    /// Species of each slot.
    pub species: Vec<u16>,
    /// Particles that found no slot in their cell, with the padded index of that cell.
    pub overflow: Vec<(u32, usize)>,
    /// Padded cell of each particle, and particles per padded cell (buffers).
    cell: Vec<u32>,
    count: Vec<u32>,
}

impl SlotGrid {
    /// Padded index of real cell (cx, cy, cz).
    #[inline]
    pub fn padded(&self, c: [usize; 3]) -> usize {
        padded_index(self.p, c)
    }

    /// Fill the grid with the particles of `st` in `n` real cells per axis of a box of edge `l` (coordinates in
    /// [0, L), clamped to the grid at the edges); a cell's slots hold its particles in ascending index.
    pub fn fill(&mut self, st: &State, n: [usize; 3], l: f64) {
        let d = st.dimension;
        self.n = n;
        self.p = [n[0] + 2, n[1] + 2, if n[2] == 1 { 1 } else { n[2] + 2 }];
        let p = self.p;
        // Padded cell of every particle, and the occupancy of each.
        let inv_w = [n[0] as f64 / l, n[1] as f64 / l, n[2] as f64 / l];
        self.cell.clear();
        self.cell.extend((0..st.len()).map(|i| {
            let mut c = [0usize; 3];
            for (a, ca) in c.iter_mut().enumerate().take(d) {
                // floor by truncation and a correction below zero (`f64::floor` is a libm call on baseline x86-64).
                let q = st.particles[i].x[a] * inv_w[a];
                let t = q as i64;
                *ca = (t - (q < t as f64) as i64).clamp(0, n[a] as i64 - 1) as usize;
            }
            padded_index(p, c) as u32
        }));
        let total = p[0] * p[1] * p[2];
        self.count.clear();
        self.count.resize(total, 0);
        for &k in &self.cell {
            self.count[k as usize] += 1;
        }
        let limit = st.len() / OVERFLOW_SHARE;
        let spill = |c: u32| self.count.iter().map(|&m| m.saturating_sub(c) as usize).sum::<usize>();
        // A few crowded cells (a cluster) must not size every cell: at most MEAN_FACTOR times the mean occupancy.
        let mean = st.len() as f64 / (n[0] * n[1] * n[2]) as f64;
        let largest = CAPACITIES
            .iter()
            .copied()
            .find(|&c| c as f64 >= MEAN_FACTOR * mean)
            .unwrap_or(CAPACITIES[CAPACITIES.len() - 1]);
        let cap = CAPACITIES.iter().copied().find(|&c| c == largest || spill(c as u32) <= limit).unwrap_or(largest);
        self.cap = cap;
        let slots = total * cap;
        for a in 0..3 {
            self.x[a].clear();
            self.x[a].resize(slots, FAR);
        }
        self.id.clear();
        self.id.resize(slots, u32::MAX);
        self.species.clear();
        self.species.resize(slots, 0);
        self.overflow.clear();
        self.count.iter_mut().for_each(|m| *m = 0);
        for (i, &k) in self.cell.iter().enumerate() {
            let k = k as usize;
            let s = self.count[k] as usize;
            self.count[k] += 1;
            if s < cap {
                let q = k * cap + s;
                for a in 0..3 {
                    self.x[a][q] = st.particles[i].x[a];
                }
                self.id[q] = i as u32;
                self.species[q] = st.particles[i].species;
            } else {
                self.overflow.push((i as u32, k));
            }
        }
        // Ghosts: padded coordinate 0 images real coordinate n − 1 shifted by −L, padded n + 1 images real 0 by +L
        // (source padded coordinate and shift per axis and padded coordinate).
        let image = |a: usize, q: usize| -> (usize, f64) {
            if p[a] == 1 {
                (0, 0.0)
            } else if q == 0 {
                (n[a], -l)
            } else if q == n[a] + 1 {
                (1, l)
            } else {
                (q, 0.0)
            }
        };
        for pz in 0..p[2] {
            let (sz, hz) = image(2, pz);
            for py in 0..p[1] {
                let (sy, hy) = image(1, py);
                for px in 0..p[0] {
                    let (sx, hx) = image(0, px);
                    if hx == 0.0 && hy == 0.0 && hz == 0.0 {
                        continue;
                    }
                    let (to, from) = (((pz * p[1] + py) * p[0] + px) * cap, ((sz * p[1] + sy) * p[0] + sx) * cap);
                    for (a, h) in [hx, hy, hz].into_iter().enumerate() {
                        for s in 0..cap {
                            self.x[a][to + s] = self.x[a][from + s] + h;
                        }
                    }
                    self.id.copy_within(from..from + cap, to);
                    self.species.copy_within(from..from + cap, to);
                }
            }
        }
    }

    /// The forward half shell of padded cell `k`: the first slots of cell k + 1 (C slots), then of the rows of three
    /// cells (x − 1 to x + 1, 3 C slots each) at (y + 1, z) and, in d = 3, at (y − 1..y + 1, z + 1), and how many
    /// there are. Every other real cell adjacent to k is met from exactly one of the two (given at least 3 real
    /// cells per axis).
    #[inline(always)]
    pub fn forward_runs(&self, k: usize) -> ([usize; 5], usize) {
        let (c, p0, p01) = (self.cap, self.p[0], self.p[0] * self.p[1]);
        let mut runs = [(k + 1) * c, (k + p0 - 1) * c, 0, 0, 0];
        if self.p[2] == 1 {
            return (runs, 2);
        }
        for (r, y) in runs[2..].iter_mut().zip([-1i64, 0, 1]) {
            *r = ((k + p01) as i64 + y * p0 as i64 - 1) as usize * c;
        }
        (runs, 5)
    }
}

/// Padded index of real cell c in a grid of `p` padded cells per axis (no padding along z when p[2] = 1).
#[inline]
fn padded_index(p: [usize; 3], c: [usize; 3]) -> usize {
    let oz = (p[2] > 1) as usize;
    ((c[2] + oz) * p[1] + c[1] + 1) * p[0] + c[0] + 1
}
