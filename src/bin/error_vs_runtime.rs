//! Report: error of the collision-integral quadratures against run time and sample count.
//!
//! For each method (plain MC, each variance reduction, randomised QMC, the closed form; the exact module
//! when built) this measures, on a one-thread rayon pool, the wall time and the error of the twelve
//! Appendix coefficients (eqs. a11–a13, a17–a19 and their 1 ↔ 2 images) against a reference: the closed
//! form at θ_1 = θ_2, where the printed sums are known right. It fits the convergence slope of
//! log(error) against log(N), extrapolates the one-core time to a relative standard error of 1e-4 on every
//! coefficient, checks stiff and extreme cases, probes the closed form away from θ_1 = θ_2, and writes
//! `docs/error-vs-runtime.md` and `docs/error-vs-runtime.csv`.
//!
//! Run: `cargo run --release --bin error_vs_runtime [--quick]`.

use std::fmt::Write as _;
use std::time::Instant;

use enskog::mixture::CollisionParameters;
use enskog::moments::monte_carlo::{self, Variant};
use enskog::moments::quadrature::Quadrature;
use enskog::moments::{closed, qmc};
use enskog::report::Csv;

/// Collision parameters from masses, diameters, x1, contact values (g11, g22, g12), restitution (a11, a22, a12).
fn params(d: usize, m: [f64; 2], s: [f64; 2], x1: f64, g: [f64; 3], a: [f64; 3]) -> CollisionParameters {
    use enskog::mixture::{Composition, Mixture, Species};
    let species = [Species { mass: m[0], diameter: s[0] }, Species { mass: m[1], diameter: s[1] }];
    // The density does not enter the reduced collision integrals (g is given).
    let mixture =
        Mixture::new(d, species, Composition::MoleFraction([x1, 1.0 - x1]), 0.0, [[a[0], a[2]], [a[2], a[1]]]);
    CollisionParameters::new(&mixture, [[g[0], g[2]], [g[2], g[1]]])
}

/// χ_1 giving θ_1/θ_2 = ratio under x1 χ1 + x2 χ2 = 1.
fn chi_for_ratio(p: &CollisionParameters, ratio: f64) -> f64 {
    1.0 / (p.x[0] + p.x[1] * ratio * p.big_m[1] / p.big_m[0])
}

/// CPU seconds (user + system) of this process so far, from /proc/self/stat (clock ticks of 10 ms);
/// `None` off Linux. On a shared machine wall time includes waiting for a core; CPU time does not.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// The exact engine's twelve coefficients and the seconds they took.
#[cfg(feature = "exact")]
fn exact_reference(p: &CollisionParameters, chi1: f64) -> Option<([f64; 12], f64)> {
    let t = Instant::now();
    let c = enskog::moments::exact::try_coefficients(p, chi1).ok()?.values();
    Some((c, t.elapsed().as_secs_f64()))
}

#[cfg(not(feature = "exact"))]
fn exact_reference(_: &CollisionParameters, _: f64) -> Option<([f64; 12], f64)> {
    None
}

/// One measured run.
struct Row {
    method: String,
    samples: u64,
    seconds: f64,
    /// CPU seconds of the run (10 ms resolution).
    cpu: f64,
    /// Largest relative standard error over the twelve coefficients.
    max_rel_se: f64,
    /// Root mean square of the relative deviations from the reference (actual errors, not standard errors:
    /// `_err` is one standard error everywhere in the toolkit).
    rms_rel_deviation: f64,
    /// Largest relative deviation from the reference.
    max_rel_deviation: f64,
    /// Relative standard errors of each coefficient.
    rel_se: [f64; 12],
}

fn measure(method: &str, r: &Quadrature, reference: &[f64; 12], seconds: f64, cpu: f64) -> Row {
    let est = r.named_coefficients();
    let mut rel_se = [0.0; 12];
    let (mut sq, mut max_err): (f64, f64) = (0.0, 0.0);
    for (k, ((_, e), rf)) in est.iter().zip(reference.iter()).enumerate() {
        rel_se[k] = e.err / rf.abs();
        let err = (e.value - rf).abs() / rf.abs();
        sq += err * err;
        max_err = max_err.max(err);
    }
    Row {
        method: method.to_string(),
        samples: r.samples_per_pair,
        seconds,
        cpu,
        max_rel_se: rel_se.iter().copied().fold(0.0, f64::max),
        rms_rel_deviation: (sq / 12.0).sqrt(),
        max_rel_deviation: max_err,
        rel_se,
    }
}

