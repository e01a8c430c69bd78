//! The ring tests as a user runs them.
//!
//! The seed's ring, `roche validate ring-spreading --quick`, then the run directory read
//! back. Targets (Murray, "Angular Momentum Transport in Simulations of Accretion Disks", §3,
//! with ν = ζ c h / 8 for Murray's linear SPH viscosity):
//! - angular momentum conserved to 1e-12 relative (antisymmetric central pair forces and
//!   leapfrog: only round-off changes it; ~100 steps × 22,400 particles of round-off is
//!   ~1e-14);
//! - L1 error of Σ below 5% at every snapshot (the smoothed analytic profile is exact for
//!   the laid-down ring; 5% allows the particle noise seen at the seed's resolution). The
//!   same ring with no viscosity and the same starting drift fails it
//!   (`ring-spreading-no-viscosity`); the ring's fitted ν is reported but is no measurement
//!   of ν (its spreading is set by the start).
//!
//! The measurements of ν, `ring-viscosity-response` (ν × 0.5, 1, 2 and off, both solvers),
//! `ring-viscosity-monaghan`, `ring-viscosity-resolution` and `ring-viscosity-profile` (ν ∝ R^n
//! through a per-particle ζ, and the grid's), in their quick forms.

use roche_io::{FigureValue, ParticleSnapshot, read_summary};
mod common;
use common::{quick_validation_passes, roche, stderr, stdout, workspace_root};

fn number(summary: &roche_io::Summary, name: &str) -> f64 {
    match summary.get(name).map(|f| &f.value) {
        Some(FigureValue::Number(v)) => *v,
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn quick_ring_meets_the_seed_targets_and_leaves_a_complete_run_directory() {
    let dir = tempfile::tempdir().unwrap();
    let json = dir.path().join("validate.json");
    let out = roche(
        &workspace_root(),
        &[
            "validate",
            "ring-spreading",
            "--quick",
            "--json",
            json.to_str().unwrap(),
            "--out",
            dir.path().to_str().unwrap(),
        ],
    );
    let text = stdout(&out);
    assert!(
        out.status.success(),
        "validate failed:\n{text}\n{}",
        stderr(&out)
    );
    assert!(text.contains("l1_error") && text.contains("pass"), "{text}");
    assert!(text.contains(" 0 failed"), "{text}");
    let report = std::fs::read_to_string(&json).unwrap();
    assert!(report.contains("\"ring-spreading\"") && !report.contains("\"pass\": false"));

    let run = dir.path().join("ring-spreading");
    let summary = read_summary(&run.join("summary.json")).unwrap();
    // Reported, with its uncertainty and the guiding-centre and pair-torque measures.
    for name in [
        "nu_ratio",
        "nu_ratio_uncertainty",
        "guiding.nu_ratio",
        "torque.nu_ratio",
    ] {
        assert!(number(&summary, name).is_finite(), "{name}");
    }
    assert!(number(&summary, "angular_momentum_rel_drift") <= 1e-12);
    assert!(number(&summary, "linear_momentum_drift") <= 1e-12);
    match summary.get("l1_error").map(|f| &f.value) {
        Some(FigureValue::Numbers(l1)) => {
            assert_eq!(l1.len(), 4, "one L1 error per snapshot");
            assert!(l1.iter().all(|&e| e < 0.05), "{l1:?}");
        }
        other => panic!("l1_error: {other:?}"),
    }

    // Every file of the run directory is there and complete; no temporary files remain.
    for f in [
        "scene.toml",
        "series.nc",
        "summary.json",
        "ring.png",
        "conservation.png",
        "particles.png",
        "snap-0000.nc",
        "snap-0003.nc",
    ] {
        assert!(run.join(f).is_file(), "{f} missing");
    }
    let leftovers: Vec<_> = std::fs::read_dir(&run)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");

    // The last snapshot holds the particles at t_end = 0.6 with the seed's particle count.
    let snap = ParticleSnapshot::read(&run.join("snap-0003.nc")).unwrap();
    assert_eq!(snap.x.len(), 22_400);
    assert!((snap.time - 0.6).abs() < 1e-12, "time = {}", snap.time);
    let mass: f64 = snap.mass.iter().sum();
    // 21 rings, each the mass of its annulus: together Σ0 ∫ exp(-(r-r0)²/l²) 2πr dr over the
    // annuli r0 ± 2.1 l, i.e. 2π r0 l √π erf(2.1) = 0.235940 (symmetric about r0), up to the
    // midpoint-rule error of one ring per annulus (~1e-4).
    assert!((mass / 0.235_940 - 1.0).abs() < 5e-4, "mass = {mass}");

    // `roche info` describes the run directory and a snapshot in words.
    let info = roche(&workspace_root(), &["info", run.to_str().unwrap()]);
    let info_text = stdout(&info);
    assert!(info.status.success());
    assert!(
        info_text.contains("4 snapshots") && info_text.contains("nu_ratio"),
        "{info_text}"
    );
    let info = roche(
        &workspace_root(),
        &["info", run.join("snap-0000.nc").to_str().unwrap()],
    );
    let info_text = stdout(&info);
    assert!(info.status.success(), "{}", stderr(&info));
    assert!(
        info_text.contains("particle") && info_text.contains("density"),
        "{info_text}"
    );
}

/// The ring problems that measure ν, and the seed's control, in their quick forms.
#[test]
fn quick_viscosity_measurements_pass() {
    let dir = tempfile::tempdir().unwrap();
    quick_validation_passes(
        dir.path(),
        &[
            "ring-viscosity-response",
            "ring-viscosity-monaghan",
            "ring-viscosity-resolution",
            "ring-viscosity-profile",
            "ring-spreading-no-viscosity",
        ],
    );
    // Every run of the response leaves its run directory with the ring plot.
    for run in [
        "sph-x0.5",
        "sph-x1",
        "sph-x2",
        "sph-off",
        "grid-x0.5",
        "grid-x1",
        "grid-x2",
        "grid-off",
    ] {
        let d = dir.path().join("val/ring-viscosity-response").join(run);
        assert!(d.join("ring.png").is_file(), "{run}: ring.png missing");
    }
}

/// With the `netcdf4` feature the same run writes compressed NetCDF-4, which reads back.
#[cfg(feature = "netcdf4")]
#[test]
fn netcdf4_snapshots_round_trip_through_the_cli() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/ring-spreading.toml");
    let out = roche(
        dir.path(),
        &[
            "run",
            scene.to_str().unwrap(),
            "--out",
            "nc4",
            "--set",
            "output.format=netcdf4",
            "--set",
            "run.t_end=0.05",
            "--set",
            "run.snapshots=1",
        ],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let path = dir.path().join("nc4/snap-0001.nc");
    let magic = std::fs::read(&path).unwrap();
    assert_eq!(&magic[..4], b"\x89HDF", "not a NetCDF-4 file");
    let snap = ParticleSnapshot::read(&path).unwrap();
    assert_eq!(snap.x.len(), 22_400);
    assert!((snap.time - 0.05).abs() < 1e-12);
}
