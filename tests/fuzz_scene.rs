//! Fuzz-style test of the scene reader: seeded, reproducible random inputs to `Scene::from_toml`, then
//! everything a CLI command does with a parsed scene (`to_model`, the model's warnings and collision parameters,
//! `MdRecord::to_run` for `enskog md`, `Scene::dsmc_spec` and its sample count for `enskog dsmc`).
//!
//! Three families of cases: random bytes, TOML-ish token soup (known keys, table headers and odd values), and
//! mutations of the real scenes (`scenes/*.toml` and the embedded default): a line deleted, duplicated or swapped,
//! a value swapped for NaN, infinities, -1, 0, 1e308, huge integers, strings or arrays, truncation, flipped bytes.
//!
//! Every case must return `Ok` or a typed `enskog::Error`, never panic (each case runs under
//! `std::panic::catch_unwind`, and the failing input is printed), and an `Ok` model or run specification must
//! have finite physical parameters. Seeds are fixed, so a failure reproduces; `FUZZ_SCENE_CASES` scales the run.

use std::cell::{Cell, RefCell};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Once;
use std::sync::atomic::{AtomicUsize, Ordering};

use enskog::scene::{DEFAULT_SCENE, Scene};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Keys of every table of a scene, and a few unknown ones.
const KEYS: &[&str] = &[
    "dimension",
    "volume_fraction",
    "mass",
    "diameter",
    "volume_share",
    "mole_fraction",
    "alpha",
    "a11",
    "a22",
    "a12",
    "gamma_b",
    "xi_b2",
    "beta",
    "lambda",
    "model",
    "particles",
    "dt",
    "equilibration",
    "duration",
    "sample_every",
    "replicas",
    "seed",
    "noise",
    "initial_temperature",
    "tc",
    "bath_step",
    "unknown_key",
    "species",
    "md",
    "dsmc",
];

const HEADERS: &[&str] =
    &["[[species]]", "[restitution]", "[bath]", "[contact]", "[md]", "[dsmc]", "[species]", "[[md]]", "[nonsense]"];

/// Values that stress the validation: non-finite and extreme numbers, integers at and past the i64/u64 range,
/// wrong types, and the words the enumerations accept.
const VALUES: &[&str] = &[
    "nan",
    "+nan",
    "-nan",
    "inf",
    "+inf",
    "-inf",
    "-1",
    "-1.0",
    "0",
    "0.0",
    "-0.0",
    "1",
    "1.0",
    "2",
    "3",
    "4",
    "6",
    "64",
    "65",
    "0.5",
    "0.9",
    "0.999999999",
    "1.000000001",
    "1e-3",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e-308",
    "5e-324",
    "1e-200",
    "1e200",
    "1e400",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551615",
    "4294967295",
    "4294967296",
    "99999999999999999999999",
    "1000000000000",
    "\"text\"",
    "\"\"",
    "'single'",
    "[1, 2]",
    "[]",
    "[nan]",
    "{}",
    "{ a = 1 }",
    "true",
    "false",
    "1979-05-27",
    "\"auto\"",
    "\"Auto\"",
    "\"kick\"",
    "\"exact\"",
    "\"bmcsl\"",
    "\"disks\"",
    "\"dilute\"",
    "\"gaussian\"",
    "\"uniform\"",
    "\"paper-uniform\"",
];

const PUNCTUATION: &[&str] = &["=", "[", "]", "[[", "]]", "\n", "\"", ",", "{", "}", ".", "#", " ", "\t", "'", "\\"];

fn pick<'a>(rng: &mut ChaCha8Rng, from: &[&'a str]) -> &'a str {
    from[rng.random_range(0..from.len())]
}

/// A random number: uniform, log-uniform over many decades, or an integer.
fn random_number(rng: &mut ChaCha8Rng) -> String {
    match rng.random_range(0..4) {
        0 => format!("{}", rng.random::<f64>()),
        1 => {
            let e: i32 = rng.random_range(-320..=310);
            let sign = if rng.random_bool(0.2) { "-" } else { "" };
            format!("{sign}{}e{e}", rng.random_range(1..10))
        }
        2 => format!("{}", rng.random_range(-10i64..200)),
        _ => format!("{}", rng.random::<i64>()),
    }
}

