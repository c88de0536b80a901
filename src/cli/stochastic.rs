//! What `enskog md` and `enskog dsmc` share: the checkpoint, resume and stop flags, the progress bar, Ctrl-C,
//! and the `run::Control` built from them.

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use clap::Args;
use enskog::run::Control;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Checkpoint, resume and stop flags of a stochastic run.
#[derive(Debug, Clone, Args)]
pub struct RunFlags {
    /// Write a checkpoint to FILE periodically (and at the end), to continue later with --resume. Without it,
    /// Ctrl-C still saves the run, to SCENE with the method's checkpoint extension.
    #[arg(long, value_name = "FILE")]
    pub checkpoint: Option<PathBuf>,
    /// Seconds of wall time between periodic checkpoints.
    #[arg(long, default_value_t = 60.0)]
    pub checkpoint_interval: f64,
    /// Continue the run saved in FILE (same scene): the result is that of an uninterrupted run, bit for bit.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Stop once this many work units (MD windows or DSMC samples, summed over all replicas, which run in
    /// parallel) are done: every replica stops at its next segment boundary and the checkpoint holds them all
    /// (needs --checkpoint); for runs split into several jobs. The resumed run gives the same numbers wherever
    /// each replica stopped.
    #[arg(long, value_name = "UNITS", requires = "checkpoint")]
    pub stop_after: Option<u64>,
}

/// Set by Ctrl-C: every replica stops at its next segment boundary and the run is saved.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Whether Ctrl-C stopped the run.
pub fn ctrl_c() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// The watch of one run: progress bar, Ctrl-C, the periodic-checkpoint clock and the stop request.
pub struct Watch {
    bar: ProgressBar,
    interval: Duration,
    last: Mutex<Instant>,
    done: AtomicU64,
    base: u64,
    stop_after: Option<u64>,
    pub checkpoint: PathBuf,
    explicit: bool,
}

impl Watch {
    /// A watch for `total` work units named `unit`, of which `base` were done before this run started (the
    /// finished replicas of a resumed run). `default_checkpoint` is where Ctrl-C saves without --checkpoint.
    pub fn new(flags: &RunFlags, total: u64, base: u64, unit: &str, default_checkpoint: PathBuf) -> Watch {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template(&format!(
                "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit}, eta {{eta}}"
            ))
            .expect("valid template")
            .progress_chars("=> "),
        );
        bar.set_position(base);
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
        Watch {
            bar,
            interval: Duration::from_secs_f64(flags.checkpoint_interval.max(0.0)),
            last: Mutex::new(Instant::now()),
            done: AtomicU64::new(base),
            base,
            stop_after: flags.stop_after,
            checkpoint: flags.checkpoint.clone().unwrap_or(default_checkpoint),
            explicit: flags.checkpoint.is_some(),
        }
    }

    fn progress(&self, w: u64) {
        self.done.store(self.base + w, Ordering::Relaxed);
        self.bar.set_position(self.base + w);
    }

    /// Whether the run was asked to stop (Ctrl-C or --stop-after).
    pub fn interrupted(&self) -> bool {
        ctrl_c() || self.stop_after.is_some_and(|s| self.done.load(Ordering::Relaxed) >= s)
    }

    fn due(&self) -> bool {
        let mut l = self.last.lock().expect("no panic while holding the lock");
        if l.elapsed() >= self.interval {
            *l = Instant::now();
            true
        } else {
            false
        }
    }

    /// Run `f` under the control of this watch; the bar is cleared afterwards.
    pub fn control<T>(&self, f: impl FnOnce(&Control<'_>) -> T) -> T {
        let progress = |w: u64| self.progress(w);
        let interrupted = || self.interrupted();
        let due = || self.due();
        let control = Control {
            progress: &progress,
            interrupted: &interrupted,
            checkpoint_due: &due,
            checkpoint: Some(&self.checkpoint),
            periodic: self.explicit,
        };
        let out = f(&control);
        self.bar.finish_and_clear();
        out
    }

    /// Work units done so far.
    pub fn done(&self) -> u64 {
        self.done.load(Ordering::Relaxed)
    }

    /// After a complete run: the automatic Ctrl-C checkpoint (no --checkpoint) is not needed any more.
    pub fn finished(&self) {
        if !self.explicit {
            let _ = std::fs::remove_file(&self.checkpoint);
        }
    }

    /// The message of a stopped run, naming the checkpoint and how to continue.
    pub fn stopped_message(&self, command: &str, scene: &Path, unit: &str) -> String {
        let file = self.checkpoint.display();
        if ctrl_c() {
            format!(
                "interrupted: the run is saved in `{file}`; continue it with `enskog {command} {} --resume {file}`",
                scene.display()
            )
        } else {
            format!("stopped after {} {unit}; checkpoint in `{file}`: continue with --resume {file}", self.done())
        }
    }
}
