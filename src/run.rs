//! One driver for independent replicas, shared by MD and DSMC: replicas run in parallel on all cores, each
//! from its own seed ([`replica_seed`]), with progress, an interrupt flag and an observer hook; [`drive_saved`]
//! adds the checkpoints (periodic, final, and on an interrupt) through one codec ([`crate::codec::seal`]) and
//! one atomic write ([`crate::codec::write_atomic`]).
//!
//! Reproducibility: a replica's trajectory depends only on its seed ([`replica_seed`]), never on the thread
//! that runs it; results come back in replica order. So a run gives the same numbers bit for bit on one
//! core, on all cores, or split across machines.

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use rayon::prelude::*;

use crate::codec::{self, Writer};
use crate::error::Result;

/// One independent replica of a stochastic run, advanced one segment (e.g. one sample) at a time.
pub trait Replica: Send {
    /// What a finished replica hands back.
    type Output: Send;
    /// Advance by one segment; `Ok(true)` when the replica is complete.
    fn advance(&mut self) -> Result<bool>;
    /// Work units done so far (for progress; e.g. windows or time steps).
    fn work_done(&self) -> u64;
    /// Whether every segment has run (a replica saved right after its last segment is complete but not yet
    /// finished).
    fn complete(&self) -> bool;
    /// The result of a complete replica.
    fn finish(self) -> Result<Self::Output>;
}

/// Where a replica ended: complete, or stopped (interrupt) with its state kept for a checkpoint.
#[derive(Debug)]
pub enum Slot<R: Replica> {
    Done(R::Output),
    Stopped(R),
}

/// The hooks of a run. Every hook may be called from several threads at once.
pub struct Hooks<'a, R> {
    /// Total work units done over all replicas, after every segment.
    pub progress: &'a (dyn Fn(u64) + Sync),
    /// Polled after every segment: when true, every running replica stops at its next segment boundary.
    pub interrupted: &'a (dyn Fn() -> bool + Sync),
    /// Called after every segment of replica `index` (e.g. to snapshot it for a checkpoint).
    pub observe: &'a (dyn Fn(usize, &R) -> Result<()> + Sync),
}

fn no_progress(_: u64) {}
fn never() -> bool {
    false
}

