//! `roche run` for an SPH scene: the particle solver from scene to run directory
//! (`scene.toml`, particle snapshots, `series.nc`, `summary.json` with the conservation
//! and ring figures, PNGs).

use std::path::{Path, PathBuf};
use std::time::Instant;

use roche_diagnostics::conserved::{angular_momentum, linear_momentum, total_mass};
use roche_io::{
    AttrValue, BudgetSeries, Format, ParticleSnapshot, Series, Summary, snapshot_file_name,
};
use roche_potential::Binary;
use roche_scene::{Gravity, Scene};
use roche_sph::Simulation;

use crate::Failure;
use crate::disk_summary;
use crate::grid_plots::{self, BinaryProfiles, binary_plots};
use crate::plots;
use crate::ring_analysis::{self, RingAnalysis, RingSnapshot};
use crate::run_loop::{
    RunOutcome, SeriesFile, file_attributes, prepare_dir, run_figures, run_loop,
};
use crate::sph_disk::SphDiskMeasurement;
use crate::superhump_plots;

/// Runs a validated SPH scene into `dir` in the NetCDF `format`.
pub fn run_sph_scene(
    scene: &Scene,
    origin: &str,
    dir: &Path,
    progress: bool,
    format: Format,
) -> Result<RunOutcome, Failure> {
    let built = Instant::now();
    let mut sim = Simulation::new(scene).map_err(|e| Failure::User(format!("{origin}: {e}")))?;
    prepare_dir(dir)?;
    let io = |e: roche_io::IoError| Failure::User(e.to_string());
    roche_io::write_text_atomic(&dir.join("scene.toml"), &scene.to_toml()).map_err(io)?;

    let meta = file_attributes(scene, "sph");
    let n_snap = scene.run.snapshots;
    let boundaries = sim.boundaries();
    let open = boundaries.stream.is_some() || boundaries.source.is_some() || boundaries.sinks.any();
    let mut series = Series {
        budget: open.then(BudgetSeries::default),
        ..Series::default()
    };
    let mut impulses: Vec<[f64; 2]> = Vec::new();
    let mut ring_snaps = Vec::with_capacity(n_snap + 1);
    let p0 = sim.particles();
    let momentum_scale: f64 = (0..p0.len())
        .map(|i| p0.mass[i] * p0.vx[i].hypot(p0.vy[i]))
        .sum();
    let mut measurement = SphDiskMeasurement::new(scene);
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
            record(sim, series, &mut impulses);
            if let Some(m) = &mut measurement {
                m.sample(sim);
            }
        },
        &mut |sim, k| write_snapshot(sim, dir, k, &meta, format, &mut ring_snaps),
    )?;
    let measured = Instant::now();

    let mut summary = Summary::new();
    run_figures(
        &mut summary,
        scene,
        "sph",
        sim.steps(),
        wall,
        (started - built).as_secs_f64(),
    );
    summary.push("particles", sim.len() as i64, "1", "particle count");
    let levels = sim.level_histogram();
    let particle_steps = if levels.is_empty() {
        sim.len() as f64 * sim.steps() as f64
    } else {
        levels.iter().sum::<u64>() as f64
    };
    summary.push(
        "particle_steps_per_second",
        particle_steps / wall,
        "1/s",
        "particle updates per wall-clock second",
    );
    if !levels.is_empty() {
        let used = levels.iter().rposition(|&n| n > 0).map_or(0, |k| k + 1);
        summary.push(
            "level_histogram",
            levels[..used].iter().map(|&n| n as f64).collect::<Vec<_>>(),
            "1",
            "block time steps: particle-steps taken on level k (step = block / 2^k), k = 0, 1, ...",
        );
    }
    summary.push(
        "mean_neighbours",
        sim.mean_neighbours(),
        "1",
        "mean neighbours within the kernel support at the end (self excluded)",
    );
    if open || sim.physics().gravity.corotating() {
        budget_figures(&sim, &series, &mut summary);
    } else {
        conservation_figures(&series, &impulses, momentum_scale, &mut summary);
    }

    let smoothing = scene.sph.as_ref().map_or(0.0, |s| s.h);
    let ring = ring_analysis::analyse(
        scene,
        ring_analysis::RingProfiles::Particles {
            snaps: &ring_snaps,
            smoothing,
        },
    );
    if let Some(ring) = &ring {
        ring.push_figures(&mut summary);
    }
    let binary = measurement.as_mut().and_then(|m| m.finish(&sim));
    if let (Some(m), Some(b)) = (&measurement, &binary) {
        disk_summary::push_binary(&mut summary, b);
        m.push_noise_floors(&mut summary, b);
    }
    let superhump = measurement.as_ref().and_then(|m| m.superhump(&sim));
    if let Some(s) = &superhump {
        disk_summary::push_superhump(&mut summary, s);
    }
    let extremes = measurement
        .as_ref()
        .zip(superhump.as_ref())
        .and_then(|(m, s)| m.light_extremes(s));
    if let (Some(e), Some(m)) = (&extremes, &measurement) {
        disk_summary::push_light_extremes(&mut summary, e, m.mesh());
    }
    summary.push(
        "analysis_seconds",
        measured.elapsed().as_secs_f64(),
        "s",
        "wall-clock time of the measurement after the integration (the plots not included)",
    );
    roche_io::write_summary(&dir.join("summary.json"), &summary).map_err(io)?;
    if scene.output.plots {
        sph_figures(dir, scene, ring.as_ref(), &series, &ring_snaps).map_err(io)?;
        // The profiles as the summary records them, with the per-ring noise floor (as
        // `roche plot` reads them back).
        let profiles = disk_summary::binary_profiles(&summary, &series);
        if let (Some(m), Some(profiles)) = (&measurement, &profiles) {
            binary_figures(dir, scene, &sim, m, profiles).map_err(io)?;
        }
        if let Some(s) = &superhump {
            superhump_plots::superhump(
                &dir.join("superhump.png"),
                &format!("{}: superhump measurement", scene.name),
                s,
            )
            .map_err(io)?;
        }
        if let (Some(m), Some(e), Gravity::Binary { q, .. }) =
            (&measurement, &extremes, &scene.gravity)
            && let Ok(binary) = Binary::new(*q)
        {
            superhump_plots::light_extremes(
                &dir.join("superhump_maps.png"),
                &scene.name,
                &binary,
                m.mesh(),
                e,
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

/// Draws an SPH run's PNGs into `dir` from its data: `ring.png` (the ring measurement of a
/// ring scene), `conservation.png` (the time series) and `particles.png` (the first and last
/// of `snaps`, the snapshots in order). `roche run` hands it what it measured, `roche plot`
/// what it read back. Returns the files written.
pub(crate) fn sph_figures(
    dir: &Path,
    scene: &Scene,
    ring: Option<&RingAnalysis>,
    series: &Series,
    snaps: &[RingSnapshot],
) -> Result<Vec<PathBuf>, roche_io::IoError> {
    let mut written = Vec::new();
    if let Some(ring) = ring {
        let path = dir.join("ring.png");
        plots::ring_profiles(&path, scene, ring)?;
        written.push(path);
    }
    let path = dir.join("conservation.png");
    plots::conservation(&path, series)?;
    written.push(path);
    if !snaps.is_empty() {
        let path = dir.join("particles.png");
        plots::particles(&path, snaps)?;
        written.push(path);
    }
    Ok(written)
}

/// The PNGs of an SPH binary run, those of a grid binary run: `density.png` (the binned Σ of
/// the last state in the binary frame, with the Roche lobe, `r₃₁`, the truncation radius and
/// the particles), `alpha.png`, `modes.png` and `history.png`. Returns the files written.
fn binary_figures(
    dir: &Path,
    scene: &Scene,
    sim: &Simulation,
    measurement: &SphDiskMeasurement,
    profiles: &BinaryProfiles<'_>,
) -> Result<Vec<PathBuf>, roche_io::IoError> {
    let Gravity::Binary { q, .. } = &scene.gravity else {
        return Ok(Vec::new());
    };
    let Ok(binary) = Binary::new(*q) else {
        return Ok(Vec::new());
    };
    let p = sim.particles();
    let positions: Vec<(f64, f64)> = p.x.iter().copied().zip(p.y.iter().copied()).collect();
    let mesh = measurement.mesh();
    let path = dir.join("density.png");
    grid_plots::binary_density_map(
        &path,
        &format!(
            "{}, t = {:.2}: binned Sigma, {} particles",
            scene.name,
            sim.time(),
            p.len()
        ),
        &binary,
        (mesh.edges(), mesh.n_phi()),
        measurement.sigma(),
        &positions,
    )?;
    let mut written = vec![path];
    written.extend(binary_plots(dir, scene, profiles)?);
    Ok(written)
}

fn record(sim: &Simulation, series: &mut Series, impulses: &mut Vec<[f64; 2]>) {
    impulses.push(sim.external_impulse());
    let p = sim.particles();
    let [px, py] = linear_momentum(&p.mass, &p.vx, &p.vy);
    series.time.push(sim.time());
    series.mass.push(total_mass(&p.mass));
    series.momentum_x.push(px);
    series.momentum_y.push(py);
    series
        .angular_momentum
        .push(angular_momentum(&p.mass, &p.x, &p.y, &p.vx, &p.vy));
    series.dissipation_rate.push(sim.dissipation_rate());
    if let Some(budget) = &mut series.budget {
        let b = sim.mass_budget();
        budget.injected.push(b.injected);
        budget.accreted.push(b.accreted);
        budget.lost.push(b.lost);
        budget
            .accreted_angular_momentum
            .push(b.accreted_angular_momentum);
        budget.particles.push(p.len() as f64);
    }
}

/// The figures of a run in the binary frame or with a stream and sinks, where mass, momentum
/// and angular momentum are not conserved: the mass budget closed over every sample, the
/// budget's terms at the end, and the storage the particle count grew into.
fn budget_figures(sim: &Simulation, series: &Series, summary: &mut Summary) {
    let b = sim.mass_budget();
    let total = b.initial + b.injected;
    let residual = series.budget.as_ref().map_or(0.0, |budget| {
        (0..series.time.len())
            .map(|i| {
                (series.mass[i] + budget.accreted[i] + budget.lost[i]
                    - b.initial
                    - budget.injected[i])
                    .abs()
            })
            .fold(0.0, f64::max)
    });
    summary.push(
        "mass_budget_residual",
        residual / total,
        "1",
        "max |M + M_accreted + M_lost - M_initial - M_injected| / (M_initial + M_injected) over the samples",
    );
    for (name, value, what) in [
        ("mass_initial", b.initial, "mass of the initial particles"),
        ("mass_injected", b.injected, "mass injected through L1"),
        (
            "mass_accreted",
            b.accreted,
            "mass removed inside the accretion radius",
        ),
        (
            "mass_lost",
            b.lost,
            "mass removed outside the Roche lobe or the outer radius",
        ),
        (
            "angular_momentum_accreted",
            b.accreted_angular_momentum,
            "angular momentum about the primary of the accreted mass",
        ),
    ] {
        summary.push(name, value, "M", what);
    }
    summary.push(
        "particles_injected",
        b.injected_particles as i64,
        "1",
        "particles injected",
    );
    summary.push(
        "particle_capacity",
        sim.capacity() as i64,
        "1",
        "particles the storage holds without reallocating (grows by doubling)",
    );
}

fn write_snapshot(
    sim: &Simulation,
    dir: &Path,
    index: usize,
    meta: &[(String, AttrValue)],
    format: Format,
    ring_snaps: &mut Vec<RingSnapshot>,
) -> Result<(), Failure> {
    let (ax, ay) = by_id(sim);
    let p = sim.particles().in_id_order();
    let snap = ParticleSnapshot {
        time: sim.time(),
        x: p.x,
        y: p.y,
        vx: p.vx,
        vy: p.vy,
        mass: p.mass,
        h: p.h,
        density: p.density,
    };
    snap.write(&dir.join(snapshot_file_name(index)), meta, format)
        .map_err(|e| Failure::User(e.to_string()))?;
    ring_snaps.push(RingSnapshot {
        time: snap.time,
        x: snap.x,
        y: snap.y,
        vx: snap.vx,
        vy: snap.vy,
        mass: snap.mass,
        ax,
        ay,
    });
    Ok(())
}

/// The accelerations of the last force evaluation in particle-id order.
fn by_id(sim: &Simulation) -> (Vec<f64>, Vec<f64>) {
    let (ax, ay) = sim.accelerations();
    let id = &sim.particles().id;
    let (mut x, mut y) = (vec![0.0; ax.len()], vec![0.0; ay.len()]);
    for (i, &k) in id.iter().enumerate() {
        x[k as usize] = ax[i];
        y[k as usize] = ay[i];
    }
    (x, y)
}

/// Drift figures over every sample of the series.
fn conservation_figures(
    series: &Series,
    impulses: &[[f64; 2]],
    momentum_scale: f64,
    summary: &mut Summary,
) {
    let l0 = series.angular_momentum[0];
    let m0 = series.mass[0];
    let (p0x, p0y) = (series.momentum_x[0], series.momentum_y[0]);
    let max_over = |f: &dyn Fn(usize) -> f64| (0..series.time.len()).map(f).fold(0.0, f64::max);
    summary.push(
        "angular_momentum_rel_drift",
        max_over(&|i| ((series.angular_momentum[i] - l0) / l0).abs()),
        "1",
        "max |L(t) - L(0)| / |L(0)| over the run",
    );
    summary.push(
        "linear_momentum_drift",
        max_over(&|i| {
            let [jx, jy] = impulses[i];
            (series.momentum_x[i] - p0x - jx).hypot(series.momentum_y[i] - p0y - jy)
                / momentum_scale
        }),
        "1",
        "max |P(t) - P(0) - integral of F_ext dt| / sum m|v| over the run: the pair forces' share",
    );
    summary.push(
        "mass_rel_drift",
        max_over(&|i| ((series.mass[i] - m0) / m0).abs()),
        "1",
        "max |M(t) - M(0)| / M(0) over the run",
    );
}
