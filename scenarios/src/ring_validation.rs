//! The ring validation problems that run more than one scene: does the fitted ν of a
//! spreading ring follow the viscosity the code applies, and do the contrasts drawn from ring
//! tests survive a control?
//!
//! - `ring-viscosity-response`, `ring-viscosity-resolution`: below.
//! - `ring-viscosity-monaghan`: the thin-disk SPH ring with Monaghan's (1992, ARA&A 30, 543)
//!   switch on (β = 2, and β = 0 to separate the switch from the quadratic term), beside the
//!   seed's linear term and no viscosity, each measured by the fit and by the torque in the
//!   particle pairs (roche-diagnostics `pair_torque`).
//! - `ring-viscosity-profile`: the thin-disk ring under a prescribed ν(R) = ν(r0) (R/r0)^n,
//!   Whitehurst's (1988, MNRAS 232, 35) n = −3/2 and the α-disk's n = 1/2 (SPH through
//!   `ζ_a = 8 ν(R_a)/(c h_a)`, grid through its stress), each fitted with the ring solution for
//!   that n (Lynden-Bell & Pringle 1974) at equal ν(r0) beside the constant-ν ring; the controls
//!   are the n = −3/2 ring measured against the constant-ν solution, and the constant ring's
//!   torque profile held against the n = −3/2 target.
//! - `ring-spreading-no-viscosity`, `ring-spreading-grid-no-viscosity`: the seed's ring
//!   (SPH, and the grid's twin) started from the same Lynden-Bell & Pringle drift with no
//!   viscosity at all: the controls of `ring-spreading`, `ring-spreading-grid` and
//!   `ring-spreading-grid-ns`.
//!
//! The ring is that of `ring-thin-disk.toml` (SPH) and `ring-thin-disk-grid.toml` (grid):
//! l = 0.1 at r0 = 0.85, l²/ν = 200 (the thin-disk regime), started on circular orbits, so
//! nothing in the start knows ν. Each solver runs it with its viscosity × {0.5, 1, 2} (SPH: ζ;
//! grid: ν), each to the same τ = 12 ν t / r0² (t_end ∝ 1/ν, so every run spreads alike), and
//! without viscosity (the control) for the ×1 run's time, measured against the ×1 ν. The
//! figures are the guiding-centre fits (the mass binned by j²/GM, see `ring_analysis`) with
//! their uncertainties, the Σ(r) fits beside them, and the exponent of ν_fit ∝ ν^p over the
//! three viscous runs.
//!
//! The resolution ladder runs the SPH ×1 ring with the particle spacing Δ = h/2, h/3, h/4 at
//! the same h (21,897, 48,867 and 86,519 particles; about 30, 75 and 130 neighbours): the
//! continuum limit of the pair sum at fixed kernel, in which ν = ζ c h / 8 (Murray 1996,
//! MNRAS 279, 402) is derived.

use std::path::Path;

use roche_io::{FigureValue, Summary};
use roche_scene::{Disk, Scene, Viscosity};

use crate::Failure;
use crate::run::run_scene;

/// The seed's ring scene (the `ring-spreading` problem and the response runs).
pub(crate) const RING_SCENE: &str = include_str!("../ring-spreading.toml");

/// The quick ring: the seed's resolution over half the time (t = 0.6, τ = 0.0025: the peak
/// falls from 1 to 0.6), 3 snapshots.
pub(crate) const RING_QUICK: &[&str] = &["run.t_end=0.6", "run.snapshots=3"];

/// The SPH thin-disk ring.
const SPH_SCENE: &str = include_str!("../ring-thin-disk.toml");
/// The grid thin-disk ring.
const GRID_SCENE: &str = include_str!("../ring-thin-disk-grid.toml");

/// The viscosity multipliers of the response.
const MULTIPLIERS: [f64; 3] = [0.5, 1.0, 2.0];

/// Which solver's ring, and how its viscosity is scaled.
#[derive(Clone, Copy)]
enum Solver {
    Sph,
    Grid,
}

impl Solver {
    fn label(self) -> &'static str {
        match self {
            Solver::Sph => "sph",
            Solver::Grid => "grid",
        }
    }

    fn scene(self) -> &'static str {
        match self {
            Solver::Sph => SPH_SCENE,
            Solver::Grid => GRID_SCENE,
        }
    }

    /// The override that scales the scene's viscosity by `m`.
    fn scaled(self, m: f64, nominal: f64) -> String {
        match self {
            Solver::Sph => format!("viscosity.zeta={m}"),
            Solver::Grid => format!("viscosity.nu={:e}", m * nominal),
        }
    }
}

/// The ×1 run's end time and snapshots: the scene's (t = 16, 8 snapshots), or half the time
/// with 4 snapshots for `--quick` (the variance still grows by a quarter).
fn duration(quick: bool) -> (f64, usize) {
    if quick { (8.0, 4) } else { (16.0, 8) }
}

