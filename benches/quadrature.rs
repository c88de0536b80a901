//! Throughput of the collision-integral quadrature, in collision samples per CPU second (process CPU time,
//! `common/cpu_time.rs`, so that waiting for a core on a shared machine does not count): every variant of the
//! Monte Carlo estimator and the randomised QMC, on a one-thread rayon pool.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

#[path = "common/cpu_time.rs"]
mod cpu_time;
use cpu_time::CpuTime;
use enskog::moments::monte_carlo::{self, Variant};
use enskog::moments::qmc;
use enskog::scene::Scene;

/// Collision samples per pair per iteration; three pairs per sample set.
const SAMPLES: u64 = 1 << 17;

fn bench(c: &mut Criterion<CpuTime>) {
    let model = Scene::default_scene().to_model().unwrap();
    let p = model.collision_parameters();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let mut group = c.benchmark_group("quadrature_one_core");
    group.sample_size(10);
    group.measurement_time(std::time::Duration::from_secs(4));
    group.throughput(Throughput::Elements(3 * SAMPLES));
    for v in Variant::ALL {
        group.bench_function(format!("mc_{}", v.name()), |b| {
            b.iter(|| {
                pool.install(|| {
                    monte_carlo::estimate(
                        &p,
                        0.9,
                        [0.1, -0.05],
                        &monte_carlo::Config { samples: SAMPLES, seed: 1, variant: v },
                    )
                    .unwrap()
                })
            })
        });
    }
    for v in [Variant::Hemisphere, Variant::Antithetic, Variant::Widened] {
        group.bench_function(format!("qmc_{}", v.name()), |b| {
            b.iter(|| {
                pool.install(|| {
                    qmc::estimate(
                        &p,
                        0.9,
                        [0.1, -0.05],
                        &qmc::Config { samples: SAMPLES, randomisations: None, seed: 1, variant: v },
                    )
                    .unwrap()
                })
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(CpuTime);
    targets = bench
}
criterion_main!(benches);
