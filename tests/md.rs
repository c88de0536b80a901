//! Validation of the event-driven MD engine (fast tests; the long ones are `#[ignore]`, see docs/md.md).

use enskog::bath::{Bath, NoiseKind};
use enskog::edmd::collision::{contact_time, resolve};
use enskog::edmd::{Config, Simulation};
use enskog::mixture::Species;
use enskog::pair_correlation::{carnahan_starling, henderson};
use enskog::run::Control;
use enskog::stats::Estimate;

fn mono(d: usize, n: usize, phi: f64, alpha: f64, window: f64) -> Config {
    Config::new(d, vec![Species { mass: 1.0, diameter: 1.0 }], vec![n], vec![alpha], phi, window).unwrap()
}

fn run_collisions(sim: &mut Simulation, target: u64) {
    while sim.counters.collisions < target {
        sim.step().unwrap();
    }
}

#[test]
fn single_collision_loses_the_stated_energy_and_conserves_momentum() {
    let (mi, mj, alpha) = (4.0, 1.0, 0.7);
    let mut vi = [0.3, -0.2, 0.1];
    let mut vj = [-0.5, -0.4, 0.2];
    let r = [0.6, 0.8, 0.0];
    let e0 = 0.5 * mi * vi.iter().map(|x| x * x).sum::<f64>() + 0.5 * mj * vj.iter().map(|x| x * x).sum::<f64>();
    let p0: Vec<f64> = (0..3).map(|a| mi * vi[a] + mj * vj[a]).collect();
    let gn = (0..3).map(|a| (vi[a] - vj[a]) * r[a]).sum::<f64>();
    assert!(gn > 0.5, "an approaching pair");
    let out = resolve(&mut vi, &mut vj, mi, mj, r, alpha);
    let e1 = 0.5 * mi * vi.iter().map(|x| x * x).sum::<f64>() + 0.5 * mj * vj.iter().map(|x| x * x).sum::<f64>();
    let expected = mi * mj / (2.0 * (mi + mj)) * (1.0 - alpha * alpha) * gn * gn;
    assert!((e0 - e1 - expected).abs() < 1e-15, "lost {} expected {}", e0 - e1, expected);
    assert!((out.energy_loss - expected).abs() < 1e-15);
    for a in 0..3 {
        assert!((mi * vi[a] + mj * vj[a] - p0[a]).abs() < 1e-15);
    }
    // The normal relative velocity is reversed and scaled by alpha: receding afterwards.
    let gn1 = (0..3).map(|a| (vi[a] - vj[a]) * r[a]).sum::<f64>();
    assert!((gn1 + alpha * gn).abs() < 1e-15);
    // A receding pair is never predicted to collide; an approaching overlapped pair collides at once.
    assert_eq!(contact_time(r, [vj[0] - vi[0], vj[1] - vi[1], vj[2] - vi[2]], 1.0), None);
    assert_eq!(contact_time([0.9, 0.0, 0.0], [-1.0, 0.0, 0.0], 1.0), Some(0.0));
    assert_eq!(contact_time([0.9, 0.0, 0.0], [1.0, 0.0, 0.0], 1.0), None);
    let t = contact_time([2.0, 0.0, 0.0], [-1.0, 0.0, 0.0], 1.0).unwrap();
    assert!((t - 1.0).abs() < 1e-15);
}

/// alpha = 1 without bath: energy to 1e-10 relative and momentum to 1e-12 over 1e5 collisions, no overlaps.
#[test]
fn elastic_run_conserves_energy_and_momentum() {
    conservation(100_000, 1000);
}

#[test]
#[ignore = "long: 1e6 collisions"]
fn elastic_run_conserves_energy_and_momentum_long() {
    conservation(1_000_000, 2000);
}

fn conservation(collisions: u64, n: usize) {
    let mut sim = Simulation::new(mono(3, n, 0.2, 1.0, 1.0), 0).unwrap();
    let e0 = sim.kinetic_energy();
    let scale = (2.0 * e0 * n as f64).sqrt(); // ~ sum m |v|
    run_collisions(&mut sim, collisions);
    let e1 = sim.kinetic_energy();
    let p = sim.momentum();
    let pmax = p.iter().fold(0.0f64, |a, b| a.max(b.abs())) / scale;
    eprintln!(
        "{} collisions: relative energy drift {:.2e}, momentum {:.2e} of sum m|v|",
        sim.counters.collisions,
        (e1 - e0) / e0,
        pmax
    );
    assert!(((e1 - e0) / e0).abs() < 1e-10, "relative energy drift {:e}", (e1 - e0) / e0);
    for pa in p {
        assert!(pa.abs() / scale < 1e-12, "momentum {p:?} (scale {scale})");
    }
    sim.check_overlaps(1e-9).unwrap();
    sim.check_cells().unwrap();
    assert_eq!(sim.counters.tc_events, 0);
}

/// Inelastic, no bath (cooling): the kinetic energy lost equals the sum of the per-collision losses, and no
/// pair overlaps.
#[test]
fn inelastic_energy_budget_closes() {
    let cfg = Config::new(
        3,
        vec![Species { mass: 4.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 1.0 }],
        vec![500, 500],
        vec![0.8, 0.9, 0.9, 0.7],
        0.2,
        0.5,
    )
    .unwrap();
    let mut sim = Simulation::new(cfg, 3).unwrap();
    let e0 = sim.kinetic_energy();
    run_collisions(&mut sim, 50_000);
    let e1 = sim.kinetic_energy();
    let lost = sim.counters.dissipated;
    assert!(((e0 - e1) - lost).abs() < 1e-10 * e0, "energy change {} vs losses {}", e0 - e1, lost);
    assert!(lost > 0.1 * e0, "the gas must have cooled noticeably ({lost} of {e0})");
    sim.check_overlaps(1e-9).unwrap();
    sim.check_cells().unwrap();
}

