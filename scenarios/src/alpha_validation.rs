//! The α estimators measured on simulations: each problem runs real grid scenes through
//! `roche run`'s own path (the run loop's samples, [`roche_diagnostics::DiskAlphaSampler`],
//! the window averages, `summary.json`) and compares the α they report with the α the run
//! was given. All α are Shakura–Sunyaev normalised (`roche_diagnostics::alpha`).
//!
//! - `alpha-disk`: `α_M` of the steady α-disk about a point mass (`alpha-disk.toml`), with
//!   two controls from the same start: the viscosity doubled (α_M must follow it) and none
//!   (α_M must not read α).
//! - `alpha-reynolds-planted`: `α_R` of a velocity correlation laid into a real run's
//!   initial state and evolved by the solver for a fifth of an epicycle.
//! - `alpha-binary-budget`: `α_J`, the viscous α and the angular-momentum budget of a viscous
//!   disk in a q = 0.5 binary (`alpha-binary.toml`) at two meshes, with an inviscid control.

use std::f64::consts::{PI, TAU};
use std::path::Path;

use roche_grid::Simulation;
use roche_io::{FigureValue, Format, GridCoordinates, GridSnapshot, Summary};
use roche_scene::Scene;

use crate::Failure;
use crate::run::run_scene;

/// The steady α-disk about a point mass.
pub(crate) const ALPHA_DISK_SCENE: &str = include_str!("../alpha-disk.toml");
/// The viscous disk in a q = 0.5 binary.
pub(crate) const ALPHA_BINARY_SCENE: &str = include_str!("../alpha-binary.toml");

/// The viscosity section of both scenes, and what replaces it in the inviscid controls.
const ALPHA_VISCOSITY: &str = "[viscosity]\nkind = \"alpha\"\nalpha = 0.1\n";
const NO_VISCOSITY: &str = "[viscosity]\nkind = \"none\"\n";
/// The α both scenes apply and start from.
const ALPHA: f64 = 0.1;

fn parse(text: &str, origin: &str, set: &[String]) -> Result<Scene, Failure> {
    Scene::parse(text, origin, set).map_err(|e| Failure::User(e.to_string()))
}

fn number(summary: &Summary, name: &str) -> f64 {
    match summary.get(name).map(|f| &f.value) {
        Some(FigureValue::Number(v)) => *v,
        _ => f64::NAN,
    }
}

fn numbers(summary: &Summary, name: &str) -> Vec<f64> {
    match summary.get(name).map(|f| &f.value) {
        Some(FigureValue::Numbers(v)) => v.clone(),
        _ => Vec::new(),
    }
}

/// The scene text with its α viscosity replaced by none.
fn inviscid(text: &str) -> Result<String, Failure> {
    if !text.contains(ALPHA_VISCOSITY) {
        return Err(Failure::Numerical(
            "the scene's [viscosity] section is not the alpha = 0.1 the control replaces".into(),
        ));
    }
    Ok(text.replace(ALPHA_VISCOSITY, NO_VISCOSITY))
}

