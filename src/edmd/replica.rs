//! The one run driver of MD: each replica is a [`Replica`] of `run::drive`, so replicas run in parallel on all
//! cores, results come back in replica order, and the numbers do not depend on the thread count (a replica's
//! trajectory depends only on its seed). Progress, checkpoints and interrupts come through the driver's hooks;
//! a checkpoint only serialises the replicas' states ([`super::checkpoint`]).
//!
//! A segment of a replica ends at a window boundary (every particle synchronised, the queue rebuilt), the only
//! place where a state can be saved exactly: with a bath one segment is one sampling interval (a whole number
//! of kicks); without one it is one window holding several samples ([`Sampling::PerWindow`]), read between
//! events without ending the window.

use std::path::Path;
use std::sync::Mutex;

use crate::error::{Error, Result};
use crate::run::{self, Hooks, Replica, Slot};

use super::checkpoint::{self, Checkpoint, ReplicaState};
use super::config::{Plan, RunSpec, Sampling};
use super::engine::Simulation;
use super::observables::{MdReport, Observer, ReplicaSeries, summarise};

/// One replica in progress: the simulation, its record, and the plan.
#[derive(Debug, Clone)]
pub struct MdReplica {
    pub sim: Simulation,
    pub series: ReplicaSeries,
    pub plan: Plan,
}

impl MdReplica {
    /// Replica r of a run, at t = 0 with its initial sample.
    pub fn start(spec: &RunSpec, replica: u64) -> Result<MdReplica> {
        let sim = Simulation::new(spec.config.clone(), replica)?;
        let series = ReplicaSeries::start(replica, &sim, &spec.plan);
        Ok(MdReplica { sim, series, plan: spec.plan })
    }

    /// Whether every window of the plan has run.
    pub fn complete(&self) -> bool {
        self.sim.windows >= self.plan.total_windows
    }

    /// Advance one segment, offering every sample to `observer` (besides the replica's own record).
    pub fn advance_observed(&mut self, observer: &mut dyn Observer) -> Result<bool> {
        let window = self.sim.config.window;
        match self.plan.sampling {
            Sampling::EveryWindows(e) => {
                for w in 0..e {
                    // The sample is the time average over the last kick window of the interval (`observe`),
                    // labelled with that window's middle.
                    if w + 1 == e {
                        self.sim.begin_cycle();
                    }
                    self.sim.propagate()?;
                    if w + 1 == e {
                        let k = self.series.samples.len() as u64;
                        let t = self.plan.sample_time(k, window) - 0.5 * window;
                        self.series.observe(k, t, &self.sim)?;
                        observer.observe(k, t, &self.sim)?;
                    }
                    self.sim.finish();
                }
            }
            Sampling::PerWindow(s) => {
                for j in 1..=s {
                    if j < s {
                        self.sim.propagate_until(j as f64 * (window / s as f64))?;
                    } else {
                        self.sim.propagate()?;
                    }
                    let k = self.series.samples.len() as u64;
                    let t = self.plan.sample_time(k, window);
                    self.series.observe(k, t, &self.sim)?;
                    observer.observe(k, t, &self.sim)?;
                }
                self.sim.finish();
            }
        }
        Ok(self.complete())
    }
}

struct Nobody;
impl Observer for Nobody {
    fn observe(&mut self, _: u64, _: f64, _: &Simulation) -> Result<()> {
        Ok(())
    }
}

impl Replica for MdReplica {
    type Output = ReplicaSeries;
    fn advance(&mut self) -> Result<bool> {
        self.advance_observed(&mut Nobody)
    }
    fn work_done(&self) -> u64 {
        self.sim.windows
    }
    fn finish(self) -> Result<ReplicaSeries> {
        Ok(self.series)
    }
}

