//! The run loop: setup (lattice start, Gaussian velocities), propagation window by window (events inside the
//! window, then synchronisation, the bath kick and a bulk rebuild of the queue), and the finish of a window.

use rand_distr::{Distribution, StandardNormal};

use crate::error::{Error, Result};
use crate::observe::{CycleIntegral, Phases, Sums, powers};

use super::batch::Batch;
use super::cells::{Cells, counting_sort};
use super::collision::resolve;
use super::config::Config;
use super::events::{Event, Queue};
use super::kick::{self, Thermostat};
use super::predict::{NONE, Offsets, Prediction, crossing, crossing_of, dot, predict, scan_offsets};
use super::snapshot::Snapshot;
use super::start;
use super::state::{Particle, State};
use super::streams::replica_rng;
use super::verlet::{self, Verlet};

mod list_pass;

/// With a bath the particles are renumbered in cell order at every this many window ends (at the window count,
/// which a checkpoint carries, so a resumed run renumbers where the uninterrupted one does). In one kick window
/// particles move a small fraction of a cell, so the order decays slowly, and renumbering at every kick cost
/// about a tenth of a dense kicked run. Without a bath windows last several collision times and the particles
/// are renumbered at every window end.
pub const RENUMBER_EVERY: u64 = 8;

/// Particles are filed afresh under their cells at every window start where the cell margin exceeds this
/// fraction of σ_max (see [`Simulation::finish`]).
pub const REFILE_MARGIN: f64 = 0.1;

/// Event and guard counters of a run (all windows so far).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counters {
    /// Binary collisions processed.
    pub collisions: u64,
    /// Cell crossings processed.
    pub crossings: u64,
    /// Popped entries found stale (own generation or partner's counter changed).
    pub stale: u64,
    /// Collisions made elastic by the TC collapse guard.
    pub tc_events: u64,
    /// Bath kicks applied (each to every particle).
    pub kicks: u64,
    /// Σ over collisions of J_ij |r_ij| (collisional virial, for the pressure).
    pub virial: f64,
    /// Σ over collisions of the kinetic energy lost.
    pub dissipated: f64,
}

/// One replica's simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    pub config: Config,
    pub state: State,
    pub cells: Cells,
    pub(crate) queue: Queue,
    pub(crate) predictions: Vec<Prediction>,
    pub(crate) generation: Vec<u32>,
    /// Completed windows; the current window starts at `windows * config.window`.
    pub windows: u64,
    pub counters: Counters,
    /// What acts at each window end (the paper's kick, or nothing).
    pub(crate) thermostat: Box<dyn Thermostat>,
    pub replica: u64,
    sigma: Vec<f64>,
    mass: Vec<f64>,
    event_cap: u64,
    /// Events of the current window processed so far (against `event_cap`).
    window_events: u64,
    /// Neighbour list for the bulk re-prediction (a cache: not part of the trajectory or of a checkpoint).
    pub(crate) verlet: Verlet,
    /// The packed window-start state of the bulk re-prediction without a list (a cache, like `verlet`).
    snapshot: Snapshot,
    /// The queue entries of the bulk rebuild (a buffer kept across windows).
    events: Vec<Event>,
    /// The running best (time, partner) per particle of the list pass (a buffer kept across windows).
    pair_best: Vec<(f64, u32)>,
    /// Scratch of the in-window scans (kept, so it is not zeroed per scan).
    batch: Batch<u32>,
    /// The time integral of the power sums over the current window, while one is being averaged
    /// ([`Simulation::begin_cycle`]); ended by the kick. Never part of a checkpoint (it lives inside a segment).
    pub(crate) cycle: Option<CycleIntegral>,
}

/// Mean particles per cell when the cells may be wider than σ_max (dilute gases). Smaller cells mean fewer
/// candidates per scan and more crossings per window; which wins depends on how far a particle flies in one
/// window. With a bath the window is one kick (short); without, several collision times. Measured at
/// φ = 0.00785 (one run each, ns per particle per window, N = 1000): kick windows (v_rms Δt ≈ 0.3 n^{-1/3})
/// 570 at 0.5 particles per cell, 456 at 0.25, 410-420 at 0.15; windows of 2 τ without bath, 0.25 best
/// (-10 % against 0.5), 0.15 no better than 0.5. At φ = 0.2 both give cells σ_max wide, 8-11 % faster
/// (md-elastic) than the 1.09 σ wide cells of 0.5 particles per cell.
pub fn cell_occupancy(config: &Config) -> f64 {
    if config.bath.is_some() { 0.15 } else { 0.25 }
}

