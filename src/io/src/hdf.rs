//! NetCDF-4 through the `netcdf` crate and the system libnetcdf (cargo feature
//! `netcdf4`).
//!
//! Writing produces compressed NetCDF-4 (deflate level 4, shuffle). Reading goes through
//! libnetcdf, so it accepts every format libnetcdf does, NetCDF-3 included.

use std::path::Path;

use netcdf::AttributeValue;
use netcdf::types::NcVariableType;

use crate::{AttrValue, Dataset, IoError, Variable};

/// Deflate level of every non-scalar variable.
const DEFLATE_LEVEL: i32 = 4;

/// Writes `ds` (already validated) as a compressed NetCDF-4 file at `path`. A dimension
/// of size 0 becomes an unlimited dimension (libnetcdf's convention).
pub(crate) fn write(path: &Path, ds: &Dataset) -> Result<(), IoError> {
    let nc_error = |what: String| move |e: netcdf::Error| IoError::with_source(path, what, e);
    let mut file = netcdf::create_with(path, netcdf::Options::NETCDF4)
        .map_err(nc_error("cannot create NetCDF-4 file".to_owned()))?;
    for (name, size) in &ds.dims {
        file.add_dimension(name, *size)
            .map_err(nc_error(format!("cannot define dimension `{name}`")))?;
    }
    for (key, value) in &ds.attrs {
        file.add_attribute(key, to_nc(value))
            .map_err(nc_error(format!("cannot write global attribute `{key}`")))?;
    }
    for var in &ds.vars {
        let name = &var.name;
        let dims: Vec<&str> = var.dims.iter().map(String::as_str).collect();
        let mut nc_var = file
            .add_variable::<f64>(name, &dims)
            .map_err(nc_error(format!("cannot define variable `{name}`")))?;
        if !dims.is_empty() {
            nc_var
                .set_compression(DEFLATE_LEVEL, true)
                .map_err(nc_error(format!("cannot compress variable `{name}`")))?;
        }
        for (key, value) in &var.attrs {
            nc_var
                .put_attribute(key, to_nc(value))
                .map_err(nc_error(format!(
                    "cannot write attribute `{key}` of variable `{name}`"
                )))?;
        }
        if !var.data.is_empty() {
            nc_var
                .put_values(&var.data, ..)
                .map_err(nc_error(format!("cannot write variable `{name}`")))?;
        }
    }
    file.close()
        .map_err(nc_error("cannot finish NetCDF-4 file".to_owned()))
}

/// Reads the root group of any file libnetcdf can open.
pub(crate) fn read(path: &Path) -> Result<Dataset, IoError> {
    let file =
        netcdf::open(path).map_err(|e| IoError::with_source(path, "cannot open NetCDF file", e))?;
    let mut ds = Dataset::new();
    for dim in file.dimensions() {
        ds.dims.push((dim.name(), dim.len()));
    }
    for attr in file.attributes() {
        let value = attr.value().map_err(|e| {
            IoError::with_source(
                path,
                format!("cannot read global attribute `{}`", attr.name()),
                e,
            )
        })?;
        ds.attrs.push((attr.name().to_owned(), from_nc(value)));
    }
    for nc_var in file.variables() {
        let name = nc_var.name();
        let vartype = nc_var.vartype();
        if !matches!(vartype, NcVariableType::Int(_) | NcVariableType::Float(_)) {
            return Err(IoError::new(
                path,
                format!(
                    "variable `{name}` has type {}; only numeric variables can be read",
                    type_name(&vartype)
                ),
            ));
        }
        let data = if nc_var.len() == 0 {
            Vec::new()
        } else {
            nc_var.get_values::<f64, _>(..).map_err(|e| {
                IoError::with_source(path, format!("cannot read variable `{name}`"), e)
            })?
        };
        let mut var = Variable {
            dims: nc_var
                .dimensions()
                .iter()
                .map(netcdf::Dimension::name)
                .collect(),
            data,
            attrs: Vec::new(),
            name,
        };
        for attr in nc_var.attributes() {
            let value = attr.value().map_err(|e| {
                IoError::with_source(
                    path,
                    format!(
                        "cannot read attribute `{}` of variable `{}`",
                        attr.name(),
                        var.name
                    ),
                    e,
                )
            })?;
            var.attrs.push((attr.name().to_owned(), from_nc(value)));
        }
        ds.vars.push(var);
    }
    Ok(ds)
}

fn to_nc(value: &AttrValue) -> AttributeValue {
    match value {
        AttrValue::Text(text) => AttributeValue::Str(text.clone()),
        AttrValue::F64(value) => AttributeValue::Double(*value),
        AttrValue::I64(value) => AttributeValue::Longlong(*value),
        AttrValue::F64s(values) => AttributeValue::Doubles(values.clone()),
    }
}

