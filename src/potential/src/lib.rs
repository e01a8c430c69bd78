//! Gravitational fields for roche's disks.
//!
//! # Units
//! Dimensionless, as in the seed paper (Murray 1996): for a single star `G M = 1`; for a
//! binary `G (M₁ + M₂) = 1`, separation `a = 1`, `Ω_orb = 1`, so that `P_orb = 2π`, and
//! `q = M₂ / M₁` (donor / accretor). Lengths are in units of the chosen length scale and times
//! in units of `(L³ / G M)^{1/2}`. Radii about a star are distances from that star.
//!
//! # Contents (one file per idea)
//! - [`PointMass`]: a single star at the origin (the SPH solver's central mass).
//! - [`Binary`] (`binary.rs`): masses and positions, the Roche potential in the corotating
//!   frame about the centre of mass and about the primary (with the indirect term), their
//!   accelerations, Coriolis, Jacobi constant.
//! - `lagrange.rs`: [`Binary::l1`], [`Binary::l2`], [`Binary::l3`] by bracketed Newton.
//! - `radii.rs`: Eggleton Roche lobes ([`eggleton_roche_lobe`]), the 3:1 resonance, tidal
//!   truncation (Paczyński 1977 and `0.9 R_L1`) and circularisation radii.
//! - `stream.rs`: the Lubow & Shu (1975) stream angle and direction at L1.
//! - `orbit.rs`: [`KeplerElements`] and [`eccentricity_vector`] from a state vector.
//! - `laplace.rs`: Laplace coefficients `b_s^{(j)}(α)`.
//! - `tidal.rs`: the secondary's tidal potential about the primary as a sum of azimuthal
//!   Fourier components, [`TidalField`] keeping only chosen `m`.
//! - `tidal_table.rs`: [`TidalTable`], a filtered tide tabulated in radius for fast,
//!   allocation-free evaluation at particle positions (exactly conservative).
//! - `precession.rs`: [`Binary::dynamical_precession_rate`], the pressure-free apsidal
//!   precession of Hirose & Osaki (1990) from the Laplace coefficients.
//!
//! This crate is the foundation floor: it depends on nothing of ours, and both solvers and
//! the diagnostics read their gravity from here.

mod binary;
mod lagrange;
pub mod laplace;
mod lobe;
mod orbit;
mod point_mass;
mod precession;
mod radii;
mod stream;
mod tidal;
mod tidal_table;

pub use binary::Binary;
pub use orbit::{KeplerElements, eccentricity_vector};
pub use point_mass::PointMass;
pub use radii::eggleton_roche_lobe;
pub use tidal::{TidalField, TidalModes, tidal_mode_amplitudes};
pub use tidal_table::TidalTable;
