//! `enskog dsmc`: direct simulation Monte Carlo of the homogeneous kinetic equation (the scene's `[dsmc]`
//! table, or its defaults) next to the first-Sonine and Maxwellian theory of `steady::solve` and the
//! Appendix cooling rates at the measured state.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use clap::Args;
use enskog::Error;
use enskog::dsmc::checkpoint::Checkpoint;
use enskog::dsmc::{self, Report, Spec};
use enskog::model::Model;
use enskog::moments::closed;
use enskog::run::{Hooks, Slot};
use enskog::scene::Scene;
use enskog::stats::Estimate;
use enskog::steady::{self, Approximation, SteadyState};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

#[derive(Debug, Args)]
pub struct DsmcArgs {
    /// Scene file (TOML); its `[dsmc]` table is optional (defaults: docs/dsmc.md).
    pub scene: PathBuf,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write the scaled speed distributions (CSV, SVG, PNG; log scale) and the time series (CSV) to DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Where Ctrl-C saves the run's state (every replica, bit-exact; default: the scene path with the extension
    /// `dsmc-ckpt`), to continue with --resume.
    #[arg(long, value_name = "FILE")]
    pub checkpoint: Option<PathBuf>,
    /// Continue the run saved in FILE (same scene): the result is that of an uninterrupted run, bit for bit.
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
}

/// Set by Ctrl-C: every replica stops after its current sample, the state is saved and what was sampled is
/// reported.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// The theory columns and the Appendix cooling rates at the measured state.
struct Theory {
    sonine: Option<SteadyState>,
    maxwellian: Option<SteadyState>,
    /// zeta_i* of the Appendix (eq. 31) at the measured chi_1, lambda_1, lambda_2.
    zeta_at_measured: [f64; 2],
    /// zeta_i0: the Maxwellian part (lambda = 0) at the measured chi_1.
    zeta0_at_measured: [f64; 2],
    /// The model with the bath the run approximates (xi_b^2 <w^2> for a kick).
    model: Model,
    /// The first-Sonine transient (Figs. 1-2) from the DSMC start (T(0) = initial_temperature, chi1 = 1,
    /// lambda = 0) at the DSMC sample times; driven scenes only.
    path: Option<Vec<TheoryPoint>>,
}

/// One point of the theory path: (t/t0, T, chi1, lambda1, lambda2).
#[derive(Debug, Clone, Copy)]
struct TheoryPoint {
    temperature: f64,
    chi1: f64,
    lambda: [f64; 2],
}

#[cfg(feature = "ode")]
fn theory_path(model: &Model, spec: &Spec, report: &Report) -> Option<Vec<TheoryPoint>> {
    use enskog::transient::{self, Initial, Options};
    model.bath?;
    let times: Vec<f64> = report.series.iter().map(|p| p.time).collect();
    let initial = Initial { temperature: spec.initial_temperature, chi1: 1.0, lambda: [0.0; 2] };
    let path = transient::run(model, &initial, &times, &Options::default()).ok()?;
    Some(
        path.samples
            .iter()
            .map(|s| TheoryPoint { temperature: s.temperature, chi1: s.chi1, lambda: [s.lambda1, s.lambda2] })
            .collect(),
    )
}

#[cfg(not(feature = "ode"))]
fn theory_path(_: &Model, _: &Spec, _: &Report) -> Option<Vec<TheoryPoint>> {
    None
}

pub fn run(args: &DsmcArgs) -> enskog::Result<()> {
    let scene = Scene::from_path(&args.scene)?;
    let spec = scene.dsmc_spec()?;
    let mut model = scene.to_model()?;
    model.bath = spec.fokker_planck_bath();
    let total = spec.total_samples() * spec.replicas as u64;
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} samples, eta {eta}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::SeqCst));
    let progress = |k: u64| bar.set_position(k);
    let interrupted = || INTERRUPTED.load(Ordering::SeqCst);
    let slots = match &args.resume {
        Some(file) => Checkpoint::load(file)?.into_slots(&spec)?,
        None => dsmc::start(&spec)?,
    };
    let finished: u64 = slots
        .iter()
        .map(|s| match s {
            Slot::Done(o) => o.records.len() as u64,
            Slot::Stopped(e) => enskog::run::Replica::work_done(e),
        })
        .sum();
    let progress = |k: u64| progress(k + finished);
    let hooks = Hooks { progress: &progress, interrupted: &interrupted, observe: &|_, _| Ok(()) };
    let started = Instant::now();
    let slots = dsmc::run_slots(&spec, slots, &hooks)?;
    let saved = if slots.iter().any(|s| matches!(s, Slot::Stopped(_))) {
        let path = args.checkpoint.clone().unwrap_or_else(|| args.scene.with_extension("dsmc-ckpt"));
        Checkpoint::from_slots(&spec, &slots).save(&path)?;
        Some(path)
    } else {
        None
    };
    let (report, stopped) = dsmc::summarise_slots(&spec, slots)?;
    let wall = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    if let Some(path) = saved {
        eprintln!(
            "interrupted: reporting the {} steady samples per replica taken so far; state saved in `{}`: continue \
             with --resume {}",
            report.steady_samples_per_replica,
            path.display(),
            path.display()
        );
    }
    let theory = theory(&model, &spec, &report);
    if let Some(dir) = &args.plot {
        write_files(dir, &spec, &report, &theory)?;
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&json(args, &spec, &report, &theory, wall, stopped)).expect("plain JSON")
        );
    } else {
        print_table(args, &spec, &report, &theory, wall);
    }
    Ok(())
}

