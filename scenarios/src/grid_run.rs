//! `roche run` for a scene with `[grid]`: the grid solver from scene to run directory.
//!
//! Writes `scene.toml`, `snap-NNNN.nc` (primitive fields on the mesh), `series.nc` (mass,
//! momentum and angular momentum), `summary.json` and PNGs: a Σ map on the (x, y) plane for
//! polar meshes, numerical-vs-exact profiles for a shock tube, the ring profiles for a
//! viscous ring; for a binary, the Σ map in the corotating frame with the Roche lobe, and
//! the time-averaged α and mode profiles (`alpha.png`, `modes.png`); for a disk about a
//! point mass with `diagnostics.annulus`, the α figures and the angular-momentum budget.
//! Both are measured by `roche-diagnostics` from the grid's cells
//! ([`crate::grid_disk`]) and named for the summary by [`crate::disk_summary`]. The errors
//! against an exact solution
//! go into the summary: a shock tube's, and an acoustic mode's ([`crate::acoustic_analysis`]).

use std::path::{Path, PathBuf};
use std::time::Instant;

use roche_grid::acoustic_mode::AcousticMode;
use roche_grid::riemann::FaceState;
use roche_grid::riemann::exact::{rarefaction_fans_adiabatic, sample_adiabatic};
use roche_grid::{Fields, Geometry, Mesh, Simulation};
use roche_io::{
    AttrValue, Format, GridCoordinates, GridSnapshot, Series, Summary, snapshot_file_name,
};
use roche_potential::Binary;
use roche_scene::{Disk, Gravity, Scene};

use crate::Failure;
use crate::disk_summary;
use crate::grid_disk::{GridDiskFigures, GridDiskMeasurement, inertial_v_phi};
use crate::grid_plots::{self, BinaryProfiles, Panel, binary_plots};
use crate::plots;
use crate::ring_analysis::{self, RingAnalysis, RingProfiles};
use crate::run_loop::{
    RunOutcome, SeriesFile, file_attributes, prepare_dir, run_figures, run_loop,
};

