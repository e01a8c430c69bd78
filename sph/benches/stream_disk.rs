//! Block against global time steps on a stream-fed disk (`scenarios/stream-disk-bench.toml`:
//! 10,000 disk particles over 0.03 < r < 0.35 in the q = 3/17 binary, the L1 stream on),
//! side by side: the two schemes run the same 0.5 time units in alternation, `ROUNDS`
//! times each, on 1 and then 2 threads. Reported per scheme: the median wall time, physical
//! time per wall-second, particle-steps per second (per core), and for block steps the level
//! histogram; then the gain, global over block wall time, per round and its median.
//!
//! Run: `cargo bench -p roche-sph --bench stream_disk`.

use std::time::Instant;

use roche_scene::{Scene, Timestepping};
use roche_sph::Simulation;

const SCENE: &str = include_str!("../../scenarios/stream-disk-bench.toml");
const ROUNDS: usize = 3;

/// One run of the scene with `timestepping`: wall seconds, particle-steps, level histogram.
fn run(timestepping: Timestepping) -> (f64, u64, Vec<u64>) {
    let set = match timestepping {
        Timestepping::Global => "sph.timestepping=global",
        Timestepping::Block => "sph.timestepping=block",
    };
    let scene = Scene::parse(
        SCENE,
        "scenarios/stream-disk-bench.toml",
        &[set.to_string()],
    )
    .expect("scene");
    let mut sim = Simulation::new(&scene).expect("scene builds");
    let start = Instant::now();
    let mut particle_steps = 0u64;
    while sim.time() < scene.run.t_end {
        let n = sim.len() as u64;
        let before = sim.level_histogram().iter().sum::<u64>();
        sim.step_towards(scene.run.t_end).expect("step");
        particle_steps += match timestepping {
            Timestepping::Global => n,
            Timestepping::Block => sim.level_histogram().iter().sum::<u64>() - before,
        };
    }
    let wall = start.elapsed().as_secs_f64();
    (wall, particle_steps, sim.level_histogram().to_vec())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let t_end = 0.5;
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("thread pool");
        let (mut global, mut block) = (Vec::new(), Vec::new());
        let (mut steps_global, mut steps_block, mut levels) = (0, 0, Vec::new());
        for _ in 0..ROUNDS {
            let (w, s, _) = pool.install(|| run(Timestepping::Global));
            global.push(w);
            steps_global = s;
            let (w, s, l) = pool.install(|| run(Timestepping::Block));
            block.push(w);
            steps_block = s;
            levels = l;
        }
        let gains: Vec<f64> = global.iter().zip(&block).map(|(g, b)| g / b).collect();
        let (wg, wb) = (median(global), median(block));
        println!("stream_disk threads={threads}");
        for (label, wall, steps) in [("global", wg, steps_global), ("block", wb, steps_block)] {
            println!(
                "  {label:6}: {wall:.3} s median of {ROUNDS}, {:.4} time units per wall-second, \
                 {steps} particle-steps, {:.3e} particle-steps/s per core",
                t_end / wall,
                steps as f64 / wall / threads as f64
            );
        }
        let last = levels.iter().rposition(|&n| n > 0).map_or(0, |k| k + 1);
        println!(
            "  block levels (particle-steps on level k): {:?}",
            &levels[..last]
        );
        println!(
            "  gain (global / block wall time) per round {:?}, median {:.2}; particle-steps \
             saved {:.2}x",
            gains
                .iter()
                .map(|g| (g * 100.0).round() / 100.0)
                .collect::<Vec<_>>(),
            median(gains.clone()),
            steps_global as f64 / steps_block as f64
        );
    }
}
