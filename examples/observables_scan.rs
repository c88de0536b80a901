//! What remains of the measurement artefacts once a simulation estimates the kinetic equation
//! (`enskog::observe`: centre-of-mass frame with its finite-N correction, kick-cycle averages): DSMC of the
//! homogeneous kinetic equation at two states,
//! * the Fig. 1 state (phi = 0.00785, sigma = 0.01, m1/m2 = 10, alpha = 0.9) and
//! * a dense state (phi = 0.1, sigma = 0.01, m1/m2 = 4, alpha = 0.9), where T << T_bath,
//!
//! both with the bath of eq. (35) [eq:35] and Gaussian noise, in two scans:
//! * the kick interval: `bath_step = "kick"` at dt in {0.005, 0.01, 0.02, 0.05, 0.1} t0 against the exact
//!   Ornstein-Uhlenbeck bath (dt = 0.02 t0), all at N = 4000: the kick's bias at equal N, estimator and frame;
//! * the particle number: the exact bath (dt = 0.02 t0) at N in {250, 500, 1000, 4000, 10^4, 10^5}.
//!
//! Every run has the same particle-time budget N R D (so comparable error bars), fixed seeds, and reports
//! T1/T2, lambda_1, lambda_2 with one standard error (blocks, `dsmc::Report`) and its CPU seconds; kick runs
//! also give their pre- and post-kick values. Writes `docs/observables.csv` and the charts under
//! `docs/figures/observables/`, and prints the Markdown tables of docs/observables.md.
//!
//! `cargo run --release --example observables_scan [-- --quick]` (the full scan: about 25 CPU-minutes);
//! `-- --replot` redraws the charts and tables from the committed CSV without running anything.

use std::path::Path;

use enskog::Result;
use enskog::dsmc;
use enskog::report::plot::{Chart, Series, Style, write_chart};
use enskog::scene::{BathStepKind, DsmcRecord, NoiseKind, Scene};
use enskog::stats::Estimate;

/// A state of the scans.
struct State {
    name: &'static str,
    scene: Scene,
    /// Particle-time N R D of every run (particle t0).
    budget: f64,
    equilibration: f64,
}

/// One DSMC run's outcome.
struct Outcome {
    state: String,
    scan: String,
    bath: String,
    dt: f64,
    particles: usize,
    replicas: usize,
    ratio: Estimate,
    lambda: [Estimate; 2],
    pre_ratio: Option<Estimate>,
    post_ratio: Option<Estimate>,
    cpu: f64,
}

fn scene(phi: f64, m1: f64) -> Result<Scene> {
    Scene::from_toml(&format!(
        "dimension = 3\nvolume_fraction = {phi}\n\
         [[species]]\nmass = {m1}\ndiameter = 0.01\nvolume_share = 0.5\n\
         [[species]]\nmass = 1.0\ndiameter = 0.01\nvolume_share = 0.5\n\
         [restitution]\nalpha = 0.9\n\
         [bath]\ngamma_b = 0.1\nxi_b2 = 0.2\nbeta = 1.0\nlambda = 2.0\n\
         [contact]\nmodel = \"bmcsl\"\n"
    ))
}

/// CPU seconds of this process (`reproduce::compute::cpu_seconds`; NaN where /proc is missing).
fn cpu_seconds() -> f64 {
    enskog::reproduce::compute::cpu_seconds().unwrap_or(f64::NAN)
}

#[allow(clippy::too_many_arguments)]
fn run(state: &State, scan: &'static str, step: BathStepKind, dt: f64, particles: usize, seed: u64) -> Result<Outcome> {
    // At least 4 replicas, at most 600 t0 each beyond the equilibration.
    let per_replica = state.budget / particles as f64;
    let replicas = ((per_replica / 600.0).ceil() as usize).max(4);
    let duration = (per_replica / replicas as f64).max(20.0).round();
    let mut s = state.scene.clone();
    s.dsmc = Some(DsmcRecord {
        particles,
        dt,
        bath_step: step,
        equilibration: state.equilibration,
        duration,
        sample_every: 1.0,
        replicas,
        seed,
        noise: NoiseKind::Gaussian,
        initial_temperature: 1.0,
    });
    let spec = s.dsmc_spec()?;
    let start = cpu_seconds();
    let r = dsmc::run(&spec)?;
    let cpu = cpu_seconds() - start;
    let o = Outcome {
        state: state.name.into(),
        scan: scan.into(),
        bath: if step == BathStepKind::Kick { "kick" } else { "exact" }.into(),
        dt,
        particles,
        replicas,
        ratio: r.temperature_ratio,
        lambda: r.lambda,
        pre_ratio: r.kick_phases.as_ref().map(|k| k.pre_kick.temperature_ratio),
        post_ratio: r.kick_phases.as_ref().map(|k| k.post_kick.temperature_ratio),
        cpu,
    };
    eprintln!(
        "{} {} {} dt={} N={} R={} D={}: T1/T2 {:.5} ± {:.5}, lambda {:.5} ± {:.5} / {:.5} ± {:.5}, {:.1} CPU-s",
        o.state,
        o.scan,
        o.bath,
        dt,
        particles,
        replicas,
        duration,
        o.ratio.value,
        o.ratio.err,
        o.lambda[0].value,
        o.lambda[0].err,
        o.lambda[1].value,
        o.lambda[1].err,
        cpu
    );
    Ok(o)
}

