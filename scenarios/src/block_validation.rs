//! `block-timesteps`: do block (individual) time steps spread the thin-disk ring as global
//! steps do, and what do they cost in momentum?
//!
//! The ring of `ring-thin-disk.toml` (l = 0.1 at r0 = 0.85, 21,897 particles) spans
//! 0.65 < r < 1.05, so its force limit `dt ∝ (h / |g|)^{1/2} ∝ r` spreads it over two
//! levels. It runs with global steps and with block steps; the figures are the
//! guiding-centre ν fits (`ring_analysis`) with their standard errors, the block−global
//! difference in units of their combined error, and the angular-momentum drift of each
//! scheme (round-off with global steps; per orbit at r0 with block steps).
//!
//! The control is a block run with ζ (and so ν = ζ c h / 8) lowered by 2 %: the agreement
//! target must resolve a change in the viscous stress that small. Broken block schemes that
//! keep the pair sums symmetric (inactive neighbours seen where their steps began, or no
//! neighbour limiter) move the ring's ν by less than its error, because their errors
//! alternate in sign over each step; what they break is tested on a shock, `block-shock`.

use std::path::Path;

use roche_io::{FigureValue, Summary};
use roche_scene::Scene;

use crate::Failure;
use crate::run::run_scene;

/// The thin-disk SPH ring, its ζ and the control's factor on it.
const SCENE: &str = include_str!("../ring-thin-disk.toml");
const ZETA: f64 = 1.0;
const CONTROL_ZETA: f64 = 0.98;

/// End time and snapshots: t = 8 with 8 snapshots, or t = 2 with 4 for `--quick` (the
/// guiding-centre fit's error is then 0.15 % of ν).
fn duration(quick: bool) -> (f64, usize) {
    if quick { (2.0, 4) } else { (8.0, 8) }
}

fn number(summary: &Summary, name: &str) -> f64 {
    match summary.get(name).map(|f| &f.value) {
        Some(FigureValue::Number(v)) => *v,
        _ => f64::NAN,
    }
}

/// The ring scene with `timestepping` and ζ = `zeta` over `t_end` with `snaps` snapshots.
fn scene(timestepping: &str, t_end: f64, snaps: usize, zeta: f64) -> Result<Scene, Failure> {
    let set = [
        format!("name=\"ring-{timestepping}\""),
        format!("viscosity.zeta={zeta}"),
        format!("sph.timestepping={timestepping}"),
        format!("run.t_end={t_end}"),
        format!("run.snapshots={snaps}"),
    ];
    Scene::parse(SCENE, "validation problem block-timesteps", &set)
        .map_err(|e| Failure::User(e.to_string()))
}

/// `block-timesteps`: the ring with global steps, block steps and block steps at 0.98 ζ.
pub fn figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem block-timesteps";
    let (t_end, snaps) = duration(quick);
    let mut out = Summary::new();
    let mut fits = Vec::new();
    for label in ["global", "block"] {
        let scene = scene(label, t_end, snaps, ZETA)?;
        let run = run_scene(&scene, origin, &dir.join(label), false)?;
        let (nu, err) = (
            number(&run.summary, "guiding.nu_ratio"),
            number(&run.summary, "guiding.nu_ratio_uncertainty"),
        );
        fits.push((nu, err));
        out.push(
            format!("{label}.nu_ratio"),
            nu,
            "1",
            "guiding-centre nu / (zeta c h / 8)",
        );
        out.push(
            format!("{label}.nu_ratio_uncertainty"),
            err,
            "1",
            "its standard error from the scatter of the snapshots",
        );
        let drift = number(&run.summary, "angular_momentum_rel_drift");
        out.push(
            format!("{label}.angular_momentum_rel_drift"),
            drift,
            "1",
            "max |L(t) - L(0)| / |L(0)| over the run",
        );
        // Orbital period at r0 = 0.85 (G M = 1): 2 pi r0^{3/2}.
        let period = std::f64::consts::TAU * 0.85f64.powf(1.5);
        out.push(
            format!("{label}.angular_momentum_drift_per_orbit"),
            drift * period / t_end,
            "1",
            "|Delta L / L| per orbit at r0 (the run's maximum drift scaled to one orbit)",
        );
        out.push(
            format!("{label}.linear_momentum_drift"),
            number(&run.summary, "linear_momentum_drift"),
            "1",
            "max |P(t) - P(0) - integral of F_ext dt| / sum m|v|",
        );
        if let Some(FigureValue::Numbers(levels)) =
            run.summary.get("level_histogram").map(|f| &f.value)
        {
            out.push(
                "block.levels_used",
                levels.iter().filter(|&&n| n > 0.0).count() as f64,
                "1",
                "levels on which particle-steps were taken",
            );
        }
    }
    let ((g, eg), (b, eb)) = (fits[0], fits[1]);
    out.push(
        "block.difference_in_sigma",
        (b - g).abs() / eg.hypot(eb),
        "1",
        "|nu_block - nu_global| / combined standard error",
    );
    let control = scene("block", t_end, snaps, CONTROL_ZETA * ZETA)?;
    let run = run_scene(&control, origin, &dir.join("control"), false)?;
    // The run's ratios are to its own 0.98 ζ c h / 8: put them in units of the scene's ν.
    let (c, ec) = (
        CONTROL_ZETA * number(&run.summary, "guiding.nu_ratio"),
        CONTROL_ZETA * number(&run.summary, "guiding.nu_ratio_uncertainty"),
    );
    out.push(
        "control.nu_ratio",
        c,
        "1",
        "guiding-centre nu / (zeta c h / 8) of the scene's zeta, block steps at 0.98 zeta",
    );
    out.push(
        "control.difference_in_sigma",
        (c - g).abs() / eg.hypot(ec),
        "1",
        "|nu_control - nu_global| / combined standard error",
    );
    Ok(out)
}