fn random_value(rng: &mut ChaCha8Rng) -> String {
    if rng.random_bool(0.5) { pick(rng, VALUES).to_string() } else { random_number(rng) }
}

/// Random bytes (read as UTF-8 with replacement characters, as a file read would fail or give).
fn random_bytes(rng: &mut ChaCha8Rng) -> String {
    let n = rng.random_range(0..400);
    let bytes: Vec<u8> = (0..n).map(|_| rng.random()).collect();
    String::from_utf8_lossy(&bytes).into_owned()
}

/// TOML-ish token soup: lines of `key = value` under random table headers, with stray punctuation.
fn token_soup(rng: &mut ChaCha8Rng) -> String {
    let mut s = String::new();
    let lines = rng.random_range(0..40);
    for _ in 0..lines {
        match rng.random_range(0..10) {
            0 | 1 => s.push_str(pick(rng, HEADERS)),
            2 => {
                for _ in 0..rng.random_range(1..8) {
                    s.push_str(pick(rng, PUNCTUATION));
                    if rng.random_bool(0.3) {
                        s.push_str(pick(rng, KEYS));
                    }
                }
            }
            _ => {
                s.push_str(pick(rng, KEYS));
                s.push_str(" = ");
                s.push_str(&random_value(rng));
            }
        }
        s.push('\n');
    }
    s
}

