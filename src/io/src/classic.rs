//! NetCDF-3 (classic and 64-bit offset) through the pure-Rust `netcdf3` crate.
//!
//! Writing produces the 64-bit offset variant (`CDF\x02`); reading accepts both
//! `CDF\x01` and `CDF\x02`.

use std::cell::RefCell;
use std::fs::File;
use std::io::{self, BufReader, BufWriter, Seek, SeekFrom, Write};
use std::path::Path;
use std::rc::Rc;

use netcdf3::{DataVector, FileReader, FileWriter, InvalidDataSet, ReadError, Version};

use crate::atomic::create_file;
use crate::{AttrValue, Dataset, IoError, Variable};

/// Writes `ds` (already validated) as a NetCDF-3 64-bit offset file at `path`.
pub(crate) fn write(path: &Path, ds: &Dataset) -> Result<(), IoError> {
    let definition = definition(path, ds)?;
    // The writer takes ownership of its output; sharing it lets us flush the buffer
    // ourselves afterwards and see the error, which dropping a `BufWriter` would hide.
    let output = SharedOutput(Rc::new(RefCell::new(BufWriter::new(create_file(path)?))));
    let file_name = path.to_string_lossy();
    let mut writer = FileWriter::open_seek_write(&file_name, Box::new(output.clone()))
        .map_err(|e| write_error(path, e))?;
    writer
        .set_def(&definition, Version::Offset64Bit, 0)
        .map_err(|e| write_error(path, e))?;
    for var in &ds.vars {
        writer
            .write_var_f64(&var.name, &var.data)
            .map_err(|e| write_error(path, e))?;
    }
    writer.close().map_err(|e| write_error(path, e))?;
    output
        .0
        .borrow_mut()
        .flush()
        .map_err(|e| IoError::with_source(path, "cannot write", e))
}

/// Reads a NetCDF-3 file (classic or 64-bit offset) already opened as `file`.
pub(crate) fn read(path: &Path, mut file: File) -> Result<Dataset, IoError> {
    file.seek(SeekFrom::Start(0))
        .map_err(|e| IoError::with_source(path, "cannot read", e))?;
    let file_name = path.to_string_lossy();
    let mut reader = FileReader::open_seek_read(&file_name, Box::new(BufReader::new(file)))
        .map_err(|e| read_error(path, e))?;
    let mut data = reader.read_all_vars().map_err(|e| read_error(path, e))?;
    let (nc, _version) = reader.close();

    let mut ds = Dataset::new();
    for dim in nc.get_dims() {
        ds.dims.push((dim.name(), dim.size()));
    }
    for attr in nc.get_global_attrs() {
        ds.attrs
            .push((attr.name().to_owned(), attr_value(path, None, attr)?));
    }
    for nc_var in nc.get_vars() {
        let name = nc_var.name();
        let values = data.remove(name).ok_or_else(|| {
            IoError::new(
                path,
                format!("the data of variable `{name}` could not be read"),
            )
        })?;
        let mut var = Variable {
            name: name.to_owned(),
            dims: nc_var.dim_names(),
            data: to_f64(path, name, values)?,
            attrs: Vec::new(),
        };
        for attr in nc_var.get_attrs() {
            var.attrs
                .push((attr.name().to_owned(), attr_value(path, Some(name), attr)?));
        }
        ds.vars.push(var);
    }
    Ok(ds)
}