/// Cells with a margin (a dilute kicked mixture, m1/m2 = 4, equal diameters, cells about 2 σ wide): particles
/// stray up to δ = (w − σ)/2 beyond their cell during a window and are filed afresh at each window start; the
/// windows are long enough (the light particles fly ≈ σ per window) that they often reach the margin. A missed
/// collision shows as a pair overlapping at a collision or at a window end, where all pairs are checked by brute
/// force (not through the cells, which share the assumption under test); every particle must lie within δ of its
/// cell. Checked once by hand: with δ a fortieth of σ too wide, (w − 0.95 σ)/2, the run stops on an overlap
/// after about 460 windows, with (w − 0.8 σ)/2 in the first window.
#[test]
fn dilute_cells_with_a_margin_miss_no_collision() {
    let mut cfg = Config::new(
        3,
        vec![Species { mass: 4.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 1.0 }],
        vec![300, 300],
        vec![0.9, 0.9, 0.9, 0.9],
        0.01,
        1.0,
    )
    .unwrap();
    cfg.bath = Some(Bath { gamma_b: 0.5, xi_b2: 1.0, beta: 1.0, lambda: 2.0 });
    let mut sim = Simulation::new(cfg, 1).unwrap();
    assert!(sim.cells.margin > 0.3, "margin {} of cells {:?}", sim.cells.margin, sim.cells.width);
    for w in 0..3000 {
        sim.step().unwrap();
        // Window end: every particle synchronised, so the stored positions are the current ones.
        let ov = 1.0
            - smallest_clearance(&sim.config, &[0, 1, 2].map(|a| sim.state.positions(a)), &sim.state.species_indices());
        assert!(ov < 1e-9, "window {w}: a pair overlaps by {ov:.3e} sigma");
        sim.check_cells().unwrap();
    }
    eprintln!(
        "{} collisions, {} crossings in 3000 windows of 600 particles (margin {:.3})",
        sim.counters.collisions, sim.counters.crossings, sim.cells.margin
    );
    assert!(sim.counters.collisions > 5_000, "{} collisions", sim.counters.collisions);
}

/// The neighbour list is a cache: a dense kicked mixture of two sizes (the list rebuilt many times, pairs skipped
/// by their build gap), spheres and disks, follows the same trajectory bit for bit with the list as with the full
/// cell scan of every particle at every window start. (In debug builds every list window is also checked against
/// the full scan.)
#[test]
fn neighbour_list_changes_no_trajectory() {
    for (d, phi) in [(3, 0.25), (2, 0.45)] {
        let mut cfg = Config::new(
            d,
            vec![Species { mass: 2.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 0.7 }],
            vec![1200, 1200],
            vec![0.85, 0.85, 0.85, 0.85],
            phi,
            0.01,
        )
        .unwrap();
        cfg.bath = Some(Bath { gamma_b: 0.1, xi_b2: 0.5, beta: 1.0, lambda: 2.0 });
        let run = |list: bool| {
            let mut s = Simulation::new(cfg.clone(), 3).unwrap();
            s.use_neighbour_list(list);
            for _ in 0..400 {
                s.step().unwrap();
            }
            s
        };
        let (with, without) = (run(true), run(false));
        let builds = with.list_stats().0;
        assert!(builds >= 20, "d = {d}: the list was built {builds} times");
        // (The one build is the set-up's first prediction, before the list was switched off.)
        assert!(without.list_stats().0 <= 1);
        assert!(with.counters.collisions > 10_000, "d = {d}: {} collisions", with.counters.collisions);
        assert_eq!(with.counters, without.counters, "d = {d}");
        assert_eq!(with.state, without.state, "d = {d}");
    }
}

#[test]
fn same_seed_same_trajectory_bit_for_bit() {
    let mut cfg = mono(3, 600, 0.2, 0.85, 0.02);
    cfg.bath = Some(Bath { gamma_b: 0.5, xi_b2: 1.0, beta: 1.0, lambda: 2.0 });
    let run = |c: &Config| {
        let mut s = Simulation::new(c.clone(), 2).unwrap();
        for _ in 0..200 {
            s.step().unwrap();
        }
        s
    };
    let (a, b) = (run(&cfg), run(&cfg));
    assert!(a.counters.collisions > 1000);
    assert_eq!(a.state, b.state);
    assert_eq!(a.counters, b.counters);
    // Another replica is another trajectory.
    let mut c = Simulation::new(cfg.clone(), 3).unwrap();
    c.step().unwrap();
    assert_ne!(a.state.velocities(0)[..10], c.state.velocities(0)[..10]);
}

#[test]
fn kick_results_do_not_depend_on_the_thread_count() {
    let mut cfg = mono(3, 5000, 0.1, 0.9, 0.02);
    cfg.bath = Some(Bath { gamma_b: 0.5, xi_b2: 1.0, beta: 1.0, lambda: 2.0 });
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut s = Simulation::new(cfg.clone(), 0).unwrap();
            for _ in 0..20 {
                s.step().unwrap();
            }
            s.state
        })
    };
    assert_eq!(run(1), run(2));
}

