//! `roche plot RUN`: redraws a run directory's PNGs from its files, with no simulation.
//!
//! Reads `scene.toml` (the resolved scene), the `snap-NNNN.nc` snapshots, `series.nc` (SPH)
//! and `summary.json` (the α and mode profiles of a binary grid run, the superhump samples of
//! a binary run of either solver), and draws the same
//! figures a fresh run draws, through the same functions ([`crate::sph_run::sph_figures`],
//! [`crate::grid_run::grid_figures`]). Only PNG files are written (atomically); nothing
//! else in the directory is touched. The figures are drawn whatever the scene's
//! `output.plots` says: asking for them is the point of the command.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use roche_io::{GridCoordinates, GridSnapshot, IoError, ParticleSnapshot, Series, read_summary};
use roche_potential::Binary;
use roche_scene::{Disk, Gravity, Scene};

use crate::Failure;
use crate::disk_summary::{binary_profiles, light_extremes_from_summary, superhump_from_summary};
use crate::grid_run::{
    GridPlotData, PlotMesh, azimuthal_average, grid_figures, ring_angular_momentum,
    shock_tube_exact,
};
use crate::ring_analysis::{self, RingAnalysis, RingProfiles, RingSnapshot};
use crate::sph_run::sph_figures;
use crate::superhump_plots;

/// `roche plot`: redraws the PNGs of the run directory `run` and prints the files written.
pub fn plot_command(run: &Path) -> Result<ExitCode, Failure> {
    let written = plot_run(run)?;
    if written.is_empty() {
        println!("{}: no figures to draw for this run", run.display());
    }
    for path in &written {
        println!("wrote {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// Redraws the PNGs of the run directory `dir`; returns the files written.
pub fn plot_run(dir: &Path) -> Result<Vec<PathBuf>, Failure> {
    if !dir.is_dir() {
        return Err(Failure::User(format!(
            "{}: no such run directory",
            dir.display()
        )));
    }
    let scene_path = dir.join("scene.toml");
    if !scene_path.is_file() {
        return Err(Failure::User(format!(
            "{}: no such file: {} does not look like a roche run directory",
            scene_path.display(),
            dir.display()
        )));
    }
    let scene = Scene::from_path(&scene_path, &[]).map_err(|e| Failure::User(e.to_string()))?;
    let snapshots = snapshot_paths(dir)?;
    if snapshots.is_empty() {
        return Err(Failure::User(format!(
            "{}: no snapshots (snap-NNNN.nc) to plot",
            dir.display()
        )));
    }
    if scene.grid.is_some() {
        plot_grid(dir, &scene, &snapshots)
    } else {
        plot_sph(dir, &scene, &snapshots)
    }
}

fn user(e: IoError) -> Failure {
    Failure::User(e.to_string())
}

/// The run's snapshot files in index order.
fn snapshot_paths(dir: &Path) -> Result<Vec<PathBuf>, Failure> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        Failure::User(format!(
            "{}: cannot read the run directory: {e}",
            dir.display()
        ))
    })?;
    let mut indexed: Vec<(usize, PathBuf)> = entries
        .flatten()
        .filter_map(|entry| {
            let name = entry.file_name();
            let index = name
                .to_str()?
                .strip_prefix("snap-")?
                .strip_suffix(".nc")?
                .parse::<usize>()
                .ok()?;
            Some((index, entry.path()))
        })
        .collect();
    indexed.sort();
    Ok(indexed.into_iter().map(|(_, path)| path).collect())
}

/// Whether the figures need every snapshot (the ring measurement) or only the ends.
fn needs_every_snapshot(scene: &Scene) -> bool {
    matches!(scene.disk, Disk::GaussianRing { .. })
}

fn plot_sph(dir: &Path, scene: &Scene, snapshots: &[PathBuf]) -> Result<Vec<PathBuf>, Failure> {
    let series_path = dir.join("series.nc");
    let series = Series::read(&series_path).map_err(user)?;
    if series.time.is_empty() {
        return Err(Failure::User(format!(
            "{}: the time series holds no samples",
            series_path.display()
        )));
    }
    let wanted: Vec<&PathBuf> = if needs_every_snapshot(scene) {
        snapshots.iter().collect()
    } else {
        let mut ends = vec![&snapshots[0]];
        ends.extend(snapshots.last().filter(|_| snapshots.len() > 1));
        ends
    };
    let snaps = particle_snapshots(&wanted)?;
    let ring = particle_ring(scene, &snaps);
    let mut written = sph_figures(dir, scene, ring.as_ref(), &series, &snaps).map_err(user)?;
    written.extend(superhump_figures(dir, scene)?);
    Ok(written)
}

/// A binary run's superhump PNGs (either solver's), from its samples in `summary.json`
/// measured again: `superhump.png`, and `superhump_maps.png` where the summary holds the maps.
fn superhump_figures(dir: &Path, scene: &Scene) -> Result<Vec<PathBuf>, Failure> {
    let mut written = Vec::new();
    let summary_path = dir.join("summary.json");
    if summary_path.is_file() {
        let summary = read_summary(&summary_path).map_err(user)?;
        if let Some(s) = superhump_from_summary(&summary) {
            let path = dir.join("superhump.png");
            superhump_plots::superhump(
                &path,
                &format!("{}: superhump measurement", scene.name),
                &s,
            )
            .map_err(user)?;
            written.push(path);
        }
        if let (Some((e, mesh)), Gravity::Binary { q, .. }) =
            (light_extremes_from_summary(&summary), &scene.gravity)
            && let Ok(binary) = Binary::new(*q)
        {
            let path = dir.join("superhump_maps.png");
            superhump_plots::light_extremes(&path, &scene.name, &binary, &mesh, &e)
                .map_err(user)?;
            written.push(path);
        }
    }
    Ok(written)
}

