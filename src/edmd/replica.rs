//! One MD replica as a [`Replica`] of `run::drive_saved` (driven by `edmd::driver::run`): replicas run in
//! parallel on all cores, results come back in replica order, and the numbers do not depend on the thread
//! count (a replica's trajectory depends only on its seed).
//!
//! A segment of a replica ends at a window boundary (every particle synchronised, the queue rebuilt), the only
//! place where a state can be saved exactly: with a bath one segment is one sampling interval (a whole number
//! of kicks); without one it is one window holding several samples ([`Sampling::PerWindow`]), read between
//! events without ending the window.

use crate::error::Result;
use crate::run::Replica;

use super::config::{Plan, RunSpec, Sampling};
use super::engine::Simulation;
use super::observables::{Observer, ReplicaSeries};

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
    fn complete(&self) -> bool {
        MdReplica::complete(self)
    }
    fn finish(self) -> Result<ReplicaSeries> {
        Ok(self.series)
    }
}
