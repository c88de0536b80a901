//! Direct simulation Monte Carlo (DSMC) of the homogeneous Enskog-Fokker-Planck equation eq. (11) [eq:11] of
//! Khalil & Garzó (2014): the exact (stochastic) solution of the kinetic equation itself, without the Sonine
//! truncation of the theory and without positions (only n_i, g_ij and sigma_ij enter). Theory - DSMC is the
//! error of the first-Sonine approximation; DSMC - MD is the error of the Enskog equation (molecular chaos)
//! plus finite-size effects of the MD box.
//!
//! Data flow: `Scene::dsmc_spec` (scene + `[dsmc]` table, once) -> [`Spec`] (code units) -> one
//! [`replica::AnyEngine`] per replica (own ChaCha8 stream from `run::replica_seed`) driven in parallel by
//! `run::drive_saved` -> [`observables::summarise`] -> [`Report`].
//!
//! Modules: [`spec`] (run specification, units, collision kernels), [`state`] (velocities, speed bounds),
//! [`collide`] (the collision operator eq. (2) as an exact majorant jump process), [`bath_step`] (exact
//! Ornstein-Uhlenbeck step of eq. (10), the MD kick eqs. (v1)-(v2), HCS rescaling: the split engines),
//! [`lazy`] (the exact-in-time engine of `bath_step = "exact"` and `"kick"`: every particle on its own
//! clock, the bath of eq. (10) or the kicks of eqs. (v1)-(v2) applied exactly when it is touched), [`replica`] (the segment
//! loop), [`observables`] (moments, cumulants, cooling rates, speed distribution, error bars).
//! The method, its derivation and its checks: docs/dsmc.md.

pub mod bath_step;
pub mod checkpoint;
pub mod collide;
pub mod gaussian;
pub mod lazy;
pub mod observables;
pub mod replica;
pub mod spec;
pub mod state;
pub mod theory;

pub use observables::{BLOCKS, ReplicaOutput, Report, SeriesPoint, SpeedDistribution};
pub use replica::AnyEngine;
pub use spec::{BathStep, Settings, Spec, T0_PER_CODE_TIME};

use crate::error::Result;
use crate::run::{Control, Slot, drive_saved};

/// A fresh run: every replica stopped before its first sample.
pub fn start(spec: &Spec) -> Result<Vec<Slot<AnyEngine>>> {
    (0..spec.replicas as u64).map(|r| AnyEngine::new(spec, r).map(Slot::Stopped)).collect()
}

/// Run every replica to completion on all cores and summarise. Results do not depend on the number of
/// threads (each replica has its own stream; outputs come back in replica order).
pub fn run(spec: &Spec) -> Result<Report> {
    run_with(spec, None, &Control::silent()).map(|(report, _)| report)
}

/// Run (or continue, from the slots of a checkpoint, [`checkpoint::load`]) every replica of `spec` on all
/// cores under `control` (progress, interrupt, checkpoints: `run::drive_saved`) and summarise. On an
/// interrupt the samples taken so far by every replica are summarised (the report says how many steady
/// samples each replica had), the state is saved in `control.checkpoint`, and the second value is `true`.
/// A continued run gives the same numbers bit for bit as an uninterrupted one.
pub fn run_with(spec: &Spec, resume: Option<Vec<Slot<AnyEngine>>>, control: &Control<'_>) -> Result<(Report, bool)> {
    let slots = match resume {
        Some(s) if s.len() != spec.replicas => {
            return Err(crate::Error::Unsupported(format!("{} replicas for a run of {}", s.len(), spec.replicas)));
        }
        Some(s) => s,
        None => start(spec)?,
    };
    let slots = drive_saved(slots, control, checkpoint::frame(spec))?;
    summarise_slots(spec, slots)
}

/// The report of a run's replicas (stopped ones contribute the samples they have); `true` if any stopped.
pub fn summarise_slots(spec: &Spec, slots: Vec<Slot<AnyEngine>>) -> Result<(Report, bool)> {
    let mut interrupted = false;
    let mut outputs = Vec::with_capacity(slots.len());
    for slot in slots {
        outputs.push(match slot {
            Slot::Done(o) => o,
            Slot::Stopped(engine) => {
                interrupted = true;
                engine.output_so_far()
            }
        });
    }
    match observables::summarise(spec, &outputs) {
        Ok(report) => Ok((report, interrupted)),
        Err(e) if interrupted => {
            Err(crate::Error::Unsupported(format!("stopped before the report could be made ({e})")))
        }
        Err(e) => Err(e),
    }
}
