//! Event-driven molecular dynamics (EDMD) of smooth inelastic hard spheres (d = 3) and disks (d = 2) in a
//! periodic box, driven by the stochastic bath with friction of eqs. (v1)-(v2) of Khalil & Garzó (2014).
//!
//! Design ("step to the next kick"): time is cut into *windows* that end at every bath kick (every Δt of
//! eq. (5) [eq:5]) and, without a bath, after a whole number of sampling intervals. Inside a window particles
//! fly freely and collide; only events inside the window are ever predicted. At the end of a window every
//! particle is synchronised to the window end, the [`kick::Thermostat`] acts (the paper's kick of eqs.
//! (v1)-(v2) in one O(N) pass over the particle records, parallel over fixed chunks, each with its
//! own ChaCha stream), and the event queue is rebuilt in bulk (one prediction per particle, parallel, then an
//! O(N) rebuild of the calendar queue, [`events`]). Samples are read between events
//! ([`engine::Simulation::propagate_until`]) and handed to an [`observables::Observer`].
//!
//! Inside a window the scheduler keeps one live event per particle: its earliest collision and its earliest
//! cell crossing. Stale events are recognised cheaply: every entry carries the particle's *generation*
//! (bumped at each re-prediction) and the predicted partner's *collision counter* (bumped at each of its
//! collisions). After a collision both partners are re-predicted; after a cell crossing only the newly
//! adjacent slab of cells is scanned. Every scan uses one pair kernel ([`collision::pair_time`], or its
//! branch-free batch form [`batch`], same times bit for bit) and one crossing solver.
//!
//! Units: m0 = σ0 = T0 = 1 in code, so code time is τ = σ0 (m0/T0)^{1/2}. The paper's time unit (Sec. IV.A) is
//! t0 = σ0 (m0/(2T0))^{1/2} = τ/√2, i.e. t/t0 = √2 t/τ. The `[md]` table gives times in t0; the scene layer
//! converts them once when it builds the [`RunSpec`]. The bath constants γ_b, ξ_b² of eq. (35) are the same
//! numbers in both systems of units built on m0, σ0, T0 (their unit is written with (T0/m0)^{1/2}, not t0).
//!
//! Modules: [`config`] (the typed run specification), [`state`] (positions, velocities, counters), [`start`] (the
//! initial configuration: lattice, random insertion, growth), [`cells`] (cell lists and the binning helper), [`events`]
//! (queue), [`half_shell`] (the forward half shell of a packed grid), [`slot_grid`] (the ghosted fixed-slot grid of the
//! list build), [`collision`] (pair kernel and the collision rule), [`batch`] (pair kernel in branch-free batches,
//! and the order-independent minimum of every scan), [`simd`] (the run-time choice of the AVX2 builds of the pair
//! scans), [`kick`] (thermostats), [`engine`] (setup,
//! propagation, finish), [`predict`] (next collision and crossing of a particle), [`streams`] (random streams), [`verlet`] (neighbour list for the bulk re-prediction), [`observables`] (samples, observers,
//! statistics), [`replica`] (one replica's segment loop), [`driver`] (the run on `run::drive_saved`), [`checkpoint`] (bit-exact serialisation).
//! The JSON and table of `enskog md` are `report::md` (in the report layer).

pub mod batch;
pub mod cells;
pub mod checkpoint;
pub mod collision;
pub mod config;
pub mod driver;
pub mod engine;
pub mod events;
pub mod half_shell;
pub mod kick;
pub mod observables;
pub mod predict;
pub mod replica;
pub mod simd;
pub mod slot_grid;
pub mod snapshot;
pub mod start;
pub mod state;
pub mod streams;
pub mod verlet;

pub use config::{Config, Plan, RunSpec};
pub use driver::run;
pub use engine::{Counters, Simulation};
pub use observables::{MdReport, Observer, ReplicaSeries, Sample};
pub use replica::MdReplica;

/// t/t0 = √2 · t/τ: paper time units per code time unit.
pub const T0_PER_CODE_TIME: f64 = std::f64::consts::SQRT_2;
