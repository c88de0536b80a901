//! Point files: one JSON file per job in the output directory, written atomically (temporary file +
//! rename) as the job finishes; a re-run skips jobs whose file exists with the same settings fingerprint.
//! [`merge`] reads directories of point files, refuses mixed fingerprints and incomplete figures, and
//! returns the rows per figure in the fixed job order.
//!
//! Reading never trusts a file: [`parse`] refuses unknown keys, and [`PointFile::check`] compares
//! everything the settings determine (the job's point, the request's membership, every row's figure, case,
//! phi, alpha, parameter, method, seed and replicas, a steady row's x, the row count) with what the preset
//! gives. Measured values carry no checksum and are taken as written.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::compute::{Row, run_size};
use super::figure::{Figure, Job, Method, Point, Preset, PresetName, applies, jobs, points};
use crate::error::{Error, Result};

/// The content of one point file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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

fn read_error(path: &Path, e: std::io::Error) -> Error {
    Error::Read { path: path.display().to_string(), source: e }
}

/// The figures and methods a run was asked for.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
            "out",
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
    file.check(preset, &path)?;
    if file.job != *job {
        return Err(bad(&path, format!("holds the job {}, not {}", file.job.stem(), job.stem())));
    }
    Ok(true)
}

/// Write atomically (`codec::write_atomic`: a kill leaves either the old state or the whole file).
pub fn write(dir: &Path, file: &PointFile) -> Result<PathBuf> {
    std::fs::create_dir_all(dir).map_err(|source| Error::Write { path: dir.display().to_string(), source })?;
    let path = path_of(dir, &file.job);
    let text = serde_json::to_string_pretty(file).map_err(|e| Error::Unsupported(format!("point file: {e}")))?;
    crate::codec::write_atomic(&path, text.as_bytes())?;
    Ok(path)
}

/// Read a point file (parsed, not yet checked against a preset: [`PointFile::check`]).
pub fn read(path: &Path) -> Result<PointFile> {
    let bytes = std::fs::read(path).map_err(|e| read_error(path, e))?;
    parse(&bytes, path)
}

/// Parse the bytes of a point file (`path` names it in errors); unknown keys are refused, so that a
/// damaged key cannot drop a value silently.
pub fn parse(bytes: &[u8], path: &Path) -> Result<PointFile> {
    serde_json::from_slice(bytes).map_err(|e| bad(path, e.to_string()))
}

fn bad(path: &Path, why: impl std::fmt::Display) -> Error {
    Error::Parse(format!("{}: {why}", path.display()))
}