/// Least-squares slope and intercept of y against x.
fn fit(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let b = sxy / sxx;
    (b, my - b * mx)
}

/// Error against N and against CPU time, one series per method, as SVG and PNG under docs/figures/.
#[cfg(feature = "plot")]
fn figures(rows: &[Row], methods: &[String]) -> String {
    use enskog::report::plot::{Chart, Series, Style, write_chart};
    let series = |f: &dyn Fn(&Row) -> (f64, f64)| -> Vec<Series> {
        methods
            .iter()
            .map(|m| Series {
                label: m.clone(),
                points: rows.iter().filter(|r| &r.method == m).map(f).collect(),
                style: if m.starts_with("qmc") { Style::Dashed } else { Style::Line },
            })
            .collect()
    };
    let charts = [
        (
            "error-vs-samples",
            Chart {
                title: "Largest relative standard error of the twelve coefficients".into(),
                x_label: "collision samples per pair N".into(),
                y_label: "max relative standard error".into(),
                log_x: true,
                log_y: true,
                series: series(&|r| (r.samples as f64, r.max_rel_se)),
            },
        ),
        (
            "error-vs-time",
            Chart {
                title: "Largest relative standard error against one-core run time".into(),
                x_label: "wall seconds (one thread)".into(),
                y_label: "max relative standard error".into(),
                log_x: true,
                log_y: true,
                series: series(&|r| (r.seconds, r.max_rel_se)),
            },
        ),
        (
            "rms-error-vs-samples",
            Chart {
                title: "RMS relative error against the closed form (theta1 = theta2)".into(),
                x_label: "collision samples per pair N".into(),
                y_label: "rms relative error".into(),
                log_x: true,
                log_y: true,
                series: series(&|r| (r.samples as f64, r.rms_rel_deviation)),
            },
        ),
    ];
    let mut out = String::new();
    std::fs::create_dir_all("docs/figures").expect("docs/figures writable");
    for (stem, chart) in &charts {
        match write_chart(chart, &std::path::Path::new("docs/figures").join(stem)) {
            Ok(_) => writeln!(out, "![{}](figures/{stem}.svg)\n", chart.title).unwrap(),
            Err(e) => writeln!(out, "(figure {stem} not written: {e})\n").unwrap(),
        }
    }
    out
}

#[cfg(not(feature = "plot"))]
fn figures(_: &[Row], _: &[String]) -> String {
    "Figures need the `plot` feature; this build has none.\n".to_string()
}

/// The reference point of the report and its reference values.
struct Setup {
    quick: bool,
    p: CollisionParameters,
    chi1: f64,
    lambda: [f64; 2],
    /// The twelve reference coefficients: the exact engine's when built, else the closed form's.
    reference: [f64; 12],
    /// Seconds of the closed form.
    closed_seconds: f64,
    /// Largest relative deviation of the closed form from the reference.
    closed_vs_reference: f64,
    /// The exact engine's coefficients and seconds, when built.
    exact: Option<([f64; 12], f64)>,
}

impl Setup {
    fn new(quick: bool) -> Setup {
        let p = params(3, [1.0, 2.5], [1.0, 1.3], 0.35, [1.3, 1.6, 1.4], [0.85, 0.75, 0.8]);
        let chi1 = chi_for_ratio(&p, 1.0);
        let t = Instant::now();
        let closed_values = closed::at_chi1(&p, chi1).values();
        let closed_seconds = t.elapsed().as_secs_f64();
        // The exact engine, when built, is the reference; otherwise the closed form (right at theta1 = theta2).
        let exact = exact_reference(&p, chi1);
        let reference = exact.as_ref().map_or(closed_values, |e| e.0);
        let closed_vs_reference =
            closed_values.iter().zip(reference.iter()).map(|(c, r)| ((c - r) / r).abs()).fold(0.0, f64::max);
        Setup { quick, p, chi1, lambda: [0.1, -0.05], reference, closed_seconds, closed_vs_reference, exact }
    }
}

