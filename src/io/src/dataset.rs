//! The in-memory, format-neutral NetCDF data model.

use std::path::Path;

use crate::IoError;

/// The value of a NetCDF attribute.
///
/// How each kind is stored depends on the format; see the crate documentation. Reading
/// maps every integer attribute of one element to [`AttrValue::I64`], every floating
/// attribute of one element to [`AttrValue::F64`], text to [`AttrValue::Text`] and any
/// other numeric attribute to [`AttrValue::F64s`]; a one-element `F64s` therefore reads
/// back as `F64`.
#[derive(Debug, Clone, PartialEq)]
pub enum AttrValue {
    /// Text (`NC_CHAR`).
    Text(String),
    /// One floating-point number (`NC_DOUBLE`).
    F64(f64),
    /// One integer (`NC_INT` in NetCDF-3, so it must fit an `i32` there; `NC_INT64` in
    /// NetCDF-4).
    I64(i64),
    /// Several floating-point numbers (`NC_DOUBLE`).
    F64s(Vec<f64>),
}

impl AttrValue {
    /// The text, if this is a text attribute.
    pub fn as_text(&self) -> Option<&str> {
        match self {
            Self::Text(text) => Some(text),
            _ => None,
        }
    }

    /// The number, if this is a one-number attribute (an integer is converted).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Self::F64(value) => Some(*value),
            // Integer attributes are at most 64 bits; the conversion rounds beyond 2^53.
            Self::I64(value) => Some(*value as f64),
            Self::F64s(values) if values.len() == 1 => Some(values[0]),
            _ => None,
        }
    }
}

impl From<&str> for AttrValue {
    fn from(text: &str) -> Self {
        Self::Text(text.to_owned())
    }
}

impl From<String> for AttrValue {
    fn from(text: String) -> Self {
        Self::Text(text)
    }
}

impl From<f64> for AttrValue {
    fn from(value: f64) -> Self {
        Self::F64(value)
    }
}

impl From<i64> for AttrValue {
    fn from(value: i64) -> Self {
        Self::I64(value)
    }
}

impl From<i32> for AttrValue {
    fn from(value: i32) -> Self {
        Self::I64(value.into())
    }
}

impl From<Vec<f64>> for AttrValue {
    fn from(values: Vec<f64>) -> Self {
        Self::F64s(values)
    }
}

/// Sets `key` to `value` in an ordered attribute list: an existing attribute of that name
/// is replaced in place, a new one is appended.
fn set_attr(attrs: &mut Vec<(String, AttrValue)>, key: &str, value: AttrValue) {
    match attrs.iter_mut().find(|(name, _)| name == key) {
        Some((_, old)) => *old = value,
        None => attrs.push((key.to_owned(), value)),
    }
}

fn get_attr<'a>(attrs: &'a [(String, AttrValue)], key: &str) -> Option<&'a AttrValue> {
    attrs
        .iter()
        .find(|(name, _)| name == key)
        .map(|(_, value)| value)
}

/// One NetCDF variable, always held as `f64`.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// The variable's name.
    pub name: String,
    /// Names of its dimensions, slowest-varying first; empty for a scalar.
    pub dims: Vec<String>,
    /// Its values in row-major (C) order; exactly one value for a scalar.
    pub data: Vec<f64>,
    /// Its attributes, in order.
    pub attrs: Vec<(String, AttrValue)>,
}

impl Variable {
    /// Sets the attribute `key` (replacing one of that name), builder style.
    pub fn attr(&mut self, key: &str, value: impl Into<AttrValue>) -> &mut Self {
        set_attr(&mut self.attrs, key, value.into());
        self
    }

    /// The attribute `key`, if present.
    pub fn attribute(&self, key: &str) -> Option<&AttrValue> {
        get_attr(&self.attrs, key)
    }

    /// The text attribute `key`, if present and text.
    pub fn text_attribute(&self, key: &str) -> Option<&str> {
        self.attribute(key).and_then(AttrValue::as_text)
    }

    /// Whether this is a scalar (no dimensions).
    pub fn is_scalar(&self) -> bool {
        self.dims.is_empty()
    }
}

/// A whole NetCDF file in memory: dimensions, variables and global attributes, each in
/// the order they are written.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Dataset {
    /// Dimensions as `(name, size)`. A size of 0 is allowed (see the crate documentation).
    pub dims: Vec<(String, usize)>,
    /// Variables.
    pub vars: Vec<Variable>,
    /// Global attributes.
    pub attrs: Vec<(String, AttrValue)>,
}

impl Dataset {
    /// An empty dataset.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the dimension `name` of `size` (replacing the size of one of that name).
    pub fn add_dim(&mut self, name: &str, size: usize) -> &mut Self {
        match self.dims.iter_mut().find(|(dim, _)| dim == name) {
            Some((_, old)) => *old = size,
            None => self.dims.push((name.to_owned(), size)),
        }
        self
    }

    /// Adds the variable `name` over `dims` (row-major `data`) and returns it, so that
    /// attributes can be chained on. A variable of that name is replaced.
    ///
    /// Nothing is checked here; [`Dataset::validate`] (run by every writer) checks that
    /// the dimensions exist and the data has the right length.
    pub fn add_var(&mut self, name: &str, dims: &[&str], data: Vec<f64>) -> &mut Variable {
        let var = Variable {
            name: name.to_owned(),
            dims: dims.iter().map(|dim| (*dim).to_owned()).collect(),
            data,
            attrs: Vec::new(),
        };
        let index = match self.vars.iter().position(|old| old.name == name) {
            Some(index) => {
                self.vars[index] = var;
                index
            }
            None => {
                self.vars.push(var);
                self.vars.len() - 1
            }
        };
        &mut self.vars[index]
    }

