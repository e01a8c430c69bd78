//! `summary.json`: every headline figure of a run with its value, units and meaning.

use std::fmt;
use std::path::Path;

use serde::de::{self, MapAccess, Visitor};
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::IoError;
use crate::atomic::write_text_atomic;

/// The value of a headline figure.
#[derive(Debug, Clone, PartialEq)]
pub enum FigureValue {
    /// One number; a non-finite one is written as `null` and reads back as NaN.
    Number(f64),
    /// A list of numbers (non-finite entries as for `Number`).
    Numbers(Vec<f64>),
    /// Text.
    Text(String),
    /// An integer (written without a decimal point, which is how it is told apart from
    /// a `Number` on reading).
    Integer(i64),
}

impl From<f64> for FigureValue {
    fn from(value: f64) -> Self {
        Self::Number(value)
    }
}

impl From<Vec<f64>> for FigureValue {
    fn from(values: Vec<f64>) -> Self {
        Self::Numbers(values)
    }
}

impl From<&str> for FigureValue {
    fn from(text: &str) -> Self {
        Self::Text(text.to_owned())
    }
}

impl From<String> for FigureValue {
    fn from(text: String) -> Self {
        Self::Text(text)
    }
}

impl From<i64> for FigureValue {
    fn from(value: i64) -> Self {
        Self::Integer(value)
    }
}

/// One headline figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Its name, the key in `summary.json` (e.g. `nu_ratio`).
    pub name: String,
    /// Its value.
    pub value: FigureValue,
    /// Its units (`"1"` for dimensionless code units).
    pub units: String,
    /// What it is, in words.
    pub description: String,
}

/// The headline figures of a run, in the order they were pushed.
///
/// As JSON, an object keyed by figure name, in that order:
/// `{"nu_ratio": {"value": 1.02, "units": "1", "description": "…"}, …}`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    /// The figures; names are unique when built with [`Summary::push`].
    pub entries: Vec<Figure>,
}

impl Summary {
    /// An empty summary.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a figure; one of the same name is replaced in place.
    pub fn push(
        &mut self,
        name: impl Into<String>,
        value: impl Into<FigureValue>,
        units: impl Into<String>,
        description: impl Into<String>,
    ) -> &mut Self {
        let figure = Figure {
            name: name.into(),
            value: value.into(),
            units: units.into(),
            description: description.into(),
        };
        match self.entries.iter_mut().find(|old| old.name == figure.name) {
            Some(old) => *old = figure,
            None => self.entries.push(figure),
        }
        self
    }

    /// The figure called `name`, if present.
    pub fn get(&self, name: &str) -> Option<&Figure> {
        self.entries.iter().find(|figure| figure.name == name)
    }
}

/// Writes `summary` as pretty-printed JSON to `path`, atomically (see
/// [`write_atomic`](crate::write_atomic)).
pub fn write_summary(path: &Path, summary: &Summary) -> Result<(), IoError> {
    let mut text = serde_json::to_string_pretty(summary)
        .map_err(|e| IoError::with_source(path, "cannot encode the summary as JSON", e))?;
    text.push('\n');
    write_text_atomic(path, &text)
}

/// Reads a summary written by [`write_summary`] (figures keep their file order; `units`
/// and `description` may be absent and then read as empty).
pub fn read_summary(path: &Path) -> Result<Summary, IoError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| IoError::with_source(path, "cannot read summary", e))?;
    serde_json::from_str(&text)
        .map_err(|e| IoError::with_source(path, "not a valid summary file", e))
}

/// A number as JSON: `null` unless finite.
struct Finite(f64);

impl Serialize for Finite {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if self.0.is_finite() {
            serializer.serialize_f64(self.0)
        } else {
            serializer.serialize_none()
        }
    }
}

impl Serialize for FigureValue {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Number(value) => Finite(*value).serialize(serializer),
            Self::Numbers(values) => {
                let mut seq = serializer.serialize_seq(Some(values.len()))?;
                for value in values {
                    seq.serialize_element(&Finite(*value))?;
                }
                seq.end()
            }
            Self::Text(text) => serializer.serialize_str(text),
            Self::Integer(value) => serializer.serialize_i64(*value),
        }
    }
}

#[derive(Serialize)]
struct RecordOut<'a> {
    value: &'a FigureValue,
    units: &'a str,
    description: &'a str,
}

impl Serialize for Summary {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.entries.len()))?;
        for figure in &self.entries {
            map.serialize_entry(
                &figure.name,
                &RecordOut {
                    value: &figure.value,
                    units: &figure.units,
                    description: &figure.description,
                },
            )?;
        }
        map.end()
    }
}