/// The `netcdf3` definition of `ds`: a dimension of size 0 becomes the record
/// (unlimited) dimension, of which NetCDF-3 allows one.
fn definition(path: &Path, ds: &Dataset) -> Result<netcdf3::DataSet, IoError> {
    let mut nc = netcdf3::DataSet::new();
    let empty: Vec<&str> = ds
        .dims
        .iter()
        .filter(|(_, size)| *size == 0)
        .map(|(name, _)| name.as_str())
        .collect();
    if empty.len() > 1 {
        return Err(IoError::new(
            path,
            format!(
                "dimensions `{}` all have size 0, but NetCDF-3 allows only one (the record \
                 dimension); use NetCDF-4",
                empty.join("`, `")
            ),
        ));
    }
    for (name, size) in &ds.dims {
        let added = if *size == 0 {
            nc.set_unlimited_dim(name, 0)
        } else {
            nc.add_fixed_dim(name, *size)
        };
        added.map_err(|e| invalid(path, &e))?;
    }
    for (key, value) in &ds.attrs {
        match checked(path, None, key, value)? {
            Checked::Text(text) => nc.add_global_attr_string(key, text),
            Checked::Int(value) => nc.add_global_attr_i32(key, vec![value]),
            Checked::Doubles(values) => nc.add_global_attr_f64(key, values),
        }
        .map_err(|e| invalid(path, &e))?;
    }
    for var in &ds.vars {
        nc.add_var_f64(&var.name, &var.dims)
            .map_err(|e| invalid(path, &e))?;
        for (key, value) in &var.attrs {
            let name = var.name.as_str();
            match checked(path, Some(name), key, value)? {
                Checked::Text(text) => nc.add_var_attr_string(name, key, text),
                Checked::Int(value) => nc.add_var_attr_i32(name, key, vec![value]),
                Checked::Doubles(values) => nc.add_var_attr_f64(name, key, values),
            }
            .map_err(|e| invalid(path, &e))?;
        }
    }
    Ok(nc)
}

/// An attribute value in the form NetCDF-3 stores it.
enum Checked<'a> {
    Text(&'a str),
    Int(i32),
    Doubles(Vec<f64>),
}

fn checked<'a>(
    path: &Path,
    var: Option<&str>,
    key: &str,
    value: &'a AttrValue,
) -> Result<Checked<'a>, IoError> {
    Ok(match value {
        AttrValue::Text(text) => Checked::Text(text),
        AttrValue::F64(value) => Checked::Doubles(vec![*value]),
        AttrValue::F64s(values) => Checked::Doubles(values.clone()),
        AttrValue::I64(value) => Checked::Int(i32::try_from(*value).map_err(|_| {
            IoError::new(
                path,
                format!(
                    "{} = {value} does not fit the 32-bit integers of NetCDF-3; \
                     store it as a floating-point attribute or use NetCDF-4",
                    attr_label(var, key)
                ),
            )
        })?),
    })
}

fn attr_label(var: Option<&str>, key: &str) -> String {
    match var {
        Some(var) => format!("attribute `{key}` of variable `{var}`"),
        None => format!("global attribute `{key}`"),
    }
}

fn attr_value(
    path: &Path,
    var: Option<&str>,
    attr: &netcdf3::Attribute,
) -> Result<AttrValue, IoError> {
    fn ints(values: impl Iterator<Item = i64>) -> AttrValue {
        let values: Vec<i64> = values.collect();
        match values.as_slice() {
            [one] => AttrValue::I64(*one),
            // Integers of at most 32 bits are exact in f64.
            _ => AttrValue::F64s(values.iter().map(|&v| v as f64).collect()),
        }
    }
    fn floats(values: Vec<f64>) -> AttrValue {
        match values.as_slice() {
            [one] => AttrValue::F64(*one),
            _ => AttrValue::F64s(values),
        }
    }
    attr.get_u8()
        .map(|bytes| AttrValue::Text(text_from_bytes(bytes)))
        .or_else(|| attr.get_i8().map(|v| ints(v.iter().map(|&x| x.into()))))
        .or_else(|| attr.get_i16().map(|v| ints(v.iter().map(|&x| x.into()))))
        .or_else(|| attr.get_i32().map(|v| ints(v.iter().map(|&x| x.into()))))
        .or_else(|| {
            attr.get_f32()
                .map(|v| floats(v.iter().map(|&x| x.into()).collect()))
        })
        .or_else(|| attr.get_f64().map(|v| floats(v.to_vec())))
        .ok_or_else(|| {
            IoError::new(
                path,
                format!("{} has an unsupported type", attr_label(var, attr.name())),
            )
        })
}

/// NetCDF-3 text is bytes; some writers pad it with NULs.
fn text_from_bytes(bytes: &[u8]) -> String {
    let end = bytes
        .iter()
        .rposition(|&b| b != 0)
        .map_or(0, |last| last + 1);
    String::from_utf8_lossy(&bytes[..end]).into_owned()
}

fn to_f64(path: &Path, name: &str, values: DataVector) -> Result<Vec<f64>, IoError> {
    Ok(match values {
        DataVector::I8(v) => v.into_iter().map(f64::from).collect(),
        DataVector::I16(v) => v.into_iter().map(f64::from).collect(),
        DataVector::I32(v) => v.into_iter().map(f64::from).collect(),
        DataVector::F32(v) => v.into_iter().map(f64::from).collect(),
        DataVector::F64(v) => v,
        DataVector::U8(_) => {
            return Err(IoError::new(
                path,
                format!("variable `{name}` holds characters; only numeric variables can be read"),
            ));
        }
    })
}

