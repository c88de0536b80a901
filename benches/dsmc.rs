//! DSMC throughput (`cargo bench --bench dsmc`): collisions per CPU-second end to end on the path `enskog dsmc`
//! takes (scene file -> `Scene::dsmc_spec` -> `dsmc::run_with`, the exact-in-time engine with the exact bath
//! and no `dt`, and the kick), of the collision step alone and of
//! whole sampling intervals at the default dt, the two-core speed-up of two replicas, and the bath's normal
//! deviates (the 32-bit-word ziggurat against rand_distr's `StandardNormal`). CPU time is process
//! CPU time (`clock_gettime(CLOCK_PROCESS_CPUTIME_ID)`, all threads): the machine is shared.

use std::time::Instant;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use enskog::dsmc::collide::Collider;
use enskog::dsmc::state::State;
use enskog::dsmc::{self, AnyEngine, Spec};
use enskog::run::Replica;
use enskog::scene::{DsmcRecord, Scene};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

#[path = "common/cpu_time.rs"]
mod cpu_time;
use cpu_time::process_cpu as cpu_now;

/// The Fig. 1 scene with a `[dsmc]` table of N particles at step dt (t0).
fn fig1(particles: usize, dt: f64, replicas: usize, duration: f64) -> Spec {
    let mut s = Scene::default_scene();
    s.dsmc = Some(DsmcRecord {
        particles,
        dt,
        equilibration: 0.0,
        duration,
        sample_every: 1.0,
        replicas,
        ..Default::default()
    });
    s.dsmc_spec().unwrap()
}

