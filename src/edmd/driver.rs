//! The MD run: every replica of a [`RunSpec`] (fresh, or continued from a checkpoint's slots,
//! [`super::checkpoint::load`]) driven by `run::drive_saved` under a [`Control`], then summarised.

use crate::error::{Error, Result};
use crate::run::{Control, Slot, drive_saved};

use super::checkpoint;
use super::config::RunSpec;
use super::observables::{MdReport, ReplicaSeries, summarise};
use super::replica::MdReplica;

/// A fresh run: every replica at t = 0 with its initial sample.
pub fn start(spec: &RunSpec) -> Result<Vec<Slot<MdReplica>>> {
    (0..spec.replicas as u64).map(|r| MdReplica::start(spec, r).map(Slot::Stopped)).collect()
}

/// Run (or continue, from `resume`) every replica of `spec` in parallel and summarise; `None` when stopped by
/// `control.interrupted` (the state is then saved in `control.checkpoint`).
pub fn run(spec: &RunSpec, resume: Option<Vec<Slot<MdReplica>>>, control: &Control<'_>) -> Result<Option<MdReport>> {
    let slots = match resume {
        Some(s) if s.len() != spec.replicas => {
            return Err(Error::Unsupported(format!("{} replicas for a run of {}", s.len(), spec.replicas)));
        }
        Some(s) => s,
        None => start(spec)?,
    };
    let slots = drive_saved(slots, control, checkpoint::frame(spec))?;
    let mut runs: Vec<ReplicaSeries> = Vec::with_capacity(slots.len());
    for slot in slots {
        match slot {
            Slot::Done(series) => runs.push(series),
            Slot::Stopped(_) => return Ok(None),
        }
    }
    summarise(&spec.config, &runs).map(Some)
}
