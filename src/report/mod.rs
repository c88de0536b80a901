//! The report layer: results in, text out. Every method's result derives `Serialize`; this layer turns it into
//! JSON ([`json`]), terminal tables ([`Table`]), CSV ([`Csv`]) and figures ([`plot`], feature `plot`). The
//! CLI parses flags, calls a method, and prints what a function of this module returns.
//!
//! Conventions of every report: an error bar is **one standard error** ([`crate::stats::Estimate`]; in JSON
//! the key `err` inside an estimate object, or the suffix `_err` on a flat key); a table that prints a 95 %
//! interval says so in its header. Per command: [`steady`], [`transient`], [`moments`], [`sweep`], [`audit`], [`md`], [`dsmc`] (the last two share
//! [`simulation`]).

pub mod audit;
pub mod csv;
#[cfg(feature = "dsmc")]
pub mod dsmc;
#[cfg(feature = "md")]
pub mod md;
pub mod moments;
#[cfg(feature = "plot")]
pub mod plot;
#[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
pub mod reproduce;
#[cfg(feature = "replicas")]
pub mod simulation;
pub mod steady;
pub mod sweep;
mod table;
#[cfg(feature = "ode")]
pub mod transient;

use serde::Serialize;

pub use csv::Csv;
pub use table::{Align, Table};

use crate::error::{Error, Result};

/// Pretty-printed JSON of a result (keys in the order the type declares them), without a trailing newline.
pub fn json(value: &impl Serialize) -> Result<String> {
    serde_json::to_string_pretty(value).map_err(|e| Error::Numerical { method: "JSON report", reason: e.to_string() })
}

/// An optional number for tables: `{x:.10}` or `-`.
pub fn opt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.10}"))
}

/// Where a scene came from, for report headers: its path, or the embedded default scene.
pub fn scene_label(path: Option<&std::path::Path>) -> String {
    path.map_or("embedded default scene (Fig. 1 of Khalil & Garzo 2014)".to_string(), |p| p.display().to_string())
}

/// Named estimates serialised as flat keys, `name` (the value) and `name_err` (one standard error), in the
/// given order; for flat JSON records (`#[serde(flatten)]` a field of this type into the record).
///
/// ```
/// use enskog::report::EstimateFields;
/// use enskog::stats::Estimate;
/// let f = EstimateFields(vec![("chi1", Estimate::normal(0.9, 0.01))]);
/// assert_eq!(serde_json::to_string(&f).unwrap(), r#"{"chi1":0.9,"chi1_err":0.01}"#);
/// ```
#[derive(Debug, Clone, Default)]
pub struct EstimateFields(pub Vec<(&'static str, crate::stats::Estimate)>);

impl Serialize for EstimateFields {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(2 * self.0.len()))?;
        for (name, e) in &self.0 {
            map.serialize_entry(name, &e.value)?;
            map.serialize_entry(&format!("{name}_err"), &e.err)?;
        }
        map.end()
    }
}

/// "value ± half-width" of the two-sided 95 % interval (Student-t with the estimate's dof, normal without),
/// `digits` decimals; a table that prints it says "95 %" in its header.
pub fn interval95(e: &crate::stats::Estimate, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", e.value, e.half_width(0.95))
}