/// Runs a validated grid scene into `dir`.
pub fn run_grid_scene(
    scene: &Scene,
    origin: &str,
    dir: &Path,
    progress: bool,
    format: Format,
) -> Result<RunOutcome, Failure> {
    let built = Instant::now();
    let (mut sim, snapshot_time) = crate::snapshot_start::grid_simulation(scene, origin)?;
    prepare_dir(dir)?;
    let io = |e: roche_io::IoError| Failure::User(e.to_string());
    roche_io::write_text_atomic(&dir.join("scene.toml"), &scene.to_toml()).map_err(io)?;
    let meta = file_attributes(scene, "grid");
    let mut series = Series::default();
    let mut initial: Option<Fields> = None;
    let mut last: Option<Fields> = None;
    let mut ring_profiles = Vec::new();
    let mut ring_angular_momenta = Vec::new();
    let mut times = Vec::new();
    let mut measurement = GridDiskMeasurement::new(scene, sim.mesh());
    let started = Instant::now();
    let wall = run_loop(
        &mut sim,
        scene,
        &SeriesFile {
            dir,
            meta: &meta,
            format,
        },
        progress,
        &mut series,
        &mut |sim, series| {
            record(sim, series);
            if let Some(m) = measurement.as_mut().filter(|m| m.takes(sim.time())) {
                m.sample(scene, sim.mesh(), sim.time(), &sim.fields());
            }
        },
        &mut |sim, k| {
            let fields = sim.fields();
            let mesh = sim.mesh();
            ring_profiles.push(azimuthal_average(mesh.n2, &fields.density));
            if mesh.geometry == Geometry::Polar {
                let radii = &mesh.centre1[mesh.interior1()];
                let inertial = inertial_v_phi(mesh, &fields.velocity2);
                ring_angular_momenta.push(ring_angular_momentum(radii, &fields.density, &inertial));
            }
            times.push(sim.time());
            write_snapshot(sim, &fields, dir, k, &meta, format)?;
            if k == 0 {
                initial = Some(fields.clone());
            }
            last = Some(fields);
            Ok(())
        },
    )?;
    let measured = Instant::now();
    let (Some(initial), Some(last)) = (initial, last) else {
        return Err(Failure::Numerical("the run wrote no snapshot".into()));
    };

    let mesh = sim.mesh();
    let mut summary = Summary::new();
    run_figures(
        &mut summary,
        scene,
        "grid",
        sim.steps(),
        wall,
        (started - built).as_secs_f64(),
    );
    summary.push(
        "riemann_solver",
        format!("{:?}", sim.scheme().riemann)
            .to_lowercase()
            .as_str(),
        "",
        "the numerical flux",
    );
    summary.push("cells", mesh.cells() as i64, "1", "interior cells");
    if let (Some(t), Disk::Snapshot { file }) = (snapshot_time, &scene.disk) {
        summary.push(
            "start_snapshot",
            file.as_str(),
            "",
            "the snapshot the run started from",
        );
        summary.push(
            "start_snapshot_time",
            t,
            "T",
            "that snapshot's time in the run that wrote it (this run's clock starts at 0)",
        );
    }
    summary.push(
        "cell_updates_per_second",
        mesh.cells() as f64 * sim.steps() as f64 / wall,
        "1/s",
        "interior cells times steps per wall-clock second (a step is both RK stages)",
    );
    summary.push(
        "density_floor_hits",
        sim.floor_count() as i64,
        "1",
        "cells raised to grid.density_floor, summed over stages",
    );
    summary.push(
        "first_order_corrections",
        sim.first_order_corrections() as i64,
        "1",
        "cells whose stage was redone with first-order HLLC fluxes on their faces after it left them with negative density, summed over stages",
    );
    summary.push(
        "rejected_steps",
        sim.rejected_steps() as i64,
        "1",
        "steps redone with half the step after a stage left a negative density that the first-order correction could not repair",
    );
    if sim.is_adiabatic() {
        summary.push(
            "pressure_floor_hits",
            sim.pressure_floor_count() as i64,
            "1",
            "cells raised to grid.pressure_floor, summed over stages",
        );
    }
    hit_locations(&sim, &mut summary);
    // A disk in a binary is never meant to stay in its initial state, and its edges let gas
    // in and out: neither the change from the initial state nor that of the totals is an
    // error there (the mass against time is in series.nc and history.png).
    if !matches!(scene.gravity, Gravity::Binary { .. }) {
        conservation_figures(&series, &initial, mesh, &mut summary);
        deviation_figures(mesh, &initial, &last, &mut summary);
    }

    let exact = shock_tube_exact(scene, &mesh.centre1[mesh.interior1()], mesh.n2, sim.time());
    if let Some(exact) = &exact {
        // ∫ |q − q_exact| dx along the tube, averaged over y on a 2-D mesh.
        let dx = mesh.width1(mesh.g1);
        let l1 = |num: &[f64], ex: &[f64]| -> f64 {
            num.iter().zip(ex).map(|(a, b)| (a - b).abs()).sum::<f64>() * dx / mesh.n2 as f64
        };
        summary.push(
            "l1_error",
            l1(&last.density, &exact.density),
            "M L-1",
            "integral of |rho - rho_exact| dx at t_end (exact: Toro's exact Riemann solution at cell centres)",
        );
        if let Some(fan) = fan_error(
            scene,
            &mesh.centre1[mesh.interior1()],
            &last,
            exact,
            sim.time(),
        ) {
            summary.push(
                "l1_error_rarefaction",
                fan * dx / mesh.n2 as f64,
                "M L-1",
                "integral of |rho - rho_exact| dx over the inner halves of the rarefaction fans at t_end (smooth flow)",
            );
        }
        summary.push(
            "l1_error_velocity",
            l1(&last.velocity1, &exact.velocity1),
            "L2 T-1",
            "integral of |u - u_exact| dx at t_end",
        );
        summary.push(
            "l1_error_pressure",
            l1(&last.pressure, &exact.pressure),
            "M L T-2",
            "integral of |P - P_exact| dx at t_end",
        );
    }
    if let Some(mode) = AcousticMode::for_scene(scene, mesh).map_err(Failure::User)? {
        crate::acoustic_analysis::push_figures(&mode, mesh, &last, sim.time(), &mut summary)
            .map_err(Failure::User)?;
    }
    let ring = match mesh.geometry {
        Geometry::Polar => {
            let edges = mesh.face1[mesh.g1..=mesh.g1 + mesh.n1].to_vec();
            ring_analysis::analyse(
                scene,
                RingProfiles::Mesh {
                    times: &times,
                    edges: &edges,
                    sigma: &ring_profiles,
                    specific_angular_momentum: &ring_angular_momenta,
                },
            )
        }
        Geometry::Cartesian => None,
    };
    if let Some(ring) = &ring {
        ring.push_figures(&mut summary);
    }
    let binary = match measurement
        .as_mut()
        .and_then(|m| m.finish(scene, mesh, &last))
    {
        Some(GridDiskFigures::Binary(b)) => {
            disk_summary::push_binary(&mut summary, &b);
            Some(*b)
        }
        Some(GridDiskFigures::PointMass(d)) => {
            disk_summary::push_point_mass(&mut summary, &d);
            None
        }
        None => None,
    };
    let superhump = measurement.as_ref().and_then(|m| m.superhump());
    if let Some(s) = &superhump {
        disk_summary::push_superhump(&mut summary, s);
    }
    summary.push(
        "analysis_seconds",
        measured.elapsed().as_secs_f64(),
        "s",
        "wall-clock time of the measurement after the integration (the plots not included)",
    );
    roche_io::write_summary(&dir.join("summary.json"), &summary).map_err(io)?;

    if scene.output.plots {
        let (n1, n2) = (mesh.n1, mesh.n2);
        let grid = match mesh.geometry {
            Geometry::Polar => PlotMesh::Polar {
                r_edges: &mesh.face1[mesh.g1..=mesh.g1 + n1],
                n_phi: n2,
            },
            Geometry::Cartesian => PlotMesh::Cartesian {
                x: &mesh.centre1[mesh.g1..mesh.g1 + n1],
                n_y: n2,
            },
        };
        grid_figures(
            dir,
            scene,
            &GridPlotData {
                time: sim.time(),
                mesh: grid,
                density: &last.density,
                velocity1: &last.velocity1,
                pressure: &last.pressure,
                exact: exact.as_ref(),
                ring: ring.as_ref(),
                binary: binary
                    .as_ref()
                    .map(|b| BinaryProfiles::from_figures(b, &series)),
            },
        )
        .map_err(io)?;
        if let Some(s) = &superhump {
            crate::superhump_plots::superhump(
                &dir.join("superhump.png"),
                &format!("{}: superhump measurement", scene.name),
                s,
            )
            .map_err(io)?;
        }
    }
    Ok(RunOutcome {
        dir: dir.to_path_buf(),
        summary,
        binary,
        superhump,
        ring,
    })
}

