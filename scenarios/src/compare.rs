//! `roche compare SCENE`: both solvers on one scene, measured by the same code, side by side.
//!
//! A scene that holds `[grid]` and `[sph]` is read as each solver's scene
//! ([`Scene::from_path_for`]); both are validated before either runs, and a key one solver
//! cannot honour is refused for that solver by name. The two runs share the current pool
//! (`rayon::join`: each takes the threads the other leaves idle) and go into `DIR/grid` and
//! `DIR/sph`, the directories `roche run --solver` writes. Each solver's results do not
//! depend on the thread count, so neither does the comparison. A failed run does not stop the
//! other; both failures are reported.
//!
//! The figures are compared by name: every scalar figure both summaries hold under one name,
//! which for the ring, binary-disk and superhump figures is each solver's measurement by the
//! same code in `roche-diagnostics`, with the difference SPH − grid and, where the figure has
//! a known answer, that answer. The run's bookkeeping (threads, steps, times) and the
//! conservation figures, which each solver normalises its own way, are left out
//! ([`NOT_COMPARED`]). A ring scene (a Gaussian ring about a point mass) also compares the two
//! Σ(r) profiles point by point: the mesh's cells smoothed by the particles' kernel width h
//! (`roche_diagnostics::smoothed_profile::smoothed_binned_density`) on the particles' radii,
//! where both estimate the same smoothed profile, and their L1 distance as a fraction of the
//! ring's mass. `compare.json` holds all of it; `compare_ring.png` draws the profiles.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use roche_diagnostics::profile::l1_error;
use roche_diagnostics::smoothed_profile::smoothed_binned_density;
use roche_io::FigureValue;
use roche_scene::{Scene, Solver};

use crate::Failure;
use crate::compare_plots::{GRID_COLOUR, SPH_COLOUR};
use crate::ring_analysis::RingAnalysis;
use crate::run::{RunOutcome, run_scene};

/// One solver's run in a comparison.
pub struct SolverRun {
    /// The solver.
    pub solver: Solver,
    /// Its run directory, summary and typed figures.
    pub outcome: RunOutcome,
}

/// Figures both summaries hold that are not compared: the run's bookkeeping, and the
/// conservation figures, which each solver normalises its own way (the grid's angular
/// momentum by `∫ Σ r |v_φ| dA`, the particles' by `|L(0)|`; mass through open edges).
pub const NOT_COMPARED: [&str; 8] = [
    "threads",
    "steps",
    "wall_seconds",
    "setup_seconds",
    "analysis_seconds",
    "mass_rel_drift",
    "angular_momentum_rel_drift",
    "linear_momentum_drift",
];

