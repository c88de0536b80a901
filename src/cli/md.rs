//! `enskog md`: event-driven MD of the scene's `[md]` table next to the Enskog theory of `steady::solve`.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use clap::Args;
use enskog::Error;
use enskog::edmd::checkpoint::{Checkpoint, run_resumable};
use enskog::edmd::kick::effective_xi_b2;
use enskog::edmd::observables::Plan;
use enskog::edmd::{Config, Estimate};
use enskog::model::Model;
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
    /// Stop at the first sample after this many windows (kicks; counted over all replicas from the start),
    /// writing the checkpoint (needs --checkpoint): for runs split into several jobs.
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
    let model = scene.to_model()?;
    let config = Config::from_scene(&model, &md)?;
    let plan = Plan::from_record(&md, &config)?;
    // The theory for the bath the simulation really applies: eq. (10) sees xi_b^2 times the variance of w.
    let mut effective = model.clone();
    if let Some(b) = effective.bath.as_mut() {
        b.xi_b2 = effective_xi_b2(b, md.noise);
    }
    let theory = steady::solve(&effective, Approximation::Sonine)?;
    let resume = match &args.resume {
        Some(p) => Some(Checkpoint::load(p, &config)?),
        None => None,
    };
    let total = plan.total_windows * md.replicas as u64;
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} windows, eta {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let interval = Duration::from_secs_f64(args.checkpoint_interval.max(0.0));
    let mut last = Instant::now();
    let mut due = || {
        if last.elapsed() >= interval {
            last = Instant::now();
            true
        } else {
            false
        }
    };
    // Ctrl-C stops at the next sample and saves; without --checkpoint the state goes to SCENE.ckpt.
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let explicit = args.checkpoint.is_some();
    let checkpoint_path = args.checkpoint.clone().unwrap_or_else(|| args.scene.with_extension("ckpt"));
    let mut due_if_asked = || explicit && due();
    let started = Instant::now();
    let outcome = run_resumable(
        &config,
        &md,
        resume,
        Some(&checkpoint_path),
        args.stop_after,
        &mut due_if_asked,
        &|| INTERRUPTED.load(Ordering::SeqCst),
        &mut |w| bar.set_position(w),
    )?;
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
            args.stop_after.unwrap_or(0)
        );
        return Ok(());
    };
    if !explicit {
        // Nothing was interrupted: the automatic checkpoint is not needed.
        let _ = std::fs::remove_file(&checkpoint_path);
    }
    let wall = started.elapsed().as_secs_f64();
    let xi_star = |t: f64| effective.bath.map(|b| b.xi_star(&effective.mixture, t));
    if args.json {
        let e = |x: &Estimate| (x.mean, x.err);
        let value = serde_json::json!({
            "scene": args.scene.display().to_string(),
            "particles": config.particles(),
            "box_length": config.box_length,
            "replicas": report.replicas,
            "error_method": report.error_method,
            "confidence": "95% Student-t half-width",
            "temperature_ratio": e(&report.temperature_ratio).0,
            "temperature_ratio_err": e(&report.temperature_ratio).1,
            "chi1": report.chi1.mean,
            "chi1_err": report.chi1.err,
            "lambda1": report.lambda[0].mean,
            "lambda1_err": report.lambda[0].err,
            "lambda2": report.lambda[1].mean,
            "lambda2_err": report.lambda[1].err,
            "temperature": report.temperature.mean,
            "temperature_err": report.temperature.err,
            "partial_temperatures": report.partial_temperatures.iter().map(|x| x.mean).collect::<Vec<_>>(),
            "partial_temperatures_err": report.partial_temperatures.iter().map(|x| x.err).collect::<Vec<_>>(),
            "xi_star": xi_star(report.temperature.mean),
            "collision_rate_per_particle_per_t0": report.collision_rate.mean,
            "collision_rate_err": report.collision_rate.err,
            "compressibility": report.compressibility.mean,
            "compressibility_err": report.compressibility.err,
            "collisions": report.collisions,
            "collisions_per_second": report.collisions as f64 / wall,
            "tc_events": report.tc_events,
            "wall_seconds": wall,
            "steady_samples_per_replica": report.steady_samples,
            "series": report.series.iter().map(|p| serde_json::json!({
                "t": p.time, "temperature": p.temperature, "chi1": p.chi1, "lambda": p.lambda,
                "xi_star": xi_star(p.temperature),
            })).collect::<Vec<_>>(),
            "theory": {
                "approximation": theory.approximation,
                "temperature_ratio": theory.temperature_ratio,
                "chi1": theory.chi[0],
                "lambda1": theory.lambda[0],
                "lambda2": theory.lambda[1],
                "temperature": theory.temperature,
                "xi_star": theory.xi_star,
                "effective_xi_b2": effective.bath.map(|b| b.xi_b2),
            },
        });
        println!("{}", serde_json::to_string_pretty(&value).expect("plain JSON"));
        return Ok(());
    }
    print_table(args, &model, &config, &report, &theory, wall, &md);
    Ok(())
}

fn print_table(
    args: &MdArgs,
    model: &Model,
    config: &Config,
    r: &enskog::edmd::MdReport,
    th: &steady::SteadyState,
    wall: f64,
    md: &enskog::scene::MdRecord,
) {
    let pm = |e: &Estimate| format!("{:.6} ± {:.6}", e.mean, e.err);
    println!(
        "enskog md: event-driven MD, {} replica(s) of N = {} ({:?} + {:?})",
        r.replicas,
        config.particles(),
        config.counts[0],
        config.counts[1]
    );
    println!("scene: {}", args.scene.display());
    println!(
        "  d = {}, phi = {}, L = {:.6}, dt = {} t0, noise = {:?}, equilibration {} t0, sampled {} t0",
        config.dimension,
        model.mixture.volume_fraction,
        config.box_length,
        md.dt,
        md.noise,
        md.equilibration,
        md.duration
    );
    println!("  error bars: 95 % Student-t over {} ({} values)", r.error_method, r.temperature_ratio.n);
    println!();
    println!("                 MD                          Enskog (Sonine)");
    println!("  T1/T2          {:<28}{:.6}", pm(&r.temperature_ratio), th.temperature_ratio);
    println!("  chi1           {:<28}{:.6}", pm(&r.chi1), th.chi[0]);
    println!("  lambda1        {:<28}{:.6}", pm(&r.lambda[0]), th.lambda[0]);
    println!("  lambda2        {:<28}{:.6}", pm(&r.lambda[1]), th.lambda[1]);
    println!("  T / T0         {:<28}{}", pm(&r.temperature), th.temperature.map_or("-".into(), |t| format!("{t:.6}")));
    println!();
    println!("  p/(nT)         {}", pm(&r.compressibility));
    println!("  collisions per particle per t0  {}", pm(&r.collision_rate));
    println!(
        "  collisions {} ({:.3e} per second of wall time, {:.1} s); TC guard acted {} times",
        r.collisions,
        r.collisions as f64 / wall,
        wall,
        r.tc_events
    );
}