/// `alpha-disk`: the steady α-disk of `alpha-disk.toml` (α = 0.1, H/r = 0.05, zero torque at
/// r_in = 1, fed at r = 4), run for one viscous time at r_in (t = 4000) and averaged over
/// its second half over r = 1.5–3; and two controls from the same start (`disk.alpha` = 0.1):
/// the viscosity doubled (`viscosity.alpha` = 0.2) and none.
///
/// Why it is steady there: the start is the analytic steady state, and the only part of it
/// that is not the grid's own steady state is the inner edge, where the thin-disk relation
/// fails within a few H (the inflow becomes transonic). That adjustment spreads outward by
/// viscous diffusion, `(ν t)^{1/2}` = 0.7–1.0 beyond r_in by t = 2000–4000: a run ten times
/// longer gives the same α_M over r = 1.5–3 to 1e-4. What remains is the edge's effective
/// zero-torque radius, 1.3% inside the mesh edge whose `r_in` α_M's factor
/// `1 − (r_in/r)^{1/2}` uses: α_M reads 1.6% low over the annulus, less further out. With the
/// viscosity doubled, `Σ` of the new steady state is the start's (the fixed outer edge holds
/// it, and `ν Σ ∝ Ṁ`), so only the inflow must double: it does within a few epicycles
/// wherever the torque acts, and α_M reads 2α. Without viscosity the start's inflow turns
/// into epicycles about circular orbits and α_M falls to ~0. `--quick` ends at t = 1000,
/// averaging over its second half.
pub fn alpha_disk_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem alpha-disk";
    let timing: Vec<String> = if quick {
        vec![
            "run.t_end=1000.0".into(),
            "diagnostics.average_from=500.0".into(),
        ]
    } else {
        Vec::new()
    };
    let no_viscosity = inviscid(ALPHA_DISK_SCENE)?;
    let variants: [(&str, &str, Vec<String>, f64); 3] = [
        ("alpha", ALPHA_DISK_SCENE, Vec::new(), ALPHA),
        (
            "x2",
            ALPHA_DISK_SCENE,
            vec![format!("viscosity.alpha={}", 2.0 * ALPHA)],
            2.0 * ALPHA,
        ),
        ("off", &no_viscosity, Vec::new(), 0.0),
    ];
    let mut out = Summary::new();
    for (label, text, mut set, applied) in variants {
        set.extend(timing.iter().cloned());
        set.push(format!("name=\"alpha-disk-{label}\""));
        let scene = parse(text, origin, &set)?;
        let run = run_scene(&scene, origin, &dir.join(label), false)?.summary;
        let alpha_m = number(&run, "alpha_mass_flux");
        out.push(
            format!("{label}.alpha_mass_flux"),
            alpha_m,
            "1",
            format!(
                "alpha_M over the annulus [1.5, 3] in the window (viscosity alpha = {applied}, started steady for alpha = {ALPHA})"
            ),
        );
        out.push(
            format!("{label}.alpha_mass_flux_over_start"),
            alpha_m / ALPHA,
            "1",
            "alpha_M / the alpha the start is steady for (0.1)",
        );
        if applied > 0.0 {
            out.push(
                format!("{label}.alpha_mass_flux_ratio"),
                alpha_m / applied,
                "1",
                "alpha_M / the alpha the run applies",
            );
            out.push(
                format!("{label}.alpha_viscous_ratio"),
                number(&run, "alpha_viscous") / applied,
                "1",
                "alpha_nu = F_nu / (3 pi r^2 P), F_nu from the fields' shear with the scene's nu, / the applied alpha",
            );
            out.push(
                format!("{label}.angular_momentum_budget_closure"),
                number(&run, "angular_momentum_budget_closure"),
                "1",
                "mean |residual| / mean |Mdot l + C| of the angular-momentum budget over the annulus",
            );
        }
        if label == "alpha" {
            let radius = numbers(&run, "profile_radius");
            let profile = numbers(&run, "alpha_mass_flux_profile");
            let worst = radius
                .iter()
                .zip(&profile)
                .filter(|(r, _)| (1.5..=3.0).contains(*r))
                .map(|(_, a)| (a / ALPHA - 1.0).abs())
                .fold(0.0, f64::max);
            out.push(
                "alpha.alpha_mass_flux_worst_ring",
                worst,
                "1",
                "max over the annulus's rings of |alpha_M / alpha - 1|",
            );
            out.push(
                "alpha.alpha_reynolds",
                number(&run, "alpha_reynolds"),
                "1",
                "alpha_R of the axisymmetric disk (no Reynolds stress: round-off)",
            );
            out.push(
                "wall_seconds",
                number(&run, "wall_seconds"),
                "s",
                "wall-clock time of the alpha = 0.1 run",
            );
        }
    }
    Ok(out)
}

