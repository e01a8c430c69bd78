//! The NetCDF files a run writes: their dimensions, variables and attributes.
//!
//! Shared conventions live here; each file kind has its own module.

mod grid_snapshot;
mod series;
mod snapshot;

pub use grid_snapshot::{GridCoordinates, GridSnapshot};
pub use series::{BudgetSeries, Series};
pub use snapshot::{ParticleSnapshot, snapshot_file_name};

use crate::{AttrValue, Dataset, IoError, Variable};

/// The CF conventions version the files follow.
pub const CONVENTIONS: &str = "CF-1.8";

/// The global `code_units` attribute: what the symbols of every variable's
/// `code_units` attribute stand for.
pub const CODE_UNITS: &str = "dimensionless code units: M = mass of the accreting star (M1 + M2 \
for a binary), L = code length (the binary separation a for a binary), T = (L^3 / G M)^(1/2), \
so G M = 1 and a binary's orbital period is 2 pi T";

/// The global `source` attribute: `roche <version>`.
pub fn source() -> String {
    format!("roche {}", env!("CARGO_PKG_VERSION"))
}

/// How one variable of a schema is described.
struct Field {
    name: &'static str,
    long_name: &'static str,
    /// Dimension in code units, e.g. `L T-1`; see [`CODE_UNITS`].
    code_units: &'static str,
    standard_name: Option<&'static str>,
}

impl Field {
    /// Adds the CF attributes of this field to `var`. Values are in code units, so CF's
    /// `units` is `"1"` (dimensionless) and `code_units` says which dimension they carry.
    fn describe(&self, var: &mut Variable) {
        var.attr("long_name", self.long_name);
        if let Some(standard_name) = self.standard_name {
            var.attr("standard_name", standard_name);
        }
        var.attr("units", "1").attr("code_units", self.code_units);
    }
}

/// Sets the global attributes every run file has, then the caller's `meta` (which may
/// override them, e.g. a more specific `title`).
fn global_attrs(ds: &mut Dataset, title: &str, meta: &[(String, AttrValue)]) {
    ds.attr("Conventions", CONVENTIONS)
        .attr("title", title)
        .attr("source", source())
        .attr("code_units", CODE_UNITS);
    for (key, value) in meta {
        ds.attr(key, value.clone());
    }
}

/// The data of the variable `name`, which must lie over exactly the dimension `dim`.
fn field_over<'a>(ds: &'a Dataset, name: &str, dim: &str) -> Result<&'a [f64], IoError> {
    let var = ds
        .var(name)
        .ok_or_else(|| IoError::in_memory(format!("variable `{name}` is missing")))?;
    if var.dims != [dim] {
        return Err(IoError::in_memory(format!(
            "variable `{name}` should lie over dimension `{dim}`, not ({})",
            var.dims.join(", ")
        )));
    }
    let size = self::dim(ds, dim)?;
    if var.data.len() != size {
        return Err(IoError::in_memory(format!(
            "variable `{name}` has {} values, but dimension `{dim}` = {size}",
            var.data.len()
        )));
    }
    Ok(&var.data)
}

/// The value of the scalar variable `name`.
fn scalar(ds: &Dataset, name: &str) -> Result<f64, IoError> {
    let var = ds
        .var(name)
        .ok_or_else(|| IoError::in_memory(format!("variable `{name}` is missing")))?;
    match (var.dims.as_slice(), var.data.as_slice()) {
        ([], [value]) => Ok(*value),
        _ => Err(IoError::in_memory(format!(
            "variable `{name}` should be a scalar, not over ({})",
            var.dims.join(", ")
        ))),
    }
}

/// The size of dimension `name`, which must exist.
fn dim(ds: &Dataset, name: &str) -> Result<usize, IoError> {
    ds.dim_size(name)
        .ok_or_else(|| IoError::in_memory(format!("dimension `{name}` is missing")))
}
