//! The memory a run will need, checked against what the machine has before anything is
//! allocated: a mesh or a particle count too large for the machine is refused with the
//! estimate, not met with an allocation failure and a backtrace.

use roche_scene::Scene;

/// Bytes per grid cell at run time (fields, both stages of the integrator, faces and
/// fluxes, diagnostics): measured as the peak resident size's growth from 256 × 512 to
/// 512 × 1024 cells of `keplerian-disk.toml`, 393 bytes per cell, rounded up.
const GRID_BYTES_PER_CELL: f64 = 400.0;

/// Bytes per SPH particle at run time (state, forces, the cell list and neighbour lists of
/// ~20 neighbours): measured as the peak resident size's growth from 22,400 to 89,600
/// particles of `ring-spreading.toml`, 321 bytes per particle, with room for the larger
/// neighbour lists of variable smoothing.
const SPH_BYTES_PER_PARTICLE: f64 = 500.0;

/// The run's estimated peak memory (bytes) and what it counts.
pub fn estimate(scene: &Scene) -> (f64, String) {
    if let Some(grid) = &scene.grid {
        let (a, b) = grid.mesh.cells();
        let cells = a as f64 * b as f64;
        return (
            cells * GRID_BYTES_PER_CELL,
            format!("{a} x {b} cells at about {GRID_BYTES_PER_CELL} bytes each"),
        );
    }
    let laid = scene.sph.as_ref().map_or(0, |s| s.particles);
    let added = [
        scene.stream.as_ref().and_then(|s| s.particles),
        scene.source.as_ref().and_then(|s| s.particles),
    ]
    .into_iter()
    .flatten()
    .sum::<usize>();
    let n = (laid + added) as f64;
    (
        n * SPH_BYTES_PER_PARTICLE,
        format!("{n} particles at most, at about {SPH_BYTES_PER_PARTICLE} bytes each"),
    )
}

/// The memory the machine has available now (bytes): `MemAvailable` of `/proc/meminfo`;
/// `None` where that cannot be read (the check is then skipped).
pub fn available() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

/// Refuses a run whose estimate exceeds the memory available, naming both.
pub fn check(scene: &Scene, origin: &str) -> Result<(), String> {
    let (need, what) = estimate(scene);
    match available() {
        Some(have) if need > have => Err(format!(
            "{origin}: the run needs about {:.1} GB ({what}) and this machine has {:.1} GB \
             available: reduce the resolution",
            need / 1e9,
            have / 1e9
        )),
        _ => Ok(()),
    }
}