fn pm(e: &Estimate) -> String {
    format!("{:.5} ± {:.5}", e.value, e.err)
}

/// The outcomes of an earlier scan, read back from its CSV (`--replot`).
fn read_csv(path: &Path) -> Result<Vec<Outcome>> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| enskog::Error::Read { path: path.display().to_string(), source: e })?;
    let bad = |what: &str| enskog::Error::field("observables.csv", what.to_string());
    let mut out = Vec::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 17 {
            return Err(bad("a row without 17 columns"));
        }
        let num = |k: usize| f[k].parse::<f64>().map_err(|_| bad("a number that does not parse"));
        let est = |k: usize| -> Result<Estimate> { Ok(Estimate::normal(num(k)?, num(k + 1)?)) };
        let opt = |k: usize| if f[k].is_empty() { Ok(None) } else { est(k).map(Some) };
        out.push(Outcome {
            state: f[0].into(),
            scan: f[1].into(),
            bath: f[2].into(),
            dt: num(3)?,
            particles: num(4)? as usize,
            replicas: num(5)? as usize,
            ratio: est(6)?,
            lambda: [est(8)?, est(10)?],
            pre_ratio: opt(12)?,
            post_ratio: opt(14)?,
            cpu: num(16)?,
        });
    }
    Ok(out)
}

/// The kick intervals of the dt scan (t0).
const DTS: [f64; 5] = [0.005, 0.01, 0.02, 0.05, 0.1];
/// The exact bath's step, the reference of the dt scan and the step of the N scan (t0).
const REFERENCE_DT: f64 = 0.02;

/// Both scans at every state: the exact-bath reference, the kick intervals, the particle numbers.
fn run_scans(states: &[State], ns: &[usize]) -> Result<Vec<Outcome>> {
    let mut all = Vec::new();
    for (k, st) in states.iter().enumerate() {
        let seed = 2100 + 100 * k as u64;
        all.push(run(st, "dt", BathStepKind::Exact, REFERENCE_DT, 4000, seed)?);
        for (j, &dt) in DTS.iter().enumerate() {
            all.push(run(st, "dt", BathStepKind::Kick, dt, 4000, seed + 1 + j as u64)?);
        }
        for (j, &n) in ns.iter().enumerate() {
            all.push(run(st, "n", BathStepKind::Exact, REFERENCE_DT, n, seed + 50 + j as u64)?);
        }
    }
    Ok(all)
}

/// The outcomes as CSV (the format [`read_csv`] reads back).
fn write_csv(path: &Path, all: &[Outcome]) -> Result<()> {
    let mut csv = String::from(
        "state,scan,bath,dt_t0,particles,replicas,temperature_ratio,temperature_ratio_err,lambda1,lambda1_err,\
         lambda2,lambda2_err,pre_kick_ratio,pre_kick_ratio_err,post_kick_ratio,post_kick_ratio_err,cpu_seconds\n",
    );
    for o in all {
        let opt = |e: &Option<Estimate>| e.map_or(",".into(), |e| format!("{},{}", e.value, e.err));
        csv.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            o.state,
            o.scan,
            o.bath,
            o.dt,
            o.particles,
            o.replicas,
            o.ratio.value,
            o.ratio.err,
            o.lambda[0].value,
            o.lambda[0].err,
            o.lambda[1].value,
            o.lambda[1].err,
            opt(&o.pre_ratio),
            opt(&o.post_ratio),
            o.cpu
        ));
    }
    let name = path.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
    std::fs::write(path, csv).map_err(|e| enskog::Error::Write { path: format!("docs/{name}"), source: e })
}

/// The Markdown table of the kick-interval scan of one state.
fn print_kick_table(name: &str, reference: &Outcome, kicks: &[&Outcome]) {
    println!("\n### {name}: kick interval (N = 4000), against the exact bath {}\n", pm(&reference.ratio));
    println!("| dt / t0 | T1/T2 (cycle average) | minus exact | pre-kick | post-kick | lambda1 | lambda2 | CPU-s |");
    println!("|---|---|---|---|---|---|---|---|");
    for o in kicks {
        let d = o.ratio.minus(&reference.ratio);
        let f = |e: &Option<Estimate>| e.map_or("-".into(), |e| pm(&e));
        println!(
            "| {} | {} | {:+.5} ± {:.5} | {} | {} | {} | {} | {:.0} |",
            o.dt,
            pm(&o.ratio),
            d.value,
            d.err,
            f(&o.pre_ratio),
            f(&o.post_ratio),
            pm(&o.lambda[0]),
            pm(&o.lambda[1]),
            o.cpu
        );
    }
}