/// One random mutation of a scene's text.
fn mutate_once(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    let k = rng.random_range(0..lines.len());
    match rng.random_range(0..10) {
        0 => {
            lines.remove(k);
        }
        1 => {
            let l = lines[k].clone();
            lines.insert(k, l);
        }
        2..=5 => {
            // Swap a value: the right-hand side of a random `key = value` line.
            let assignments: Vec<usize> = (0..lines.len()).filter(|&i| lines[i].contains('=')).collect();
            if !assignments.is_empty() {
                let i = assignments[rng.random_range(0..assignments.len())];
                let key = lines[i].split('=').next().unwrap_or("").trim().to_string();
                lines[i] = format!("{key} = {}", random_value(rng));
            }
        }
        6 => {
            let j = rng.random_range(0..lines.len());
            lines.swap(k, j);
        }
        7 => {
            // A key from elsewhere, or a whole table header.
            let extra = if rng.random_bool(0.5) {
                format!("{} = {}", pick(rng, KEYS), random_value(rng))
            } else {
                pick(rng, HEADERS).to_string()
            };
            lines.insert(k, extra);
        }
        8 => {
            let joined = lines.join("\n");
            let cut = rng.random_range(0..=joined.len());
            let bytes = &joined.as_bytes()[..cut];
            return String::from_utf8_lossy(bytes).into_owned();
        }
        _ => {
            let mut bytes = lines.join("\n").into_bytes();
            for _ in 0..rng.random_range(1..4) {
                if !bytes.is_empty() {
                    let at = rng.random_range(0..bytes.len());
                    bytes[at] ^= 1 << rng.random_range(0..8);
                }
            }
            return String::from_utf8_lossy(&bytes).into_owned();
        }
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

/// One to three mutations (mostly one, so that many mutants still parse and reach the model).
fn mutate(rng: &mut ChaCha8Rng, text: &str) -> String {
    let mut t = text.to_string();
    let n = match rng.random_range(0..20) {
        0..12 => 1,
        12..17 => 2,
        _ => 3,
    };
    for _ in 0..n {
        t = mutate_once(rng, &t);
    }
    t
}

/// The real scenes: every `scenes/*.toml` and the embedded default.
fn real_scenes() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut out = vec![("DEFAULT_SCENE".to_string(), DEFAULT_SCENE.to_string())];
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .expect("scenes/ readable")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    for p in paths {
        let text = std::fs::read_to_string(&p).expect("scene readable");
        out.push((p.file_name().unwrap().to_string_lossy().into_owned(), text));
    }
    out
}

/// How far the cases of all tests got: parsed scenes, `Ok` models, `Ok` MD and DSMC specifications.
static REACHED: [AtomicUsize; 4] = [const { AtomicUsize::new(0) }; 4];

fn reached(stage: usize) {
    REACHED[stage].fetch_add(1, Ordering::Relaxed);
}

/// Non-finite values among named numbers, as `name = value`.
fn non_finite(named: &[(&str, f64)]) -> Vec<String> {
    named.iter().filter(|(_, v)| !v.is_finite()).map(|(n, v)| format!("{n} = {v}")).collect()
}

/// Everything a CLI command does with the text; `Err` describes a silent non-finite parameter.
fn exercise(text: &str) -> Result<(), String> {
    let Ok(scene) = Scene::from_toml(text) else { return Ok(()) };
    reached(0);
    let Ok(model) = scene.to_model() else { return Ok(()) };
    reached(1);
    let m = &model.mixture;
    let mut named = vec![
        ("volume_fraction", m.volume_fraction),
        ("number_density", m.number_density),
        ("collision_density", m.collision_density()),
        ("reduced_mass", m.reduced_mass()),
    ];
    let labels = ["1", "2"];
    let mut values = Vec::new();
    for i in 0..2 {
        values.push((format!("mass{}", labels[i]), m.mass(i)));
        values.push((format!("diameter{}", labels[i]), m.diameter(i)));
        values.push((format!("x{}", labels[i]), m.mole_fraction[i]));
        values.push((format!("M{}", labels[i]), m.reduced_mass_ratio(i)));
        for j in 0..2 {
            values.push((format!("alpha{}{}", labels[i], labels[j]), m.alpha[i][j]));
            values.push((format!("g{}{}", labels[i], labels[j]), model.contact[i][j]));
            values.push((format!("mu{}{}", labels[i], labels[j]), m.mu(i, j)));
            values.push((format!("sigma{}{}", labels[i], labels[j]), m.sigma(i, j)));
        }
    }
    if let Some(b) = &model.bath {
        values.extend([
            ("gamma_b".to_string(), b.gamma_b),
            ("xi_b2".to_string(), b.xi_b2),
            ("beta".to_string(), b.beta),
            ("lambda".to_string(), b.lambda),
        ]);
    }
    let p = model.collision_parameters();
    values.push(("prefactor".to_string(), p.prefactor));
    for i in 0..2 {
        values.push((format!("collision x{}", labels[i]), p.x[i]));
        values.push((format!("collision M{}", labels[i]), p.big_m[i]));
    }
    named.extend(values.iter().map(|(n, v)| (n.as_str(), *v)));
    let bad = non_finite(&named);
    if !bad.is_empty() {
        return Err(format!("Ok model with non-finite parameters: {}", bad.join(", ")));
    }
    let _ = model.warnings();
    #[cfg(feature = "md")]
    if let Some(md) = &scene.md
        && let Ok(spec) = md.to_run(&model)
    {
        reached(2);
        let c = &spec.config;
        let bad = non_finite(&[("md window", c.window), ("md box_length", c.box_length), ("md tc", c.tc)]);
        if !bad.is_empty() {
            return Err(format!("Ok MD run with non-finite parameters: {}", bad.join(", ")));
        }
        let _ = spec.plan.total_windows * spec.replicas as u64;
    }
    #[cfg(feature = "dsmc")]
    if let Ok(spec) = scene.dsmc_spec() {
        reached(3);
        let mut named = vec![
            ("dsmc dt", spec.dt),
            ("dsmc number_density", spec.number_density),
            ("dsmc collision_density", spec.collision_density),
            ("dsmc reduced_mass", spec.reduced_mass),
            ("dsmc sample_time", spec.sample_time()),
        ];
        for (i, row) in spec.kernel.iter().enumerate() {
            for (j, k) in row.iter().enumerate() {
                named.push((["dsmc kernel11", "dsmc kernel12", "dsmc kernel21", "dsmc kernel22"][2 * i + j], *k));
            }
        }
        let bad = non_finite(&named);
        if !bad.is_empty() {
            return Err(format!("Ok DSMC run with non-finite parameters: {}", bad.join(", ")));
        }
        // What `enskog dsmc` computes for its progress bar.
        let _ = spec.total_samples() * spec.replicas as u64;
        let _ = spec.fokker_planck_bath();
    }
    Ok(())
}

thread_local! {
    /// Set while a case runs: its panics are recorded, not printed.
    static IN_CASE: Cell<bool> = const { Cell::new(false) };
    /// Where the last panic of a case on this thread happened.
    static PANIC_AT: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Install (once, for all test threads) a panic hook that records where a case panicked and leaves every other
/// panic, such as a failing assertion of a test, to the default hook.
fn install_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_CASE.with(Cell::get) {
                PANIC_AT.with(|p| *p.borrow_mut() = info.location().map(|l| l.to_string()));
            } else {
                default(info);
            }
        }));
    });
}

