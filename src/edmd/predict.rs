//! Event prediction: a particle's next collision (the cell scan and the neighbour-list pass share one pair
//! kernel and one order-independent minimum) and its next cell crossing, inside the current window.

use super::batch::{Batch, better};
use super::cells::Cells;
use super::collision::pair_time;
use super::state::State;

/// No partner.
pub const NONE: u32 = u32::MAX;

/// A particle's next collision and next cell crossing inside the current window (∞ when none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prediction {
    pub t_collision: f64,
    pub partner: u32,
    /// The partner's collision counter when predicted; the prediction is stale once it changes.
    pub partner_collisions: u64,
    pub t_crossing: f64,
    pub axis: u8,
    pub direction: i8,
}

impl Prediction {
    pub(super) const EMPTY: Prediction = Prediction {
        t_collision: f64::INFINITY,
        partner: NONE,
        partner_collisions: 0,
        t_crossing: f64::INFINITY,
        axis: 0,
        direction: 0,
    };

    /// Time of the earlier of the two events.
    #[inline]
    pub fn time(&self) -> f64 {
        self.t_collision.min(self.t_crossing)
    }
}

#[inline]
pub(super) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Full prediction for particle i at window time `now`: earliest collision with any particle of the adjacent
/// cells (ties to the lower index) and earliest cell crossing; events at or after `window` are dropped.
#[allow(clippy::too_many_arguments)]
pub(super) fn predict(
    st: &State,
    cells: &Cells,
    sigma: &[f64],
    ns: usize,
    i: usize,
    now: f64,
    window: f64,
    batch: &mut Batch<u32>,
) -> Prediction {
    let mut p = Prediction::EMPTY;
    let z = if st.dimension == 2 { Offsets::ZERO } else { Offsets::ALL };
    scan_offsets::<false>(
        st,
        cells,
        sigma,
        ns,
        i,
        now,
        window,
        [Offsets::ALL, Offsets::ALL, z],
        &mut p,
        &mut Vec::new(),
        batch,
    );
    crossing(st, cells, i, now, window, &mut p);
    p
}

/// Image shift of particle j as seen from particle i when their cells are adjacent (None otherwise): the shift
/// [`scan_offsets`] applies to j's cell (offset -1, 0 or +1 per axis from i's cell, ±L across the boundary).
#[inline(always)]
pub(super) fn cell_shift(st: &State, cells: &Cells, i: usize, j: usize) -> Option<[f64; 3]> {
    let (ci, cj) = (cells.coord[i], cells.coord[j]);
    // Most pairs are one cell apart at most without wrapping: then j's cell is i's offset cell itself, no shift.
    let near = |a: usize| (cj[a] as i64 - ci[a] as i64).abs() <= 1;
    if near(0) & near(1) & near(2) {
        return Some([0.0; 3]);
    }
    let l = st.box_length;
    let mut shift = [0.0f64; 3];
    let mut adjacent = true;
    // Written with selects instead of branches: the offsets are unpredictable.
    for a in 0..3 {
        let n = cells.n[a] as i64;
        let d = cj[a] as i64 - ci[a] as i64;
        let dd = if d < 0 { d + n } else { d };
        let o = if dd == n - 1 { -1 } else { dd };
        adjacent &= n == 1 || o <= 1;
        let q = ci[a] as i64 + o;
        let up = if q >= n { l } else { 0.0 };
        let down = if q < 0 { l } else { 0.0 };
        shift[a] = if n == 1 { 0.0 } else { up - down };
    }
    if adjacent { Some(shift) } else { None }
}

/// Separation r = (x_j − x_i) + shift and relative velocity w = v_j − v_i of i and j at window time 0 (both
/// synchronised), j's cell shifted by `shift` as in every scan.
#[inline(always)]
pub(super) fn listed_separation(st: &State, i: usize, j: usize, shift: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let (a, b) = (&st.particles[i], &st.particles[j]);
    let w = [b.v[0] - a.v[0], b.v[1] - a.v[1], b.v[2] - a.v[2]];
    let r = [(b.x[0] - a.x[0]) + shift[0], (b.x[1] - a.x[1]) + shift[1], (b.x[2] - a.x[2]) + shift[2]];
    (r, w)
}

