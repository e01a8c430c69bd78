//! The time series of a run: `series.nc`, rewritten whole at each snapshot.

use std::path::Path;

use super::{Field, dim, field_over, global_attrs};
use crate::{AttrValue, Dataset, Format, IoError, read_dataset, write_dataset};

/// Name of the time dimension (and of its coordinate variable).
const TIME: &str = "time";

/// The global `title` of a series file.
const TITLE: &str = "roche time series";

const TIME_FIELD: Field = Field {
    name: TIME,
    long_name: "simulation time",
    code_units: "T",
    standard_name: Some("time"),
};

/// The variables over `time`, in file order.
const FIELDS: [Field; 5] = [
    Field {
        name: "mass",
        long_name: "total disk mass",
        code_units: "M",
        standard_name: None,
    },
    Field {
        name: "momentum_x",
        long_name: "total x momentum",
        code_units: "M L T-1",
        standard_name: None,
    },
    Field {
        name: "momentum_y",
        long_name: "total y momentum",
        code_units: "M L T-1",
        standard_name: None,
    },
    Field {
        name: "angular_momentum",
        long_name: "total angular momentum (z component)",
        code_units: "M L2 T-1",
        standard_name: None,
    },
    Field {
        name: "dissipation_rate",
        long_name: "rate of viscous dissipation (disk luminosity)",
        code_units: "M L2 T-3",
        standard_name: None,
    },
];

/// The columns of a run with open boundaries (an SPH stream and sinks): with `mass`,
/// `mass + mass_accreted + mass_lost = mass_initial + mass_injected` at every sample.
const BUDGET_FIELDS: [Field; 5] = [
    Field {
        name: "mass_injected",
        long_name: "mass injected through L1 so far",
        code_units: "M",
        standard_name: None,
    },
    Field {
        name: "mass_accreted",
        long_name: "mass removed inside the accretion radius so far",
        code_units: "M",
        standard_name: None,
    },
    Field {
        name: "mass_lost",
        long_name: "mass removed outside the primary's Roche lobe or the outer radius so far",
        code_units: "M",
        standard_name: None,
    },
    Field {
        name: "angular_momentum_accreted",
        long_name: "angular momentum about the primary of the accreted mass so far",
        code_units: "M L2 T-1",
        standard_name: None,
    },
    Field {
        name: "particles",
        long_name: "number of particles present",
        code_units: "1",
        standard_name: None,
    },
];

/// The mass budget of a run with sources and sinks, one value per sample of the series
/// (code units); the initial mass is `mass[0]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BudgetSeries {
    /// Mass injected so far (code units: M).
    pub injected: Vec<f64>,
    /// Mass accreted so far (code units: M).
    pub accreted: Vec<f64>,
    /// Mass lost so far (code units: M).
    pub lost: Vec<f64>,
    /// Angular momentum of the accreted mass so far (code units: M L² T⁻¹).
    pub accreted_angular_momentum: Vec<f64>,
    /// Particles present.
    pub particles: Vec<f64>,
}

impl BudgetSeries {
    fn fields(&self) -> [&[f64]; 5] {
        [
            &self.injected,
            &self.accreted,
            &self.lost,
            &self.accreted_angular_momentum,
            &self.particles,
        ]
    }
}

/// Whole-disk quantities sampled in time, in code units (see the crate docs); every
/// field has one value per entry of `time`.
///
/// In the file: dimension `time` with the coordinate variable `time` (`axis = "T"`),
/// and one variable per field over it, each with `long_name`, `units = "1"` and
/// `code_units`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Series {
    /// Sample times (code units: T).
    pub time: Vec<f64>,
    /// Total mass (code units: M).
    pub mass: Vec<f64>,
    /// Total linear momentum, x component (code units: M L T⁻¹).
    pub momentum_x: Vec<f64>,
    /// Total linear momentum, y component (code units: M L T⁻¹).
    pub momentum_y: Vec<f64>,
    /// Total angular momentum, z component (code units: M L² T⁻¹).
    pub angular_momentum: Vec<f64>,
    /// Viscous dissipation rate (code units: M L² T⁻³).
    pub dissipation_rate: Vec<f64>,
    /// The mass budget of a run with a stream or sinks (variables `mass_injected`,
    /// `mass_accreted`, `mass_lost`, `angular_momentum_accreted`, `particles`); `None` for
    /// a closed run, whose file has no such variables.
    pub budget: Option<BudgetSeries>,
}

impl Series {
    fn fields(&self) -> [&[f64]; 5] {
        [
            &self.mass,
            &self.momentum_x,
            &self.momentum_y,
            &self.angular_momentum,
            &self.dissipation_rate,
        ]
    }

    /// The series as a dataset, with the global attributes `Conventions`, `title`,
    /// `source`, `code_units` and then `meta`.
    ///
    /// The length is that of `time`; fields of another length make the dataset invalid,
    /// which writing reports naming the field. An empty series is allowed (its `time`
    /// dimension has size 0).
    pub fn to_dataset(&self, meta: &[(String, AttrValue)]) -> Dataset {
        let mut ds = Dataset::new();
        ds.add_dim(TIME, self.time.len());
        TIME_FIELD.describe(
            ds.add_var(TIME, &[TIME], self.time.clone())
                .attr("axis", "T"),
        );
        for (field, data) in FIELDS.iter().zip(self.fields()) {
            field.describe(ds.add_var(field.name, &[TIME], data.to_vec()));
        }
        if let Some(budget) = &self.budget {
            for (field, data) in BUDGET_FIELDS.iter().zip(budget.fields()) {
                field.describe(ds.add_var(field.name, &[TIME], data.to_vec()));
            }
        }
        global_attrs(&mut ds, TITLE, meta);
        ds
    }

    /// Reads a series back from a dataset; errors name the missing or misshapen
    /// variable (and no file: see [`IoError::with_path`]).
    pub fn from_dataset(ds: &Dataset) -> Result<Self, IoError> {
        dim(ds, TIME)?;
        let field = |name: &str| field_over(ds, name, TIME).map(<[f64]>::to_vec);
        Ok(Self {
            time: field(TIME)?,
            mass: field("mass")?,
            momentum_x: field("momentum_x")?,
            momentum_y: field("momentum_y")?,
            angular_momentum: field("angular_momentum")?,
            dissipation_rate: field("dissipation_rate")?,
            budget: match ds.var("mass_injected") {
                None => None,
                Some(_) => Some(BudgetSeries {
                    injected: field("mass_injected")?,
                    accreted: field("mass_accreted")?,
                    lost: field("mass_lost")?,
                    accreted_angular_momentum: field("angular_momentum_accreted")?,
                    particles: field("particles")?,
                }),
            },
        })
    }

    /// Writes the series to `path` atomically (see [`write_dataset`]).
    pub fn write(
        &self,
        path: &Path,
        meta: &[(String, AttrValue)],
        format: Format,
    ) -> Result<(), IoError> {
        write_dataset(path, &self.to_dataset(meta), format)
    }

    /// Reads the series at `path`, in either format.
    pub fn read(path: &Path) -> Result<Self, IoError> {
        Self::from_dataset(&read_dataset(path)?).map_err(|e| e.with_path(path))
    }
}