impl Simulation {
    /// Set up replica `replica`: positions from [`start::positions`] (the shuffled lattice where it fits, else
    /// random sequential insertion, else insertion and growth); Gaussian velocities at `initial_temperature` for every species, total momentum removed.
    pub fn new(config: Config, replica: u64) -> Result<Simulation> {
        config.validate()?;
        let d = config.dimension;
        let n = config.particles();
        let l = config.box_length;
        let mut rng = replica_rng(config.seed, replica, 0);
        let mut species = Vec::with_capacity(n);
        for (s, &c) in config.counts.iter().enumerate() {
            species.extend(std::iter::repeat_n(s as u16, c));
        }
        let (x, _) = start::positions(&config, &species, &mut rng)?;
        let mut v = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for i in 0..n {
            let m = config.species[species[i] as usize].mass;
            let s = (config.initial_temperature / m).sqrt();
            for vv in v.iter_mut().take(d) {
                let z: f64 = StandardNormal.sample(&mut rng);
                vv[i] = s * z;
            }
        }
        let total_mass: f64 = species.iter().map(|&s| config.species[s as usize].mass).sum();
        for vv in v.iter_mut().take(d) {
            let p: f64 = (0..n).map(|i| config.species[species[i] as usize].mass * vv[i]).sum();
            let u = p / total_mass;
            for c in vv.iter_mut() {
                *c -= u;
            }
        }
        let state = State::at_start(d, l, x, v, species);
        let thermostat = kick::thermostat_for(&config, replica);
        Self::assemble(config, state, thermostat, replica, 0, Counters::default(), None)
    }

    /// Build the derived tables, the cells (from `coord` when restoring, else from positions) and the queue.
    pub(crate) fn assemble(
        config: Config,
        state: State,
        thermostat: Box<dyn Thermostat>,
        replica: u64,
        windows: u64,
        counters: Counters,
        coord: Option<Vec<[u32; 3]>>,
    ) -> Result<Simulation> {
        let ns = config.species.len();
        let n = state.len();
        let mut sigma = vec![0.0; ns * ns];
        for i in 0..ns {
            for j in 0..ns {
                sigma[i * ns + j] = config.sigma(i, j);
            }
        }
        let mass = config.species.iter().map(|s| s.mass).collect::<Vec<_>>();
        let width = config
            .max_sigma()
            .max((cell_occupancy(&config) / config.number_density()).powf(1.0 / config.dimension as f64));
        let mut cells = Cells::new(config.dimension, config.box_length, width, config.max_sigma(), n);
        if let Some(c) = &coord
            && c.iter().any(|c| (0..3).any(|a| c[a] as usize >= cells.n[a]))
        {
            return Err(Error::Numerical {
                method: "checkpoint",
                reason: format!("a cell coordinate lies outside the {:?} grid of this scene", cells.n),
            });
        }
        if let Some(c) = &coord {
            // A restored particle lies in its cell, up to the margin the cells allow (and rounding).
            let slack = cells.margin + 1e-9 * config.box_length;
            let outside = (0..n).any(|i| {
                (0..config.dimension).any(|a| {
                    let lo = c[i][a] as f64 * cells.width[a];
                    !(lo - slack..=lo + cells.width[a] + slack).contains(&state.particles[i].x[a])
                })
            });
            if outside {
                return Err(Error::Numerical {
                    method: "checkpoint",
                    reason: "a particle lies outside the cell the checkpoint files it under".into(),
                });
            }
        }
        for i in 0..n {
            let c = match &coord {
                Some(c) => c[i],
                None => cells.locate(state.position_at(i, 0.0)),
            };
            cells.insert(i, c);
        }
        let max_sigma = config.max_sigma();
        let mut sim = Simulation {
            config,
            state,
            cells,
            queue: Queue::default(),
            predictions: vec![Prediction::EMPTY; n],
            generation: vec![0; n],
            windows,
            counters,
            thermostat,
            replica,
            sigma,
            mass,
            event_cap: 0,
            window_events: 0,
            verlet: Verlet::new(verlet::SKIN * max_sigma, n),
            snapshot: Snapshot::default(),
            events: Vec::new(),
            pair_best: Vec::new(),
            batch: Batch::new(),
            cycle: None,
        };
        sim.rebuild();
        Ok(sim)
    }

    /// Simulated time in code units (start of the current window).
    pub fn time(&self) -> f64 {
        self.windows as f64 * self.config.window
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.state.len()
    }

    /// No particles.
    pub fn is_empty(&self) -> bool {
        self.state.is_empty()
    }

    /// Mass of particle i.
    #[inline]
    pub fn mass_of(&self, i: usize) -> f64 {
        self.mass[self.state.species(i)]
    }

