//! `ring-spreading-compare`: the seed's viscous ring on both solvers through `roche compare`,
//! each against the analytic spreading (Lynden-Bell & Pringle 1974, MNRAS 168, 603) and the
//! two against each other, point by point (both profiles smoothed by the particles' h).
//!
//! The control raises ν by a fifth in the SPH run alone (`viscosity.nu = 3e-4`), the grid
//! run unchanged: the two solvers then solve problems 20 % apart, and their fitted ν and their
//! profiles must part by more than the agreement targets allow.

use std::path::Path;

use roche_io::Summary;
use roche_scene::{Scene, Solver};

use crate::Failure;
use crate::compare::{Comparison, both_scenes, compare_scenes};

/// The scene.
const SCENE: &str = include_str!("../ring-spreading-compare.toml");

/// The control's change to the SPH run: ν × 1.2.
const CONTROL_SPH: &str = "viscosity.nu=3e-4";

/// The `--quick` form: half the run (t ≤ 0.6, three snapshots after the first), as
/// `ring-spreading`'s.
const QUICK: [&str; 2] = ["run.t_end=0.6", "run.snapshots=3"];

/// Both solvers on the scene (`QUICK` on top for `--quick`), the SPH run with `sph_set` on
/// top of that.
fn compare(quick: bool, dir: &Path, sph_set: &[&str]) -> Result<Comparison, Failure> {
    let origin = "validation problem ring-spreading-compare";
    let [grid, sph] = both_scenes(origin, |solver| {
        let mut set: Vec<String> = Vec::new();
        if quick {
            set.extend(QUICK.map(str::to_owned));
        }
        if solver == Solver::Sph {
            set.extend(sph_set.iter().map(|s| s.to_string()));
        }
        Scene::parse_for(SCENE, origin, &set, Some(solver))
    })?;
    compare_scenes(grid, sph, origin, dir)
}

/// The figures of the comparison and of its control (at t_end = 1.2; `--quick`, 0.6).
pub fn ring_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let mut out = Summary::new();
    let c = compare(quick, &dir.join("compare"), &[])?;
    for (name, fit) in [
        ("nu_ratio", "fitted to Sigma(r)"),
        ("guiding.nu_ratio", "fitted to the guiding-centre profile"),
    ] {
        if let Some(f) = c.figure(name) {
            out.push(
                format!("grid.{name}"),
                f.grid,
                "1",
                format!("the grid's nu {fit}, over the scene's"),
            );
            out.push(
                format!("sph.{name}"),
                f.sph,
                "1",
                format!("the particles' nu {fit}, over the scene's"),
            );
        }
    }
    let ratio = |c: &Comparison| c.figure("nu_measured").map_or(f64::NAN, |f| f.sph / f.grid);
    out.push(
        "sph_nu_over_grid_nu",
        ratio(&c),
        "1",
        "the particles' fitted nu over the grid's (Sigma(r) fits)",
    );
    let last = |c: &Comparison, pick: fn(&crate::compare::RingAgreement) -> &[f64]| {
        c.ring
            .as_ref()
            .ok()
            .and_then(|r| pick(r).last().copied())
            .unwrap_or(f64::NAN)
    };
    out.push(
        "l1_between_solvers",
        last(&c, |r| &r.l1_between),
        "1",
        "L1 distance of the two solvers' Sigma(r) at t_end (both smoothed by h), over the ring's mass",
    );
    out.push(
        "grid.l1_analytic",
        last(&c, |r| &r.l1_grid_analytic),
        "1",
        "the grid's L1 distance from the analytic ring at t_end, measured alike",
    );
    out.push(
        "sph.l1_analytic",
        last(&c, |r| &r.l1_sph_analytic),
        "1",
        "the particles' L1 distance from the analytic ring at t_end",
    );
    let control = compare(quick, &dir.join("control"), &[CONTROL_SPH])?;
    out.push(
        "control.sph_nu_over_grid_nu",
        ratio(&control),
        "1",
        "the fitted nu's ratio with nu raised by a fifth in the SPH run alone",
    );
    out.push(
        "control.l1_between_solvers",
        last(&control, |r| &r.l1_between),
        "1",
        "the profiles' distance with nu raised by a fifth in the SPH run alone",
    );
    Ok(out)
}