/// Run `estimate` on the one-thread pool and measure it as `method`.
fn timed(
    pool: &rayon::ThreadPool,
    setup: &Setup,
    method: String,
    estimate: impl FnOnce() -> enskog::Result<Quadrature> + Send,
) -> Row {
    let (t, c0) = (Instant::now(), cpu_seconds().unwrap_or(f64::NAN));
    let r = pool.install(estimate).expect("valid input");
    let s = t.elapsed().as_secs_f64();
    let cpu = cpu_seconds().unwrap_or(f64::NAN) - c0;
    eprintln!("{method} N={}: {s:.3} s", r.samples_per_pair);
    measure(&method, &r, &setup.reference, s, cpu)
}

/// Every MC variant at N = 2^13 … 2^23 (2^18 with `--quick`), then the QMC variants at 16 × 2^8 … 16 × 2^16
/// (16 × 2^12), seed 17.
fn measure_all(pool: &rayon::ThreadPool, setup: &Setup) -> Vec<Row> {
    let (p, chi1, lambda) = (&setup.p, setup.chi1, setup.lambda);
    let mut rows: Vec<Row> = Vec::new();
    let mc_sizes: Vec<u64> = (13..=if setup.quick { 18 } else { 23 }).step_by(1).map(|k| 1u64 << k).collect();
    for v in Variant::ALL {
        for &n in &mc_sizes {
            let cfg = monte_carlo::Config { samples: n, seed: 17, variant: v };
            rows.push(timed(pool, setup, format!("mc-{}", v.name()), || monte_carlo::estimate(p, chi1, lambda, &cfg)));
        }
    }
    let qmc_points: Vec<u64> = (8..=if setup.quick { 12 } else { 16 }).map(|k| 1u64 << k).collect();
    for v in [Variant::Hemisphere, Variant::Importance, Variant::Antithetic, Variant::Widened] {
        for &n in &qmc_points {
            let cfg = qmc::Config { samples: 16 * n, randomisations: Some(16), seed: 17, variant: v };
            rows.push(timed(pool, setup, format!("qmc-{}", v.name()), || qmc::estimate(p, chi1, lambda, &cfg)));
        }
    }
    rows
}

/// The introduction, the reference point and the table of every run (also as CSV rows).
fn runs_table(md: &mut String, csv: &mut Csv, setup: &Setup, rows: &[Row]) {
    let chi1 = setup.chi1;
    writeln!(md, "# Error of the collision-integral quadratures against run time").unwrap();
    writeln!(md).unwrap();
    writeln!(
        md,
        "Generated by `cargo run --release --bin error_vs_runtime` (src/bin/error_vs_runtime.rs){}. \
         One thread (rayon pool of 1), so seconds are per core; ratios below come from this one run.",
        if setup.quick { " with `--quick`" } else { "" }
    )
    .unwrap();
    writeln!(md).unwrap();
    writeln!(
        md,
        "Reference point: d = 3, m2/m1 = 2.5, sigma2/sigma1 = 1.3, x1 = 0.35, (g11, g22, g12) = (1.3, 1.6, 1.4), \
         (alpha11, alpha22, alpha12) = (0.85, 0.75, 0.8), theta1 = theta2 (chi1 = {chi1:.6}), lambda = (0.1, -0.05). \
         Reference values: {}."
    ,
        if setup.exact.is_some() {
            "the exact engine (`enskog::moments::exact`); the closed form at theta1 = theta2 agrees with it"
        } else {
            "the closed form (Appendix A) at theta1 = theta2, where the printed sums are known right; the exact engine is not built in"
        }
    )
    .unwrap();
    writeln!(md).unwrap();
    writeln!(md, "N is the number of collision samples per pair (three pairs: 11, 22, 12); QMC uses R = 16 randomisations of N/16 Sobol points. `max rel SE` is the largest relative standard error over the twelve coefficients, `rms rel deviation` and `max rel deviation` the actual relative errors against the reference (deviations, not standard errors).").unwrap();
    writeln!(md).unwrap();
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    writeln!(
        md,
        "Load average when the tables were written (2 shared cores; wall seconds include waiting for a core, \
         CPU seconds do not): `{}`.",
        load.trim()
    )
    .unwrap();
    writeln!(md).unwrap();
    writeln!(
        md,
        "| method | N | wall seconds | CPU seconds | collision samples/s (wall) | max rel SE | rms rel deviation | max rel deviation |"
    )
    .unwrap();
    writeln!(md, "|---|---:|---:|---:|---:|---:|---:|---:|").unwrap();
    let (closed_seconds, closed_vs_reference) = (setup.closed_seconds, setup.closed_vs_reference);
    writeln!(md, "| closed | - | {closed_seconds:.2e} | - | - | 0 | {closed_vs_reference:.1e} (max) | {closed_vs_reference:.1e} |")
        .unwrap();
    if let Some((_, seconds)) = &setup.exact {
        writeln!(md, "| exact | - | {seconds:.2e} | - | - | 0 | 0 (reference) | 0 |").unwrap();
    }
    for r in rows {
        let rate = 3.0 * r.samples as f64 / r.seconds;
        writeln!(
            md,
            "| {} | {} | {:.4} | {:.2} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
            r.method, r.samples, r.seconds, r.cpu, rate, r.max_rel_se, r.rms_rel_deviation, r.max_rel_deviation
        )
        .unwrap();
        let numbers = [r.seconds, r.cpu, rate, r.max_rel_se, r.rms_rel_deviation, r.max_rel_deviation];
        csv.row([r.method.clone(), r.samples.to_string()].into_iter().chain(numbers.iter().map(f64::to_string)));
    }
    writeln!(md).unwrap();
}

