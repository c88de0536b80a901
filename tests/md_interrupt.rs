//! Ctrl-C during `enskog md` loses nothing: the run is saved and `--resume` finishes it with the same numbers as an
//! uninterrupted run.

use std::process::{Command, Stdio};
use std::time::Duration;

mod common;

/// The run table; the physics is scenes/md-quick.toml (dilute, m1/m2 = 4, alpha = 0.9, the bath of eq. (35)).
const TABLE: &str = r#"
[md]
particles = 400
dt = 0.05
equilibration = 20.0
duration = 400.0
sample_every = 0.5
replicas = 2
seed = 11
noise = "gaussian"
initial_temperature = 1.0
"#;

#[test]
fn sigint_saves_the_run_and_resume_matches_an_uninterrupted_run() {
    let dir = std::env::temp_dir().join(format!("enskog-md-int-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("run.toml");
    std::fs::write(&scene, format!("{}{TABLE}", common::physics_toml("md-quick"))).unwrap();
    let exe = env!("CARGO_BIN_EXE_enskog");
    let scene_arg = scene.to_str().unwrap();

    let full = Command::new(exe).args(["md", scene_arg, "--json"]).output().unwrap();
    assert!(full.status.success(), "{}", String::from_utf8_lossy(&full.stderr));
    assert!(!scene.with_extension("ckpt").exists(), "an uninterrupted run leaves no automatic checkpoint");

    let child = Command::new(exe)
        .args(["md", scene_arg, "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(700));
    // SAFETY: sending SIGINT to our own child process.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let interrupted = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&interrupted.stderr);
    if interrupted.status.success() {
        // The machine was fast enough to finish before the signal: nothing to resume, and the answer is the same.
        assert_eq!(interrupted.stdout, full.stdout);
        return;
    }
    assert_eq!(interrupted.status.code(), Some(1), "{err}");
    assert!(err.contains("interrupted") && err.contains("--resume"), "{err}");
    let ckpt = scene.with_extension("ckpt");
    assert!(ckpt.exists(), "no checkpoint written on interrupt");

    let resumed =
        Command::new(exe).args(["md", scene_arg, "--json", "--resume", ckpt.to_str().unwrap()]).output().unwrap();
    assert!(resumed.status.success(), "{}", String::from_utf8_lossy(&resumed.stderr));
    let strip = |out: &[u8]| {
        let mut v: serde_json::Value = serde_json::from_slice(out).unwrap();
        for k in ["collisions_per_second", "wall_seconds", "seconds"] {
            v.as_object_mut().unwrap().remove(k);
        }
        v
    };
    assert_eq!(strip(&resumed.stdout), strip(&full.stdout));
    let _ = std::fs::remove_dir_all(&dir);
}
