//! `roche plot RUN` as a user runs it: after a run's PNGs are deleted, it draws them again
//! from the run directory's files — the very same images a fresh run drew — prints what it
//! wrote, leaves every other file as it was, and refuses a missing run directory with
//! exit status 2.

mod common;
use std::collections::BTreeMap;
use std::path::Path;

use common::{roche, stderr, stdout, workspace_root};

/// The PNG signature.
const PNG_MAGIC: &[u8] = b"\x89PNG\r\n\x1a\n";

/// Every file of `dir` with its bytes.
fn contents(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| {
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect()
}

/// Runs `scene` (with `set` overrides) into a temporary directory, deletes `pngs`, runs
/// `roche plot` on it and checks that each PNG is back, identical to the one the run drew,
/// that stdout names it, and that no other file changed.
fn redraws(scene: &str, set: &[&str], pngs: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let scene = workspace_root().join(scene);
    let mut args = vec!["run", scene.to_str().unwrap(), "--out", "run"];
    for s in set {
        args.extend(["--set", s]);
    }
    let out = roche(tmp.path(), &args);
    assert!(out.status.success(), "run: {}", stderr(&out));
    let run = tmp.path().join("run");
    let before = contents(&run);
    for png in pngs {
        assert!(before.contains_key(*png), "the run drew no {png}");
        std::fs::remove_file(run.join(png)).unwrap();
    }

    let out = roche(tmp.path(), &["plot", "run"]);
    assert!(
        out.status.success(),
        "plot: {}\n{}",
        stderr(&out),
        stdout(&out)
    );
    let after = contents(&run);
    for png in pngs {
        let redrawn = after
            .get(*png)
            .unwrap_or_else(|| panic!("{png} not redrawn"));
        assert!(redrawn.starts_with(PNG_MAGIC), "{png} is not a PNG");
        assert!(
            redrawn.len() > 10_000,
            "{png}: only {} bytes",
            redrawn.len()
        );
        assert!(redrawn == &before[*png], "{png} differs from the run's own");
        let wrote = format!("wrote {}", Path::new("run").join(png).display());
        assert!(stdout(&out).contains(&wrote), "stdout: {}", stdout(&out));
    }
    assert_eq!(
        before.keys().collect::<Vec<_>>(),
        after.keys().collect::<Vec<_>>(),
        "the set of files changed"
    );
    for (name, bytes) in &before {
        assert!(&after[name] == bytes, "{name} changed");
    }
}

#[test]
fn plot_redraws_the_shock_tube_profiles() {
    redraws("scenarios/sod.toml", &[], &["profiles.png"]);
}

#[test]
fn plot_redraws_a_binary_runs_map_and_profiles() {
    redraws(
        "scenarios/blondin-2000.toml",
        &[
            "grid.mesh.n_r=24",
            "grid.mesh.n_phi=48",
            "grid.mesh.r_in=0.05",
            "disk.r_in=0.05",
            "run.t_end=1.0",
            "run.snapshots=1",
            "diagnostics.average_from=0.5",
            "diagnostics.transient_window=[0.1,0.5]",
        ],
        &["density.png", "alpha.png", "modes.png", "history.png"],
    );
}

#[test]
fn plot_redraws_an_sph_ring_run() {
    redraws(
        "scenarios/ring-spreading.toml",
        &["run.t_end=0.05", "run.snapshots=1"],
        &["ring.png", "conservation.png", "particles.png"],
    );
}

#[test]
fn plot_redraws_an_sph_binary_runs_superhump_measurement() {
    // Two orbits of a 400-particle superhump-growth disk: superhump.png measured again from
    // the samples in summary.json, byte for byte the run's own.
    redraws(
        "scenarios/superhump-growth.toml",
        &[
            "sph.particles=400",
            "sph.rings=10",
            "run.t_end=12.6",
            "run.snapshots=1",
        ],
        &["superhump.png", "conservation.png", "particles.png"],
    );
}

#[test]
fn plot_of_a_missing_run_directory_is_a_user_error() {
    let tmp = tempfile::tempdir().unwrap();
    let out = roche(tmp.path(), &["plot", "/nonexistent"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("/nonexistent"), "{}", stderr(&out));

    // A directory that is no run: named, with the file it lacks.
    std::fs::create_dir(tmp.path().join("empty")).unwrap();
    let out = roche(tmp.path(), &["plot", "empty"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("scene.toml"), "{}", stderr(&out));
}
