//! Bit-exact checkpoints: only serialisation (the frame, checksum and atomic write are [`crate::codec`], the
//! driver that writes them is [`crate::run::drive_saved`]). A checkpoint holds every replica's state: a finished replica's record, or a running replica's positions, velocities, per-particle
//! times and counters, integer cell coordinates, the word position of every random stream of its thermostat,
//! the run counters and the samples so far. Floats are stored as their IEEE-754 bits (little-endian), so a
//! resumed run continues the same trajectories bit for bit.
//!
//! A replica is saved at a window boundary (after the kick and the queue rebuild), where every particle is
//! synchronised; the queue is not stored but rebuilt from the state on restore, which gives the same events
//! in the same order (the queue order depends only on event times and particle indices).

use std::path::Path;

use crate::codec::{self, Reader, Writer, fnv1a};
use crate::error::{Error, Result};
use crate::run::{CheckpointFrame, Replica, SAVED_DONE, SAVED_RUNNING, Saved, Slot};

use super::config::{Config, RunSpec};
use super::engine::{Counters, Simulation};
use super::kick::thermostat_for;
use super::observables::{ReplicaSeries, Sample};
use super::replica::MdReplica;
use super::state::State;
use crate::observe::{Phases, Sums};

/// Format 6: the frame of `codec::seal` (checksummed); replicas seeded through `run::replica_seed`.
const MAGIC: &[u8; 8] = b"ENSKGMD6";

fn fnv(text: &str) -> u64 {
    fnv1a(text.bytes())
}

/// FNV-1a hash of the engine configuration's debug form: a saved simulation must continue with the same one.
pub fn config_fingerprint(config: &Config) -> u64 {
    fnv(&format!("{config:?}"))
}

/// FNV-1a hash of the run specification (configuration, plan, replica count): a resumed run must use the same
/// scene.
pub fn fingerprint(spec: &RunSpec) -> u64 {
    fnv(&format!("{:?}{:?}{}", spec.config, spec.plan, spec.replicas))
}

/// The checkpoint frame of the run `spec`.
pub fn frame(spec: &RunSpec) -> CheckpointFrame {
    CheckpointFrame { magic: MAGIC, fingerprint: fingerprint(spec) }
}

/// The MD layout on top of [`crate::codec`]'s words.
trait WriteMd {
    fn series(&mut self, s: &ReplicaSeries);
    fn simulation(&mut self, sim: &Simulation);
}

impl WriteMd for Writer {
    fn series(&mut self, s: &ReplicaSeries) {
        self.u64(s.replica);
        self.u64(s.steady_from as u64);
        self.u64(s.steady_index);
        self.u64(s.collisions);
        self.u64(s.tc_events);
        self.f64(s.kinetic_energy_lost);
        self.u64(s.samples.len() as u64);
        for x in &s.samples {
            self.f64(x.time);
            for phase in [&x.phases.mean, &x.phases.pre_kick, &x.phases.post_kick] {
                self.f64s(&phase.iter().flatten().copied().collect::<Vec<f64>>());
            }
            self.u64(x.collisions);
            self.f64(x.virial);
        }
    }
    fn simulation(&mut self, sim: &Simulation) {
        self.u64(config_fingerprint(&sim.config));
        self.u64(sim.replica);
        self.u64(sim.windows);
        let c = &sim.counters;
        for v in [c.collisions, c.crossings, c.stale, c.tc_events, c.kicks] {
            self.u64(v);
        }
        self.f64(c.virial);
        self.f64(c.dissipated);
        let st = &sim.state;
        self.u64(st.len() as u64);
        for a in 0..3 {
            self.f64s(&st.positions(a));
            self.f64s(&st.velocities(a));
        }
        self.f64s(&st.particles.iter().map(|p| p.t).collect::<Vec<_>>());
        self.f64s(&st.last_collision);
        for i in 0..st.len() {
            self.u64(st.species(i) as u64);
            self.u64(st.collisions[i]);
            let c = sim.cells.coord[i];
            self.u64(c[0] as u64 | (c[1] as u64) << 21 | (c[2] as u64) << 42);
        }
        let pos = sim.rng_positions();
        self.u64(pos.len() as u64);
        for p in pos {
            self.u64(p as u64);
            self.u64((p >> 64) as u64);
        }
    }
}

trait ReadMd {
    fn series(&mut self) -> Result<ReplicaSeries>;
    fn simulation(&mut self, config: &Config) -> Result<Simulation>;
}