fn parse(text: &str, origin: &str, set: &[String]) -> Result<Scene, Failure> {
    Scene::parse(text, origin, set).map_err(|e| Failure::User(e.to_string()))
}

fn number(summary: &Summary, name: &str) -> f64 {
    match summary.get(name).map(|f| &f.value) {
        Some(FigureValue::Number(v)) => *v,
        _ => f64::NAN,
    }
}

/// One ring run's fitted figures, named `{prefix}.*` in `out`.
fn push_run(out: &mut Summary, prefix: &str, run: &Summary) {
    if run.get("torque.nu_ratio").is_some() {
        out.push(
            format!("{prefix}.torque.nu_ratio"),
            number(run, "torque.nu_ratio"),
            "1",
            "the viscosity the pair forces apply, G / (3 pi Sigma R^2 Omega) over the ring's core, / the nominal nu, mean over the snapshots",
        );
        out.push(
            format!("{prefix}.torque.index"),
            number(run, "torque.index"),
            "1",
            "d ln nu_G / d ln R of that applied viscosity across the core, mean over the snapshots",
        );
    }
    out.push(
        format!("{prefix}.fit_residual_rms"),
        number(run, "guiding.fit_residual_rms"),
        "M L-2",
        "RMS residual of the guiding-centre fit over all bins and snapshots (the ring's peak is 1)",
    );
    for (name, what) in [
        (
            "guiding.nu_ratio",
            "nu fitted to the mass binned by guiding-centre radius, / the nominal nu",
        ),
        (
            "guiding.nu_ratio_uncertainty",
            "its standard error from the scatter of the snapshots",
        ),
        ("nu_ratio", "nu fitted to Sigma(r), / the nominal nu"),
        (
            "nu_ratio_uncertainty",
            "its standard error from the scatter of the snapshots",
        ),
    ] {
        let key = match name {
            "guiding.nu_ratio" => format!("{prefix}.nu_ratio"),
            "guiding.nu_ratio_uncertainty" => format!("{prefix}.nu_ratio_uncertainty"),
            other => format!("{prefix}.position.{other}"),
        };
        out.push(key, number(run, name), "1", what);
    }
}

/// The least-squares slope of `ln y` against `ln x`.
fn log_slope(x: &[f64], y: &[f64]) -> f64 {
    -crate::study::convergence_order(x, y)
}

/// `ring-viscosity-response`: both solvers, × {0.5, 1, 2} and off.
pub fn response_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem ring-viscosity-response";
    let (t1, snaps) = duration(quick);
    let mut out = Summary::new();
    for solver in [Solver::Sph, Solver::Grid] {
        let label = solver.label();
        let base = parse(solver.scene(), origin, &[])?;
        let nominal = base.nominal_viscosity().unwrap_or(f64::NAN);
        let mut fitted = Vec::new();
        for m in MULTIPLIERS {
            let set = vec![
                format!("name=\"{label}-x{m}\""),
                solver.scaled(m, nominal),
                format!("run.t_end={}", t1 / m),
                format!("run.snapshots={snaps}"),
            ];
            let scene = parse(solver.scene(), origin, &set)?;
            let run = run_scene(&scene, origin, &dir.join(format!("{label}-x{m}")), false)?;
            push_run(&mut out, &format!("{label}.x{m}"), &run.summary);
            fitted.push(number(&run.summary, "guiding.nu_measured"));
        }
        let applied: Vec<f64> = MULTIPLIERS.iter().map(|m| m * nominal).collect();
        out.push(
            format!("{label}.response_exponent"),
            log_slope(&applied, &fitted),
            "1",
            "p in nu_fit ∝ nu^p, least squares over the x0.5, x1, x2 runs (guiding-centre fits)",
        );
        // The control: the same ring and time as the ×1 run, no viscosity, measured against
        // the ×1 ν.
        let mut scene = parse(
            solver.scene(),
            origin,
            &[
                format!("name=\"{label}-off\""),
                format!("run.t_end={t1}"),
                format!("run.snapshots={snaps}"),
            ],
        )?;
        scene.viscosity = Viscosity::None {};
        scene.diagnostics.reference_viscosity = Some(nominal);
        let run = run_scene(&scene, origin, &dir.join(format!("{label}-off")), false)?;
        push_run(&mut out, &format!("{label}.off"), &run.summary);
    }
    Ok(out)
}

