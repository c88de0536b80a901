//! The event queue: a two-level calendar of (time, particle, generation) entries over the current window, one
//! live entry per particle. An entry is stale when its generation differs from the particle's (the particle was
//! re-predicted since); stale entries are dropped when popped. The queue is rebuilt in bulk at every window
//! start.
//!
//! Only events inside the window [0, W) are ever queued, and an event is never earlier than the last one
//! popped (predictions start at the current time). So the window is cut into B equal blocks (B a power of two,
//! about one per [`PER_BLOCK`] entries of the bulk rebuild): the entries of the current block sit in a small
//! sorted vector (a few dozen entries, in L1; earliest last, so a pop is O(1) and a push is a binary search and a
//! short move), those of later blocks in unsorted vectors, appended to in O(1); when the current block is
//! exhausted the next block's vector is sorted. On md-elastic the sorted block is 4–5 % faster in total than a
//! binary heap (whose unpredictable sift-down comparisons cost more than the moves). The order is the total
//! order (time, then particle index) a single binary heap would give, so the event sequence, and hence the
//! trajectory, does not depend on the queue's layout.

use std::cmp::Ordering;

/// Entries of the bulk rebuild per block (sets the block width).
pub const PER_BLOCK: usize = 32;

/// One queued event; what it is (collision or crossing) is read from the particle's prediction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// Window time of the event.
    pub t: f64,
    pub particle: u32,
    pub generation: u32,
}

impl Eq for Event {}

impl Ord for Event {
    /// Reversed (earliest first); ties broken by particle index, so the order never depends on insertion order.
    fn cmp(&self, other: &Self) -> Ordering {
        // Event times are never negative (nor -0.0), and for non-negative floats the bit patterns order as the
        // values do (a NaN last, as in `total_cmp`): one integer comparison of (time bits, particle).
        let key = |e: &Event| ((e.t.to_bits() as u128) << 32) | e.particle as u128;
        key(other).cmp(&key(self))
    }
}

impl PartialOrd for Event {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Two-level calendar queue over one window.
#[derive(Debug, Clone, Default)]
pub struct Queue {
    /// Entries of the current block, sorted by [`Event`]'s order: the earliest last.
    sorted: Vec<Event>,
    /// Unsorted entries of every later block (those of blocks up to `current` are in `sorted`).
    later: Vec<Vec<Event>>,
    /// Blocks per unit window time (B / W).
    per_time: f64,
    /// The block whose entries are in `sorted`.
    current: usize,
    /// Blocks in use (a power of two, at most `later.len()`).
    blocks: usize,
    len: usize,
    /// Stale entries dropped when their block was loaded (see [`Queue::take_dropped`]).
    dropped: u64,
}

impl Queue {
    /// Replace the content by `events`, all inside the window [0, `window`).
    pub fn rebuild(&mut self, events: &[Event], window: f64) {
        let nb = (events.len() / PER_BLOCK).next_power_of_two().max(1);
        // The block vectors (and their capacity) are kept across windows; only the first `blocks` are in use.
        if self.later.len() < nb {
            self.later.resize_with(nb, Vec::new);
        }
        for b in &mut self.later[..self.blocks.max(nb)] {
            b.clear();
        }
        self.blocks = nb;
        self.per_time = nb as f64 / window;
        self.current = 0;
        self.len = events.len();
        let mut first = std::mem::take(&mut self.sorted);
        first.clear();
        for &e in events {
            let b = self.block(e.t);
            if b == 0 { first.push(e) } else { self.later[b].push(e) }
        }
        first.sort_unstable();
        self.sorted = first;
    }

    #[inline]
    fn block(&self, t: f64) -> usize {
        // t >= 0 and t < window; the clamps guard rounding at the ends (and a NaN, which goes last).
        let b = (t * self.per_time) as usize;
        b.clamp(self.current, self.blocks - 1)
    }

    pub fn push(&mut self, e: Event) {
        let b = self.block(e.t);
        if b == self.current {
            let at = self.sorted.partition_point(|x| *x < e);
            self.sorted.insert(at, e);
        } else {
            self.later[b].push(e);
        }
        self.len += 1;
    }

    /// Load blocks until `sorted` holds the earliest entry (false when the queue is empty). A block's entries that
    /// are already stale (their generation is no longer the particle's, `generation`) are dropped before it is
    /// sorted: they would be dropped when popped anyway, and a particle's generation only moves on, so they never
    /// become live again. They are counted in `dropped`.
    #[inline]
    fn settle(&mut self, generation: &[u32]) -> bool {
        while self.len > 0 && self.sorted.is_empty() {
            self.current += 1;
            let mut block = std::mem::take(&mut self.later[self.current]);
            let mut v = std::mem::take(&mut self.sorted);
            v.clear();
            self.later[self.current] = v;
            let before = block.len();
            block.retain(|e| generation[e.particle as usize] == e.generation);
            let gone = before - block.len();
            self.len -= gone;
            self.dropped += gone as u64;
            block.sort_unstable();
            self.sorted = block;
        }
        self.len > 0
    }

