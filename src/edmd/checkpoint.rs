//! Bit-exact checkpoints: positions, velocities, per-particle times and counters, integer cell coordinates,
//! the word position of every kick stream, the run counters and the samples so far. Floats are stored as
//! their IEEE-754 bits (little-endian), so a resumed run continues the same trajectory bit for bit.
//!
//! A checkpoint is taken at a window boundary (after the kick and the queue rebuild), where every particle is
//! synchronised; the queue is not stored but rebuilt from the state on restore, which gives the same events
//! in the same order (the queue order depends only on event times and particle indices).

use std::path::Path;

use crate::error::{Error, Result};

use super::config::Config;
use super::engine::{Counters, Simulation, replica_rng};
use super::observables::{ReplicaSeries, Sample};
use super::state::State;

const MAGIC: &[u8; 8] = b"ENSKGMD1";

/// Everything needed to continue a multi-replica run: finished replicas and the running one.
#[derive(Debug, Clone)]
pub struct Checkpoint {
    /// Fingerprint of the configuration the run was started with.
    pub fingerprint: u64,
    pub finished: Vec<ReplicaSeries>,
    pub current: Option<(Simulation, ReplicaSeries)>,
}

/// FNV-1a hash of the configuration's debug form: a resumed run must use the same scene.
pub fn fingerprint(config: &Config) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in format!("{config:?}").bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

#[derive(Default)]
struct Writer(Vec<u8>);

impl Writer {
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.f64(*x));
    }
    fn series(&mut self, s: &ReplicaSeries) {
        self.u64(s.replica);
        self.u64(s.steady_from as u64);
        self.u64(s.collisions);
        self.u64(s.tc_events);
        self.f64(s.kinetic_energy_lost);
        self.u64(s.samples.len() as u64);
        for x in &s.samples {
            self.f64(x.time);
            self.f64s(&x.temperature);
            self.f64s(&x.lambda);
            self.f64(x.mixture_temperature);
            self.u64(x.collisions);
            self.f64(x.virial);
        }
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
    path: String,
}

impl Reader<'_> {
    fn bad(&self, what: &str) -> Error {
        Error::Numerical { method: "checkpoint", reason: format!("`{}` is corrupt or truncated ({what})", self.path) }
    }
    fn u64(&mut self) -> Result<u64> {
        let s = self.b.get(self.at..self.at + 8).ok_or_else(|| self.bad("unexpected end"))?;
        self.at += 8;
        Ok(u64::from_le_bytes(s.try_into().unwrap()))
    }
    fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn len(&mut self, max: usize) -> Result<usize> {
        let n = self.u64()? as usize;
        if n > max { Err(self.bad("implausible length")) } else { Ok(n) }
    }
    fn f64s(&mut self) -> Result<Vec<f64>> {
        let n = self.len(1 << 32)?;
        (0..n).map(|_| self.f64()).collect()
    }
    fn series(&mut self) -> Result<ReplicaSeries> {
        let replica = self.u64()?;
        let steady_from = self.u64()? as usize;
        let collisions = self.u64()?;
        let tc_events = self.u64()?;
        let kinetic_energy_lost = self.f64()?;
        let n = self.len(1 << 32)?;
        let mut samples = Vec::with_capacity(n);
        for _ in 0..n {
            samples.push(Sample {
                time: self.f64()?,
                temperature: self.f64s()?,
                lambda: self.f64s()?,
                mixture_temperature: self.f64()?,
                collisions: self.u64()?,
                virial: self.f64()?,
            });
        }
        Ok(ReplicaSeries { replica, samples, steady_from, collisions, tc_events, kinetic_energy_lost })
    }
}

