//! Helpers shared by the integration tests: `mod common;` at the top of a test file, then `common::scene("fig1")`.
//! Scenes that exist as files come from `scenes/`; parameter scans build theirs with [`SceneSpec`].
#![allow(dead_code)]

use enskog::model::Model;
use enskog::scene::Scene;

/// The scene `scenes/<name>.toml` of the repository.
pub fn scene(name: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{name}.toml"));
    Scene::from_path(&path).unwrap_or_else(|e| panic!("scenes/{name}.toml: {e}"))
}

/// The physics of `scenes/<name>.toml` as TOML text: everything before its first method table (`[md]`, `[dsmc]`),
/// so a test can append a run table of its own and keep the mixture, bath and contact closure of the file.
pub fn physics_toml(name: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("scenes/{name}.toml: {e}"));
    let end = ["\n[md]", "\n[dsmc]"].iter().filter_map(|t| text.find(t)).min().unwrap_or(text.len());
    format!("{}\n", text[..end].trim_end())
}

/// Run the `enskog` binary of this build.
pub fn enskog(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_enskog")).args(args).output().expect("the enskog binary runs")
}

/// Write `text` to `<tmp>/enskog-<tag>-<pid>/<name>` and return the path.
pub fn scene_file(tag: &str, name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("enskog-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The model of `scenes/<name>.toml`.
pub fn model(name: &str) -> Model {
    scene(name).to_model().unwrap_or_else(|e| panic!("scenes/{name}.toml: {e}"))
}

/// The model of a scene given as TOML text.
pub fn model_from_toml(text: &str) -> Model {
    Scene::from_toml(text).unwrap().to_model().unwrap()
}

/// How the composition of a [`SceneSpec`] is given.
#[derive(Debug, Clone, Copy)]
pub enum Composition {
    /// x_1 (`mole_fraction`).
    MoleFraction(f64),
    /// phi_1/phi (`volume_share`).
    VolumeShare(f64),
}

/// A binary scene from numbers, written as the TOML a user would write (so the tests go through the scene
/// layer's parsing and validation).
#[derive(Debug, Clone)]
pub struct SceneSpec {
    pub dimension: usize,
    pub volume_fraction: f64,
    pub mass: [f64; 2],
    pub diameter: [f64; 2],
    pub composition: Composition,
    /// alpha_11, alpha_22, alpha_12.
    pub alpha: [f64; 3],
    /// (gamma_b, xi_b^2, beta, lambda); `None` for the undriven (HCS) scene.
    pub bath: Option<[f64; 4]>,
    /// `[contact] model`, or the dimension's default when `None`.
    pub contact: Option<&'static str>,
}

/// The bath of the paper's MD, eq. (35) [eq:35]: gamma_b = 0.1, xi_b^2 = 0.2, beta = 1, lambda = 2.
pub const MD_BATH: [f64; 4] = [0.1, 0.2, 1.0, 2.0];

impl SceneSpec {
    /// The TOML text of the scene.
    pub fn toml(&self) -> String {
        let mut s = format!("dimension = {}\nvolume_fraction = {:e}\n", self.dimension, self.volume_fraction);
        let (key, c1) = match self.composition {
            Composition::MoleFraction(x) => ("mole_fraction", x),
            Composition::VolumeShare(v) => ("volume_share", v),
        };
        for i in 0..2 {
            let c = if i == 0 { c1 } else { 1.0 - c1 };
            s += &format!("[[species]]\nmass = {:e}\ndiameter = {:e}\n{key} = {c:e}\n", self.mass[i], self.diameter[i]);
        }
        let a = self.alpha;
        s += &format!("[restitution]\na11 = {:e}\na22 = {:e}\na12 = {:e}\n", a[0], a[1], a[2]);
        if let Some(b) = self.bath {
            s += &format!("[bath]\ngamma_b = {:e}\nxi_b2 = {:e}\nbeta = {:e}\nlambda = {:e}\n", b[0], b[1], b[2], b[3]);
        }
        if let Some(c) = self.contact {
            s += &format!("[contact]\nmodel = \"{c}\"\n");
        }
        s
    }

    /// The model of the scene (panics on invalid input: use [`SceneSpec::toml`] to test errors).
    pub fn model(&self) -> Model {
        model_from_toml(&self.toml())
    }
}

/// |a - b| / max(|a|, |b|, tiny).
pub fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}