/// The mesh of a grid run's last state, as the plots need it.
pub(crate) enum PlotMesh<'a> {
    /// Polar: the n_r + 1 radial faces of the interior cells and the azimuthal cells.
    Polar { r_edges: &'a [f64], n_phi: usize },
    /// Cartesian: the cell centres along x and the cells along y (1 for a 1-D tube).
    Cartesian { x: &'a [f64], n_y: usize },
}

/// Everything the PNGs of a grid run are drawn from: the last state (row-major over the
/// mesh), its time, and what the run measured from it. `roche run` fills it from the live
/// simulation, `roche plot` from the run directory's files.
pub(crate) struct GridPlotData<'a> {
    /// Time of the last state.
    pub time: f64,
    /// The mesh.
    pub mesh: PlotMesh<'a>,
    /// Σ (or ρ) of the last state.
    pub density: &'a [f64],
    /// v_r (or v_x) of the last state.
    pub velocity1: &'a [f64],
    /// Pressure of the last state.
    pub pressure: &'a [f64],
    /// The exact solution of a shock tube at `time` ([`shock_tube_exact`]).
    pub exact: Option<&'a Fields>,
    /// The ring measurement of a ring scene.
    pub ring: Option<&'a RingAnalysis>,
    /// The window-averaged profiles of a binary scene.
    pub binary: Option<BinaryProfiles<'a>>,
}

