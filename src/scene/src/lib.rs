//! The scene: one TOML description of a disk simulation that both solvers read.
//!
//! A scene names the gravity, the initial disk, the equation of state, the viscosity, the
//! solver and its resolution, how long to run and where to write. Every key has a documented
//! meaning and range (see `README.md` for the full table); unknown keys are rejected
//! (`deny_unknown_fields`), and [`Scene::validate`] checks every range before any work starts,
//! so a typo or an out-of-range value is a clear error that names the file, the key, the
//! value and the valid range.
//!
//! ```
//! let text = r#"
//! name = "demo"
//! [gravity]
//! kind = "point-mass"
//! [disk]
//! profile = "gaussian-ring"
//! sigma0 = 1.0
//! r0 = 0.85
//! width = 0.025
//! [eos]
//! sound_speed = 0.2
//! pressure = false
//! [viscosity]
//! kind = "sph-linear"
//! zeta = 1.0
//! [sph]
//! particles = 1000
//! rings = 5
//! h = 0.01
//! [run]
//! t_end = 1.0
//! snapshots = 2
//! "#;
//! let scene = roche_scene::Scene::parse(text, "demo.toml", &[]).unwrap();
//! assert_eq!(scene.sph.as_ref().unwrap().particles, 1000);
//! ```

mod error;
mod grid;
mod overrides;
mod profile;
mod schema;
mod solver;
mod validate;

pub use error::{SceneError, SceneProblem};
pub use grid::{
    Boundary, CourantRule, DampingConfig, GridConfig, Integrator, Limiter, MeshConfig,
    Reconstruction, Riemann, Spacing,
};
pub use profile::{SteadyAccretionState, eccentric_orbit_velocity, viscous_drift};
pub use schema::{
    Diagnostics, Disk, Drift, Eos, EosKind, Gravity, Kernel, NetcdfFormat, Output, Run, Scene,
    ShockCapturing, Smoothing, SphConfig, Stream, Timestepping, Viscosity,
};
pub use solver::Solver;
pub use validate::SPH_LINEAR_BULK;
