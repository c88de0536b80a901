//! The `enskog dsmc` command: JSON keys (those of `enskog md --json` plus the sixth cumulants and cooling
//! rates), the table, the speed-distribution files, and exit code 2 naming the key on bad input.

mod common;

/// The run table; the physics is scenes/md-quick.toml (dilute, m1/m2 = 4, alpha = 0.9, the bath of eq. (35)).
const TABLE: &str = r#"
[dsmc]
particles = 500
dt = 0.1
equilibration = 5.0
duration = 20.0
sample_every = 0.5
replicas = 2
seed = 3
"#;

/// The scene: scenes/md-quick.toml physics with [`TABLE`].
fn scene_text() -> String {
    format!("{}{TABLE}", common::physics_toml("md-quick"))
}

#[test]
fn json_has_the_md_keys_and_the_dsmc_extras() {
    let p = common::scene_file("dsmc-cli", "ok.toml", &scene_text());
    let out = common::enskog(&["dsmc", p.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "temperature_ratio",
        "lambda1",
        "lambda2",
        "temperature",
        "chi1",
        "sixth_cumulant1",
        "sixth_cumulant2",
        "zeta1",
        "zeta2",
        "cooling_rate",
    ] {
        assert!(v[key].as_f64().unwrap().is_finite(), "{key}");
        let err = v[format!("{key}_err")].as_f64().unwrap();
        assert!(err.is_finite() && err > 0.0, "{key}_err = {err}");
    }
    assert!(v["collisions"].as_u64().unwrap() > 0);
    assert!(v["collisions_per_second"].as_f64().unwrap() > 0.0);
    assert_eq!(v["confidence"], "one standard error");
    assert!(v["theory"]["sonine"]["temperature_ratio"].as_f64().is_some());
    assert_eq!(v["appendix_zeta_at_measured_state"].as_array().unwrap().len(), 2);
    // Same seed, same numbers.
    let again: serde_json::Value =
        serde_json::from_slice(&common::enskog(&["dsmc", p.to_str().unwrap(), "--json"]).stdout).unwrap();
    assert_eq!(v["temperature_ratio"], again["temperature_ratio"]);
}

#[test]
fn table_and_plot_files() {
    let p = common::scene_file("dsmc-cli", "plot.toml", &scene_text());
    let dir = p.parent().unwrap().join("plots");
    let out = common::enskog(&["dsmc", p.to_str().unwrap(), "--plot", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("T1/T2") && text.contains("Sonine") && text.contains("sixth cumulants"), "{text}");
    for f in ["dsmc-speed.csv", "dsmc-series.csv", "dsmc-speed.svg", "dsmc-speed.png"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(dir.join("dsmc-speed.csv")).unwrap();
    assert!(csv.starts_with("x,p1,p1_err,p2,p2_err,maxwellian"));
}

#[test]
fn bad_input_exits_2_naming_the_key() {
    for (replace, key) in
        [("particles = 500", "particles = 1"), ("dt = 0.1", "dt = -0.1"), ("replicas = 2", "replicas = 0")]
    {
        let p = common::scene_file("dsmc-cli", "bad.toml", &scene_text().replace(replace, key));
        let out = common::enskog(&["dsmc", p.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{key}");
        let name = key.split(' ').next().unwrap();
        assert!(String::from_utf8_lossy(&out.stderr).contains(&format!("dsmc.{name}")), "{key}");
    }
    let p = common::scene_file("dsmc-cli", "unknown.toml", &format!("{}speed = 1.0\n", scene_text()));
    let out = common::enskog(&["dsmc", p.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("speed"));
}
