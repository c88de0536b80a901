//! Cost against accuracy of the transient integrators: for each method and tolerance, the error of the whole
//! sampled path against a very tight reference, and the run time. Prints a Markdown table (docs/transient.md).
//!
//! `cargo run --release --example transient_cost` (times are medians of repeated runs on a shared machine).

use std::time::{Duration, Instant};

use enskog::model::Model;
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};
use enskog::transient::{self, Initial, Integrator, Options, Path};

const TRACER: &str = "dimension = 3\nvolume_fraction = 0.00785\n[[species]]\nmass = 1000.0\ndiameter = 0.01\n\
mole_fraction = 1e-6\n[[species]]\nmass = 1.0\ndiameter = 0.01\nmole_fraction = 0.999999\n[restitution]\nalpha = 0.05\n\
[bath]\ngamma_b = 0.1\nxi_b2 = 0.2\nbeta = 1.0\nlambda = 2.0\n[contact]\nmodel = \"bmcsl\"\n";

/// Max over samples of |d ln T|, |d chi1|, |d lambda1|, |d lambda2|.
fn error(a: &Path, b: &Path) -> f64 {
    a.samples
        .iter()
        .zip(&b.samples)
        .map(|(x, y)| {
            [(x.temperature / y.temperature).ln(), x.chi1 - y.chi1, x.lambda1 - y.lambda1, x.lambda2 - y.lambda2]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()))
        })
        .fold(0.0, f64::max)
}

/// Median wall time of repeated runs (at least 5 runs and 0.3 s).
fn time(f: impl Fn() -> Option<Path>) -> Duration {
    let mut runs = Vec::new();
    let start = Instant::now();
    while runs.len() < 5 || start.elapsed() < Duration::from_millis(300) {
        let t = Instant::now();
        let _ = f();
        runs.push(t.elapsed());
        if runs.len() >= 2000 {
            break;
        }
    }
    runs.sort();
    runs[runs.len() / 2]
}

fn table(name: &str, model: &Model, start: &Initial, reference: (Integrator, f64), methods: &[Integrator]) {
    let until = transient::default_until(model, start).unwrap();
    let times = transient::log_times(until, 25, 6.0);
    let options = |method, tol: f64| Options { method, rtol: tol, atol: tol * 1e-2, max_steps: 2_000_000 };
    let reference_path = transient::run(model, start, &times, &options(reference.0, reference.1)).unwrap();
    println!("\n{name}: until t/t0 = {until:.4e}, 25 samples; reference {:?} at rtol {:e}\n", reference.0, reference.1);
    println!("| method | rtol | max path error | median time | steps | rejected | RHS | Jacobians |");
    println!("|---|---|---|---|---|---|---|---|");
    for &method in methods {
        for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12] {
            let o = options(method, tol);
            match transient::run(model, start, &times, &o) {
                Ok(p) => {
                    let t = time(|| transient::run(model, start, &times, &o).ok());
                    let s = p.statistics;
                    println!(
                        "| {method:?} | {tol:.0e} | {:.2e} | {:.3} ms | {} | {} | {} | {} |",
                        error(&p, &reference_path),
                        t.as_secs_f64() * 1e3,
                        s.steps,
                        s.rejected_steps,
                        s.function_evaluations,
                        s.jacobian_evaluations
                    );
                }
                Err(e) => println!("| {method:?} | {tol:.0e} | error: {e} | | | | | |"),
            }
        }
    }
}

fn main() {
    let fig1 = Scene::default_scene().to_model().unwrap();
    // Cross-check of the two tight references on the non-stiff Fig. 1 path.
    let until = transient::default_until(&fig1, &Initial::PAPER).unwrap();
    let times = transient::log_times(until, 25, 6.0);
    let tight = |method| {
        transient::run(
            &fig1,
            &Initial::PAPER,
            &times,
            &Options { method, rtol: 1e-14, atol: 1e-16, max_steps: 2_000_000 },
        )
        .unwrap()
    };
    let (dop, bdf) = (tight(Integrator::Dop853), tight(Integrator::Bdf));
    println!("references at rtol 1e-14 on Fig. 1: DOP853 vs BDF max path difference {:.2e}", error(&dop, &bdf));
    table(
        "Fig. 1 scene, paper start (T = T0, chi1 = 1, lambda_i = 0.3)",
        &fig1,
        &Initial::PAPER,
        (Integrator::Dop853, 1e-14),
        &[Integrator::Radau5, Integrator::Bdf, Integrator::Dop853],
    );
    let tracer = Scene::from_toml(TRACER).unwrap().to_model().unwrap();
    let t_s = steady::solve(&tracer, Approximation::Sonine).unwrap().temperature.unwrap();
    table(
        "stiff tracer: m1/m2 = 1e3, alpha = 0.05, x1 = 1e-6, T(0) = 1e-4 T_s",
        &tracer,
        &Initial { temperature: 1e-4 * t_s, ..Initial::PAPER },
        (Integrator::Bdf, 1e-13),
        &[Integrator::Radau5, Integrator::Bdf, Integrator::Dop853],
    );
}
