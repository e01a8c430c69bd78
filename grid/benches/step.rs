//! One step of the 2-D polar Keplerian disk of `scenarios/keplerian-disk.toml`: 256 × 512
//! cells on r ∈ [0.4, 2.5], piecewise-linear reconstruction (van Leer), SSP-RK2 (two
//! stages), with Osher's and the HLLC flux, isothermal and adiabatic (γ = 1.4), on 1 and 2
//! threads. Criterion reports cell-updates per second (`Throughput::Elements` = interior
//! cells per step; a step is both stages) — the unit of the Athena++ and FARGO3D figures the
//! issue compares with. `osher-isothermal-oa` adds orbital advection (its two half-step
//! shifts cost per step; the gain is in the longer step, see `roche validate
//! orbital-advection`), and `blondin-256x512` is `scenarios/blondin-2000.toml` at the same
//! cell count: the corotating frame, the whole tidal field, absorbing edges and orbital
//! advection.
//!
//! Run: `cargo bench -p roche-grid`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roche_grid::Simulation;
use roche_scene::Scene;

const DISK: &str = include_str!("../../scenarios/keplerian-disk.toml");
const BLONDIN: &str = include_str!("../../scenarios/blondin-2000.toml");

fn step(c: &mut Criterion) {
    let cases: [(&str, &str, &[&str]); 6] = [
        ("osher-isothermal", DISK, &["grid.riemann=\"osher\""]),
        (
            "osher-isothermal-oa",
            DISK,
            &["grid.riemann=\"osher\"", "grid.orbital_advection=true"],
        ),
        (
            "blondin-256x512",
            BLONDIN,
            &["grid.mesh.n_r=256", "grid.mesh.n_phi=512"],
        ),
        ("hllc-isothermal", DISK, &["grid.riemann=\"hllc\""]),
        (
            "osher-adiabatic",
            DISK,
            &[
                "grid.riemann=\"osher\"",
                "eos.kind=\"adiabatic\"",
                "eos.gamma=1.4",
            ],
        ),
        (
            "hllc-adiabatic",
            DISK,
            &[
                "grid.riemann=\"hllc\"",
                "eos.kind=\"adiabatic\"",
                "eos.gamma=1.4",
            ],
        ),
    ];
    let mut group = c.benchmark_group("grid_step_keplerian_256x512");
    for (name, text, set) in cases {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        let scene = Scene::parse(text, name, &set).expect("bench scene");
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("thread pool");
            let mut sim = pool
                .install(|| Simulation::new(&scene))
                .expect("disk scene builds");
            group.throughput(Throughput::Elements(sim.mesh().cells() as u64));
            group.bench_function(format!("{name}/threads={threads}"), |b| {
                b.iter(|| pool.install(|| sim.step(sim.dt_next()).expect("step")))
            });
        }
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = step
}
criterion_main!(benches);