/// Draws a grid run's PNGs into `dir`: `density.png` (polar meshes; with the Roche lobe and
/// the truncation circle in a binary), `alpha.png` and `modes.png` (binary), `ring.png`
/// (ring scene), `profiles.png` (1-D Cartesian, with the exact solution where known).
/// Returns the files written, in that order.
pub(crate) fn grid_figures(
    dir: &Path,
    scene: &Scene,
    data: &GridPlotData<'_>,
) -> Result<Vec<PathBuf>, roche_io::IoError> {
    let mut written = Vec::new();
    let title = format!("{} at t = {:.4}", scene.name, data.time);
    match data.mesh {
        PlotMesh::Polar { r_edges, n_phi } => {
            let path = dir.join("density.png");
            let binary = match &scene.gravity {
                Gravity::Binary { q, .. } => Binary::new(*q).ok(),
                _ => None,
            };
            match &binary {
                Some(binary) => grid_plots::binary_density_map(
                    &path,
                    &title,
                    binary,
                    (r_edges, n_phi),
                    data.density,
                    &[],
                )?,
                None => {
                    grid_plots::polar_density_map(&path, &title, r_edges, n_phi, data.density, &[])?
                }
            }
            written.push(path);
            if let Some(b) = &data.binary {
                written.extend(binary_plots(dir, scene, b)?);
            }
            if let Some(ring) = data.ring {
                let path = dir.join("ring.png");
                plots::ring_profiles(&path, scene, ring)?;
                written.push(path);
            }
        }
        PlotMesh::Cartesian { x, n_y: 1 } => {
            let pick = |f: fn(&Fields) -> &Vec<f64>| data.exact.map(|e| f(e).as_slice());
            let panels = [
                Panel {
                    label: "density",
                    numerical: data.density,
                    exact: pick(|f| &f.density),
                },
                Panel {
                    label: "velocity",
                    numerical: data.velocity1,
                    exact: pick(|f| &f.velocity1),
                },
                Panel {
                    label: "pressure",
                    numerical: data.pressure,
                    exact: pick(|f| &f.pressure),
                },
            ];
            let path = dir.join("profiles.png");
            grid_plots::profiles_1d(&path, &title, x, &panels)?;
            written.push(path);
        }
        PlotMesh::Cartesian { .. } => {}
    }
    Ok(written)
}

/// Where the floors and the first-order correction fired: for each that fired, the
/// direction-1 position (r or x) of the first and last rows with hits and the hit-weighted
/// median row.
fn hit_locations(sim: &Simulation, summary: &mut Summary) {
    let mesh = sim.mesh();
    let centres = &mesh.centre1[mesh.interior1()];
    let (density, pressure, corrections) = sim.hits_by_row();
    for (name, rows, what) in [
        ("density_floor_hit_radii", density, "density floor hits"),
        ("pressure_floor_hit_radii", pressure, "pressure floor hits"),
        (
            "first_order_correction_radii",
            corrections,
            "first-order corrections",
        ),
    ] {
        let total: u64 = rows.iter().sum();
        if total == 0 {
            continue;
        }
        let first = rows.iter().position(|&h| h > 0).unwrap_or(0);
        let last = rows.iter().rposition(|&h| h > 0).unwrap_or(0);
        let mut seen = 0;
        let median = rows
            .iter()
            .position(|&h| {
                seen += h;
                2 * seen >= total
            })
            .unwrap_or(last);
        summary.push(
            name,
            vec![centres[first], centres[median], centres[last]],
            "L",
            format!(
                "where the {what} fired: innermost, hit-weighted median and outermost row position"
            ),
        );
    }
}

/// The exact solution of a shock-tube scene at time `t`, at the cell centres `x` (each
/// repeated over the `n_y` cells across the tube, row-major as the fields are).
pub(crate) fn shock_tube_exact(scene: &Scene, x: &[f64], n_y: usize, t: f64) -> Option<Fields> {
    let Disk::ShockTube { left, right, x0 } = scene.disk else {
        return None;
    };
    let gamma = scene.eos.gamma?;
    let (l, r) = (tube_state(left), tube_state(right));
    let mut f = Fields {
        density: Vec::new(),
        velocity1: Vec::new(),
        velocity2: Vec::new(),
        pressure: Vec::new(),
    };
    for &xc in x {
        let w = sample_adiabatic(&l, &r, gamma, (xc - x0) / t);
        for _ in 0..n_y {
            f.density.push(w.density);
            f.velocity1.push(w.velocity_normal);
            f.velocity2.push(w.velocity_transverse);
            f.pressure.push(w.pressure);
        }
    }
    Some(f)
}

/// A shock tube's `[ρ, u, P]` as a Riemann state.
fn tube_state(s: [f64; 3]) -> FaceState {
    FaceState {
        density: s[0],
        velocity_normal: s[1],
        velocity_transverse: 0.0,
        pressure: s[2],
    }
}