fn theory(model: &Model, spec: &Spec, report: &Report) -> Theory {
    let p = model.collision_parameters();
    let chi1 = report.chi1.value;
    let lambda = [report.lambda[0].value, report.lambda[1].value];
    let c = closed::at_chi1(&p, chi1);
    Theory {
        sonine: steady::solve(model, Approximation::Sonine).ok(),
        maxwellian: steady::solve(model, Approximation::Maxwellian).ok(),
        zeta_at_measured: [c.zeta(0, lambda), c.zeta(1, lambda)],
        zeta0_at_measured: [c.zeta(0, [0.0; 2]), c.zeta(1, [0.0; 2])],
        model: model.clone(),
        path: theory_path(model, spec, report),
    }
}

fn json(args: &DsmcArgs, spec: &Spec, r: &Report, th: &Theory, wall: f64, stopped: bool) -> serde_json::Value {
    let state = |s: &Option<SteadyState>| {
        s.as_ref().map(|s| {
            serde_json::json!({
                "temperature_ratio": s.temperature_ratio,
                "chi1": s.chi[0],
                "lambda1": s.lambda[0],
                "lambda2": s.lambda[1],
                "temperature": s.temperature,
                "xi_star": s.xi_star,
                "zeta1": s.zeta[0],
                "zeta2": s.zeta[1],
                "cooling_rate": s.cooling_rate,
            })
        })
    };
    let xi_star = |t: f64| th.model.bath.map(|b| b.xi_star(&th.model.mixture, t));
    let head = serde_json::json!({
        "scene": args.scene.display().to_string(),
        "method": "dsmc",
        "interrupted": stopped,
        "dimension": spec.dimension,
        "particles": spec.particles(),
        "counts": spec.counts,
        "simulated_mole_fraction": spec.mole_fraction(),
        "bath_step": spec.bath_step,
        "dt_t0": spec.dt * dsmc::T0_PER_CODE_TIME,
        "sample_every_t0": spec.sample_time() * dsmc::T0_PER_CODE_TIME,
        "replicas": r.replicas,
        "error_method": r.error_method,
        "blocks_per_replica": r.blocks_per_replica,
        "confidence": "one standard error",
        "steady_samples_per_replica": r.steady_samples_per_replica,
        "autocorrelation_samples": r.autocorrelation_samples,
    });
    let values = serde_json::json!({
        "temperature_ratio": r.temperature_ratio.value,
        "temperature_ratio_err": r.temperature_ratio.err,
        "chi1": r.chi1.value,
        "chi1_err": r.chi1.err,
        "lambda1": r.lambda[0].value,
        "lambda1_err": r.lambda[0].err,
        "lambda2": r.lambda[1].value,
        "lambda2_err": r.lambda[1].err,
        "temperature": r.temperature.value,
        "temperature_err": r.temperature.err,
        "partial_temperatures": [r.partial_temperatures[0].value, r.partial_temperatures[1].value],
        "partial_temperatures_err": [r.partial_temperatures[0].err, r.partial_temperatures[1].err],
        "sixth_cumulant1": r.sixth_cumulant[0].value,
        "sixth_cumulant1_err": r.sixth_cumulant[0].err,
        "sixth_cumulant2": r.sixth_cumulant[1].value,
        "sixth_cumulant2_err": r.sixth_cumulant[1].err,
        "zeta1": r.zeta[0].value,
        "zeta1_err": r.zeta[0].err,
        "zeta2": r.zeta[1].value,
        "zeta2_err": r.zeta[1].err,
        "cooling_rate": r.cooling_rate.value,
        "cooling_rate_err": r.cooling_rate.err,
    });
    let rest = serde_json::json!({
        "appendix_zeta_at_measured_state": th.zeta_at_measured,
        "appendix_zeta0_at_measured_chi1": th.zeta0_at_measured,
        "xi_star": xi_star(r.temperature.value),
        "collision_rate_per_particle_per_t0": r.collision_rate.value,
        "collision_rate_err": r.collision_rate.err,
        "kick_phases": r.kick_phases.as_ref().map(enskog::observe::KickPhaseRows::from),
        "replica_errors": r.replica_errors,
        "collisions": r.collisions,
        "candidates": r.candidates,
        "collisions_per_second": r.collisions as f64 / wall,
        "wall_seconds": wall,
        "series": r.series.iter().enumerate().map(|(k, p)| serde_json::json!({
            "theory_sonine": th.path.as_ref().and_then(|v| v.get(k)).map(|q| serde_json::json!({
                "temperature": q.temperature, "chi1": q.chi1, "lambda1": q.lambda[0], "lambda2": q.lambda[1],
            })),
            "t": p.time,
            "temperature": p.temperature.value,
            "temperature_err": p.temperature.err,
            "chi1": p.chi1.value,
            "chi1_err": p.chi1.err,
            "lambda1": p.lambda[0].value,
            "lambda1_err": p.lambda[0].err,
            "lambda2": p.lambda[1].value,
            "lambda2_err": p.lambda[1].err,
            "xi_star": xi_star(p.temperature.value),
        })).collect::<Vec<_>>(),
        "theory": {
            "sonine": state(&th.sonine),
            "maxwellian": state(&th.maxwellian),
            "effective_xi_b2": th.model.bath.map(|b| b.xi_b2),
        },
    });
    let mut all = serde_json::Map::new();
    for part in [head, values, rest] {
        if let serde_json::Value::Object(m) = part {
            all.extend(m);
        }
    }
    serde_json::Value::Object(all)
}

