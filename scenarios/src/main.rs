//! `roche`: run a scene, validate the solvers against known answers, inspect outputs.
//!
//! Exit status: 0 success; 1 a validation target was missed; 2 a user error (bad scene,
//! bad arguments, unwritable output), reported before any work starts; 3 a numerical failure
//! during a run (the last good snapshot is kept).

// The rooms of the program, each depending only on those below it:
// - the commands: `run` (and `check`), `compare` (both solvers on one scene), `plot`,
//   `info`, with the run loop they share and the failure every command reports;
// - the solver adapters: each solver from a scene to a run directory (`grid_run`,
//   `sph_run`, `snapshot_start`) and its state offered to `roche-diagnostics` (`grid_disk`,
//   `ring_analysis`, `acoustic_analysis`), the figures named for `summary.json`
//   (`disk_summary`);
// - the studies: `validate` and its problems (`*_validation`), `sweep` (with the Spruit
//   figures it fits, `spruit`), `study` (convergence);
// - the plots, drawn from typed figures: `plots`, `grid_plots`, `sweep_plots`,
//   `compare_plots`.
mod compare;
mod failure;
mod info;
mod memory;
mod plot;
mod run;
mod run_loop;

mod acoustic_analysis;
mod disk_summary;
mod grid_disk;
mod grid_run;
mod ring_analysis;
mod snapshot_start;
mod sph_disk;
mod sph_run;

mod alpha_validation;
mod balance_validation;
mod block_shock_validation;
mod block_validation;
mod compare_validation;
mod diagnostic_validation;
mod grid_validation;
mod heemskerk_validation;
mod orbital_validation;
mod ring_validation;
mod sph_binary_validation;
mod spruit;
mod study;
mod superhump_sweep;
mod superhump_validation;
mod sweep;
mod validate;

mod compare_plots;
mod grid_plots;
mod plots;
mod superhump_plots;
mod sweep_plots;

pub use failure::Failure;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "roche",
    version,
    about = "Accretion disks in close binaries: SPH and grid solvers"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scene and write its run directory (snapshots, series, summary, plots).
    Run {
        /// The scene file (TOML).
        scene: PathBuf,
        /// Run directory (default: the scene's output.dir, or runs/<name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Override a scene key, e.g. --set sph.h=0.005 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Start from this grid snapshot (snap-NNNN.nc of a run on the same mesh) instead of
        /// the scene's disk: the scene's [disk] becomes profile = "snapshot".
        #[arg(long, value_name = "SNAPSHOT")]
        from: Option<PathBuf>,
        /// The solver of a scene that holds both [grid] and [sph] (`grid` or `sph`); its
        /// default run directory is then <output dir>/<solver>.
        #[arg(long)]
        solver: Option<roche_scene::Solver>,
    },
    /// Validate a scene and print it with every default filled in (a scene with both
    /// [grid] and [sph]: each solver's, unless --solver names one).
    Check {
        /// The scene file (TOML).
        scene: PathBuf,
        /// Override a scene key (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Check the scene of this solver only (`grid` or `sph`).
        #[arg(long)]
        solver: Option<roche_scene::Solver>,
    },
    /// Run both solvers on a scene that holds [grid] and [sph], and compare their figures.
    ///
    /// Both solvers' scenes are validated before either runs; the runs share the threads and
    /// go into DIR/grid and DIR/sph. DIR/compare.json lists every figure both measured (grid,
    /// SPH, the difference and a known answer where there is one); a ring scene adds the two
    /// profiles' agreement and compare_ring.png.
    Compare {
        /// The scene file (TOML), with both [grid] and [sph].
        scene: PathBuf,
        /// Comparison directory (default: the scene's output.dir, or runs/<name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Worker threads in all, shared between the two runs (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
        /// Override a scene key for both solvers (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Run validation problems and compare their figures with their targets.
    Validate {
        /// Problems to run (default: all; an unknown name prints the list of known ones).
        names: Vec<String>,
        /// Write the figures as JSON to this file.
        #[arg(long)]
        json: Option<PathBuf>,
        /// The reduced size the test suite uses.
        #[arg(long)]
        quick: bool,
        /// Folder for the problems' run directories.
        #[arg(long, default_value = "runs/validate")]
        out: PathBuf,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Run a scene over every combination of values of some keys, in parallel, and compare.
    ///
    /// Variant k runs into DIR/<k>-<key>=<value>[,...]; DIR/sweep.json gathers every
    /// variant's scalar figures in variant order (and power-law fits of alpha against the
    /// Mach number where the runs report them). Every variant is validated before any runs.
    /// Exit 0 if all variants finished, 3 if one failed numerically.
    Sweep {
        /// The scene file (TOML).
        scene: PathBuf,
        /// A key and its values, e.g. --vary eos.sound_speed=0.05,0.1 (repeatable: the
        /// variants are every combination, the first --vary varying slowest).
        #[arg(long = "vary", value_name = "KEY=V1,V2,...", required = true)]
        vary: Vec<String>,
        /// Override a scene key in every variant (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Sweep directory (default: runs/<name>-sweep).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Variants run at once (default: as many as the threads allow, at most all).
        #[arg(long)]
        jobs: Option<usize>,
        /// Worker threads in all, shared among the jobs (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Redraw a run directory's PNGs from its files (scene, snapshots, series, summary).
    ///
    /// Draws the figures a fresh run draws, with no simulation, and prints the files
    /// written; nothing but the PNGs is touched.
    Plot {
        /// The run directory.
        run: PathBuf,
    },
    /// Describe a run directory or a NetCDF file in words.
    Info {
        /// A run directory or a .nc file.
        path: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let threads = match &cli.command {
        Command::Run { threads, .. }
        | Command::Validate { threads, .. }
        | Command::Compare { threads, .. } => *threads,
        _ => None,
    };
    if threads == Some(0) {
        eprintln!("error: --threads = 0 is not valid: an integer >= 1");
        return ExitCode::from(2);
    }
    // The command runs on a worker of its own pool rather than on the main thread: a
    // parallel loop started from outside a pool hands its work to the pool and sleeps
    // until it is done, and on a small mesh (Sawada's 48 x 96) those wake-ups cost more
    // than the loop itself (1 thread ran at 1.7 M cell-updates/s outside a pool).
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
    {
        Ok(pool) => pool,
        Err(e) => {
            eprintln!("error: cannot start the worker threads: {e}");
            return ExitCode::from(2);
        }
    };
    let result = pool.install(|| match cli.command {
        Command::Run {
            scene,
            out,
            set,
            from,
            solver,
            ..
        } => run::run_command(&scene, out.as_deref(), &set, from.as_deref(), solver)
            .map(|_| ExitCode::SUCCESS),
        Command::Check { scene, set, solver } => run::check_command(&scene, &set, solver),
        Command::Compare {
            scene, out, set, ..
        } => compare::compare_command(&scene, &set, out.as_deref()),
        Command::Validate {
            names,
            json,
            quick,
            out,
            ..
        } => validate::validate_command(&names, json.as_deref(), quick, &out),
        Command::Sweep {
            scene,
            vary,
            set,
            out,
            jobs,
            threads,
        } => sweep::sweep_command(&scene, &vary, &set, out.as_deref(), jobs, threads),
        Command::Plot { run } => plot::plot_command(&run),
        Command::Info { path } => info::info_command(&path),
    });
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
