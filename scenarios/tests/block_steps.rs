//! Block time steps: `roche validate --quick` passes `block-timesteps` (the thin-disk ring
//! spreads as with global steps; a 2 % weaker viscosity fails that agreement) and
//! `block-shock` (Mach-20 colliding slabs dissipate as with global steps; without Saitoh &
//! Makino's limiter and waking they do not).

mod common;

use common::quick_validation_passes;

#[test]
fn quick_block_step_validation_passes() {
    let dir = tempfile::tempdir().expect("tempdir");
    quick_validation_passes(dir.path(), &["block-timesteps", "block-shock"]);
}
