//! Which solver runs a scene. A scene may hold both a `[grid]` and an `[sph]` table: the
//! physics (gravity, disk, eos, viscosity, stream, run, diagnostics) is shared and means the
//! same in both, and each table says how its solver realises it. A run takes one of them
//! ([`Scene::parse_for`](crate::Scene::parse_for)); `roche compare` takes both.

use std::fmt;
use std::str::FromStr;

/// One of the two solvers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Solver {
    /// The second-order Godunov code on a polar or Cartesian mesh (`[grid]`).
    Grid,
    /// Smoothed particle hydrodynamics (`[sph]`).
    Sph,
}

impl Solver {
    /// Both solvers, grid first.
    pub const ALL: [Solver; 2] = [Solver::Grid, Solver::Sph];

    /// The scene table that configures it, and its name on the command line: `grid`, `sph`.
    pub fn key(self) -> &'static str {
        match self {
            Solver::Grid => "grid",
            Solver::Sph => "sph",
        }
    }

    /// The other solver.
    pub fn other(self) -> Solver {
        match self {
            Solver::Grid => Solver::Sph,
            Solver::Sph => Solver::Grid,
        }
    }
}

impl fmt::Display for Solver {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

impl FromStr for Solver {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "grid" => Ok(Solver::Grid),
            "sph" => Ok(Solver::Sph),
            other => Err(format!("{other:?} is not a solver: \"grid\" or \"sph\"")),
        }
    }
}
