//! Every file format of roche: NetCDF snapshots and time series, `summary.json`, and
//! crash-safe writing of any file a run produces.
//!
//! This is the only crate that touches file formats; it depends on nothing of ours.
//! Solvers and diagnostics hand it plain numbers; the `roche` program decides what to
//! write and where.
//!
//! # Data model
//!
//! A NetCDF file is held in memory as a [`Dataset`]: named dimensions, [`Variable`]s
//! stored as `f64` in row-major order (a scalar has no dimensions and one value), and
//! attributes ([`AttrValue`]). The model knows no format; [`write_dataset`] and
//! [`read_dataset`] translate.
//!
//! # Formats
//!
//! - [`Format::Classic64`] (default): NetCDF-3, 64-bit offset variant (`CDF\x02`),
//!   written and read by the pure-Rust `netcdf3` crate, so the default build needs no
//!   system library. Variables are `NC_DOUBLE`; attributes are `NC_CHAR` (text),
//!   `NC_DOUBLE` (numbers) and `NC_INT` (integers, which must fit 32 bits). A dimension
//!   of size 0 is written as the record (unlimited) dimension; NetCDF-3 allows one, and
//!   it must come first in every variable using it.
//! - [`Format::Netcdf4`]: NetCDF-4 (HDF5) with deflate level 4 and the shuffle filter
//!   on every non-scalar variable, through the `netcdf` crate and the system libnetcdf
//!   (Debian `libnetcdf-dev`). Only with the cargo feature `netcdf4`; without it, asking
//!   for this format is an error saying so. Integer attributes are `NC_INT64`; a
//!   dimension of size 0 is unlimited.
//!
//! [`read_dataset`] identifies a file by its magic bytes, not its name: `CDF\x01` and
//! `CDF\x02` go to the pure-Rust reader, `\x89HDF` (and CDF-5, `CDF\x05`) to libnetcdf
//! when the `netcdf4` feature is on. Every numeric variable type is read as `f64`.
//!
//! # Atomic writes
//!
//! Every writer here ([`write_dataset`], [`write_summary`], [`write_text_atomic`], and
//! [`write_atomic`], which other crates use for PNG plots and `scene.toml`) writes to a
//! temporary file `.<stem>.tmp-<pid>-<n>.<ext>` in the target's directory, flushes it to disk
//! (`fsync`), and renames it over the target. A file present under its real name is
//! therefore always complete, even after a crash or a kill; a failed write leaves the
//! target as it was and removes the temporary file.
//!
//! # The files of a run
//!
//! - `snap-NNNN.nc` ([`snapshot_file_name`], [`ParticleSnapshot`]): dimension
//!   `particle`; variables `x`, `y`, `vx`, `vy`, `mass`, `h` (smoothing length),
//!   `density` (SPH surface density) over it; scalar `time`.
//! - `series.nc` ([`Series`]): dimension `time` with coordinate variable `time`;
//!   variables `mass`, `momentum_x`, `momentum_y`, `angular_momentum`,
//!   `dissipation_rate` over it; a run with a stream or sinks adds `mass_injected`,
//!   `mass_accreted`, `mass_lost`, `angular_momentum_accreted` and `particles`
//!   ([`BudgetSeries`]).
//! - `summary.json` ([`Summary`]): an object keyed by figure name, in insertion order,
//!   `{"nu_ratio": {"value": 1.02, "units": "1", "description": "…"}, …}`; non-finite
//!   numbers are `null`.
//!
//! Both NetCDF files follow CF-1.8 where it applies: global attributes `Conventions`,
//! `title`, `source = "roche <version>"`, `code_units`, then whatever the caller adds
//! (scene name, solver, …); each variable has `long_name`, `units` and, for time,
//! `standard_name = "time"`.
//!
//! # Units
//!
//! All values are in roche's dimensionless code units: `G M = 1` with `M` the mass of
//! the accreting star (`M₁ + M₂` for a binary), `L` the code length (the separation
//! `a = 1` for a binary) and `T = (L³ / G M)^{1/2}`, so a binary's orbital period is
//! `2π`. Since CF has no name for such units, every variable has `units = "1"`
//! (dimensionless) and a `code_units` attribute giving its dimension in these symbols
//! (`"L"`, `"L T-1"`, `"M L-2"`, `"M L2 T-1"`, …); the global `code_units` attribute
//! ([`CODE_UNITS`]) says what the symbols mean.
//!
//! # Errors
//!
//! Every failure is an [`IoError`] that names the file (the one asked for, never the
//! temporary name) and says what went wrong: a missing directory, a variable whose data
//! does not fit its dimensions, an integer attribute too large for NetCDF-3, …

mod atomic;
mod classic;
mod dataset;
mod describe;
mod error;
mod format;
#[cfg(feature = "netcdf4")]
mod hdf;
mod schema;
mod summary;

pub use atomic::{write_atomic, write_text_atomic};
pub use dataset::{AttrValue, Dataset, Variable};
pub use describe::describe;
pub use error::IoError;
pub use format::{Format, read_dataset, write_dataset};
pub use schema::{
    BudgetSeries, CODE_UNITS, CONVENTIONS, GridCoordinates, GridSnapshot, ParticleSnapshot, Series,
    snapshot_file_name, source,
};
pub use summary::{Figure, FigureValue, Summary, read_summary, write_summary};