impl ReadMd for Reader<'_> {
    fn series(&mut self) -> Result<ReplicaSeries> {
        let replica = self.u64()?;
        let steady_from = self.u64()? as usize;
        let steady_index = self.u64()?;
        let collisions = self.u64()?;
        let tc_events = self.u64()?;
        let kinetic_energy_lost = self.f64()?;
        let n = self.len(1 << 32)?;
        let mut samples = Vec::with_capacity(n);
        for _ in 0..n {
            let time = self.f64()?;
            let mut phase = || -> Result<Vec<Sums>> {
                let flat = self.f64s()?;
                if flat.len() % 3 != 0 {
                    return Err(self.bad("power sums"));
                }
                Ok(flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
            };
            let (mean, pre_kick, post_kick) = (phase()?, phase()?, phase()?);
            samples.push(Sample {
                time,
                phases: Phases { mean, pre_kick, post_kick },
                collisions: self.u64()?,
                virial: self.f64()?,
            });
        }
        Ok(ReplicaSeries { replica, samples, steady_from, collisions, tc_events, kinetic_energy_lost, steady_index })
    }
    fn simulation(&mut self, config: &Config) -> Result<Simulation> {
        if self.u64()? != config_fingerprint(config) {
            return Err(Error::Corrupt {
                path: self.path.clone(),
                reason: "written for another scene or [md] table; resume with the original scene".into(),
            });
        }
        let replica = self.u64()?;
        let windows = self.u64()?;
        let mut c = Counters {
            collisions: self.u64()?,
            crossings: self.u64()?,
            stale: self.u64()?,
            tc_events: self.u64()?,
            kicks: self.u64()?,
            ..Counters::default()
        };
        c.virial = self.f64()?;
        c.dissipated = self.f64()?;
        let n = self.len(1 << 40)?;
        if n != config.particles() {
            return Err(self.bad("particle count differs from the scene"));
        }
        let mut x: [Vec<f64>; 3] = Default::default();
        let mut v: [Vec<f64>; 3] = Default::default();
        for a in 0..3 {
            x[a] = self.f64s()?;
            v[a] = self.f64s()?;
        }
        let t = self.f64s()?;
        let last_collision = self.f64s()?;
        let (mut species, mut collisions, mut coord) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..n {
            species.push(self.u64()? as u16);
            collisions.push(self.u64()?);
            let k = self.u64()?;
            let m = (1u64 << 21) - 1;
            coord.push([(k & m) as u32, ((k >> 21) & m) as u32, ((k >> 42) & m) as u32]);
        }
        if x.iter().chain(v.iter()).any(|a| a.len() != n) || t.len() != n || last_collision.len() != n {
            return Err(self.bad("array lengths"));
        }
        // A state the engine can continue: known species, finite velocities, every particle synchronised to the
        // window start (t = 0), positions in the box (each in its cell: `Simulation::assemble`).
        let l = config.box_length;
        if species.iter().any(|&s| s as usize >= config.species.len())
            || v.iter().flatten().any(|a| !a.is_finite())
            || t.iter().any(|&a| a != 0.0)
            || x.iter().flatten().any(|a| !(-l..=2.0 * l).contains(a))
            || last_collision.iter().any(|a| a.is_nan())
        {
            return Err(self.bad("a particle's species, position, velocity or time is out of range"));
        }
        let nr = self.len(1 << 32)?;
        let mut positions = Vec::with_capacity(nr);
        for _ in 0..nr {
            let lo = self.u64()? as u128;
            let hi = self.u64()? as u128;
            positions.push(lo | hi << 64);
        }
        let mut thermostat = thermostat_for(config, replica);
        thermostat.restore_streams(&positions).map_err(|_| self.bad("random streams"))?;
        let state =
            State::from_arrays(config.dimension, config.box_length, x, v, species, t, collisions, last_collision);
        Simulation::assemble(config.clone(), state, thermostat, replica, windows, c, Some(coord))
    }
}

/// The bytes of one simulation at a window boundary (restore with [`simulation_from_bytes`]).
pub fn simulation_to_bytes(sim: &Simulation) -> Vec<u8> {
    let mut w = Writer::default();
    w.simulation(sim);
    w.0
}

/// Restore a simulation saved by [`simulation_to_bytes`] for `config` (refused for another configuration).
pub fn simulation_from_bytes(bytes: &[u8], config: &Config, path: &str) -> Result<Simulation> {
    Reader::new(bytes, path).simulation(config)
}

impl Saved for MdReplica {
    fn save(&self, w: &mut Writer) {
        w.series(&self.series);
        w.simulation(&self.sim);
    }
    fn save_output(output: &ReplicaSeries, w: &mut Writer) {
        w.series(output);
    }
}

/// The replicas of a checkpoint written for the run `spec` (bytes of a file at `path`, named in errors).
pub fn decode(bytes: &[u8], spec: &RunSpec, path: &str) -> Result<Vec<Slot<MdReplica>>> {
    let parts = codec::open(bytes, MAGIC, "MD checkpoint", fingerprint(spec), path)?;
    if parts.len() != spec.replicas {
        return Err(Reader::new(bytes, path).bad("replica count"));
    }
    parts
        .into_iter()
        .map(|mut r| {
            let kind = r.u64()?;
            let series = r.series()?;
            let slot = match kind {
                SAVED_DONE => Slot::Done(series),
                SAVED_RUNNING => {
                    let sim = r.simulation(&spec.config)?;
                    let m = MdReplica { sim, series, plan: spec.plan };
                    if m.complete() { Slot::Done(m.finish()?) } else { Slot::Stopped(m) }
                }
                _ => return Err(r.bad("replica kind")),
            };
            if !r.done() {
                return Err(r.bad("replica length"));
            }
            Ok(slot)
        })
        .collect()
}

/// Read the checkpoint file `path` of the run `spec`.
pub fn load(path: &Path, spec: &RunSpec) -> Result<Vec<Slot<MdReplica>>> {
    decode(&codec::read(path)?, spec, &path.display().to_string())
}
