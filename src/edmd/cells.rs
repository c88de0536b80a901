//! Cell lists: a regular grid of cells at least as wide as the largest σ_ij, so that two particles in contact
//! are always in the same or adjacent cells. Cell membership is tracked by integer cell coordinates updated at
//! cell-crossing events (never recomputed from floating positions inside a window), with intrusive doubly linked
//! lists per cell.
//!
//! Where the cells are wider than σ_max (dilute gases) a particle may stray a margin δ = (w − σ_max)/2 beyond
//! the walls of the cell it is filed under: two particles filed in non-adjacent cells are then still at least
//! w − 2δ = σ_max apart. Its crossing events are at the walls moved out by δ, and at every window start (all
//! particles synchronised) every particle is filed afresh under the cell that holds it. In most kick windows of
//! a dilute gas a particle moves less than δ, so few crossings are left inside the windows.

const NONE: u32 = u32::MAX;

/// The grid and its membership lists.
#[derive(Debug, Clone, PartialEq)]
pub struct Cells {
    /// Cells per axis (1 along z for disks).
    pub n: [usize; 3],
    /// Cell width per axis.
    pub width: [f64; 3],
    /// Cells per unit length per axis (1 / width).
    pub per_length: [f64; 3],
    /// First particle of each cell, `u32::MAX` when empty.
    pub head: Vec<u32>,
    pub next: Vec<u32>,
    pub prev: Vec<u32>,
    /// Integer cell coordinates of each particle.
    pub coord: Vec<[u32; 3]>,
    /// How far a particle may stray beyond the walls of its cell (δ, 0 when the cells are σ_max wide).
    pub margin: f64,
}

impl Cells {
    /// A grid for box edge `l` with cells at least `min_width` wide (>= 3 per axis, checked by the config), for
    /// contact distances up to `sigma_max`.
    pub fn new(dimension: usize, l: f64, min_width: f64, sigma_max: f64, particles: usize) -> Cells {
        let per = ((l / min_width).floor() as usize).max(3);
        let n = if dimension == 2 { [per, per, 1] } else { [per, per, per] };
        let width = [l / n[0] as f64, l / n[1] as f64, if dimension == 2 { l } else { l / n[2] as f64 }];
        let total = n[0] * n[1] * n[2];
        // Half the slack of the cell over σ_max, less a rounding guard of 1e-9 L (positions and walls are exact to
        // far better than that).
        let margin = (0.5 * (width[0] - sigma_max) - 1e-9 * l).max(0.0);
        Cells {
            margin,
            n,
            width,
            per_length: [1.0 / width[0], 1.0 / width[1], 1.0 / width[2]],
            head: vec![NONE; total],
            next: vec![NONE; particles],
            prev: vec![NONE; particles],
            coord: vec![[0; 3]; particles],
        }
    }

    #[inline]
    fn index_of(n: &[usize; 3], c: [u32; 3]) -> usize {
        (c[2] as usize * n[1] + c[1] as usize) * n[0] + c[0] as usize
    }

    /// Linear index of a cell.
    #[inline]
    pub fn index(&self, c: [u32; 3]) -> usize {
        Self::index_of(&self.n, c)
    }

    /// Cell coordinates of a position (used only when (re)binning synchronised positions in [0, L)).
    #[inline(always)]
    pub fn locate(&self, p: [f64; 3]) -> [u32; 3] {
        self.locate_in::<3>(p)
    }

    /// [`Cells::locate`] along the first `D` axes (the others 0, as a grid of one cell there gives).
    #[inline(always)]
    pub fn locate_in<const D: usize>(&self, p: [f64; 3]) -> [u32; 3] {
        let mut c = [0u32; 3];
        for a in 0..D {
            c[a] = Self::cell_of(p[a], self.per_length[a], self.n[a]);
        }
        c
    }

