//! MD error against run time: the one-standard-error bars of T1/T2 and λ_i of `enskog md` against the CPU seconds
//! spent, for each scene given (default: the Fig. 1 state and the dense state), written as Markdown to stdout.
//!
//! Each scene is run once, with its replicas in parallel on all cores (`enskog::run::drive_all`, the driver of
//! `enskog md`), and the process CPU time (user + system, all threads) is read around the run. The error after a
//! shorter production is then read from the same run: every replica's steady samples are cut to their first
//! fraction f and summarised by `edmd::observables::summarise`, exactly as `enskog md` summarises a run of
//! duration f × D. The CPU seconds of that shorter run are the equilibration's share of the total plus f times the
//! production's share (the cost per window is taken as constant over the run: shares by window count). Errors
//! are over replicas (R − 1 degrees of freedom) as in `enskog md`; the prefixes of one run are correlated, so
//! the slope of the table is a check of the 1/√CPU law, not an independent fit.
//!
//! Each table ends with the log–log slope of every error against the production CPU seconds (−1/2 for errors
//! that fall as 1/√t) and the constant K of the 1/√t line σ = K/√CPU-s (the geometric mean of σ √CPU-s over the
//! rows). With the `plot` feature the errors and their 1/√t lines are drawn on log–log axes to `--svg STEM`
//! (default `docs/figures/md/error-vs-runtime`: STEM.svg and STEM.png).
//!
//! Usage: `md_error_vs_runtime [--particles N] [--replicas R] [--equilibration T] [--duration T] [--svg STEM]
//! [SCENE ...]` (times in t0; every option but `--svg` overrides the scene's `[md]` value, for all scenes given).

use enskog::edmd::observables::summarise;
use enskog::edmd::{MdReplica, ReplicaSeries};
use enskog::scene::Scene;

/// Fractions of the production read from each run (the last is the whole run).
const FRACTIONS: [f64; 6] = [1.0 / 32.0, 1.0 / 16.0, 1.0 / 8.0, 0.25, 0.5, 1.0];

/// One row of a scene's table: production CPU seconds and the errors of T1/T2, λ_1, λ_2, ...
struct Point {
    cpu: f64,
    err: Vec<f64>,
}

/// One scene's rows, for the slopes and the chart.
struct Curve {
    /// The scene's path (names its series in the chart).
    #[cfg_attr(not(feature = "plot"), allow(dead_code))]
    scene: String,
    points: Vec<Point>,
}

impl Curve {
    /// The quantities' names (T1/T2, then λ_i).
    fn names(&self) -> Vec<String> {
        let ns = self.points.first().map_or(0, |p| p.err.len() - 1);
        std::iter::once("T1/T2".to_string()).chain((1..=ns).map(|s| format!("λ_{s}"))).collect()
    }

    /// The constant K of the 1/√t line of quantity q: the geometric mean of σ √CPU-s over the rows.
    fn line_constant(&self, q: usize) -> f64 {
        let logs: Vec<f64> = self.points.iter().map(|p| (p.err[q] * p.cpu.sqrt()).ln()).collect();
        (logs.iter().sum::<f64>() / logs.len().max(1) as f64).exp()
    }

    /// Least-squares slope of log σ against log CPU-s for quantity q.
    fn slope(&self, q: usize) -> f64 {
        let (x, y): (Vec<f64>, Vec<f64>) = self.points.iter().map(|p| (p.cpu.ln(), p.err[q].ln())).unzip();
        let m = x.len() as f64;
        let (mx, my) = (x.iter().sum::<f64>() / m, y.iter().sum::<f64>() / m);
        let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
        let sxx: f64 = x.iter().map(|a| (a - mx) * (a - mx)).sum();
        sxy / sxx
    }

    /// The Markdown line of slopes and 1/√t constants under the table.
    fn summary(&self) -> String {
        let parts: Vec<String> = self
            .names()
            .iter()
            .enumerate()
            .map(|(q, name)| format!("{name}: slope {:.2}, K = {:.2e}", self.slope(q), self.line_constant(q)))
            .collect();
        format!(
            "Log–log slopes of the error against the production CPU-s (−0.5 for 1/√t) and the 1/√t line \
             σ = K/√CPU-s: {}.\n\n",
            parts.join("; ")
        )
    }
}

