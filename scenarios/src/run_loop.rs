//! The time loop every solver's run shares: snapshots at `k · t_end / N`, the time series
//! sampled at the end of the first step past each of ~[`SERIES_SAMPLES`] times, or
//! [`SERIES_SAMPLES_PER_ORBIT`] per orbit in a binary where that is more (so sampling never
//! shortens a step), and at every snapshot, the `run.max_steps` guard, the progress bar,
//! and, on a numerical failure, a series written up to the failure and the name of the last
//! good snapshot.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use roche_diagnostics::{BinaryDiskFigures, SuperhumpFigures};
use roche_io::{AttrValue, Format, Series, Summary, snapshot_file_name};
use roche_scene::{Gravity, Scene};

use crate::Failure;
use crate::ring_analysis::RingAnalysis;

/// What a finished run leaves behind.
pub struct RunOutcome {
    /// The run directory.
    pub dir: PathBuf,
    /// Every headline figure (also in `summary.json`).
    pub summary: Summary,
    /// The typed figures of a binary disk, where the run measured one (what sweeps and
    /// plots read; `summary` holds them as named for `summary.json`).
    pub binary: Option<BinaryDiskFigures>,
    /// The ring measurement of a ring test (what `roche compare` reads).
    pub ring: Option<RingAnalysis>,
    /// The superhump figures of a binary run (what sweeps read).
    pub superhump: Option<SuperhumpFigures>,
}

/// Samples of the time series per run, at least (rounded up to a multiple of the snapshots).
const SERIES_SAMPLES: usize = 200;

/// Samples of the time series per binary orbit (`P_orb = 2π`), at least: the superhump light
/// curve's sampling (Murray 1996 resolves the superhump with 20 or more per orbit).
const SERIES_SAMPLES_PER_ORBIT: f64 = 20.0;

/// What the loop needs from a solver.
pub(crate) trait Stepper {
    /// Simulation time.
    fn time(&self) -> f64;
    /// Steps taken.
    fn steps(&self) -> u64;
    /// One step of at most `t_stop − time`: the step taken, or what went wrong (where and
    /// when).
    fn step_towards(&mut self, t_stop: f64) -> Result<f64, String>;
}

/// Both solvers' simulations have the same `time`, `steps` and `step_towards`.
macro_rules! stepper {
    ($sim:ty) => {
        impl Stepper for $sim {
            fn time(&self) -> f64 {
                <$sim>::time(self)
            }
            fn steps(&self) -> u64 {
                <$sim>::steps(self)
            }
            fn step_towards(&mut self, t_stop: f64) -> Result<f64, String> {
                <$sim>::step_towards(self, t_stop)
                    .map(|r| r.dt)
                    .map_err(|e| e.to_string())
            }
        }
    };
}
stepper!(roche_sph::Simulation);
stepper!(roche_grid::Simulation);

/// Where the loop writes `series.nc`.
pub(crate) struct SeriesFile<'a> {
    /// The run directory.
    pub dir: &'a Path,
    /// Global attributes of the files.
    pub meta: &'a [(String, AttrValue)],
    /// NetCDF flavour.
    pub format: Format,
}

/// Runs `sim` to `scene.run.t_end`: `record` appends one sample to the series, `snapshot`
/// writes snapshot `k` (0 is the initial state). Returns the wall-clock seconds of the
/// integration.
pub(crate) fn run_loop<S: Stepper>(
    sim: &mut S,
    scene: &Scene,
    out: &SeriesFile<'_>,
    progress: bool,
    series: &mut Series,
    record: &mut dyn FnMut(&S, &mut Series),
    snapshot: &mut dyn FnMut(&S, usize) -> Result<(), Failure>,
) -> Result<f64, Failure> {
    let io = |e: roche_io::IoError| Failure::User(e.to_string());
    let n_snap = scene.run.snapshots;
    let t_end = scene.run.t_end;
    let orbits = match scene.gravity {
        Gravity::Binary { .. } => t_end / std::f64::consts::TAU,
        _ => 0.0,
    };
    let wanted = SERIES_SAMPLES.max((SERIES_SAMPLES_PER_ORBIT * orbits).ceil() as usize);
    let n_samples = wanted.div_ceil(n_snap) * n_snap;
    let series_path = out.dir.join("series.nc");
    record(sim, series);
    snapshot(sim, 0)?;

    let bar = progress_bar(progress, t_end);
    let mut log = progress
        .then(|| ProgressLog::start(out.dir, t_end))
        .flatten();
    let started = Instant::now();
    let mut last_draw = Instant::now();
    let mut next_sample = 1;
    for k in 1..=n_snap {
        let t = t_end * k as f64 / n_snap as f64;
        while sim.time() < t {
            let step = sim.step_towards(t).and_then(|dt| {
                if sim.steps() > scene.run.max_steps {
                    Err(format!(
                        "numerical failure at t = {:.6e} (step {}): run.max_steps = {} exceeded \
                         (dt = {dt:.3e})",
                        sim.time(),
                        sim.steps(),
                        scene.run.max_steps
                    ))
                } else {
                    Ok(dt)
                }
            });
            if let Err(e) = step {
                bar.abandon();
                series
                    .write(&series_path, out.meta, out.format)
                    .map_err(io)?;
                return Err(Failure::Numerical(format!(
                    "{e}; the last good snapshot is {}",
                    out.dir.join(snapshot_file_name(k - 1)).display()
                )));
            }
            let sample_time = t_end * next_sample as f64 / n_samples as f64;
            if sim.time() >= sample_time && sim.time() < t {
                record(sim, series);
                while t_end * next_sample as f64 / n_samples as f64 <= sim.time() {
                    next_sample += 1;
                }
            }
            if let (Some(log), Ok(dt)) = (&mut log, &step) {
                log.report(sim.time(), sim.steps(), *dt, started);
            }
            if last_draw.elapsed() > Duration::from_millis(200) {
                last_draw = Instant::now();
                let rate = sim.steps() as f64 / started.elapsed().as_secs_f64();
                bar.set_position((sim.time() / t_end * 1000.0) as u64);
                bar.set_message(format!(
                    "t = {:.3}/{t_end} · {} steps · {rate:.0} steps/s",
                    sim.time(),
                    sim.steps()
                ));
            }
        }
        record(sim, series);
        next_sample = k * n_samples / n_snap + 1;
        snapshot(sim, k)?;
        series
            .write(&series_path, out.meta, out.format)
            .map_err(io)?;
    }
    bar.finish_and_clear();
    Ok(started.elapsed().as_secs_f64())
}