    /// The cell coordinate of coordinate `x` on an axis of `n` cells, `per_length` per unit length (clamped to
    /// the grid): floor of x / w by truncation and a correction below zero (`f64::floor` is a libm call on
    /// baseline x86-64; i32 truncation is a vector instruction with AVX2, so a loop of these vectorises).
    #[inline(always)]
    pub fn cell_of(x: f64, per_length: f64, n: usize) -> u32 {
        let q = x * per_length;
        let t = q as i32;
        let k = t - (q < t as f64) as i32;
        k.clamp(0, n as i32 - 1) as u32
    }

    /// Rebuild every cell's list from the cell coordinates `coord` (each list in ascending particle index): one
    /// sequential pass, cheaper than moving the particles that changed cell one by one when many did.
    pub fn relink(&mut self) {
        self.head.fill(NONE);
        for i in (0..self.coord.len()).rev() {
            self.insert(i, self.coord[i]);
        }
    }

    /// Put particle i into cell `c` (inlined: the list rebuild of `relink` calls it once per particle).
    #[inline(always)]
    pub fn insert(&mut self, i: usize, c: [u32; 3]) {
        let k = self.index(c);
        let h = self.head[k];
        self.next[i] = h;
        self.prev[i] = NONE;
        if h != NONE {
            self.prev[h as usize] = i as u32;
        }
        self.head[k] = i as u32;
        self.coord[i] = c;
    }

    /// Take particle i out of its cell.
    #[inline]
    pub fn remove(&mut self, i: usize) {
        let k = self.index(self.coord[i]);
        let (p, n) = (self.prev[i], self.next[i]);
        if p != NONE {
            self.next[p as usize] = n;
        } else {
            self.head[k] = n;
        }
        if n != NONE {
            self.prev[n as usize] = p;
        }
        self.prev[i] = NONE;
        self.next[i] = NONE;
    }

    /// The neighbouring cells of cell `c` (linear indices, the cell itself included: 27 in d = 3, 9 in d = 2),
    /// computed on the fly: a table of them would take 108 bytes per cell, most of the memory of a dilute gas.
    pub fn neighbours_of(&self, c: [u32; 3]) -> impl Iterator<Item = u32> + '_ {
        let z = if self.n[2] == 1 { 0..=0 } else { -1..=1i64 };
        z.flat_map(move |dz| {
            (-1..=1i64).flat_map(move |dy| {
                (-1..=1i64).map(move |dx| {
                    let q = [
                        wrap(c[0] as i64 + dx, self.n[0]),
                        wrap(c[1] as i64 + dy, self.n[1]),
                        wrap(c[2] as i64 + dz, self.n[2]),
                    ];
                    Self::index_of(&self.n, q) as u32
                })
            })
        })
    }

    /// Iterate the particles of cell k.
    #[inline]
    pub fn members(&self, k: u32) -> Members<'_> {
        Members { cells: self, cur: self.head[k as usize] }
    }
}

/// Iterator over a cell's particles.
pub struct Members<'a> {
    cells: &'a Cells,
    cur: u32,
}

impl Iterator for Members<'_> {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        if self.cur == NONE {
            None
        } else {
            let i = self.cur as usize;
            self.cur = self.cells.next[i];
            Some(i)
        }
    }
}

/// The binning helper shared by the renumbering in cell order and the neighbour-list build: a stable counting
/// sort of items by bin. Returns `start` (items of bin k are `order[start[k]..start[k + 1]]`) and `order` (item
/// indices, ascending within each bin).
pub fn counting_sort(bins: impl Iterator<Item = usize> + Clone, nbins: usize) -> (Vec<u32>, Vec<usize>) {
    let mut start = vec![0u32; nbins + 1];
    let mut count = 0usize;
    for k in bins.clone() {
        start[k + 1] += 1;
        count += 1;
    }
    for k in 0..nbins {
        start[k + 1] += start[k];
    }
    let mut fill = start.clone();
    let mut order = vec![0usize; count];
    for (i, k) in bins.enumerate() {
        order[fill[k] as usize] = i;
        fill[k] += 1;
    }
    (start, order)
}