/// The disk of `alpha-reynolds-planted`: a Σ ∝ 1/r disk of H/r = 0.05 on circular orbits
/// about the primary of a q = 0.001 binary (so the mesh corotates and the inertial-frame
/// conversion is exercised, while the tide is negligible), inviscid, between walls.
const PLANTED_BASE: &str = r#"
name = "alpha-reynolds-planted"
[gravity]
kind = "binary"
q = 0.001
[disk]
profile = "power-law"
sigma0 = 1.0
r_in = 0.1
r_out = 0.4
index = 1.0
[eos]
kind = "locally-isothermal"
sound_speed = 0.05
sound_speed_index = -0.5
[viscosity]
kind = "none"
[grid]
riemann = "osher"
orbital_advection = true
[grid.mesh]
kind = "polar"
n_r = 64
n_phi = 32
r_in = 0.1
r_out = 0.4
spacing = "log"
inner = "reflecting"
outer = "reflecting"
[run]
t_end = 0.04
snapshots = 1
"#;

/// The amplitude `a` of the planted correlation: `δv_r = a c cos φ`, `δv_φ = (a/2) c cos(φ − ψ)`.
const PLANTED_AMPLITUDE: f64 = 0.3;
/// The annulus of the planted problem's figures.
const PLANTED_ANNULUS: [f64; 2] = [0.15, 0.3];