/// The Markdown table of the particle-number scan of one state, against its largest N.
fn print_size_table(name: &str, sizes: &[&Outcome]) {
    let largest = sizes.last().expect("an N scan");
    println!("\n### {name}: particle number (exact bath, dt = {REFERENCE_DT} t0)\n");
    println!("| N | replicas | T1/T2 | minus largest N | lambda1 | lambda2 | CPU-s |");
    println!("|---|---|---|---|---|---|---|");
    for o in sizes {
        let d = o.ratio.minus(&largest.ratio);
        println!(
            "| {} | {} | {} | {:+.5} ± {:.5} | {} | {} | {:.0} |",
            o.particles,
            o.replicas,
            pm(&o.ratio),
            d.value,
            d.err,
            pm(&o.lambda[0]),
            pm(&o.lambda[1]),
            o.cpu
        );
    }
}

/// Error bars (1 s.e.) as a series of vertical segments.
fn bars(points: Vec<(f64, Estimate)>) -> Series {
    Series {
        label: String::new(),
        points: points.iter().flat_map(|(x, e)| [(*x, e.value - e.err), (*x, e.value + e.err)]).collect(),
        style: Style::Bars,
    }
}

/// The charts of one state: T1/T2 against the kick interval and against N.
fn write_charts(figures: &Path, name: &str, reference: &Outcome, kicks: &[&Outcome], sizes: &[&Outcome]) -> Result<()> {
    let dt_series = vec![
        Series {
            label: "kick, cycle average".into(),
            points: kicks.iter().map(|o| (o.dt, o.ratio.value)).collect(),
            style: Style::Points,
        },
        bars(kicks.iter().map(|o| (o.dt, o.ratio)).collect()),
        Series {
            label: "kick, pre-kick (the former estimator's phase)".into(),
            points: kicks.iter().filter_map(|o| o.pre_ratio.map(|e| (o.dt, e.value))).collect(),
            style: Style::Points,
        },
        bars(kicks.iter().filter_map(|o| o.pre_ratio.map(|e| (o.dt, e))).collect()),
        Series {
            label: format!("exact bath, dt = {REFERENCE_DT}"),
            points: vec![(DTS[0], reference.ratio.value), (DTS[DTS.len() - 1], reference.ratio.value)],
            style: Style::Line,
        },
    ];
    write_chart(
        &Chart {
            title: format!("{name}: T1/T2 against the kick interval (N = 4000; bars: 1 s.e.)"),
            x_label: "Δt / t0".into(),
            y_label: "T1/T2".into(),
            log_x: true,
            log_y: false,
            series: dt_series,
        },
        &figures.join(format!("{name}-dt")),
    )?;
    let n_series = vec![
        Series {
            label: "exact bath".into(),
            points: sizes.iter().map(|o| (o.particles as f64, o.ratio.value)).collect(),
            style: Style::Points,
        },
        bars(sizes.iter().map(|o| (o.particles as f64, o.ratio)).collect()),
    ];
    write_chart(
        &Chart {
            title: format!("{name}: T1/T2 against N (exact bath; bars: 1 s.e.)"),
            x_label: "N".into(),
            y_label: "T1/T2".into(),
            log_x: true,
            log_y: false,
            series: n_series,
        },
        &figures.join(format!("{name}-n")),
    )?;
    Ok(())
}

fn main() -> Result<()> {
    let quick = std::env::args().any(|a| a == "--quick");
    let replot = std::env::args().any(|a| a == "--replot");
    let scale = if quick { 0.05 } else { 1.0 };
    let states = [
        State { name: "fig1", scene: scene(0.00785, 10.0)?, budget: 4e7 * scale, equilibration: 50.0 },
        State { name: "dense", scene: scene(0.1, 4.0)?, budget: 6e6 * scale, equilibration: 10.0 },
    ];
    let ns: &[usize] = if quick { &[250, 1000, 4000] } else { &[250, 500, 1000, 4000, 10_000, 100_000] };
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    let stem = if quick { "observables-quick" } else { "observables" };
    let all = if replot { read_csv(&docs.join(format!("{stem}.csv")))? } else { run_scans(&states, ns)? };
    write_csv(&docs.join(format!("{stem}.csv")), &all)?;
    let figures = docs.join("figures").join(stem);
    std::fs::create_dir_all(&figures)
        .map_err(|e| enskog::Error::Write { path: figures.display().to_string(), source: e })?;
    for st in &states {
        let reference = all.iter().find(|o| o.state == st.name && o.scan == "dt" && o.bath == "exact").expect("ref");
        let kicks: Vec<&Outcome> = all.iter().filter(|o| o.state == st.name && o.bath == "kick").collect();
        let sizes: Vec<&Outcome> = all.iter().filter(|o| o.state == st.name && o.scan == "n").collect();
        print_kick_table(st.name, reference, &kicks);
        print_size_table(st.name, &sizes);
        write_charts(&figures, st.name, reference, &kicks, &sizes)?;
    }
    println!("\nCPU seconds in all: {:.0}", all.iter().map(|o| o.cpu).sum::<f64>());
    Ok(())
}
