//! The `enskog` binary: default run, JSON output, and bad input (named field, exit code 2, no panic).

use std::process::Command;

fn enskog(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_enskog")).args(args).output().expect("binary runs")
}

fn with_scene(text: &str, args: &[&str]) -> std::process::Output {
    let dir = std::env::temp_dir().join(format!("enskog-cli-{}-{}", std::process::id(), rand_suffix(text)));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    let mut all: Vec<&str> = args.to_vec();
    let p = path.to_str().unwrap().to_string();
    all.push(&p);
    let out = enskog(&all);
    let _ = std::fs::remove_dir_all(&dir);
    out
}

fn rand_suffix(text: &str) -> u64 {
    text.bytes().fold(1469598103934665603u64, |h, b| (h ^ b as u64).wrapping_mul(1099511628211))
}

const GOOD: &str = include_str!("../scenes/fig1.toml");

#[test]
fn no_arguments_runs_the_default_scene() {
    let out = enskog(&[]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("T1/T2") && text.contains("lambda1") && text.contains("Fig. 1"), "{text}");
}

#[test]
fn steady_json_has_the_documented_keys() {
    let out = with_scene(GOOD, &["steady", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["temperature_ratio", "chi1", "lambda1", "lambda2", "xi_star", "omega_star", "temperature"] {
        assert!(v[key].is_number(), "{key}: {}", v[key]);
    }
    // The undriven scene has null bath quantities.
    let hcs: String = GOOD.split("[bath]").next().unwrap().to_string() + "[contact]\nmodel = \"bmcsl\"\n";
    let out = with_scene(&hcs, &["steady", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["xi_star", "omega_star", "temperature"] {
        assert!(v[key].is_null(), "{key}");
    }
    assert!(v["temperature_ratio"].is_number());
}

/// Each bad scene must fail with exit code 2 and an error naming the field.
#[test]
fn bad_scenes_name_the_field_and_exit_2() {
    let cases: Vec<(String, &str)> = vec![
        (GOOD.replace("dimension = 3\n", ""), "dimension"),
        (GOOD.replace("alpha = 0.9", "alpha = 1.5"), "restitution.alpha"),
        (GOOD.replace("alpha = 0.9", "alpha = 0.0"), "restitution.alpha"),
        (GOOD.replacen("mass = 10.0", "mass = -1.0", 1), "species[1].mass"),
        (GOOD.replacen("diameter = 0.01", "diameter = nan", 1), "species[1].diameter"),
        (GOOD.replace("volume_fraction = 0.00785", "volume_fraction = 0.8"), "volume_fraction"),
        (GOOD.replace("volume_fraction = 0.00785", "volume_fraction = nan"), "volume_fraction"),
        (GOOD.replace("gamma_b = 0.1", "gamma_b = 0.1\nunknown_key = 3"), "unknown_key"),
        (GOOD.replacen("volume_share = 0.5", "volume_share = 0.7", 1), "volume_share"),
        (GOOD.replace("dimension = 3", "dimension = 1"), "dimension"),
        (GOOD.replace("model = \"bmcsl\"", "model = \"disks\""), "contact.model"),
        (GOOD.replace("xi_b2 = 0.2", "xi_b2 = inf"), "bath.xi_b2"),
    ];
    for (scene, field) in cases {
        let out = with_scene(&scene, &["steady"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{field}: {err}");
        assert!(err.contains(field), "error does not name `{field}`: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn missing_scene_file_is_a_clean_error() {
    let out = enskog(&["steady", "/nonexistent/scene.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/scene.toml"));
}

#[test]
fn audit_json_lists_every_check_with_the_documented_keys() {
    let out = enskog(&["audit", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let list = v.as_array().unwrap();
    assert!(list.len() >= 52);
    for o in list {
        for key in ["id", "equation", "verdict", "detail"] {
            assert!(o[key].is_string(), "{key} in {o}");
        }
        assert!(["verified", "corrected", "inconsistent", "unverifiable"].contains(&o["verdict"].as_str().unwrap()));
    }
}

#[test]
fn sweep_json_lists_points_and_rejects_bad_ranges() {
    let out = enskog(&["sweep", "--parameter", "alpha", "--from", "0.7", "--to", "1.0", "--points", "4", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let list = v.as_array().unwrap();
    assert_eq!(list.len(), 4);
    // alpha = 1 with beta = 1, lambda = 2: equipartition.
    assert!((list[3]["temperature_ratio"].as_f64().unwrap() - 1.0).abs() < 1e-10);
    // A point's failure reason is keyed `failure` (null when solved): `err`/`_err` keys mean standard errors.
    assert!(list.iter().all(|p| p["failure"].is_null() && p.get("error").is_none()), "{list:?}");
    let out = enskog(&["sweep", "--parameter", "alpha", "--from", "0.7", "--to", "1.3", "--points", "4"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("restitution.alpha"));
}

#[test]
fn a_scene_past_the_fluid_range_warns_on_stderr_and_keeps_stdout_json() {
    let dense = GOOD.replace("volume_fraction = 0.00785", "volume_fraction = 0.6");
    assert_ne!(dense, GOOD, "the scene file changed: the test does not set phi");
    let out = with_scene(&dense, &["steady", "--json"]);
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("warning") && err.contains("bmcsl") && err.contains("0.494"), "{err}");
    serde_json::from_slice::<serde_json::Value>(&out.stdout).expect("stdout stays pure JSON");
    // Inside the fluid range: no warning.
    let out = with_scene(GOOD, &["steady", "--json"]);
    assert!(!String::from_utf8(out.stderr).unwrap().contains("warning"));
}

#[test]
fn second_sonine_reports_a3_and_the_transient_ends_at_the_steady_state() {
    let steady = with_scene(GOOD, &["steady", "--approximation", "sonine2", "--json"]);
    assert!(steady.status.success());
    let s: serde_json::Value = serde_json::from_slice(&steady.stdout).unwrap();
    let a3 = s["a3"].as_array().expect("a3 with sonine2");
    assert_eq!(a3.len(), 2);
    // The first Sonine approximation has no a3 key (the earlier JSON layout is unchanged).
    let first: serde_json::Value = serde_json::from_slice(&with_scene(GOOD, &["steady", "--json"]).stdout).unwrap();
    assert!(first.get("a3").is_none());
    let path = with_scene(GOOD, &["transient", "--approximation", "sonine2", "--json", "--samples", "5"]);
    assert!(path.status.success(), "{}", String::from_utf8_lossy(&path.stderr));
    let p: serde_json::Value = serde_json::from_slice(&path.stdout).unwrap();
    let end = p.as_array().unwrap().last().unwrap();
    for (key, steady_value) in [("chi1", &s["chi1"]), ("lambda2", &s["lambda2"])] {
        let (a, b) = (end[key].as_f64().unwrap(), steady_value.as_f64().unwrap());
        assert!((a - b).abs() < 1e-8, "{key}: transient end {a} vs steady {b}");
    }
    let (a, b) = (end["a3"][1].as_f64().unwrap(), a3[1].as_f64().unwrap());
    assert!((a - b).abs() < 1e-8, "a3_2: transient end {a} vs steady {b}");
    // The printed equations have no time map: a named flag error, exit 2.
    let printed = with_scene(GOOD, &["transient", "--approximation", "printed"]);
    assert_eq!(printed.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&printed.stderr).contains("--approximation"));
}

/// `enskog ... | head`: a reader that closes the pipe early ends the run quietly (status 0), with no panic.
/// The 3000-point sweep writes ≈ 770 kB, far beyond a pipe's buffer, so the write meets the closed pipe;
/// before `cli::print` handled it, this run panicked ("failed printing to stdout: Broken pipe").
#[test]
fn a_closed_stdout_ends_the_run_quietly() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_enskog"))
        .args(["sweep", "--parameter", "alpha", "--from", "0.5", "--to", "1", "--points", "3000", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("binary runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.code(), Some(0), "{stderr}");
}