/// One figure both runs measured.
pub struct FigurePair {
    /// Its name in `summary.json`.
    pub name: String,
    /// Its units.
    pub units: String,
    /// What it is.
    pub description: String,
    /// The grid's value.
    pub grid: f64,
    /// The SPH value.
    pub sph: f64,
    /// The known answer, where there is one, and where it comes from.
    pub expected: Option<(f64, &'static str)>,
}

impl FigurePair {
    /// SPH − grid.
    pub fn difference(&self) -> f64 {
        self.sph - self.grid
    }
}

/// The two ring measurements and their point-by-point agreement.
pub struct RingAgreement {
    /// The particles' ring measurement.
    pub sph: RingAnalysis,
    /// The grid run's ν (its analytic ring's).
    pub grid_nu: f64,
    /// The smoothing width both profiles carry (the particles' h).
    pub width: f64,
    /// The grid's Σ(r) smoothed by `width` on the particles' radii, per snapshot.
    pub grid_smoothed: Vec<Vec<f64>>,
    /// `∫ |Σ_SPH − Σ_grid| 2π r dr / M₀` per snapshot (both smoothed by `width`), on the
    /// particles' radii; `M₀` the particles' smoothed profile's mass at the first snapshot.
    pub l1_between: Vec<f64>,
    /// The same distance of the grid's smoothed profile from the analytic ring with the grid
    /// run's ν, smoothed alike.
    pub l1_grid_analytic: Vec<f64>,
    /// The same distance of the particles' profile from the analytic ring with their ν.
    pub l1_sph_analytic: Vec<f64>,
}

/// Both runs of a scene and what they share.
pub struct Comparison {
    /// The scene's name.
    pub name: String,
    /// The comparison's directory.
    pub dir: PathBuf,
    /// The threads the two runs shared.
    pub threads: usize,
    /// The grid run.
    pub grid: SolverRun,
    /// The SPH run.
    pub sph: SolverRun,
    /// Every scalar figure both summaries hold, in the grid summary's order.
    pub figures: Vec<FigurePair>,
    /// A ring scene's profile agreement, or why there is none.
    pub ring: Result<RingAgreement, String>,
}

impl Comparison {
    /// The figure pair called `name`.
    pub fn figure(&self, name: &str) -> Option<&FigurePair> {
        self.figures.iter().find(|f| f.name == name)
    }
}

/// The known answer of a figure, where it has one whatever the scene.
fn known_answer(name: &str) -> Option<(f64, &'static str)> {
    match name {
        "nu_ratio" | "guiding.nu_ratio" => Some((
            1.0,
            "the analytic ring with the scene's nu (Lynden-Bell & Pringle 1974, MNRAS 168, 603)",
        )),
        _ => None,
    }
}

/// `roche compare`: runs both solvers on the scene at `path` into `out` (default: the
/// scene's output directory) and prints the figures side by side.
pub fn compare_command(
    path: &Path,
    set: &[String],
    out: Option<&Path>,
) -> Result<ExitCode, Failure> {
    let origin = path.display().to_string();
    let [grid, sph] = both_scenes(&origin, |solver| {
        Scene::from_path_for(path, set, Some(solver))
    })?;
    let dir = out.map_or_else(|| PathBuf::from(grid.output_dir()), Path::to_path_buf);
    let c = compare_scenes(grid, sph, &origin, &dir)?;
    print_comparison(&c);
    Ok(ExitCode::SUCCESS)
}

/// Each solver's scene from `load`, every problem of both reported together.
pub fn both_scenes(
    origin: &str,
    load: impl Fn(Solver) -> Result<Scene, roche_scene::SceneError>,
) -> Result<[Scene; 2], Failure> {
    match (load(Solver::Grid), load(Solver::Sph)) {
        (Ok(grid), Ok(sph)) => Ok([grid, sph]),
        (grid, sph) => {
            let problems: Vec<String> = [grid.err(), sph.err()]
                .into_iter()
                .flatten()
                .map(|e| e.to_string())
                .collect();
            Err(Failure::User(format!(
                "roche compare runs both solvers on {origin}:\n{}",
                problems.join("\n")
            )))
        }
    }
}

/// The files of a comparison directory a comparison writes (beside the runs' directories).
fn clear_comparison(dir: &Path) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| {
        Failure::User(format!(
            "{}: cannot create the comparison directory: {e}",
            dir.display()
        ))
    })?;
    for name in ["compare.json", "compare_ring.png", "compare_binary.png"] {
        let path = dir.join(name);
        if path.is_file() {
            std::fs::remove_file(&path).map_err(|e| {
                Failure::User(format!("cannot remove the old {}: {e}", path.display()))
            })?;
        }
    }
    Ok(())
}

/// Runs `grid` and `sph` into `dir/grid` and `dir/sph`, side by side in the current pool, and
/// compares them.
pub fn compare_scenes(
    grid: Scene,
    sph: Scene,
    origin: &str,
    dir: &Path,
) -> Result<Comparison, Failure> {
    clear_comparison(dir)?;
    let run = |scene: &Scene, solver: Solver| -> Result<RunOutcome, Failure> {
        let origin = format!("{origin} (--solver {solver})");
        let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run_scene(scene, &origin, &dir.join(solver.key()), false)
        }));
        match run {
            Ok(outcome) => outcome.map_err(|e| match e {
                Failure::User(m) => Failure::User(format!("the {solver} run: {m}")),
                Failure::Numerical(m) => Failure::Numerical(format!("the {solver} run: {m}")),
            }),
            Err(panic) => {
                let why = panic
                    .downcast_ref::<String>()
                    .map(String::as_str)
                    .or_else(|| panic.downcast_ref::<&str>().copied())
                    .unwrap_or("no message");
                Err(Failure::Numerical(format!(
                    "the {solver} run panicked: {why}"
                )))
            }
        }
    };
    let (grid_outcome, sph_outcome) =
        rayon::join(|| run(&grid, Solver::Grid), || run(&sph, Solver::Sph));
    let (grid_outcome, sph_outcome) = match (grid_outcome, sph_outcome) {
        (Ok(g), Ok(s)) => (g, s),
        (Err(e), Ok(_)) | (Ok(_), Err(e)) => return Err(e),
        (Err(g), Err(s)) => {
            let both = format!("{g}\n{s}");
            return Err(match (g, s) {
                (Failure::User(_), Failure::User(_)) => Failure::User(both),
                _ => Failure::Numerical(both),
            });
        }
    };
    let figures = paired_figures(&grid_outcome, &sph_outcome);
    let width = sph.sph.as_ref().map_or(0.0, |s| s.h);
    let ring = match (&grid_outcome.ring, &sph_outcome.ring) {
        (Some(g), Some(p)) => ring_agreement(g, p, width),
        _ => Err("not a ring test in both runs".to_owned()),
    };
    let comparison = Comparison {
        name: grid.name.clone(),
        dir: dir.to_path_buf(),
        threads: rayon::current_num_threads(),
        grid: SolverRun {
            solver: Solver::Grid,
            outcome: grid_outcome,
        },
        sph: SolverRun {
            solver: Solver::Sph,
            outcome: sph_outcome,
        },
        figures,
        ring,
    };
    write_comparison(&comparison)?;
    Ok(comparison)
}

