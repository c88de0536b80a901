//! Report: the 1-sigma error of T1/T2, lambda_1 and lambda_2 of `enskog dsmc` at the Fig. 1 state against the
//! CPU seconds it took, for the exact-in-time engine with the exact bath (`bath_step = "exact"`, no `dt`) and
//! with the kick (`bath_step = "kick"`, dt = 0.05 t0), and the earlier split engine for comparison
//! (`bath_step = "split"`, dt = 0.05 t0), on one thread (a one-thread rayon pool, the path
//! `dsmc::run` takes for the CLI), at run lengths doubling from `--start` t0. For each engine it fits the
//! log-log slope of error against CPU time (-1/2 for a Monte Carlo error) and gives the 1/sqrt(t) line
//! through the longest run, and the CPU seconds that line predicts for the targets (3e-4 on T1/T2,
//! 5e-4 on lambda_i). Writes `docs/error-vs-runtime-dsmc.md` and `docs/error-vs-runtime-dsmc.csv`, and with
//! the `plot` feature the log-log charts `docs/figures/dsmc/error-vs-runtime{,-lambda1,-lambda2}.{svg,png}`
//! (the runs of each engine and their 1/sqrt(t) lines, the target as a horizontal line).
//!
//! Run: `cargo run --release --bin dsmc_error_vs_runtime [--quick]` (`--quick`: three lengths from 25 t0).
//! CPU time is the process's user + system time from /proc/self/stat (10 ms ticks), so a shared machine's
//! waiting does not count; its load still inflates it (cache and core sharing): the report records `uptime`.

use std::fmt::Write as _;

use enskog::dsmc;
use enskog::scene::{BathStepKind, DsmcRecord, Scene};

/// CPU seconds (user + system) of this process so far, from /proc/self/stat; `None` off Linux.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_default()
}

struct Point {
    engine: &'static str,
    duration: f64,
    cpu: f64,
    collisions: u64,
    err: [f64; 3],
    value: [f64; 3],
    load: String,
}

/// The constant K of the 1/sqrt(t) line err = K / cpu^{1/2} for quantity q: the geometric mean of
/// err sqrt(cpu) over the runs of at least 4 `start` t0 (shorter runs carry the fixed equilibration cost).
fn line_constant(pts: &[&Point], q: usize, start: f64) -> f64 {
    let long: Vec<f64> =
        pts.iter().filter(|p| p.duration >= 4.0 * start).map(|p| (p.err[q] * p.cpu.sqrt()).ln()).collect();
    let all: Vec<f64> = pts.iter().map(|p| (p.err[q] * p.cpu.sqrt()).ln()).collect();
    let use_ = if long.is_empty() { &all } else { &long };
    (use_.iter().sum::<f64>() / use_.len() as f64).exp()
}

