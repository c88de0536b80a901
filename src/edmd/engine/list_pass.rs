//! The bulk re-prediction from the Verlet list (the window-start pass of the dense kicked path), split from
//! `engine.rs`: a child module, so it reads the simulation's private buffers.

use std::ops::Range;

use rayon::prelude::*;

use super::Simulation;
use crate::edmd::batch::{Batch, better};
use crate::edmd::cells::Cells;
use crate::edmd::predict::{NONE, Offsets, Prediction, cell_shift, listed_separation, scan_offsets};
use crate::edmd::state::State;
use crate::edmd::verlet::Verlet;

/// Blocks of the list pass for 8192 or more pairs on more than one thread (see `predict_from_list`): enough for two
/// cores, few enough that the per-block running bests (N entries each) stay cheap to merge.
const PAIR_BLOCKS: usize = 2;

impl Simulation {
    /// The bulk re-prediction from the Verlet list: a cold particle against its listed neighbours that sit in
    /// adjacent cells, a hot one against all neighbouring cells, and every pair a hot particle meets there is
    /// offered to its cold partner too. Every pair that can collide in the window is solved with the arithmetic
    /// of [`scan_offsets`] (once per pair), so the predictions equal those of the full cell scan.
    pub(super) fn predict_from_list(&mut self) {
        let window = self.config.window;
        let ns = self.config.species.len();
        let (st, cells, sigma, vl) = (&self.state, &self.cells, &self.sigma, &self.verlet);
        let z = if st.dimension == 2 { Offsets::ZERO } else { Offsets::ALL };
        // Each hot particle's own scan, keeping every partner it meets in the window: the pair (h, j) solved
        // from j's side has the separation and relative velocity negated exactly ((x_h − x_j) − shift against
        // (x_j − x_h) + shift), hence the same contact time, so the hot scan's times are j's offers.
        let hot: Vec<(Prediction, Vec<(u32, f64)>)> = vl
            .hot
            .par_iter()
            .with_min_len(64)
            .map(|&h| {
                let (mut p, mut met) = (Prediction::EMPTY, Vec::new());
                scan_offsets::<true>(
                    st,
                    cells,
                    sigma,
                    ns,
                    h as usize,
                    0.0,
                    window,
                    [Offsets::ALL, Offsets::ALL, z],
                    &mut p,
                    &mut met,
                    &mut Batch::new(),
                );
                (p, met)
            })
            .collect();
        // Each listed pair of cold particles that may meet in the window, once (the list holds each pair once),
        // offered to both: the separation (x_j − x_i) + shift is antisymmetric, so both get the contact time their
        // own scan would give. With more than one thread the pairs go in PAIR_BLOCKS blocks, each with its own
        // running bests, merged after: every pair's time is computed the same way in any block, and the (time,
        // index) minimum does not depend on the order of the offers, so neither the blocks nor the thread count
        // change the result.
        let pairs = vl.in_reach();
        let blocks = if pairs >= 8192 && rayon::current_num_threads() > 1 { PAIR_BLOCKS } else { 1 };
        let solve_pairs =
            |range: Range<usize>, best: &mut [(f64, u32)]| solve_listed(vl, st, cells, sigma, ns, window, range, best);
        let n = st.len();
        let best = &mut self.pair_best;
        best.clear();
        best.resize(n, (window, NONE));
        if blocks == 1 {
            solve_pairs(0..pairs, best);
        } else {
            let per = pairs.div_ceil(blocks);
            let parts: Vec<Vec<(f64, u32)>> = (0..blocks)
                .into_par_iter()
                .map(|b| {
                    let mut local = vec![(window, NONE); n];
                    solve_pairs(b * per..((b + 1) * per).min(pairs), &mut local);
                    local
                })
                .collect();
            for part in &parts {
                for (b, &(t, j)) in best.iter_mut().zip(part) {
                    if better(t, j, b.0, b.1, window) {
                        *b = (t, j);
                    }
                }
            }
        }
        for (&h, (_, met)) in vl.hot.iter().zip(&hot) {
            for &(j, t) in met {
                let b = &mut best[j as usize];
                if !vl.is_hot(j as usize) && better(t, h, b.0, b.1, window) {
                    *b = (t, h);
                }
            }
        }
        for (p, &(t, j)) in self.predictions.iter_mut().zip(best.iter()) {
            *p = Prediction::EMPTY;
            if j != NONE {
                p.t_collision = t;
                p.partner = j;
                p.partner_collisions = st.collisions[j as usize];
            }
        }
        for (&h, (p, _)) in vl.hot.iter().zip(hot) {
            self.predictions[h as usize] = p;
        }
    }
}

crate::edmd::simd::avx2_dispatch! {
    /// The listed pairs `range` of cold particles that may meet in the window, solved in batches and offered to both
    /// partners' running bests `best`.
    #[allow(clippy::too_many_arguments)]
    fn solve_listed(
        vl: &Verlet,
        st: &State,
        cells: &Cells,
        sigma: &[f64],
        ns: usize,
        window: f64,
        range: Range<usize>,
        best: &mut [(f64, u32)],
    ) {
        let mut batch: Batch<(u32, u32)> = Batch::new();
        for (&[i, j], &gap) in vl.pairs[range.clone()].iter().zip(&vl.gap[range]) {
            let (i, j) = (i as usize, j as usize);
            // Too far apart to meet in this window, or one of the two is hot.
            if !vl.may_meet(gap, vl.reach[i], vl.reach[j]) {
                continue;
            }
            if let Some(shift) = cell_shift(st, cells, i, j) {
                let (r, w) = listed_separation(st, i, j, shift);
                batch.push(r, w, sigma[st.species(i) * ns + st.species(j)], (i as u32, j as u32));
                if batch.is_full() {
                    batch.offer_to_both(best, window, |i| i as u32);
                }
            }
        }
        batch.offer_to_both(best, window, |i| i as u32);
    }
}
