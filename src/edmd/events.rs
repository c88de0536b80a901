//! The event queue: a binary min-heap of (time, particle, generation) entries, one live entry per particle.
//! An entry is stale when its generation differs from the particle's (the particle was re-predicted since);
//! stale entries are dropped when popped. The heap is rebuilt in bulk (O(N) heapify) after every kick.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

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
        other.t.total_cmp(&self.t).then_with(|| other.particle.cmp(&self.particle))
    }
}

impl PartialOrd for Event {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// Min-heap of events.
#[derive(Debug, Clone, Default)]
pub struct Queue {
    heap: BinaryHeap<Event>,
}

impl Queue {
    /// Replace the content by `events` in O(len) (heapify).
    pub fn rebuild(&mut self, events: Vec<Event>) {
        self.heap = BinaryHeap::from(events);
    }

    pub fn push(&mut self, e: Event) {
        self.heap.push(e);
    }

    /// The earliest entry, without removing it.
    pub fn peek(&self) -> Option<Event> {
        self.heap.peek().copied()
    }

    pub fn pop(&mut self) -> Option<Event> {
        self.heap.pop()
    }

    pub fn len(&self) -> usize {
        self.heap.len()
    }

    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }

    pub fn clear(&mut self) {
        self.heap.clear();
    }
}
