//! Particle state: one 64-byte record per particle (position, its time, velocity, species), so that a candidate
//! read by the collision scans costs one cache line.
//!
//! Positions are stored at each particle's own time `t` (relative to the current window start) and
//! extrapolated on demand (free flight between collisions and kicks). Disks (d = 2) keep the third component
//! at zero, so one code path serves both dimensions.

/// One particle's free flight: position `x` at window time `t`, velocity `v`, species index.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Particle {
    /// Position components x, y, z at time `t`.
    pub x: [f64; 3],
    /// Time (relative to the window start) at which `x` is valid.
    pub t: f64,
    /// Velocity components.
    pub v: [f64; 3],
    /// Species index.
    pub species: u16,
}

/// Positions, velocities and per-particle bookkeeping.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Spatial dimension (2 or 3).
    pub dimension: usize,
    /// Box edge L (cubic/square periodic box).
    pub box_length: f64,
    /// The particles' flights.
    pub particles: Vec<Particle>,
    /// Collision counter: bumped at each collision, invalidates the events other particles predicted with this
    /// one as partner.
    pub collisions: Vec<u64>,
    /// Absolute time (code units) of the last collision, for the TC collapse guard; -inf if none.
    pub last_collision: Vec<f64>,
}

impl State {
    /// A state from per-component arrays (all of one length): positions `x` at times `t`, velocities `v`. The
    /// arrays are consumed, so that they are freed before the simulation around the state is built.
    #[allow(clippy::too_many_arguments)]
    pub fn from_arrays(
        dimension: usize,
        box_length: f64,
        x: [Vec<f64>; 3],
        v: [Vec<f64>; 3],
        species: Vec<u16>,
        t: Vec<f64>,
        collisions: Vec<u64>,
        last_collision: Vec<f64>,
    ) -> State {
        let particles = (0..species.len())
            .map(|i| Particle {
                x: [x[0][i], x[1][i], x[2][i]],
                t: t[i],
                v: [v[0][i], v[1][i], v[2][i]],
                species: species[i],
            })
            .collect();
        State { dimension, box_length, particles, collisions, last_collision }
    }

    /// A state at rest in time (every particle at window time 0, no collision yet).
    pub fn at_start(dimension: usize, box_length: f64, x: [Vec<f64>; 3], v: [Vec<f64>; 3], species: Vec<u16>) -> State {
        let n = species.len();
        State::from_arrays(dimension, box_length, x, v, species, vec![0.0; n], vec![0; n], vec![f64::NEG_INFINITY; n])
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// No particles.
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// Position component `a` of every particle (at its own time).
    pub fn positions(&self, a: usize) -> Vec<f64> {
        self.particles.iter().map(|p| p.x[a]).collect()
    }

    /// Velocity component `a` of every particle.
    pub fn velocities(&self, a: usize) -> Vec<f64> {
        self.particles.iter().map(|p| p.v[a]).collect()
    }

    /// Species index of every particle.
    pub fn species_indices(&self) -> Vec<u16> {
        self.particles.iter().map(|p| p.species).collect()
    }

    /// Species index of particle i.
    #[inline(always)]
    pub fn species(&self, i: usize) -> usize {
        self.particles[i].species as usize
    }

    /// Position of particle i at window time `now`.
    #[inline(always)]
    pub fn position_at(&self, i: usize, now: f64) -> [f64; 3] {
        self.particles[i].position_at(now)
    }

    /// Move particle i along its free flight to window time `now`.
    #[inline]
    pub fn advance(&mut self, i: usize, now: f64) {
        let p = &mut self.particles[i];
        let dt = now - p.t;
        if dt != 0.0 {
            for a in 0..3 {
                p.x[a] += p.v[a] * dt;
            }
        }
        p.t = now;
    }

    /// Velocity of particle i.
    #[inline]
    pub fn velocity(&self, i: usize) -> [f64; 3] {
        self.particles[i].v
    }

    /// Minimum-image separation b - a of two points in the periodic box (positions within one box length of
    /// [0, L), which the cell bookkeeping guarantees).
    #[inline]
    pub fn minimum_image(&self, a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        let mut d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        for c in d.iter_mut().take(self.dimension) {
            *c = minimum_image(*c, self.box_length);
        }
        d
    }
}

impl Particle {
    /// Position at window time `now`.
    #[inline(always)]
    pub fn position_at(&self, now: f64) -> [f64; 3] {
        let dt = now - self.t;
        [self.x[0] + self.v[0] * dt, self.x[1] + self.v[1] * dt, self.x[2] + self.v[2] * dt]
    }
}

/// The minimum image of one separation component `d` in a periodic box of edge `l` (|d| < 3l/2).
#[inline]
pub fn minimum_image(d: f64, l: f64) -> f64 {
    let h = 0.5 * l;
    if d > h {
        d - l
    } else if d < -h {
        d + l
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_particle_record_is_one_cache_line() {
        assert_eq!(std::mem::size_of::<Particle>(), 64);
        assert_eq!(std::mem::align_of::<Particle>(), 64);
    }
}