/// End to end as `enskog dsmc scenes/dsmc-fig1.toml` runs it (N = 10^4, one replica of 60 t0 after 10 t0, one
/// thread): the scene file read and validated, the spec built, `dsmc::run_with` under a silent control (the
/// CLI's call), for `bath_step = "exact"` without `dt` and for `"kick"` at dt = 0.05 t0. Throughput: the
/// collisions of one run.
fn cli_path(c: &mut Criterion) {
    use enskog::run::Control;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/dsmc-fig1.toml");
    // The scene text with a shorter run, one replica, no `dt` (the default window; the kick interval 0.05 t0).
    let text_of = |bath_step: &str| {
        let text = std::fs::read_to_string(&path).unwrap();
        text.lines()
            .filter(|l| !l.starts_with("dt ="))
            .map(|l| match l.split(" =").next() {
                Some("replicas") => "replicas = 1".to_string(),
                Some("duration") => "duration = 60.0".to_string(),
                Some("equilibration") => "equilibration = 10.0".to_string(),
                Some("bath_step") => format!("bath_step = \"{bath_step}\""),
                _ => l.to_string(),
            })
            .collect::<Vec<_>>()
            .join("\n")
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let mut g = c.benchmark_group("dsmc");
    g.sample_size(10);
    for bath_step in ["exact", "kick"] {
        let text = text_of(bath_step);
        let once = || {
            let spec = Scene::from_toml(&text).unwrap().dsmc_spec().unwrap();
            pool.install(|| dsmc::run_with(&spec, None, &Control::silent()).unwrap())
        };
        let collisions = once().0.collisions;
        g.throughput(Throughput::Elements(collisions));
        g.bench_function(format!("cli_path_fig1_{bath_step}_cpu"), |bench| {
            bench.iter_custom(|iters| {
                let start = cpu_now();
                for _ in 0..iters {
                    std::hint::black_box(once());
                }
                cpu_now() - start
            })
        });
    }
    g.finish();
}

fn collide(c: &mut Criterion) {
    let spec = fig1(10_000, 0.05, 1, 1.0);
    let mut collider = Collider::new(&spec);
    // Near the steady state: Maxwellians at T_1 = 0.278, T_2 = 0.300 (DSMC values of the Fig. 1 state).
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut a: State<3> = State::maxwellian(spec.counts, spec.mass, 0.278, &mut rng);
    let b: State<3> = State::maxwellian(spec.counts, spec.mass, 0.300, &mut rng);
    a.v[1] = b.v[1].clone();
    a.refresh_bounds();
    // About 1.5 collisions per particle per interval.
    let interval = 0.5;
    let mut probe = a.clone();
    let probe_tally = collider.advance(&mut probe, &mut rng, interval);
    let per_call = probe_tally.collisions;
    let mut g = c.benchmark_group("dsmc");
    g.throughput(Throughput::Elements(per_call));
    g.bench_function("collision_step_cpu", |bench| {
        bench.iter_custom(|iters| {
            let mut state = a.clone();
            let start = cpu_now();
            for _ in 0..iters {
                std::hint::black_box(collider.advance(&mut state, &mut rng, interval));
            }
            cpu_now() - start
        })
    });
    g.finish();
    println!(
        "collision step: {per_call} collisions per call, {:.3} candidates per collision (N = 10^4, Fig. 1 state)",
        probe_tally.candidates as f64 / per_call as f64
    );
}

fn intervals(c: &mut Criterion) {
    let mut g = c.benchmark_group("dsmc");
    for dt in [0.05, 0.1] {
        let spec = fig1(10_000, dt, 1, 1000.0);
        let mut probe = AnyEngine::new(&spec, 0).unwrap();
        // Relax first; then count the collisions of 20 intervals.
        for _ in 0..50 {
            probe.advance().unwrap();
        }
        let engine = probe.clone();
        let before = engine_collisions(&probe);
        for _ in 0..20 {
            probe.advance().unwrap();
        }
        let per = (engine_collisions(&probe) - before) / 20;
        g.throughput(Throughput::Elements(per));
        g.bench_function(format!("sampling_interval_dt{dt}_cpu"), |bench| {
            bench.iter_custom(|iters| {
                let mut e = engine.clone();
                let start = cpu_now();
                for _ in 0..iters {
                    std::hint::black_box(e.advance().unwrap());
                }
                cpu_now() - start
            })
        });
    }
    g.finish();
}

/// Collisions so far, from a finished copy of the replica.
fn engine_collisions(e: &AnyEngine) -> u64 {
    e.clone().finish().unwrap().collisions
}

fn two_cores(c: &mut Criterion) {
    let spec = fig1(10_000, 0.05, 2, 20.0);
    let mut g = c.benchmark_group("dsmc");
    g.sample_size(10);
    for threads in [1usize, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        g.bench_function(format!("two_replicas_{threads}_threads_wall"), |bench| {
            bench.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    std::hint::black_box(pool.install(|| dsmc::run(&spec).unwrap()));
                }
                start.elapsed()
            })
        });
    }
    g.finish();
}

/// Nanoseconds per standard normal deviate from the replica's ChaCha8 stream: `dsmc::gaussian::Ziggurat`
/// (one 32-bit word each) against rand_distr's `StandardNormal` (one 64-bit word each).
fn normal_deviates(c: &mut Criterion) {
    use enskog::dsmc::gaussian::Ziggurat;
    use rand_distr::{Distribution, StandardNormal};
    let mut g = c.benchmark_group("dsmc");
    let n = 10_000u64;
    g.throughput(Throughput::Elements(n));
    let z = Ziggurat::get();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    g.bench_function("normal_ziggurat32_cpu", |bench| {
        bench.iter_custom(|iters| {
            let start = cpu_now();
            for _ in 0..iters {
                let mut s = 0.0;
                for _ in 0..n {
                    s += z.sample(&mut rng);
                }
                std::hint::black_box(s);
            }
            cpu_now() - start
        })
    });
    g.bench_function("normal_rand_distr_cpu", |bench| {
        bench.iter_custom(|iters| {
            let start = cpu_now();
            for _ in 0..iters {
                let mut s = 0.0;
                for _ in 0..n {
                    let x: f64 = StandardNormal.sample(&mut rng);
                    s += x;
                }
                std::hint::black_box(s);
            }
            cpu_now() - start
        })
    });
    g.finish();
}

criterion_group!(benches, cli_path, collide, intervals, two_cores, normal_deviates);
criterion_main!(benches);
