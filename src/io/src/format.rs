//! Choosing the on-disk format: writing in the one asked for, reading whatever a file's
//! magic bytes say it is.

use std::fmt;
use std::fs::File;
use std::io::Read;
use std::path::Path;

use crate::atomic::write_atomic;
use crate::{Dataset, IoError, classic};

/// The format [`write_dataset`] writes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum Format {
    /// NetCDF-3, 64-bit offset variant, through the pure-Rust `netcdf3` crate. Always
    /// available; the default.
    #[default]
    Classic64,
    /// NetCDF-4 (HDF5), deflate level 4 with the shuffle filter, through the `netcdf`
    /// crate and the system libnetcdf. Only in builds with the cargo feature `netcdf4`.
    Netcdf4,
}

impl Format {
    /// Whether this build can write (and read) the format: lets a program reject an
    /// output format before any work starts.
    pub fn is_available(self) -> bool {
        match self {
            Self::Classic64 => true,
            Self::Netcdf4 => cfg!(feature = "netcdf4"),
        }
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Classic64 => "NetCDF-3 (64-bit offset)",
            Self::Netcdf4 => "NetCDF-4 (compressed)",
        })
    }
}

/// What a file's first bytes say it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// `CDF\x01`.
    Classic,
    /// `CDF\x02`.
    Offset64,
    /// `CDF\x05` (CDF-5, 64-bit data), readable only through libnetcdf.
    Data64,
    /// `\x89HDF`: NetCDF-4, readable only through libnetcdf.
    Hdf5,
}

impl Kind {
    /// The format in words.
    pub(crate) fn describe(self) -> &'static str {
        match self {
            Self::Classic => "NetCDF-3 classic (CDF-1)",
            Self::Offset64 => "NetCDF-3 64-bit offset (CDF-2)",
            Self::Data64 => "NetCDF-3 64-bit data (CDF-5)",
            Self::Hdf5 => "NetCDF-4 (HDF5)",
        }
    }
}

/// Opens `path` and identifies its format from the magic bytes.
pub(crate) fn detect(path: &Path) -> Result<(Kind, File), IoError> {
    let mut file =
        File::open(path).map_err(|e| IoError::with_source(path, "cannot open file", e))?;
    let mut magic = [0_u8; 4];
    let mut filled = 0;
    while filled < magic.len() {
        match file.read(&mut magic[filled..]) {
            Ok(0) => break,
            Ok(n) => filled += n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(IoError::with_source(path, "cannot read file", e)),
        }
    }
    let kind = match &magic[..filled] {
        b"CDF\x01" => Kind::Classic,
        b"CDF\x02" => Kind::Offset64,
        b"CDF\x05" => Kind::Data64,
        b"\x89HDF" => Kind::Hdf5,
        other => {
            let hex: Vec<String> = other.iter().map(|b| format!("{b:02x}")).collect();
            return Err(IoError::new(
                path,
                format!(
                    "not a NetCDF file (it starts with bytes [{}], not `CDF` or `\\x89HDF`)",
                    hex.join(" ")
                ),
            ));
        }
    };
    Ok((kind, file))
}

/// Writes `ds` to `path` in `format`, atomically: the file is written to a temporary
/// name in the same directory, flushed to disk and renamed over `path` (see
/// [`write_atomic`]), so `path` never holds a partial file.
///
/// The dataset is validated first ([`Dataset::validate`]); an invalid dataset, an
/// attribute the format cannot store, or [`Format::Netcdf4`] in a build without the
/// `netcdf4` feature is an error naming `path`, and leaves nothing behind.
pub fn write_dataset(path: &Path, ds: &Dataset, format: Format) -> Result<(), IoError> {
    match format {
        Format::Classic64 => {
            ds.validate(path)?;
            write_atomic(path, |temp| classic::write(temp, ds))
        }
        #[cfg(feature = "netcdf4")]
        Format::Netcdf4 => {
            ds.validate(path)?;
            write_atomic(path, |temp| crate::hdf::write(temp, ds))
        }
        #[cfg(not(feature = "netcdf4"))]
        Format::Netcdf4 => Err(IoError::new(
            path,
            "cannot write NetCDF-4: this build of roche lacks the `netcdf4` cargo feature \
             (rebuild with `--features netcdf4`, which needs libnetcdf), or write NetCDF-3",
        )),
    }
}

/// Reads the NetCDF file at `path`, whatever its format, into memory with every numeric
/// variable converted to `f64`.
///
/// The format is taken from the magic bytes: `CDF\x01` and `CDF\x02` (NetCDF-3) are read
/// by the pure-Rust reader; `\x89HDF` (NetCDF-4) and `CDF\x05` need the `netcdf4`
/// feature. Only the root group of a NetCDF-4 file is read; a character or string
/// variable is an error naming it.
pub fn read_dataset(path: &Path) -> Result<Dataset, IoError> {
    let (kind, file) = detect(path)?;
    read_kind(path, kind, file)
}

/// Reads an already identified file.
pub(crate) fn read_kind(path: &Path, kind: Kind, file: File) -> Result<Dataset, IoError> {
    match kind {
        Kind::Classic | Kind::Offset64 => classic::read(path, file),
        #[cfg(feature = "netcdf4")]
        Kind::Data64 | Kind::Hdf5 => {
            drop(file);
            crate::hdf::read(path)
        }
        #[cfg(not(feature = "netcdf4"))]
        Kind::Data64 | Kind::Hdf5 => {
            drop(file);
            Err(IoError::new(
                path,
                format!(
                    "cannot read {}: this build of roche lacks the `netcdf4` cargo feature \
                     (rebuild with `--features netcdf4`, which needs libnetcdf)",
                    kind.describe()
                ),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_bytes_route_and_junk_is_rejected() {
        let dir = tempfile::tempdir().expect("tempdir");
        let cases: [(&[u8], Option<Kind>); 6] = [
            (b"CDF\x01rest", Some(Kind::Classic)),
            (b"CDF\x02", Some(Kind::Offset64)),
            (b"CDF\x05", Some(Kind::Data64)),
            (b"\x89HDF\r\n\x1a\n", Some(Kind::Hdf5)),
            (b"{\"a\": 1}", None),
            (b"CD", None),
        ];
        for (i, (bytes, expected)) in cases.iter().enumerate() {
            let path = dir.path().join(format!("f{i}.nc"));
            std::fs::write(&path, bytes).expect("write");
            match (detect(&path), expected) {
                (Ok((kind, _)), Some(expected)) => assert_eq!(kind, *expected),
                (Err(error), None) => {
                    assert!(error.to_string().contains("not a NetCDF file"), "{error}");
                    assert_eq!(error.path(), Some(path.as_path()));
                }
                (got, expected) => panic!("{bytes:?}: got {got:?}, expected {expected:?}"),
            }
        }
        let missing = dir.path().join("missing.nc");
        let error = read_dataset(&missing).expect_err("missing");
        assert_eq!(error.path(), Some(missing.as_path()));
    }

    #[cfg(not(feature = "netcdf4"))]
    #[test]
    fn netcdf4_without_feature_is_a_clear_error() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("snap-0000.nc");
        assert!(!Format::Netcdf4.is_available());
        let error = write_dataset(&path, &Dataset::new(), Format::Netcdf4).expect_err("no feature");
        assert!(error.to_string().contains("`netcdf4`"), "{error}");
        assert!(!path.exists());

        std::fs::write(&path, b"\x89HDF\r\n\x1a\n").expect("write");
        let error = read_dataset(&path).expect_err("no feature");
        assert!(error.to_string().contains("`netcdf4`"), "{error}");
    }
}