/// Offer partner j (separation `r`, relative velocity `w`, contact distance `sg`) at window time `now` to the
/// running candidate (`best_t` absolute window time, `best_j`), solving up to absolute time `until` (the running
/// best, or the window end to learn every contact in the window): the one pair-prediction kernel ([`pair_time`])
/// and the one order-independent minimum (earliest time, ties to the lower index, only events inside the window),
/// so every scan predicts the same event from the same candidates. Returns the contact time found, if any.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn offer(
    r: [f64; 3],
    w: [f64; 3],
    sg: f64,
    j: usize,
    now: f64,
    until: f64,
    window: f64,
    best_t: &mut f64,
    best_j: &mut u32,
) -> Option<f64> {
    let t = now + pair_time(r, w, sg, until - now)?;
    if better(t, j as u32, *best_t, *best_j, window) {
        *best_t = t;
        *best_j = j as u32;
    }
    Some(t)
}

/// Offsets to scan along one axis (at most 3).
#[derive(Clone, Copy)]
pub(super) struct Offsets {
    v: [i64; 3],
    len: usize,
}

impl Offsets {
    pub(super) const ALL: Offsets = Offsets { v: [-1, 0, 1], len: 3 };
    pub(super) const ZERO: Offsets = Offsets { v: [0, 0, 0], len: 1 };
    pub(super) fn one(d: i64) -> Offsets {
        Offsets { v: [d, 0, 0], len: 1 }
    }
}

/// Offer every candidate of the batch (partner indices as ids) to the running best, then empty it.
#[inline(always)]
fn offer_batch(batch: &mut Batch<u32>, now: f64, window: f64, best_t: &mut f64, best_j: &mut u32) {
    let times = batch.times(now);
    for (&t, &j) in times.iter().zip(&batch.id).take(batch.len) {
        if better(t, j, *best_t, *best_j, window) {
            *best_t = t;
            *best_j = j;
        }
    }
    batch.len = 0;
}

super::simd::avx2_dispatch! {
    /// Improve p's collision candidate with the particles of the cells at the given offsets from i's cell.
    /// The periodic image of each neighbouring cell follows from its offset (a wrapped offset shifts by ±L),
    /// so no minimum-image branches are needed per pair; the pairs are solved in branch-free batches ([`Batch`]).
    /// With `RECORD` every partner met within the window also goes into `met` with its contact time (each pair then
    /// solved by [`offer`] up to the window end: the same times, see `predict_from_list`). `batch` is scratch (empty on
    /// entry and on return).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(super) fn scan_offsets<const RECORD: bool>(
        st: &State,
        cells: &Cells,
        sigma: &[f64],
        ns: usize,
        i: usize,
        now: f64,
        window: f64,
        off: [Offsets; 3],
        p: &mut Prediction,
        met: &mut Vec<(u32, f64)>,
        batch: &mut Batch<u32>,
    ) {
        debug_assert_eq!(batch.len, 0);
        let c = cells.coord[i];
        let l = st.box_length;
        // Per axis: wrapped cell coordinate and image shift of each offset.
        let mut coord = [[0u32; 3]; 3];
        // Four entries per axis, so that the image lookup (indices masked to 0..4) needs no bounds check.
        let mut shift = [[0.0f64; 4]; 3];
        let mut shifted = false;
        for a in 0..3 {
            let (n, ca) = (cells.n[a] as i64, c[a] as i64);
            if off[a].len == 3 && ca >= 1 && ca + 1 < n {
                // All three offsets inside the grid (most axes of most scans): no wrap, no shift.
                coord[a] = [c[a] - 1, c[a], c[a] + 1];
                continue;
            }
            for k in 0..off[a].len {
                let (q, shift_k) = super::cells::wrap_image(ca + off[a].v[k], n, l);
                coord[a][k] = q as u32;
                shift[a][k] = shift_k;
                shifted |= shift_k != 0.0;
            }
        }
        // Away from the box faces no offset wraps (most scans): one predictable branch per scan, and then no image
        // lookup per cell.
        let scan = Scan { st, cells, sigma, si: st.species(i) * ns, i, now, window, off, coord, shift };
        // The whole 3 x 3 x 3 neighbourhood (a re-prediction in d = 3) with constant loop bounds, unrolled.
        let full = off.iter().all(|o| o.len == 3);
        match (!shifted, full) {
            (true, true) => scan.members::<RECORD, false, true>(p, met, batch),
            (true, false) => scan.members::<RECORD, false, false>(p, met, batch),
            (false, true) => scan.members::<RECORD, true, true>(p, met, batch),
            (false, false) => scan.members::<RECORD, true, false>(p, met, batch),
        }
    }
}

