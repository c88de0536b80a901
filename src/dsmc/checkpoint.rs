//! Bit-exact checkpoints of a DSMC run: only serialisation (the replicas are [`super::replica`], the frame,
//! checksum and atomic write are [`crate::codec`], the driver that writes them is [`crate::run::drive_saved`]).
//! A part holds one replica: a finished replica's output, or a running replica's output so far plus its
//! velocities, speed bounds and the seed, stream and word position of its ChaCha8 generator. Floats are stored
//! as their IEEE-754 bits. A replica is saved at a sample boundary, where the collision step's speed classes
//! are rebuilt anyway (they are not stored), so a resumed run gives the same report bit for bit as an
//! uninterrupted one (tested).

use std::path::Path;

use rand_chacha::ChaCha8Rng;

use super::observables::{Histogram, ReplicaOutput, SPEED_BINS, SampleRecord};
use super::replica::{AnyEngine, Running};
use super::spec::Spec;
use crate::codec::{self, Reader, Writer, fnv1a};
use crate::error::Result;
use crate::run::{CheckpointFrame, Replica, SAVED_DONE, SAVED_RUNNING, Saved, Slot};

/// Format 4: the frame of `codec::seal` (checksummed); format 4 adds the lazy engine's bound counters.
const MAGIC: &[u8; 8] = b"ENSKDSM4";

/// FNV-1a hash of the specification's debug form: a checkpoint continues only the run it was taken from.
pub fn fingerprint(spec: &Spec) -> u64 {
    fnv1a(format!("{spec:?}").bytes())
}

/// The checkpoint frame of the run `spec`.
pub fn frame(spec: &Spec) -> CheckpointFrame {
    CheckpointFrame { magic: MAGIC, fingerprint: fingerprint(spec) }
}

fn write_output(w: &mut Writer, o: &ReplicaOutput) {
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
    w.u64(o.bounds_stated);
    w.u64(o.bound_violations);
}

fn write_running(w: &mut Writer, run: &Running) {
    w.f64s(&run.velocities);
    run.vmax2.iter().for_each(|x| w.f64(*x));
    w.0.extend_from_slice(&run.rng.get_seed());
    w.u64(run.rng.get_stream());
    w.0.extend_from_slice(&run.rng.get_word_pos().to_le_bytes());
}

impl Saved for AnyEngine {
    fn save(&self, w: &mut Writer) {
        write_output(w, &self.output_so_far());
        write_running(w, &self.running());
    }
    fn save_output(output: &ReplicaOutput, w: &mut Writer) {
        write_output(w, output);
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

fn read_output(r: &mut Reader<'_>, spec: &Spec) -> Result<ReplicaOutput> {
    let len = r.len(spec.total_samples())?;
    let mut records = Vec::with_capacity(len);
    for _ in 0..len {
        let time = r.f64()?;
        let (sums, pre_kick, post_kick) = (sums(r)?, sums(r)?, sums(r)?);
        let energy = [r.f64()?, r.f64()?];
        let zeta_steps = [r.f64()?, r.f64()?];
        records.push(SampleRecord { time, sums, pre_kick, post_kick, energy, zeta_steps, collisions: r.u64()? });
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
    let initial = sums(r)?;
    let (bounds_stated, bound_violations) = (r.u64()?, r.u64()?);
    Ok(ReplicaOutput { records, histogram, collisions, candidates, energy, initial, bounds_stated, bound_violations })
}

fn read_running(r: &mut Reader<'_>, spec: &Spec) -> Result<Running> {
    let nv = r.len((spec.particles() * spec.dimension) as u64)?;
    let velocities = (0..nv).map(|_| r.f64()).collect::<Result<Vec<f64>>>()?;
    let vmax2 = [r.f64()?, r.f64()?];
    let seed: [u8; 32] = r.take(32)?.try_into().expect("32 bytes");
    let stream = r.u64()?;
    let word_pos = u128::from_le_bytes(r.take(16)?.try_into().expect("16 bytes"));
    let mut rng = <ChaCha8Rng as rand::SeedableRng>::from_seed(seed);
    rng.set_stream(stream);
    rng.set_word_pos(word_pos);
    Ok(Running { velocities, vmax2, rng })
}

/// The replicas of a checkpoint written for the run `spec` (bytes of a file at `path`, named in errors).
pub fn decode(bytes: &[u8], spec: &Spec, path: &str) -> Result<Vec<Slot<AnyEngine>>> {
    let parts = codec::open(bytes, MAGIC, "DSMC checkpoint", fingerprint(spec), path)?;
    if parts.len() != spec.replicas {
        return Err(codec::Reader::new(bytes, path).bad("replica count"));
    }
    parts
        .into_iter()
        .enumerate()
        .map(|(index, mut r)| {
            let kind = r.u64()?;
            let output = read_output(&mut r, spec)?;
            let slot = match kind {
                SAVED_DONE => Slot::Done(output),
                SAVED_RUNNING => {
                    let running = read_running(&mut r, spec)?;
                    let engine = AnyEngine::restore(spec, index as u64, output, running)?;
                    if engine.complete() { Slot::Done(engine.finish()?) } else { Slot::Stopped(engine) }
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
pub fn load(path: &Path, spec: &Spec) -> Result<Vec<Slot<AnyEngine>>> {
    decode(&codec::read(path)?, spec, &path.display().to_string())
}