/// Pressure from the collisional virial against the equation of state p/(nT) = 1 + 2^{d-1} phi g(sigma).
fn pressure_mono(d: usize, phi: f64, n: usize, collisions: u64) -> (f64, f64, f64) {
    let mut sim = Simulation::new(mono(d, n, phi, 1.0, 0.5), 0).unwrap();
    run_collisions(&mut sim, 20 * n as u64); // melt the lattice
    let a = sim.sample();
    let target = sim.counters.collisions + collisions;
    run_collisions(&mut sim, target);
    let b = sim.sample();
    let dt = b.time - a.time;
    let t = sim.estimate([&b]).temperature; // energy is conserved: T is constant
    let z = 1.0 + (b.virial - a.virial) / (d as f64 * n as f64 * t * dt);
    let rate = 2.0 * (b.collisions - a.collisions) as f64 / (n as f64 * dt);
    (z, rate, t)
}

#[test]
fn pressure_and_collision_rate_of_hard_spheres() {
    let phi = 0.2;
    let (z, rate, t) = pressure_mono(3, phi, 2000, 1_000_000);
    let g = carnahan_starling(phi);
    let z_cs = 1.0 + 4.0 * phi * g;
    // Enskog collision frequency nu = n sigma^{d-1} g pi^{(d-1)/2}/Gamma(d/2) sqrt(2T/mbar), mbar = m/2.
    let n = 6.0 * phi / std::f64::consts::PI;
    let nu = n * g * 2.0 * std::f64::consts::PI.sqrt() * (4.0 * t).sqrt();
    eprintln!("spheres: Z = {z:.5} (CS {z_cs:.5}), rate = {rate:.5} (Enskog {nu:.5})");
    assert!((z / z_cs - 1.0).abs() < 0.005, "Z = {z}, CS {z_cs}");
    assert!((rate / nu - 1.0).abs() < 0.01, "rate {rate}, Enskog {nu}");
}

#[test]
fn pressure_and_collision_rate_of_hard_disks() {
    let phi = 0.2;
    let (z, rate, t) = pressure_mono(2, phi, 2000, 1_000_000);
    let g = henderson(phi);
    let z_h = 1.0 + 2.0 * phi * g;
    // d = 2: pi^{1/2}/Gamma(1) = sqrt(pi).
    let n = 4.0 * phi / std::f64::consts::PI;
    let nu = n * g * std::f64::consts::PI.sqrt() * (4.0 * t).sqrt();
    eprintln!("disks: Z = {z:.5} (Henderson {z_h:.5}), rate = {rate:.5} (Enskog {nu:.5})");
    assert!((z / z_h - 1.0).abs() < 0.005, "Z = {z}, Henderson {z_h}");
    assert!((rate / nu - 1.0).abs() < 0.01, "rate {rate}, Enskog {nu}");
}

/// alpha = 1 with the bath (beta = 1, lambda = 2, equal masses): T (centre-of-mass frame, finite-N corrected) relaxes to
/// the exact fixed point of the discrete kick (every velocity component, the centre-of-mass mode included, is
/// an independent kicked variable at that fixed point: collisions conserve P and energy), and lambda to 0 (the
/// pooled block estimator with its centre-of-mass correction is exact for Gaussian velocities); bounds: 3 standard errors over 20 blocks.
#[test]
fn elastic_gas_with_bath_relaxes_to_the_discrete_fixed_point() {
    let bath = Bath { gamma_b: 1.0, xi_b2: 2.0, beta: 1.0, lambda: 2.0 };
    let dt = 0.05;
    let n = 1000;
    let mut cfg = mono(3, n, 0.1, 1.0, dt);
    cfg.bath = Some(bath);
    cfg.noise = NoiseKind::Gaussian;
    cfg.initial_temperature = 0.5;
    let mut sim = Simulation::new(cfg, 0).unwrap();
    for _ in 0..200 {
        sim.step().unwrap(); // 10 relaxation times 1/(2 gamma)
    }
    let blocks = 20;
    let mut tb = Vec::new();
    let mut lb = Vec::new();
    for _ in 0..blocks {
        let mut block = Vec::new();
        for _ in 0..100 {
            sim.propagate().unwrap();
            block.push(sim.sample());
            sim.finish();
        }
        let e = sim.estimate(&block);
        tb.push(e.temperature);
        lb.push(e.species[0].lambda);
    }
    let t = Estimate::from_independent(&tb);
    let l = Estimate::from_independent(&lb);
    let exact = bath.discrete_fixed_point(NoiseKind::Gaussian, 1.0, dt);
    let continuum = bath.xi_b2 / (2.0 * bath.gamma_b);
    eprintln!(
        "bath: T = {:.5} ± {:.5}, discrete fixed point {exact:.5}, continuum {continuum:.5}; lambda = {:.5} ± {:.5}",
        t.value,
        t.half_width(0.95),
        l.value,
        l.half_width(0.95)
    );
    // The discrete bias (here +5.0 %, gamma_b dt / m to first order) is far larger than the error bar: the test
    // tells them apart. The
    // smallest deviation of T this test detects (3 standard errors, two-sided, 90 % power):
    let detectable = enskog::stats::detectable_deviation(t.err, 3.0, 0.9);
    eprintln!("detectable deviation of T: {detectable:.5} (discrete bias {:.5})", exact - continuum);
    assert!(exact - continuum > detectable);
    assert!((exact / continuum - 1.0) > 5.0 * t.half_width(0.95) / t.value);
    assert!((t.value - exact).abs() < 3.0 * t.err, "T = {} ± {}, exact {exact}", t.value, t.err);
    // The same bound rejects a wrong reference: the continuum value of eq. (10) that ignores the kick interval.
    assert!((t.value - continuum).abs() > 3.0 * t.err, "the test cannot tell the kick bias from 0");
    // Gaussian velocities: lambda from the block's pooled sums (a ratio bias O(1/(100 N)) only), corrected for
    // the centre-of-mass frame.
    let l_exact = 0.0;
    assert!((l.value - l_exact).abs() < 3.0 * l.err, "lambda = {} ± {} vs {l_exact}", l.value, l.err);
}

