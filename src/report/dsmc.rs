//! The report of `enskog dsmc`: the DSMC estimates next to the theory ([`crate::dsmc::theory`]), as one
//! `Serialize` struct (the JSON of `--json`, the same field names as MD's, [`super::simulation`]), a table,
//! and the speed distribution and time series files. Every `_err` is one standard error.

use std::fmt::Write as _;
use std::path::Path;

use serde::Serialize;

use crate::dsmc::observables::sonine_speed_density;
use crate::dsmc::spec::BathStep;
use crate::dsmc::theory::{Theory, TheoryPoint};
use crate::dsmc::{Report, Spec, T0_PER_CODE_TIME};
use crate::error::{Error, Result};
use crate::stats::Estimate;
use crate::steady::SteadyState;

use super::simulation::{
    ERROR_MEANING, RunHeader, SeriesRow, SteadyColumns, SteadyEstimates, TheoryColumns, Throughput,
};

/// The theory path at a sample time.
#[derive(Debug, Clone, Serialize)]
pub struct TheoryPathRow {
    pub temperature: f64,
    pub chi1: f64,
    pub lambda1: f64,
    pub lambda2: f64,
}

/// One point of the DSMC time series with the theory path at the same time.
#[derive(Debug, Clone, Serialize)]
pub struct DsmcSeriesRow {
    #[serde(flatten)]
    pub row: SeriesRow,
    pub theory_sonine: Option<TheoryPathRow>,
}

/// The scaled speed distributions P(x) of both species (x = |v|(m_i/2T_i)^{1/2}), with the Maxwellian and the
/// first-Sonine forms at the measured λ_i: the columns of `dsmc-speed.csv`.
#[derive(Debug, Clone, Serialize)]
pub struct SpeedColumns {
    pub x: Vec<f64>,
    pub p1: Vec<f64>,
    pub p1_err: Vec<f64>,
    pub p2: Vec<f64>,
    pub p2_err: Vec<f64>,
    pub maxwellian: Vec<f64>,
    pub sonine1_measured_lambda: Vec<f64>,
    pub sonine2_measured_lambda: Vec<f64>,
}

impl SpeedColumns {
    fn new(r: &Report) -> SpeedColumns {
        let sp = &r.speed;
        let col = |s: usize, f: fn(&Estimate) -> f64| sp.density[s].iter().map(f).collect();
        SpeedColumns {
            x: sp.x.clone(),
            p1: col(0, |e| e.value),
            p1_err: col(0, |e| e.err),
            p2: col(1, |e| e.value),
            p2_err: col(1, |e| e.err),
            maxwellian: sp.maxwellian.clone(),
            sonine1_measured_lambda: sp.sonine[0].clone(),
            sonine2_measured_lambda: sp.sonine[1].clone(),
        }
    }
}

/// The JSON object of `enskog dsmc --json`: the fields every stochastic run reports and those only DSMC has.
#[derive(Debug, Clone, Serialize)]
pub struct DsmcSummary {
    #[serde(flatten)]
    pub run: RunHeader,
    pub counts: [usize; 2],
    pub simulated_mole_fraction: [f64; 2],
    pub bath_step: BathStep,
    pub dt_t0: f64,
    pub sample_every_t0: f64,
    pub blocks_per_replica: usize,
    /// Integrated autocorrelation times (samples) of T1/T2, λ1, λ2 (replica 0).
    pub autocorrelation_samples: [f64; 3],
    #[serde(flatten)]
    pub steady: SteadyColumns,
    /// ζ_i* measured from the energy lost in collisions.
    pub zeta1: f64,
    pub zeta1_err: f64,
    pub zeta2: f64,
    pub zeta2_err: f64,
    pub cooling_rate: f64,
    pub cooling_rate_err: f64,
    pub appendix_zeta_at_measured_state: [f64; 2],
    pub appendix_zeta0_at_measured_chi1: [f64; 2],
    /// The main errors again from the R replica values alone (R − 1 dof): a check of the block errors.
    pub replica_errors: crate::dsmc::observables::ReplicaErrors,
    pub candidates: u64,
    /// Exact-in-time engine: an upper bound on the probability that any speed bound of the run failed, and
    /// the touches that found a speed above its bound (docs/dsmc.md; 0 for the split engines).
    pub majorant_miss_probability: f64,
    pub bound_violations: u64,
    #[serde(flatten)]
    pub throughput: Throughput,
    pub series: Vec<DsmcSeriesRow>,
    pub speed: SpeedColumns,
    pub theory: TheoryColumns,
}

