//! The committed paper-preset reproduction (docs/figures/reproduce-paper/) is that of this build: every point
//! file carries this build's fingerprint of `Preset::of(Paper)` and passes the store's checks, every theory
//! job recomputed now gives the committed rows. A change of the preset, of `METHODS_REVISION`, of
//! the crate version or of a theory method that is not followed by regenerating the files fails here.

use std::path::{Path, PathBuf};

use enskog::reproduce::compute::compute;
use enskog::reproduce::figure::{PresetName, jobs};
use enskog::reproduce::store;
use enskog::reproduce::{Figure, Method, Preset, Row};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures/reproduce-paper")
}

fn point_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir().join("points"))
        .expect("docs/figures/reproduce-paper/points is committed")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    v.sort();
    v
}

/// Relative agreement of two theory values: the same code on the same inputs, so only the last bits of a
/// Newton solve may differ between machines.
fn same(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300)
}

fn same_row(a: &Row, b: &Row) -> bool {
    let pairs = [
        (a.temperature_ratio, b.temperature_ratio),
        (a.lambda1, b.lambda1),
        (a.lambda2, b.lambda2),
        (a.temperature, b.temperature),
        (a.a3_1, b.a3_1),
        (a.a3_2, b.a3_2),
        (a.x, b.x),
    ];
    a.method == b.method && a.seed == b.seed && pairs.iter().all(|&(x, y)| same(x, y))
}

#[test]
fn committed_paper_points_are_those_of_this_build() {
    let preset = Preset::of(PresetName::Paper);
    let files = point_files();
    // Every theory job of Figs. 1-5 is committed (they cost milliseconds).
    let theory_methods: Vec<Method> = Method::ALL.iter().copied().filter(|m| !m.is_simulation()).collect();
    let theory_jobs = jobs(&Figure::ALL, &theory_methods, &preset);
    for job in &theory_jobs {
        assert!(store::path_of(&dir().join("points"), job).exists(), "{} is not committed", job.stem());
    }
    let mut recomputed = 0;
    for path in &files {
        let file = store::read(path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(file.fingerprint, preset.fingerprint(), "{}: settings of another build", path.display());
        file.check(&preset, path).unwrap_or_else(|e| panic!("{e}"));
        if file.job.method.is_simulation() {
            continue;
        }
        let rows = compute(&file.job, &preset, &|| false).unwrap().expect("theory is not interrupted");
        assert_eq!(rows.len(), file.rows.len(), "{}", path.display());
        for (now, committed) in rows.iter().zip(&file.rows) {
            assert!(same_row(now, committed), "{}: recomputed {now:?}, committed {committed:?}", path.display());
        }
        recomputed += 1;
    }
    assert_eq!(recomputed, theory_jobs.len(), "a committed theory file of no theory job");
}

/// Every committed merged figure (`figN.csv`) is the merge of the committed point files: the theory jobs (whose
/// requests span all figures) and the simulation jobs of figure N, merged in a scratch directory. A point file
/// recomputed or edited after the merge, or a merge by another build, fails here.
#[test]
fn committed_paper_figures_are_the_merge_of_the_committed_points() {
    let figures: Vec<Figure> =
        Figure::ALL.iter().copied().filter(|f| dir().join(format!("{}.csv", f.name())).exists()).collect();
    let scratch = std::env::temp_dir().join(format!("enskog-paper-merge-{}", std::process::id()));
    for figure in figures {
        let _ = std::fs::remove_dir_all(&scratch);
        std::fs::create_dir_all(&scratch).unwrap();
        for path in point_files() {
            let file = store::read(&path).unwrap_or_else(|e| panic!("{e}"));
            if !file.job.method.is_simulation() || file.job.point.figure == figure {
                std::fs::copy(&path, scratch.join(path.file_name().unwrap())).unwrap();
            }
        }
        let merged = store::merge(std::slice::from_ref(&scratch)).unwrap_or_else(|e| panic!("{}: {e}", figure.name()));
        let fig = merged.figures.iter().find(|f| f.figure == figure).expect("the figure merges");
        assert!(
            fig.methods.iter().any(|m| m.is_simulation()),
            "{}.csv is committed without simulations",
            figure.name()
        );
        let committed = std::fs::read_to_string(dir().join(format!("{}.csv", figure.name()))).unwrap();
        assert!(
            committed == enskog::report::reproduce::csv(&fig.rows),
            "{}.csv is not the merge of the committed point files",
            figure.name()
        );
    }
    let _ = std::fs::remove_dir_all(&scratch);
}
