//! Conversions between the library's serialised records (`serde_json::Value`) and Python objects, and from a
//! Python scene dict to TOML.
//!
//! Two modes for JSON values:
//! * [`plain`]: exactly what `json.loads` of the CLI's `--json` output gives (lists stay lists);
//! * [`columns`]: the same, except that homogeneous lists of numbers become float64 numpy arrays (nested lists
//!   of equal shape become n-dimensional arrays, `null` becomes NaN) and lists of records with the same keys
//!   become one dict of columns per key, recursively (a series of points becomes a dict of arrays). Nothing here
//!   knows a field name: records that grow new fields convert the same way.

use numpy::IntoPyArray;
use numpy::ndarray::{ArrayD, IxDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::{Map, Value};

/// A JSON value as the Python object `json.loads` would give.
pub fn plain<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    convert(py, v, false)
}

/// A JSON value with its numeric lists as numpy arrays and its lists of records as dicts of columns.
pub fn columns<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    convert(py, v, true)
}

fn convert<'py>(py: Python<'py>, v: &Value, columnar: bool) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
            }
        }
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) if columnar => column(py, items)?,
        Value::Array(items) => {
            PyList::new(py, items.iter().map(|x| convert(py, x, false)).collect::<PyResult<Vec<_>>>()?)?.into_any()
        }
        Value::Object(map) => dict(py, map, columnar)?.into_any(),
    })
}

fn dict<'py>(py: Python<'py>, map: &Map<String, Value>, columnar: bool) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, x) in map {
        d.set_item(k, convert(py, x, columnar)?)?;
    }
    Ok(d)
}

/// A list in column mode: an array, a dict of columns, or (neither) a list.
fn column<'py>(py: Python<'py>, items: &[Value]) -> PyResult<Bound<'py, PyAny>> {
    if let Some((shape, data)) = numeric(items) {
        let a = ArrayD::from_shape_vec(IxDyn(&shape), data)
            .map_err(|e| PyValueError::new_err(format!("internal: array shape: {e}")))?;
        return Ok(a.into_pyarray(py).into_any());
    }
    if let Some(fields) = hoist(items) {
        let d = PyDict::new(py);
        for (k, col) in fields {
            d.set_item(k, column(py, &col)?)?;
        }
        return Ok(d.into_any());
    }
    Ok(PyList::new(py, items.iter().map(|x| convert(py, x, true)).collect::<PyResult<Vec<_>>>()?)?.into_any())
}

/// Shape and row-major data of a list of numbers (`null` as NaN, at least one number) or of equally shaped
/// nested lists of them.
fn numeric(items: &[Value]) -> Option<(Vec<usize>, Vec<f64>)> {
    if items.is_empty() {
        return None;
    }
    if items.iter().all(|x| x.is_number() || x.is_null()) {
        if items.iter().all(Value::is_null) {
            return None;
        }
        return Some((vec![items.len()], items.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect()));
    }
    let mut shape: Option<Vec<usize>> = None;
    let mut data = Vec::new();
    for x in items {
        let (s, d) = numeric(x.as_array()?)?;
        match &shape {
            Some(first) if *first != s => return None,
            Some(_) => {}
            None => shape = Some(s),
        }
        data.extend(d);
    }
    let mut full = vec![items.len()];
    full.extend(shape?);
    Some((full, data))
}

/// The columns of a list of records with the same keys (in the same order), or of a list of equally long lists
/// of such records (each column then holds the lists of that key's values): `None` otherwise.
fn hoist(items: &[Value]) -> Option<Vec<(String, Vec<Value>)>> {
    let first = items.first()?;
    match first {
        Value::Object(head) => {
            let keys: Vec<&String> = head.keys().collect();
            let mut cols: Vec<(String, Vec<Value>)> =
                keys.iter().map(|k| ((*k).clone(), Vec::with_capacity(items.len()))).collect();
            for x in items {
                let m = x.as_object()?;
                if m.len() != keys.len() || !m.keys().zip(&keys).all(|(a, b)| a == *b) {
                    return None;
                }
                for (c, v) in cols.iter_mut().zip(m.values()) {
                    c.1.push(v.clone());
                }
            }
            Some(cols)
        }
        Value::Array(head) if !head.is_empty() => {
            let len = head.len();
            let mut cols: Option<Vec<(String, Vec<Value>)>> = None;
            for x in items {
                let inner = x.as_array()?;
                if inner.len() != len {
                    return None;
                }
                let h = hoist(inner)?;
                match &mut cols {
                    None => cols = Some(h.into_iter().map(|(k, v)| (k, vec![Value::Array(v)])).collect()),
                    Some(c) => {
                        if c.len() != h.len() || !c.iter().zip(&h).all(|(a, b)| a.0 == b.0) {
                            return None;
                        }
                        for (a, (_, v)) in c.iter_mut().zip(h) {
                            a.1.push(Value::Array(v));
                        }
                    }
                }
            }
            cols
        }
        _ => None,
    }
}

/// A Python scene dict (the TOML schema) as a TOML table. `None` values drop their key (TOML has no null);
/// `path` names the key in errors, as the scene errors do (`species[1].mass`).
pub fn toml_table(obj: &Bound<'_, PyDict>, path: &str) -> PyResult<toml::Table> {
    let mut t = toml::Table::new();
    for (k, v) in obj.iter() {
        let key: String = k.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "scene: keys must be strings, got {} in {}",
                k.repr().map_or("?".into(), |r| r.to_string()),
                if path.is_empty() { "the top level".to_string() } else { format!("`{path}`") }
            ))
        })?;
        let name = if path.is_empty() { key.clone() } else { format!("{path}.{key}") };
        if let Some(value) = toml_value(&v, &name)? {
            t.insert(key, value);
        }
    }
    Ok(t)
}

/// One Python value as TOML; `None` for Python's None.
pub fn toml_value(v: &Bound<'_, PyAny>, name: &str) -> PyResult<Option<toml::Value>> {
    if v.is_none() {
        return Ok(None);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Some(toml::Value::Boolean(v.extract()?)));
    }
    if v.is_instance_of::<PyInt>() {
        return match v.extract::<i64>() {
            Ok(i) => Ok(Some(toml::Value::Integer(i))),
            Err(_) => Err(PyValueError::new_err(format!(
                "scene: `{name}` must fit a TOML integer (64-bit signed), got {}",
                v.repr().map_or("?".into(), |r| r.to_string())
            ))),
        };
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Some(toml::Value::Float(v.extract()?)));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return Ok(Some(toml::Value::String(s.extract::<String>()?)));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        return Ok(Some(toml::Value::Table(toml_table(d, name)?)));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, x) in v.try_iter()?.enumerate() {
            // Scene errors number array entries from 1 (`species[1].mass`).
            let item = format!("{name}[{}]", i + 1);
            match toml_value(&x?, &item)? {
                Some(t) => out.push(t),
                None => return Err(PyValueError::new_err(format!("scene: `{item}` is None (TOML has no null)"))),
            }
        }
        return Ok(Some(toml::Value::Array(out)));
    }
    // numpy scalars and other numbers: integers by __index__, then floats by __float__.
    if v.hasattr("__index__")?
        && let Ok(i) = v.extract::<i64>()
    {
        return Ok(Some(toml::Value::Integer(i)));
    }
    if let Ok(f) = v.extract::<f64>() {
        return Ok(Some(toml::Value::Float(f)));
    }
    Err(PyValueError::new_err(format!(
        "scene: `{name}` has a value of type `{}` that TOML cannot hold (use bool, int, float, str, list or dict)",
        v.get_type().name().map_or("?".into(), |n| n.to_string())
    )))
}