/// One scan of [`scan_offsets`]: particle i at window time `now`, the wrapped cell coordinates and image shifts of
/// its offsets per axis.
struct Scan<'a> {
    st: &'a State,
    cells: &'a Cells,
    sigma: &'a [f64],
    si: usize,
    i: usize,
    now: f64,
    window: f64,
    off: [Offsets; 3],
    coord: [[u32; 3]; 3],
    shift: [[f64; 4]; 3],
}

impl Scan<'_> {
    /// The members of the scanned cells offered to p's candidate; `SHIFTED` when some offset wraps (each cell's
    /// image shift then added to its members' separations; without, the sums are those of a zero shift); `FULL`
    /// when all three offsets are scanned on every axis.
    #[inline(always)]
    fn members<const RECORD: bool, const SHIFTED: bool, const FULL: bool>(
        &self,
        p: &mut Prediction,
        met: &mut Vec<(u32, f64)>,
        batch: &mut Batch<u32>,
    ) {
        let (st, cells, off, coord, shift) = (self.st, self.cells, self.off, self.coord, self.shift);
        let (i, now, window) = (self.i, self.now, self.window);
        let pi = st.position_at(i, now);
        let vi = st.velocity(i);
        let (mut best_t, mut best_j) = (p.t_collision.min(window), p.partner);
        // The non-empty cells to scan and the image base of each, first (compacted without branches: most cells
        // are empty, and an unpredictable loop exit per empty cell cost more than the pairs); then one flat loop
        // over their members. The candidates are those of all the cells, and `offer` does not depend on their
        // order, so the prediction is the same.
        // Each cell's image shift is kept as its offsets' positions (kx | ky << 2 | kz << 4) and looked up per cell.
        let mut heads = [NONE; 27];
        let mut codes = [0u8; 27];
        let mut m = 0;
        // The linear cell index (z n_y + y) n_x + x of `Cells::index`, from per-row offsets computed once.
        let (n0, n1) = (cells.n[0], cells.n[1]);
        let zrow: [usize; 3] = std::array::from_fn(|k| coord[2][k] as usize * n1 * n0);
        let yrow: [usize; 3] = std::array::from_fn(|k| coord[1][k] as usize * n0);
        let len = if FULL { [3; 3] } else { off.map(|o| o.len) };
        for (kz, &zr) in zrow.iter().enumerate().take(len[2]) {
            for (ky, &yr) in yrow.iter().enumerate().take(len[1]) {
                for (kx, &x) in coord[0].iter().enumerate().take(len[0]) {
                    let h = cells.head[zr + yr + x as usize];
                    heads[m] = h;
                    if SHIFTED {
                        codes[m] = (kx | ky << 2 | kz << 4) as u8;
                    }
                    m += (h != NONE) as usize;
                }
            }
        }
        let base_of = |code: u8| {
            let code = code as usize;
            [shift[0][code & 3], shift[1][(code >> 2) & 3], shift[2][(code >> 4) & 3]]
        };
        let n = st.len();
        let (particles, next) = (&st.particles[..n], &cells.next[..n]);
        // Without RECORD the members are gathered into a batch (separation, relative velocity, contact distance) and
        // solved without branches ([`Batch::times`]: the contact times of `offer`, bit for bit), the earliest kept by
        // the same order-independent minimum; with RECORD each is solved up to the window end and every contact kept.
        for (&head, &code) in heads[..m].iter().zip(&codes[..m]) {
            let base = if SHIFTED { base_of(code) } else { [0.0; 3] };
            let mut jj = head;
            while jj != NONE {
                let j = jj as usize;
                // The cell lists hold only particle indices < n (Cells::insert), so the slices of length n are indexed
                // in bounds; the checks are left to the optimiser.
                jj = next[j];
                if j == i {
                    continue;
                }
                // One record, one cache line: position, time, velocity and species of the candidate.
                let pj = &particles[j];
                let dt = now - pj.t;
                let w = [pj.v[0] - vi[0], pj.v[1] - vi[1], pj.v[2] - vi[2]];
                // (x_j - x_i) + shift: antisymmetric in i and j, as in the bulk search (snapshot.rs). Without a shift
                // the addition of zero is left out: it changes at most the sign of a zero component, which no contact
                // time depends on.
                let d =
                    [pj.x[0] + pj.v[0] * dt - pi[0], pj.x[1] + pj.v[1] * dt - pi[1], pj.x[2] + pj.v[2] * dt - pi[2]];
                let r = if SHIFTED { [d[0] + base[0], d[1] + base[1], d[2] + base[2]] } else { d };
                let sg = self.sigma[self.si + pj.species as usize];
                if RECORD {
                    if let Some(t) = offer(r, w, sg, j, now, window, window, &mut best_t, &mut best_j) {
                        met.push((j as u32, t));
                    }
                } else {
                    batch.push(r, w, sg, j as u32);
                    if batch.is_full() {
                        offer_batch(batch, now, window, &mut best_t, &mut best_j);
                    }
                }
            }
        }
        offer_batch(batch, now, window, &mut best_t, &mut best_j);
        if best_j != p.partner {
            p.t_collision = best_t;
            p.partner = best_j;
            p.partner_collisions = st.collisions[best_j as usize];
        }
    }
}

