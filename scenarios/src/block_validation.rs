//! `block-timesteps`: do block (individual) time steps spread the thin-disk ring as global
//! steps do, and what do they cost in momentum?
//!
//! The ring of `ring-thin-disk.toml` (l = 0.1 at r0 = 0.85, 21,897 particles) spans
//! 0.65 < r < 1.05, so its force limit `dt ∝ (h / |g|)^{1/2} ∝ r` spreads it over two
//! levels. It runs with global steps, with block steps, and, as the control, with a
//! deliberately wrong block scheme: inactive neighbours enter the viscous term at their
//! mid-step momentum instead of the velocity predicted to the current time. In the shear of
//! a disk that error, `|a| dt / 2 ≈ Ω² r dt / 2`, is comparable with the pair's relative
//! velocity `Ω h`, so the viscous stress between the levels is wrong and the fitted ν moves.
//! The figures are the guiding-centre ν fits (`ring_analysis`) with their standard errors,
//! the block−global difference in units of their combined error, and the angular-momentum
//! drift of each scheme (round-off with global steps; per orbit at r0 with block steps).

use std::path::Path;

use roche_io::{FigureValue, Summary};
use roche_scene::Scene;
use roche_sph::Simulation;

use crate::Failure;
use crate::ring_analysis::{self, RingProfiles, RingSnapshot};
use crate::run::run_scene;

/// The thin-disk SPH ring.
const SCENE: &str = include_str!("../ring-thin-disk.toml");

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

/// The ring scene with `timestepping` over `t_end` with `snaps` snapshots.
fn scene(timestepping: &str, t_end: f64, snaps: usize) -> Result<Scene, Failure> {
    let set = [
        format!("name=\"ring-{timestepping}\""),
        format!("sph.timestepping={timestepping}"),
        format!("run.t_end={t_end}"),
        format!("run.snapshots={snaps}"),
    ];
    Scene::parse(SCENE, "validation problem block-timesteps", &set)
        .map_err(|e| Failure::User(e.to_string()))
}

/// `Σ m (x v_y − y v_x)`.
fn angular_momentum(p: &roche_sph::Particles) -> f64 {
    (0..p.len()).fold(0.0, |l, i| {
        l + p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i])
    })
}

/// The control run (no prediction of inactive neighbours): its guiding-centre ν ratio,
/// standard error and largest `|ΔL/L|` at the snapshots.
fn control(scene: &Scene) -> Result<(f64, f64, f64), Failure> {
    let fail = |e: String| Failure::User(format!("block-timesteps control: {e}"));
    let mut sim = Simulation::new(scene).map_err(|e| fail(e.to_string()))?;
    sim.disable_inactive_prediction();
    let n = scene.run.snapshots;
    let mut snaps = Vec::with_capacity(n + 1);
    let l0 = angular_momentum(sim.particles());
    let mut drift = 0.0f64;
    for k in 0..=n {
        let t = scene.run.t_end * k as f64 / n as f64;
        sim.run_until(t).map_err(|e| fail(e.to_string()))?;
        drift = drift.max(((angular_momentum(sim.particles()) - l0) / l0).abs());
        let p = sim.particles().in_id_order();
        snaps.push(RingSnapshot {
            time: sim.time(),
            x: p.x,
            y: p.y,
            vx: p.vx,
            vy: p.vy,
            mass: p.mass,
            ax: Vec::new(),
            ay: Vec::new(),
        });
    }
    let h = scene.sph.as_ref().map_or(0.0, |s| s.h);
    let ring = ring_analysis::analyse(
        scene,
        RingProfiles::Particles {
            snaps: &snaps,
            smoothing: h,
        },
    )
    .ok_or_else(|| fail("the ring analysis found no ring".into()))?;
    Ok((
        ring.guiding_nu_ratio(),
        ring.guiding.uncertainty / ring.nu_predicted,
        drift,
    ))
}

/// `block-timesteps`: the ring with global steps, block steps and the wrong block scheme.
pub fn figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem block-timesteps";
    let (t_end, snaps) = duration(quick);
    let mut out = Summary::new();
    let mut fits = Vec::new();
    for label in ["global", "block"] {
        let scene = scene(label, t_end, snaps)?;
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
    let (c, ec, drift) = control(&scene("block", t_end, snaps)?)?;
    out.push(
        "control.angular_momentum_drift_per_orbit",
        drift * std::f64::consts::TAU * 0.85f64.powf(1.5) / t_end,
        "1",
        "|Delta L / L| per orbit at r0, inactive neighbours not predicted",
    );
    out.push(
        "control.nu_ratio",
        c,
        "1",
        "guiding-centre nu / (zeta c h / 8), inactive neighbours not predicted",
    );
    out.push(
        "control.difference_in_sigma",
        (c - g).abs() / eg.hypot(ec),
        "1",
        "|nu_control - nu_global| / combined standard error",
    );
    Ok(out)
}
