//! Time of the closed forms beyond the first Sonine approximation (src/moments/nonlinear.rs,
//! src/moments/sonine2.rs), in f64 and with a dual number carrying the derivative in chi_1, next to the
//! Appendix A coefficients they extend; and (feature `ode`) one transient run of the Fig. 1 mixture to its
//! steady state with each closure (`transient::run_with`). Run: `cargo bench --bench beyond_sonine`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use enskog::moments::{closed, nonlinear, sonine2};
use enskog::scene::Scene;
use num_dual::{Dual64, DualSVec64};

fn bench(c: &mut Criterion) {
    let p = Scene::default_scene().to_model().unwrap().collision_parameters();
    let (chi1, lambda, a3) = (1.1, [-0.012, -0.041], [-0.001, -0.008]);
    let (nl, s2) = (nonlinear::Nonlinear::new(&p), sonine2::Sonine2::new(&p));
    let mut g = c.benchmark_group("beyond_sonine");
    g.bench_function("build Nonlinear + Sonine2 closures (once per model)", |b| {
        b.iter(|| (nonlinear::Nonlinear::new(black_box(&p)), sonine2::Sonine2::new(black_box(&p))))
    });
    g.bench_function("appendix twelve coefficients f64", |b| {
        b.iter(|| closed::at_chi1(black_box(&p), black_box(chi1)))
    });
    g.bench_function("nonlinear moments f64", |b| b.iter(|| nl.moments(black_box(chi1), black_box(lambda))));
    g.bench_function("sonine2 moments f64", |b| {
        b.iter(|| s2.moments(black_box(chi1), black_box(lambda), black_box(a3)))
    });
    let dc = Dual64::from_re(chi1).derivative();
    let dl = lambda.map(Dual64::from_re);
    let da = a3.map(Dual64::from_re);
    g.bench_function("nonlinear moments Dual64", |b| b.iter(|| nl.moments(black_box(dc), black_box(dl))));
    g.bench_function("sonine2 moments Dual64", |b| b.iter(|| s2.moments(black_box(dc), black_box(dl), black_box(da))));
    // the full Jacobian of the second-Sonine moments in (chi1, lambda, a3): one evaluation with 5 directions
    type D5 = DualSVec64<5>;
    let seed = |k: usize, v: f64| D5::from_re(v).derivative(k);
    let (jc, jl, ja) = (seed(0, chi1), [seed(1, lambda[0]), seed(2, lambda[1])], [seed(3, a3[0]), seed(4, a3[1])]);
    g.bench_function("sonine2 moments DualSVec64<5> (full Jacobian)", |b| {
        b.iter(|| s2.moments(black_box(jc), black_box(jl), black_box(ja)))
    });
    g.finish();
}

/// The transient problem of Fig. 1 (paper's start, default run length, 25 samples, Radau5) with the paper's,
/// the non-linear and the second-Sonine closures: what the larger state (6 components) costs the ODE.
#[cfg(feature = "ode")]
fn transient(c: &mut Criterion) {
    use enskog::steady::Approximation;
    use enskog::transient::{self, Initial, Options};
    let model = Scene::default_scene().to_model().unwrap();
    let until = transient::default_until(&model, &Initial::PAPER).unwrap();
    let times = transient::log_times(until, 25, 6.0);
    let mut g = c.benchmark_group("beyond_sonine_transient");
    g.sample_size(20);
    for approximation in [Approximation::Sonine, Approximation::SonineNonlinear, Approximation::Sonine2] {
        g.bench_function(format!("fig1 radau5 {approximation:?}"), |b| {
            b.iter(|| {
                transient::run_with(black_box(&model), approximation, &Initial::PAPER, &times, &Options::default())
                    .unwrap()
            })
        });
    }
    g.finish();
}

#[cfg(not(feature = "ode"))]
fn transient(_: &mut Criterion) {}

/// The Sonine series (`--approximation sonine-n --order K`): a cold steady solve at the Fig. 1 state (model,
/// closure and its per-mixture tables built in every iteration, the (d, K) tables cached per process as the
/// CLI has them after its first use), next to the second Sonine's cold solve in the same run; and the (d, K)
/// table build itself (double-double, once per process).
fn series(c: &mut Criterion) {
    use enskog::moments::double_double::DoubleDouble;
    use enskog::moments::pair_tables::PairTables;
    use enskog::newton::NewtonOptions;
    use enskog::steady::{self, Approximation};
    let model = Scene::default_scene().to_model().unwrap();
    let mut g = c.benchmark_group("sonine_n");
    g.sample_size(20);
    g.bench_function("cold steady solve sonine2", |b| {
        b.iter(|| steady::solve(black_box(&model), Approximation::Sonine2).unwrap())
    });
    for order in [2, 4, 6, 8] {
        let _ = enskog::moments::pair_tables::cached(3, order);
        g.bench_function(format!("cold steady solve sonine-n K = {order}"), |b| {
            b.iter(|| {
                steady::solve_order(black_box(&model), Approximation::SonineN, Some(order), &NewtonOptions::default())
                    .unwrap()
            })
        });
    }
    for order in [4, 6] {
        g.bench_function(format!("(d, K) = (3, {order}) tables, double-double"), |b| {
            b.iter(|| PairTables::<DoubleDouble>::build(3, black_box(order)))
        });
    }
    g.finish();
}

criterion_group!(benches, bench, transient, series);
criterion_main!(benches);
