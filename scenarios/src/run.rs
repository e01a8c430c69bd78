//! `roche run` and `roche check`: a scene from file to run directory, through the solver
//! the scene names ([`crate::grid_run`], [`crate::sph_run`]).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use roche_io::Format;
use roche_scene::{Disk, NetcdfFormat, Scene, Solver};

use crate::Failure;
pub use crate::run_loop::RunOutcome;

/// `roche check`: validate and print the resolved scene; a scene with both solver tables is
/// checked (and printed) as each solver's, unless `solver` names one.
pub fn check_command(
    path: &Path,
    set: &[String],
    solver: Option<Solver>,
) -> Result<ExitCode, Failure> {
    let solvers = match solver {
        Some(s) => vec![Some(s)],
        None if held_solvers(path).len() == 2 => Solver::ALL.into_iter().map(Some).collect(),
        None => vec![None],
    };
    let mut problems = Vec::new();
    for solver in solvers {
        match Scene::from_path_for(path, set, solver) {
            Ok(scene) => {
                if let Some(s) = solver {
                    println!("# --solver {s}");
                }
                print_checked(&scene);
            }
            Err(e) => problems.push(e.to_string()),
        }
    }
    if problems.is_empty() {
        Ok(ExitCode::SUCCESS)
    } else {
        Err(Failure::User(problems.join("\n")))
    }
}

/// The solver tables the scene file at `path` holds (none if it cannot be read: the error is
/// reported when the scene is parsed).
fn held_solvers(path: &Path) -> Vec<Solver> {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|text| Scene::solver_tables(&text, "").ok())
        .unwrap_or_default()
}

/// The resolved scene, then how its viscosity is carried.
fn print_checked(scene: &Scene) {
    print!("{}", scene.to_toml());
    let c2 = scene.eos.sound_speed.map_or(0.0, |c| c * c);
    let law = scene.kinematic_viscosity(1.0, c2);
    match (scene.sph.as_ref(), law, scene.nominal_viscosity()) {
        (Some(sph), Some(nu1), _) => {
            let n = scene.viscosity_index();
            let zeta = 8.0 * nu1 / (scene.eos.sound_speed.unwrap_or(f64::NAN) * sph.h);
            println!(
                "# SPH: nu(r) = {nu1:.6e} r^{n} (r from the central mass) carried by the linear \
                 term, zeta_a = 8 nu(r_a) / (c h_a) per particle ({zeta:.6e} at r = 1, h = sph.h), \
                 pair mean; its bulk part is nu [lap v + 2 grad div v] (bulk = 5/3)"
            );
        }
        (Some(_), None, Some(nu)) => println!("# nominal shear viscosity zeta c h / 8 = {nu:.6e}"),
        (None, Some(nu1), _) if scene.viscosity_index() != 0.0 => println!(
            "# shear viscosity nu(r) = {nu1:.6e} r^{} (at c = eos.sound_speed)",
            scene.viscosity_index()
        ),
        (None, _, Some(nu)) => println!("# shear viscosity nu = {nu:.6e}"),
        _ => {}
    }
    if let Some(s) = scene.sph.as_ref().and_then(|s| s.shock_capturing) {
        println!(
            "# SPH shock capturing: Monaghan's term for approaching pairs, zeta = {}, beta = {}, \
             eta = {} (its shear viscosity in a disk is not zero: see the README)",
            s.zeta, s.beta, s.eta
        );
    }
}

/// `roche run`: read the scene, run it, print the headline figures. A scene with both solver
/// tables needs `solver`, and its default run directory is `<output dir>/<solver>` (where
/// `roche compare` puts it).
pub fn run_command(
    path: &Path,
    out: Option<&Path>,
    set: &[String],
    from: Option<&Path>,
    solver: Option<Solver>,
) -> Result<RunOutcome, Failure> {
    let mut scene =
        Scene::from_path_for(path, set, solver).map_err(|e| Failure::User(e.to_string()))?;
    if let Some(snapshot) = from {
        scene.disk = Disk::Snapshot {
            file: snapshot.display().to_string(),
        };
        scene
            .validate(&path.display().to_string())
            .map_err(|e| Failure::User(e.to_string()))?;
    }
    let default_dir = match solver {
        Some(s) if held_solvers(path).len() == 2 => Path::new(&scene.output_dir()).join(s.key()),
        _ => PathBuf::from(scene.output_dir()),
    };
    let dir = out.map_or(default_dir, Path::to_path_buf);
    if let Some(snapshot) = from {
        // A run clears its directory's snapshots first: into the directory it starts from, it
        // would delete the run it continues.
        let source = snapshot.parent().map(|p| {
            if p.as_os_str().is_empty() {
                Path::new(".")
            } else {
                p
            }
        });
        let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
            (Ok(a), Ok(b)) => a == b,
            _ => false,
        };
        if source.is_some_and(|s| same(s, &dir)) {
            return Err(Failure::User(format!(
                "`--from` {}: the run would write into {}, the directory of the run it starts \
                 from, and replace that run's snapshots; choose another with --out",
                snapshot.display(),
                dir.display()
            )));
        }
    }
    let outcome = run_scene(&scene, &path.display().to_string(), &dir, true)?;
    println!("run directory: {}", outcome.dir.display());
    for f in &outcome.summary.entries {
        println!(
            "  {:<34} {} {}",
            f.name,
            crate::info::format_value(&f.value),
            f.units
        );
    }
    Ok(outcome)
}

/// Runs a validated scene into `dir`. Everything that can be checked before the run is
/// checked before the directory is created.
pub fn run_scene(
    scene: &Scene,
    origin: &str,
    dir: &Path,
    progress: bool,
) -> Result<RunOutcome, Failure> {
    let format = match scene.output.format {
        NetcdfFormat::Classic => Format::Classic64,
        NetcdfFormat::Netcdf4 => Format::Netcdf4,
    };
    if !format.is_available() {
        return Err(Failure::User(format!(
            "{origin}: `output.format` = \"netcdf4\" is not valid in this build: \"classic\", \
             or rebuild with `--features netcdf4`"
        )));
    }
    crate::memory::check(scene, origin).map_err(Failure::User)?;
    if scene.grid.is_some() {
        crate::grid_run::run_grid_scene(scene, origin, dir, progress, format)
    } else {
        crate::sph_run::run_sph_scene(scene, origin, dir, progress, format)
    }
}
