//! Grid snapshots: `snap-NNNN.nc` of the grid solver, one file per snapshot.

use std::path::Path;

use super::{Field, dim, global_attrs, scalar};
use crate::{AttrValue, Dataset, Format, IoError, read_dataset, write_dataset};

/// The global `title` of a grid snapshot file.
const TITLE: &str = "roche grid snapshot";

const TIME: Field = Field {
    name: "time",
    long_name: "simulation time",
    code_units: "T",
    standard_name: Some("time"),
};

/// The mesh a grid snapshot lies on: cell-centre coordinates (and the radial cell edges of a
/// polar mesh, which may be logarithmically spaced).
#[derive(Debug, Clone, PartialEq)]
pub enum GridCoordinates {
    /// Polar `(r, φ)`: fields are `[r][phi]`.
    Polar {
        /// Cell-centre radii (code units: L).
        r: Vec<f64>,
        /// Radial cell edges, `r.len() + 1` of them (code units: L).
        r_edges: Vec<f64>,
        /// Cell-centre azimuths in `[0, 2π)` (radians).
        phi: Vec<f64>,
    },
    /// Cartesian: fields are `[x][y]`, or `[x]` for a 1-D mesh (`y` empty).
    Cartesian {
        /// Cell-centre x (code units: L).
        x: Vec<f64>,
        /// Cell-centre y (code units: L); empty for a 1-D mesh.
        y: Vec<f64>,
    },
}

/// The primitive fields of a grid run at one time, row-major over the mesh's two directions.
///
/// In the file: dimensions `r, phi` (with coordinate variables `r`, `phi` and `r_edges` over
/// `r_edge`) or `x[, y]`; variables `density`, `velocity_r`/`velocity_phi` (or
/// `velocity_x`/`velocity_y`) and `pressure` over them, and the scalar `time`, each with
/// `long_name`, `units = "1"` and `code_units`.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSnapshot {
    /// Simulation time (code units: T).
    pub time: f64,
    /// The mesh.
    pub coordinates: GridCoordinates,
    /// Surface density Σ (code units: M L⁻²).
    pub density: Vec<f64>,
    /// `v_r` or `v_x` (code units: L T⁻¹; inertial frame).
    pub velocity1: Vec<f64>,
    /// `v_φ` or `v_y` (code units: L T⁻¹; inertial frame).
    pub velocity2: Vec<f64>,
    /// Vertically integrated pressure (code units: M T⁻²).
    pub pressure: Vec<f64>,
}

fn coordinate(name: &'static str, long_name: &'static str, code_units: &'static str) -> Field {
    Field {
        name,
        long_name,
        code_units,
        standard_name: None,
    }
}

