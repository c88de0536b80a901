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
    assert_eq!(v["error"], "one standard error");
    assert_eq!(v["method"], "dsmc");
    assert!(v["theory"]["sonine"]["temperature_ratio"].as_f64().is_some());
    assert_eq!(v["appendix_zeta_at_measured_state"].as_array().unwrap().len(), 2);
    // Same seed, same numbers.
    let again: serde_json::Value =
        serde_json::from_slice(&common::enskog(&["dsmc", p.to_str().unwrap(), "--json"]).stdout).unwrap();
    assert_eq!(v["temperature_ratio"], again["temperature_ratio"]);
}

/// MD and DSMC name the same quantities the same way: every key of MD's JSON (top level and series rows) that
/// is not MD-only is in DSMC's too, with a number (or null) of the same kind, and every estimate has its
/// `_err`. A renamed key in either report fails this.
#[test]
fn md_and_dsmc_reports_share_their_field_names() {
    let md_table = "\n[md]\nparticles = 200\ndt = 0.05\nequilibration = 2.0\nduration = 4.0\nsample_every = 0.5\n\
                    replicas = 2\nseed = 3\nnoise = \"paper-uniform\"\ninitial_temperature = 1.0\n";
    let p = common::scene_file("dsmc-cli", "both.toml", &format!("{}{md_table}", scene_text()));
    let run = |method: &str| {
        let out = common::enskog(&[method, p.to_str().unwrap(), "--json"]);
        assert!(out.status.success(), "{method}: {}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let (md, dsmc) = (run("md"), run("dsmc"));
    let md_only = ["box_length", "compressibility", "compressibility_err", "tc_events", "kick_interval"];
    let keys = |v: &serde_json::Value| v.as_object().unwrap().keys().cloned().collect::<Vec<_>>();
    for k in keys(&md).iter().filter(|k| !md_only.contains(&k.as_str())) {
        assert!(dsmc.get(k).is_some(), "DSMC lacks MD's key `{k}`");
        assert_eq!(md[k].is_number(), dsmc[k].is_number(), "key `{k}`: {} vs {}", md[k], dsmc[k]);
        if md[k].is_number()
            && ![
                "collisions",
                "collisions_per_second",
                "wall_seconds",
                "particles",
                "replicas",
                "dimension",
                "steady_samples_per_replica",
                "xi_star",
            ]
            .contains(&k.as_str())
            && !k.ends_with("_err")
        {
            assert!(md.get(format!("{k}_err")).is_some(), "estimate `{k}` without `{k}_err`");
        }
    }
    for k in keys(&md["series"][0]) {
        assert!(dsmc["series"][0].get(&k).is_some(), "DSMC's series lacks MD's key `{k}`");
    }
    for k in keys(&md["theory"]) {
        assert!(dsmc["theory"].get(&k).is_some(), "DSMC's theory lacks MD's key `{k}`");
    }
    assert_eq!((md["method"].as_str(), md["error"].as_str()), (Some("md"), Some("one standard error")));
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
