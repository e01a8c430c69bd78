//! roche-grid: the Eulerian half of roche — a second-order Godunov code on a polar (r, φ)
//! mesh with Osher's upwind flux, for inviscid spiral-shock disks (Sawada, Matsuda &
//! Hachisu 1986).
//!
//! Not built yet: this crate holds the place the grid solver takes in the workspace
//! (DESIGN.md), standing on `src/` beside `roche-sph` and never importing it. Scenes with a
//! `[grid]` section are refused by `roche-scene` until it exists.
