//! One SPH step on the seed's ring scene (22,400 particles, fixed h = 0.01, about 50
//! neighbours), on 1 and 2 threads. Criterion reports particle-updates per second
//! (`Throughput::Elements` = particles per step); the mean neighbour count is printed.
//!
//! Run: `cargo bench -p roche-sph`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roche_scene::Scene;
use roche_sph::Simulation;

const SEED_SCENE: &str = include_str!("../../scenarios/ring-spreading.toml");

fn step(c: &mut Criterion) {
    let scene = Scene::parse(SEED_SCENE, "scenarios/ring-spreading.toml", &[]).expect("seed scene");
    let mut group = c.benchmark_group("sph_step_ring_22400");
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        let mut sim = pool
            .install(|| Simulation::new(&scene))
            .expect("seed scene builds");
        eprintln!(
            "{} particles, mean neighbours {:.1}, dt {:.3e}",
            sim.len(),
            sim.mean_neighbours(),
            sim.dt_next()
        );
        group.throughput(Throughput::Elements(sim.len() as u64));
        group.bench_function(format!("threads={threads}"), |b| {
            b.iter(|| pool.install(|| sim.step(sim.dt_next()).expect("step")))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = step
}
criterion_main!(benches);