/// `ring-viscosity-resolution`: the SPH ×1 ring at Δ = h/2, h/3, h/4 (quick: h/2, h/3 over
/// half the time).
pub fn resolution_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem ring-viscosity-resolution";
    let (t1, snaps) = duration(quick);
    let ladder: &[usize] = if quick { &[2, 3] } else { &[2, 3, 4] };
    let base = parse(SPH_SCENE, origin, &[])?;
    let (
        Some(sph),
        roche_scene::Disk::GaussianRing {
            r0,
            width,
            truncate,
            ..
        },
    ) = (base.sph.as_ref(), &base.disk)
    else {
        return Err(Failure::User(format!(
            "{origin}: ring-thin-disk.toml is not an SPH ring"
        )));
    };
    let mut out = Summary::new();
    let (mut particles, mut ratio, mut error, mut position) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for &k in ladder {
        // Rings every Δ = h/k across r0 ± truncate·l, N_k ∝ r_k at the same spacing along
        // each ring: Σ_k 2π r_k / Δ = rings · 2π r0 / Δ (the radii are symmetric about r0).
        let spacing = sph.h / k as f64;
        let rings = (2.0 * truncate * width / spacing).round() as usize + 1;
        let n = (rings as f64 * std::f64::consts::TAU * r0 / spacing).round() as usize;
        let set = vec![
            format!("name=\"sph-spacing-h-over-{k}\""),
            format!("sph.rings={rings}"),
            format!("sph.particles={n}"),
            format!("run.t_end={t1}"),
            format!("run.snapshots={snaps}"),
        ];
        let scene = parse(SPH_SCENE, origin, &set)?;
        let run = run_scene(&scene, origin, &dir.join(format!("h-over-{k}")), false)?;
        particles.push(n as f64);
        ratio.push(number(&run.summary, "guiding.nu_ratio"));
        error.push(number(&run.summary, "guiding.nu_ratio_uncertainty"));
        position.push(number(&run.summary, "nu_ratio"));
        out.push(
            format!("spacing_h_over_{k}.nu_ratio"),
            number(&run.summary, "guiding.nu_ratio"),
            "1",
            format!("guiding-centre nu / (zeta c h / 8) at particle spacing h/{k}"),
        );
    }
    out.push("particles", particles, "1", "particle count of each run");
    out.push(
        "spacing_over_h",
        ladder.iter().map(|&k| 1.0 / k as f64).collect::<Vec<f64>>(),
        "1",
        "particle spacing / h of each run",
    );
    out.push(
        "nu_ratio",
        ratio.clone(),
        "1",
        "guiding-centre nu / (zeta c h / 8) of each run",
    );
    out.push(
        "nu_ratio_uncertainty",
        error,
        "1",
        "standard error of each from the scatter of its snapshots",
    );
    out.push(
        "position.nu_ratio",
        position,
        "1",
        "nu fitted to Sigma(r) / (zeta c h / 8) of each run",
    );
    out.push(
        "finest.nu_ratio",
        ratio.last().copied().unwrap_or(f64::NAN),
        "1",
        "the finest run's guiding-centre nu / (zeta c h / 8)",
    );
    Ok(out)
}

/// `ring-viscosity-monaghan`: the thin-disk SPH ring (ζ = 1) with the seed's linear term,
/// Monaghan's switch with β = 2 and with β = 0, and no viscosity.
pub fn monaghan_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem ring-viscosity-monaghan";
    let (t1, snaps) = duration(quick);
    let mut out = Summary::new();
    let timing = [format!("run.t_end={t1}"), format!("run.snapshots={snaps}")];
    let nominal = parse(SPH_SCENE, origin, &[])?
        .nominal_viscosity()
        .unwrap_or(f64::NAN);
    for (label, extra) in [
        ("linear", vec![]),
        (
            "monaghan",
            vec![
                "viscosity.kind=monaghan".to_string(),
                "viscosity.beta=2.0".to_string(),
            ],
        ),
        (
            "switch_only",
            vec![
                "viscosity.kind=monaghan".to_string(),
                "viscosity.beta=0.0".to_string(),
            ],
        ),
    ] {
        let mut set = vec![format!("name=\"{label}\"")];
        set.extend(timing.iter().cloned());
        set.extend(extra);
        let scene = parse(SPH_SCENE, origin, &set)?;
        let run = run_scene(&scene, origin, &dir.join(label), false)?;
        push_run(&mut out, label, &run.summary);
    }
    let mut set = vec!["name=\"off\"".to_string()];
    set.extend(timing.iter().cloned());
    let mut scene = parse(SPH_SCENE, origin, &set)?;
    scene.viscosity = Viscosity::None {};
    scene.diagnostics.reference_viscosity = Some(nominal);
    let run = run_scene(&scene, origin, &dir.join("off"), false)?;
    push_run(&mut out, "off", &run.summary);
    let ratio = |a: &str, b: &str| number(&out, a) / number(&out, b);
    let agreement = ratio("monaghan.torque.nu_ratio", "monaghan.nu_ratio");
    out.push(
        "monaghan.torque_over_fit",
        agreement,
        "1",
        "the pairs' torque viscosity over the fitted one, Monaghan's switch on: 1 if the ring spreads by a shear stress",
    );
    Ok(out)
}