/// The methods of `rows`, in order of first appearance.
fn methods_of(rows: &[Row]) -> Vec<String> {
    let mut m: Vec<String> = rows.iter().map(|r| r.method.clone()).collect();
    m.dedup();
    m
}

/// The run of `method` with the largest N.
fn last<'a>(rows: &'a [Row], method: &str) -> &'a Row {
    rows.iter().rfind(|r| r.method == method).expect("rows")
}

/// Slopes, throughput, extrapolated time to 1e-4 and efficiency relative to plain MC, one row per method.
fn slopes_table(md: &mut String, rows: &[Row], methods: &[String]) {
    let plain = last(rows, "mc-plain");
    writeln!(md, "## Convergence slopes and cost").unwrap();
    writeln!(md).unwrap();
    writeln!(md, "Slopes are least-squares fits of log(error) against log(N) over all N above. Time to 1e-4 extrapolates the fitted max-rel-SE line to 1e-4 and scales the CPU time of the largest run linearly in N. Efficiency gain = (SE² × CPU time) of plain MC / (SE² × CPU time) of the method at the largest N (CPU time, not wall time, because the machine is shared), median and smallest over the twelve coefficients (zero-variance coefficients excluded from the minimum only if their SE is below 1e-12).").unwrap();
    writeln!(md).unwrap();
    writeln!(md, "| method | slope max rel SE | slope rms rel deviation | samples/s/core wall (largest N) | samples/s per CPU second (largest N) | one-core time to max rel SE 1e-4 | efficiency gain vs plain (median, min) |").unwrap();
    writeln!(md, "|---|---:|---:|---:|---:|---:|---|").unwrap();
    for m in methods {
        let pts: Vec<&Row> = rows.iter().filter(|r| &r.method == m).collect();
        let (b_se, a_se) = fit(&pts.iter().map(|r| ((r.samples as f64).ln(), r.max_rel_se.ln())).collect::<Vec<_>>());
        let (b_err, _) =
            fit(&pts.iter().map(|r| ((r.samples as f64).ln(), r.rms_rel_deviation.ln())).collect::<Vec<_>>());
        let l = last(rows, m);
        let n_target = ((1e-4f64).ln() - a_se) / b_se;
        let t_target = l.cpu * n_target.exp() / l.samples as f64;
        let mut gains: Vec<f64> = (0..12)
            .filter(|&k| l.rel_se[k] > 1e-12)
            .map(|k| (plain.rel_se[k].powi(2) * plain.cpu) / (l.rel_se[k].powi(2) * l.cpu))
            .collect();
        gains.sort_by(f64::total_cmp);
        let median = gains[gains.len() / 2];
        writeln!(
            md,
            "| {m} | {b_se:.3} | {b_err:.3} | {:.3e} | {:.3e} | {:.3e} s | {median:.3}, {:.3} |",
            3.0 * l.samples as f64 / l.seconds,
            3.0 * l.samples as f64 / l.cpu,
            t_target,
            gains[0]
        )
        .unwrap();
    }
    writeln!(md).unwrap();
}