    /// Sets the global attribute `key` (replacing one of that name), builder style.
    pub fn attr(&mut self, key: &str, value: impl Into<AttrValue>) -> &mut Self {
        set_attr(&mut self.attrs, key, value.into());
        self
    }

    /// The global attribute `key`, if present.
    pub fn attribute(&self, key: &str) -> Option<&AttrValue> {
        get_attr(&self.attrs, key)
    }

    /// The global text attribute `key`, if present and text.
    pub fn text_attribute(&self, key: &str) -> Option<&str> {
        self.attribute(key).and_then(AttrValue::as_text)
    }

    /// The variable `name`, if present.
    pub fn var(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|var| var.name == name)
    }

    /// The size of the dimension `name`, if present.
    pub fn dim_size(&self, name: &str) -> Option<usize> {
        self.dims
            .iter()
            .find(|(dim, _)| dim == name)
            .map(|(_, size)| *size)
    }

    /// Checks that the dataset can be written: names are unique, every variable's
    /// dimensions exist and its data has as many values as its dimensions hold (one for a
    /// scalar). Errors name `path` and the offending dimension, variable or attribute.
    pub fn validate(&self, path: &Path) -> Result<(), IoError> {
        if let Some(name) = first_duplicate(self.dims.iter().map(|(name, _)| name.as_str())) {
            return Err(IoError::new(
                path,
                format!("dimension `{name}` is defined twice"),
            ));
        }
        if let Some(name) = first_duplicate(self.vars.iter().map(|var| var.name.as_str())) {
            return Err(IoError::new(
                path,
                format!("variable `{name}` is defined twice"),
            ));
        }
        if let Some(name) = first_duplicate(self.attrs.iter().map(|(name, _)| name.as_str())) {
            return Err(IoError::new(
                path,
                format!("global attribute `{name}` is set twice"),
            ));
        }
        for var in &self.vars {
            self.validate_var(path, var)?;
        }
        Ok(())
    }

    fn validate_var(&self, path: &Path, var: &Variable) -> Result<(), IoError> {
        let mut expected: usize = 1;
        for dim in &var.dims {
            let size = self.dim_size(dim).ok_or_else(|| {
                IoError::new(
                    path,
                    format!(
                        "variable `{}` uses dimension `{dim}`, which is not defined",
                        var.name
                    ),
                )
            })?;
            expected = expected.checked_mul(size).ok_or_else(|| {
                IoError::new(
                    path,
                    format!("variable `{}` is too large to address", var.name),
                )
            })?;
        }
        if var.data.len() != expected {
            let shape = var
                .dims
                .iter()
                .map(|dim| format!("{dim} = {}", self.dim_size(dim).unwrap_or(0)))
                .collect::<Vec<_>>()
                .join(", ");
            let shape = if shape.is_empty() {
                "a scalar".to_owned()
            } else {
                format!("dimensions ({shape})")
            };
            let count = var.data.len();
            let values = if count == 1 { "value" } else { "values" };
            return Err(IoError::new(
                path,
                format!(
                    "variable `{}` has {count} {values}, but {shape} hold {expected}",
                    var.name
                ),
            ));
        }
        if let Some(name) = first_duplicate(var.attrs.iter().map(|(name, _)| name.as_str())) {
            return Err(IoError::new(
                path,
                format!("variable `{}` has attribute `{name}` twice", var.name),
            ));
        }
        Ok(())
    }
}

fn first_duplicate<'a>(names: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let mut seen = std::collections::HashSet::new();
    names.into_iter().find(|name| !seen.insert(*name))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Dataset {
        let mut ds = Dataset::new();
        ds.add_dim("r", 2).add_dim("phi", 3);
        ds.add_var("sigma", &["r", "phi"], vec![1.0; 6])
            .attr("units", "1");
        ds.add_var("t", &[], vec![0.5]);
        ds.attr("title", "test");
        ds
    }

    #[test]
    fn builders_and_getters() {
        let mut ds = sample();
        ds.attr("title", "replaced");
        assert_eq!(ds.text_attribute("title"), Some("replaced"));
        assert_eq!(ds.attrs.len(), 1);
        assert_eq!(ds.dim_size("phi"), Some(3));
        let sigma = ds.var("sigma").expect("sigma");
        assert_eq!(sigma.text_attribute("units"), Some("1"));
        assert!(ds.var("t").expect("t").is_scalar());
        assert!(ds.validate(Path::new("x.nc")).is_ok());
    }

    #[test]
    fn validation_names_the_variable() {
        let mut ds = sample();
        ds.add_var("bad", &["r", "phi"], vec![0.0; 5]);
        let error = ds
            .validate(Path::new("out.nc"))
            .expect_err("length mismatch");
        let text = error.to_string();
        assert!(text.starts_with("out.nc: "), "{text}");
        assert!(text.contains("`bad`"), "{text}");
        assert!(text.contains("r = 2, phi = 3"), "{text}");

        let mut ds = sample();
        ds.add_var("lost", &["z"], vec![0.0]);
        let text = ds
            .validate(Path::new("out.nc"))
            .expect_err("no dim")
            .to_string();
        assert!(text.contains("`lost`") && text.contains("`z`"), "{text}");

        let mut ds = sample();
        ds.add_var("s", &[], vec![]);
        let text = ds
            .validate(Path::new("out.nc"))
            .expect_err("scalar")
            .to_string();
        assert!(text.contains("`s`") && text.contains("a scalar"), "{text}");
    }
}