/// The chart of every scene's errors against production CPU seconds, with the 1/√t lines (log–log).
#[cfg(feature = "plot")]
fn chart(curves: &[Curve], stem: &str) -> enskog::Result<Vec<std::path::PathBuf>> {
    use enskog::report::plot::{Chart, Series, Style, write_chart};
    let mut series = Vec::new();
    for c in curves {
        let name = std::path::Path::new(&c.scene).file_stem().map_or(c.scene.clone(), |s| s.to_string_lossy().into());
        for (q, quantity) in c.names().iter().enumerate() {
            let pts: Vec<(f64, f64)> = c.points.iter().map(|p| (p.cpu, p.err[q])).collect();
            series.push(Series { label: format!("{name}: σ({quantity})"), points: pts.clone(), style: Style::Points });
            let k = c.line_constant(q);
            let line = pts.iter().map(|&(t, _)| (t, k / t.sqrt())).collect();
            series.push(Series {
                label: format!("{name}: {k:.1e}/√t ({quantity})"),
                points: line,
                style: Style::Dashed,
            });
        }
    }
    let chart = Chart {
        title: "MD: 1-σ error against CPU time".into(),
        x_label: "CPU seconds of the production (all replicas)".into(),
        y_label: "standard error".into(),
        log_x: true,
        log_y: true,
        series,
    };
    if let Some(dir) = std::path::Path::new(stem).parent() {
        std::fs::create_dir_all(dir).map_err(|e| enskog::Error::field("svg", format!("{}: {e}", dir.display())))?;
    }
    write_chart(&chart, std::path::Path::new(stem))
}

/// Overrides of the scenes' `[md]` values.
#[derive(Default)]
struct Overrides {
    particles: Option<usize>,
    replicas: Option<usize>,
    equilibration: Option<f64>,
    duration: Option<f64>,
}

/// CPU seconds (user + system, all threads) of this process so far, from /proc/self/stat (clock ticks of
/// 10 ms); `None` off Linux.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// The first line of `/proc/cpuinfo` naming the model, and the load average.
fn machine() -> (String, String) {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let model = info
        .lines()
        .find(|l| l.starts_with("model name"))
        .and_then(|l| l.split_once(':'))
        .map_or("unknown".to_string(), |(_, m)| m.trim().to_string());
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default().trim().to_string();
    (model, load)
}

/// Every replica's record cut to its first `k` steady samples (the samples before them kept).
fn truncated(runs: &[ReplicaSeries], k: usize) -> Vec<ReplicaSeries> {
    runs.iter()
        .map(|r| {
            let mut r = r.clone();
            r.samples.truncate(r.steady_from.saturating_add(k).min(r.samples.len()));
            r
        })
        .collect()
}