impl<'a, R> Hooks<'a, R> {
    /// No progress, no interrupt, no observer.
    pub fn silent(observe: &'a (dyn Fn(usize, &R) -> Result<()> + Sync)) -> Hooks<'a, R> {
        Hooks { progress: &no_progress, interrupted: &never, observe }
    }
}

/// Run every replica to completion (or until interrupted), in parallel; results in replica order. The
/// first error of any replica is returned.
pub fn drive<R: Replica>(replicas: Vec<R>, hooks: &Hooks<'_, R>) -> Result<Vec<Slot<R>>> {
    // Driven from a worker of the pool: a replica's own parallel loops (the MD kick, once per window) then run on
    // the pool directly, instead of being handed over from the calling thread and waited for every time (two
    // futex calls and a wake-up per loop, measured 6 % of md-dilute's CPU time on one thread).
    rayon::scope(|_| drive_on_pool(replicas, hooks))
}

fn drive_on_pool<R: Replica>(replicas: Vec<R>, hooks: &Hooks<'_, R>) -> Result<Vec<Slot<R>>> {
    let base: Vec<u64> = replicas.iter().map(|r| r.work_done()).collect();
    let done = AtomicU64::new(base.iter().sum());
    replicas
        .into_par_iter()
        .with_max_len(1)
        .enumerate()
        .map(|(index, mut replica)| {
            let mut last = replica.work_done();
            if replica.complete() {
                return Ok(Slot::Done(replica.finish()?));
            }
            loop {
                if (hooks.interrupted)() {
                    return Ok(Slot::Stopped(replica));
                }
                let complete = replica.advance()?;
                let now = replica.work_done();
                let total = done.fetch_add(now - last, Ordering::Relaxed) + (now - last);
                last = now;
                (hooks.progress)(total);
                (hooks.observe)(index, &replica)?;
                if complete {
                    return Ok(Slot::Done(replica.finish()?));
                }
            }
        })
        .collect()
}

/// Run to completion without hooks and unwrap the outputs.
pub fn drive_all<R: Replica>(replicas: Vec<R>) -> Result<Vec<R::Output>> {
    drive(replicas, &Hooks::silent(&|_, _| Ok(())))?
        .into_iter()
        .map(|s| match s {
            Slot::Done(o) => Ok(o),
            Slot::Stopped(_) => unreachable!("no interrupt hook"),
        })
        .collect()
}

/// A replica whose state and output can be saved bit for bit (the layout is the owner's; [`drive_saved`]
/// frames it).
pub trait Saved: Replica {
    /// Append the running state (everything needed to continue bit for bit).
    fn save(&self, w: &mut Writer);
    /// Append a finished replica's output.
    fn save_output(output: &Self::Output, w: &mut Writer);
}

/// Slot kinds in a checkpoint part.
pub const SAVED_DONE: u64 = 0;
pub const SAVED_RUNNING: u64 = 1;

/// The bytes of one slot: its kind ([`SAVED_DONE`] or [`SAVED_RUNNING`]), then the owner's layout.
pub fn encode_slot<R: Saved>(slot: &Slot<R>) -> Vec<u8> {
    let mut w = Writer::default();
    match slot {
        Slot::Done(o) => {
            w.u64(SAVED_DONE);
            R::save_output(o, &mut w);
        }
        Slot::Stopped(r) => {
            w.u64(SAVED_RUNNING);
            r.save(&mut w);
        }
    }
    w.0
}

/// How a run is watched, stopped and saved. Every closure may be called from several threads at once.
pub struct Control<'a> {
    /// Work units done over the replicas still running when the run (or its continuation) started.
    pub progress: &'a (dyn Fn(u64) + Sync),
    /// Polled after every segment: when true every replica stops at its next segment boundary and the run is
    /// saved to `checkpoint`.
    pub interrupted: &'a (dyn Fn() -> bool + Sync),
    /// Asked after every segment whether to write a periodic checkpoint now (with `periodic`).
    pub checkpoint_due: &'a (dyn Fn() -> bool + Sync),
    /// Where checkpoints go (periodic ones, the final one and the one of an interrupt).
    pub checkpoint: Option<&'a Path>,
    /// Write periodic and final checkpoints (otherwise only an interrupt writes one).
    pub periodic: bool,
}

impl Control<'_> {
    /// No progress, no interrupt, no checkpoint.
    pub fn silent() -> Control<'static> {
        Control {
            progress: &no_progress,
            interrupted: &never,
            checkpoint_due: &never,
            checkpoint: None,
            periodic: false,
        }
    }
}

/// The frame of a run's checkpoint file: its magic and the fingerprint of the run specification.
#[derive(Debug, Clone, Copy)]
pub struct CheckpointFrame {
    pub magic: &'static [u8; 8],
    pub fingerprint: u64,
}

/// Drive the stopped replicas of `slots` (finished ones are kept) until they finish or `control` interrupts
/// them, writing checkpoints as `control` asks: periodically and at the end with `control.periodic`, and
/// always when interrupted. Returns every slot in replica order; a resumed run continues bit for bit.
pub fn drive_saved<R: Saved>(
    slots: Vec<Slot<R>>,
    control: &Control<'_>,
    frame: CheckpointFrame,
) -> Result<Vec<Slot<R>>> {
    let latest: Mutex<Vec<Vec<u8>>> =
        Mutex::new(if control.periodic { slots.iter().map(encode_slot).collect() } else { Vec::new() });
    let write = |parts: &[Vec<u8>]| match control.checkpoint {
        Some(p) => codec::write_atomic(p, &codec::seal(frame.magic, frame.fingerprint, parts)),
        None => Ok(()),
    };
    let mut out: Vec<Option<Slot<R>>> = Vec::with_capacity(slots.len());
    let (mut running, mut index) = (Vec::new(), Vec::new());
    for (k, slot) in slots.into_iter().enumerate() {
        match slot {
            Slot::Stopped(r) => {
                running.push(r);
                index.push(k);
                out.push(None);
            }
            done => out.push(Some(done)),
        }
    }
    let observe = |r: usize, replica: &R| -> Result<()> {
        if control.periodic {
            let mut parts = latest.lock().expect("no panic while holding the lock");
            let mut w = Writer::default();
            w.u64(SAVED_RUNNING);
            replica.save(&mut w);
            parts[index[r]] = w.0;
            if (control.checkpoint_due)() {
                write(&parts)?;
            }
        }
        Ok(())
    };
    let hooks = Hooks { progress: control.progress, interrupted: control.interrupted, observe: &observe };
    for (slot, &k) in drive(running, &hooks)?.into_iter().zip(&index) {
        out[k] = Some(slot);
    }
    let out: Vec<Slot<R>> = out.into_iter().map(|s| s.expect("every replica is placed")).collect();
    let stopped = out.iter().any(|s| matches!(s, Slot::Stopped(_)));
    if stopped || control.periodic {
        write(&out.iter().map(encode_slot).collect::<Vec<_>>())?;
    }
    Ok(out)
}

