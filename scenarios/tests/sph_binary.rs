//! The SPH solver in the binary frame: `roche validate --quick` passes
//! `test-particle-precession`, `stream-ballistic` and `mass-budget` (targets and controls),
//! and the mass-budget run directory's series.nc carries the budget columns.

mod common;

use common::quick_validation_passes;

#[test]
fn quick_sph_binary_validation_passes() {
    let dir = tempfile::tempdir().expect("tempdir");
    quick_validation_passes(
        dir.path(),
        &[
            "test-particle-precession",
            "stream-ballistic",
            "mass-budget",
        ],
    );
    let series = roche_io::Series::read(&dir.path().join("val/mass-budget/run/series.nc"))
        .expect("series.nc of the stream-fed run");
    let budget = series.budget.expect("budget columns");
    let last = series.time.len() - 1;
    assert!(budget.injected[last] > 0.0 && budget.accreted[last] > 0.0);
    assert!(budget.particles[last] > 0.0);
}