/// `Σ |ρ − ρ_exact|` over the cells whose centre lies in the inner half of a rarefaction fan
/// of a shock-tube scene (the middle of `[head, tail]` in `x/t`), `None` without a fan.
fn fan_error(scene: &Scene, x: &[f64], last: &Fields, exact: &Fields, t: f64) -> Option<f64> {
    let Disk::ShockTube { left, right, x0 } = scene.disk else {
        return None;
    };
    let gamma = scene.eos.gamma?;
    let (l, r) = (tube_state(left), tube_state(right));
    let fans: Vec<(f64, f64)> = rarefaction_fans_adiabatic(&l, &r, gamma)
        .into_iter()
        .flatten()
        .map(|(head, tail)| {
            let (lo, hi) = (head.min(tail), head.max(tail));
            (lo + 0.25 * (hi - lo), hi - 0.25 * (hi - lo))
        })
        .collect();
    if fans.is_empty() {
        return None;
    }
    let n_y = last.density.len() / x.len();
    let mut sum = 0.0;
    for (k, &xc) in x.iter().enumerate() {
        let xi = (xc - x0) / t;
        if fans.iter().any(|&(lo, hi)| (lo..=hi).contains(&xi)) {
            for c in k * n_y..(k + 1) * n_y {
                sum += (last.density[c] - exact.density[c]).abs();
            }
        }
    }
    Some(sum)
}

/// Σ averaged over direction 2 (`n2` cells) at each row (the azimuthal average on a polar
/// mesh).
pub(crate) fn azimuthal_average(n2: usize, density: &[f64]) -> Vec<f64> {
    density
        .chunks(n2)
        .map(|row| row.iter().sum::<f64>() / n2 as f64)
        .collect()
}

/// Each ring's mass-weighted specific angular momentum `Σ_φ Σ r v_φ / Σ_φ Σ` (inertial
/// `v_phi`, rows of `density.len() / radii.len()` cells at the cell-centre `radii`).
pub(crate) fn ring_angular_momentum(radii: &[f64], density: &[f64], v_phi: &[f64]) -> Vec<f64> {
    let n2 = density.len() / radii.len().max(1);
    radii
        .iter()
        .zip(density.chunks(n2).zip(v_phi.chunks(n2)))
        .map(|(&r, (sigma, v))| {
            let mass: f64 = sigma.iter().sum();
            r * sigma.iter().zip(v).map(|(s, v)| s * v).sum::<f64>() / mass
        })
        .collect()
}

fn record(sim: &Simulation, series: &mut Series) {
    let mesh = sim.mesh();
    let totals = sim.totals();
    let (px, py, l) = match mesh.geometry {
        Geometry::Cartesian => {
            let f = sim.fields();
            let mut l = 0.0;
            for (k, i) in mesh.interior1().enumerate() {
                for (m, j) in mesh.interior2().enumerate() {
                    let (x, y) = mesh.cartesian_position(i, j);
                    let c = k * mesh.n2 + m;
                    l += mesh.volume[i] * f.density[c] * (x * f.velocity2[c] - y * f.velocity1[c]);
                }
            }
            (totals.momentum1, totals.momentum2, l)
        }
        Geometry::Polar => {
            let f = sim.fields();
            let (mut px, mut py) = (0.0, 0.0);
            for (k, i) in mesh.interior1().enumerate() {
                for (m, j) in mesh.interior2().enumerate() {
                    let (s, c) = mesh.centre2(j).sin_cos();
                    let n = k * mesh.n2 + m;
                    let dm = mesh.volume[i] * f.density[n];
                    px += dm * (f.velocity1[n] * c - f.velocity2[n] * s);
                    py += dm * (f.velocity1[n] * s + f.velocity2[n] * c);
                }
            }
            (px, py, totals.momentum2)
        }
    };
    series.time.push(sim.time());
    series.mass.push(totals.mass);
    series.momentum_x.push(px);
    series.momentum_y.push(py);
    series.angular_momentum.push(l);
    // The grid solver does not measure the dissipation rate yet.
    series.dissipation_rate.push(f64::NAN);
}