/// BMCSL mixture at phi = 0.2: Z = 1 + (2 pi / 3) n sum_ij x_i x_j sigma_ij^3 g_ij (the virial route with the
/// contact values of eq. (gij); in d dimensions the prefactor is S_d/(2d), S_d = 2 pi^{d/2}/Gamma(d/2)).
#[test]
fn pressure_of_a_binary_sphere_mixture_matches_bmcsl() {
    use enskog::mixture::{Composition, Mixture, Species};
    let phi = 0.2;
    let (s1, s2) = (1.0, 0.5);
    let cfg = Config::new(
        3,
        vec![Species { mass: 1.0, diameter: s1 }, Species { mass: 0.5, diameter: s2 }],
        vec![1000, 1000],
        vec![1.0; 4],
        phi,
        0.5,
    )
    .unwrap();
    let n = cfg.number_density();
    let mix = Mixture::new(
        3,
        [Species { mass: 1.0, diameter: s1 }, Species { mass: 0.5, diameter: s2 }],
        Composition::MoleFraction([0.5, 0.5]),
        phi,
        [[1.0; 2]; 2],
    );
    assert!((mix.number_density / n - 1.0).abs() < 1e-12);
    let mut z_th = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            let g = enskog::pair_correlation::bmcsl(&mix, i, j);
            z_th += 2.0 * std::f64::consts::PI / 3.0 * n * 0.25 * mix.sigma(i, j).powi(3) * g;
        }
    }
    let mut sim = Simulation::new(cfg, 0).unwrap();
    run_collisions(&mut sim, 40_000);
    let a = sim.sample();
    run_collisions(&mut sim, 1_040_000);
    let b = sim.sample();
    let z = 1.0 + (b.virial - a.virial) / (3.0 * 2000.0 * sim.estimate([&b]).temperature * (b.time - a.time));
    eprintln!("BMCSL mixture: Z = {z:.5} (BMCSL {z_th:.5})");
    assert!((z / z_th - 1.0).abs() < 0.005, "Z = {z}, BMCSL {z_th}");
    sim.check_overlaps(1e-9).unwrap();
}

#[test]
fn checkpoint_resume_continues_bit_for_bit() {
    use enskog::edmd::checkpoint::{simulation_from_bytes, simulation_to_bytes};
    let mut cfg = Config::new(
        3,
        vec![Species { mass: 2.0, diameter: 1.0 }, Species { mass: 1.0, diameter: 0.8 }],
        vec![300, 300],
        vec![0.8, 0.85, 0.85, 0.9],
        0.15,
        0.02,
    )
    .unwrap();
    cfg.bath = Some(Bath { gamma_b: 0.3, xi_b2: 2.0, beta: 1.0, lambda: 2.0 });
    cfg.noise = NoiseKind::PaperUniform;
    cfg.tc = 1e-7;
    let mut whole = Simulation::new(cfg.clone(), 1).unwrap();
    for _ in 0..300 {
        whole.step().unwrap();
    }
    let mut first = Simulation::new(cfg.clone(), 1).unwrap();
    for _ in 0..150 {
        first.step().unwrap();
    }
    let bytes = simulation_to_bytes(&first);
    let mut resumed = simulation_from_bytes(&bytes, &cfg, "memory").unwrap();
    for _ in 0..150 {
        resumed.step().unwrap();
    }
    assert!(whole.counters.collisions > 2000, "{} collisions", whole.counters.collisions);
    assert_eq!(whole.state, resumed.state);
    assert_eq!(whole.counters, resumed.counters);
    assert_eq!(whole.sample(), resumed.sample());
    // Another scene is refused.
    let mut other = cfg.clone();
    other.seed += 1;
    assert!(simulation_from_bytes(&bytes, &other, "memory").is_err());
    assert!(simulation_from_bytes(&bytes[..bytes.len() / 2], &cfg, "memory").is_err());
}