/// One table row: name, DSMC estimate, theory column.
type Row<'a> = (&'a str, &'a Estimate, &'a dyn Fn(&SteadyState) -> Option<f64>);

fn print_table(args: &DsmcArgs, spec: &Spec, r: &Report, th: &Theory, wall: f64) {
    let pm = |e: &Estimate| format!("{:.6} ± {:.6}", e.value, e.err);
    let col = |s: &Option<SteadyState>, f: &dyn Fn(&SteadyState) -> Option<f64>| {
        s.as_ref().and_then(f).map_or("-".to_string(), |v| format!("{v:.6}"))
    };
    println!(
        "enskog dsmc: {} replica(s) of N = {} ({} + {}), d = {}",
        r.replicas,
        spec.particles(),
        spec.counts[0],
        spec.counts[1],
        spec.dimension
    );
    println!("scene: {}", args.scene.display());
    println!(
        "  bath step {:?}, dt = {:.4} t0, {} steady samples per replica every {:.4} t0",
        spec.bath_step,
        spec.dt * dsmc::T0_PER_CODE_TIME,
        r.steady_samples_per_replica,
        spec.sample_time() * dsmc::T0_PER_CODE_TIME
    );
    println!(
        "  error bars: one standard error over {} blocks x {} replicas; autocorrelation time {:.1} / {:.1} / {:.1} samples",
        r.blocks_per_replica,
        r.replicas,
        r.autocorrelation_samples[0],
        r.autocorrelation_samples[1],
        r.autocorrelation_samples[2]
    );
    println!();
    println!("                 DSMC                        Sonine        Maxwellian");
    let rows: [Row; 6] = [
        ("T1/T2", &r.temperature_ratio, &|s| Some(s.temperature_ratio)),
        ("chi1", &r.chi1, &|s| Some(s.chi[0])),
        ("lambda1", &r.lambda[0], &|s| Some(s.lambda[0])),
        ("lambda2", &r.lambda[1], &|s| Some(s.lambda[1])),
        ("T / T0", &r.temperature, &|s| s.temperature),
        ("zeta*", &r.cooling_rate, &|s| Some(s.cooling_rate)),
    ];
    for (name, e, f) in rows {
        println!("  {name:<15}{:<28}{:<14}{}", pm(e), col(&th.sonine, f), col(&th.maxwellian, f));
    }
    println!();
    println!("  sixth cumulants a3 (first Sonine: 0)   {}   {}", pm(&r.sixth_cumulant[0]), pm(&r.sixth_cumulant[1]));
    for s in 0..2 {
        println!(
            "  zeta{}* from collisions {}   Appendix at measured state {:.6} (Maxwellian part {:.6})",
            s + 1,
            pm(&r.zeta[s]),
            th.zeta_at_measured[s],
            th.zeta0_at_measured[s]
        );
    }
    if let Some(path) = &th.path {
        // Largest deviation along the transient, in DSMC standard errors of the replica mean.
        let worst = |f: &dyn Fn(usize) -> (f64, f64, f64)| {
            (0..path.len().min(r.series.len())).map(f).fold((0.0f64, 0.0f64), |(d, z), (v, e, t)| {
                (d.max((v - t).abs()), if e > 0.0 && e.is_finite() { z.max((v - t).abs() / e) } else { z })
            })
        };
        let (dt, zt) = worst(&|k| (r.series[k].temperature.value, r.series[k].temperature.err, path[k].temperature));
        let (dc, zc) = worst(&|k| (r.series[k].chi1.value, r.series[k].chi1.err, path[k].chi1));
        println!(
            "  transient from chi1 = 1, lambda = 0 (first-Sonine ODE): max |dT| = {dt:.5} ({zt:.1} s.e.), max |d chi1| = {dc:.5} ({zc:.1} s.e.)"
        );
    }
    println!("  collisions per particle per t0  {}", pm(&r.collision_rate));
    println!(
        "  collisions {} ({} candidates; {:.3e} per second of wall time, {:.1} s)",
        r.collisions,
        r.candidates,
        r.collisions as f64 / wall,
        wall
    );
}

