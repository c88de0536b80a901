//! CPU time (`common/cpu_time.rs`) of the exact engine: all twelve coefficients (f64 API, the Monte Carlo
//! reference) and one full rational expansion.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};

#[path = "common/cpu_time.rs"]
mod cpu_time;
use cpu_time::CpuTime;
use enskog::mixture::CollisionParameters;
use enskog::mixture::appendix_prefactor;
use enskog::moments::exact::{self, sample};

fn parameters(d: usize) -> CollisionParameters {
    let (m1, m2) = (1.0, 2.7);
    let mbar = m1 * m2 / (m1 + m2);
    CollisionParameters {
        dimension: d,
        prefactor: appendix_prefactor(d),
        x: [0.3, 0.7],
        big_m: [m1 / mbar, m2 / mbar],
        mu: [[0.5, m1 / (m1 + m2)], [m2 / (m1 + m2), 0.5]],
        g: [[1.3, 1.1], [1.1, 1.7]],
        size_factor: [[0.8, 1.0], [1.0, 1.3]],
        alpha: [[0.7, 0.8], [0.8, 0.9]],
    }
}

fn bench(c: &mut Criterion<CpuTime>) {
    for d in [2, 3, 6] {
        let p = parameters(d);
        c.bench_function(&format!("exact twelve coefficients f64 d={d}"), |b| {
            b.iter(|| exact::coefficients(black_box(&p), black_box(1.2)))
        });
    }
    let p = parameters(3);
    c.bench_function("exact moments f64 d=3 (with dropped terms)", |b| {
        b.iter(|| exact::moments(black_box(&p), black_box(1.2), black_box([0.05, -0.03])))
    });
    let mut rng = sample::SplitMix(7);
    let (q, theta) = sample::point(&mut rng, 3);
    let mut g = c.benchmark_group("rational");
    g.sample_size(10);
    g.bench_function("exact full expansion BigRational d=3 random point", |b| {
        b.iter(|| exact::expansion(black_box(&q), black_box(&theta)).unwrap())
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(CpuTime);
    targets = bench
}
criterion_main!(benches);