/// Per-coefficient slopes of the relative standard error, and the relative standard error at the largest N.
fn coefficient_slopes_table(md: &mut String, rows: &[Row], methods: &[String]) {
    writeln!(
        md,
        "Per-coefficient slopes of the relative standard error, and the relative standard error at the largest N:"
    )
    .unwrap();
    writeln!(md).unwrap();
    write!(md, "| method |").unwrap();
    for n in enskog::moments::COEFFICIENT_NAMES {
        write!(md, " {n} |").unwrap();
    }
    writeln!(md).unwrap();
    writeln!(md, "|---|{}", "---|".repeat(12)).unwrap();
    for m in methods {
        let pts: Vec<&Row> = rows.iter().filter(|r| &r.method == m).collect();
        let l = last(rows, m);
        write!(md, "| {m} |").unwrap();
        for k in 0..12 {
            if l.rel_se[k] <= 1e-12 {
                write!(md, " exact ({:.0e}) |", l.rel_se[k]).unwrap();
                continue;
            }
            let (b, _) = fit(&pts.iter().map(|r| ((r.samples as f64).ln(), r.rel_se[k].ln())).collect::<Vec<_>>());
            write!(md, " {b:.2} ({:.1e}) |", l.rel_se[k]).unwrap();
        }
        writeln!(md).unwrap();
    }
    writeln!(md).unwrap();
}

/// z-scores (MC − closed)/SE of every coefficient, with a rounding floor of 1e-12 relative.
fn z_scores<'a>(r: &'a Quadrature, closed: &'a [f64; 12]) -> impl Iterator<Item = (&'static str, f64)> + 'a {
    r.named_coefficients().into_iter().zip(closed.iter()).map(|((name, e), cv)| {
        let floor = 1e-12 * cv.abs();
        (name, (e.value - cv) / (e.err.powi(2) + floor * floor).sqrt())
    })
}

/// Stiff and extreme cases: MC antithetic against the closed form, with the diagnostics.
fn stiff_cases_table(md: &mut String, pool: &rayon::ThreadPool, quick: bool) {
    writeln!(md, "## Stiff and extreme cases").unwrap();
    writeln!(md).unwrap();
    writeln!(md, "MC, antithetic variant (its Maxwellian parts are exact, so any bias shows), 2^20 collision samples per pair, seed 5; z = (MC − closed)/SE for each coefficient (the closed form is the audited Appendix; away from theta1 = theta2 it is itself under audit). `flagged` lists coefficients whose error bar the diagnostics mark as unreliable; `worst precision` is the largest relative uncertainty of a variance estimate (limit 0.5).").unwrap();
    writeln!(md).unwrap();
    writeln!(md, "| case | theta1/theta2 | max abs z | coefficient | worst precision | worst group share | flagged |")
        .unwrap();
    writeln!(md, "|---|---:|---:|---|---:|---:|---|").unwrap();
    let stiff: Vec<(&str, CollisionParameters, f64)> = vec![
        ("d=3, alpha=0.9", params(3, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.9; 3]), 1e4),
        ("d=3, alpha=0.9", params(3, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.9; 3]), 1e2),
        ("d=3, alpha=0.9", params(3, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.9; 3]), 1e-2),
        ("d=3, alpha=0.9", params(3, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.9; 3]), 1e-4),
        ("d=3, alpha=1e-3", params(3, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [1e-3; 3]), 1.0),
        ("d=2, alpha=1e-3", params(2, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [1e-3; 3]), 1.0),
        ("d=6, alpha=(0.8,0.7,0.9)", params(6, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.8, 0.7, 0.9]), 1.0),
        ("d=6, alpha=(0.8,0.7,0.9)", params(6, [1.0, 2.0], [1.0, 1.2], 0.5, [1.3, 1.4, 1.5], [0.8, 0.7, 0.9]), 1e3),
        ("m2/m1=1e3, d=3", params(3, [1.0, 1e3], [1.0, 1.0], 0.5, [1.2, 1.2, 1.2], [0.9; 3]), 1.0),
    ];
    let big = if quick { 1 << 16 } else { 1 << 20 };
    for (label, q, ratio) in &stiff {
        let c1 = chi_for_ratio(q, *ratio);
        let r = pool
            .install(|| {
                monte_carlo::estimate(
                    q,
                    c1,
                    [0.0, 0.0],
                    &monte_carlo::Config { samples: big, seed: 5, variant: Variant::Antithetic },
                )
            })
            .expect("valid input");
        let c = closed::at_chi1(q, c1).values();
        let (mut zmax, mut which) = (0.0f64, "");
        for (name, z) in z_scores(&r, &c) {
            if z.abs() > zmax.abs() {
                zmax = z;
                which = name;
            }
        }
        let flagged: Vec<&str> = r.warnings.iter().map(|w| w.split(':').next().unwrap_or("")).collect();
        writeln!(
            md,
            "| {label} | {ratio:e} | {zmax:.2} | {which} | {:.3} | {:.3} | {} |",
            r.worst_variance_precision,
            r.worst_dominance,
            if flagged.is_empty() { "-".to_string() } else { flagged.join(", ") }
        )
        .unwrap();
    }
    writeln!(md).unwrap();
}

