//! Momentum conservation of the SPH pair forces, and thread-count independence.
//!
//! Pair forces are antisymmetric and along the line of centres (Murray 1996, §3), so the
//! total linear momentum (no external force) and the angular momentum (central external
//! force) change only by round-off. Each assertion's tolerance is a few hundred ulps of the
//! summed magnitudes, far below any physical effect yet far above the round-off floor.

use roche_potential::PointMass;
use roche_sph::viscosity::{LinearNoSwitch, Monaghan, RadialLinear};
use roche_sph::{ExternalGravity, Particles, Physics, Simulation, SmoothingLength, ViscosityForm};

/// A deterministic pseudo-random generator (SplitMix64), so the test needs no dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Random particles in an annulus with random masses and velocities: disordered on purpose.
fn random_particles(n: usize, seed: u64) -> Particles {
    let mut rng = Rng(seed);
    let mut p = Particles::with_capacity(n);
    for _ in 0..n {
        let r = 0.6 + 0.5 * rng.next();
        let phi = std::f64::consts::TAU * rng.next();
        let v = r.powf(-0.5);
        let (vr, vt) = (
            0.1 * (rng.next() - 0.5),
            v * (1.0 + 0.2 * (rng.next() - 0.5)),
        );
        let (s, c) = phi.sin_cos();
        p.push(
            r * c,
            r * s,
            vr * c - vt * s,
            vr * s + vt * c,
            1e-4 * (0.5 + rng.next()),
            0.04 * (0.8 + 0.4 * rng.next()),
        );
    }
    p
}

fn physics(
    gravity: Option<PointMass>,
    viscosity: ViscosityForm,
    smoothing: SmoothingLength,
) -> Physics {
    Physics {
        gravity: gravity.map_or(ExternalGravity::None, ExternalGravity::PointMass),
        sound_speed: 0.05,
        pressure: true,
        viscosity,
        smoothing,
        courant: 0.3,
        force_factor: 0.25,
        timestepping: roche_scene::Timestepping::Global,
    }
}

fn totals(p: &Particles) -> ([f64; 2], f64, f64) {
    let mut px = 0.0;
    let mut py = 0.0;
    let mut l = 0.0;
    let mut scale = 0.0;
    for i in 0..p.len() {
        px += p.mass[i] * p.vx[i];
        py += p.mass[i] * p.vy[i];
        l += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]);
        scale += p.mass[i] * p.vx[i].hypot(p.vy[i]);
    }
    ([px, py], l, scale)
}

/// The three forms with a pair force; the radial one (Whitehurst's ν ∝ r^{−3/2}) has a ζ that
/// differs between the two particles of most pairs, so the pair mean is what keeps Π_ab
/// symmetric.
const FORMS: [ViscosityForm; 3] = [
    ViscosityForm::Linear(LinearNoSwitch {
        zeta: 1.0,
        eta: 0.1,
    }),
    ViscosityForm::Radial(RadialLinear {
        nu1: 1e-4,
        index: -1.5,
        eta: 0.1,
    }),
    ViscosityForm::Monaghan(Monaghan {
        zeta: 1.0,
        beta: 2.0,
        eta: 0.1,
    }),
];

#[test]
fn linear_momentum_is_conserved_without_external_force() {
    for form in FORMS {
        for smoothing in [
            SmoothingLength::Fixed,
            SmoothingLength::Variable {
                h_factor: 1.2,
                h_max: f64::INFINITY,
            },
        ] {
            let mut sim = Simulation::from_particles(
                random_particles(2000, 7),
                physics(None, form, smoothing),
            )
            .unwrap();
            let (p0, _, scale) = totals(sim.particles());
            for _ in 0..50 {
                sim.step(sim.dt_next()).unwrap();
            }
            let (p1, _, _) = totals(sim.particles());
            let drift = (p1[0] - p0[0]).hypot(p1[1] - p0[1]) / scale;
            // 2000 particles × ~60 neighbours × 50 steps of sums: round-off ~1e-14.
            assert!(
                drift < 1e-13,
                "{form:?} {smoothing:?}: |ΔP|/Σ m|v| = {drift:e}"
            );
        }
    }
}

#[test]
fn angular_momentum_is_conserved_about_a_point_mass() {
    for form in FORMS {
        let mut sim = Simulation::from_particles(
            random_particles(2000, 11),
            physics(Some(PointMass::new(1.0)), form, SmoothingLength::Fixed),
        )
        .unwrap();
        let (_, l0, _) = totals(sim.particles());
        for _ in 0..50 {
            sim.step(sim.dt_next()).unwrap();
        }
        let (_, l1, _) = totals(sim.particles());
        let drift = ((l1 - l0) / l0).abs();
        assert!(drift < 1e-13, "{form:?}: |ΔL/L| = {drift:e}");
        // The disorder is large: viscosity really acted (the test is not vacuous).
        assert!(sim.dissipation_rate() > 0.0);
    }
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut sim = Simulation::from_particles(
                random_particles(3000, 3),
                physics(
                    Some(PointMass::new(1.0)),
                    FORMS[0],
                    SmoothingLength::Variable {
                        h_factor: 1.2,
                        h_max: f64::INFINITY,
                    },
                ),
            )
            .unwrap();
            for _ in 0..20 {
                sim.step(sim.dt_next()).unwrap();
            }
            (sim.particles().in_id_order(), sim.dissipation_rate())
        })
    };
    let (a, da) = run(1);
    let (b, db) = run(3);
    assert_eq!(a, b, "particle state differs between 1 and 3 threads");
    assert_eq!(da.to_bits(), db.to_bits());
}