/// `alpha-reynolds-planted`: a Reynolds correlation laid into a real run's initial state,
/// then measured through the run's own output path.
///
/// The start is the disk of [`PLANTED_BASE`] (its own pressure-supported circular orbits)
/// with `δv_r = a c cos φ`, `δv_φ = (a/2) c cos(φ − ψ)`, `a` = 0.3, written as a snapshot
/// (inertial `v_φ`) and run from it with `disk.profile = "snapshot"` for t = 0.04 (a fifth of
/// an epicycle at r = 0.15, a sixteenth at 0.3), the averaging window the whole run. Linear
/// epicycles in a Keplerian disk (κ = Ω; pressure enters at O(h²) and the nonlinear terms of
/// a cos φ perturbation average out of W) turn `(δv_r, 2δv_φ)` at the rate κ, so with
/// `δv_r`'s amplitude twice `δv_φ`'s, `⟨δv_r δv_φ⟩ = (a² c²/4) cos ψ cos 2κt` and
/// `α_R(t) = (a²/6) cos ψ cos 2κt` (Shakura–Sunyaev normalised: `(2/3) W/P`). The window
/// average is `α_R0 sin(2κ t₁)/(2κ t₁)`, from 0.63 to 0.95 of α_R0 = a²/6 = 0.015 across the
/// annulus r = 0.15–0.3, with κ the initial `v_φ/r` of each ring.
///
/// What it tests: that a correlation in the fields comes out of a real run as
/// `(2/3) W/P̄` ring by ring — the snapshot start, the corotating-frame conversion to
/// inertial `v_φ`, the per-cell `c² = P/Σ`, the run loop's sampling and the trapezoidal
/// window average — and that the solver evolves it as linear epicycles do. What it does
/// not test: the generation of a Reynolds stress by waves, shocks or turbulence (the
/// correlation is laid in), or its long-time evolution (phase mixing and the mesh's damping
/// set in over many epicycles). The control lays the same amplitudes in quadrature
/// (`ψ = π/2`): `⟨δv_r δv_φ⟩ = 0` at all times, so a measurement of the fluctuations' size
/// rather than their correlation fails it. `--quick` is the same (0.5 s).
pub fn planted_reynolds_figures(_quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem alpha-reynolds-planted";
    let base = parse(PLANTED_BASE, origin, &[])?;
    let sim = Simulation::new(&base).map_err(|e| Failure::User(format!("{origin}: {e}")))?;
    let mesh = sim.mesh();
    let fields = sim.fields();
    let (n_r, n_phi) = (mesh.n1, mesh.n2);
    let radius: Vec<f64> = mesh.centre1[mesh.interior1()].to_vec();
    // Inertial v_φ of the unperturbed rings, and κ = Ω = v_φ/r of each.
    let inertial = crate::grid_disk::inertial_v_phi(mesh, &fields.velocity2);
    let kappa: Vec<f64> = (0..n_r).map(|i| inertial[i * n_phi] / radius[i]).collect();
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::User(format!("cannot create {}: {e}", dir.display())))?;
    let t1 = base.run.t_end;
    let alpha_r0 = PLANTED_AMPLITUDE * PLANTED_AMPLITUDE / 6.0;
    let mut out = Summary::new();
    for (label, psi) in [("in_phase", 0.0), ("quadrature", 0.5 * PI)] {
        let mut v_r = fields.velocity1.clone();
        let mut v_phi = inertial.clone();
        for (i, &r) in radius.iter().enumerate() {
            let c = base.eos.sound_speed_at(r);
            for k in 0..n_phi {
                let phi = mesh.centre2(mesh.g2 + k);
                let n = i * n_phi + k;
                v_r[n] += PLANTED_AMPLITUDE * c * phi.cos();
                v_phi[n] += 0.5 * PLANTED_AMPLITUDE * c * (phi - psi).cos();
            }
        }
        let snapshot = GridSnapshot {
            time: 0.0,
            coordinates: GridCoordinates::Polar {
                r: radius.clone(),
                r_edges: mesh.face1[mesh.g1..=mesh.g1 + n_r].to_vec(),
                phi: mesh.interior2().map(|j| mesh.centre2(j)).collect(),
            },
            density: fields.density.clone(),
            velocity1: v_r,
            velocity2: v_phi,
            pressure: fields.pressure.clone(),
        };
        let file = dir.join(format!("{label}-start.nc"));
        snapshot
            .write(&file, &[], Format::Classic64)
            .map_err(|e| Failure::User(e.to_string()))?;
        let disk = format!(
            "[disk]\nprofile = \"snapshot\"\nfile = {:?}\n",
            file.display().to_string()
        );
        let text = PLANTED_BASE.replace(
            "[disk]\nprofile = \"power-law\"\nsigma0 = 1.0\nr_in = 0.1\nr_out = 0.4\nindex = 1.0\n",
            &disk,
        );
        let scene = parse(
            &text,
            origin,
            &[
                format!("name=\"planted-{label}\""),
                "diagnostics.average_from=0.0".into(),
                format!(
                    "diagnostics.annulus=[{}, {}]",
                    PLANTED_ANNULUS[0], PLANTED_ANNULUS[1]
                ),
            ],
        )?;
        let run = run_scene(&scene, origin, &dir.join(label), false)?.summary;
        let r = numbers(&run, "profile_radius");
        let measured = numbers(&run, "alpha_reynolds_profile");
        let resolved = numbers(&run, "alpha_angular_momentum_profile");
        let (mut worst, mut largest, mut torque) = (0.0f64, 0.0f64, 0.0f64);
        for (i, &ri) in r.iter().enumerate() {
            if !(PLANTED_ANNULUS[0]..=PLANTED_ANNULUS[1]).contains(&ri) {
                continue;
            }
            let x = 2.0 * kappa[i] * t1;
            let expected = alpha_r0 * psi.cos() * x.sin() / x;
            worst = worst.max((measured[i] - expected).abs() / alpha_r0);
            largest = largest.max(measured[i].abs() / alpha_r0);
            torque = torque.max((resolved[i] - measured[i]).abs() / alpha_r0);
        }
        if label == "in_phase" {
            out.push(
                "in_phase.alpha_reynolds_error",
                worst,
                "1",
                "max over the annulus's rings of |alpha_R - (a^2/6) sin(2 kappa t1)/(2 kappa t1)| / (a^2/6): the planted correlation, evolved as linear epicycles, through the run's output",
            );
            out.push(
                "in_phase.alpha_reynolds",
                number(&run, "alpha_reynolds"),
                "1",
                "ring mean of alpha_R over the annulus (a^2/6 = 0.015 at t = 0)",
            );
            out.push(
                "in_phase.tidal_share",
                torque,
                "1",
                "max over the annulus of |alpha_J - alpha_R| / (a^2/6): the q = 0.001 tide's part",
            );
        } else {
            out.push(
                "quadrature.alpha_reynolds_largest",
                largest,
                "1",
                "max over the annulus's rings of |alpha_R| / (a^2/6) with the same amplitudes in quadrature (no correlation)",
            );
        }
    }
    out.push(
        "alpha_reynolds_planted",
        alpha_r0,
        "1",
        "the planted alpha_R at t = 0, a^2/6 (a = 0.3)",
    );
    out.push(
        "window_epicycles",
        t1 * kappa.iter().copied().fold(0.0, f64::max) / TAU,
        "1",
        "the run's length in epicycles at the inner edge",
    );
    Ok(out)
}