    /// Total kinetic energy Σ m v²/2 (lab frame).
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len()).map(|i| 0.5 * self.mass_of(i) * dot(self.state.velocity(i), self.state.velocity(i))).sum()
    }

    /// Total momentum Σ m v.
    pub fn momentum(&self) -> [f64; 3] {
        let mut p = [0.0; 3];
        for i in 0..self.len() {
            for (a, pa) in p.iter_mut().enumerate() {
                *pa += self.mass_of(i) * self.state.particles[i].v[a];
            }
        }
        p
    }

    /// Advance one window: [`Simulation::propagate`] then [`Simulation::finish`].
    pub fn step(&mut self) -> Result<()> {
        self.propagate()?;
        self.finish();
        Ok(())
    }

    /// Process every event before the window end and synchronise all particles to it (velocities are then
    /// the pre-kick velocities of the window end, which is where samples are taken).
    pub fn propagate(&mut self) -> Result<()> {
        self.propagate_until(self.config.window)?;
        // Synchronise every particle to the window end; the next window starts at local time 0.
        let window = self.config.window;
        let d = self.state.dimension;
        for p in &mut self.state.particles {
            for a in 0..d {
                p.x[a] += p.v[a] * (window - p.t);
            }
            p.t = 0.0;
        }
        self.windows += 1;
        self.window_events = 0;
        Ok(())
    }

    /// Process every event of the current window before window time `until` (<= the window length) and stop:
    /// the velocities are then those at `until` (they change only at events), so a sample can be read without
    /// ending the window. Continuing later processes the remaining events in the same order, so pausing never
    /// changes the trajectory.
    pub fn propagate_until(&mut self, until: f64) -> Result<()> {
        while let Some(ev) = self.queue.peek(&self.generation) {
            if ev.t >= until {
                break;
            }
            self.queue.pop(&self.generation);
            let i = ev.particle as usize;
            if ev.generation != self.generation[i] {
                self.counters.stale += 1;
                continue;
            }
            self.window_events += 1;
            if self.window_events > self.event_cap {
                return Err(Error::Numerical {
                    method: "event-driven MD",
                    reason: format!(
                        "more than {} events in window {} (t = {:.6}): event-count explosion (inelastic collapse?); \
                         enable or lengthen the TC guard `md.tc`",
                        self.event_cap,
                        self.windows,
                        self.time()
                    ),
                });
            }
            let now = ev.t;
            let p = self.predictions[i];
            if p.t_collision <= p.t_crossing {
                let j = p.partner as usize;
                if self.state.collisions[j] != p.partner_collisions {
                    self.counters.stale += 1;
                    self.repredict(i, now);
                    continue;
                }
                self.collide(i, j, now)?;
                self.repredict(i, now);
                self.repredict(j, now);
            } else {
                self.cross(i, now, p);
            }
        }
        self.counters.stale += self.queue.take_dropped();
        Ok(())
    }

    /// Centre-of-mass velocity V = Σ m_i v_i / M.
    pub fn centre_of_mass_velocity(&self) -> [f64; 3] {
        let p = self.momentum();
        let total: f64 = self.config.counts.iter().zip(&self.mass).map(|(&c, m)| c as f64 * m).sum();
        p.map(|x| x / total)
    }

    /// Power sums Σ |v_i − V|^{2k} (k = 1, 2, 3) of each species at the current velocities.
    pub fn peculiar_sums(&self, vcm: [f64; 3]) -> Vec<Sums> {
        let d = self.config.dimension;
        let mut sums = vec![[0.0; 3]; self.config.species.len()];
        for i in 0..self.len() {
            let c2: f64 = (0..d).map(|a| (self.state.particles[i].v[a] - vcm[a]).powi(2)).sum();
            let p = powers(c2);
            let acc = &mut sums[self.state.species(i)];
            for k in 0..3 {
                acc[k] += p[k];
            }
        }
        sums
    }

    /// Start averaging the power sums over the current window (call at its start, after the kick that opened
    /// it): from here every collision adds its change, weighted by the time left in the window.
    pub fn begin_cycle(&mut self) {
        let vcm = self.centre_of_mass_velocity();
        let post = self.peculiar_sums(vcm);
        self.cycle = Some(CycleIntegral::begin(vcm, self.config.window, post));
    }

    /// The sample of the current velocities: with a window being averaged (after [`Simulation::propagate`]),
    /// its time average and its post- and pre-kick sums; otherwise the instant, all three phases equal. Always
    /// relative to the centre of mass.
    pub fn phases(&self) -> Phases {
        match &self.cycle {
            Some(c) => c.finish(self.peculiar_sums(c.centre_of_mass)),
            None => Phases::instant(self.peculiar_sums(self.centre_of_mass_velocity())),
        }
    }

    /// Close the window: the kick of eqs. (v1)-(v2) (with a bath), then the bulk rebuild of the queue.
    pub fn finish(&mut self) {
        self.cycle = None;
        if self.thermostat.apply(&mut self.state) {
            self.counters.kicks += 1;
        }
        // Filing afresh is an O(N) pass; it pays where the margin is a fair share of σ (dilute cells), not where
        // it is only the rounding slack of cells σ_max wide (there the margin still spares the back-and-forth
        // crossings of a particle at a wall).
        if self.cells.margin > REFILE_MARGIN * self.config.max_sigma() {
            self.refile();
        }
        if self.config.bath.is_none() || self.windows.is_multiple_of(RENUMBER_EVERY) {
            self.sort_by_cell();
        }
        self.rebuild();
    }

    /// File every particle afresh under the cell that holds it (positions synchronised, wrapped into the box):
    /// where cells have a margin (see `cells.rs`) the particles strayed into it during the window.
    fn refile(&mut self) {
        let l = self.config.box_length;
        let pass = if self.config.dimension == 2 { refile_pass::<2> } else { refile_pass::<3> };
        pass(&mut self.state.particles, &mut self.cells, l);
    }

    /// Renumber the particles in cell order (a stable counting sort), so that the particles of neighbouring
    /// cells are close in memory during the bulk re-prediction. Done at window boundaries only (all particles
    /// synchronised); the trajectory stays a deterministic function of the seed because every tie is broken
    /// by the (new) particle index.
    fn sort_by_cell(&mut self) {
        let cells = &self.cells;
        let (_, order) = counting_sort(cells.coord.iter().map(|c| cells.index(*c)), cells.head.len());
        if order.iter().enumerate().all(|(a, &b)| a == b) {
            return;
        }
        let st = &mut self.state;
        // In place: a copy would hold the records twice (64 MB more at the peak for N = 10^6).
        permute(&mut st.particles, &order);
        permute(&mut st.collisions, &order);
        permute(&mut st.last_collision, &order);
        self.verlet.permute(&order);
        permute(&mut self.cells.coord, &order);
        self.cells.relink();
    }

    /// Switch the neighbour list for the window-start re-prediction on or off. It is a cache: the trajectory is
    /// the same either way (tested), only the cost differs.
    pub fn use_neighbour_list(&mut self, on: bool) {
        self.verlet.disabled = !on;
        self.verlet.valid &= on;
    }

    /// Verlet-list builds so far and the hot particles of the current window (diagnostics).
    pub fn list_stats(&self) -> (u64, usize) {
        (self.verlet.builds, self.verlet.hot.len())
    }

    /// Bulk re-prediction at the window start (public for the benchmark; a no-op on the trajectory).
    pub fn rebuild_queue(&mut self) {
        self.rebuild();
    }

    /// Bulk re-prediction of every particle and an O(N) rebuild of the calendar queue: from the Verlet list when it
    /// covers the window (see [`verlet`]; parallel over particles), else by the half-shell search of [`Snapshot`]
    /// over all neighbouring cells (serial: it solves each pair once, half the work of a parallel per-particle
    /// scan; replicas supply the parallelism).
    fn rebuild(&mut self) {
        let window = self.config.window;
        let from_list = self.verlet.prepare(&self.state, &self.sigma, self.config.max_sigma(), window);
        if from_list {
            self.predict_from_list();
        } else {
            let ns = self.config.species.len();
            self.snapshot.fill(&self.state, &self.cells);
            self.snapshot.pairs(&self.cells, self.state.box_length, &self.sigma, ns, window);
            self.predictions.iter_mut().for_each(|p| *p = Prediction::EMPTY);
            for (i, t, j) in self.snapshot.candidates() {
                let p = &mut self.predictions[i];
                p.t_collision = t;
                p.partner = j;
                p.partner_collisions = self.state.collisions[j as usize];
            }
        }
        // One pass over the particles: the crossings, the queue entries and the rms speed of each species (sums in
        // ascending particle order) for the event cap.
        let ns = self.config.species.len();
        let (mut s2, mut count) = (vec![0.0f64; ns], vec![0usize; ns]);
        let mut events = std::mem::take(&mut self.events);
        events.clear();
        let (st, cells) = (&self.state, &self.cells);
        let pass = if st.dimension == 2 { window_start_pass::<2> } else { window_start_pass::<3> };
        pass(st, cells, window, &mut self.predictions, &mut self.generation, &mut events, &mut s2, &mut count);
        self.queue.rebuild(&events, window);
        self.events = events;
        #[cfg(debug_assertions)]
        {
            let ns = self.config.species.len();
            for i in 0..self.len() {
                let p = predict(&self.state, &self.cells, &self.sigma, ns, i, 0.0, window, &mut Batch::new());
                let q = self.predictions[i];
                assert_eq!(
                    (p.t_collision, p.partner, p.partner_collisions),
                    (q.t_collision, q.partner, q.partner_collisions),
                    "collision of {i} (hot {})",
                    self.verlet.is_hot(i)
                );
                if p.t_crossing < window || q.t_crossing < window {
                    assert_eq!(
                        (p.t_crossing, p.axis, p.direction),
                        (q.t_crossing, q.axis, q.direction),
                        "crossing of {i}"
                    );
                }
            }
        }
        // Cap on the events of one window: 100x a generous free-flight estimate (every particle crossing a
        // cell of width sigma_min at the largest rms speed), so a run in trouble stops instead of hanging.
        let n = self.len() as f64;
        let vmax = s2.iter().zip(&count).map(|(&s2, &c)| (s2 / c.max(1) as f64).sqrt()).fold(0.0, f64::max);
        let smin = self.config.species.iter().map(|s| s.diameter).fold(f64::INFINITY, f64::min);
        self.event_cap = (10_000.0 + 100.0 * n * (1.0 + 4.0 * window * vmax / smin)).min(9e18) as u64;
    }

    /// Re-predict particle i at window time `now` (after it collided or its partner changed).
    fn repredict(&mut self, i: usize, now: f64) {
        let window = self.config.window;
        self.state.advance(i, now);
        let ns = self.config.species.len();
        let p = predict(&self.state, &self.cells, &self.sigma, ns, i, now, window, &mut self.batch);
        self.schedule(i, p);
    }

    fn schedule(&mut self, i: usize, p: Prediction) {
        self.predictions[i] = p;
        self.generation[i] = self.generation[i].wrapping_add(1);
        if p.time() < self.config.window {
            self.queue.push(Event { t: p.time(), particle: i as u32, generation: self.generation[i] });
        }
    }

    /// Process a cell crossing: move i into the next cell (wrapping position and cell across the periodic
    /// boundary), keep its collision candidate if still valid and scan only the newly adjacent slab.
    fn cross(&mut self, i: usize, now: f64, p: Prediction) {
        self.counters.crossings += 1;
        let window = self.config.window;
        let ns = self.config.species.len();
        self.state.advance(i, now);
        let a = p.axis as usize;
        let dir = p.direction as i64;
        let n = self.cells.n[a] as i64;
        let mut c = self.cells.coord[i];
        // Across the periodic boundary the cell wraps and the position moves by the image shift (±L).
        let (k, shift) = super::cells::wrap_image(c[a] as i64 + dir, n, self.config.box_length);
        if shift != 0.0 {
            self.state.particles[i].x[a] -= shift;
        }
        c[a] = k as u32;
        self.cells.remove(i);
        self.cells.insert(i, c);
        // Without a candidate (the common case in a dilute gas) nothing can have gone stale: every old neighbour
        // that changed course since re-predicted itself against i, so only the newly adjacent slab is new.
        let keep = p.partner == NONE || self.state.collisions[p.partner as usize] == p.partner_collisions;
        let mut q = if keep {
            let mut q = p;
            let mut off =
                [Offsets::ALL, Offsets::ALL, if self.config.dimension == 2 { Offsets::ZERO } else { Offsets::ALL }];
            off[a] = Offsets::one(dir);
            scan_offsets::<false>(
                &self.state,
                &self.cells,
                &self.sigma,
                ns,
                i,
                now,
                window,
                off,
                &mut q,
                &mut Vec::new(),
                &mut self.batch,
            );
            q
        } else {
            predict(&self.state, &self.cells, &self.sigma, ns, i, now, window, &mut self.batch)
        };
        crossing(&self.state, &self.cells, i, now, window, &mut q);
        self.schedule(i, q);
    }

    /// Collide i and j at window time `now` with α_ij (or α = 1 when the TC guard acts).
    fn collide(&mut self, i: usize, j: usize, now: f64) -> Result<()> {
        self.state.advance(i, now);
        self.state.advance(j, now);
        let (si, sj) = (self.state.species(i), self.state.species(j));
        let ns = self.config.species.len();
        let sigma = self.sigma[si * ns + sj];
        let r = self.state.minimum_image(self.state.position_at(i, now), self.state.position_at(j, now));
        let dist = dot(r, r).sqrt();
        if dist < sigma * (1.0 - self.config.overlap_tolerance) {
            return Err(Error::Numerical {
                method: "event-driven MD",
                reason: format!(
                    "particles {i} and {j} overlap at a collision: |r| = {dist:.12} < sigma = {sigma:.12} (relative {:.3e}, \
                     tolerance {:.1e}) at t = {:.9}",
                    1.0 - dist / sigma,
                    self.config.overlap_tolerance,
                    self.time() + now
                ),
            });
        }
        let abs_now = self.time() + now;
        let tc = self.config.tc;
        let mut alpha = self.config.alpha[si * ns + sj];
        if tc > 0.0
            && alpha < 1.0
            && (abs_now - self.state.last_collision[i] < tc || abs_now - self.state.last_collision[j] < tc)
        {
            alpha = 1.0;
            self.counters.tc_events += 1;
        }
        let mut vi = self.state.velocity(i);
        let mut vj = self.state.velocity(j);
        let (ui, uj) = (vi, vj);
        let out = resolve(&mut vi, &mut vj, self.mass[si], self.mass[sj], r, alpha);
        if let Some(c) = &mut self.cycle {
            let d = self.config.dimension;
            let (bi, bj) = (c.peculiar2(ui, d), c.peculiar2(uj, d));
            let (ai, aj) = (c.peculiar2(vi, d), c.peculiar2(vj, d));
            c.collision(si, bi, ai, now);
            c.collision(sj, bj, aj, now);
        }
        if !(vi.iter().chain(vj.iter()).all(|x| x.is_finite()) && out.impulse.is_finite()) {
            return Err(Error::Numerical {
                method: "event-driven MD",
                reason: format!("non-finite velocity after the collision of {i} and {j} at t = {abs_now:.9}"),
            });
        }
        self.state.particles[i].v = vi;
        self.state.particles[j].v = vj;
        self.state.collisions[i] += 1;
        self.state.collisions[j] += 1;
        self.state.last_collision[i] = abs_now;
        self.state.last_collision[j] = abs_now;
        self.counters.collisions += 1;
        self.counters.virial += out.impulse * out.distance;
        self.counters.dissipated += out.energy_loss;
        Ok(())
    }

    /// Largest relative overlap 1 - |r_ij|/σ_ij over all pairs at the current window start (0 if none), and
    /// the pair; O(N) with the cells. Used by the tests and [`Simulation::check_overlaps`].
    pub fn max_overlap(&self) -> (f64, usize, usize) {
        let ns = self.config.species.len();
        let mut worst = (0.0, 0, 0);
        for i in 0..self.len() {
            let pi = self.state.position_at(i, 0.0);
            for k in self.cells.neighbours_of(self.cells.coord[i]) {
                for j in self.cells.members(k) {
                    if j <= i {
                        continue;
                    }
                    let r = self.state.minimum_image(pi, self.state.position_at(j, 0.0));
                    let s = self.sigma[self.state.species(i) * ns + self.state.species(j)];
                    let ov = 1.0 - dot(r, r).sqrt() / s;
                    if ov > worst.0 {
                        worst = (ov, i, j);
                    }
                }
            }
        }
        worst
    }

    /// Error if any pair overlaps by more than `tolerance` (relative to σ_ij).
    pub fn check_overlaps(&self, tolerance: f64) -> Result<()> {
        let (ov, i, j) = self.max_overlap();
        if ov > tolerance {
            Err(Error::Numerical {
                method: "event-driven MD",
                reason: format!("particles {i} and {j} overlap by {ov:.3e} sigma (tolerance {tolerance:.1e})"),
            })
        } else {
            Ok(())
        }
    }

    /// Check that every particle sits in the cell it is filed under (bookkeeping invariant).
    pub fn check_cells(&self) -> Result<()> {
        for i in 0..self.len() {
            let p = self.state.position_at(i, 0.0);
            let c = self.cells.coord[i];
            for a in 0..self.config.dimension {
                let lo = c[a] as f64 * self.cells.width[a] - self.cells.margin;
                let hi = lo + self.cells.width[a] + 2.0 * self.cells.margin;
                let eps = 1e-9 * self.config.box_length;
                if p[a] < lo - eps || p[a] > hi + eps {
                    return Err(Error::Numerical {
                        method: "event-driven MD",
                        reason: format!("particle {i} at {:?} is outside its cell {:?}", p, c),
                    });
                }
            }
        }
        Ok(())
    }

    /// Total number of random words drawn by each kick stream (for checkpoints).
    pub(crate) fn rng_positions(&self) -> Vec<u128> {
        self.thermostat.stream_positions()
    }

    /// Mass table per species.
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }
}