/// The one crossing solver: the earliest cell-wall crossing of particle i after window time `now`, if it lies
/// within the window. A wall farther than |v| (window - now) (with a relative margin of 1e-9) is not solved for,
/// and when no wall is nearer the crossing is left at ∞: a crossing at or after the window end is never
/// queued, and its value is never read (an event is the earlier of collision and crossing, and only events
/// inside the window are queued).
#[inline(always)]
pub(super) fn crossing(st: &State, cells: &Cells, i: usize, now: f64, window: f64, p: &mut Prediction) {
    crossing_of(st.position_at(i, now), st.velocity(i), cells.coord[i], st.dimension, cells, now, window, p);
}

/// [`crossing`] of a particle at position `pi` (at window time `now`) with velocity `v`, filed under cell `c`,
/// in `dimension` dimensions.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn crossing_of(
    pi: [f64; 3],
    v: [f64; 3],
    c: [u32; 3],
    dimension: usize,
    cells: &Cells,
    now: f64,
    window: f64,
    p: &mut Prediction,
) {
    let reach = (window - now) * (1.0 + 1e-9);
    // Four lanes (the axes, then a dummy outside the dimension), so that the axes are one vector operation.
    let on: [bool; 4] = std::array::from_fn(|a| a < dimension);
    let (x, v) = ([pi[0], pi[1], pi[2], 0.0], [v[0], v[1], v[2], 0.0]);
    let (c, width) = ([c[0], c[1], c[2], 0], [cells.width[0], cells.width[1], cells.width[2], 1.0]);
    // Per axis the wall ahead (gap along v) and whether it is within reach: a wall beyond reach is not a
    // crossing of this window; a particle already past its wall (rounding) and moving on crosses at once; a
    // component at rest never crosses.
    let gaps: [f64; 4] = std::array::from_fn(|a| {
        let lo = c[a] as f64 * width[a] - cells.margin;
        if v[a] > 0.0 { lo + width[a] + 2.0 * cells.margin - x[a] } else { lo - x[a] }
    });
    // Bitwise, not short-circuit: the signs are unpredictable.
    let within: [bool; 4] = std::array::from_fn(|a| {
        on[a] & (v[a] != 0.0) & !((gaps[a].abs() > v[a].abs() * reach) & (gaps[a] * v[a] > 0.0))
    });
    // In a short window most particles reach no wall: one predictable branch spares the divisions.
    if !(within[0] | within[1] | within[2]) {
        p.t_crossing = f64::INFINITY;
        return;
    }
    // The axes within reach are solved and the earliest kept by selects (in axis order, ties to the lower axis):
    // the signs of the velocity components are unpredictable, and a branch per axis cost more than the division.
    let t: [f64; 4] = std::array::from_fn(|a| now + (gaps[a] / v[a]).max(0.0));
    let (mut best, mut axis, mut direction) = (f64::INFINITY, p.axis, p.direction);
    for a in 0..3 {
        let take = within[a] & (t[a] < best);
        best = if take { t[a] } else { best };
        axis = if take { a as u8 } else { axis };
        direction = if take { if v[a] > 0.0 { 1 } else { -1 } } else { direction };
    }
    p.t_crossing = best;
    p.axis = axis;
    p.direction = direction;
}
