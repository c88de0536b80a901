//! Scenes from Python: None (the embedded default), a path (str or os.PathLike) to a TOML file, or a dict with
//! the TOML schema. A dict is written as TOML and parsed by `Scene::from_toml`, the parser of the CLI, so every
//! error names the same key with the same words.

use std::path::PathBuf;

use enskog_core::Error;
use enskog_core::scene::{DEFAULT_SCENE, Scene};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert;
use crate::errors::to_py;

/// Where a scene comes from.
pub enum Source {
    Default,
    Path(PathBuf),
    Table(toml::Table),
}

impl Source {
    /// Read the Python argument.
    pub fn from_py(scene: Option<&Bound<'_, PyAny>>) -> PyResult<Source> {
        let Some(obj) = scene.filter(|s| !s.is_none()) else {
            return Ok(Source::Default);
        };
        if let Ok(d) = obj.cast::<PyDict>() {
            return Ok(Source::Table(convert::toml_table(d, "")?));
        }
        if let Ok(p) = obj.extract::<PathBuf>() {
            return Ok(Source::Path(p));
        }
        Err(PyTypeError::new_err(format!(
            "scene must be None (the embedded default scene), a path (str or os.PathLike) to a TOML file, or a \
             dict with the TOML schema; got `{}`",
            obj.get_type().name().map_or("?".into(), |n| n.to_string())
        )))
    }

    /// How reports name the scene (the CLI prints the path).
    pub fn label(&self) -> String {
        match self {
            Source::Default => "embedded default scene (Fig. 1 of Khalil & Garzo 2014)".into(),
            Source::Path(p) => p.display().to_string(),
            Source::Table(_) => "<dict>".into(),
        }
    }

    /// The parsed scene.
    pub fn load(&self) -> enskog_core::Result<Scene> {
        match self {
            Source::Default => Ok(Scene::default_scene()),
            Source::Path(p) => Scene::from_path(p),
            Source::Table(t) => Scene::from_toml(&to_text(t)?),
        }
    }

    /// The parsed scene with `overrides` set in its table `name` (e.g. `md`; created when absent). The scene is
    /// first parsed as it is, so its own errors read as without overrides; then a wrong override key or value
    /// gives the error the same key would give in the file.
    pub fn load_with(&self, name: &str, overrides: &toml::Table) -> enskog_core::Result<Scene> {
        let scene = self.load()?;
        if overrides.is_empty() {
            return Ok(scene);
        }
        let mut table = match self {
            Source::Default => parse_table(DEFAULT_SCENE)?,
            Source::Path(p) => parse_table(
                &std::fs::read_to_string(p).map_err(|source| Error::Read { path: p.display().to_string(), source })?,
            )?,
            Source::Table(t) => t.clone(),
        };
        let entry = table.entry(name.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        let Some(section) = entry.as_table_mut() else {
            return Err(Error::Parse(format!("`{name}` must be a table to take the keyword arguments")));
        };
        for (k, v) in overrides {
            section.insert(k.clone(), v.clone());
        }
        Scene::from_toml(&to_text(&table)?)
    }
}

fn parse_table(text: &str) -> enskog_core::Result<toml::Table> {
    text.parse::<toml::Table>().map_err(|e| Error::Parse(e.to_string().trim_end().to_string()))
}

fn to_text(t: &toml::Table) -> enskog_core::Result<String> {
    toml::to_string(t).map_err(|e| Error::Parse(e.to_string().trim_end().to_string()))
}

/// Keyword arguments as the keys of a scene table (`None` values are dropped, as in a scene dict).
pub fn overrides(table: &str, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<toml::Table> {
    match kwargs {
        Some(d) => convert::toml_table(d, table),
        None => Ok(toml::Table::new()),
    }
}

/// [`Source::from_py`] then [`Source::load`], errors as Python exceptions.
pub fn scene_of(scene: Option<&Bound<'_, PyAny>>) -> PyResult<(Scene, Source)> {
    let source = Source::from_py(scene)?;
    let s = source.load().map_err(to_py)?;
    Ok((s, source))
}