/// Renumber `v` in place (new element a is old element `order[a]`): each cycle of `order` followed by swaps.
fn permute<T>(v: &mut [T], order: &[usize]) {
    let mut done = vec![false; v.len()];
    for start in 0..v.len() {
        let mut a = start;
        while !done[a] {
            done[a] = true;
            let b = order[a];
            if b == start {
                break;
            }
            // Position a takes old element b; the element carried along the cycle (old `start`) moves on to b.
            v.swap(a, b);
            a = b;
        }
    }
}

super::simd::avx2_dispatch! {
    /// [`Simulation::refile`] in `D` dimensions: each position wrapped into [0, L), the particle's cell coordinates
    /// set to the cell that holds it, then the cell lists rebuilt (in a dilute gas a large share of the particles
    /// changes cell in a window, and moving each by a branch the predictor misses cost more than the rebuild).
    fn refile_pass<const D: usize>(particles: &mut [Particle], cells: &mut Cells, l: f64) {
        let n = cells.coord.len();
        // Four lanes (the fourth a dummy), so that the three axes of a particle are one vector operation.
        let per = [cells.per_length[0], cells.per_length[1], cells.per_length[2], 1.0];
        let cells_n = [cells.n[0], cells.n[1], cells.n[2], 1];
        for (p, c) in particles[..n].iter_mut().zip(&mut cells.coord[..n]) {
            // Selects, not branches: wrapped into [0, L), then filed.
            let x = [p.x[0], p.x[1], p.x[2], 0.0];
            let w: [f64; 4] = std::array::from_fn(|a| if x[a] < 0.0 { x[a] + l } else if x[a] >= l { x[a] - l } else { x[a] });
            let k: [u32; 4] = std::array::from_fn(|a| Cells::cell_of(w[a], per[a], cells_n[a]));
            for a in 0..D {
                p.x[a] = w[a];
                c[a] = k[a];
            }
        }
        cells.relink();
    }
}

