//! Particle snapshots: `snap-NNNN.nc`, one file per snapshot.

use std::path::Path;

use super::{Field, dim, field_over, global_attrs, scalar};
use crate::{AttrValue, Dataset, Format, IoError, read_dataset, write_dataset};

/// Name of the particle dimension.
const PARTICLE: &str = "particle";

/// The global `title` of a snapshot file.
const TITLE: &str = "roche particle snapshot";

const TIME: Field = Field {
    name: "time",
    long_name: "simulation time",
    code_units: "T",
    standard_name: Some("time"),
};

/// The per-particle variables, in file order.
const FIELDS: [Field; 7] = [
    Field {
        name: "x",
        long_name: "particle x position",
        code_units: "L",
        standard_name: None,
    },
    Field {
        name: "y",
        long_name: "particle y position",
        code_units: "L",
        standard_name: None,
    },
    Field {
        name: "vx",
        long_name: "particle x velocity",
        code_units: "L T-1",
        standard_name: None,
    },
    Field {
        name: "vy",
        long_name: "particle y velocity",
        code_units: "L T-1",
        standard_name: None,
    },
    Field {
        name: "mass",
        long_name: "particle mass",
        code_units: "M",
        standard_name: None,
    },
    Field {
        name: "h",
        long_name: "SPH smoothing length",
        code_units: "L",
        standard_name: None,
    },
    Field {
        name: "density",
        long_name: "SPH surface density",
        code_units: "M L-2",
        standard_name: None,
    },
];

/// The file name of snapshot `index`: `snap-0000.nc`, `snap-0001.nc`, … (at least four
/// digits, so that names sort in order up to 9999).
pub fn snapshot_file_name(index: usize) -> String {
    format!("snap-{index:04}.nc")
}

/// The particles of an SPH disk at one time, in code units (see the crate docs).
///
/// In the file: dimension `particle`; variables `x`, `y`, `vx`, `vy`, `mass`, `h`,
/// `density` over it and the scalar `time`, each with `long_name`, `units = "1"` and
/// `code_units`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ParticleSnapshot {
    /// Simulation time (code units: T).
    pub time: f64,
    /// x positions (code units: L).
    pub x: Vec<f64>,
    /// y positions (code units: L).
    pub y: Vec<f64>,
    /// x velocities (code units: L T⁻¹).
    pub vx: Vec<f64>,
    /// y velocities (code units: L T⁻¹).
    pub vy: Vec<f64>,
    /// Masses (code units: M).
    pub mass: Vec<f64>,
    /// Smoothing lengths (code units: L).
    pub h: Vec<f64>,
    /// SPH surface densities (code units: M L⁻²).
    pub density: Vec<f64>,
}

impl ParticleSnapshot {
    fn fields(&self) -> [&[f64]; 7] {
        [
            &self.x,
            &self.y,
            &self.vx,
            &self.vy,
            &self.mass,
            &self.h,
            &self.density,
        ]
    }

    /// The snapshot as a dataset, with the global attributes `Conventions`, `title`,
    /// `source`, `code_units` and then `meta` (e.g. the scene name and the solver).
    ///
    /// The particle count is that of `x`; fields of another length make the dataset
    /// invalid, which writing reports naming the field.
    pub fn to_dataset(&self, meta: &[(String, AttrValue)]) -> Dataset {
        let mut ds = Dataset::new();
        ds.add_dim(PARTICLE, self.x.len());
        TIME.describe(ds.add_var(TIME.name, &[], vec![self.time]));
        for (field, data) in FIELDS.iter().zip(self.fields()) {
            field.describe(ds.add_var(field.name, &[PARTICLE], data.to_vec()));
        }
        global_attrs(&mut ds, TITLE, meta);
        ds
    }

    /// Reads a snapshot back from a dataset; errors name the missing or misshapen
    /// variable (and no file: see [`IoError::with_path`]).
    pub fn from_dataset(ds: &Dataset) -> Result<Self, IoError> {
        dim(ds, PARTICLE)?;
        let field = |name: &str| field_over(ds, name, PARTICLE).map(<[f64]>::to_vec);
        Ok(Self {
            time: scalar(ds, TIME.name)?,
            x: field("x")?,
            y: field("y")?,
            vx: field("vx")?,
            vy: field("vy")?,
            mass: field("mass")?,
            h: field("h")?,
            density: field("density")?,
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

    /// Reads the snapshot at `path`, in either format.
    pub fn read(path: &Path) -> Result<Self, IoError> {
        Self::from_dataset(&read_dataset(path)?).map_err(|e| e.with_path(path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_have_four_digits() {
        assert_eq!(snapshot_file_name(0), "snap-0000.nc");
        assert_eq!(snapshot_file_name(42), "snap-0042.nc");
        assert_eq!(snapshot_file_name(12345), "snap-12345.nc");
    }

    #[test]
    fn missing_field_is_named() {
        let snapshot = ParticleSnapshot {
            x: vec![1.0],
            y: vec![2.0],
            vx: vec![0.0],
            vy: vec![1.0],
            mass: vec![1e-3],
            h: vec![0.1],
            density: vec![3.0],
            time: 0.0,
        };
        let mut ds = snapshot.to_dataset(&[]);
        assert_eq!(
            ParticleSnapshot::from_dataset(&ds).expect("valid"),
            snapshot
        );
        ds.vars.retain(|var| var.name != "vy");
        let error = ParticleSnapshot::from_dataset(&ds).expect_err("vy missing");
        assert!(error.to_string().contains("`vy`"), "{error}");
    }
}