impl PointFile {
    /// Check the file against the preset of its fingerprint: it holds a job of the preset (its point
    /// exactly as `points` gives it, a method that applies), a request that includes that job, and rows
    /// whose every settings-determined column is the job's (one row for a steady point, at least one for a
    /// transient; none when `failure` is set).
    pub fn check(&self, preset: &Preset, path: &Path) -> Result<()> {
        let fail = |why: String| Err(bad(path, why));
        if self.fingerprint != preset.fingerprint() || self.preset != preset.name {
            return fail(format!(
                "settings {} of preset `{}`, not those of `{}`",
                self.fingerprint, self.preset, preset.name
            ));
        }
        let job = &self.job;
        let p = &job.point;
        // The preset's point as a point file holds it: written and read back (serde_json's float parsing is
        // not always exact, so the read value is compared, not the computed one).
        let written = points(p.figure, preset).get(p.index).map(serde_json::to_string);
        let expected: Option<Point> = written.and_then(|t| t.ok()).and_then(|t| serde_json::from_str(&t).ok());
        if expected.as_ref() != Some(p) {
            return fail(format!("point {} of {} is not the preset's", p.index, p.figure));
        }
        if !applies(p, job.method) {
            return fail(format!("method {} does not apply at {}", job.method, job.stem()));
        }
        let r = &self.request;
        let mut figures = r.figures.clone();
        figures.sort();
        figures.dedup();
        if figures != r.figures || Method::request(&r.methods) != r.methods {
            return fail("the request's lists are not sorted and distinct".into());
        }
        if !r.figures.contains(&p.figure) || !r.methods.contains(&job.method) {
            return fail(format!("the request does not include {}", job.stem()));
        }
        let rows = self.rows.len();
        let count_ok = match (&self.failure, p.case) {
            (Some(_), _) => rows == 0,
            (None, Some(_)) => rows == 1,
            (None, None) => rows >= 1,
        };
        if !count_ok {
            return fail(format!("{rows} row(s) with failure {:?}", self.failure));
        }
        let seed = job.seed(preset);
        let replicas = run_size(job, preset).map_or(0, |s| s.replicas);
        for (k, row) in self.rows.iter().enumerate() {
            let same = row.figure == p.figure
                && row.case == p.case
                && row.phi == p.phi
                && row.alpha == p.alpha
                && row.parameter == p.parameter
                && row.method == job.method
                && row.seed == seed
                && row.replicas == replicas
                && (p.case.is_none() || row.x == p.x);
            if !same {
                return fail(format!("row {k} does not belong to the job {}", job.stem()));
            }
        }
        Ok(())
    }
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

/// Merge the point files of `dirs`. Every file must carry the same fingerprint, of a known preset, and pass
/// [`PointFile::check`]; for every figure present, every job of every method present must be there.
pub fn merge(dirs: &[PathBuf]) -> Result<Merged> {
    let files = read_dirs(dirs)?;
    let preset = settings(&files)?;
    for (path, f) in files.values() {
        f.check(&preset, path)?;
    }
    complete(&files, &preset)?;
    let mut out = Vec::new();
    for figure in Figure::ALL {
        let methods = Method::request(
            &files
                .values()
                .filter(|(_, f)| f.job.point.figure == figure)
                .map(|(_, f)| f.job.method)
                .collect::<Vec<_>>(),
        );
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
                if let Some((_, f)) = files.get(&job.stem()) {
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

/// The point files (`fig*-*.json`) of `dirs` by job stem, each with its path; a file whose job is not the
/// one its name says is refused. A job in two directories: the later directory's file.
fn read_dirs(dirs: &[PathBuf]) -> Result<BTreeMap<String, (PathBuf, PointFile)>> {
    let mut files = BTreeMap::new();
    for dir in dirs {
        let entries = std::fs::read_dir(dir).map_err(|e| read_error(dir, e))?;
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
            if f.job.stem() != stem {
                return Err(bad(&p, format!("holds the job {}", f.job.stem())));
            }
            files.insert(f.job.stem(), (p, f));
        }
    }
    Ok(files)
}

/// The preset of the files: one fingerprint, that of the named preset in this build.
fn settings(files: &BTreeMap<String, (PathBuf, PointFile)>) -> Result<Preset> {
    let Some((_, first)) = files.values().next() else {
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
    if let Some((_, other)) = files.values().find(|(_, f)| f.fingerprint != fingerprint) {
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
    Ok(preset)
}

/// Every job of every request seen is there.
fn complete(files: &BTreeMap<String, (PathBuf, PointFile)>, preset: &Preset) -> Result<()> {
    let mut requests: Vec<&Request> = files.values().map(|(_, f)| &f.request).collect();
    requests.sort();
    requests.dedup();
    let mut missing = Vec::new();
    for r in requests {
        for job in jobs(&r.figures, &r.methods, preset) {
            if !files.contains_key(&job.stem()) {
                missing.push(job.stem());
            }
        }
    }
    missing.sort();
    missing.dedup();
    if missing.is_empty() {
        return Ok(());
    }
    let shown: Vec<&str> = missing.iter().take(5).map(String::as_str).collect();
    Err(Error::field(
        "DIR",
        format!(
            "incomplete: {} point file(s) missing ({}{})",
            missing.len(),
            shown.join(", "),
            if missing.len() > 5 { ", ..." } else { "" }
        ),
    ))
}