super::simd::avx2_dispatch! {
    /// The window-start pass over the particles (all synchronised to window time 0), monomorphised over the
    /// dimension `D`: each particle's crossing inside the window, a new generation and its queue entry, and the
    /// speed sums Σ v² and counts per species (in ascending particle order).
    #[allow(clippy::too_many_arguments)]
    fn window_start_pass<const D: usize>(
        st: &State,
        cells: &Cells,
        window: f64,
        predictions: &mut [Prediction],
        generation: &mut [u32],
        events: &mut Vec<Event>,
        s2: &mut [f64],
        count: &mut [usize],
    ) {
        let n = predictions.len();
        let (particles, coord, generation) = (&st.particles[..n], &cells.coord[..n], &mut generation[..n]);
        for (i, p) in predictions.iter_mut().enumerate() {
            let vi = particles[i].v;
            let pi = particles[i].position_at(0.0);
            crossing_of(pi, vi, coord[i], D, cells, 0.0, window, p);
            generation[i] = generation[i].wrapping_add(1);
            if p.time() < window {
                events.push(Event { t: p.time(), particle: i as u32, generation: generation[i] });
            }
            let s = particles[i].species as usize;
            s2[s] += dot(vi, vi);
            count[s] += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bath::Bath;
    use crate::mixture::Species;

    /// The exact window average of the power sums (collision changes weighted by the time left) against a
    /// brute-force time average of the same window read at 4000 instants (`propagate_until`): S(t) is
    /// piecewise constant, so the midpoint sum is off by at most (jumps in the window) x |jump| / 4000. A
    /// dense kicked binary mixture has many collisions per window, so the average differs visibly from both
    /// the post- and the pre-kick sums, and weighting each change by the time elapsed instead of the time left
    /// fails the comparison.
    #[test]
    #[allow(clippy::needless_range_loop)] // parallel per-species arrays
    fn window_average_of_the_power_sums_is_exact() {
        let species = vec![Species { mass: 4.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 1.0 }];
        let mut cfg = Config::new(3, species, vec![200, 200], vec![0.8; 4], 0.2, 0.3).unwrap();
        cfg.bath = Some(Bath::PAPER_MD);
        let mut sim = Simulation::new(cfg, 0).unwrap();
        for _ in 0..5 {
            sim.step().unwrap();
        }
        sim.begin_cycle();
        let c0 = sim.counters.collisions;
        let vcm = sim.centre_of_mass_velocity();
        let m = 4000;
        let window = sim.config.window;
        let mut brute = [[0.0; 3]; 2];
        for j in 0..m {
            sim.propagate_until((j as f64 + 0.5) * window / m as f64).unwrap();
            for (acc, x) in brute.iter_mut().zip(sim.peculiar_sums(vcm)) {
                crate::observe::add_scaled(acc, &x, 1.0 / m as f64);
            }
        }
        sim.propagate().unwrap();
        let jumps = sim.counters.collisions - c0;
        let p = sim.phases();
        assert!(jumps > 100, "a window with few collisions tests little: {jumps}");
        let mut told_apart = 0;
        for s in 0..2 {
            for k in 0..3 {
                let (exact, b) = (p.mean[s][k], brute[s][k]);
                let spread = (p.post_kick[s][k] - p.pre_kick[s][k]).abs();
                assert!(spread > 1e-3 * exact, "species {s}, k = {k}: the window hardly changes S");
                assert!((exact - b).abs() < 0.001 * spread, "species {s}, k = {k}: {exact} vs brute force {b}");
                // Weighted by the time elapsed instead: mean' = pre + post - mean. Where S(t) runs almost
                // linearly through the window both weightings agree; the test needs some entries where not.
                let wrong = p.pre_kick[s][k] + p.post_kick[s][k] - exact;
                told_apart += usize::from((wrong - b).abs() > 0.001 * spread);
            }
        }
        assert!(told_apart >= 3, "the test tells the weights apart in only {told_apart} of 6 entries");
        // Momentum is conserved in the window: the centre of mass did not move.
        let v = sim.centre_of_mass_velocity();
        assert!((0..3).all(|a| (v[a] - vcm[a]).abs() < 1e-12), "{v:?} vs {vcm:?}");
    }

    /// The AVX2 builds of the pair scans give the trajectory of the baseline build bit for bit: a dilute kicked
    /// mixture (window-start pair search, crossings), a dense elastic one (in-window scans) and a dense kicked
    /// one with its neighbour list, in d = 3 and 2. Where the CPU has no AVX2 both runs take the baseline path.
    #[test]
    fn avx2_scans_change_no_trajectory() {
        let species = vec![Species { mass: 4.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 0.7 }];
        for (d, phi, bath, window, list) in [
            (3, 0.01, true, 0.5, false),
            (3, 0.2, false, 1.0, false),
            (3, 0.2, true, 0.05, true),
            (2, 0.05, true, 0.3, false),
            (2, 0.3, false, 1.0, false),
        ] {
            let mut cfg = Config::new(d, species.clone(), vec![250, 250], vec![0.8; 4], phi, window).unwrap();
            cfg.bath = bath.then_some(Bath::PAPER_MD);
            let run = |baseline: bool| {
                crate::edmd::simd::with_baseline(baseline, || {
                    let mut sim = Simulation::new(cfg.clone(), 0).unwrap();
                    sim.use_neighbour_list(list);
                    for _ in 0..20 {
                        sim.step().unwrap();
                    }
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    (
                        sim.counters.collisions,
                        [0, 1, 2].map(|a| (bits(&sim.state.positions(a)), bits(&sim.state.velocities(a)))),
                    )
                })
            };
            let (fast, base) = (run(false), run(true));
            assert!(fast.0 > 200, "d = {d}, phi = {phi}: only {} collisions", fast.0);
            assert!(fast == base, "d = {d}, phi = {phi}: the AVX2 scans changed the trajectory");
        }
    }

    /// Restoring cell coordinates outside the scene's grid (a checkpoint of another grid) is an error, not a
    /// panic or a silently wrong cell list.
    #[test]
    fn permuting_in_place_equals_permuting_by_copy() {
        use rand::SeedableRng;
        use rand::seq::SliceRandom;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for n in [0, 1, 2, 7, 100] {
            let mut order: Vec<usize> = (0..n).collect();
            order.shuffle(&mut rng);
            let old: Vec<u32> = (0..n as u32).map(|k| 3 * k + 1).collect();
            let copied: Vec<u32> = order.iter().map(|&i| old[i]).collect();
            let mut swapped = old.clone();
            permute(&mut swapped, &order);
            assert_eq!(swapped, copied, "n = {n}");
            assert!(copied.iter().zip(&order).all(|(&c, &o)| c == 3 * o as u32 + 1));
        }
    }

    #[test]
    fn cell_coordinates_outside_the_grid_are_refused() {
        let cfg = Config::new(3, vec![Species { mass: 1.0, diameter: 1.0 }], vec![200], vec![0.9], 0.1, 0.05).unwrap();
        let sim = Simulation::new(cfg.clone(), 0).unwrap();
        let n = sim.cells.n;
        let mut coord = sim.cells.coord.clone();
        let again = Simulation::assemble(
            cfg.clone(),
            sim.state.clone(),
            sim.thermostat.clone(),
            0,
            0,
            Counters::default(),
            Some(coord.clone()),
        );
        assert!(again.is_ok());
        coord[7][1] = n[1] as u32;
        let err = Simulation::assemble(
            cfg,
            sim.state.clone(),
            sim.thermostat.clone(),
            0,
            0,
            Counters::default(),
            Some(coord),
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("outside"), "{err}");
    }
}