    /// The earliest entry, without removing it (`generation`: the particles' current generations).
    pub fn peek(&mut self, generation: &[u32]) -> Option<Event> {
        if self.settle(generation) { self.sorted.last().copied() } else { None }
    }

    pub fn pop(&mut self, generation: &[u32]) -> Option<Event> {
        if self.settle(generation) {
            self.len -= 1;
            self.sorted.pop()
        } else {
            None
        }
    }

    /// Stale entries dropped unpopped so far (and the count reset).
    pub fn take_dropped(&mut self) -> u64 {
        std::mem::take(&mut self.dropped)
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn clear(&mut self) {
        self.sorted.clear();
        for b in &mut self.later[..self.blocks] {
            b.clear();
        }
        self.current = 0;
        self.len = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// Interleaved pushes (never before the last pop) and pops give the (time, index) order of a sorted list.
    #[test]
    fn pops_in_time_then_index_order() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let window = 0.7;
        let initial: Vec<Event> = (0..300)
            .map(|i| Event { t: (rng.random::<f64>() * window * 10.0).floor() / 10.0, particle: i, generation: 0 })
            .collect();
        let mut q = Queue::default();
        q.rebuild(&initial, window);
        let mut reference = initial;
        let mut now = 0.0;
        let mut popped = 0;
        // Every entry is live: particle 300 + k is pushed once, with generation k.
        let generation: Vec<u32> = (0..2400u32).map(|i| i.saturating_sub(300)).collect();
        while let Some(e) = q.pop(&generation) {
            reference.sort_by(|a, b| a.t.total_cmp(&b.t).then(a.particle.cmp(&b.particle)));
            let expected = reference.remove(0);
            assert_eq!(e, expected);
            assert!(e.t >= now);
            now = e.t;
            popped += 1;
            if popped < 2000 && rng.random::<f64>() < 0.9 {
                let t = now + (window - now) * rng.random::<f64>().powi(3);
                let f = Event { t, particle: 300 + popped, generation: popped };
                q.push(f);
                reference.push(f);
            }
            assert_eq!(q.len(), reference.len());
        }
        assert!(reference.is_empty() && popped > 1000);
    }

    /// Re-predicted particles leave stale entries behind (a new generation, a new entry): the live entries pop in
    /// (time, index) order whatever happened to the stale ones, and every stale entry is either popped (and
    /// dropped by the caller) or dropped by the queue when its block is loaded, exactly once.
    #[test]
    fn stale_entries_are_dropped_once_and_live_ones_keep_their_order() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let (n, window) = (400usize, 1.0);
        let mut generation = vec![0u32; n];
        let initial: Vec<Event> =
            (0..n).map(|i| Event { t: rng.random::<f64>() * window, particle: i as u32, generation: 0 }).collect();
        let mut q = Queue::default();
        q.rebuild(&initial, window);
        // The live entry of each particle (None once popped).
        let mut live: Vec<Option<Event>> = initial.iter().copied().map(Some).collect();
        let (mut now, mut superseded, mut stale_popped, mut pops) = (0.0, 0u64, 0u64, 0);
        while let Some(e) = q.pop(&generation) {
            if e.generation != generation[e.particle as usize] {
                stale_popped += 1;
                continue;
            }
            let earliest = live.iter().flatten().min_by(|a, b| b.cmp(a)).copied();
            assert_eq!(Some(e), earliest);
            assert!(e.t >= now);
            now = e.t;
            live[e.particle as usize] = None;
            pops += 1;
            // Re-predict a few particles (the popped one among them): their old entries go stale.
            for _ in 0..3 {
                let i = if rng.random::<f64>() < 0.3 { e.particle as usize } else { rng.random_range(0..n) };
                if pops > 3000 {
                    break;
                }
                generation[i] += 1;
                superseded += live[i].is_some() as u64;
                let t = now + (window - now) * rng.random::<f64>();
                let f = Event { t, particle: i as u32, generation: generation[i] };
                q.push(f);
                live[i] = Some(f);
            }
        }
        assert!(live.iter().all(Option::is_none) && pops > 3000);
        let dropped = q.take_dropped();
        assert!(dropped > 100 && stale_popped > 10, "dropped {dropped}, popped stale {stale_popped}");
        assert_eq!(dropped + stale_popped, superseded);
    }
}
