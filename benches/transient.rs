//! Cost of one transient run (Fig. 1 scene, paper start, 25 log-spaced samples to the steady state) by method
//! and tolerance; and the stiff tracer start (m1/m2 = 1e3, alpha = 0.05, x1 = 1e-6, T(0) = 1e-4 T_s).
//! The accuracy side of the trade-off is measured by `cargo run --release --example transient_cost`.

use criterion::{Criterion, criterion_group, criterion_main};
use enskog::scene::Scene;
use enskog::steady::{self, Approximation};
use enskog::transient::{self, Initial, Integrator, Options};

const TRACER: &str = "dimension = 3\nvolume_fraction = 0.00785\n[[species]]\nmass = 1000.0\ndiameter = 0.01\n\
mole_fraction = 1e-6\n[[species]]\nmass = 1.0\ndiameter = 0.01\nmole_fraction = 0.999999\n[restitution]\nalpha = 0.05\n\
[bath]\ngamma_b = 0.1\nxi_b2 = 0.2\nbeta = 1.0\nlambda = 2.0\n[contact]\nmodel = \"bmcsl\"\n";

fn bench(c: &mut Criterion) {
    let fig1 = Scene::default_scene().to_model().unwrap();
    let until = transient::default_until(&fig1, &Initial::PAPER).unwrap();
    let times = transient::log_times(until, 25, 6.0);
    let mut group = c.benchmark_group("transient_fig1");
    for method in [Integrator::Radau5, Integrator::Bdf, Integrator::Dop853] {
        for tol in [1e-6, 1e-10] {
            let options = Options { method, rtol: tol, atol: tol * 1e-2, ..Options::default() };
            group.bench_function(format!("{method:?}/rtol={tol:e}"), |b| {
                b.iter(|| transient::run(&fig1, &Initial::PAPER, &times, &options).unwrap())
            });
        }
    }
    group.finish();

    let tracer = Scene::from_toml(TRACER).unwrap().to_model().unwrap();
    let t_s = steady::solve(&tracer, Approximation::Sonine).unwrap().temperature.unwrap();
    let start = Initial { temperature: 1e-4 * t_s, ..Initial::PAPER };
    let times = transient::log_times(transient::default_until(&tracer, &start).unwrap(), 25, 6.0);
    let mut group = c.benchmark_group("transient_stiff_tracer");
    for method in [Integrator::Radau5, Integrator::Bdf] {
        let options = Options { method, ..Options::default() };
        group.bench_function(format!("{method:?}/rtol=1e-10"), |b| {
            b.iter(|| transient::run(&tracer, &start, &times, &options).unwrap())
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(300))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
