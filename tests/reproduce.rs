//! `enskog reproduce` / `enskog merge`: scale-out bookkeeping (shards, re-runs, kills, completeness, mixed
//! settings, bad input) on the `tiny` preset, and the discriminating end-to-end comparison at phi = 0.00785
//! (DSMC against the Sonine theory with the Maxwellian as the negative control; MD against DSMC with the
//! same kick interval, alpha = 0.88 as the negative control; the long version is ignored).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use enskog::reproduce::compute::compute;
use enskog::reproduce::figure::{Figure, Job, Method, Point, Preset, RunSize};
use enskog::stats::{Estimate, detectable_deviation, two_sided_quantile};

fn enskog(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_enskog")).args(args).output().expect("the enskog binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("enskog-reproduce-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The CSV of a figure without the cpu_seconds column (the only column that is not reproducible).
fn numbers(dir: &Path, fig: &str) -> String {
    let text = std::fs::read_to_string(dir.join(format!("{fig}.csv"))).expect("merged CSV");
    text.lines().map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a).to_string() + "\n").collect()
}

fn ok(o: &Output) {
    assert!(o.status.success(), "exit {:?}\nstderr: {}", o.status.code(), String::from_utf8_lossy(&o.stderr));
}

const FIGS: [&str; 5] = ["fig1", "fig2", "fig3", "fig4", "fig5"];

