//! Particle state in structure-of-arrays form: one contiguous array per Cartesian component.
//!
//! Positions are stored at each particle's own time `t[i]` (relative to the current window start) and
//! extrapolated on demand (free flight between collisions and kicks). Disks (d = 2) keep the third component
//! at zero, so one code path serves both dimensions.

/// Positions, velocities and per-particle bookkeeping.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Spatial dimension (2 or 3).
    pub dimension: usize,
    /// Box edge L (cubic/square periodic box).
    pub box_length: f64,
    /// Position components x, y, z at time `t[i]`.
    pub x: [Vec<f64>; 3],
    /// Velocity components.
    pub v: [Vec<f64>; 3],
    /// Species index of each particle.
    pub species: Vec<u16>,
    /// Time (relative to the window start) at which `x` is valid.
    pub t: Vec<f64>,
    /// Collision counter: bumped at each collision, invalidates the events other particles predicted with this
    /// one as partner.
    pub collisions: Vec<u64>,
    /// Absolute time (code units) of the last collision, for the TC collapse guard; -inf if none.
    pub last_collision: Vec<f64>,
}

impl State {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.species.len()
    }

    /// No particles.
    pub fn is_empty(&self) -> bool {
        self.species.is_empty()
    }

    /// Position of particle i at window time `now`.
    #[inline(always)]
    pub fn position_at(&self, i: usize, now: f64) -> [f64; 3] {
        let dt = now - self.t[i];
        [self.x[0][i] + self.v[0][i] * dt, self.x[1][i] + self.v[1][i] * dt, self.x[2][i] + self.v[2][i] * dt]
    }

    /// Move particle i along its free flight to window time `now`.
    #[inline]
    pub fn advance(&mut self, i: usize, now: f64) {
        let dt = now - self.t[i];
        if dt != 0.0 {
            for a in 0..3 {
                self.x[a][i] += self.v[a][i] * dt;
            }
        }
        self.t[i] = now;
    }

    /// Velocity of particle i.
    #[inline]
    pub fn velocity(&self, i: usize) -> [f64; 3] {
        [self.v[0][i], self.v[1][i], self.v[2][i]]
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