/// Every scalar figure both summaries hold, in the grid summary's order.
fn paired_figures(grid: &RunOutcome, sph: &RunOutcome) -> Vec<FigurePair> {
    let scalar = |v: &FigureValue| match *v {
        FigureValue::Number(x) => Some(x),
        FigureValue::Integer(n) => Some(n as f64),
        _ => None,
    };
    grid.summary
        .entries
        .iter()
        .filter(|g| !NOT_COMPARED.contains(&g.name.as_str()))
        .filter_map(|g| {
            let s = sph.summary.get(&g.name)?;
            Some(FigurePair {
                name: g.name.clone(),
                units: g.units.clone(),
                description: if g.description == s.description {
                    g.description.clone()
                } else {
                    format!("grid: {}; SPH: {}", g.description, s.description)
                },
                grid: scalar(&g.value)?,
                sph: scalar(&s.value)?,
                expected: known_answer(&g.name),
            })
        })
        .collect()
}

/// The two ring measurements compared point by point on the particles' radii, or why they
/// cannot be (snapshots at different times, no smoothing width).
fn ring_agreement(
    grid: &RingAnalysis,
    sph: &RingAnalysis,
    width: f64,
) -> Result<RingAgreement, String> {
    let same_times = grid.times.len() == sph.times.len()
        && grid
            .times
            .iter()
            .zip(&sph.times)
            .all(|(a, b)| (a - b).abs() <= 1e-9 * a.abs().max(1.0));
    if !same_times {
        return Err(format!(
            "the runs' snapshots are at different times (grid {:?}, SPH {:?})",
            grid.times, sph.times
        ));
    }
    if width <= 0.0 {
        return Err(format!("the particles' smoothing width is {width}"));
    }
    let centres = sph.bins.centres();
    let edges = sph.bins.edges();
    let grid_smoothed: Vec<Vec<f64>> = grid
        .measured
        .iter()
        .map(|sigma| smoothed_binned_density(grid.bins.edges(), sigma, &centres, width))
        .collect();
    let area = |k: usize| std::f64::consts::PI * (edges[k + 1].powi(2) - edges[k].powi(2));
    let mass0: f64 = sph.measured[0]
        .iter()
        .enumerate()
        .map(|(k, s)| s * area(k))
        .sum();
    let analytic =
        |nu: f64, t: f64| -> Vec<f64> { centres.iter().map(|&r| sph.analytic(r, nu, t)).collect() };
    let l1_between = sph
        .measured
        .iter()
        .zip(&grid_smoothed)
        .map(|(p, g)| l1_error(edges, p, g, mass0))
        .collect();
    let l1_grid_analytic = sph
        .times
        .iter()
        .zip(&grid_smoothed)
        .map(|(&t, g)| l1_error(edges, g, &analytic(grid.nu_predicted, t), mass0))
        .collect();
    let l1_sph_analytic = sph
        .times
        .iter()
        .zip(&sph.measured)
        .map(|(&t, p)| l1_error(edges, p, &analytic(sph.nu_predicted, t), mass0))
        .collect();
    Ok(RingAgreement {
        sph: sph.clone(),
        grid_nu: grid.nu_predicted,
        width,
        grid_smoothed,
        l1_between,
        l1_grid_analytic,
        l1_sph_analytic,
    })
}

