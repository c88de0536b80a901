//! Bit-exact checkpoints: only serialisation (the run driver is [`super::replica`]). A checkpoint holds every
//! replica's state: a finished replica's record, or a running replica's positions, velocities, per-particle
//! times and counters, integer cell coordinates, the word position of every random stream of its thermostat,
//! the run counters and the samples so far. Floats are stored as their IEEE-754 bits (little-endian), so a
//! resumed run continues the same trajectories bit for bit.
//!
//! A replica is saved at a window boundary (after the kick and the queue rebuild), where every particle is
//! synchronised; the queue is not stored but rebuilt from the state on restore, which gives the same events
//! in the same order (the queue order depends only on event times and particle indices).

use std::path::Path;

use crate::codec::{Reader, Writer, fnv1a};
use crate::error::{Error, Result};

use super::config::{Config, RunSpec};
use super::engine::{Counters, Simulation};
use super::kick::thermostat_for;
use super::observables::{ReplicaSeries, Sample};
use super::replica::MdReplica;
use super::state::State;
use crate::observe::{Phases, Sums};

/// Format 4: dilute cells have a margin (`cells.rs`), so a particle may lie past its cell's walls. The layout is
/// that of format 3, but an older binary would take such a state for a broken one (or miss collisions), and a
/// format-3 state would not continue as its own version did: files of older formats are refused.
const MAGIC: &[u8; 8] = b"ENSKGMD5";

/// One replica in a checkpoint.
#[derive(Debug, Clone)]
pub enum ReplicaState {
    Finished(ReplicaSeries),
    Running(Box<MdReplica>),
}

/// Everything needed to continue a multi-replica run, in replica order.
#[derive(Debug, Clone)]
pub struct Checkpoint {
    /// Fingerprint of the run specification the run was started with.
    pub fingerprint: u64,
    pub replicas: Vec<ReplicaState>,
}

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
            self.f64s(&st.x[a]);
            self.f64s(&st.v[a]);
        }
        self.f64s(&st.t);
        self.f64s(&st.last_collision);
        for i in 0..st.len() {
            self.u64(st.species[i] as u64);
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
            return Err(Error::Unsupported(format!(
                "checkpoint `{}` was written for another scene or [md] table; resume with the original scene",
                self.path
            )));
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
        let nr = self.len(1 << 32)?;
        let mut positions = Vec::with_capacity(nr);
        for _ in 0..nr {
            let lo = self.u64()? as u128;
            let hi = self.u64()? as u128;
            positions.push(lo | hi << 64);
        }
        let mut thermostat = thermostat_for(config, replica);
        thermostat.restore_streams(&positions).map_err(|_| self.bad("random streams"))?;
        let state = State {
            dimension: config.dimension,
            box_length: config.box_length,
            x,
            v,
            species,
            t,
            collisions,
            last_collision,
        };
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

/// The bytes of a running replica (its record and its simulation).
pub fn encode_running(m: &MdReplica) -> Vec<u8> {
    let mut w = Writer::default();
    w.u64(1);
    w.series(&m.series);
    w.simulation(&m.sim);
    w.0
}

/// The bytes of one replica's state.
pub fn encode_replica(s: &ReplicaState) -> Vec<u8> {
    match s {
        ReplicaState::Running(m) => encode_running(m),
        ReplicaState::Finished(series) => {
            let mut w = Writer::default();
            w.u64(0);
            w.series(series);
            w.0
        }
    }
}

/// A checkpoint file from the bytes of every replica ([`encode_replica`]).
pub fn assemble(fingerprint: u64, replicas: &[Vec<u8>]) -> Vec<u8> {
    let mut w = Writer::default();
    w.0.extend_from_slice(MAGIC);
    w.u64(fingerprint);
    w.u64(replicas.len() as u64);
    for r in replicas {
        w.u64(r.len() as u64);
        w.0.extend_from_slice(r);
    }
    w.0
}

/// Write bytes atomically (temporary file, then rename).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("tmp");
    let io = |source| Error::Io { path: path.display().to_string(), source };
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

impl Checkpoint {
    /// Serialise to bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        assemble(self.fingerprint, &self.replicas.iter().map(encode_replica).collect::<Vec<_>>())
    }

    /// Parse bytes written by [`Checkpoint::to_bytes`] for the run `spec`.
    pub fn from_bytes(bytes: &[u8], spec: &RunSpec, path: &str) -> Result<Checkpoint> {
        let mut r = Reader::new(bytes, path);
        if bytes.len() < 8 || &bytes[..8] != MAGIC {
            return Err(r.bad("not an enskog MD checkpoint (or one of an older version)"));
        }
        r.at = 8;
        let fp = r.u64()?;
        if fp != fingerprint(spec) {
            return Err(Error::Unsupported(format!(
                "checkpoint `{path}` was written for another scene or [md] table; resume with the original scene"
            )));
        }
        let n = r.len(1 << 20)?;
        let mut replicas = Vec::with_capacity(n);
        for _ in 0..n {
            let len = r.len(1 << 48)?;
            let end = r.at + len;
            let kind = r.u64()?;
            let series = r.series()?;
            let state = if kind == 1 {
                let sim = r.simulation(&spec.config)?;
                ReplicaState::Running(Box::new(MdReplica { sim, series, plan: spec.plan }))
            } else {
                ReplicaState::Finished(series)
            };
            if r.at != end {
                return Err(r.bad("replica length"));
            }
            replicas.push(state);
        }
        Ok(Checkpoint { fingerprint: fp, replicas })
    }

    /// Write atomically (temporary file, then rename).
    pub fn save(&self, path: &Path) -> Result<()> {
        write_atomically(path, &self.to_bytes())
    }

    /// Read a checkpoint file.
    pub fn load(path: &Path, spec: &RunSpec) -> Result<Checkpoint> {
        let bytes = std::fs::read(path).map_err(|source| Error::Io { path: path.display().to_string(), source })?;
        Self::from_bytes(&bytes, spec, &path.display().to_string())
    }
}