/// Run one case; the description of a panic or a silent non-finite parameter, if any.
fn check(text: &str) -> Option<String> {
    install_hook();
    IN_CASE.with(|c| c.set(true));
    let outcome = catch_unwind(AssertUnwindSafe(|| exercise(text)));
    IN_CASE.with(|c| c.set(false));
    match outcome {
        Ok(Ok(())) => None,
        Ok(Err(silent)) => Some(silent),
        Err(payload) => {
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "(non-string panic payload)".to_string());
            let at = PANIC_AT.with(|p| p.borrow_mut().take()).unwrap_or_else(|| "?".to_string());
            Some(format!("panic at {at}: {msg}"))
        }
    }
}

/// Cases per family: `FUZZ_SCENE_CASES` or `default`.
fn cases(default: usize) -> usize {
    std::env::var("FUZZ_SCENE_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// Run `n` cases from `generate`, seeded by `seed`; panic with the failing inputs.
fn run_family(name: &str, seed: u64, n: usize, mut generate: impl FnMut(&mut ChaCha8Rng) -> String) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut failures = Vec::new();
    for case in 0..n {
        let text = generate(&mut rng);
        if let Some(what) = check(&text) {
            failures.push(format!("{name} case {case} (seed {seed}): {what}\ninput:\n{text:?}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {n} {name} cases failed; the first ones:\n\n{}",
        failures.len(),
        failures.iter().take(8).cloned().collect::<Vec<_>>().join("\n\n")
    );
}

#[test]
fn the_real_scenes_pass_the_checks() {
    for (name, text) in real_scenes() {
        assert_eq!(check(&text), None, "{name}");
        assert!(Scene::from_toml(&text).and_then(|s| s.to_model()).is_ok(), "{name} is a valid scene");
    }
}

#[test]
fn random_bytes_never_panic() {
    run_family("random-bytes", 0xB17E5, cases(3000), random_bytes);
}

#[test]
fn token_soup_never_panics() {
    run_family("token-soup", 0x5009, cases(4000), token_soup);
}

#[test]
fn mutated_scenes_never_panic_or_give_non_finite_models() {
    let scenes = real_scenes();
    let before: Vec<usize> = REACHED.iter().map(|r| r.load(Ordering::Relaxed)).collect();
    let n = cases(6000);
    run_family("mutation", 0x3C3E, n, |rng| {
        let (_, text) = &scenes[rng.random_range(0..scenes.len())];
        mutate(rng, text)
    });
    // The mutations must reach the deep paths, not only the parser (other tests run concurrently and add to the
    // counters, so these are lower bounds on what this test needs).
    let got: Vec<usize> = REACHED.iter().zip(&before).map(|(r, b)| r.load(Ordering::Relaxed) - b).collect();
    eprintln!(
        "mutations: {n} cases, {} parsed, {} Ok models, {} Ok MD runs, {} Ok DSMC runs",
        got[0], got[1], got[2], got[3]
    );
    assert!(got[1] * 10 > n && got[2] * 30 > n && got[3] * 10 > n, "the mutations reach too few deep paths: {got:?}");
}

/// Targeted cases: every value of [`VALUES`] in every assignment of every real scene (the mutations above reach
/// these only at random).
#[test]
fn every_extreme_value_in_every_key_of_the_real_scenes() {
    let mut failures = Vec::new();
    let mut n = 0;
    for (name, text) in real_scenes() {
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let Some((key, _)) = line.split_once('=') else { continue };
            if line.trim_start().starts_with('#') {
                continue;
            }
            for v in VALUES {
                let mut l = lines.clone();
                let swapped = format!("{} = {v}", key.trim());
                l[i] = &swapped;
                let t = l.join("\n");
                n += 1;
                if let Some(what) = check(&t) {
                    failures.push(format!("{name}: `{swapped}` (line {}): {what}", i + 1));
                }
            }
        }
    }
    assert!(n > 1000, "only {n} targeted cases");
    assert!(failures.is_empty(), "{} of {n} targeted cases failed:\n{}", failures.len(), failures.join("\n"));
}
