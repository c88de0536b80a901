//! Bit-exact checkpoints of a DSMC run: only serialisation (the replicas are [`super::replica`]). A
//! checkpoint holds every replica: a finished replica's samples, or a running replica's velocities, speed
//! bounds, the seed, stream and word position of its ChaCha8 generator, its counters and its samples so far.
//! Floats are stored as their IEEE-754 bits (little-endian). A replica is saved at a sample boundary, where
//! the collision step's speed classes are rebuilt anyway (they are not stored), so a resumed run continues
//! the same trajectories and gives the same report bit for bit as an uninterrupted one (tested).

use std::path::Path;

use rand_chacha::ChaCha8Rng;

use super::observables::{Histogram, SPEED_BINS, SampleRecord};
use super::replica::{AnyEngine, ReplicaOutput};
use super::spec::Spec;
use crate::codec::{Reader, Writer, fnv1a};
use crate::error::{Error, Result};
use crate::run::Slot;

const MAGIC: &[u8; 8] = b"ENSKDSM2";

/// What a checkpoint keeps of a running replica besides its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Running {
    /// Velocities, species 0 then species 1, d components each.
    pub velocities: Vec<f64>,
    pub vmax2: [f64; 2],
    pub rng: ChaCha8Rng,
}

/// One replica in a checkpoint: what it has produced so far, and the state to continue from.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplicaSnapshot {
    pub output: ReplicaOutput,
    /// `None`: the replica is complete.
    pub running: Option<Running>,
}

/// Every replica of an interrupted run, in replica order.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// FNV-1a hash of the run specification: a checkpoint continues only the run it was taken from.
    pub fingerprint: u64,
    pub replicas: Vec<ReplicaSnapshot>,
}

/// FNV-1a hash of the specification's debug form.
pub fn fingerprint(spec: &Spec) -> u64 {
    fnv1a(format!("{spec:?}").bytes())
}

impl Checkpoint {
    /// The state of a run after `drive` returned (some replicas stopped by an interrupt).
    pub fn from_slots(spec: &Spec, slots: &[Slot<AnyEngine>]) -> Checkpoint {
        let replicas = slots
            .iter()
            .map(|slot| match slot {
                Slot::Done(o) => ReplicaSnapshot { output: o.clone(), running: None },
                Slot::Stopped(engine) => engine.snapshot(),
            })
            .collect();
        Checkpoint { fingerprint: fingerprint(spec), replicas }
    }

    /// Back to replicas: running ones as engines to drive on, finished ones as outputs.
    pub fn into_slots(self, spec: &Spec) -> Result<Vec<Slot<AnyEngine>>> {
        if self.fingerprint != fingerprint(spec) || self.replicas.len() != spec.replicas {
            return Err(Error::Unsupported(
                "the checkpoint was written by a run with another scene or [dsmc] table".into(),
            ));
        }
        self.replicas
            .into_iter()
            .enumerate()
            .map(|(index, r)| match r.running {
                None => Ok(Slot::Done(r.output)),
                Some(_) => AnyEngine::restore(spec, index as u64, r).map(Slot::Stopped),
            })
            .collect()
    }

