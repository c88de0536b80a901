//! Long runs (MD, DSMC) without the GIL and with Ctrl-C: the run goes to a worker thread and polls a stop flag
//! through the library's interrupt hook; the calling thread, with the GIL released, wakes every
//! [`POLL`] to let Python run its signal handlers (`check_signals`, which takes the GIL for a moment). When a
//! handler raises (KeyboardInterrupt for Ctrl-C), the flag stops every replica at its next segment boundary,
//! the worker is joined and the exception is raised in the caller.
//!
//! Python runs signal handlers only in the main thread: called from another thread, a run cannot be stopped by
//! Ctrl-C (it still releases the GIL).

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use pyo3::prelude::*;

/// How often the waiting thread lets Python handle signals.
const POLL: Duration = Duration::from_millis(25);

/// Run `job` on a worker thread with the GIL released; `job` must poll the flag it is given and stop soon
/// after it turns true. A pending Python exception from a signal handler wins over the job's result.
pub fn run<T, F>(py: Python<'_>, job: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&AtomicBool) -> T + Send,
{
    let stop = AtomicBool::new(false);
    let (outcome, raised) = py.detach(|| {
        std::thread::scope(|s| {
            let waiting = std::thread::current();
            let stop = &stop;
            let worker = s.spawn(move || {
                let value = job(stop);
                waiting.unpark();
                value
            });
            let mut raised: Option<PyErr> = None;
            while !worker.is_finished() {
                std::thread::park_timeout(POLL);
                if raised.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    stop.store(true, Ordering::SeqCst);
                    raised = Some(e);
                }
            }
            (worker.join(), raised)
        })
    });
    match (outcome, raised) {
        (_, Some(e)) => Err(e),
        (Ok(value), None) => Ok(value),
        (Err(panic), None) => std::panic::resume_unwind(panic),
    }
}
