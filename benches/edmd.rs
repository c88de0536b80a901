//! EDMD performance: `cargo bench --bench edmd`. Groups `elastic`, `kicked_cpu`, `cpu_*` measure process CPU
//! time on one thread; `kicked_wall`, `wall_*` measure wall time on 1 and 2 threads (the 2-core speed-up).
//!
//! * `elastic/phi=...`: N = 8000 elastic spheres, no bath, 2 windows of 2 time units each, from an
//!   equilibrated state; throughput = collisions (deterministic for the fixed seed, counted beforehand).
//! * `kicked/...`: N = 8000, phi = 0.2, alpha = 0.85, kick interval 0.01 (code units sigma sqrt(m/T)), the bath
//!   scaled so that T is close to 1; one iteration = 100 windows = 1 unit of simulated time, on 1 and 2 threads.
//! * `kick_pass`: the kick of eqs. (v1)-(v2) alone; throughput = particles.
//! * `rebuild`: the bulk re-prediction of all particles and the heapify; throughput = particles.

use criterion::measurement::Measurement;
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
#[path = "common/cpu_time.rs"]
mod cpu_time;
use cpu_time::CpuTime;
use enskog::bath::{Bath, NoiseKind};
use enskog::edmd::kick::{CHUNK, kick};
use enskog::edmd::{Config, Simulation};
use enskog::mixture::Species;

const N: usize = 8000;

fn mono(phi: f64, alpha: f64, window: f64) -> Config {
    Config::new(3, vec![Species { mass: 1.0, diameter: 1.0 }], vec![N], vec![alpha], phi, window).unwrap()
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
}