fn write_snapshot(
    sim: &Simulation,
    fields: &Fields,
    dir: &Path,
    index: usize,
    meta: &[(String, AttrValue)],
    format: Format,
) -> Result<(), Failure> {
    let mesh = sim.mesh();
    let coordinates = match mesh.geometry {
        Geometry::Polar => GridCoordinates::Polar {
            r: mesh.centre1[mesh.interior1()].to_vec(),
            r_edges: mesh.face1[mesh.g1..=mesh.g1 + mesh.n1].to_vec(),
            phi: mesh.interior2().map(|j| mesh.centre2(j)).collect(),
        },
        Geometry::Cartesian => GridCoordinates::Cartesian {
            x: mesh.centre1[mesh.interior1()].to_vec(),
            y: if mesh.n2 > 1 {
                mesh.interior2().map(|j| mesh.centre2(j)).collect()
            } else {
                Vec::new()
            },
        },
    };
    // The file's v_φ is inertial (its schema says so).
    let velocity2 = inertial_v_phi(mesh, &fields.velocity2);
    let snap = GridSnapshot {
        time: sim.time(),
        coordinates,
        density: fields.density.clone(),
        velocity1: fields.velocity1.clone(),
        velocity2,
        pressure: fields.pressure.clone(),
    };
    snap.write(&dir.join(snapshot_file_name(index)), meta, format)
        .map_err(|e| Failure::User(e.to_string()))
}

/// Drifts of the totals over the run. The angular momentum is normalised by
/// `∫ Σ r |v_φ| dA` at t = 0, so a flow with no net rotation reports a meaningful figure.
/// A NaN anywhere in the series makes the figure NaN.
fn conservation_figures(series: &Series, initial: &Fields, mesh: &Mesh, summary: &mut Summary) {
    let max_drift = |v: &[f64], scale: f64| {
        v.iter()
            .map(|x| ((x - v[0]) / scale).abs())
            .fold(0.0, |m: f64, d| {
                if d.is_nan() || m.is_nan() {
                    f64::NAN
                } else {
                    m.max(d)
                }
            })
    };
    summary.push(
        "mass_rel_drift",
        max_drift(&series.mass, series.mass[0]),
        "1",
        "max |M(t) - M(0)| / M(0) over the run (boundary fluxes included)",
    );
    if mesh.geometry == Geometry::Polar {
        let mut scale = 0.0;
        for (k, i) in mesh.interior1().enumerate() {
            for m in 0..mesh.n2 {
                let n = k * mesh.n2 + m;
                scale += mesh.volume[i]
                    * initial.density[n]
                    * mesh.centre1[i]
                    * initial.velocity2[n].abs();
            }
        }
        summary.push(
            "angular_momentum_rel_drift",
            max_drift(&series.angular_momentum, scale),
            "1",
            "max |L(t) - L(0)| / integral of Sigma r |v_phi| dA at t = 0 (boundary fluxes included)",
        );
    }
}

/// How far the state moved from the initial one: `l1_change` (density, mass-normalised) and
/// `max_deviation` (every primitive, each in its natural scale).
fn deviation_figures(mesh: &Mesh, initial: &Fields, last: &Fields, summary: &mut Summary) {
    let (mut change, mut mass, mut worst) = (0.0, 0.0, 0.0f64);
    for (k, i) in mesh.interior1().enumerate() {
        for m in 0..mesh.n2 {
            let n = k * mesh.n2 + m;
            let v = mesh.volume[i];
            change += (last.density[n] - initial.density[n]).abs() * v;
            mass += initial.density[n] * v;
            let speed = (initial.pressure[n] / initial.density[n]).sqrt();
            let deviations = [
                (last.density[n] / initial.density[n] - 1.0).abs(),
                (last.pressure[n] / initial.pressure[n] - 1.0).abs(),
                (last.velocity1[n] - initial.velocity1[n]).abs() / speed,
                (last.velocity2[n] - initial.velocity2[n]).abs() / speed,
            ];
            worst = deviations.iter().fold(worst, |a, &b| a.max(b));
        }
    }
    summary.push(
        "l1_change",
        change / mass,
        "1",
        "sum |Sigma(t_end) - Sigma(0)| dA / M(0): the error of a steady problem",
    );
    summary.push(
        "max_deviation",
        worst,
        "1",
        "max over cells of |rho/rho0 - 1|, |P/P0 - 1|, |v - v0| / (P0/rho0)^(1/2) at t_end",
    );
}