/// The annulus of `alpha-binary-budget` (`alpha-binary.toml`'s `diagnostics.annulus`).
const BUDGET_ANNULUS: [f64; 2] = [0.18, 0.27];

/// The meshes of `alpha-binary-budget`: (n_r, n_phi) at the same aspect, coarse and fine.
fn budget_meshes(quick: bool) -> [(usize, usize); 2] {
    if quick {
        [(12, 32), (24, 64)]
    } else {
        [(24, 64), (48, 128)]
    }
}

/// `alpha-binary-budget`: the viscous disk of `alpha-binary.toml` (α = 0.1, H/r = 0.1,
/// q = 0.5, r = 0.15–0.3 a, fed at the outer edge) at 24 × 64 and 48 × 128 (2.4 and 4.8
/// cells per scale height), over its second binary orbit, annulus r = 0.18–0.27 a; and the
/// same start without viscosity at 24 × 64 (the control).
///
/// Figures: `α_M`, `α_J` (the resolved transport: the tide's spiral and its Reynolds stress
/// against the tidal torque), `α_ν` (the explicit viscous stress of the fields' shear), the
/// budget's storage and residual as α, and its closure (mean |residual| / mean |Ṁ ℓ̄ + C|).
/// The residual is the grid's numerical transport plus the `O(Δr²)` error of `F_ν` from
/// cell-centre differences, so it must fall with the mesh; the same budget with the viscous
/// flux left out must not close (the estimator sees the viscosity, not only the inflow). The
/// inviscid control keeps `α_J` (the tide is there) but loses the inflow (`α_M ≈ 0`): the
/// target "resolved transport small against α_M" holds because the viscosity drives the
/// inflow. `--quick` runs 12 × 32 and 24 × 64 over one orbit, averaged over its second half.
pub fn binary_budget_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let origin = "validation problem alpha-binary-budget";
    let timing: Vec<String> = if quick {
        vec![
            "run.t_end=6.283".into(),
            "diagnostics.average_from=3.142".into(),
        ]
    } else {
        Vec::new()
    };
    let meshes = budget_meshes(quick);
    let mut out = Summary::new();
    let mut closures = [f64::NAN; 2];
    for (k, (label, (n_r, n_phi))) in ["coarse", "fine"].into_iter().zip(meshes).enumerate() {
        let mut set = timing.clone();
        set.extend([
            format!("name=\"alpha-binary-{label}\""),
            format!("grid.mesh.n_r={n_r}"),
            format!("grid.mesh.n_phi={n_phi}"),
        ]);
        let scene = parse(ALPHA_BINARY_SCENE, origin, &set)?;
        let run = run_scene(&scene, origin, &dir.join(label), false)?.summary;
        closures[k] = number(&run, "angular_momentum_budget_closure");
        push_budget(&mut out, label, &run, n_r, n_phi);
        if label == "fine" {
            // The same budget without the explicit viscous flux.
            let radius = numbers(&run, "profile_radius");
            let advective = numbers(&run, "alpha_budget_advective_profile");
            let residual = numbers(&run, "alpha_budget_residual_profile");
            let viscous = numbers(&run, "alpha_viscous_profile");
            let (mut left, mut shed) = (0.0, 0.0);
            for (i, r) in radius.iter().enumerate() {
                if (BUDGET_ANNULUS[0]..=BUDGET_ANNULUS[1]).contains(r) {
                    left += (residual[i] + viscous[i]).abs();
                    shed += advective[i].abs();
                }
            }
            out.push(
                "fine.closure_without_viscous",
                left / shed,
                "1",
                "the closure with the viscous flux left out of the budget (sum |residual + alpha_nu| / sum |alpha_budget_advective| over the annulus's rings): the control of the closure target",
            );
            let advective = number(&run, "alpha_budget_advective");
            out.push(
                "fine.budget_sum_check",
                (advective
                    - number(&run, "alpha_angular_momentum")
                    - number(&run, "alpha_viscous")
                    - number(&run, "alpha_budget_storage")
                    - number(&run, "alpha_budget_residual"))
                .abs()
                    / advective.abs(),
                "1",
                "|advective - alpha_J - alpha_nu - storage - residual| / |advective| of the ring means (round-off)",
            );
        }
    }
    out.push(
        "closure_fall",
        closures[0] / closures[1],
        "1",
        "coarse closure / fine closure (the mesh refined 2x in r and phi)",
    );
    let no_viscosity = inviscid(ALPHA_BINARY_SCENE)?;
    let (n_r, n_phi) = meshes[0];
    let mut set = timing;
    set.extend([
        "name=\"alpha-binary-inviscid\"".into(),
        format!("grid.mesh.n_r={n_r}"),
        format!("grid.mesh.n_phi={n_phi}"),
    ]);
    let scene = parse(&no_viscosity, origin, &set)?;
    let run = run_scene(&scene, origin, &dir.join("inviscid"), false)?.summary;
    let (alpha_m, alpha_j) = (
        number(&run, "alpha_mass_flux"),
        number(&run, "alpha_angular_momentum"),
    );
    out.push(
        "inviscid.alpha_mass_flux",
        alpha_m,
        "1",
        "alpha_M of the same start without viscosity, coarse mesh",
    );
    out.push(
        "inviscid.alpha_angular_momentum",
        alpha_j,
        "1",
        "alpha_J of the same start without viscosity, coarse mesh",
    );
    out.push(
        "inviscid.alpha_mass_flux_over_alpha",
        alpha_m / ALPHA,
        "1",
        "alpha_M without viscosity / the alpha of the viscous runs: the control of the fine run's alpha_J / alpha_M",
    );
    Ok(out)
}