/// A number as JSON: `null` unless finite.
fn number(x: f64) -> serde_json::Value {
    if x.is_finite() {
        serde_json::json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// `compare.json` and the PNGs.
fn write_comparison<'a>(c: &'a Comparison) -> Result<(), Failure> {
    let run = |r: &SolverRun| {
        let value = |name: &str| {
            r.outcome
                .summary
                .get(name)
                .and_then(|f| match f.value {
                    FigureValue::Number(x) => Some(x),
                    FigureValue::Integer(n) => Some(n as f64),
                    _ => None,
                })
                .unwrap_or(f64::NAN)
        };
        serde_json::json!({
            "dir": r.outcome.dir.display().to_string(),
            "steps": number(value("steps")),
            "wall_seconds": number(value("wall_seconds")),
        })
    };
    let figures: Vec<serde_json::Value> = c
        .figures
        .iter()
        .map(|f| {
            let mut entry = serde_json::json!({
                "name": f.name,
                "units": f.units,
                "grid": number(f.grid),
                "sph": number(f.sph),
                "difference": number(f.difference()),
                "description": f.description,
            });
            if let Some((value, from)) = f.expected {
                entry["expected"] = number(value);
                entry["expected_from"] = serde_json::json!(from);
            }
            entry
        })
        .collect();
    let mut doc = serde_json::json!({
        "scene": c.name,
        "threads": c.threads,
        "not_compared": NOT_COMPARED,
        "grid": run(&c.grid),
        "sph": run(&c.sph),
        "figures": figures,
    });
    match &c.ring {
        Err(why) => doc["ring"] = serde_json::json!({ "none": why }),
        Ok(ring) => {
            let numbers = |v: &[f64]| v.iter().map(|&x| number(x)).collect::<Vec<_>>();
            doc["ring"] = serde_json::json!({
                "times": ring.sph.times,
                "smoothing_width": ring.width,
                "l1_between_solvers": numbers(&ring.l1_between),
                "l1_grid_analytic": numbers(&ring.l1_grid_analytic),
                "l1_sph_analytic": numbers(&ring.l1_sph_analytic),
                "about": "L1 distances as fractions of the ring's mass, every profile smoothed by \
                          the particles' h and taken on the particles' radii: between the two \
                          solvers' Sigma(r), and each solver's from the analytic ring with the \
                          scene's nu",
            });
            crate::compare_plots::ring(&c.dir.join("compare_ring.png"), &c.name, ring)
                .map_err(|e| Failure::User(e.to_string()))?;
        }
    }
    let (g, s) = (&c.grid.outcome, &c.sph.outcome);
    if g.binary.is_some() || g.superhump.is_some() || s.binary.is_some() || s.superhump.is_some() {
        // The series are the runs' files; a run that wrote none is drawn without its mass.
        let read = |o: &RunOutcome| roche_io::Series::read(&o.dir.join("series.nc")).ok();
        let (gs, ss) = (read(g), read(s));
        let run = |label, colour, o: &'a RunOutcome, series| crate::compare_plots::BinaryRun {
            label,
            colour,
            disk: o.binary.as_ref(),
            superhump: o.superhump.as_ref(),
            series,
        };
        crate::compare_plots::binary(
            &c.dir.join("compare_binary.png"),
            &c.name,
            &[
                run("grid", GRID_COLOUR, g, gs.as_ref()),
                run("SPH", SPH_COLOUR, s, ss.as_ref()),
            ],
        )
        .map_err(|e| Failure::User(e.to_string()))?;
    }
    let path = c.dir.join("compare.json");
    let mut text = serde_json::to_string_pretty(&doc)
        .map_err(|e| Failure::User(format!("{}: cannot encode: {e}", path.display())))?;
    text.push('\n');
    roche_io::write_text_atomic(&path, &text).map_err(|e| Failure::User(e.to_string()))
}

/// The comparison on the terminal: the runs, then every shared figure.
fn print_comparison(c: &Comparison) {
    println!(
        "comparison directory: {} ({} thread{} shared)",
        c.dir.display(),
        c.threads,
        if c.threads == 1 { "" } else { "s" }
    );
    for r in [&c.grid, &c.sph] {
        println!("  {:<4} {}", r.solver.key(), r.outcome.dir.display());
    }
    println!(
        "  {:<34} {:>13} {:>13} {:>13} {:>10}",
        "figure", "grid", "sph", "sph - grid", "expected"
    );
    for f in &c.figures {
        let expected = f.expected.map_or(String::new(), |(v, _)| format!("{v}"));
        println!(
            "  {:<34} {:>13.6e} {:>13.6e} {:>13.6e} {:>10} {}",
            f.name,
            f.grid,
            f.sph,
            f.difference(),
            expected,
            f.units
        );
    }
    if let Ok(ring) = &c.ring {
        println!(
            "  ring: L1(sph, grid) per snapshot, both smoothed by h = {}: {}",
            ring.width,
            ring.l1_between
                .iter()
                .map(|x| format!("{x:.4e}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
}
