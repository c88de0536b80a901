//! `enskog md`: event-driven MD of the scene's `[md]` table next to the Enskog theory of `steady::solve`.

use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use clap::Args;
use enskog::Error;
use enskog::edmd::checkpoint::Checkpoint;
use enskog::edmd::report::{MdSummary, table};
use enskog::edmd::{self, Control};
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

#[derive(Debug, Args)]
pub struct MdArgs {
    /// Scene file (TOML) with an `[md]` table.
    pub scene: PathBuf,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write a checkpoint to FILE periodically (and at the end), to continue later with --resume. Without it,
    /// Ctrl-C still saves the run, to SCENE with the extension `.ckpt`.
    #[arg(long, value_name = "FILE")]
    pub checkpoint: Option<PathBuf>,
    /// Seconds of wall time between checkpoints.
    #[arg(long, default_value_t = 60.0)]
    pub checkpoint_interval: f64,
    /// Continue the run saved in FILE (same scene); the trajectory continues bit for bit.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Stop once this many windows (kicks; summed over all replicas, which run in parallel) are done: every
    /// replica stops at its next segment boundary and the checkpoint holds them all (needs --checkpoint); for
    /// runs split into several jobs. The resumed run gives the same numbers wherever each replica stopped.
    #[arg(long, value_name = "WINDOWS", requires = "checkpoint")]
    pub stop_after: Option<u64>,
}

/// Set by Ctrl-C; the run stops at its next sample and saves a checkpoint.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

pub fn run(args: &MdArgs) -> enskog::Result<()> {
    let scene = Scene::from_path(&args.scene)?;
    let md = scene.md.clone().ok_or_else(|| {
        Error::field("md", format!("table `[md]` is missing in `{}`: `enskog md` needs it", args.scene.display()))
    })?;
    let model = super::model_of(&scene)?;
    let spec = md.to_run(&model)?;
    let theory = steady::solve(&spec.theory, Approximation::Sonine)?;
    let resume = match &args.resume {
        Some(p) => Some(Checkpoint::load(p, &spec)?),
        None => None,
    };
    let total = spec.plan.total_windows * spec.replicas as u64;
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} windows, eta {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let interval = Duration::from_secs_f64(args.checkpoint_interval.max(0.0));
    let last = Mutex::new(Instant::now());
    let due = || {
        let mut l = last.lock().expect("no panic while holding the lock");
        if l.elapsed() >= interval {
            *l = Instant::now();
            true
        } else {
            false
        }
    };
    // Ctrl-C stops every replica at its next segment and saves; without --checkpoint the state goes to
    // SCENE.ckpt.
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let explicit = args.checkpoint.is_some();
    let checkpoint_path = args.checkpoint.clone().unwrap_or_else(|| args.scene.with_extension("ckpt"));
    let done = AtomicU64::new(0);
    let stop_after = args.stop_after;
    let progress = |w: u64| {
        done.store(w, Ordering::Relaxed);
        bar.set_position(w);
    };
    let interrupted =
        || INTERRUPTED.load(Ordering::SeqCst) || stop_after.is_some_and(|s| done.load(Ordering::Relaxed) >= s);
    let control = Control {
        progress: &progress,
        interrupted: &interrupted,
        checkpoint_due: &due,
        checkpoint: Some(&checkpoint_path),
        periodic: explicit,
    };
    let started = Instant::now();
    let outcome = edmd::run(&spec, resume, &control)?;
    bar.finish_and_clear();
    let file = checkpoint_path.display();
    let Some(report) = outcome else {
        if INTERRUPTED.load(Ordering::SeqCst) {
            return Err(Error::Unsupported(format!(
                "interrupted: the run is saved in `{file}`; continue it with `enskog md {} --resume {file}`",
                args.scene.display()
            )));
        }
        eprintln!(
            "stopped after {} windows; checkpoint in `{file}`: continue with --resume {file}",
            done.load(Ordering::Relaxed)
        );
        return Ok(());
    };
    if !explicit {
        // Nothing was interrupted: the automatic checkpoint is not needed.
        let _ = std::fs::remove_file(&checkpoint_path);
    }
    let wall = started.elapsed().as_secs_f64();
    let name = args.scene.display().to_string();
    if args.json {
        let summary = MdSummary::new(&name, &spec, &report, &theory, wall);
        println!("{}", serde_json::to_string_pretty(&summary).expect("plain JSON"));
    } else {
        print!("{}", table(&name, &spec, &report, &theory, wall));
    }
    Ok(())
}