#[test]
fn shards_and_reruns_give_the_same_numbers_bit_for_bit() {
    let whole = scratch("whole");
    let (s1, s2) = (scratch("s1"), scratch("s2"));
    let merged = scratch("merged");
    let w = whole.to_str().unwrap();
    ok(&enskog(&["reproduce", "all", "--preset", "tiny", "--out", w]));
    ok(&enskog(&["reproduce", "all", "--preset", "tiny", "--out", s1.to_str().unwrap(), "--shard", "1/2"]));
    ok(&enskog(&["reproduce", "all", "--preset", "tiny", "--out", s2.to_str().unwrap(), "--shard", "2/2"]));
    // Each shard alone is incomplete.
    let o = enskog(&["merge", s1.to_str().unwrap(), "--out", merged.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("incomplete"), "{}", String::from_utf8_lossy(&o.stderr));
    ok(&enskog(&["merge", s1.to_str().unwrap(), s2.to_str().unwrap(), "--out", merged.to_str().unwrap()]));
    for fig in FIGS {
        assert_eq!(numbers(&whole, fig), numbers(&merged, fig), "{fig}: sharded != unsharded");
        for ext in ["json", "svg", "png", "md"] {
            assert!(merged.join(format!("{fig}.{ext}")).exists(), "{fig}.{ext}");
        }
    }
    let header = std::fs::read_to_string(whole.join("fig3.csv")).unwrap();
    assert_eq!(
        header.lines().next().unwrap(),
        "figure,case,phi,alpha,parameter,x,method,temperature_ratio,temperature_ratio_err,lambda1,lambda1_err,\
         lambda2,lambda2_err,temperature,temperature_err,replicas,seed,cpu_seconds"
    );

    // A re-run skips every finished point (nothing is recomputed: the files are untouched).
    let some = whole.join("fig3-0001-md.json");
    let before = std::fs::metadata(&some).unwrap().modified().unwrap();
    let o = enskog(&["reproduce", "all", "--preset", "tiny", "--out", w]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stderr).contains("0 to do"), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::metadata(&some).unwrap().modified().unwrap(), before);

    // A killed run: points lost (deleted) and a half-written temporary file left behind; the re-run
    // recomputes exactly the lost points and the result is the same bit for bit.
    let reference: Vec<String> = FIGS.iter().map(|f| numbers(&whole, f)).collect();
    let mut removed = 0;
    for (k, e) in std::fs::read_dir(&whole).unwrap().enumerate() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_str().unwrap().to_string();
        if name.starts_with("fig") && name.matches('-').count() == 2 && k % 3 == 0 {
            std::fs::remove_file(&p).unwrap();
            removed += 1;
        }
    }
    assert!(removed > 5);
    std::fs::write(whole.join("fig3-0001-dsmc.json.partial"), "{\"truncated").unwrap();
    let o = enskog(&["merge", w]);
    assert_eq!(o.status.code(), Some(2), "merge must refuse the damaged directory");
    let o = enskog(&["reproduce", "all", "--preset", "tiny", "--out", w]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stderr).contains(&format!("{removed} to do")));
    for (fig, r) in FIGS.iter().zip(&reference) {
        assert_eq!(&numbers(&whole, fig), r, "{fig}: re-run after a kill differs");
    }

    // A real kill (SIGKILL part-way), then a re-run: the same numbers.
    let killed = scratch("killed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_enskog"))
        .args(["reproduce", "all", "--preset", "tiny", "--out", killed.to_str().unwrap()])
        .stderr(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while std::fs::read_dir(&killed).map_or(0, |d| d.count()) < 10 {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    let _ = child.kill();
    let _ = child.wait();
    ok(&enskog(&["reproduce", "all", "--preset", "tiny", "--out", killed.to_str().unwrap()]));
    for (fig, r) in FIGS.iter().zip(&reference) {
        assert_eq!(&numbers(&killed, fig), r, "{fig}: killed and re-run differs");
    }

    // Mixed settings: a point file of another fingerprint is refused by merge and by reproduce.
    let f = std::fs::read_dir(&s2)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.file_name().unwrap().to_str().unwrap().matches('-').count() == 2)
        .expect("a point file of shard 2");
    let text = std::fs::read_to_string(&f).unwrap();
    let fp = Preset::named("tiny").unwrap().fingerprint();
    std::fs::write(&f, text.replace(&fp, "0123456789abcdef")).unwrap();
    let o = enskog(&["merge", s1.to_str().unwrap(), s2.to_str().unwrap(), "--out", merged.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("mixed settings"), "{}", String::from_utf8_lossy(&o.stderr));
    // The whole shard 2/2 again, so that the damaged file (whichever figure it holds) is one of its jobs.
    let o = enskog(&["reproduce", "all", "--preset", "tiny", "--out", s2.to_str().unwrap(), "--shard", "2/2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--out"));
    for d in [whole, s1, s2, merged, killed] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn bad_input_exits_2_naming_the_flag() {
    for (args, flag) in [
        (vec!["reproduce", "fig6"], "FIG"),
        (vec!["reproduce", "fig3", "--shard", "3/2"], "--shard"),
        (vec!["reproduce", "fig3", "--shard", "0/2"], "--shard"),
        (vec!["reproduce", "fig3", "--shard", "a/b"], "--shard"),
        (vec!["reproduce", "fig3", "--methods", "theory,lbm"], "--methods"),
        (vec!["reproduce", "fig3", "--preset", "huge"], "--preset"),
    ] {
        let o = enskog(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
    let empty = scratch("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = enskog(&["merge", empty.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(empty);
}

/// The steady Fig. 1 mixture (case I at m1/m2 = 10, phi = 0.00785) as a job of a preset.
fn fig1_steady(alpha: f64, method: Method) -> Job {
    Job {
        point: Point {
            figure: Figure::Fig3,
            index: 0,
            case: Some(enskog::reproduce::Case::I),
            phi: 0.00785,
            alpha,
            parameter: "m1/m2".into(),
            x: 10.0,
            simulated: true,
        },
        method,
    }
}

fn value(job: &Job, preset: &Preset) -> enskog::reproduce::Row {
    compute(job, preset, &|| false).unwrap().unwrap().remove(0)
}

/// The allowance for the first-Sonine truncation of T1/T2 that docs/dsmc.md states for this mixture
/// (0.5 % relative; measured there +0.22 %).
const SONINE_ALLOWANCE: f64 = 0.005;

/// DSMC of the point with the exact Ornstein-Uhlenbeck bath step (no kick bias): the reference of the
/// first-Sonine error on T1/T2.
fn dsmc_exact(alpha: f64, particles: usize, replicas: usize, duration: f64) -> Estimate {
    let preset = Preset::named("quick").unwrap();
    let mut scene = enskog::reproduce::figure::scene(&fig1_steady(alpha, Method::Dsmc).point, &preset).unwrap();
    scene.dsmc = Some(enskog::scene::DsmcRecord {
        particles,
        replicas,
        duration,
        equilibration: 100.0,
        seed: fig1_steady(alpha, Method::Dsmc).seed(&preset),
        ..Default::default()
    });
    enskog::dsmc::run(&scene.dsmc_spec().unwrap()).unwrap().temperature_ratio
}

/// Theory against DSMC (exact bath) on T1/T2 at phi = 0.00785, m1/m2 = 10 (the Fig. 1 mixture): within the
/// allowance docs/dsmc.md states plus z standard errors; the Maxwellian T1/T2 (1.0 % off) must be rejected,
/// and the smallest deviation the test can detect must be smaller than that.
fn sonine_against_dsmc(dsmc: Estimate) {
    let preset = Preset::named("quick").unwrap();
    let theory = value(&fig1_steady(0.9, Method::Theory), &preset).temperature_ratio;
    let maxwellian = value(&fig1_steady(0.9, Method::Maxwellian), &preset).temperature_ratio;
    let z = two_sided_quantile(0.99, dsmc.dof);
    let band = SONINE_ALLOWANCE * theory + z * dsmc.err;
    let detectable = SONINE_ALLOWANCE * theory + detectable_deviation(dsmc.err, z, 0.9);
    eprintln!(
        "DSMC T1/T2 = {:.5} ± {:.5}; Sonine {theory:.5} (diff {:+.5}), Maxwellian {maxwellian:.5} (diff {:+.5}); \
         band ±{band:.5}, smallest detectable deviation {detectable:.5}",
        dsmc.value,
        dsmc.err,
        theory - dsmc.value,
        maxwellian - dsmc.value
    );
    assert!(detectable < (maxwellian - dsmc.value).abs(), "too imprecise to see the Maxwellian effect");
    assert!((theory - dsmc.value).abs() <= band, "Sonine T1/T2 outside the allowance");
    assert!((maxwellian - dsmc.value).abs() > band, "the Maxwellian T1/T2 was not rejected");
}

/// MD against DSMC (same kick Delta t) at phi = 0.00785 on T1/T2, lambda1, lambda2: agreement within
/// combined error bars (Bonferroni over the three); DSMC at the `control` alpha must be rejected on T1/T2,
/// and the test must be precise enough to see that effect.
fn md_against_dsmc(preset: &Preset, control: f64) {
    let md = value(&fig1_steady(0.9, Method::Md), preset);
    let dsmc = value(&fig1_steady(0.9, Method::Dsmc), preset);
    let wrong = value(&fig1_steady(control, Method::Dsmc), preset);
    // Student-t thresholds with the difference's (Welch) degrees of freedom: MD's errors come from R replicas.
    let threshold = |d: &Estimate| enskog::stats::bonferroni_t_threshold(0.01, 3, d.dof);
    let check = |name: &str, a: Estimate, b: Estimate| {
        let d = a.minus(&b);
        let z = threshold(&d);
        eprintln!(
            "{name}: MD {:.5} ± {:.5}, DSMC {:.5} ± {:.5}, z = {:+.2} (threshold {z:.2}, {:?} dof)",
            a.value,
            a.err,
            b.value,
            b.err,
            d.z(0.0),
            d.dof
        );
        assert!(d.z(0.0).abs() <= z, "{name}: MD and DSMC disagree");
    };
    check("T1/T2", md.temperature_ratio(), dsmc.temperature_ratio());
    check("lambda1", md.lambda(0), dsmc.lambda(0));
    check("lambda2", md.lambda(1), dsmc.lambda(1));
    let d = md.temperature_ratio().minus(&wrong.temperature_ratio());
    let z = threshold(&d);
    let effect = (wrong.temperature_ratio - dsmc.temperature_ratio).abs();
    let detectable = detectable_deviation(d.err, z, 0.9);
    eprintln!(
        "alpha = {control}: DSMC {:.5}, effect {effect:.5}, z = {:+.2}, detectable {detectable:.5}",
        wrong.temperature_ratio,
        d.z(0.0)
    );
    assert!(detectable < effect, "too imprecise to see alpha 0.9 -> {control}");
    assert!(d.z(0.0).abs() > z, "MD at alpha = 0.9 was not told from DSMC at alpha = {control}");
}

/// Small runs at the kick interval 0.01 t0 with DSMC at MD's N (like with like: same N, kick and estimator,
/// docs/observables.md).
fn short_preset() -> Preset {
    let mut p = Preset::named("quick").unwrap();
    p.kick_dt = 0.01;
    p.dsmc = RunSize { particles: 1000, replicas: 16, equilibration: 50.0, duration: 600.0, sample_every: 1.0 };
    p.md = RunSize { particles: 1000, replicas: 8, equilibration: 50.0, duration: 200.0, sample_every: 1.0 };
    p
}

#[test]
fn sonine_theory_agrees_with_dsmc_on_the_temperature_ratio_and_the_maxwellian_does_not() {
    sonine_against_dsmc(dsmc_exact(0.9, 5000, 4, 800.0));
}

/// Long: `cargo test --release --test reproduce -- --ignored md_and_dsmc` (10 min wall on 2 cores at load 4;
/// measured: T1/T2 MD 0.92629 ± 0.00193 vs DSMC 0.92837 ± 0.00082, z = -0.99; alpha = 0.88 effect 0.0103,
/// detectable 0.0089, z = +3.87).
#[test]
#[ignore]
fn md_and_dsmc_agree_at_the_dilute_density_and_alpha_088_is_rejected() {
    md_against_dsmc(&short_preset(), 0.88);
}

/// The default-run version: 8 MD replicas of 60 t0 (7 dof: with 4 replicas the Student-t threshold of 3 dof
/// left the alpha = 0.8 effect undetectable) and a coarser control, alpha = 0.8, whose effect on T1/T2 this
/// sample size can see (the test asserts it).
#[test]
fn md_and_dsmc_agree_at_the_dilute_density_and_alpha_08_is_rejected() {
    let mut p = short_preset();
    p.dsmc = RunSize { particles: 1000, replicas: 8, equilibration: 50.0, duration: 300.0, sample_every: 1.0 };
    p.md = RunSize { particles: 1000, replicas: 8, equilibration: 30.0, duration: 60.0, sample_every: 1.0 };
    md_against_dsmc(&p, 0.8);
}

/// The seed path components are the explicit discriminants of `Figure` and `Method`, fixed to the values
/// every earlier point file was computed with (the methods beyond the first Sonine, `sonine-nonlinear`
/// and `sonine2`, took 6 and 7), so no job's seed, and hence no DSMC or MD number, depends on the declaration
/// order.
#[test]
fn beyond_sonine_methods_keep_the_earlier_seeds() {
    let numbers: Vec<(&str, u64)> = Method::ALL.iter().map(|m| (m.name(), m.seed_component())).collect();
    for (name, n) in [("theory", 1), ("maxwellian", 2), ("dsmc", 3), ("md", 4), ("dsmc-exact", 5)] {
        assert!(numbers.contains(&(name, n)), "{name} must keep seed component {n}: {numbers:?}");
    }
    assert!(numbers.contains(&("sonine-nonlinear", 6)) && numbers.contains(&("sonine2", 7)), "{numbers:?}");
    let figures: Vec<u64> = Figure::ALL.iter().map(Figure::seed_component).collect();
    assert_eq!(figures, [1, 2, 3, 4, 5]);
    let preset = Preset::named("quick").unwrap();
    let dsmc = fig1_steady(0.9, Method::Dsmc);
    assert_eq!(dsmc.seed(&preset), enskog::run::replica_seed(preset.seed, &[3, 0, 3]));
    for m in ["sonine3", "sonine2,sonine", "second-sonine"] {
        let o = enskog(&["reproduce", "fig3", "--preset", "tiny", "--methods", m]);
        assert_eq!(o.status.code(), Some(2), "--methods {m}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("--methods"), "--methods {m}");
    }
}

/// The `sonine-nonlinear` and `sonine2` rows of `enskog reproduce` (and the `theory` rows) are those of
/// `enskog steady SCENE --approximation A --json` at the same point, number for number (both JSON texts are
/// written by the same serializer from the same f64, so equality is exact), a3_i included; the Fig. 1
/// transient rows of `sonine2` carry a3_i, those of the first Sonine do not.
#[test]
fn beyond_sonine_rows_equal_enskog_steady_at_the_same_point() {
    let dir = scratch("beyond");
    let d = dir.to_str().unwrap();
    ok(&enskog(&["reproduce", "fig3", "--preset", "tiny", "--methods", "theory,sonine-nonlinear,sonine2", "--out", d]));
    ok(&enskog(&["reproduce", "fig1", "--preset", "tiny", "--methods", "theory,sonine2", "--out", d]));
    let preset = Preset::named("tiny").unwrap();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fig3.json")).unwrap()).unwrap();
    let rows = json["rows"].as_array().unwrap();
    let points = enskog::reproduce::figure::points(Figure::Fig3, &preset);
    let mut compared = 0;
    for (method, approximation) in
        [("theory", "sonine"), ("sonine-nonlinear", "sonine-nonlinear"), ("sonine2", "sonine2")]
    {
        let mine: Vec<&serde_json::Value> = rows.iter().filter(|r| r["method"] == method).collect();
        assert_eq!(mine.len(), points.len(), "{method}: one row per point");
        for r in mine {
            let p = points
                .iter()
                .find(|p| {
                    r["phi"].as_f64() == Some(p.phi)
                        && r["alpha"].as_f64() == Some(p.alpha)
                        && r["x"].as_f64() == Some(p.x)
                })
                .expect("the row's point");
            let scene = dir.join(format!("scene-{:04}.toml", p.index));
            std::fs::write(&scene, enskog::reproduce::figure::scene_toml(p, &preset).unwrap()).unwrap();
            let o = enskog(&["steady", scene.to_str().unwrap(), "--approximation", approximation, "--json"]);
            ok(&o);
            let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            for (row_key, steady_key) in [
                ("temperature_ratio", "temperature_ratio"),
                ("lambda1", "lambda1"),
                ("lambda2", "lambda2"),
                ("temperature", "temperature"),
            ] {
                assert_eq!(r[row_key], s[steady_key], "{method} at {}: {row_key}", p.index);
            }
            if method == "sonine2" {
                assert!(s["a3"][1].as_f64().unwrap().abs() > 1e-4, "a3 of the steady state is not zero");
                assert_eq!((&r["a3_1"], &r["a3_2"]), (&s["a3"][0], &s["a3"][1]), "sonine2 at {}: a3", p.index);
                assert_eq!(r["a3_1_err"].as_f64(), Some(0.0));
            } else {
                assert!(r["a3_1"].is_null() && r["a3_2"].is_null(), "{method} has no a3: {r}");
            }
            compared += 1;
        }
    }
    assert_eq!(compared, 3 * points.len());
    // Negative control: the second-Sonine row is not the first-Sonine steady state.
    let r = rows.iter().find(|r| r["method"] == "sonine2").unwrap();
    let p = points.iter().find(|p| r["x"].as_f64() == Some(p.x) && r["phi"].as_f64() == Some(p.phi)).unwrap();
    let scene = dir.join("control.toml");
    std::fs::write(&scene, enskog::reproduce::figure::scene_toml(p, &preset).unwrap()).unwrap();
    let o = enskog(&["steady", scene.to_str().unwrap(), "--approximation", "sonine", "--json"]);
    let s: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_ne!(r["lambda2"], s["lambda2"], "the comparison would not see a wrong approximation");

    let fig1: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fig1.json")).unwrap()).unwrap();
    let rows = fig1["rows"].as_array().unwrap();
    let s2: Vec<&serde_json::Value> = rows.iter().filter(|r| r["method"] == "sonine2").collect();
    assert!(s2.len() > 2);
    assert_eq!(s2[0]["a3_2"].as_f64(), Some(0.0), "a3_i(0) = 0: the Maxwellian start");
    assert!(s2.last().unwrap()["a3_2"].as_f64().unwrap() < 0.0, "a3_2 develops (negative, as the steady state)");
    assert!(rows.iter().filter(|r| r["method"] == "theory").all(|r| r["a3_1"].is_null()));
    let _ = std::fs::remove_dir_all(dir);
}

/// Point files written before the a3 fields existed (no `a3_1`, ... keys) still merge: a3 reads as NaN and is
/// `null` in the merged JSON; the numbers of the other columns are unchanged. The same files with a wrong type
/// in an a3 field are refused (exit 2), so the defaulting does not swallow damaged files.
#[test]
fn point_files_without_a3_fields_still_merge() {
    let dir = scratch("olda3");
    let d = dir.to_str().unwrap();
    ok(&enskog(&["reproduce", "fig3", "--preset", "tiny", "--methods", "theory,maxwellian", "--out", d]));
    let before = numbers(&dir, "fig3");
    let files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_str().unwrap().matches('-').count() == 2)
        .collect();
    assert!(!files.is_empty());
    for f in &files {
        let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(f).unwrap()).unwrap();
        for r in v["rows"].as_array_mut().unwrap() {
            let r = r.as_object_mut().unwrap();
            for k in ["a3_1", "a3_1_err", "a3_2", "a3_2_err"] {
                assert!(r.remove(k).is_some(), "{k} is written");
            }
        }
        std::fs::write(f, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    }
    ok(&enskog(&["merge", d]));
    assert_eq!(numbers(&dir, "fig3"), before);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fig3.json")).unwrap()).unwrap();
    assert!(json["rows"].as_array().unwrap().iter().all(|r| r["a3_1"].is_null()));
    let text = std::fs::read_to_string(&files[0]).unwrap();
    std::fs::write(
        &files[0],
        text.replacen("\"cpu_seconds\"", "\"a3_1\": \"not a number\",\n      \"cpu_seconds\"", 1),
    )
    .unwrap();
    let o = enskog(&["merge", d]);
    assert_eq!(o.status.code(), Some(2), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_dir_all(dir);
}

/// The merged Markdown has the "Beyond the first Sonine" table (five quantities per simulated point) with the
/// exact-bath DSMC alone as the reference, and no such table without the new methods.
#[test]
fn beyond_sonine_table_in_the_merged_markdown() {
    let with = scratch("beyond-md");
    let without = scratch("beyond-md-none");
    let tiny_fig3 = |methods: &str, out: &std::path::Path| {
        ok(&enskog(&["reproduce", "fig3", "--preset", "tiny", "--methods", methods, "--out", out.to_str().unwrap()]))
    };
    tiny_fig3("theory,sonine2,dsmc-exact", &with);
    tiny_fig3("theory,dsmc-exact", &without);
    let md = std::fs::read_to_string(with.join("fig3.md")).unwrap();
    let simulated = enskog::reproduce::figure::points(Figure::Fig3, &Preset::named("tiny").unwrap())
        .iter()
        .filter(|p| p.simulated)
        .count();
    assert!(simulated > 0);
    let table = md.split("Beyond the first Sonine").nth(1).expect("the table is there");
    let lines = table.lines().filter(|l| l.starts_with("| 0.") && l.contains("| a3_")).count();
    assert_eq!(lines, 2 * simulated, "{md}");
    let summary = md.split("Summary over the simulated points").nth(1).expect("the summary is there");
    for q in ["T1/T2", "lambda1", "lambda2", "a3_1", "a3_2"] {
        assert!(summary.lines().any(|l| l.starts_with(&format!("| {q} | {simulated} |"))), "{q}: {summary}");
    }
    assert!(!std::fs::read_to_string(without.join("fig3.md")).unwrap().contains("Beyond the first Sonine"));
    for d in [with, without] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// Point files of earlier versions spelled `dsmcexact` and `soninenonlinear` in their job and request: they
/// still merge, to the same numbers.
#[test]
fn point_files_with_the_old_method_spellings_still_merge() {
    let dir = scratch("spellings");
    let d = dir.to_str().unwrap();
    ok(&enskog(&[
        "reproduce",
        "fig3",
        "--preset",
        "tiny",
        "--methods",
        "theory,sonine-nonlinear,dsmc-exact",
        "--out",
        d,
    ]));
    let before = numbers(&dir, "fig3");
    let mut changed = 0;
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.file_name().unwrap().to_str().unwrap().matches('-').count() >= 2 && p.extension().unwrap() == "json" {
            let text = std::fs::read_to_string(&p).unwrap();
            let old =
                text.replace("\"dsmc-exact\"", "\"dsmcexact\"").replace("\"sonine-nonlinear\"", "\"soninenonlinear\"");
            changed += usize::from(old != text);
            std::fs::write(&p, old).unwrap();
        }
    }
    assert!(changed > 2);
    ok(&enskog(&["merge", d]));
    assert_eq!(numbers(&dir, "fig3"), before);
    let _ = std::fs::remove_dir_all(dir);
}

/// A simulation interrupted before it has a steady sample is stopped, not failed: `compute` returns `None`
/// (nothing is written, the next run redoes the job) for every simulation method, steady and transient,
/// instead of an error that the CLI would record as a point the method cannot deliver.
#[test]
fn an_interrupted_simulation_is_redone_not_recorded_as_a_failure() {
    let preset = Preset::named("tiny").unwrap();
    for method in [Method::Dsmc, Method::DsmcExact, Method::Md] {
        for (figure, point) in [(Figure::Fig3, 0), (Figure::Fig1, 0)] {
            let job = Job { point: enskog::reproduce::figure::points(figure, &preset).remove(point), method };
            let r = compute(&job, &preset, &|| true);
            assert!(matches!(r, Ok(None)), "{} {}: {:?}", figure.name(), method.name(), r.map(|v| v.map(|v| v.len())));
        }
    }
}