/// A whole run of several replicas, stopped part-way (all replicas saved in one checkpoint) and resumed,
/// gives the report of the uninterrupted run, bit for bit, on one thread or two.
#[test]
fn interrupted_multi_replica_run_resumes_bit_for_bit() {
    use enskog::edmd::checkpoint;
    use enskog::scene::Scene;
    use std::sync::atomic::{AtomicU64, Ordering};
    let scene = Scene::from_toml(&dilute_scene(300, 2.0, 4.0, 3)).unwrap();
    let spec = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
    let pool = |t: usize| rayon::ThreadPoolBuilder::new().num_threads(t).build().unwrap();
    let whole = pool(1).install(|| enskog::edmd::run(&spec, None, &Control::silent())).unwrap().unwrap();
    let path = std::env::temp_dir().join(format!("enskog-md-test-{}.ckpt", std::process::id()));
    let done = AtomicU64::new(0);
    let progress = |w: u64| done.store(w, Ordering::Relaxed);
    let stop = || done.load(Ordering::Relaxed) >= 300;
    let control = Control { progress: &progress, interrupted: &stop, checkpoint: Some(&path), ..Control::silent() };
    let first = pool(2).install(|| enskog::edmd::run(&spec, None, &control)).unwrap();
    assert!(first.is_none(), "the run must stop part-way");
    let ck = checkpoint::load(&path, &spec).unwrap();
    assert_eq!(ck.len(), 3);
    let rest = pool(2).install(|| enskog::edmd::run(&spec, Some(ck), &Control::silent())).unwrap().unwrap();
    assert_eq!(whole, rest);
    // Another scene is refused, and so is a file of another format, naming it.
    let other = Scene::from_toml(&dilute_scene(300, 2.0, 4.0, 3).replace("seed = 5", "seed = 6")).unwrap();
    let other = other.md.as_ref().unwrap().to_run(&other.to_model().unwrap()).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let _ = std::fs::remove_file(&path);
    assert!(checkpoint::decode(&bytes, &other, "memory").is_err());
    let mut old = bytes.clone();
    old[..8].copy_from_slice(b"ENSKGMD5");
    let err = checkpoint::decode(&old, &spec, "memory").unwrap_err().to_string();
    assert!(err.contains("another version"), "{err}");
    assert!(checkpoint::decode(&bytes, &spec, "memory").is_ok());
}

/// The TC guard: a strongly inelastic dense gas without bath. With the guard the run proceeds and the guard
/// acts; every run either finishes or stops with a typed error, never hangs.
#[test]
fn collapse_guard_acts_and_is_counted() {
    let mut cfg = mono(3, 1000, 0.3, 0.2, 0.5);
    cfg.tc = 1e-4;
    let mut sim = Simulation::new(cfg, 0).unwrap();
    for _ in 0..40 {
        sim.step().unwrap();
    }
    eprintln!("TC guard: {} of {} collisions elastic", sim.counters.tc_events, sim.counters.collisions);
    assert!(sim.counters.tc_events > 0);
    sim.check_overlaps(1e-9).unwrap();
}

fn dilute_scene(particles: usize, eq: f64, dur: f64, replicas: usize) -> String {
    format!(
        r#"
dimension = 3
volume_fraction = 0.00785
[[species]]
mass = 4.0
diameter = 0.01
volume_share = 0.5
[[species]]
mass = 1.0
diameter = 0.01
volume_share = 0.5
[restitution]
alpha = 0.9
[bath]
gamma_b = 0.1
xi_b2 = 0.2
beta = 1.0
lambda = 2.0
[contact]
model = "bmcsl"
[md]
particles = {particles}
dt = 0.02
equilibration = {eq}
duration = {dur}
sample_every = 0.5
replicas = {replicas}
seed = 5
noise = "gaussian"
initial_temperature = 1.0
"#
    )
}

/// Dilute inelastic binary mixture (phi = 0.00785, alpha = 0.9, m1/m2 = 4, Delta t = 0.02 t0) against the
/// theory of the kinetic equation. Reference: the second Sonine (`Approximation::Sonine2`); allowance, fixed by
/// the theory alone: the size of its last correction |Sonine2 - Sonine| on T1/T2 plus the elastic kick bias of
/// Delta t on T1/T2 (`Bath::kick_bias` of each species); decision |MD - reference| <= allowance + t sigma,
/// t the two-sided 99 % Student-t quantile with MD's R - 1 degrees of freedom. The test must resolve the
/// Maxwellian theory (T1/T2 0.9658 against 0.9599): its smallest detectable deviation, allowance +
/// (t + z_0.8) sigma, is asserted below |Maxwellian - Sonine2|, and the Maxwellian is asserted rejected.
fn dilute_against_theory(text: &str) {
    use enskog::scene::Scene;
    use enskog::stats::{detectable_deviation, two_sided_quantile};
    use enskog::steady::{Approximation, solve};
    let scene = Scene::from_toml(text).unwrap();
    let model = scene.to_model().unwrap();
    let spec = scene.md.as_ref().unwrap().to_run(&model).unwrap();
    let th = |a| solve(&spec.theory, a).unwrap();
    let (first, second, maxwellian) =
        (th(Approximation::Sonine), th(Approximation::Sonine2), th(Approximation::Maxwellian));
    let bath = spec.theory.bath.unwrap();
    let dt = spec.config.window;
    let kick = |s: usize| bath.kick_bias(spec.config.species[s].mass, dt);
    let kick_bias = second.temperature_ratio * ((1.0 + kick(0)) / (1.0 + kick(1)) - 1.0);
    let allowance = (second.temperature_ratio - first.temperature_ratio).abs() + kick_bias.abs();
    let r = enskog::edmd::run(&spec, None, &Control::silent()).unwrap().unwrap();
    let e = r.temperature_ratio;
    let t = two_sided_quantile(0.99, e.dof);
    let detectable = allowance + detectable_deviation(e.err, t, 0.8);
    let effect = (maxwellian.temperature_ratio - second.temperature_ratio).abs();
    eprintln!(
        "dilute: T1/T2 = {:.5} ± {:.5} ({:?} dof); second Sonine {:.5}, first {:.5}, Maxwellian {:.5}; allowance {allowance:.5} \
         (kick {kick_bias:+.5}); detectable {detectable:.5} < effect {effect:.5}; lambda {:.5} ± {:.5}, {:.5} ± {:.5} (second Sonine {:.5}, {:.5})",
        e.value,
        e.err,
        e.dof,
        second.temperature_ratio,
        first.temperature_ratio,
        maxwellian.temperature_ratio,
        r.lambda[0].value,
        r.lambda[0].err,
        r.lambda[1].value,
        r.lambda[1].err,
        second.lambda[0],
        second.lambda[1]
    );
    assert!(detectable < effect, "the run cannot tell the Maxwellian theory from the Sonine one");
    assert!((e.value - second.temperature_ratio).abs() <= allowance + t * e.err, "MD misses the theory's T1/T2");
    assert!((e.value - maxwellian.temperature_ratio).abs() > allowance + t * e.err, "the Maxwellian was not rejected");
}

