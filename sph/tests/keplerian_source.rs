//! The Keplerian source (`[source]`): particles are born at `⌊Ṁ t / m⌋` on circular orbits,
//! and with pressure and viscosity off stay on them; the mass budget closes.

use roche_potential::PointMass;
use roche_scene::Timestepping;
use roche_sph::{
    ExternalGravity, KeplerianSource, OpenBoundaries, Particles, Physics, Simulation, Sinks,
    SmoothingLength, ViscosityForm,
};

/// Free particles fed at `r = 0.2 ± 0.02` about a unit point mass, their speed `speed_factor`
/// times the source's.
fn fed(speed_factor: f64) -> (Simulation, KeplerianSource) {
    let source = KeplerianSource {
        mdot: 1e-3,
        particle_mass: 2e-6,
        radius: 0.2,
        half_width: 0.02,
        gm: speed_factor * speed_factor,
        h: 0.01,
    };
    let physics = Physics {
        gravity: ExternalGravity::PointMass(PointMass::new(1.0)),
        sound_speed: 0.02,
        pressure: false,
        viscosity: ViscosityForm::None,
        smoothing: SmoothingLength::Fixed,
        courant: 0.3,
        force_factor: 0.25,
        timestepping: Timestepping::Global,
    };
    let boundaries = OpenBoundaries {
        stream: None,
        source: Some(source),
        sinks: Sinks::default(),
    };
    let sim = Simulation::with_boundaries(Particles::default(), physics, boundaries).unwrap();
    (sim, source)
}

/// The largest `|r − r_birth| / r_birth` after two orbits at r = 0.2, and the budget residual.
fn radial_excursion(speed_factor: f64) -> (f64, f64, usize) {
    let (mut sim, source) = fed(speed_factor);
    let t_end = 2.0 * std::f64::consts::TAU * 0.2f64.powf(1.5);
    sim.run_until(t_end).unwrap();
    let p = sim.particles().in_id_order();
    let worst = (0..p.x.len()).fold(0.0f64, |w, k| {
        let [x0, y0, ..] = source.particle(k as u64);
        let r0 = x0.hypot(y0);
        w.max((p.x[k].hypot(p.y[k]) - r0).abs() / r0)
    });
    let budget = sim.mass_budget();
    let on_mesh: f64 = p.mass.iter().sum();
    let closure = (on_mesh + budget.accreted + budget.lost - budget.initial - budget.injected)
        .abs()
        / budget.injected;
    (worst, closure, p.x.len())
}

#[test]
fn particles_are_born_on_circular_orbits_and_stay_there() {
    let (worst, closure, n) = radial_excursion(1.0);
    eprintln!("circular: {n} particles, radial excursion {worst:.3e}, budget {closure:.1e}");
    // ⌊Ṁ t / m⌋ particles, all still present (t = 1.124, two orbits at r = 0.2).
    let t_end = 2.0 * std::f64::consts::TAU * 0.2f64.powf(1.5);
    assert_eq!(n, (1e-3 * t_end / 2e-6).floor() as usize);
    // KDK with the force limit dt = 0.25 (h/g)^{1/2}: (Ω dt)² ≈ 3e-3 per step in phase, a
    // far smaller radial error; 0.5 % bounds it.
    assert!(worst < 5e-3, "radial excursion {worst:e}");
    assert!(closure < 1e-12, "budget closure {closure:e}");
    // Control: 10 % below the circular speed the orbits are eccentric (e ≈ 0.19): the
    // radial excursion is tens of per cent and the bound fails.
    let (worst, ..) = radial_excursion(0.9);
    eprintln!("sub-Keplerian control: radial excursion {worst:.3}");
    assert!(worst > 0.1, "sub-Keplerian control moved only {worst:e}");
}
