//! Gravitational fields for roche's disks.
//!
//! # Units
//! Dimensionless, as in the seed paper (Murray 1996): for a single star `G M = 1`; for a
//! binary (its own issue) `G (M₁ + M₂) = 1`, separation `a = 1`, `Ω_orb = 1`, so that
//! `P_orb = 2π`. Lengths are in units of the chosen length scale and times in units of
//! `(L³ / G M)^{1/2}`.
//!
//! This crate is the foundation floor: it depends on nothing of ours, and both solvers and
//! the diagnostics read their gravity from here.

mod point_mass;

pub use point_mass::PointMass;