fn elastic(c: &mut Criterion<CpuTime>) {
    let one = pool(1);
    let mut g = c.benchmark_group("elastic");
    g.sample_size(10);
    for phi in [0.2, 0.1, 0.00785] {
        let sim = one.install(|| {
            let mut s = Simulation::new(mono(phi, 1.0, 2.0), 0).unwrap();
            while s.counters.collisions < 20 * N as u64 {
                s.step().unwrap();
            }
            s
        });
        let mut probe = sim.clone();
        one.install(|| {
            probe.step().unwrap();
            probe.step().unwrap();
        });
        let coll = probe.counters.collisions - sim.counters.collisions;
        g.throughput(Throughput::Elements(coll));
        g.bench_function(format!("phi={phi}"), |b| {
            b.iter_batched(
                || sim.clone(),
                |mut s| {
                    one.install(|| {
                        s.step().unwrap();
                        s.step().unwrap();
                    });
                    s
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

/// The kicked scene, equilibrated; the bath's xi_b^2 chosen so that the steady T is near 1.
fn kicked_sim() -> Simulation {
    let mut cfg = mono(0.2, 0.85, 0.01);
    cfg.bath = Some(Bath { gamma_b: 0.1, xi_b2: 0.5, beta: 1.0, lambda: 2.0 });
    cfg.noise = NoiseKind::Gaussian;
    let mut s = Simulation::new(cfg, 0).unwrap();
    for _ in 0..3000 {
        s.step().unwrap();
    }
    s
}

fn kicked<M: Measurement>(c: &mut Criterion<M>, name: &str, threads: &[usize]) {
    let sim = pool(1).install(kicked_sim);
    eprintln!(
        "kicked scene: T = {:.4} after {} kicks, {} collisions, {} crossings, (list builds, hot now) = {:?}",
        sim.estimate([&sim.sample()]).temperature,
        sim.counters.kicks,
        sim.counters.collisions,
        sim.counters.crossings,
        sim.list_stats()
    );
    let mut g = c.benchmark_group(name);
    g.sample_size(10);
    for &threads in threads {
        let p = pool(threads);
        g.bench_function(format!("unit_time/threads={threads}"), |b| {
            b.iter_batched(
                || sim.clone(),
                |mut s| {
                    p.install(|| {
                        for _ in 0..100 {
                            s.step().unwrap();
                        }
                    });
                    s
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

fn kick_pass<M: Measurement>(c: &mut Criterion<M>, name: &str, threads: &[usize]) {
    let sim = pool(1).install(kicked_sim);
    let bath = sim.config.bath.unwrap();
    let (a, s) = bath.kick_factors(1.0, 0.01);
    let mut g = c.benchmark_group(format!("{name}kick_pass"));
    g.throughput(Throughput::Elements(N as u64));
    for &threads in threads {
        let p = pool(threads);
        let mut particles = sim.state.particles.clone();
        let mut rngs: Vec<_> =
            (0..N.div_ceil(CHUNK)).map(|k| enskog::edmd::streams::replica_rng(1, 0, k as u64 + 1)).collect();
        g.bench_function(format!("threads={threads}"), |b| {
            b.iter(|| p.install(|| kick(3, &mut particles, &[a], &[s], NoiseKind::Gaussian, &mut rngs)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group(format!("{name}rebuild"));
    g.throughput(Throughput::Elements(N as u64));
    for &threads in threads {
        let p = pool(threads);
        let mut s = sim.clone();
        g.bench_function(format!("threads={threads}"), |b| b.iter(|| p.install(|| s.rebuild_queue())));
    }
    g.finish();
}

/// The path of `enskog md SCENE`: the run specification the scene layer builds, advanced segment by segment
/// by the replica driver's [`MdReplica`] (samples read between events, windows chosen by the spec); throughput
/// = collisions of the measured segments. `cli_path/elastic` is `scenes/md-elastic.toml` (N = 8788, phi = 0.2,
/// elastic, no bath), `cli_path/kicked` is `scenes/md-kicked.toml` (one segment = 10 kicks = 0.1 time units),
/// `cli_path/dilute` is `scenes/md-dilute.toml` (N = 8000, phi = 0.00785, one segment = 20 kicks = 0.2 t0).
fn cli_path(c: &mut Criterion<CpuTime>) {
    use enskog::edmd::MdReplica;
    use enskog::run::Replica;
    let one = pool(1);
    let mut g = c.benchmark_group("cli_path");
    g.sample_size(10);
    for (name, file, warm, segments) in [
        ("elastic", "scenes/md-elastic.toml", 20, 2),
        ("kicked", "scenes/md-kicked.toml", 100, 10),
        ("dilute", "scenes/md-dilute.toml", 100, 5),
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let scene = enskog::scene::Scene::from_path(&path).unwrap();
        let spec = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
        let rep = one.install(|| {
            let mut r = MdReplica::start(&spec, 0).unwrap();
            for _ in 0..warm {
                r.advance().unwrap();
            }
            r
        });
        let mut probe = rep.clone();
        one.install(|| {
            (0..segments).for_each(|_| {
                probe.advance().unwrap();
            })
        });
        g.throughput(Throughput::Elements(probe.sim.counters.collisions - rep.sim.counters.collisions));
        g.bench_function(name, |b| {
            b.iter_batched(
                || rep.clone(),
                |mut r| {
                    one.install(|| {
                        (0..segments).for_each(|_| {
                            r.advance().unwrap();
                        })
                    });
                    r
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

fn cpu_single(c: &mut Criterion<CpuTime>) {
    cli_path(c);
    elastic(c);
    kicked(c, "kicked_cpu", &[1]);
    kick_pass(c, "cpu_", &[1]);
}

/// Wall time on 1 and 2 threads: the speed-up from the second core (meaningful only on an idle machine).
fn wall_threads(c: &mut Criterion) {
    kicked(c, "kicked_wall", &[1, 2]);
    kick_pass(c, "wall_", &[1, 2]);
}

criterion_group! { name = cpu; config = Criterion::default().with_measurement(CpuTime); targets = cpu_single }
criterion_group!(wall, wall_threads);
criterion_main!(cpu, wall);
