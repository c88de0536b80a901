//! The `enskog md` command: errors, JSON keys, and checkpoint/resume equal to an uninterrupted run.

mod common;

/// The run table; the physics is scenes/md-quick.toml (dilute, m1/m2 = 4, alpha = 0.9, the bath of eq. (35)).
const TABLE: &str = r#"
[md]
particles = 300
dt = 0.05
equilibration = 5.0
duration = 10.0
sample_every = 0.5
replicas = 2
seed = 3
noise = "paper-uniform"
initial_temperature = 1.0
"#;

/// The scene: scenes/md-quick.toml physics with [`TABLE`].
fn scene_text() -> String {
    format!("{}{TABLE}", common::physics_toml("md-quick"))
}

#[test]
fn missing_md_table_is_named() {
    let text = &common::physics_toml("md-quick");
    let p = common::scene_file("md-cli", "nomd.toml", text);
    let out = common::enskog(&["md", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("[md]"), "{err}");
}

#[test]
fn json_report_and_resume_equal_an_uninterrupted_run() {
    let p = common::scene_file("md-cli", "scene.toml", &scene_text());
    let ps = p.to_str().unwrap();
    let whole = common::enskog(&["md", ps, "--json"]);
    assert!(whole.status.success(), "{}", String::from_utf8_lossy(&whole.stderr));
    let a: serde_json::Value = serde_json::from_slice(&whole.stdout).unwrap();
    for k in [
        "temperature_ratio",
        "temperature_ratio_err",
        "lambda1",
        "lambda1_err",
        "lambda2",
        "lambda2_err",
        "temperature",
        "temperature_err",
        "collisions",
        "collisions_per_second",
    ] {
        assert!(a[k].is_number(), "key {k} in {a}");
    }
    assert!(a["theory"]["sonine"]["temperature_ratio"].is_number());
    assert!(a["theory"]["maxwellian"]["temperature_ratio"].is_number());
    // paper-uniform noise: the theory is evaluated with the effective xi_b^2 = 0.2/3.
    assert!((a["theory"]["effective_xi_b2"].as_f64().unwrap() - 0.2 / 3.0).abs() < 1e-15);
    // Interrupt inside the second replica (a replica is 300 windows), then resume.
    let ck = p.with_extension("ckpt");
    let cks = ck.to_str().unwrap();
    let first = common::enskog(&["md", ps, "--checkpoint", cks, "--stop-after", "420"]);
    assert!(first.status.success(), "{}", String::from_utf8_lossy(&first.stderr));
    assert!(first.stdout.is_empty());
    let rest = common::enskog(&["md", ps, "--json", "--resume", cks]);
    assert!(rest.status.success(), "{}", String::from_utf8_lossy(&rest.stderr));
    let b: serde_json::Value = serde_json::from_slice(&rest.stdout).unwrap();
    for k in ["temperature_ratio", "temperature_ratio_err", "lambda1", "lambda2", "temperature", "collisions", "series"]
    {
        assert_eq!(a[k], b[k], "key {k}");
    }
}