/// One scene: run it, then the table of errors against CPU seconds for the fractions of its production.
fn report(path: &str, o: &Overrides) -> enskog::Result<(String, Curve)> {
    let scene = Scene::from_path(std::path::Path::new(path))?;
    let mut md = scene.md.clone().ok_or_else(|| enskog::Error::field("md", format!("no `[md]` table in {path}")))?;
    md.particles = o.particles.unwrap_or(md.particles);
    md.replicas = o.replicas.unwrap_or(md.replicas);
    md.equilibration = o.equilibration.unwrap_or(md.equilibration);
    md.duration = o.duration.unwrap_or(md.duration);
    let spec = md.to_run(&scene.to_model()?)?;
    let before = cpu_seconds().unwrap_or(f64::NAN);
    let wall = std::time::Instant::now();
    let replicas = (0..spec.replicas as u64).map(|r| MdReplica::start(&spec, r)).collect::<enskog::Result<Vec<_>>>()?;
    let runs = enskog::run::drive_all(replicas)?;
    let cpu = cpu_seconds().unwrap_or(f64::NAN) - before;
    let wall = wall.elapsed().as_secs_f64();
    let steady = runs.iter().map(|r| r.samples.len().saturating_sub(r.steady_from)).min().unwrap_or(0);
    // Shares of the CPU time by window count: equilibration and production.
    let total = md.equilibration + md.duration;
    let (cpu_eq, cpu_prod) = (cpu * md.equilibration / total, cpu * md.duration / total);
    let windows = spec.plan.total_windows as f64 * spec.replicas as f64;
    let ns = spec.config.species.len();
    let mut out = format!(
        "### `{path}`\n\nN = {}, {} replicas, Δt = {} t0, equilibration {} t0, production {} t0 per replica \
         ({} steady samples each); whole run {:.1} CPU-s ({:.1} s wall), {:.0} ns per particle per window; \
         equilibration share {:.1} CPU-s.\n\n",
        md.particles,
        spec.replicas,
        spec.kick_interval.dt.map_or("-".to_string(), |d| format!("{d:.4}")),
        md.equilibration,
        md.duration,
        steady,
        cpu,
        wall,
        1e9 * cpu / (windows * md.particles as f64),
        cpu_eq,
    );
    let mut curve = Curve { scene: path.to_string(), points: Vec::new() };
    out.push_str("| production per replica (t0) | CPU-s (production) | CPU-s (with equilibration) | T1/T2 | ");
    for s in 0..ns {
        out.push_str(&format!("λ_{} | ", s + 1));
    }
    out.push_str("σ(T1/T2) × √CPU-s (production) |\n|---:|---:|---:|---:|");
    out.push_str(&"---:|".repeat(ns + 1));
    out.push('\n');
    for f in FRACTIONS {
        let k = ((steady as f64 - 1.0) * f).round() as usize + 1;
        if k < 2 {
            continue;
        }
        let r = summarise(&spec.config, &truncated(&runs, k))?;
        let share = (k - 1) as f64 / (steady - 1).max(1) as f64;
        let prod = cpu_prod * share;
        out.push_str(&format!(
            "| {:.1} | {:.1} | {:.1} | {:.5} ± {:.1e} | ",
            md.duration * share,
            prod,
            cpu_eq + prod,
            r.temperature_ratio.value,
            r.temperature_ratio.err
        ));
        for l in &r.lambda {
            out.push_str(&format!("{:.4} ± {:.1e} | ", l.value, l.err));
        }
        out.push_str(&format!("{:.2e} |\n", r.temperature_ratio.err * prod.sqrt()));
        let err = std::iter::once(r.temperature_ratio.err).chain(r.lambda.iter().map(|l| l.err)).collect();
        curve.points.push(Point { cpu: prod, err });
    }
    out.push('\n');
    out.push_str(&curve.summary());
    Ok((out, curve))
}

fn main() -> std::process::ExitCode {
    let mut o = Overrides::default();
    let mut scenes = Vec::new();
    let mut stem = "docs/figures/md/error-vs-runtime".to_string();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_default();
        match a.as_str() {
            "--particles" => o.particles = value().parse().ok(),
            "--replicas" => o.replicas = value().parse().ok(),
            "--equilibration" => o.equilibration = value().parse().ok(),
            "--duration" => o.duration = value().parse().ok(),
            "--svg" => stem = value(),
            _ => scenes.push(a),
        }
    }
    if scenes.is_empty() {
        scenes = vec!["scenes/md-fig1.toml".into(), "scenes/md-dense.toml".into()];
    }
    let (model, load) = machine();
    let threads = rayon::current_num_threads();
    let command: Vec<String> = std::env::args().collect();
    println!(
        "## MD: error against run time\n\nGenerated by `{}` on {model} ({threads} threads; load average before: \
         `{load}`).\n",
        command.join(" ")
    );
    let mut curves = Vec::new();
    for s in &scenes {
        match report(s, &o) {
            Ok((t, c)) => {
                print!("{t}");
                curves.push(c);
            }
            Err(e) => {
                eprintln!("error: {s}: {e}");
                return std::process::ExitCode::FAILURE;
            }
        }
    }
    println!("Load average after: `{}`.", machine().1);
    #[cfg(feature = "plot")]
    match chart(&curves, &stem) {
        Ok(files) => {
            let names: Vec<String> = files.iter().map(|f| format!("`{}`", f.display())).collect();
            println!("\nChart: {}.", names.join(", "));
        }
        Err(e) => {
            eprintln!("error: chart: {e}");
            return std::process::ExitCode::FAILURE;
        }
    }
    #[cfg(not(feature = "plot"))]
    let _ = (&curves, &stem);
    std::process::ExitCode::SUCCESS
}
