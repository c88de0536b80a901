//! Direct simulation Monte Carlo (DSMC) of the homogeneous Enskog-Fokker-Planck equation eq. (11) [eq:11] of
//! Khalil & Garzó (2014): the exact (stochastic) solution of the kinetic equation itself, without the Sonine
//! truncation of the theory and without positions (only n_i, g_ij and sigma_ij enter). Theory - DSMC is the
//! error of the first-Sonine approximation; DSMC - MD is the error of the Enskog equation (molecular chaos)
//! plus finite-size effects of the MD box.
//!
//! Data flow: `Scene::dsmc_spec` (scene + `[dsmc]` table, once) -> [`Spec`] (code units) -> one
//! [`replica::AnyEngine`] per replica (own ChaCha8 stream from `run::replica_seed`) driven in parallel by
//! `run::drive` -> [`observables::summarise`] -> [`Report`].
//!
//! Modules: [`spec`] (run specification, units, collision kernels), [`state`] (velocities, speed bounds),
//! [`collide`] (the collision operator eq. (2) as an exact majorant jump process), [`bath_step`] (exact
//! Ornstein-Uhlenbeck step of eq. (10), the MD kick eqs. (v1)-(v2), HCS rescaling), [`replica`] (the segment
//! loop), [`observables`] (moments, cumulants, cooling rates, speed distribution, error bars).
//! The method, its derivation and its checks: docs/dsmc.md.

pub mod bath_step;
pub mod checkpoint;
pub mod collide;
pub mod gaussian;
pub mod observables;
pub mod replica;
pub mod spec;
pub mod state;

pub use observables::{BLOCKS, Report, SeriesPoint, SpeedDistribution};
pub use replica::{AnyEngine, ReplicaOutput};
pub use spec::{BathStep, Settings, Spec, T0_PER_CODE_TIME};

use crate::error::Result;
use crate::run::{Hooks, Slot, drive};

/// The replicas of a run, in replica order.
pub fn replicas(spec: &Spec) -> Result<Vec<AnyEngine>> {
    (0..spec.replicas as u64).map(|r| AnyEngine::new(spec, r)).collect()
}

/// Run every replica to completion on all cores and summarise. Results do not depend on the number of
/// threads (each replica has its own stream; outputs come back in replica order).
pub fn run(spec: &Spec) -> Result<Report> {
    run_with(spec, &Hooks::silent(&|_, _| Ok(()))).map(|(report, _)| report)
}

/// [`run`] with progress and interrupt hooks. On an interrupt the samples taken so far by every replica are
/// summarised (the report says how many steady samples each replica had) and the second value is `true`;
/// [`run_slots`] keeps the stopped replicas for a checkpoint.
pub fn run_with(spec: &Spec, hooks: &Hooks<'_, AnyEngine>) -> Result<(Report, bool)> {
    let slots = run_slots(spec, start(spec)?, hooks)?;
    summarise_slots(spec, slots)
}

/// A fresh run: every replica stopped before its first sample.
pub fn start(spec: &Spec) -> Result<Vec<Slot<AnyEngine>>> {
    Ok(replicas(spec)?.into_iter().map(Slot::Stopped).collect())
}

/// Drive the stopped replicas of `slots` on (all cores) until they finish or the interrupt hook fires; the
/// finished ones are kept. Replica order, seeds and streams are those of the original run, so a run
/// continued from a checkpoint gives the same numbers bit for bit as an uninterrupted one.
pub fn run_slots(
    spec: &Spec,
    slots: Vec<Slot<AnyEngine>>,
    hooks: &Hooks<'_, AnyEngine>,
) -> Result<Vec<Slot<AnyEngine>>> {
    if slots.len() != spec.replicas {
        return Err(crate::Error::Unsupported(format!("{} replicas for a run of {}", slots.len(), spec.replicas)));
    }
    let mut out: Vec<Option<Slot<AnyEngine>>> = Vec::with_capacity(slots.len());
    let mut running = Vec::new();
    let mut positions = Vec::new();
    for (k, slot) in slots.into_iter().enumerate() {
        match slot {
            Slot::Stopped(e) => {
                running.push(e);
                positions.push(k);
                out.push(None);
            }
            done => out.push(Some(done)),
        }
    }
    for (k, slot) in positions.into_iter().zip(drive(running, hooks)?) {
        out[k] = Some(slot);
    }
    Ok(out.into_iter().map(|s| s.expect("every replica is placed")).collect())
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
                crate::run::Replica::finish(engine)?
            }
        });
    }
    Ok((observables::summarise(spec, &outputs)?, interrupted))
}