/// Long: `cargo test --test md -- --ignored dilute_binary`. The default run's dilute MD check is
/// tests/observables.rs (MD at the Fig. 1 state against the kinetic equation, where the Maxwellian theory is
/// 0.009 off and resolved in about a minute; at m1/m2 = 4 the Maxwellian is only 0.0059 off, which needs this
/// run's 8 x 2000 x 500 t0).
#[test]
#[ignore = "long: 8 replicas of N = 2000 over 500 t0"]
fn dilute_binary_temperature_ratio_matches_theory_long() {
    dilute_against_theory(&dilute_scene(2000, 200.0, 500.0, 8));
}

#[test]
fn bad_md_input_is_a_typed_error_naming_the_field() {
    use enskog::scene::Scene;
    let text = dilute_scene(1000, 10.0, 10.0, 1).replace("sample_every = 0.5", "sample_every = 0.03");
    let scene = Scene::from_toml(&text).unwrap();
    let model = scene.to_model().unwrap();
    let err = scene.md.as_ref().unwrap().to_run(&model).unwrap_err();
    assert!(err.to_string().contains("md.sample_every"), "{err}");
    // One replica of 10 t0 sampled every 0.5 t0 has 21 steady samples, enough for block errors; 9.5 t0 (20) is
    // refused before the run.
    let scene = Scene::from_toml(&dilute_scene(1000, 0.0, 10.0, 1)).unwrap();
    scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
    let scene = Scene::from_toml(&dilute_scene(1000, 0.0, 9.5, 1)).unwrap();
    let err = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap_err();
    assert!(err.to_string().contains("md.duration") && err.to_string().contains("block errors"), "{err}");
    // N = 2 spheres of diameter 1 at phi = 0.3: L = 1.52 < 3 sigma, too small for the cell lists.
    let tiny = dilute_scene(2, 10.0, 10.0, 1)
        .replace("diameter = 0.01", "diameter = 1.0")
        .replace("volume_fraction = 0.00785", "volume_fraction = 0.3");
    let scene = Scene::from_toml(&tiny).unwrap();
    let model = scene.to_model().unwrap();
    let err = scene.md.as_ref().unwrap().to_run(&model).unwrap_err();
    assert!(err.to_string().contains("md.particles"), "{err}");
}

/// Without the guard the same strongly inelastic dense gas undergoes inelastic collapse; the event cap turns
/// it into a typed error instead of a hang.
#[test]
fn inelastic_collapse_without_guard_stops_with_a_typed_error() {
    let cfg = mono(3, 1000, 0.3, 0.2, 0.5);
    assert_eq!(cfg.tc, 0.0);
    let mut sim = Simulation::new(cfg, 0).unwrap();
    let mut outcome = Ok(());
    for _ in 0..40 {
        outcome = sim.step();
        if outcome.is_err() {
            break;
        }
    }
    let err = outcome.expect_err("collapse expected without the TC guard");
    eprintln!("{err}");
    assert!(matches!(err, enskog::Error::Numerical { .. }));
    assert!(err.to_string().contains("event-count explosion") || err.to_string().contains("overlap"), "{err}");
}

