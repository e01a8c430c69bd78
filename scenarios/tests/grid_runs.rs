//! The grid solver as a user runs it: `roche run scenarios/sod.toml` leaves a complete run
//! directory whose star state is Toro's, `roche validate --quick` passes every grid problem,
//! and bad grid scenes are refused before any work starts.

mod common;
use common::{quick_validation_passes, roche, stderr, workspace_root};
use roche_io::{GridCoordinates, GridSnapshot};

/// Sod's problem at t = 0.25 (star state: Toro 2009, Table 4.3; wave speeds from an
/// independent exact solver): between the contact (x = 0.5 + 0.92745 t =
/// 0.732) and the shock (0.5 + 1.75216 t = 0.938) the gas is in the right star state,
/// ρ*_R = 0.26557, u* = 0.92745, p* = 0.30313. Across the plateau x ∈ [0.78, 0.90] the
/// second-order solution must hold it to 0.5% (the table's digits are 1e-5; the scheme's
/// post-contact and pre-shock smearing, two to three cells each, stays outside that window).
#[test]
fn sod_run_holds_the_exact_star_state() {
    let dir = tempfile::tempdir().unwrap();
    let scene = workspace_root().join("scenarios/sod.toml");
    let out = roche(
        dir.path(),
        &["run", scene.to_str().unwrap(), "--out", "sod"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let run = dir.path().join("sod");
    for f in [
        "scene.toml",
        "snap-0000.nc",
        "snap-0001.nc",
        "series.nc",
        "summary.json",
        "profiles.png",
    ] {
        assert!(run.join(f).is_file(), "{f} missing");
    }
    let snap = GridSnapshot::read(&run.join("snap-0001.nc")).unwrap();
    assert!((snap.time - 0.25).abs() < 1e-12);
    let GridCoordinates::Cartesian { x, y } = &snap.coordinates else {
        panic!("sod is Cartesian");
    };
    assert!(y.is_empty());
    let plateau: Vec<usize> = (0..x.len())
        .filter(|&i| (0.78..=0.90).contains(&x[i]))
        .collect();
    assert!(plateau.len() > 40);
    for i in plateau {
        let rel = |v: f64, exact: f64| (v / exact - 1.0).abs();
        assert!(
            rel(snap.density[i], 0.26557) < 5e-3,
            "rho({}) = {}",
            x[i],
            snap.density[i]
        );
        assert!(
            rel(snap.velocity1[i], 0.92745) < 5e-3,
            "u({}) = {}",
            x[i],
            snap.velocity1[i]
        );
        assert!(
            rel(snap.pressure[i], 0.30313) < 5e-3,
            "p({}) = {}",
            x[i],
            snap.pressure[i]
        );
    }
}

/// Every grid validation problem in its quick form meets its targets.
#[test]
fn quick_grid_validation_passes() {
    let dir = tempfile::tempdir().unwrap();
    quick_validation_passes(
        dir.path(),
        &[
            "sod",
            "toro",
            "keplerian-convergence",
            "well-balanced",
            "hydrostatic-binary",
            "uniform-flow",
            "conservation",
            "ring-spreading-grid",
            "ring-spreading-grid-ns",
            "ring-spreading-grid-wide",
            "ring-spreading-grid-no-viscosity",
            "binary-potential",
            "fourier-modes",
            "alpha-estimators",
            "quasi-steady",
            "sph-binning",
            "alpha-disk",
            "alpha-reynolds-planted",
            "alpha-binary-budget",
            "orbital-advection",
            "acoustic-mode",
        ],
    );
    let json = std::fs::read_to_string(dir.path().join("val.json")).unwrap();
    for name in [
        "sod",
        "toro",
        "keplerian-convergence",
        "well-balanced",
        "hydrostatic-binary",
        "conservation",
    ] {
        assert!(
            json.contains(&format!("\"{name}\"")),
            "{name} missing from the JSON"
        );
    }
    // The runs are left under the output folder, snapshots included.
    assert!(
        dir.path()
            .join("val/sod/osher.second/n400/snap-0001.nc")
            .is_file()
    );
    assert!(dir.path().join("val/conservation/snap-0001.nc").is_file());
    assert!(dir.path().join("val/well-balanced/summary.json").is_file());
    assert!(dir.path().join("val/sod/convergence.png").is_file());
}

const POLAR: &str = r#"
name = "bad-grid"
[gravity]
kind = "point-mass"
[disk]
profile = "power-law"
sigma0 = 1.0
r_in = 0.3
r_out = 3.0
index = 1.0
[eos]
sound_speed = 0.05
[viscosity]
kind = "none"
[grid]
[grid.mesh]
kind = "polar"
n_r = 16
n_phi = 16
r_in = 0.4
r_out = 2.5
inner = "reflecting"
outer = "outflow"
[run]
t_end = 0.01
snapshots = 1
"#;

fn assert_refused(text: &str, expected: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scene.toml"), text).unwrap();
    let out = roche(dir.path(), &["run", "scene.toml", "--out", "out"]);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "exit status; stderr:\n{err}");
    for e in expected {
        assert!(err.contains(e), "stderr lacks {e:?}:\n{err}");
    }
    assert!(!dir.path().join("out").exists(), "output directory created");
}

#[test]
fn bad_grid_scenes_are_refused_with_key_value_and_range() {
    assert_refused(
        &POLAR.replace("n_r = 16", "n_r = 0"),
        &[
            "scene.toml",
            "`grid.mesh.n_r` = 0",
            "an integer in [1, 1000000]",
        ],
    );
    assert_refused(
        &POLAR.replace("r_out = 2.5", "r_out = 0.3"),
        &["`grid.mesh.r_out` = 0.3", "a number > grid.mesh.r_in = 0.4"],
    );
    assert_refused(
        &POLAR.replace("kind = \"none\"", "kind = \"sph-linear\"\nzeta = 1.0"),
        &["`viscosity.kind`", "the SPH forms need [sph]"],
    );
    assert_refused(
        &POLAR.replace("inner = \"reflecting\"", "inner = \"periodic\""),
        &["`grid.mesh.inner`", "phi is always periodic"],
    );
    assert_refused(
        &POLAR.replace("[grid]\n", "[grid]\nriemann = \"roe\"\n"),
        &["roe", "osher", "hllc", "exact"],
    );
    assert_refused(
        &POLAR.replace(
            "[viscosity]\nkind = \"none\"",
            "[viscosity]\nkind = \"none\"\n[sph]\nparticles = 10\nrings = 1\nh = 0.1",
        ),
        // Both tables: a run must name its solver.
        &["holds [grid] and [sph]", "--solver grid or --solver sph"],
    );
    assert_refused(
        &POLAR.replace(
            "[grid]\n",
            "[grid]\ncourant = 0.6\ncourant_rule = \"largest\"\n",
        ),
        &[
            "`grid.courant` = 0.6",
            "in (0, 0.5] with grid.courant_rule = \"largest\"",
        ],
    );
    // A uniform mesh whose inner ghost cells would reach r <= 0 fails before any output.
    assert_refused(
        &POLAR
            .replace("r_in = 0.4\nr_out = 2.5", "r_in = 0.01\nr_out = 2.5")
            .replace("r_in = 0.3\nr_out = 3.0", "r_in = 0.001\nr_out = 3.0"),
        &["grid.mesh.r_in = 0.01 is too small"],
    );
    // An acoustic mode fits between walls, in gas at rest.
    let mode = POLAR
        .replace(
            "profile = \"power-law\"\nsigma0 = 1.0\nr_in = 0.3\nr_out = 3.0\nindex = 1.0",
            "profile = \"acoustic-mode\"\ndensity = 1.0\namplitude = 0.05\nm = 2\nradial_order = 1",
        )
        .replace("kind = \"point-mass\"", "kind = \"none\"");
    assert_refused(
        &mode,
        &[
            "`disk.amplitude` = 0.05",
            "in (0, 0.01]",
            "`grid.mesh.outer` = Outflow",
            "\"reflecting\" for an acoustic mode",
        ],
    );
}