/// Progress for a run nobody watches (standard error not a terminal, where the bar is
/// hidden: a log file, a batch job): the run directory at the start, then a line as the run
/// passes each tenth of its time (one for a step that passes several) with the time, step,
/// last step and the estimated time left.
struct ProgressLog {
    /// The run's end time.
    t_end: f64,
    /// The next tenth to report (1 … 10).
    next: u32,
}

impl ProgressLog {
    /// `None` when standard error is a terminal (the bar shows the progress there).
    fn start(dir: &Path, t_end: f64) -> Option<Self> {
        if std::io::stderr().is_terminal() {
            return None;
        }
        eprintln!("roche: running into {} to t = {t_end}", dir.display());
        Some(Self { t_end, next: 1 })
    }

    /// A line for every tenth of the run `time` has passed.
    fn report(&mut self, time: f64, steps: u64, dt: f64, started: Instant) {
        if self.next > 10 || time < self.t_end * f64::from(self.next) / 10.0 {
            return;
        }
        while self.next <= 10 && time >= self.t_end * f64::from(self.next) / 10.0 {
            self.next += 1;
        }
        let elapsed = started.elapsed().as_secs_f64();
        let left = elapsed * (self.t_end - time).max(0.0) / time.max(f64::MIN_POSITIVE);
        eprintln!(
            "roche: {:>3.0} % · t = {time:.6e} · step {steps} · dt = {dt:.3e} · {elapsed:.1} s \
             elapsed, about {left:.1} s left",
            100.0 * time / self.t_end
        );
    }
}

fn progress_bar(show: bool, t_end: f64) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(1000);
    bar.set_style(
        ProgressStyle::with_template("[{elapsed_precise}] {wide_bar} {msg} · ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(format!("t = 0/{t_end}"));
    bar
}

/// The global attributes of a run's NetCDF files: scene name, solver and description.
pub(crate) fn file_attributes(scene: &Scene, solver: &str) -> Vec<(String, AttrValue)> {
    vec![
        ("scene".into(), AttrValue::Text(scene.name.clone())),
        ("solver".into(), AttrValue::Text(solver.into())),
        (
            "description".into(),
            AttrValue::Text(scene.description.clone()),
        ),
    ]
}

/// The figures every run reports first: scene, solver, threads, steps and timings.
pub(crate) fn run_figures(
    summary: &mut Summary,
    scene: &Scene,
    solver: &str,
    steps: u64,
    wall: f64,
    setup: f64,
) {
    summary.push("scene", scene.name.as_str(), "", "scene name");
    summary.push("solver", solver, "", "the solver that ran");
    summary.push(
        "threads",
        rayon::current_num_threads() as i64,
        "1",
        "worker threads",
    );
    summary.push("steps", steps as i64, "1", "time steps taken");
    summary.push(
        "wall_seconds",
        wall,
        "s",
        "wall-clock time of the time integration",
    );
    summary.push(
        "setup_seconds",
        setup,
        "s",
        "wall-clock time of building the initial state",
    );
}

/// Creates the run directory and removes a previous run's files from it (only the kinds of
/// file a run writes, and the hidden temporary files an interrupted atomic write leaves,
/// `.<stem>.tmp-<pid>-<n>.<ext>`), so that every file present belongs to this run.
pub(crate) fn prepare_dir(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::User(format!(
            "cannot create the run directory {}: {e}",
            dir.display()
        ))
    })?;
    let entries = std::fs::read_dir(dir).map_err(|e| {
        Failure::User(format!(
            "cannot read the run directory {}: {e}",
            dir.display()
        ))
    })?;
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let ours = (name.starts_with("snap-") && name.ends_with(".nc"))
            || name.ends_with(".png")
            || ["series.nc", "summary.json", "scene.toml"].contains(&name.as_str())
            || (name.starts_with('.') && name.contains(".tmp-"));
        if ours {
            std::fs::remove_file(entry.path()).map_err(|e| {
                Failure::User(format!(
                    "cannot remove the old {}: {e}",
                    entry.path().display()
                ))
            })?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A killed run's hidden temporary files go with its other files; a file the run does not
    /// write stays.
    #[test]
    fn preparing_a_run_directory_clears_a_killed_runs_temporary_files() {
        let dir = tempfile::tempdir().unwrap();
        for name in [".snap-0003.tmp-4242-7.nc", "snap-0001.nc", "notes.txt"] {
            std::fs::write(dir.path().join(name), b"x").unwrap();
        }
        prepare_dir(dir.path()).unwrap();
        let left: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(left, vec!["notes.txt".to_owned()]);
    }
}