/// The elastic bias of the kick rule: `Bath::kick_bias` is the discrete fixed point over the Fokker-Planck
/// value, minus 1, and is half the kick strength at T = T_bath; `dt = "auto"` picks the largest whole fraction
/// of the sampling interval whose biases on T1/T2 (the measured law KICK_RATIO_BIAS x epsilon at the theory's
/// steady T_i), on lambda and on T (elastic) stay within the stated fraction of the expected error bars.
#[test]
fn kick_bias_and_the_automatic_kick_interval() {
    use enskog::edmd::config::{
        AUTO_BIAS_FRACTION, KICK_LAMBDA_BIAS, KICK_RATIO_BIAS, expected_errors, kick_lambda_bias, kick_strength,
    };
    use enskog::scene::Scene;
    let bath = Bath { gamma_b: 0.1, xi_b2: 0.2, beta: 1.0, lambda: 2.0 };
    for (m, dt) in [(1.0, 0.01), (4.0, 0.02), (1.0, 0.5), (10.0, 1e-9)] {
        let exact = bath.discrete_fixed_point(NoiseKind::Gaussian, m, dt) / bath.bare_temperature(m) - 1.0;
        assert!((bath.kick_bias(m, dt) - exact).abs() < 1e-12 * (1.0 + exact), "m = {m}, dt = {dt}");
        // First order: gamma_b dt / m^beta = epsilon / 2 at T = T_bath.
        assert!((bath.kick_bias(m, dt) / (0.1 * dt / m) - 1.0).abs() < 0.1 * dt / m + 1e-6);
        let eps = kick_strength(&bath, NoiseKind::Gaussian, m, bath.bare_temperature(m), dt);
        assert!((eps / 2.0 / (0.1 * dt / m) - 1.0).abs() < 1e-12);
    }
    for noise in ["gaussian", "uniform"] {
        let text = dilute_scene(1000, 100.0, 200.0, 4)
            .replace("dt = 0.02", "dt = \"auto\"")
            .replace("noise = \"gaussian\"", &format!("noise = \"{noise}\""));
        let scene = Scene::from_toml(&text).unwrap();
        let spec = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
        let k = spec.kick_interval;
        assert!(k.auto);
        let dt = k.dt.unwrap();
        eprintln!(
            "{noise}: auto dt = {dt:.5} t0, kick strength {:.4}, T1/T2 bias {:.2e} (expected err {:.2e}), lambda bias \
             {:.2e} (err {:.2e})",
            k.kick_strength,
            k.temperature_ratio_bias,
            k.expected_temperature_ratio_err,
            k.lambda_bias,
            k.expected_lambda_err
        );
        assert!(k.temperature_ratio_bias <= AUTO_BIAS_FRACTION * k.expected_temperature_ratio_err * (1.0 + 1e-9));
        assert!(k.temperature_bias <= AUTO_BIAS_FRACTION * k.expected_temperature_err * (1.0 + 1e-9));
        assert!(k.lambda_bias.abs() <= AUTO_BIAS_FRACTION * k.expected_lambda_err * (1.0 + 1e-9));
        assert!(k.lambda_strength_bias <= AUTO_BIAS_FRACTION * k.expected_lambda_err * (1.0 + 1e-9));
        // The largest such whole fraction of sample_every = 0.5 t0: one kick fewer per sample breaks a bound.
        let kicks = (0.5 / dt).round();
        assert!((kicks * dt - 0.5).abs() < 1e-9);
        let window = dt / enskog::edmd::T0_PER_CODE_TIME;
        let coarser = 0.5 / (kicks - 1.0) / enskog::edmd::T0_PER_CODE_TIME;
        let e = expected_errors(&spec.config, &bath, 4, 200.0 / enskog::edmd::T0_PER_CODE_TIME, 0.5 / 2f64.sqrt());
        let kind = spec.config.noise;
        let ratio_bias = k.temperature_ratio_bias * coarser / window;
        assert!((ratio_bias / (KICK_RATIO_BIAS * k.kick_strength * coarser / window) - 1.0).abs() < 1e-12);
        let strength = k.kick_strength * coarser / window;
        let too_big = ratio_bias > AUTO_BIAS_FRACTION * e.temperature_ratio
            || bath.kick_bias(1.0, coarser) > AUTO_BIAS_FRACTION * e.temperature
            || KICK_LAMBDA_BIAS * strength * strength > AUTO_BIAS_FRACTION * e.lambda
            || kick_lambda_bias(&bath, kind, 3, 1.0, coarser).abs() > AUTO_BIAS_FRACTION * e.lambda;
        assert!(kicks == 1.0 || too_big, "dt = {dt} is not the largest");
    }
}

/// Case II of Figs. 3-4: phi1 = phi2, sigma1/sigma2 = `ratio` (sigma2 = 1), m1/m2 = ratio^d, N2 = `n2` small
/// particles and N1 = N2 / ratio^d big ones.
fn case_ii(d: usize, ratio: f64, n2: usize, phi: f64) -> Config {
    let n1 = ((n2 as f64) / ratio.powi(d as i32)).round().max(1.0) as usize;
    let m1 = ratio.powi(d as i32);
    Config::new(
        d,
        vec![Species { mass: m1, diameter: ratio }, Species { mass: 1.0, diameter: 1.0 }],
        vec![n1, n2],
        vec![1.0; 4],
        phi,
        0.5,
    )
    .unwrap()
}

/// The smallest |r_ij| / sigma_ij over all pairs (brute force, minimum image).
fn smallest_clearance(cfg: &Config, x: &[Vec<f64>; 3], species: &[u16]) -> f64 {
    let l = cfg.box_length;
    let mut worst = f64::INFINITY;
    for i in 0..species.len() {
        for j in 0..i {
            let mut r2 = 0.0;
            for xa in x.iter().take(cfg.dimension) {
                let r = enskog::edmd::state::minimum_image(xa[j] - xa[i], l);
                r2 += r * r;
            }
            worst = worst.min(r2.sqrt() / cfg.sigma(species[i] as usize, species[j] as usize));
        }
    }
    worst
}

fn species_of(cfg: &Config) -> Vec<u16> {
    cfg.counts.iter().enumerate().flat_map(|(s, &c)| std::iter::repeat_n(s as u16, c)).collect()
}