fn write_files(dir: &Path, spec: &Spec, r: &Report, th: &Theory) -> enskog::Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Io { path: dir.display().to_string(), source })?;
    let d = spec.dimension;
    let lambda_theory = th.sonine.as_ref().map(|s| s.lambda);
    let mut csv = String::from(
        "x,p1,p1_err,p2,p2_err,maxwellian,sonine1_measured_lambda,sonine2_measured_lambda,sonine1_theory,sonine2_theory\n",
    );
    for (b, &x) in r.speed.x.iter().enumerate() {
        let th_s = |s: usize| lambda_theory.map_or(f64::NAN, |l| dsmc::observables::sonine_speed_density(d, l[s], x));
        csv.push_str(&format!(
            "{x},{},{},{},{},{},{},{},{},{}\n",
            r.speed.density[0][b].value,
            r.speed.density[0][b].err,
            r.speed.density[1][b].value,
            r.speed.density[1][b].err,
            r.speed.maxwellian[b],
            r.speed.sonine[0][b],
            r.speed.sonine[1][b],
            th_s(0),
            th_s(1)
        ));
    }
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|source| Error::Io { path: p.display().to_string(), source })
    };
    write("dsmc-speed.csv", &csv)?;
    let mut series = String::from(
        "t,temperature,temperature_err,chi1,chi1_err,lambda1,lambda1_err,lambda2,lambda2_err,theory_temperature,theory_chi1,theory_lambda1,theory_lambda2\n",
    );
    for (k, p) in r.series.iter().enumerate() {
        let q = th.path.as_ref().and_then(|v| v.get(k));
        let f = |g: &dyn Fn(&TheoryPoint) -> f64| q.map_or(f64::NAN, g);
        series.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            p.time,
            p.temperature.value,
            p.temperature.err,
            p.chi1.value,
            p.chi1.err,
            p.lambda[0].value,
            p.lambda[0].err,
            p.lambda[1].value,
            p.lambda[1].err,
            f(&|q| q.temperature),
            f(&|q| q.chi1),
            f(&|q| q.lambda[0]),
            f(&|q| q.lambda[1])
        ));
    }
    write("dsmc-series.csv", &series)?;
    chart(dir, r)
}

#[cfg(feature = "plot")]
fn chart(dir: &Path, r: &Report) -> enskog::Result<()> {
    use enskog::plot::{Chart, Series, Style, write_chart};
    // Up to one bin beyond the fastest sampled particle (the theory curves would run on to 7).
    let last = (0..r.speed.x.len())
        .filter(|&b| r.speed.density.iter().any(|d| d[b].value > 0.0))
        .max()
        .map_or(r.speed.x.len(), |b| (b + 2).min(r.speed.x.len()));
    let pts = |v: &[f64]| r.speed.x[..last].iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
    let mut series = Vec::new();
    for s in 0..2 {
        let p: Vec<f64> = r.speed.density[s].iter().map(|e| e.value).collect();
        series.push(Series { label: format!("DSMC species {}", s + 1), points: pts(&p), style: Style::Points });
        series.push(Series {
            label: format!("first Sonine, species {} (measured lambda)", s + 1),
            points: pts(&r.speed.sonine[s]),
            style: Style::Dashed,
        });
    }
    series.push(Series { label: "Maxwellian".into(), points: pts(&r.speed.maxwellian), style: Style::Line });
    let chart = Chart {
        title: "Scaled speed distribution".into(),
        x_label: "x = |v| (m_i / 2 T_i)^(1/2)".into(),
        y_label: "P(x)".into(),
        log_x: false,
        log_y: true,
        series,
    };
    write_chart(&chart, &dir.join("dsmc-speed")).map(|_| ())
}

#[cfg(not(feature = "plot"))]
fn chart(_: &Path, _: &Report) -> enskog::Result<()> {
    Ok(())
}