/// Maps any attribute to the nearest [`AttrValue`]: one integer to `I64` (an unsigned
/// 64-bit value beyond `i64` to `F64`), one float to `F64`, text to `Text` (several
/// strings joined by newlines), and any other numbers to `F64s`.
fn from_nc(value: AttributeValue) -> AttrValue {
    fn many<T: Into<f64>>(values: Vec<T>) -> AttrValue {
        AttrValue::F64s(values.into_iter().map(Into::into).collect())
    }
    // 64-bit integers in arrays may round when converted to f64.
    fn many_64<T: Copy>(values: Vec<T>, to_f64: fn(T) -> f64) -> AttrValue {
        AttrValue::F64s(values.into_iter().map(to_f64).collect())
    }
    match value {
        AttributeValue::Uchar(v) => AttrValue::I64(v.into()),
        AttributeValue::Schar(v) => AttrValue::I64(v.into()),
        AttributeValue::Ushort(v) => AttrValue::I64(v.into()),
        AttributeValue::Short(v) => AttrValue::I64(v.into()),
        AttributeValue::Uint(v) => AttrValue::I64(v.into()),
        AttributeValue::Int(v) => AttrValue::I64(v.into()),
        AttributeValue::Longlong(v) => AttrValue::I64(v),
        AttributeValue::Ulonglong(v) => match i64::try_from(v) {
            Ok(v) => AttrValue::I64(v),
            Err(_) => AttrValue::F64(v as f64),
        },
        AttributeValue::Float(v) => AttrValue::F64(v.into()),
        AttributeValue::Double(v) => AttrValue::F64(v),
        AttributeValue::Uchars(v) => many(v),
        AttributeValue::Schars(v) => many(v),
        AttributeValue::Ushorts(v) => many(v),
        AttributeValue::Shorts(v) => many(v),
        AttributeValue::Uints(v) => many(v),
        AttributeValue::Ints(v) => many(v),
        AttributeValue::Floats(v) => many(v),
        AttributeValue::Doubles(v) => AttrValue::F64s(v),
        AttributeValue::Longlongs(v) => many_64(v, |x| x as f64),
        AttributeValue::Ulonglongs(v) => many_64(v, |x| x as f64),
        AttributeValue::Str(text) => AttrValue::Text(text),
        AttributeValue::Strs(texts) => AttrValue::Text(texts.join("\n")),
    }
}

fn type_name(vartype: &NcVariableType) -> &'static str {
    match vartype {
        NcVariableType::Compound(_) => "compound",
        NcVariableType::Opaque(_) => "opaque",
        NcVariableType::Enum(_) => "enum",
        NcVariableType::Vlen(_) => "variable-length",
        NcVariableType::String => "string",
        NcVariableType::Char => "char",
        NcVariableType::Int(_) => "integer",
        NcVariableType::Float(_) => "floating point",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, read_dataset, write_dataset};

    fn sample() -> Dataset {
        let mut ds = Dataset::new();
        ds.add_dim("particle", 4);
        ds.add_var(
            "x",
            &["particle"],
            vec![0.25, -1.5, f64::MIN_POSITIVE, 1e300],
        )
        .attr("long_name", "x")
        .attr("valid_range", vec![-2.0, 2.0]);
        ds.add_var("time", &[], vec![0.125]).attr("step", 3_i64);
        ds.attr("title", "cross").attr("g", 1.0);
        ds
    }

    #[test]
    fn libnetcdf_reads_what_the_pure_rust_writer_wrote() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("classic.nc");
        let ds = sample();
        write_dataset(&path, &ds, Format::Classic64).expect("write classic");
        assert_eq!(read(&path).expect("libnetcdf read"), ds);
        assert_eq!(read_dataset(&path).expect("pure-Rust read"), ds);
    }

    #[test]
    fn netcdf4_compresses_and_round_trips() {
        let dir = tempfile::tempdir().expect("tempdir");
        let mut ds = Dataset::new();
        ds.add_dim("cell", 20_000);
        ds.add_var(
            "sigma",
            &["cell"],
            (0..20_000).map(|i| f64::from(i % 7)).collect(),
        );
        let nc4 = dir.path().join("a.nc");
        let nc3 = dir.path().join("b.nc");
        write_dataset(&nc4, &ds, Format::Netcdf4).expect("write nc4");
        write_dataset(&nc3, &ds, Format::Classic64).expect("write nc3");
        let size = |p: &Path| std::fs::metadata(p).expect("metadata").len();
        assert!(
            size(&nc4) * 10 < size(&nc3),
            "{} vs {}",
            size(&nc4),
            size(&nc3)
        );
        assert_eq!(read(&nc4).expect("read"), ds);
        let file = netcdf::open(&nc4).expect("open");
        let var = file.variable("sigma").expect("sigma");
        assert_eq!(var.chunking().expect("chunking").map(|c| c.len()), Some(1));
    }
}