/// Finding 2 of docs/reproduction.md: the lattice cannot hold case II at phi = 0.2 for sigma1/sigma2 >= 2
/// (d = 3); the random start places sigma1/sigma2 = 2, 3 and 5 in d = 2 and 3 without any overlap, and the
/// run from it conserves energy and keeps every pair apart.
#[test]
fn random_start_places_large_size_ratios_without_overlap() {
    use enskog::edmd::start::{GAP, Start, positions};
    use enskog::edmd::streams::replica_rng;
    for d in [2, 3] {
        for ratio in [2.0, 3.0, 5.0] {
            // N2 = 2000 at sigma1/sigma2 = 5 in d = 3: the box must hold 3 cells of sigma1.
            let n2 = if d == 3 && ratio == 5.0 { 2000 } else { 500 };
            let cfg = case_ii(d, ratio, n2, 0.2);
            let species = species_of(&cfg);
            let (x, start) = positions(&cfg, &species, &mut replica_rng(cfg.seed, 0, 0)).unwrap();
            let clearance = smallest_clearance(&cfg, &x, &species);
            eprintln!(
                "d = {d}, sigma1/sigma2 = {ratio}: {start:?}, N = {}, min |r|/sigma = {clearance:.4}",
                species.len()
            );
            assert!(clearance > 1.0 + GAP, "d = {d}, ratio {ratio}: overlap, min |r|/sigma = {clearance}");
            if d == 3 {
                assert_ne!(start, Start::Lattice, "the lattice spacing is below sigma1 here (finding 2)");
            }
            // Positions inside the box.
            for xa in x.iter().take(d) {
                assert!(xa.iter().all(|&c| (0.0..cfg.box_length).contains(&c)));
            }
            let mut sim = Simulation::new(cfg.clone(), 0).unwrap();
            sim.check_overlaps(0.0).unwrap();
            let e0 = sim.kinetic_energy();
            run_collisions(&mut sim, 20 * species.len() as u64);
            let e1 = sim.kinetic_energy();
            assert!(((e1 - e0) / e0).abs() < 1e-10, "relative energy drift {:e}", (e1 - e0) / e0);
            sim.check_overlaps(1e-9).unwrap();
            sim.check_cells().unwrap();
        }
    }
}

/// Beyond random sequential insertion (equal spheres at phi = 0.45, N = 250, where the lattice spacing is
/// 0.95 sigma) the growth stage places the particles without overlap; case II at sigma1/sigma2 = 3 and
/// phi = 0.42 starts without overlap (insertion, big particles first, still suffices there); a volume fraction
/// beyond the fluid (0.6, equal spheres) is refused naming `volume_fraction`, never placed with an overlap.
#[test]
fn growth_start_reaches_dense_fluids_and_refuses_jammed_ones() {
    use enskog::edmd::start::{GAP, Start, positions};
    use enskog::edmd::streams::replica_rng;
    for (cfg, growth) in [(mono(3, 250, 0.45, 1.0, 0.5), true), (case_ii(3, 3.0, 400, 0.42), false)] {
        let species = species_of(&cfg);
        let (x, start) = positions(&cfg, &species, &mut replica_rng(cfg.seed, 0, 0)).unwrap();
        let clearance = smallest_clearance(&cfg, &x, &species);
        eprintln!(
            "phi = {:.2}, N = {}: {start:?}, min |r|/sigma = {clearance:.6}",
            cfg.volume_fraction(),
            species.len()
        );
        if growth {
            assert_eq!(start, Start::Growth);
        }
        assert!(clearance > 1.0 + GAP);
        Simulation::new(cfg, 0).unwrap().check_overlaps(0.0).unwrap();
    }
    let jammed = mono(3, 256, 0.6, 1.0, 0.5);
    match Simulation::new(jammed, 0) {
        Err(enskog::error::Error::InvalidField { field, reason }) => {
            assert_eq!(field, "volume_fraction", "{reason}");
        }
        other => panic!("expected a volume_fraction error, got {:?}", other.map(|s| s.len())),
    }
}

/// The BMCSL pressure of case II (phi1 = phi2, sigma1/sigma2 = 2, phi = 0.2, elastic) from the random start:
/// the check `pressure_of_a_binary_sphere_mixture_matches_bmcsl` makes for a lattice start, same tolerance.
#[test]
fn pressure_of_case_ii_from_the_random_start_matches_bmcsl() {
    use enskog::mixture::{Composition, Mixture};
    let cfg = case_ii(3, 2.0, 1600, 0.2);
    let (n1, n2) = (cfg.counts[0] as f64, cfg.counts[1] as f64);
    let n_total = n1 + n2;
    let n = cfg.number_density();
    let mix = Mixture::new(
        3,
        [cfg.species[0], cfg.species[1]],
        Composition::MoleFraction([n1 / n_total, n2 / n_total]),
        0.2,
        [[1.0; 2]; 2],
    );
    assert!((mix.number_density / n - 1.0).abs() < 1e-12);
    let x = [n1 / n_total, n2 / n_total];
    let mut z_th = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            let g = enskog::pair_correlation::bmcsl(&mix, i, j);
            z_th += 2.0 * std::f64::consts::PI / 3.0 * n * x[i] * x[j] * mix.sigma(i, j).powi(3) * g;
        }
    }
    let mut sim = Simulation::new(cfg, 0).unwrap();
    run_collisions(&mut sim, 40_000);
    let a = sim.sample();
    run_collisions(&mut sim, 1_040_000);
    let b = sim.sample();
    let z = 1.0 + (b.virial - a.virial) / (3.0 * n_total * sim.estimate([&b]).temperature * (b.time - a.time));
    eprintln!("case II, sigma1/sigma2 = 2: Z = {z:.5} (BMCSL {z_th:.5})");
    assert!((z / z_th - 1.0).abs() < 0.005, "Z = {z}, BMCSL {z_th}");
    sim.check_overlaps(1e-9).unwrap();
}