/// Least-squares slope of log y against log x.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    sxy / sxx
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (start, lengths) = if quick { (25.0, 3) } else { (50.0, 6) };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a one-thread pool");
    let mut points = Vec::new();
    for k in 0..lengths {
        for (engine, step, dt) in [
            ("exact", BathStepKind::Exact, None),
            ("kick", BathStepKind::Kick, Some(0.05)),
            ("split", BathStepKind::Split, Some(0.05)),
        ] {
            let duration = start * 2f64.powi(k);
            let mut scene = Scene::default_scene();
            let defaults = DsmcRecord::default();
            scene.dsmc = Some(DsmcRecord {
                bath_step: step,
                dt: dt.unwrap_or(defaults.dt),
                duration,
                sample_every: 0.5,
                replicas: 2,
                seed: 2300 + k as u64,
                ..defaults
            });
            let spec = scene.dsmc_spec().expect("the Fig. 1 scene is valid");
            let load = load();
            let before = cpu_seconds().unwrap_or(f64::NAN);
            let r = pool.install(|| dsmc::run(&spec)).expect("the run succeeds");
            let cpu = cpu_seconds().unwrap_or(f64::NAN) - before;
            eprintln!("{engine} {duration} t0: {cpu:.2} CPU-s, T1/T2 ± {:.2e}", r.temperature_ratio.err);
            points.push(Point {
                engine,
                duration,
                cpu,
                collisions: r.collisions,
                err: [r.temperature_ratio.err, r.lambda[0].err, r.lambda[1].err],
                value: [r.temperature_ratio.value, r.lambda[0].value, r.lambda[1].value],
                load,
            });
        }
    }
    let mut md = String::new();
    let mut csv = String::from(
        "engine,duration_t0,cpu_seconds,collisions,t1_t2,t1_t2_err,lambda1,lambda1_err,lambda2,lambda2_err,load\n",
    );
    let _ = writeln!(md, "# DSMC: error against CPU time at the Fig. 1 state (generated)\n");
    let _ = writeln!(
        md,
        "Generated by `cargo run --release --bin dsmc_error_vs_runtime{}`: the Fig. 1 scene, N = 10⁴, 2 replicas, \
         equilibration 50 t0, samples every 0.5 t0, one thread; `exact`: the exact-in-time engine with the \
         exact bath and no `dt`; `kick`: the same engine with the kick of eqs. (v1)–(v2), dt = 0.05 t0; \
         `split`: the earlier engine (Strang-split OU step, dt = 0.05 t0, per-step conditional sampling, \
         time-step error −7·10⁻⁵ on T1/T2), run in the same session for the ratio. \
         Errors are one standard error (blocks). CPU seconds from /proc/self/stat; the load average is that \
         of the shared machine at the start of each run. `1/√t line` is K/√(CPU-s) with K the geometric mean of \
         err·√(CPU-s) over the runs of ≥ 4× the shortest length: a Monte Carlo error follows it (log–log \
         slope −1/2); one error estimate from 20 block values scatters by ≈ 16 %.\n",
        if quick { " --quick" } else { "" }
    );
    let _ =
        writeln!(md, "| engine | t0 | CPU-s | collisions | err T1/T2 | err λ1 | err λ2 | 1/√t line (T1/T2) | load |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|");
    for engine in ["exact", "kick", "split"] {
        let pts: Vec<&Point> = points.iter().filter(|p| p.engine == engine).collect();
        let k = line_constant(&pts, 0, start);
        for p in &pts {
            let line = k / p.cpu.sqrt();
            let _ = writeln!(
                md,
                "| {engine} | {} | {:.2} | {:.3e} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {} |",
                p.duration, p.cpu, p.collisions as f64, p.err[0], p.err[1], p.err[2], line, p.load
            );
            let _ = writeln!(
                csv,
                "{engine},{},{:.3},{},{},{},{},{},{},{},{}",
                p.duration,
                p.cpu,
                p.collisions,
                p.value[0],
                p.err[0],
                p.value[1],
                p.err[1],
                p.value[2],
                p.err[2],
                p.load
            );
        }
    }
    let _ = writeln!(md);
    for engine in ["exact", "kick", "split"] {
        let pts: Vec<&Point> = points.iter().filter(|p| p.engine == engine).collect();
        let cpu: Vec<f64> = pts.iter().map(|p| p.cpu).collect();
        let last = pts.last().expect("at least one run");
        let target = [3e-4, 5e-4, 5e-4];
        let need: Vec<String> =
            (0..3).map(|q| format!("{:.0}", (line_constant(&pts, q, start) / target[q]).powi(2))).collect();
        let slopes: Vec<String> =
            (0..3).map(|q| format!("{:.2}", slope(&cpu, &pts.iter().map(|p| p.err[q]).collect::<Vec<_>>()))).collect();
        let _ = writeln!(
            md,
            "* {engine}: log–log slopes (T1/T2, λ1, λ2) {}; {:.2e} collisions per CPU-s in the longest run; CPU-s \
             the 1/√t line (K²/target²) needs for 3·10⁻⁴ on T1/T2 and 5·10⁻⁴ on λ1, λ2: {} (target ≤ 10).",
            slopes.join(", "),
            last.collisions as f64 / last.cpu,
            need.join(", ")
        );
    }
    #[cfg(feature = "plot")]
    charts(&points, start);
    std::fs::write("docs/error-vs-runtime-dsmc.md", md).expect("write docs/error-vs-runtime-dsmc.md");
    std::fs::write("docs/error-vs-runtime-dsmc.csv", csv).expect("write docs/error-vs-runtime-dsmc.csv");
}

/// The log-log charts of error against CPU seconds, one per quantity: every engine's runs (markers), its
/// 1/sqrt(t) line K/sqrt(CPU-s) over the measured range (dashed) and the target (black line).
#[cfg(feature = "plot")]
fn charts(points: &[Point], start: f64) {
    use enskog::report::plot::{Chart, Series, Style, write_chart};
    let quantities = [("", "T1/T2", 3e-4), ("-lambda1", "λ1", 5e-4), ("-lambda2", "λ2", 5e-4)];
    for (q, (suffix, name, target)) in quantities.into_iter().enumerate() {
        let mut series = Vec::new();
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        for engine in ["exact", "kick", "split"] {
            let pts: Vec<&Point> = points.iter().filter(|p| p.engine == engine).collect();
            let k = line_constant(&pts, q, start);
            let (a, b) = pts.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| (a.min(p.cpu), b.max(p.cpu)));
            lo = lo.min(a);
            hi = hi.max(b);
            series.push(Series {
                label: format!("{engine}: runs"),
                points: pts.iter().map(|p| (p.cpu, p.err[q])).collect(),
                style: Style::Points,
            });
            series.push(Series {
                label: format!("{engine}: {k:.2e}/√(CPU-s)"),
                points: (0..=20).map(|i| a * (b / a).powf(i as f64 / 20.0)).map(|c| (c, k / c.sqrt())).collect(),
                style: Style::Dashed,
            });
        }
        series.push(Series {
            label: format!("target {target:.0e}"),
            points: vec![(lo, target), (hi, target)],
            style: Style::Line,
        });
        let chart = Chart {
            title: format!("DSMC, Fig. 1 state: 1-σ error of {name} against CPU time (one thread)"),
            x_label: "CPU seconds".into(),
            y_label: format!("1-σ error of {name}"),
            log_x: true,
            log_y: true,
            series,
        };
        let stem = format!("docs/figures/dsmc/error-vs-runtime{suffix}");
        write_chart(&chart, std::path::Path::new(&stem)).expect("write the error-vs-runtime chart");
    }
}