/// Serialise a run in progress (see [`Checkpoint`]).
pub fn encode(fingerprint: u64, finished: &[ReplicaSeries], current: Option<(&Simulation, &ReplicaSeries)>) -> Vec<u8> {
    let mut w = Writer::default();
    w.0.extend_from_slice(MAGIC);
    w.u64(fingerprint);
    w.u64(finished.len() as u64);
    finished.iter().for_each(|s| w.series(s));
    match current {
        None => w.u64(0),
        Some((sim, series)) => {
            w.u64(1);
            w.series(series);
            w.u64(sim.replica);
            w.u64(sim.windows);
            let c = &sim.counters;
            for v in [c.collisions, c.crossings, c.stale, c.tc_events, c.kicks] {
                w.u64(v);
            }
            w.f64(c.virial);
            w.f64(c.dissipated);
            let st = &sim.state;
            w.u64(st.len() as u64);
            for a in 0..3 {
                w.f64s(&st.x[a]);
                w.f64s(&st.v[a]);
            }
            w.f64s(&st.t);
            w.f64s(&st.last_collision);
            for i in 0..st.len() {
                w.u64(st.species[i] as u64);
                w.u64(st.collisions[i]);
                let c = sim.cells.coord[i];
                w.u64(c[0] as u64 | (c[1] as u64) << 21 | (c[2] as u64) << 42);
            }
            let pos = sim.rng_positions();
            w.u64(pos.len() as u64);
            for p in pos {
                w.u64(p as u64);
                w.u64((p >> 64) as u64);
            }
        }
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

/// Run (or continue, from `resume`) every replica of the `[md]` table; `due()` is asked after every sample
/// whether to write a checkpoint to `checkpoint`. With `stop_after = Some(w)` the run stops at the first sample
/// after w windows (counted over all replicas, from the start of the run), writes the checkpoint and returns
/// `None`; continue it with `resume`. `interrupted` is polled at every sample: when it turns true the run stops
/// the same way (the CLI sets it from Ctrl-C).
#[allow(clippy::too_many_arguments)] // every argument is an independent knob of the CLI
pub fn run_resumable(
    config: &Config,
    md: &crate::scene::MdRecord,
    resume: Option<Checkpoint>,
    checkpoint: Option<&Path>,
    stop_after: Option<u64>,
    due: &mut dyn FnMut() -> bool,
    interrupted: &dyn Fn() -> bool,
    progress: &mut dyn FnMut(u64),
) -> Result<Option<super::observables::MdReport>> {
    use super::observables::{Plan, continue_replica, summarise};
    let plan = Plan::from_record(md, config)?;
    let fp = fingerprint(config);
    let (mut finished, mut current) = match resume {
        Some(c) => (c.finished, c.current),
        None => (Vec::new(), None),
    };
    while finished.len() < md.replicas {
        let r = finished.len() as u64;
        let (mut sim, mut series) = match current.take() {
            Some(c) => c,
            None => {
                let sim = Simulation::new(config.clone(), r)?;
                let series = ReplicaSeries::start(r, &sim);
                (sim, series)
            }
        };
        let base = r * plan.total_windows;
        let done = finished.clone();
        let complete = continue_replica(&mut sim, &mut series, &plan, &mut |w| progress(base + w), &mut |s, ser| {
            let stop = stop_after.is_some_and(|w| base + s.windows >= w) || interrupted();
            if let Some(p) = checkpoint
                && (stop || due())
            {
                write_atomically(p, &encode(fp, &done, Some((s, ser))))?;
            }
            Ok(stop)
        })?;
        if !complete {
            return Ok(None);
        }
        finished.push(series);
    }
    if let Some(p) = checkpoint {
        write_atomically(p, &encode(fp, &finished, None))?;
    }
    summarise(config, &finished).map(Some)
}

impl Checkpoint {
    /// Serialise to bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        encode(self.fingerprint, &self.finished, self.current.as_ref().map(|(a, b)| (a, b)))
    }

    /// Parse bytes written by [`Checkpoint::to_bytes`] for the run configured by `config`.
    pub fn from_bytes(bytes: &[u8], config: &Config, path: &str) -> Result<Checkpoint> {
        let mut r = Reader { b: bytes, at: 0, path: path.to_string() };
        if bytes.len() < 8 || &bytes[..8] != MAGIC {
            return Err(r.bad("not an enskog MD checkpoint"));
        }
        r.at = 8;
        let fp = r.u64()?;
        if fp != fingerprint(config) {
            return Err(Error::Unsupported(format!(
                "checkpoint `{path}` was written for another scene or [md] table; resume with the original scene"
            )));
        }
        let nf = r.len(1 << 20)?;
        let finished = (0..nf).map(|_| r.series()).collect::<Result<Vec<_>>>()?;
        let current = if r.u64()? == 1 {
            let series = r.series()?;
            let replica = r.u64()?;
            let windows = r.u64()?;
            let mut c = Counters {
                collisions: r.u64()?,
                crossings: r.u64()?,
                stale: r.u64()?,
                tc_events: r.u64()?,
                kicks: r.u64()?,
                ..Counters::default()
            };
            c.virial = r.f64()?;
            c.dissipated = r.f64()?;
            let n = r.len(1 << 40)?;
            if n != config.particles() {
                return Err(r.bad("particle count differs from the scene"));
            }
            let mut x: [Vec<f64>; 3] = Default::default();
            let mut v: [Vec<f64>; 3] = Default::default();
            for a in 0..3 {
                x[a] = r.f64s()?;
                v[a] = r.f64s()?;
            }
            let t = r.f64s()?;
            let last_collision = r.f64s()?;
            let (mut species, mut collisions, mut coord) = (Vec::new(), Vec::new(), Vec::new());
            for _ in 0..n {
                species.push(r.u64()? as u16);
                collisions.push(r.u64()?);
                let k = r.u64()?;
                let m = (1u64 << 21) - 1;
                coord.push([(k & m) as u32, ((k >> 21) & m) as u32, ((k >> 42) & m) as u32]);
            }
            if x.iter().chain(v.iter()).any(|a| a.len() != n) || t.len() != n || last_collision.len() != n {
                return Err(r.bad("array lengths"));
            }
            let nr = r.len(1 << 32)?;
            let mut rngs = Vec::with_capacity(nr);
            for k in 0..nr {
                let lo = r.u64()? as u128;
                let hi = r.u64()? as u128;
                let mut g = replica_rng(config.seed, replica, k as u64 + 1);
                g.set_word_pos(lo | hi << 64);
                rngs.push(g);
            }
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
            let sim = Simulation::assemble(config.clone(), state, rngs, replica, windows, c, Some(coord))?;
            Some((sim, series))
        } else {
            None
        };
        Ok(Checkpoint { fingerprint: fp, finished, current })
    }

    /// Write atomically (temporary file, then rename).
    pub fn save(&self, path: &Path) -> Result<()> {
        write_atomically(path, &self.to_bytes())
    }

    /// Read a checkpoint file.
    pub fn load(path: &Path, config: &Config) -> Result<Checkpoint> {
        let bytes = std::fs::read(path).map_err(|source| Error::Io { path: path.display().to_string(), source })?;
        Self::from_bytes(&bytes, config, &path.display().to_string())
    }
}
