//! Point files: one JSON file per job in the output directory, written atomically (temporary file +
//! rename) as the job finishes; a re-run skips jobs whose file exists with the same settings fingerprint.
//! [`merge`] reads directories of point files, refuses mixed fingerprints and incomplete figures, and
//! returns the rows per figure in the fixed job order.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::compute::Row;
use super::figure::{Figure, Job, Method, Preset, PresetName, applies, jobs, points};
use crate::error::{Error, Result};

/// The content of one point file.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PointFile {
    /// `Preset::fingerprint` of the settings that produced it.
    pub fingerprint: String,
    pub preset: PresetName,
    pub job: Job,
    /// The request the job belongs to (`enskog reproduce FIG --methods ...`): merge demands every job of
    /// every request it sees, so a lone shard is incomplete.
    pub request: Request,
    pub rows: Vec<Row>,
    /// Why the method could not deliver at this point (then `rows` is empty): e.g. an MD start the growth
    /// stage cannot reach, or an inelastic collapse. Kept, so the point counts as done and the report says so.
    #[serde(default)]
    pub failure: Option<String>,
}

fn io(path: &Path, e: std::io::Error) -> Error {
    Error::Io { path: path.display().to_string(), source: e }
}

/// The figures and methods a run was asked for.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Request {
    pub figures: Vec<Figure>,
    pub methods: Vec<Method>,
}

/// Path of a job's file in `dir`.
pub fn path_of(dir: &Path, job: &Job) -> PathBuf {
    dir.join(format!("{}.json", job.stem()))
}

/// Is the job done (its file present and of these settings)? A file of other settings is an error: the
/// directory belongs to another reproduction.
pub fn is_done(dir: &Path, job: &Job, preset: &Preset) -> Result<bool> {
    let path = path_of(dir, job);
    if !path.exists() {
        return Ok(false);
    }
    let file = read(&path)?;
    if file.fingerprint != preset.fingerprint() {
        return Err(Error::field(
            "--out",
            format!(
                "{} holds a point of other settings (fingerprint {}, preset `{}`; these are {}, `{}`)",
                path.display(),
                file.fingerprint,
                file.preset,
                preset.fingerprint(),
                preset.name
            ),
        ));
    }
    Ok(true)
}

/// Write atomically: `NAME.json.tmp`, then rename (a kill leaves either nothing or the whole file).
pub fn write(dir: &Path, file: &PointFile) -> Result<PathBuf> {
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let path = path_of(dir, &file.job);
    let tmp = path.with_extension("json.tmp");
    let text = serde_json::to_string_pretty(file).map_err(|e| Error::Unsupported(format!("point file: {e}")))?;
    std::fs::write(&tmp, text).map_err(|e| io(&tmp, e))?;
    std::fs::rename(&tmp, &path).map_err(|e| io(&path, e))?;
    Ok(path)
}

pub fn read(path: &Path) -> Result<PointFile> {
    let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
    serde_json::from_str(&text).map_err(|e| Error::Parse(format!("{}: {e}", path.display())))
}

/// The merged rows of one figure.
#[derive(Debug, Clone)]
pub struct MergedFigure {
    pub figure: Figure,
    pub methods: Vec<Method>,
    pub rows: Vec<Row>,
    /// (job stem, reason) of every job that could not deliver.
    pub failures: Vec<(String, String)>,
}

/// The result of a merge.
#[derive(Debug, Clone)]
pub struct Merged {
    pub preset: Preset,
    pub figures: Vec<MergedFigure>,
}

/// Merge the point files of `dirs`. Every file must carry the same fingerprint, of a known preset; for every
/// figure present, every job of every method present must be there.
pub fn merge(dirs: &[PathBuf]) -> Result<Merged> {
    let mut files: BTreeMap<String, PointFile> = BTreeMap::new();
    for dir in dirs {
        let entries = std::fs::read_dir(dir).map_err(|e| io(dir, e))?;
        let mut names: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
        names.sort();
        for p in names {
            if p.extension().and_then(|e| e.to_str()) != Some("json") {
                continue;
            }
            let Some(stem) = p.file_stem().and_then(|s| s.to_str()) else { continue };
            if !stem.starts_with("fig") || !stem.contains('-') {
                continue;
            }
            let f = read(&p)?;
            files.insert(f.job.stem(), f);
        }
    }
    let Some(first) = files.values().next() else {
        return Err(Error::field("DIR", "holds no point file (fig*-NNNN-METHOD.json)"));
    };
    let fingerprint = first.fingerprint.clone();
    let preset = Preset::of(first.preset);
    if preset.fingerprint() != fingerprint {
        return Err(Error::field(
            "DIR",
            format!(
                "the point files were made with other settings of preset `{}` (fingerprint {fingerprint}, this \
                 build has {})",
                preset.name,
                preset.fingerprint()
            ),
        ));
    }
    if let Some(other) = files.values().find(|f| f.fingerprint != fingerprint) {
        return Err(Error::field(
            "DIR",
            format!(
                "mixed settings: {} has fingerprint {} (preset `{}`), {} has {fingerprint} (preset `{}`)",
                other.job.stem(),
                other.fingerprint,
                other.preset,
                first.job.stem(),
                first.preset
            ),
        ));
    }
    let mut requests: Vec<Request> = files.values().map(|f| f.request.clone()).collect();
    requests.sort();
    requests.dedup();
    let mut missing = Vec::new();
    for r in &requests {
        for job in jobs(&r.figures, &r.methods, &preset) {
            if !files.contains_key(&job.stem()) {
                missing.push(job.stem());
            }
        }
    }
    missing.sort();
    missing.dedup();
    if !missing.is_empty() {
        let shown: Vec<&str> = missing.iter().take(5).map(String::as_str).collect();
        return Err(Error::field(
            "DIR",
            format!(
                "incomplete: {} point file(s) missing ({}{})",
                missing.len(),
                shown.join(", "),
                if missing.len() > 5 { ", ..." } else { "" }
            ),
        ));
    }
    let mut out = Vec::new();
    for figure in Figure::ALL {
        let methods: Vec<Method> = {
            let mut m: Vec<Method> =
                files.values().filter(|f| f.job.point.figure == figure).map(|f| f.job.method).collect();
            m.sort();
            m.dedup();
            m
        };
        if methods.is_empty() {
            continue;
        }
        let mut rows = Vec::new();
        let mut failures = Vec::new();
        for p in points(figure, &preset) {
            for &m in &methods {
                if !applies(&p, m) {
                    continue;
                }
                let job = Job { point: p.clone(), method: m };
                // Jobs of no request are absent (a figure asked for with fewer methods).
                if let Some(f) = files.get(&job.stem()) {
                    rows.extend(f.rows.iter().cloned());
                    if let Some(why) = &f.failure {
                        failures.push((job.stem(), why.clone()));
                    }
                }
            }
        }
        out.push(MergedFigure { figure, methods, rows, failures });
    }
    Ok(Merged { preset, figures: out })
}