/// Explains an invalid NetCDF-3 definition in words.
fn invalid(path: &Path, error: &InvalidDataSet) -> IoError {
    let message = match error {
        InvalidDataSet::DimensionNameNotValid(name) => {
            format!("`{name}` is not a valid NetCDF-3 dimension name")
        }
        InvalidDataSet::VariableNameNotValid(name) => {
            format!("`{name}` is not a valid NetCDF-3 variable name")
        }
        InvalidDataSet::GlobalAttributeNameNotValid(name) => {
            format!("`{name}` is not a valid NetCDF-3 attribute name")
        }
        InvalidDataSet::VariableAttributeNameNotValid {
            var_name,
            attr_name,
        } => format!(
            "`{attr_name}` (on variable `{var_name}`) is not a valid NetCDF-3 attribute name"
        ),
        InvalidDataSet::DimensionsUsedMultipleTimes {
            var_name,
            get_dim_names,
        } => format!(
            "variable `{var_name}` uses a dimension twice ({}), which NetCDF-3 forbids",
            get_dim_names.join(", ")
        ),
        InvalidDataSet::UnlimitedDimensionMustBeDefinedFirst {
            var_name,
            unlim_dim_name,
            ..
        } => format!(
            "variable `{var_name}` uses the size-0 dimension `{unlim_dim_name}`, which \
             NetCDF-3 stores as the record dimension and so must come first"
        ),
        InvalidDataSet::MaximumFixedDimensionSizeExceeded { dim_name, get } => format!(
            "dimension `{dim_name}` = {get} exceeds the largest NetCDF-3 dimension ({})",
            netcdf3::NC_MAX_DIM_SIZE
        ),
        InvalidDataSet::MaximumDimensionsPerVariableExceeded { var_name, num_dims } => format!(
            "variable `{var_name}` has {num_dims} dimensions, more than NetCDF-3 allows ({})",
            netcdf3::NC_MAX_VAR_DIMS
        ),
        other => format!("invalid NetCDF-3 definition: {other:?}"),
    };
    IoError::new(path, message)
}

fn write_error(path: &Path, error: netcdf3::WriteError) -> IoError {
    match error {
        netcdf3::WriteError::IOErrorKind(kind) => {
            IoError::with_source(path, "cannot write", io::Error::from(kind))
        }
        other => IoError::new(path, format!("NetCDF-3 writer failed: {other:?}")),
    }
}

fn read_error(path: &Path, error: ReadError) -> IoError {
    match error {
        ReadError::IOErrorKind(kind) => {
            IoError::with_source(path, "cannot read NetCDF-3 file", io::Error::from(kind))
        }
        ReadError::ParseHeader(header) => IoError::new(
            path,
            format!("not a valid NetCDF-3 file (malformed header: {header:?})"),
        ),
        other => IoError::new(path, format!("cannot read NetCDF-3 file: {other:?}")),
    }
}

/// A buffered file shared between the `netcdf3` writer, which owns its output, and us.
#[derive(Clone)]
struct SharedOutput(Rc<RefCell<BufWriter<File>>>);

impl Write for SharedOutput {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.0.borrow_mut().write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.0.borrow_mut().flush()
    }
}

impl Seek for SharedOutput {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        self.0.borrow_mut().seek(pos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_padding_is_trimmed() {
        assert_eq!(text_from_bytes(b"abc\0\0"), "abc");
        assert_eq!(text_from_bytes(b"\0"), "");
        assert_eq!(text_from_bytes(b""), "");
    }

    #[test]
    fn numbers_convert_and_characters_are_rejected() {
        let path = Path::new("a.nc");
        assert_eq!(
            to_f64(path, "i", DataVector::I32(vec![-3, 7])).expect("i32"),
            [-3.0, 7.0]
        );
        assert_eq!(
            to_f64(path, "f", DataVector::F32(vec![0.5])).expect("f32"),
            [0.5]
        );
        let error = to_f64(path, "c", DataVector::U8(vec![b'a'])).expect_err("char");
        assert!(error.to_string().contains("`c`"), "{error}");
    }
}
