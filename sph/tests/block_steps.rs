//! Block time steps: thread-count independence, momentum drift and the level spread.
//!
//! With block steps the pair force between an active particle and an inactive neighbour is
//! applied at different times to the two, so momentum is conserved only to the truncation
//! error of the integration (not to round-off as with global steps, `conservation.rs`).

use roche_potential::PointMass;
use roche_scene::Timestepping;
use roche_sph::viscosity::LinearNoSwitch;
use roche_sph::{ExternalGravity, Particles, Physics, Simulation, SmoothingLength, ViscosityForm};

/// A cold Keplerian annulus `0.3 < r < 1.1` with a small random velocity scatter: the force
/// limit `dt ∝ r` spreads the particles over about two levels.
fn annulus(n: usize, seed: u64) -> Particles {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut p = Particles::with_capacity(n);
    for _ in 0..n {
        let r = (0.09 + (1.21 - 0.09) * next()).sqrt();
        let phi = std::f64::consts::TAU * next();
        let v = r.powf(-0.5);
        let (vr, vt) = (0.02 * (next() - 0.5), v * (1.0 + 0.02 * (next() - 0.5)));
        let (s, c) = phi.sin_cos();
        p.push(r * c, r * s, vr * c - vt * s, vr * s + vt * c, 1e-4, 0.04);
    }
    p
}

fn physics(timestepping: Timestepping) -> Physics {
    Physics {
        gravity: ExternalGravity::PointMass(PointMass::new(1.0)),
        sound_speed: 0.05,
        pressure: true,
        viscosity: ViscosityForm::Linear(LinearNoSwitch {
            zeta: 1.0,
            eta: 0.1,
        }),
        smoothing: SmoothingLength::Fixed,
        courant: 0.3,
        force_factor: 0.25,
        timestepping,
    }
}

fn angular_momentum(p: &Particles) -> f64 {
    (0..p.len()).fold(0.0, |l, i| {
        l + p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i])
    })
}

#[test]
fn block_results_do_not_depend_on_the_thread_count() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut sim =
                Simulation::from_particles(annulus(3000, 5), physics(Timestepping::Block)).unwrap();
            sim.run_until(0.3).unwrap();
            (sim.particles().in_id_order(), sim.dissipation_rate())
        })
    };
    let (a, da) = run(1);
    let (b, db) = run(3);
    assert_eq!(a, b, "particle state differs between 1 and 3 threads");
    assert_eq!(da.to_bits(), db.to_bits());
}

/// `|ΔL/L|` over one orbit at `r = 1` with block steps at time-step factors `f` (force) and
/// `1.2 f` (Courant), and the levels used.
fn orbit_drift(f: f64) -> (f64, usize) {
    let mut ph = physics(Timestepping::Block);
    ph.force_factor = f;
    ph.courant = 1.2 * f;
    let mut sim = Simulation::from_particles(annulus(3000, 9), ph).unwrap();
    let l0 = angular_momentum(sim.particles());
    sim.run_until(std::f64::consts::TAU).unwrap();
    let drift = ((angular_momentum(sim.particles()) - l0) / l0).abs();
    let used = sim.level_histogram().iter().filter(|&&n| n > 0).count();
    (drift, used)
}

#[test]
fn block_angular_momentum_drift_is_second_order() {
    let (coarse, used) = orbit_drift(0.25);
    let (fine, _) = orbit_drift(0.125);
    // dt_force ∝ r^{3/2} spans a factor ~5 over 0.3 < r < 1.1: at least three levels.
    assert!(used >= 3, "levels used: {used}");
    // The pair kicks of particles on different levels are applied at different times: an
    // O(dt²) error of the leapfrog, so halving every step divides the drift by 4 (measured
    // 1.13e-4 → 2.98e-5, ratio 3.8). A scheme that is only first order (inactive neighbours
    // not predicted, a kick missed) gives a ratio near 2 or a drift that does not fall.
    let ratio = coarse / fine;
    assert!(
        (3.0..5.0).contains(&ratio),
        "|ΔL/L| per orbit {coarse:e} → {fine:e} on halving dt: ratio {ratio}"
    );
    // And small: 1e-4 per orbit at the default factors.
    assert!(coarse < 3e-4, "|ΔL/L| per orbit = {coarse:e}");
}

/// A ring in the binary with an L1 stream, accretion and the lobe sink (the corotating drift,
/// injection on the level the newborn's own limit sets, and order-stable removal).
const STREAM_DISK: &str = r#"name = "block-stream"
[gravity]
kind = "binary"
q = 0.2
[disk]
profile = "gaussian-ring"
sigma0 = 0.01
r0 = 0.3
width = 0.02
[eos]
kind = "isothermal"
sound_speed = 0.02
[viscosity]
kind = "sph-linear"
zeta = 1.0
[sph]
particles = 600
rings = 8
smoothing = "variable"
h = 0.006
accretion_radius = 0.2
timestepping = "block"
[stream]
speed = 0.05
mdot = 1e-4
particles = 600
offset = 0.01
[run]
t_end = 1.0
snapshots = 1
"#;

#[test]
fn block_stream_disk_does_not_depend_on_the_thread_count() {
    let scene = roche_scene::Scene::parse(STREAM_DISK, "block-stream", &[]).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut sim = Simulation::new(&scene).unwrap();
            sim.run_until(0.5).unwrap();
            let b = sim.mass_budget();
            (
                sim.particles().in_id_order(),
                b.accreted.to_bits(),
                b.injected.to_bits(),
            )
        })
    };
    let (a, acc_a, inj_a) = run(1);
    let (b, acc_b, inj_b) = run(3);
    assert_eq!(a, b, "particle state differs between 1 and 3 threads");
    assert_eq!((acc_a, inj_a), (acc_b, inj_b));
    // Not vacuous: the stream injected particles (300 due by t = 0.5).
    assert!(f64::from_bits(inj_a) > 0.0);
}
