//! A grid run started from a snapshot (`roche run --from`, or `disk.profile = "snapshot"`)
//! continues the run that wrote it: Blondin's disk (isothermal, and adiabatic with γ = 1.2)
//! at 32 × 64 run to t = 1 in one go, and run to t = 0.5 and then from its snapshot for
//! another 0.5, end in the same state. Snapshots hold the inertial v_φ their schema names,
//! and a snapshot from another mesh is refused.

mod common;
use common::{roche, stderr, workspace_root};
use roche_io::{FigureValue, GridCoordinates, GridSnapshot, read_summary};

fn run(cwd: &std::path::Path, scene: &str, out: &str, extra: &[&str]) -> std::process::Output {
    let scene = workspace_root().join("scenarios").join(scene);
    let mut args = vec!["run", scene.to_str().unwrap(), "--out", out];
    args.extend_from_slice(extra);
    roche(cwd, &args)
}

fn sawada(cwd: &std::path::Path, out: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "--set",
        "grid.mesh.n_r=24",
        "--set",
        "grid.mesh.n_phi=48",
        "--set",
        "diagnostics.average_from=0",
        "--set",
        "output.plots=false",
    ];
    args.extend_from_slice(extra);
    run(cwd, "sawada-1986-adiabatic.toml", out, &args)
}

fn largest_relative_difference(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / scale)
        .fold(0.0, f64::max)
}

/// Tolerances: the continued run starts from the file's primitive state with the inertial
/// v_φ, from which the mesh's frame velocity Ω r is taken off again; its conserved state
/// differs from the uninterrupted run's by that rounding (~1e-16 relative), which the
/// ~500 steps of a smooth disk carry but do not amplify (measured: 3e-14 isothermal, 2e-10
/// adiabatic). 1e-8 is far above that and far below the O(1) of a run that lost the frame,
/// the pressure or a boundary. (A stream shocking into near-vacuum, as in the Sawada scene's
/// first orbit, is not smooth in its data: rounding flips floors and first-order corrections
/// there, and the two runs part at 1e-3.)
#[test]
fn a_run_started_from_its_snapshot_ends_where_the_uninterrupted_run_ends() {
    let dir = tempfile::tempdir().unwrap();
    for (name, eos) in [
        ("isothermal", &[][..]),
        (
            "adiabatic",
            &["--set", "eos.kind=\"adiabatic\"", "--set", "eos.gamma=1.2"][..],
        ),
    ] {
        let disk = |out: &str, extra: &[&str]| {
            let mut args = vec![
                "--set",
                "grid.mesh.n_r=32",
                "--set",
                "grid.mesh.n_phi=64",
                "--set",
                "grid.mesh.r_in=0.05",
                "--set",
                "disk.r_in=0.05",
                "--set",
                "diagnostics.average_from=0",
                "--set",
                "diagnostics.transient_window=[0,0.25]",
                "--set",
                "output.plots=false",
            ];
            args.extend_from_slice(eos);
            args.extend_from_slice(extra);
            run(dir.path(), "blondin-2000.toml", out, &args)
        };
        let whole = format!("{name}-whole");
        let out = disk(
            &whole,
            &["--set", "run.t_end=1.0", "--set", "run.snapshots=2"],
        );
        assert!(out.status.success(), "{}", stderr(&out));
        let middle = dir.path().join(&whole).join("snap-0001.nc");
        // Into its own run's directory, a continuation is refused before it touches a file.
        let out = disk(&whole, &["--from", middle.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
        assert!(stderr(&out).contains("the directory of the run it starts from"));
        assert!(dir.path().join(&whole).join("snap-0002.nc").is_file());
        let rest = format!("{name}-rest");
        let out = disk(
            &rest,
            &[
                "--from",
                middle.to_str().unwrap(),
                "--set",
                "run.t_end=0.5",
                "--set",
                "run.snapshots=1",
            ],
        );
        assert!(out.status.success(), "{}", stderr(&out));

        let start = GridSnapshot::read(&dir.path().join(&rest).join("snap-0000.nc")).unwrap();
        let middle = GridSnapshot::read(&middle).unwrap();
        assert_eq!(start.time, 0.0);
        assert!(largest_relative_difference(&middle.density, &start.density) < 1e-15);
        assert!(largest_relative_difference(&middle.velocity2, &start.velocity2) < 1e-14);

        let a = GridSnapshot::read(&dir.path().join(&whole).join("snap-0002.nc")).unwrap();
        let b = GridSnapshot::read(&dir.path().join(&rest).join("snap-0001.nc")).unwrap();
        assert!((a.time - 1.0).abs() < 1e-12 && (b.time - 0.5).abs() < 1e-12);
        for (field, x, y) in [
            ("density", &a.density, &b.density),
            ("velocity_r", &a.velocity1, &b.velocity1),
            ("velocity_phi", &a.velocity2, &b.velocity2),
            ("pressure", &a.pressure, &b.pressure),
        ] {
            let d = largest_relative_difference(x, y);
            assert!(
                d < 1e-8,
                "{name}: {field} differs by {d:e} of its largest value"
            );
        }
        let s = read_summary(&dir.path().join(&rest).join("summary.json")).unwrap();
        match &s
            .get("start_snapshot_time")
            .expect("start_snapshot_time")
            .value
        {
            FigureValue::Number(t) => assert!((t - 0.5).abs() < 1e-12, "{t}"),
            other => panic!("{other:?}"),
        }
    }
}

/// The floor gas of the adiabatic Sawada scene's empty lobe starts on circular orbits about
/// the primary (G M₁ = 1/(1+q) = 0.5): the snapshot's inertial v_φ is √(G M₁ / r), to
/// rounding.
#[test]
fn a_binary_snapshot_holds_the_inertial_azimuthal_velocity() {
    let dir = tempfile::tempdir().unwrap();
    let out = sawada(
        dir.path(),
        "s",
        &["--set", "run.t_end=0.01", "--set", "run.snapshots=1"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let snap = GridSnapshot::read(&dir.path().join("s/snap-0000.nc")).unwrap();
    let GridCoordinates::Polar { r, phi, .. } = &snap.coordinates else {
        panic!("not polar")
    };
    for (k, v) in snap.velocity2.iter().enumerate() {
        let keplerian = (0.5 / r[k / phi.len()]).sqrt();
        assert!(
            (v - keplerian).abs() < 1e-13 * keplerian,
            "{v} against {keplerian}"
        );
    }
}

/// A snapshot from another mesh is refused before anything is written, naming the key, the
/// file and both meshes.
#[test]
fn a_snapshot_from_another_mesh_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let out = sawada(
        dir.path(),
        "coarse",
        &["--set", "run.t_end=0.01", "--set", "run.snapshots=1"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let file = format!(
        "disk.file={:?}",
        dir.path().join("coarse/snap-0001.nc").display().to_string()
    );
    for (mesh, what) in [
        ("grid.mesh.n_r=32", "cells"),
        ("grid.mesh.r_in=0.06", "radial edges"),
    ] {
        let refused = sawada(
            dir.path(),
            "refused",
            &[
                "--set",
                "disk.profile=\"snapshot\"",
                "--set",
                &file,
                "--set",
                mesh,
                "--set",
                "run.t_end=0.01",
            ],
        );
        assert_eq!(refused.status.code(), Some(2), "{}", stderr(&refused));
        let message = stderr(&refused);
        assert!(
            message.contains("disk.file") && message.contains("snap-0001.nc"),
            "{message}"
        );
        assert!(message.contains(what), "{mesh}: {message}");
        assert!(
            !dir.path().join("refused").exists(),
            "{mesh}: a directory was written"
        );
    }
}
