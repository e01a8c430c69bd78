//! The superhump science in the suite, in quick form (targets in `scenarios/src/validate.rs`):
//! - `superhump-growth`: a 2500-particle SPH disk over the 3:1 resonance of a q = 0.1 binary for
//!   12 orbits, whose eccentricity must grow and precess prograde below the dynamical rate,
//!   beside the same disk with the tide's m = 3 order removed, which must not;
//! - `superhump-viscosity`: the same disk for 10 orbits under ν ∝ r^n, n = 0, −3/2, 1/2 at equal
//!   ν(r₃₁) (ε within 20 %) and at a tenfold lower ν (the eccentric mode grows much more slowly).

mod common;
use common::quick_validation_passes;

#[test]
fn a_disk_over_the_resonance_turns_eccentric_and_one_without_it_does_not() {
    let dir = tempfile::tempdir().unwrap();
    quick_validation_passes(dir.path(), &["superhump-growth", "superhump-viscosity"]);
    for run in ["full_tide", "without_m3"] {
        let d = dir.path().join("val/superhump-growth").join(run);
        assert!(
            d.join("superhump.png").is_file(),
            "{run}: superhump.png missing"
        );
    }
}