/// How a run is watched and stopped. Every closure may be called from several threads at once.
pub struct Control<'a> {
    /// Windows done over all replicas.
    pub progress: &'a (dyn Fn(u64) + Sync),
    /// Polled after every segment: when true every replica stops at its next segment boundary, the run is
    /// saved to `checkpoint` and [`run`] returns `None`.
    pub interrupted: &'a (dyn Fn() -> bool + Sync),
    /// Asked after every segment whether to write a periodic checkpoint now (needs `checkpoint`).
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
            progress: &|_| {},
            interrupted: &|| false,
            checkpoint_due: &|| false,
            checkpoint: None,
            periodic: false,
        }
    }
}

/// Run (or continue, from `resume`) every replica of `spec` in parallel and summarise; `None` when stopped
/// by `control.interrupted` (the state is then saved in `control.checkpoint`).
pub fn run(spec: &RunSpec, resume: Option<Checkpoint>, control: &Control<'_>) -> Result<Option<MdReport>> {
    let fp = checkpoint::fingerprint(spec);
    let states: Vec<ReplicaState> = match resume {
        Some(c) => {
            if c.replicas.len() != spec.replicas {
                return Err(Error::Unsupported("checkpoint holds another number of replicas".into()));
            }
            c.replicas
        }
        None => (0..spec.replicas as u64)
            .map(|r| MdReplica::start(spec, r).map(|m| ReplicaState::Running(Box::new(m))))
            .collect::<Result<_>>()?,
    };
    // The latest encoding of every replica, kept for periodic checkpoints.
    let slots: Mutex<Vec<Vec<u8>>> =
        Mutex::new(if control.periodic { states.iter().map(checkpoint::encode_replica).collect() } else { Vec::new() });
    let mut finished: Vec<Option<ReplicaSeries>> = Vec::with_capacity(states.len());
    let mut running = Vec::new();
    let mut index = Vec::new();
    for (k, s) in states.into_iter().enumerate() {
        match s {
            ReplicaState::Finished(series) => finished.push(Some(series)),
            ReplicaState::Running(m) if m.complete() => finished.push(Some(m.series)),
            ReplicaState::Running(m) => {
                finished.push(None);
                running.push(*m);
                index.push(k);
            }
        }
    }
    let write = |bytes: &[Vec<u8>]| -> Result<()> {
        match control.checkpoint {
            Some(p) => checkpoint::write_atomically(p, &checkpoint::assemble(fp, bytes)),
            None => Ok(()),
        }
    };
    let observe = |r: usize, m: &MdReplica| -> Result<()> {
        if control.periodic {
            let mut s = slots.lock().expect("no panic while holding the lock");
            s[index[r]] = checkpoint::encode_running(m);
            if (control.checkpoint_due)() {
                write(&s)?;
            }
        }
        Ok(())
    };
    let hooks = Hooks { progress: control.progress, interrupted: control.interrupted, observe: &observe };
    let slots_out = run::drive(running, &hooks)?;
    let mut stopped = false;
    let mut states: Vec<Option<ReplicaState>> =
        finished.iter().map(|f| f.clone().map(ReplicaState::Finished)).collect();
    for (slot, &k) in slots_out.into_iter().zip(&index) {
        match slot {
            Slot::Done(series) => {
                finished[k] = Some(series.clone());
                states[k] = Some(ReplicaState::Finished(series));
            }
            Slot::Stopped(m) => {
                stopped = true;
                states[k] = Some(ReplicaState::Running(Box::new(m)));
            }
        }
    }
    let states: Vec<ReplicaState> = states.into_iter().map(|s| s.expect("every replica accounted for")).collect();
    if stopped || control.periodic {
        let bytes: Vec<Vec<u8>> = states.iter().map(checkpoint::encode_replica).collect();
        write(&bytes)?;
    }
    if stopped {
        return Ok(None);
    }
    let runs: Vec<ReplicaSeries> = finished.into_iter().map(|f| f.expect("finished")).collect();
    summarise(&spec.config, &runs).map(Some)
}