fn plot_grid(dir: &Path, scene: &Scene, snapshots: &[PathBuf]) -> Result<Vec<PathBuf>, Failure> {
    let last_path = &snapshots[snapshots.len() - 1];
    let last = GridSnapshot::read(last_path).map_err(user)?;
    let (mesh, polar) = match &last.coordinates {
        GridCoordinates::Polar { r_edges, phi, .. } => (
            PlotMesh::Polar {
                r_edges,
                n_phi: phi.len(),
            },
            true,
        ),
        GridCoordinates::Cartesian { x, y } => (
            PlotMesh::Cartesian {
                x,
                n_y: y.len().max(1),
            },
            false,
        ),
    };
    let exact = match &last.coordinates {
        GridCoordinates::Cartesian { x, y } => {
            shock_tube_exact(scene, x, y.len().max(1), last.time)
        }
        GridCoordinates::Polar { .. } => None,
    };

    let ring = if needs_every_snapshot(scene) {
        mesh_ring(scene, snapshots, &last)?
    } else {
        None
    };

    // A binary run's window-averaged profiles, from summary.json.
    let summary = if polar && matches!(scene.gravity, Gravity::Binary { .. }) {
        Some(read_summary(&dir.join("summary.json")).map_err(user)?)
    } else {
        None
    };
    let series = match &summary {
        Some(_) => Some(Series::read(&dir.join("series.nc")).map_err(user)?),
        None => None,
    };
    let binary = match (&summary, &series) {
        (Some(summary), Some(series)) => {
            let profiles = binary_profiles(summary, series);
            if profiles.is_none() {
                eprintln!(
                    "note: {} holds no window-averaged profiles (profile_radius, \
                     alpha_*_profile, mode_amplitude_m*_profile, annulus, \
                     averaging_window, resonance_radius_31): alpha.png, modes.png and \
                     history.png are not drawn",
                    dir.join("summary.json").display()
                );
            }
            profiles
        }
        _ => None,
    };

    let mut written = grid_figures(
        dir,
        scene,
        &GridPlotData {
            time: last.time,
            mesh,
            density: &last.density,
            velocity1: &last.velocity1,
            pressure: &last.pressure,
            exact: exact.as_ref(),
            ring: ring.as_ref(),
            binary,
        },
    )
    .map_err(user)?;
    written.extend(superhump_figures(dir, scene)?);
    Ok(written)
}

/// The particle fields of the ring measurement, from SPH snapshots.
fn particle_snapshots(paths: &[&PathBuf]) -> Result<Vec<RingSnapshot>, Failure> {
    let mut snaps = Vec::with_capacity(paths.len());
    for path in paths {
        let s = ParticleSnapshot::read(path).map_err(user)?;
        snaps.push(RingSnapshot {
            time: s.time,
            x: s.x,
            y: s.y,
            vx: s.vx,
            vy: s.vy,
            mass: s.mass,
            // Snapshots hold no forces: the pair-torque figures are the run's alone.
            ax: Vec::new(),
            ay: Vec::new(),
        });
    }
    Ok(snaps)
}

/// The ring measurement of particle snapshots, smoothed by the scene's h.
fn particle_ring(scene: &Scene, snaps: &[RingSnapshot]) -> Option<RingAnalysis> {
    let smoothing = scene.sph.as_ref().map_or(0.0, |s| s.h);
    ring_analysis::analyse(scene, RingProfiles::Particles { snaps, smoothing })
}

/// The ring measurement from every grid snapshot's azimuthally averaged Σ (`last` is the
/// last of `snapshots`, already read); `None` on a Cartesian mesh.
fn mesh_ring(
    scene: &Scene,
    snapshots: &[PathBuf],
    last: &GridSnapshot,
) -> Result<Option<RingAnalysis>, Failure> {
    let GridCoordinates::Polar { r, r_edges, phi } = &last.coordinates else {
        return Ok(None);
    };
    let mut times = Vec::with_capacity(snapshots.len());
    let mut sigma = Vec::with_capacity(snapshots.len());
    let mut j = Vec::with_capacity(snapshots.len());
    for path in &snapshots[..snapshots.len() - 1] {
        let s = GridSnapshot::read(path).map_err(user)?;
        times.push(s.time);
        sigma.push(azimuthal_average(phi.len(), &s.density));
        j.push(ring_angular_momentum(r, &s.density, &s.velocity2));
    }
    times.push(last.time);
    sigma.push(azimuthal_average(phi.len(), &last.density));
    j.push(ring_angular_momentum(r, &last.density, &last.velocity2));
    Ok(ring_analysis::analyse(
        scene,
        RingProfiles::Mesh {
            times: &times,
            edges: r_edges,
            sigma: &sigma,
            specific_angular_momentum: &j,
        },
    ))
}
