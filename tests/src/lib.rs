//! roche-tests: tests that cross crate boundaries (a solver measured by the shared
//! diagnostics; later, the grid and SPH solvers against each other). The tests are in
//! `tests/tests/`; the `roche` binary's own tests are in `scenarios/tests/`.