impl GridSnapshot {
    /// The names of the two velocity variables and the field dimensions.
    fn layout(&self) -> ([&'static str; 2], Vec<&'static str>) {
        match &self.coordinates {
            GridCoordinates::Polar { .. } => (["velocity_r", "velocity_phi"], vec!["r", "phi"]),
            GridCoordinates::Cartesian { y, .. } if y.is_empty() => {
                (["velocity_x", "velocity_y"], vec!["x"])
            }
            GridCoordinates::Cartesian { .. } => (["velocity_x", "velocity_y"], vec!["x", "y"]),
        }
    }

    /// The snapshot as a dataset, with the global attributes `Conventions`, `title`,
    /// `source`, `code_units` and then `meta`.
    pub fn to_dataset(&self, meta: &[(String, AttrValue)]) -> Dataset {
        let mut ds = Dataset::new();
        match &self.coordinates {
            GridCoordinates::Polar { r, r_edges, phi } => {
                ds.add_dim("r", r.len())
                    .add_dim("phi", phi.len())
                    .add_dim("r_edge", r_edges.len());
                coordinate("r", "cell-centre radius", "L")
                    .describe(ds.add_var("r", &["r"], r.clone()).attr("bounds", "r_edges"));
                coordinate("r_edges", "radial cell edges", "L").describe(ds.add_var(
                    "r_edges",
                    &["r_edge"],
                    r_edges.clone(),
                ));
                let var = ds.add_var("phi", &["phi"], phi.clone());
                var.attr(
                    "long_name",
                    "cell-centre azimuth, counter-clockwise from +x",
                )
                .attr("units", "radian")
                .attr("code_units", "1");
            }
            GridCoordinates::Cartesian { x, y } => {
                ds.add_dim("x", x.len());
                coordinate("x", "cell-centre x", "L").describe(ds.add_var("x", &["x"], x.clone()));
                if !y.is_empty() {
                    ds.add_dim("y", y.len());
                    coordinate("y", "cell-centre y", "L").describe(ds.add_var(
                        "y",
                        &["y"],
                        y.clone(),
                    ));
                }
            }
        }
        TIME.describe(ds.add_var(TIME.name, &[], vec![self.time]));
        let ([v1, v2], dims) = self.layout();
        let polar = matches!(self.coordinates, GridCoordinates::Polar { .. });
        let fields = [
            (
                coordinate("density", "surface density", "M L-2"),
                &self.density,
            ),
            (
                coordinate(
                    v1,
                    if polar {
                        "radial velocity"
                    } else {
                        "x velocity"
                    },
                    "L T-1",
                ),
                &self.velocity1,
            ),
            (
                coordinate(
                    v2,
                    if polar {
                        "azimuthal velocity (inertial frame)"
                    } else {
                        "y velocity"
                    },
                    "L T-1",
                ),
                &self.velocity2,
            ),
            (
                coordinate("pressure", "vertically integrated pressure", "M T-2"),
                &self.pressure,
            ),
        ];
        for (field, data) in fields {
            field.describe(ds.add_var(field.name, &dims, data.clone()));
        }
        global_attrs(&mut ds, TITLE, meta);
        ds
    }

    /// Reads a grid snapshot back from a dataset; errors name the missing or misshapen
    /// variable.
    pub fn from_dataset(ds: &Dataset) -> Result<Self, IoError> {
        let data = |name: &str| -> Result<Vec<f64>, IoError> {
            ds.var(name)
                .map(|v| v.data.clone())
                .ok_or_else(|| IoError::in_memory(format!("variable `{name}` is missing")))
        };
        let (coordinates, [v1, v2], cells) = if ds.var("r").is_some() {
            let (nr, nphi) = (dim(ds, "r")?, dim(ds, "phi")?);
            (
                GridCoordinates::Polar {
                    r: data("r")?,
                    r_edges: data("r_edges")?,
                    phi: data("phi")?,
                },
                ["velocity_r", "velocity_phi"],
                nr * nphi,
            )
        } else {
            let nx = dim(ds, "x")?;
            let y = if ds.var("y").is_some() {
                data("y")?
            } else {
                Vec::new()
            };
            let cells = nx * y.len().max(1);
            (
                GridCoordinates::Cartesian { x: data("x")?, y },
                ["velocity_x", "velocity_y"],
                cells,
            )
        };
        let field = |name: &str| -> Result<Vec<f64>, IoError> {
            let v = data(name)?;
            if v.len() != cells {
                return Err(IoError::in_memory(format!(
                    "variable `{name}` has {} values, the mesh {cells} cells",
                    v.len()
                )));
            }
            Ok(v)
        };
        Ok(Self {
            time: scalar(ds, TIME.name)?,
            coordinates,
            density: field("density")?,
            velocity1: field(v1)?,
            velocity2: field(v2)?,
            pressure: field("pressure")?,
        })
    }

    /// Writes the snapshot to `path` atomically (see [`write_dataset`]).
    pub fn write(
        &self,
        path: &Path,
        meta: &[(String, AttrValue)],
        format: Format,
    ) -> Result<(), IoError> {
        write_dataset(path, &self.to_dataset(meta), format)
    }

    /// Reads the grid snapshot at `path`, in either format.
    pub fn read(path: &Path) -> Result<Self, IoError> {
        Self::from_dataset(&read_dataset(path)?).map_err(|e| e.with_path(path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_and_cartesian_snapshots_round_trip() {
        let polar = GridSnapshot {
            time: 1.5,
            coordinates: GridCoordinates::Polar {
                r: vec![1.0, 2.0],
                r_edges: vec![0.5, 1.5, 2.5],
                phi: vec![0.0, 2.0, 4.0],
            },
            density: (0..6).map(f64::from).collect(),
            velocity1: vec![0.1; 6],
            velocity2: vec![1.0; 6],
            pressure: vec![0.01; 6],
        };
        let ds = polar.to_dataset(&[]);
        assert_eq!(ds.var("velocity_phi").unwrap().dims, ["r", "phi"]);
        assert_eq!(GridSnapshot::from_dataset(&ds).unwrap(), polar);
        let line = GridSnapshot {
            time: 0.2,
            coordinates: GridCoordinates::Cartesian {
                x: vec![0.25, 0.75],
                y: Vec::new(),
            },
            density: vec![1.0, 0.125],
            velocity1: vec![0.0; 2],
            velocity2: vec![0.0; 2],
            pressure: vec![1.0, 0.1],
        };
        let mut ds = line.to_dataset(&[]);
        assert_eq!(GridSnapshot::from_dataset(&ds).unwrap(), line);
        ds.vars.retain(|v| v.name != "pressure");
        let e = GridSnapshot::from_dataset(&ds).unwrap_err().to_string();
        assert!(e.contains("`pressure`"), "{e}");
    }
}