/// One viscous run's budget figures, named `{label}.*`.
fn push_budget(out: &mut Summary, label: &str, run: &Summary, n_r: usize, n_phi: usize) {
    out.push(
        format!("{label}.cells"),
        vec![n_r as f64, n_phi as f64],
        "1",
        "n_r x n_phi",
    );
    for (name, what) in [
        ("alpha_mass_flux", "alpha_M"),
        ("alpha_angular_momentum", "alpha_J (resolved transport)"),
        ("alpha_viscous", "alpha_nu (explicit viscous stress)"),
        ("alpha_budget_advective", "(Mdot l + C) as an alpha"),
        (
            "alpha_budget_storage",
            "the angular momentum stored, as an alpha",
        ),
        ("alpha_budget_residual", "the residual, as an alpha"),
        (
            "angular_momentum_budget_closure",
            "mean |residual| / mean |Mdot l + C|",
        ),
        ("wall_seconds", "wall-clock seconds of the run"),
    ] {
        out.push(
            format!("{label}.{name}"),
            number(run, name),
            if name == "wall_seconds" { "s" } else { "1" },
            format!("{what}, ring mean over the annulus [0.18, 0.27]"),
        );
    }
    out.push(
        format!("{label}.resolved_over_mass_flux"),
        number(run, "alpha_angular_momentum") / number(run, "alpha_mass_flux"),
        "1",
        "alpha_J / alpha_M: the resolved share of the transport the inflow needs",
    );
    out.push(
        format!("{label}.alpha_viscous_ratio"),
        number(run, "alpha_viscous") / ALPHA,
        "1",
        "alpha_nu / the applied alpha",
    );
}