/// `ν(r0)` of the thin-disk rings: the constant ν of both scenes (`ζ c h / 8` = 5e-5 for SPH).
const PROFILE_NU: f64 = 5e-5;

/// The indices n of `ring-viscosity-profile`: Whitehurst's and the α-disk's.
const PROFILE_INDICES: [(&str, f64); 2] = [("whitehurst", -1.5), ("alpha_like", 0.5)];

/// `ring-viscosity-profile`: both solvers' thin-disk ring under ν ∝ R^n, n = −3/2 and 1/2,
/// normalised to ν(r0) = 5e-5, beside the same ring with that constant ν, and the n = −3/2
/// ring measured against the constant-ν solution (the control).
pub fn profile_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem ring-viscosity-profile";
    let (t1, snaps) = duration(quick);
    let mut out = Summary::new();
    for solver in [Solver::Sph, Solver::Grid] {
        let label = solver.label();
        // SPH carries the linear term's bulk part (5/3); the grid's scene has none.
        let bulk = match solver {
            Solver::Sph => roche_scene::SPH_LINEAR_BULK,
            Solver::Grid => 0.0,
        };
        let r0 = 0.85;
        let mut cases: Vec<(String, String, Option<f64>)> = PROFILE_INDICES
            .iter()
            .map(|&(name, n)| {
                (
                    name.to_string(),
                    format!(
                        "viscosity={{kind=\"power-law\", nu0={PROFILE_NU:e}, index={n}, radius={r0}, bulk={bulk:?}}}"
                    ),
                    None,
                )
            })
            .collect();
        cases.push((
            "constant".into(),
            format!("viscosity={{kind=\"constant\", nu={PROFILE_NU:e}, bulk={bulk:?}}}"),
            None,
        ));
        cases.push((
            "whitehurst_as_constant".into(),
            cases[0].1.clone(),
            Some(0.0),
        ));
        for (name, viscosity, reference_index) in cases {
            let set = vec![
                format!("name=\"{label}-{name}\""),
                viscosity,
                format!("run.t_end={t1}"),
                format!("run.snapshots={snaps}"),
            ];
            let mut scene = parse(solver.scene(), origin, &set)?;
            scene.diagnostics.reference_index = reference_index;
            let run = run_scene(&scene, origin, &dir.join(format!("{label}-{name}")), false)?;
            push_run(&mut out, &format!("{label}.{name}"), &run.summary);
        }
        for (name, _) in PROFILE_INDICES {
            let over = number(&out, &format!("{label}.{name}.nu_ratio"))
                / number(&out, &format!("{label}.constant.nu_ratio"));
            out.push(
                format!("{label}.{name}.over_constant"),
                over,
                "1",
                "its fitted nu(r0) / the constant-nu ring's fitted nu (guiding-centre fits, same resolution)",
            );
        }
    }
    Ok(out)
}

/// `ring-spreading-no-viscosity`: the seed's ring (`ring-spreading.toml`) started from the
/// Lynden-Bell & Pringle drift of its nominal ν = ζ c h / 8, with no viscosity, measured
/// against that ν.
pub fn seed_control_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let set: Vec<String> = if quick {
        RING_QUICK.iter().map(|s| s.to_string()).collect()
    } else {
        Vec::new()
    };
    drift_only(RING_SCENE, "ring-spreading-no-viscosity", &set, dir)
}

/// `ring-spreading-grid-no-viscosity`: the same control for the grid's twin of the seed's
/// ring (`ring-spreading-grid.toml`).
pub fn grid_seed_control_figures(_quick: bool, dir: &Path) -> Result<Summary, Failure> {
    drift_only(
        crate::grid_validation::RING_GRID_SCENE,
        "ring-spreading-grid-no-viscosity",
        &[],
        dir,
    )
}

/// The ring of `text` started from the drift of its own nominal ν, with no viscosity,
/// measured against that ν, in `dir/run`.
fn drift_only(text: &str, name: &str, set: &[String], dir: &Path) -> Result<Summary, Failure> {
    let origin = format!("validation problem {name}");
    let mut scene = parse(text, &origin, set)?;
    let nominal = scene.nominal_viscosity();
    scene.name = name.into();
    scene.viscosity = Viscosity::None {};
    scene.diagnostics.reference_viscosity = nominal;
    if let Disk::GaussianRing {
        drift_viscosity, ..
    } = &mut scene.disk
    {
        *drift_viscosity = nominal;
    }
    let run = run_scene(&scene, &origin, &dir.join("run"), false)?;
    Ok(run.summary)
}