impl DsmcSummary {
    /// Assemble the report of a run (`interrupted`: the samples taken so far).
    pub fn new(scene: &str, spec: &Spec, r: &Report, th: &Theory, wall_seconds: f64, interrupted: bool) -> DsmcSummary {
        let model = &th.model;
        let path_row = |k: usize| {
            th.path.as_ref().and_then(|v| v.get(k)).map(|q| TheoryPathRow {
                temperature: q.temperature,
                chi1: q.chi1,
                lambda1: q.lambda[0],
                lambda2: q.lambda[1],
            })
        };
        DsmcSummary {
            run: RunHeader {
                scene: scene.to_string(),
                method: "dsmc",
                interrupted,
                dimension: spec.dimension,
                particles: spec.particles(),
                replicas: r.replicas,
                error_method: r.error_method,
                error: ERROR_MEANING,
                steady_samples_per_replica: r.steady_samples_per_replica,
            },
            counts: spec.counts,
            simulated_mole_fraction: spec.mole_fraction(),
            bath_step: spec.bath_step,
            dt_t0: spec.dt * T0_PER_CODE_TIME,
            sample_every_t0: spec.sample_time() * T0_PER_CODE_TIME,
            blocks_per_replica: r.blocks_per_replica,
            autocorrelation_samples: r.autocorrelation_samples,
            steady: SteadyColumns::new(
                &SteadyEstimates {
                    temperature_ratio: &r.temperature_ratio,
                    chi1: &r.chi1,
                    temperature: &r.temperature,
                    partial_temperatures: &r.partial_temperatures,
                    lambda: &r.lambda,
                    sixth_cumulant: &r.sixth_cumulant,
                    collision_rate: &r.collision_rate,
                    kick_phases: r.kick_phases.as_ref(),
                },
                model,
            ),
            zeta1: r.zeta[0].value,
            zeta1_err: r.zeta[0].err,
            zeta2: r.zeta[1].value,
            zeta2_err: r.zeta[1].err,
            cooling_rate: r.cooling_rate.value,
            cooling_rate_err: r.cooling_rate.err,
            appendix_zeta_at_measured_state: th.zeta_at_measured,
            appendix_zeta0_at_measured_chi1: th.zeta0_at_measured,
            replica_errors: r.replica_errors,
            candidates: r.candidates,
            majorant_miss_probability: r.majorant_miss_probability,
            bound_violations: r.bound_violations,
            throughput: Throughput::new(r.collisions, wall_seconds),
            series: r
                .series
                .iter()
                .enumerate()
                .map(|(k, p)| DsmcSeriesRow {
                    row: SeriesRow::new(p.time, &p.temperature, &p.chi1, &p.lambda, model),
                    theory_sonine: path_row(k),
                })
                .collect(),
            speed: SpeedColumns::new(r),
            theory: TheoryColumns::new(th.sonine.as_ref(), th.maxwellian.as_ref(), model),
        }
    }
}

/// One table row: name, DSMC estimate, theory column.
type Row<'a> = (&'a str, &'a Estimate, &'a dyn Fn(&SteadyState) -> Option<f64>);

/// The terminal table: DSMC (± one standard error) next to the first-Sonine and Maxwellian theory.
pub fn table(scene: &str, spec: &Spec, r: &Report, th: &Theory, wall: f64) -> String {
    let pm = |e: &Estimate| format!("{:.6} ± {:.6}", e.value, e.err);
    let col = |s: &Option<SteadyState>, f: &dyn Fn(&SteadyState) -> Option<f64>| {
        s.as_ref().and_then(f).map_or("-".to_string(), |v| format!("{v:.6}"))
    };
    let mut s = String::new();
    let _ = writeln!(
        s,
        "enskog dsmc: {} replica(s) of N = {} ({} + {}), d = {}",
        r.replicas,
        spec.particles(),
        spec.counts[0],
        spec.counts[1],
        spec.dimension
    );
    let _ = writeln!(s, "scene: {scene}");
    let _ = writeln!(
        s,
        "  bath step {:?}, dt = {:.4} t0, {} steady samples per replica every {:.4} t0",
        spec.bath_step,
        spec.dt * T0_PER_CODE_TIME,
        r.steady_samples_per_replica,
        spec.sample_time() * T0_PER_CODE_TIME
    );
    let a = r.autocorrelation_samples;
    let _ = writeln!(
        s,
        "  error bars: one standard error over {} blocks x {} replicas; autocorrelation time {:.1} / {:.1} / {:.1} samples",
        r.blocks_per_replica, r.replicas, a[0], a[1], a[2]
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "                 DSMC                        Sonine        Maxwellian");
    let rows: [Row; 6] = [
        ("T1/T2", &r.temperature_ratio, &|s| Some(s.temperature_ratio)),
        ("chi1", &r.chi1, &|s| Some(s.chi[0])),
        ("lambda1", &r.lambda[0], &|s| Some(s.lambda[0])),
        ("lambda2", &r.lambda[1], &|s| Some(s.lambda[1])),
        ("T / T0", &r.temperature, &|s| s.temperature),
        ("zeta*", &r.cooling_rate, &|s| Some(s.cooling_rate)),
    ];
    for (name, e, f) in rows {
        let _ = writeln!(s, "  {name:<15}{:<28}{:<14}{}", pm(e), col(&th.sonine, f), col(&th.maxwellian, f));
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "  sixth cumulants a3 (first Sonine: 0)   {}   {}",
        pm(&r.sixth_cumulant[0]),
        pm(&r.sixth_cumulant[1])
    );
    for i in 0..2 {
        let _ = writeln!(
            s,
            "  zeta{}* from collisions {}   Appendix at measured state {:.6} (Maxwellian part {:.6})",
            i + 1,
            pm(&r.zeta[i]),
            th.zeta_at_measured[i],
            th.zeta0_at_measured[i]
        );
    }
    if let Some(path) = &th.path {
        let _ = writeln!(s, "{}", transient_line(r, path));
    }
    let _ = writeln!(s, "  collisions per particle per t0  {}", pm(&r.collision_rate));
    let _ = writeln!(
        s,
        "  collisions {} ({} candidates; {:.3e} per second of wall time, {:.1} s)",
        r.collisions,
        r.candidates,
        r.collisions as f64 / wall,
        wall
    );
    if matches!(spec.bath_step, BathStep::Exact | BathStep::Kick(_)) && spec.bath.is_some() {
        let _ = writeln!(
            s,
            "  exact in time: speed bounds fail with probability <= {:.1e} over the run; {} detected failures",
            r.majorant_miss_probability, r.bound_violations
        );
    }
    s
}

