//! The checkpoint readers of MD and DSMC never panic and never hand back a wrong state where the checksum can
//! tell: thousands of seeded mutations of real checkpoints (flipped bytes, cuts, insertions, splices, random
//! files, another magic) must all be typed errors; re-sealed garbage parts (a valid frame and checksum around
//! mutated or random contents, which no checksum can catch) must give an error or a state, never a panic.
//! Reproducible: one ChaCha8 stream per reader.

use std::panic::{AssertUnwindSafe, catch_unwind};

use enskog::codec;
use enskog::run::{Control, Slot};
use enskog::scene::Scene;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const SCENE: &str = r#"
dimension = 3
volume_fraction = 0.05
[[species]]
mass = 4.0
diameter = 1.0
volume_share = 0.5
[[species]]
mass = 1.0
diameter = 1.0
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
particles = 40
dt = 0.05
equilibration = 0.5
duration = 2.0
sample_every = 0.25
replicas = 2
seed = 5
noise = "gaussian"
initial_temperature = 1.0
[dsmc]
particles = 60
dt = 0.1
equilibration = 0.5
duration = 4.0
sample_every = 0.5
replicas = 2
seed = 7
"#;

/// Mutations of a valid file: every one changes the bytes, so the checksum must catch it.
fn mutate(rng: &mut ChaCha8Rng, good: &[u8]) -> Vec<u8> {
    let mut b = good.to_vec();
    match rng.random_range(0..6u32) {
        0 => {
            let k = rng.random_range(0..b.len());
            b[k] ^= 1 << rng.random_range(0..8u32);
        }
        1 => b.truncate(rng.random_range(0..b.len())),
        2 => {
            let k = rng.random_range(0..=b.len());
            b.insert(k, rng.random());
        }
        3 => {
            let (i, j) = (rng.random_range(0..b.len()), rng.random_range(0..b.len()));
            if b[i] == b[j] {
                b[i] ^= 0xff;
            } else {
                b.swap(i, j);
            }
        }
        4 => {
            let n = rng.random_range(0..64);
            b = (0..n).map(|_| rng.random()).collect();
            if b == good {
                b.push(0);
            }
        }
        _ => {
            let k = rng.random_range(0..8);
            b[k] = b[k].wrapping_add(1);
        }
    }
    b
}

/// Garbage inside a valid frame: mutated parts (a flipped, cut or random word) re-sealed with the right magic,
/// fingerprint and checksum.
fn reseal(rng: &mut ChaCha8Rng, magic: &[u8; 8], fingerprint: u64, good: &[u8], kind: &str) -> Vec<u8> {
    let parts: Vec<Vec<u8>> =
        codec::open(good, magic, kind, fingerprint, "good").unwrap().iter().map(|r| r.bytes.to_vec()).collect();
    let mut parts = parts.clone();
    let p = rng.random_range(0..parts.len());
    let part = &mut parts[p];
    match rng.random_range(0..4u32) {
        0 if !part.is_empty() => {
            let k = rng.random_range(0..part.len() / 8) * 8;
            part[k..k + 8].copy_from_slice(&rng.random::<u64>().to_le_bytes());
        }
        1 => {
            // A word that becomes a huge length or count, or a non-finite float.
            let k = rng.random_range(0..part.len().max(8) / 8) * 8;
            let word = [u64::MAX, 1 << 40, f64::NAN.to_bits(), f64::INFINITY.to_bits(), 0][rng.random_range(0..5)];
            if k + 8 <= part.len() {
                part[k..k + 8].copy_from_slice(&word.to_le_bytes());
            }
        }
        2 => part.truncate(rng.random_range(0..=part.len())),
        _ => *part = (0..rng.random_range(0..200)).map(|_| rng.random()).collect(),
    }
    codec::seal(magic, fingerprint, &parts)
}

/// Run `decode` on `bytes`, turning a panic into a test failure that names the case.
fn no_panic<T>(case: usize, what: &str, decode: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(decode)).unwrap_or_else(|_| panic!("{what}: case {case} panicked"))
}

fn stopped_run_checkpoint(path: &std::path::Path, run: impl FnOnce(&Control<'_>)) -> Vec<u8> {
    let done = std::sync::atomic::AtomicU64::new(0);
    let control = Control {
        progress: &|w| done.store(w, std::sync::atomic::Ordering::SeqCst),
        interrupted: &|| done.load(std::sync::atomic::Ordering::SeqCst) >= 3,
        checkpoint: Some(path),
        ..Control::silent()
    };
    run(&control);
    let bytes = std::fs::read(path).unwrap();
    let _ = std::fs::remove_file(path);
    bytes
}

const CASES: usize = 3000;

#[test]
fn md_checkpoint_reader_refuses_every_corruption_and_never_panics() {
    use enskog::edmd::checkpoint::{decode, fingerprint};
    let scene = Scene::from_toml(SCENE).unwrap();
    let spec = scene.md.as_ref().unwrap().to_run(&scene.to_model().unwrap()).unwrap();
    let path = std::env::temp_dir().join(format!("enskog-fuzz-md-{}.ckpt", std::process::id()));
    let good = stopped_run_checkpoint(&path, |c| {
        assert!(enskog::edmd::run(&spec, None, c).unwrap().is_none(), "the run must stop part-way");
    });
    let slots = decode(&good, &spec, "good").unwrap();
    assert!(slots.iter().any(|s| matches!(s, Slot::Stopped(_))), "a running replica is in the file");
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut refused, mut decoded) = (0, 0);
    for case in 0..CASES {
        let bad = mutate(&mut rng, &good);
        assert!(no_panic(case, "md mutation", || decode(&bad, &spec, "bad")).is_err(), "md mutation {case} accepted");
        refused += 1;
        let garbage = reseal(&mut rng, b"ENSKGMD6", fingerprint(&spec), &good, "MD checkpoint");
        decoded += usize::from(no_panic(case, "md re-sealed", || decode(&garbage, &spec, "garbage")).is_ok());
    }
    assert_eq!(refused, CASES);
    // Some re-sealed files still decode (a changed velocity is a valid state no checksum can know about).
    assert!(decoded < CASES, "re-sealed garbage decoded {decoded} times of {CASES}");
}

#[test]
fn dsmc_checkpoint_reader_refuses_every_corruption_and_never_panics() {
    use enskog::dsmc::checkpoint::{decode, fingerprint};
    let scene = Scene::from_toml(SCENE).unwrap();
    let spec = scene.dsmc_spec().unwrap();
    let path = std::env::temp_dir().join(format!("enskog-fuzz-dsmc-{}.ckpt", std::process::id()));
    let good = stopped_run_checkpoint(&path, |c| {
        let _ = enskog::dsmc::run_with(&spec, None, c);
    });
    assert!(decode(&good, &spec, "good").unwrap().iter().any(|s| matches!(s, Slot::Stopped(_))));
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for case in 0..CASES {
        let bad = mutate(&mut rng, &good);
        assert!(
            no_panic(case, "dsmc mutation", || decode(&bad, &spec, "bad")).is_err(),
            "dsmc mutation {case} accepted"
        );
        let garbage = reseal(&mut rng, b"ENSKDSM4", fingerprint(&spec), &good, "DSMC checkpoint");
        let _ = no_panic(case, "dsmc re-sealed", || decode(&garbage, &spec, "garbage"));
    }
}