/// The seed of one task, from a base seed and a path of integers (e.g. figure, point, method, replica):
/// SplitMix64 folded over the path, so distinct paths give unrelated seeds and the same path the same seed
/// on every machine.
pub fn replica_seed(base: u64, path: &[u64]) -> u64 {
    let mut h = splitmix64(base);
    for &p in path {
        h = splitmix64(h ^ splitmix64(p.wrapping_add(0x632b_e59b_d9b4_e019)));
    }
    h
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A replica that sums its seed-derived numbers over `steps` segments.
    struct Toy {
        seed: u64,
        step: u64,
        steps: u64,
        sum: u64,
    }

    impl Replica for Toy {
        type Output = u64;
        fn advance(&mut self) -> Result<bool> {
            self.sum = self.sum.wrapping_add(replica_seed(self.seed, &[self.step]));
            self.step += 1;
            Ok(self.step == self.steps)
        }
        fn work_done(&self) -> u64 {
            self.step
        }
        fn complete(&self) -> bool {
            self.step == self.steps
        }
        fn finish(self) -> Result<u64> {
            Ok(self.sum)
        }
    }

    fn toys() -> Vec<Toy> {
        (0..5).map(|r| Toy { seed: replica_seed(7, &[r]), step: 0, steps: 50, sum: 0 }).collect()
    }

    #[test]
    fn results_do_not_depend_on_the_thread_count() {
        let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
        let two = rayon::ThreadPoolBuilder::new().num_threads(2).build().unwrap();
        let a = one.install(|| drive_all(toys())).unwrap();
        let b = two.install(|| drive_all(toys())).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.len(), 5);
        assert!(a.windows(2).all(|w| w[0] != w[1]));
    }

    #[test]
    fn interrupt_keeps_the_state_and_resume_completes_it() {
        let stop = std::sync::atomic::AtomicBool::new(false);
        let observe = |_: usize, r: &Toy| {
            if r.step >= 10 {
                stop.store(true, Ordering::SeqCst);
            }
            Ok(())
        };
        let hooks = Hooks { progress: &|_| {}, interrupted: &|| stop.load(Ordering::SeqCst), observe: &observe };
        let slots = drive(toys(), &hooks).unwrap();
        let resumed: Vec<Toy> = slots
            .into_iter()
            .map(|s| match s {
                Slot::Stopped(t) => t,
                Slot::Done(_) => panic!("50 steps cannot finish before the stop at 10"),
            })
            .collect();
        assert!(resumed.iter().all(|t| t.step < 50));
        assert_eq!(drive_all(resumed).unwrap(), drive_all(toys()).unwrap());
    }

    #[test]
    fn seeds_differ_along_every_path_component() {
        let s = replica_seed(1, &[1, 2, 3]);
        assert_ne!(s, replica_seed(1, &[1, 2, 4]));
        assert_ne!(s, replica_seed(2, &[1, 2, 3]));
        assert_ne!(s, replica_seed(1, &[2, 1, 3]));
        assert_eq!(s, replica_seed(1, &[1, 2, 3]));
    }
}