/// The largest deviation of the DSMC series from the theory path, absolute and in standard errors.
fn transient_line(r: &Report, path: &[TheoryPoint]) -> String {
    let worst = |f: &dyn Fn(usize) -> (f64, f64, f64)| {
        (0..path.len().min(r.series.len())).map(f).fold((0.0f64, 0.0f64), |(d, z), (v, e, t)| {
            (d.max((v - t).abs()), if e > 0.0 && e.is_finite() { z.max((v - t).abs() / e) } else { z })
        })
    };
    let (dt, zt) = worst(&|k| (r.series[k].temperature.value, r.series[k].temperature.err, path[k].temperature));
    let (dc, zc) = worst(&|k| (r.series[k].chi1.value, r.series[k].chi1.err, path[k].chi1));
    format!(
        "  transient from chi1 = 1, lambda = 0 (first-Sonine ODE): max |dT| = {dt:.5} ({zt:.1} s.e.), max |d chi1| = {dc:.5} ({zc:.1} s.e.)"
    )
}

/// The scaled speed distributions (`dsmc-speed.csv`, and a log-scale chart with feature `plot`) and the time
/// series (`dsmc-series.csv`) in `dir`.
pub fn write_files(dir: &Path, spec: &Spec, r: &Report, th: &Theory) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Write { path: dir.display().to_string(), source })?;
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).map_err(|source| Error::Write { path: p.display().to_string(), source })
    };
    write("dsmc-speed.csv", &speed_csv(spec, r, th))?;
    write("dsmc-series.csv", &series_csv(r, th))?;
    chart(dir, r)
}

fn speed_csv(spec: &Spec, r: &Report, th: &Theory) -> String {
    let d = spec.dimension;
    let lambda_theory = th.sonine.as_ref().map(|s| s.lambda);
    let mut csv = String::from(
        "x,p1,p1_err,p2,p2_err,maxwellian,sonine1_measured_lambda,sonine2_measured_lambda,sonine1_theory,sonine2_theory\n",
    );
    for (b, &x) in r.speed.x.iter().enumerate() {
        let th_s = |s: usize| lambda_theory.map_or(f64::NAN, |l| sonine_speed_density(d, l[s], x));
        let _ = writeln!(
            csv,
            "{x},{},{},{},{},{},{},{},{},{}",
            r.speed.density[0][b].value,
            r.speed.density[0][b].err,
            r.speed.density[1][b].value,
            r.speed.density[1][b].err,
            r.speed.maxwellian[b],
            r.speed.sonine[0][b],
            r.speed.sonine[1][b],
            th_s(0),
            th_s(1)
        );
    }
    csv
}

fn series_csv(r: &Report, th: &Theory) -> String {
    let mut csv = String::from(
        "t,temperature,temperature_err,chi1,chi1_err,lambda1,lambda1_err,lambda2,lambda2_err,theory_temperature,theory_chi1,theory_lambda1,theory_lambda2\n",
    );
    for (k, p) in r.series.iter().enumerate() {
        let q = th.path.as_ref().and_then(|v| v.get(k));
        let f = |g: &dyn Fn(&TheoryPoint) -> f64| q.map_or(f64::NAN, g);
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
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
        );
    }
    csv
}

#[cfg(feature = "plot")]
fn chart(dir: &Path, r: &Report) -> Result<()> {
    use super::plot::{Chart, Series, Style, write_chart};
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
fn chart(_: &Path, _: &Report) -> Result<()> {
    Ok(())
}