#[inline]
fn wrap(k: i64, n: usize) -> u32 {
    k.rem_euclid(n as i64) as u32
}

/// Cell coordinate q (possibly one outside [0, n)) wrapped into the periodic grid of n cells, and the image shift
/// (0, +L or -L; 0 when the axis has a single cell) of a particle found there.
#[inline]
pub fn wrap_image(q: i64, n: i64, l: f64) -> (usize, f64) {
    let shift = if n == 1 {
        0.0
    } else if q >= n {
        l
    } else if q < 0 {
        -l
    } else {
        0.0
    };
    // q lies within one grid length of [0, n) (an offset of at most ±1 cell): wrap by one compare and select
    // instead of an integer division.
    let wrapped = if q >= n {
        q - n
    } else if q < 0 {
        q + n
    } else {
        q
    };
    debug_assert!((0..n).contains(&wrapped), "cell coordinate {q} more than one grid from [0, {n})");
    (wrapped as usize, shift)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The computed neighbours of every cell are the distinct cells at most one cell away per axis (periodically):
    /// 27 on grids of 3 and more cells per axis, 9 for disks.
    #[test]
    fn neighbours_are_the_adjacent_cells() {
        for (d, l) in [(3, 4.0), (3, 7.5), (2, 5.0)] {
            let cells = Cells::new(d, l, 1.0, 1.0, 1);
            let n = cells.n;
            let near = |a: u32, b: u32, m: usize| {
                let o = (a as i64 - b as i64).rem_euclid(m as i64);
                o == 0 || o == 1 || o == m as i64 - 1
            };
            for k in 0..n[0] * n[1] * n[2] {
                let c = [(k % n[0]) as u32, ((k / n[0]) % n[1]) as u32, (k / (n[0] * n[1])) as u32];
                let mut got: Vec<u32> = cells.neighbours_of(c).collect();
                got.sort_unstable();
                got.dedup();
                let want: Vec<u32> = (0..n[0] * n[1] * n[2])
                    .filter(|&q| {
                        let cq = [(q % n[0]) as u32, ((q / n[0]) % n[1]) as u32, (q / (n[0] * n[1])) as u32];
                        (0..3).all(|a| near(c[a], cq[a], n[a]))
                    })
                    .map(|q| q as u32)
                    .collect();
                assert_eq!(got, want, "cell {c:?} of {n:?}");
                assert_eq!(got.len(), if d == 2 { 9 } else { 27 });
            }
        }
    }

    /// After particles moved between cells one by one (insert, remove) and then all their coordinates changed,
    /// `relink` leaves lists that hold exactly the particles filed under each cell, in ascending order, with
    /// consistent back links, on a grid where most cells are empty and some hold several.
    #[test]
    fn relink_files_every_particle_under_its_coordinates() {
        let mut cells = Cells::new(3, 6.0, 1.0, 1.0, 40);
        let cell = |k: usize| [(k % 6) as u32, ((k / 6) % 6) as u32, (k / 36 % 6) as u32];
        for i in 0..40 {
            cells.insert(i, cell(i * 7 % 5));
        }
        for i in (0..40).step_by(3) {
            cells.remove(i);
            cells.insert(i, cell(100 + i));
        }
        for i in 0..40 {
            cells.coord[i] = cell((i * 13) % 11 + 50);
        }
        cells.relink();
        let mut seen = 0;
        for k in 0..cells.head.len() {
            let mut members = Vec::new();
            let (mut j, mut before) = (cells.head[k], NONE);
            while j != NONE {
                assert_eq!(cells.prev[j as usize], before, "back link of {j}");
                members.push(j as usize);
                before = j;
                j = cells.next[j as usize];
            }
            let want: Vec<usize> = (0..40).filter(|&i| cells.index(cells.coord[i]) == k).collect();
            assert_eq!(members, want, "cell {k}");
            seen += members.len();
        }
        assert_eq!(seen, 40);
    }
}
