//! Both solvers on one scene, as a user runs them.
//!
//! `ring-spreading-compare.toml` holds `[grid]` and `[sph]`: `roche validate
//! ring-spreading-compare --quick` runs it through `roche compare` (each solver's fitted ν
//! within 5 % of the scene's, their Σ(r) within 3.5 % of the ring's mass of each other, and
//! the control, ν doubled in the SPH run alone, outside that) and leaves the comparison's
//! files. Then the scene under `roche run --solver` and `roche check`: each solver runs it,
//! a run that names no solver is refused, and a key one solver cannot honour is refused for
//! that solver alone; a run nobody watches logs its progress.

use roche_io::read_summary;
mod common;
use common::{quick_validation_passes, roche, stderr, stdout, workspace_root};

/// The comparison's targets, and the files it leaves.
#[test]
fn quick_ring_comparison_passes_and_leaves_its_files() {
    let dir = tempfile::tempdir().unwrap();
    quick_validation_passes(dir.path(), &["ring-spreading-compare"]);
    let compare = dir.path().join("val/ring-spreading-compare/compare");
    for f in [
        "compare.json",
        "compare_ring.png",
        "grid/summary.json",
        "sph/summary.json",
    ] {
        assert!(compare.join(f).is_file(), "{f} missing");
    }
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(compare.join("compare.json")).unwrap())
            .unwrap();
    let nu = doc["figures"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["name"] == "nu_ratio")
        .expect("nu_ratio compared");
    assert_eq!(nu["expected"], 1.0);
    assert!(nu["grid"].is_f64() && nu["sph"].is_f64() && nu["difference"].is_f64());
    assert_eq!(
        doc["ring"]["l1_between_solvers"].as_array().unwrap().len(),
        4
    );
}

/// Each `--solver` runs the scene into `<output dir>/<solver>`; none is refused; a key the
/// grid cannot honour is refused for the grid, named, and accepted for SPH.
#[test]
fn a_scene_with_both_tables_runs_under_each_solver() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/ring-spreading-compare.toml");
    let scene = scene.to_str().unwrap();
    let short = ["--set", "run.t_end=0.05", "--set", "run.snapshots=1"];
    for solver in ["grid", "sph"] {
        let mut args = vec!["run", scene, "--solver", solver, "--threads", "1"];
        args.extend(short);
        let out = roche(dir.path(), &args);
        assert!(out.status.success(), "{solver}: {}", stderr(&out));
        // Nobody watches (standard error is a pipe): the run says where it goes, and a line
        // as it passes each tenth of its time (one for a step that passes several).
        let log = stderr(&out);
        let lines = log.matches(" % · t = ").count();
        assert!(
            log.contains("roche: running into runs/ring-spreading-compare/")
                && (1..=10).contains(&lines)
                && log.contains("100 %"),
            "{log}"
        );
        let run = dir.path().join("runs/ring-spreading-compare").join(solver);
        let summary = read_summary(&run.join("summary.json")).unwrap();
        assert!(summary.get("nu_ratio").is_some(), "{solver}");
        let kept = std::fs::read_to_string(run.join("scene.toml")).unwrap();
        let other = if solver == "grid" { "[sph]" } else { "[grid]" };
        assert!(!kept.contains(other), "{solver}: {other} kept");
    }

    let mut args = vec!["run", scene];
    args.extend(short);
    let out = roche(dir.path(), &args);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--solver grid or --solver sph"),
        "{}",
        stderr(&out)
    );

    let linear = "viscosity={kind = \"sph-linear\", zeta = 1.0}";
    let out = roche(
        dir.path(),
        &["check", scene, "--solver", "grid", "--set", linear],
    );
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("(--solver grid)") && e.contains("`viscosity.kind`"),
        "{e}"
    );
    let out = roche(
        dir.path(),
        &["check", scene, "--solver", "sph", "--set", linear],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let out = roche(dir.path(), &["check", scene]);
    let text = stdout(&out);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(
        text.contains("# --solver grid") && text.contains("# --solver sph"),
        "{text}"
    );
}

/// A binary scene compares the binary-disk and superhump figures both runs measure, and draws
/// them side by side (a small form of `contrast-q010-viscous.toml`: the pass is in the files, not
/// the physics, at 16 × 32 cells and 400 particles over two thirds of an orbit).
#[test]
fn a_binary_comparison_writes_the_shared_figures_and_their_plot() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/contrast-q010-viscous.toml");
    let out = dir.path().join("cmp");
    let args = [
        "compare",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--set",
        "run.t_end=4.0",
        "--set",
        "grid.mesh.n_r=16",
        "--set",
        "grid.mesh.n_phi=32",
        "--set",
        "sph.particles=400",
        "--set",
        "sph.rings=10",
    ];
    let run = roche(dir.path(), &args);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(out.join("compare_binary.png").is_file());
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    let names: Vec<&str> = doc["figures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    for name in [
        "resonance_radius_31",
        "alpha_reynolds",
        "mode_amplitude_m3_at_resonance_31",
        "mass_fraction_beyond_resonance_31",
    ] {
        assert!(names.contains(&name), "{name} not compared: {names:?}");
    }
    assert_eq!(doc["ring"]["none"], "not a ring test in both runs");
}