#[derive(Deserialize)]
struct RecordIn {
    value: serde_json::Value,
    #[serde(default)]
    units: String,
    #[serde(default)]
    description: String,
}

fn figure_value(value: serde_json::Value) -> Option<FigureValue> {
    fn number(value: &serde_json::Value) -> Option<f64> {
        match value {
            serde_json::Value::Null => Some(f64::NAN),
            serde_json::Value::Number(n) => n.as_f64(),
            _ => None,
        }
    }
    match value {
        serde_json::Value::Number(n) => Some(match n.as_i64() {
            Some(integer) => FigureValue::Integer(integer),
            None => FigureValue::Number(n.as_f64()?),
        }),
        serde_json::Value::Null => Some(FigureValue::Number(f64::NAN)),
        serde_json::Value::String(text) => Some(FigureValue::Text(text)),
        serde_json::Value::Array(items) => items
            .iter()
            .map(number)
            .collect::<Option<Vec<f64>>>()
            .map(FigureValue::Numbers),
        serde_json::Value::Bool(_) | serde_json::Value::Object(_) => None,
    }
}

impl<'de> Deserialize<'de> for Summary {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct SummaryVisitor;

        impl<'de> Visitor<'de> for SummaryVisitor {
            type Value = Summary;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an object of figures keyed by name")
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Summary, A::Error> {
                let mut summary = Summary::new();
                while let Some(name) = map.next_key::<String>()? {
                    let record: RecordIn = map.next_value()?;
                    let value = figure_value(record.value).ok_or_else(|| {
                        de::Error::custom(format!(
                            "figure `{name}`: the value must be a number, a list of numbers, \
                             text or null"
                        ))
                    })?;
                    summary.push(name, value, record.units, record.description);
                }
                Ok(summary)
            }
        }

        deserializer.deserialize_map(SummaryVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Summary {
        let mut summary = Summary::new();
        summary
            .push("nu_ratio", 1.02, "1", "measured over predicted viscosity")
            .push("alpha", vec![0.1, f64::NAN, 0.3], "1", "alpha by radius")
            .push("solver", "sph", "", "which code ran")
            .push("particles", 5000_i64, "1", "particle count")
            .push("whole", 3.0, "1", "a float that happens to be whole")
            .push("blown_up", f64::INFINITY, "1", "non-finite");
        summary
    }

    #[test]
    fn json_keeps_order_and_writes_null() {
        let text = serde_json::to_string(&sample()).expect("json");
        let order: Vec<usize> = [
            "nu_ratio",
            "alpha",
            "solver",
            "particles",
            "whole",
            "blown_up",
        ]
        .iter()
        .map(|key| text.find(&format!("\"{key}\"")).expect("key present"))
        .collect();
        assert!(order.windows(2).all(|w| w[0] < w[1]), "{text}");
        assert!(
            text.contains(r#""alpha":{"value":[0.1,null,0.3]"#),
            "{text}"
        );
        assert!(text.contains(r#""particles":{"value":5000,"#), "{text}");
        assert!(text.contains(r#""whole":{"value":3.0,"#), "{text}");
        assert!(text.contains(r#""blown_up":{"value":null,"#), "{text}");
        assert!(text.starts_with(
            r#"{"nu_ratio":{"value":1.02,"units":"1","description":"measured over predicted viscosity"}"#
        ));
    }

    #[test]
    fn push_replaces_in_place() {
        let mut summary = sample();
        summary.push("alpha", 0.2, "1", "replaced");
        assert_eq!(summary.entries.len(), 6);
        assert_eq!(summary.entries[1].value, FigureValue::Number(0.2));
        assert_eq!(
            summary.get("alpha").map(|f| f.description.as_str()),
            Some("replaced")
        );
        assert!(summary.get("beta").is_none());
    }

    #[test]
    fn bad_values_are_rejected_with_the_name() {
        let error =
            serde_json::from_str::<Summary>(r#"{"flag": {"value": true}}"#).expect_err("bool");
        assert!(error.to_string().contains("`flag`"), "{error}");
        let summary: Summary =
            serde_json::from_str(r#"{"z": {"value": 1}, "a": {"value": [1, 2.5]}}"#).expect("ok");
        assert_eq!(summary.entries[0].name, "z");
        assert_eq!(summary.entries[0].value, FigureValue::Integer(1));
        assert_eq!(
            summary.entries[1].value,
            FigureValue::Numbers(vec![1.0, 2.5])
        );
        assert_eq!(summary.entries[1].units, "");
    }
}