/// Probe of the closed form away from theta1 = theta2 with many samples.
fn closed_form_probe_table(md: &mut String, pool: &rayon::ThreadPool, setup: &Setup) {
    let (p, lambda) = (&setup.p, setup.lambda);
    writeln!(md, "## Closed form away from theta1 = theta2").unwrap();
    writeln!(md).unwrap();
    let probe = if setup.quick { 1 << 18 } else { 1 << 22 };
    writeln!(md, "MC antithetic, {probe} collision samples per pair, seed 9, reference-point mixture; z-scores of MC − audited closed form for every coefficient.").unwrap();
    writeln!(md).unwrap();
    write!(md, "| theta1/theta2 |").unwrap();
    for n in enskog::moments::COEFFICIENT_NAMES {
        write!(md, " {n} |").unwrap();
    }
    writeln!(md).unwrap();
    writeln!(md, "|---|{}", "---:|".repeat(12)).unwrap();
    for ratio in [0.1, 0.3, 3.0, 10.0] {
        let c1 = chi_for_ratio(p, ratio);
        let r = pool
            .install(|| {
                monte_carlo::estimate(
                    p,
                    c1,
                    lambda,
                    &monte_carlo::Config { samples: probe, seed: 9, variant: Variant::Antithetic },
                )
            })
            .expect("valid input");
        let c = closed::at_chi1(p, c1).values();
        write!(md, "| {ratio} |").unwrap();
        for (_, z) in z_scores(&r, &c) {
            write!(md, " {z:.2} |").unwrap();
        }
        writeln!(md).unwrap();
    }
    writeln!(md).unwrap();
}

fn main() -> std::process::ExitCode {
    let quick = std::env::args().any(|a| a == "--quick");
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a one-thread pool");
    let setup = Setup::new(quick);
    let rows = measure_all(&pool, &setup);
    let methods = methods_of(&rows);

    let mut md = String::new();
    let mut csv = Csv::new([
        "method",
        "samples_per_pair",
        "wall_seconds",
        "cpu_seconds",
        "collision_samples_per_second",
        "max_rel_se",
        "rms_rel_deviation",
        "max_rel_deviation",
    ]);
    runs_table(&mut md, &mut csv, &setup, &rows);
    slopes_table(&mut md, &rows, &methods);
    coefficient_slopes_table(&mut md, &rows, &methods);
    stiff_cases_table(&mut md, &pool, quick);
    closed_form_probe_table(&mut md, &pool, &setup);
    writeln!(md, "## Figures").unwrap();
    writeln!(md).unwrap();
    writeln!(md, "{}", figures(&rows, &methods)).unwrap();
    writeln!(md, "Data: `docs/error-vs-runtime.csv`.").unwrap();

    std::fs::create_dir_all("docs").expect("docs/ writable");
    std::fs::write("docs/error-vs-runtime.md", md).expect("write docs/error-vs-runtime.md");
    std::fs::write("docs/error-vs-runtime.csv", csv.render()).expect("write docs/error-vs-runtime.csv");
    eprintln!("wrote docs/error-vs-runtime.md and docs/error-vs-runtime.csv");
    std::process::ExitCode::SUCCESS
}