    /// Write to `path` (through a temporary file renamed into place: an interrupted write leaves the old
    /// checkpoint).
    pub fn save(&self, path: &Path) -> Result<()> {
        let mut w = Writer::default();
        w.0.extend_from_slice(MAGIC);
        w.u64(self.fingerprint);
        w.u64(self.replicas.len() as u64);
        for r in &self.replicas {
            let o = &r.output;
            w.u64(o.records.len() as u64);
            for s in &o.records {
                w.f64(s.time);
                for sums in [&s.sums, &s.pre_kick, &s.post_kick] {
                    sums.iter().flatten().for_each(|x| w.f64(*x));
                }
                s.energy.iter().chain(&s.zeta_steps).for_each(|x| w.f64(*x));
                w.u64(s.collisions);
            }
            for sp in 0..2 {
                o.histogram.counts[sp].iter().for_each(|c| w.u64(*c));
                w.u64(o.histogram.overflow[sp]);
            }
            w.u64(o.collisions);
            w.u64(o.candidates);
            o.energy.iter().for_each(|x| w.f64(*x));
            o.initial.iter().flatten().for_each(|x| w.f64(*x));
            match &r.running {
                None => w.u64(0),
                Some(run) => {
                    w.u64(1);
                    w.u64(run.velocities.len() as u64);
                    run.velocities.iter().for_each(|x| w.f64(*x));
                    run.vmax2.iter().for_each(|x| w.f64(*x));
                    w.0.extend_from_slice(&run.rng.get_seed());
                    w.u64(run.rng.get_stream());
                    w.0.extend_from_slice(&run.rng.get_word_pos().to_le_bytes());
                }
            }
        }
        let io = |e: std::io::Error| Error::Io { path: path.display().to_string(), source: e };
        let tmp = path.with_extension("tmp");
        std::fs::write(&tmp, &w.0).map_err(io)?;
        std::fs::rename(&tmp, path).map_err(io)
    }

    /// Read a checkpoint written by [`Checkpoint::save`].
    pub fn load(path: &Path) -> Result<Checkpoint> {
        let bytes = std::fs::read(path).map_err(|e| Error::Io { path: path.display().to_string(), source: e })?;
        let mut r = Reader::new(&bytes, path.display().to_string());
        if r.take(8)? != MAGIC {
            return Err(r.bad("not a DSMC checkpoint"));
        }
        let fingerprint = r.u64()?;
        let n = r.len(1 << 20)?;
        let mut replicas = Vec::with_capacity(n);
        for _ in 0..n {
            let len = r.len(1 << 32)?;
            let mut records = Vec::with_capacity(len.min(1 << 20));
            for _ in 0..len {
                let time = r.f64()?;
                let (sums, pre_kick, post_kick) = (sums(&mut r)?, sums(&mut r)?, sums(&mut r)?);
                let energy = [r.f64()?, r.f64()?];
                let zeta_steps = [r.f64()?, r.f64()?];
                records.push(SampleRecord {
                    time,
                    sums,
                    pre_kick,
                    post_kick,
                    energy,
                    zeta_steps,
                    collisions: r.u64()?,
                });
            }
            let mut histogram = Histogram::new();
            for sp in 0..2 {
                for b in 0..SPEED_BINS {
                    histogram.counts[sp][b] = r.u64()?;
                }
                histogram.overflow[sp] = r.u64()?;
            }
            let (collisions, candidates) = (r.u64()?, r.u64()?);
            let energy = [r.f64()?, r.f64()?];
            let initial = sums(&mut r)?;
            let running = match r.u64()? {
                0 => None,
                1 => {
                    let nv = r.len(1 << 34)?;
                    let mut velocities = Vec::with_capacity(nv.min(1 << 24));
                    for _ in 0..nv {
                        velocities.push(r.f64()?);
                    }
                    let vmax2 = [r.f64()?, r.f64()?];
                    let seed: [u8; 32] = r.take(32)?.try_into().expect("32 bytes");
                    let stream = r.u64()?;
                    let word_pos = u128::from_le_bytes(r.take(16)?.try_into().expect("16 bytes"));
                    let mut rng = <ChaCha8Rng as rand::SeedableRng>::from_seed(seed);
                    rng.set_stream(stream);
                    rng.set_word_pos(word_pos);
                    Some(Running { velocities, vmax2, rng })
                }
                _ => return Err(r.bad("replica flag")),
            };
            let output = ReplicaOutput { records, histogram, collisions, candidates, energy, initial };
            replicas.push(ReplicaSnapshot { output, running });
        }
        if r.at != bytes.len() {
            return Err(r.bad("trailing bytes"));
        }
        Ok(Checkpoint { fingerprint, replicas })
    }
}

/// Two species' power sums (six words).
fn sums(r: &mut Reader<'_>) -> Result<[[f64; 3]; 2]> {
    let mut out = [[0.0; 3]; 2];
    for x in out.iter_mut().flatten() {
        *x = r.f64()?;
    }
    Ok(out)
}
