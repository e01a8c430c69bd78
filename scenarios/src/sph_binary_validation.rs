//! The SPH solver in the binary frame: `test-particle-precession`, `stream-ballistic` and
//! `mass-budget` (issue "SPH in the binary", items 2 and 3), each with its control.
//!
//! - **test-particle-precession**: pressure- and viscosity-free particles on one slightly
//!   eccentric orbit (e = 0.05) about the primary of a q = 0.1 binary, at r = 0.2, 0.3 and 0.38
//!   (inside r₃₁ = 0.466). In the azimuthal mean of the tide (`tidal_modes = [0]`) the apse
//!   of the ring, measured from the phase of the mass-weighted eccentricity vector in inertial
//!   axes over a quarter of the predicted precession period, turns at the dynamical rate of
//!   Hirose & Osaki (1990, PASJ 42, 135; the Laplace-coefficient form,
//!   [`roche_potential::Binary::dynamical_precession_rate`]), the secular rate of that mean.
//!   In the whole tide the rings precess faster (second-order action of the non-axisymmetric
//!   orders); there they are held to an independent RK4 integration of the same ring.
//!   Controls: the tide removed (no precession) and the tide roughly halved (q = 0.05), both
//!   measured against the q = 0.1 rate.
//! - **stream-ballistic**: stream particles with pressure and viscosity off, injected nearly at
//!   rest 0.001 a inside L1, leave along the Lubow & Shu (1975, ApJ 198, 383) direction and
//!   reach the pericentre of the ballistic L1 trajectory, which an independent RK4 integration
//!   of one test particle in the restricted three-body problem (written here from Newton's law,
//!   not from `roche-potential`'s accelerations) gives. Controls: the same stream at q = 0.2
//!   against the q = 0.1 references, and the trajectory with the Coriolis force left out.
//! - **mass-budget**: a stream-fed run with pressure, viscosity, an initial ring, accretion and
//!   the Roche-lobe sink: `on the mesh + accreted + lost = initial + injected` at every step to
//!   round-off, and in the run's `series.nc`. Controls: the same budget forgetting the accreted
//!   or the lost term.

use std::f64::consts::{FRAC_PI_2, TAU};
use std::path::Path;

use roche_diagnostics::{apsidal_precession, inertial_disc_eccentricity, total_mass};
use roche_io::{FigureValue, Summary};
use roche_potential::{Binary, KeplerElements};
use roche_scene::Scene;
use roche_sph::{ExternalGravity, Particles, Physics, Simulation, SmoothingLength, ViscosityForm};

use crate::Failure;
use crate::run::run_scene;
use crate::validate::{Bound, Pick, Target};

/// The radii of the precession rings (units of a), inside r₃₁ = 0.466 for q = 0.1.
const RING_RADII: [f64; 3] = [0.2, 0.3, 0.38];

/// The eccentricity of the rings.
const RING_ECCENTRICITY: f64 = 0.05;

const fn within_5_percent(figure: &'static str, why: &'static str) -> Target {
    Target {
        figure,
        pick: Pick::Value,
        bound: Bound::Within(0.95, 1.05),
        why,
    }
}

const fn within_2_percent(figure: &'static str, why: &'static str) -> Target {
    Target {
        figure,
        pick: Pick::Value,
        bound: Bound::Within(0.98, 1.02),
        why,
    }
}

pub(crate) const PRECESSION_TARGETS: &[Target] = &[
    within_5_percent(
        "r0.2.rate_ratio",
        "apsidal precession in the tide's azimuthal mean / Hirose & Osaki (1990) dynamical rate, r = 0.2, q = 0.1",
    ),
    within_5_percent("r0.3.rate_ratio", "the same at r = 0.3"),
    within_5_percent("r0.38.rate_ratio", "the same at r = 0.38"),
    within_2_percent(
        "r0.2.whole_tide.rk4_ratio",
        "whole tide: SPH ring / the same ring by RK4 in the inertial frame (secondary orbiting), r = 0.2",
    ),
    within_2_percent("r0.3.whole_tide.rk4_ratio", "the same at r = 0.3"),
    within_2_percent("r0.38.whole_tide.rk4_ratio", "the same at r = 0.38"),
    Target {
        figure: "r0.2.quarter_periods",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.0),
        why: "the apse turned through at least a quarter of a precession period",
    },
    Target {
        figure: "control_no_tide.r0.3.rate_ratio",
        pick: Pick::Value,
        bound: Bound::Outside(0.95, 1.05),
        why: "control, tide off (primary alone in the corotating frame): no precession, the 5% target fails",
    },
    Target {
        figure: "control_q0.05.r0.3.rate_ratio",
        pick: Pick::Value,
        bound: Bound::Outside(0.95, 1.05),
        why: "control, tide roughly halved (q = 0.05) against the q = 0.1 rate: the rate halves, the 5% target fails",
    },
    within_5_percent(
        "control_q0.05.r0.3.own_rate_ratio",
        "... while it matches its own q = 0.05 rate: the measurement follows the tide",
    ),
];

pub(crate) const STREAM_TARGETS: &[Target] = &[
    Target {
        figure: "launch_angle_error_degrees",
        pick: Pick::Value,
        bound: Bound::AtMost(1.0),
        why: "the stream leaves L1 along the Lubow & Shu (1975) angle to 1 degree",
    },
    Target {
        figure: "pericentre_ratio",
        pick: Pick::Value,
        bound: Bound::Within(0.98, 1.02),
        why: "first pericentre of the first stream particle / independent RK4 restricted three-body integration, within 2%",
    },
    Target {
        figure: "control_q0.2.pericentre_ratio",
        pick: Pick::Value,
        bound: Bound::Outside(0.98, 1.02),
        why: "control: the stream of q = 0.2 against the q = 0.1 trajectory fails the 2% target",
    },
    Target {
        figure: "control_no_coriolis.launch_angle_error_degrees",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.0),
        why: "control: without the Coriolis force the gas falls along the line of centres and misses the angle",
    },
    Target {
        figure: "control_no_coriolis.pericentre_ratio",
        pick: Pick::Value,
        bound: Bound::Outside(0.98, 1.02),
        why: "control: without the Coriolis force the pericentre is not the ballistic one",
    },
];

pub(crate) const BUDGET_TARGETS: &[Target] = &[
    Target {
        figure: "step_residual",
        pick: Pick::Value,
        bound: Bound::AtMost(1e-12),
        why: "on the mesh + accreted + lost = initial + injected at every step, to round-off (compensated sums)",
    },
    Target {
        figure: "series_residual",
        pick: Pick::Value,
        bound: Bound::AtMost(1e-12),
        why: "the same from the columns of the run's series.nc",
    },
    Target {
        figure: "mass_accreted",
        pick: Pick::Value,
        bound: Bound::AtLeast(1e-6),
        why: "the accretion sink acted (the check is not vacuous)",
    },
    Target {
        figure: "mass_lost",
        pick: Pick::Value,
        bound: Bound::AtLeast(1e-6),
        why: "the lobe sink acted (the check is not vacuous)",
    },
    Target {
        figure: "control_forgets_accreted.step_residual",
        pick: Pick::Value,
        bound: Bound::AtLeast(1e-6),
        why: "control: a sink that does not count the accreted mass breaks the budget",
    },
    Target {
        figure: "control_forgets_lost.step_residual",
        pick: Pick::Value,
        bound: Bound::AtLeast(1e-6),
        why: "control: a sink that does not count the lost mass breaks the budget",
    },
];

fn numerical(e: impl std::fmt::Display) -> Failure {
    Failure::Numerical(e.to_string())
}

fn user(e: impl std::fmt::Display) -> Failure {
    Failure::User(e.to_string())
}

/// What one precession ring measured.
struct Precession {
    /// Fitted inertial apsidal rate (units of Ω_orb).
    rate: f64,
    /// Its standard error.
    rate_error: f64,
    /// Angle turned (radians).
    turned: f64,
}

/// Test particles on one Kepler ellipse about the primary (semi-major axis `r`, e = 0.05,
/// periastron on +x, spread evenly in true anomaly), in the tide of `tidal_modes` (`None`:
/// whole), followed for `duration` with `steps_per_orbit` steps of their Kepler period.
fn precession_ring(
    q: f64,
    tidal_modes: Option<&[usize]>,
    r: f64,
    particles: usize,
    steps_per_orbit: f64,
    duration: f64,
) -> Result<Precession, Failure> {
    let b = Binary::new(q).map_err(user)?;
    let gm = b.m1();
    let physics = Physics {
        gravity: ExternalGravity::binary(b, tidal_modes),
        sound_speed: 0.0,
        pressure: false,
        viscosity: ViscosityForm::None,
        smoothing: SmoothingLength::Fixed,
        courant: 0.3,
        force_factor: 0.25,
        timestepping: roche_scene::Timestepping::Global,
    };
    // dt = f (h/|a|)^{1/2} with |a| ≈ Ω_K² r: Ω_K dt = f (h/r)^{1/2} = 2π / steps_per_orbit.
    let h = r * (TAU / (steps_per_orbit * physics.force_factor)).powi(2);
    let mut p = Particles::with_capacity(particles);
    for j in 0..particles {
        let nu = TAU * j as f64 / particles as f64;
        let ([x, y], [vx, vy]) =
            KeplerElements::new(gm, r, RING_ECCENTRICITY, 0.0, nu, true).to_state();
        // At t = 0 the axes coincide: the canonical momentum is the inertial velocity.
        p.push(x, y, vx, vy, 1.0 / particles as f64, h);
    }
    let mut sim = Simulation::from_particles(p, physics).map_err(user)?;
    let samples = 400;
    let (mut times, mut longitudes) = (Vec::new(), Vec::new());
    for k in 0..=samples {
        let t = duration * k as f64 / samples as f64;
        sim.run_until(t).map_err(numerical)?;
        let s = sim.particles();
        let e = inertial_disc_eccentricity(gm, &s.x, &s.y, &s.vx, &s.vy, &s.mass, sim.time());
        times.push(sim.time());
        longitudes.push(e.longitude_of_periastron);
    }
    let fit = apsidal_precession(&times, &longitudes);
    Ok(Precession {
        rate: fit.rate,
        rate_error: fit.rate_error,
        turned: fit.angle_turned,
    })
}

/// The same ring integrated independently: RK4 in the non-rotating frame about the primary,
/// with the secondary moving on its orbit `(cos t, sin t)` (Newton's law and the primary's
/// acceleration `μ₂ ŝ`, not `roche-potential`'s fields), `steps_per_orbit` steps of the
/// ring's Kepler period, sampled and fitted as the SPH ring.
fn inertial_ring_rate(
    q: f64,
    r: f64,
    particles: usize,
    steps_per_orbit: f64,
    duration: f64,
) -> f64 {
    let (mu1, mu2) = (1.0 / (1.0 + q), q / (1.0 + q));
    let accel = |t: f64, x: f64, y: f64| {
        let (sy, sx) = t.sin_cos();
        let r3 = (x * x + y * y).powf(1.5);
        let (dx, dy) = (x - sx, y - sy);
        let d3 = (dx * dx + dy * dy).powf(1.5);
        [
            -mu1 * x / r3 - mu2 * dx / d3 - mu2 * sx,
            -mu1 * y / r3 - mu2 * dy / d3 - mu2 * sy,
        ]
    };
    let f = |t: f64, s: State| {
        let [ax, ay] = accel(t, s[0], s[1]);
        [s[2], s[3], ax, ay]
    };
    let add = |a: State, k: State, h: f64| -> State { std::array::from_fn(|i| a[i] + h * k[i]) };
    let mut ring: Vec<State> = (0..particles)
        .map(|j| {
            let nu = TAU * j as f64 / particles as f64;
            let ([x, y], [vx, vy]) =
                KeplerElements::new(mu1, r, RING_ECCENTRICITY, 0.0, nu, true).to_state();
            [x, y, vx, vy]
        })
        .collect();
    let samples = 400;
    let per_sample = ((duration / samples as f64)
        / (TAU / (mu1 / r.powi(3)).sqrt() / steps_per_orbit))
        .ceil() as usize;
    let dt = duration / (samples * per_sample) as f64;
    let mass = vec![1.0 / particles as f64; particles];
    let (mut times, mut longitudes) = (Vec::new(), Vec::new());
    for k in 0..=samples {
        if k > 0 {
            for s in &mut ring {
                let mut t = (k - 1) as f64 * duration / samples as f64;
                for _ in 0..per_sample {
                    let k1 = f(t, *s);
                    let k2 = f(t + 0.5 * dt, add(*s, k1, 0.5 * dt));
                    let k3 = f(t + 0.5 * dt, add(*s, k2, 0.5 * dt));
                    let k4 = f(t + dt, add(*s, k3, dt));
                    *s = std::array::from_fn(|i| {
                        s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
                    });
                    t += dt;
                }
            }
        }
        let col = |i: usize| ring.iter().map(|s| s[i]).collect::<Vec<f64>>();
        let e = inertial_disc_eccentricity(mu1, &col(0), &col(1), &col(2), &col(3), &mass, 0.0);
        times.push(k as f64 * duration / samples as f64);
        longitudes.push(e.longitude_of_periastron);
    }
    apsidal_precession(&times, &longitudes).rate
}

/// `test-particle-precession` (see the module documentation).
///
/// The dynamical rate is the secular precession in the azimuthal mean of the tide (`m = 0`),
/// so the target rings feel `gravity.tidal_modes = [0]`. In the whole tide test particles
/// precess faster (by 11, 31 and 51 % at r = 0.2, 0.3, 0.38 for q = 0.1, measured alike by
/// the SPH rings and by the RK4 rings: the non-axisymmetric orders act at second order,
/// strongly as the 3:1 resonance nears): those rings are held to the independent RK4
/// integration of the same ring in the inertial frame instead.
pub fn precession_figures(quick: bool, _dir: &Path) -> Result<Summary, Failure> {
    let q = 0.1;
    let b = Binary::new(q).map_err(user)?;
    // Quick: 8 particles, 1000 steps per orbit, a quarter period (+5 %, so that a rate a few
    // per cent low still turns a quarter); full: 64, 2000, a half.
    // The leapfrog's own retrograde precession, ~Ω_K (Ω_K dt)²/24, is 1.4 % of the rate at
    // r = 0.2 with 1000 steps (it falls as r³ against the tidal rate).
    let (n, steps, periods) = if quick {
        (8, 1000.0, 0.2625)
    } else {
        (64, 2000.0, 0.5)
    };
    let mut s = Summary::new();
    s.push("q", q, "1", "mass ratio M2/M1");
    s.push(
        "eccentricity",
        RING_ECCENTRICITY,
        "1",
        "eccentricity of the rings",
    );
    s.push("particles", n as i64, "1", "test particles per ring");
    s.push(
        "steps_per_orbit",
        steps,
        "1",
        "time steps per Kepler period of the ring",
    );
    for r in RING_RADII {
        let predicted = b.dynamical_precession_rate(r);
        let duration = periods * TAU / predicted;
        let m = precession_ring(q, Some(&[0]), r, n, steps, duration)?;
        let key = |k: &str| format!("r{r}.{k}");
        s.push(
            key("predicted_rate"),
            predicted,
            "Omega_orb",
            "dynamical precession rate, Hirose & Osaki (1990), Laplace-coefficient form",
        );
        s.push(
            key("measured_rate"),
            m.rate,
            "Omega_orb",
            "slope of the inertial longitude of the mass-weighted eccentricity vector, tide m = 0",
        );
        s.push(
            key("measured_rate_error"),
            m.rate_error,
            "Omega_orb",
            "standard error of that slope",
        );
        s.push(
            key("rate_ratio"),
            m.rate / predicted,
            "1",
            "measured / predicted",
        );
        s.push(
            key("quarter_periods"),
            m.turned / FRAC_PI_2,
            "1",
            "angle the apse turned, in quarter turns",
        );
        let whole = precession_ring(q, None, r, n, steps, duration)?;
        let rk4 = inertial_ring_rate(q, r, n, steps, duration);
        s.push(
            key("whole_tide.measured_rate"),
            whole.rate,
            "Omega_orb",
            "the same ring in the whole tide",
        );
        s.push(
            key("whole_tide.rate_ratio"),
            whole.rate / predicted,
            "1",
            "whole tide / the dynamical (m = 0) rate",
        );
        s.push(
            key("whole_tide.rk4_rate"),
            rk4,
            "Omega_orb",
            "the same ring by RK4 in the inertial frame with the secondary orbiting",
        );
        s.push(
            key("whole_tide.rk4_ratio"),
            whole.rate / rk4,
            "1",
            "SPH / RK4, whole tide",
        );
    }
    let r = 0.3;
    let predicted = b.dynamical_precession_rate(r);
    let duration = periods * TAU / predicted;
    let none = precession_ring(q, Some(&[]), r, n, steps, duration)?;
    s.push(
        "control_no_tide.r0.3.measured_rate",
        none.rate,
        "Omega_orb",
        "control, tide off: the integrator's own precession",
    );
    s.push(
        "control_no_tide.r0.3.rate_ratio",
        none.rate / predicted,
        "1",
        "control, tide off, / the q = 0.1 rate",
    );
    let half = Binary::new(0.05).map_err(user)?;
    let halved = precession_ring(0.05, Some(&[0]), r, n, steps, duration)?;
    s.push(
        "control_q0.05.r0.3.measured_rate",
        halved.rate,
        "Omega_orb",
        "control, q = 0.05, tide m = 0",
    );
    s.push(
        "control_q0.05.r0.3.rate_ratio",
        halved.rate / predicted,
        "1",
        "control, q = 0.05, / the q = 0.1 rate",
    );
    s.push(
        "control_q0.05.r0.3.own_rate_ratio",
        halved.rate / half.dynamical_precession_rate(r),
        "1",
        "control, q = 0.05, / its own dynamical rate",
    );
    Ok(s)
}

/// The scene of the ballistic stream at mass ratio `q`.
fn ballistic_scene(q: f64, t_end: f64) -> String {
    format!(
        r#"name = "stream-ballistic"
description = "pressure- and viscosity-free stream particles from just inside L1"
[gravity]
kind = "binary"
q = {q}
[disk]
profile = "empty"
[eos]
kind = "isothermal"
sound_speed = 0.01
pressure = false
[viscosity]
kind = "none"
[sph]
particles = 1
rings = 1
h = 0.001
accretion_radius = 0.02
[stream]
speed = 0.002
mdot = 1e-6
particle_mass = 1e-8
spread = 0.0
offset = 0.001
[run]
t_end = {t_end}
snapshots = 1
"#
    )
}

/// A state `[x, y, v_x, v_y]` in the corotating frame about the primary.
type State = [f64; 4];

/// The restricted three-body problem about the primary (secondary at (1, 0), Ω = 1), from
/// Newton's law: both stars' pull, the primary's acceleration (−μ₂ x̂), the centrifugal
/// force and, if `coriolis`, the Coriolis force −2 ẑ × v.
fn three_body(mu2: f64, coriolis: bool, [x, y, vx, vy]: State) -> State {
    let mu1 = 1.0 - mu2;
    let r3 = (x * x + y * y).powf(1.5);
    let d3 = ((x - 1.0) * (x - 1.0) + y * y).powf(1.5);
    let c = if coriolis { 2.0 } else { 0.0 };
    [
        vx,
        vy,
        -mu1 * x / r3 - mu2 * (x - 1.0) / d3 - mu2 + x + c * vy,
        -mu1 * y / r3 - mu2 * y / d3 + y - c * vx,
    ]
}

/// What a trajectory from L1 gives: its first pericentre about the primary and its direction
/// (degrees from −x̂ towards +ŷ) seen from L1 over the annulus 0.015–0.025 a about L1.
struct Trajectory {
    pericentre: f64,
    launch_angle: f64,
}

/// Mean angle `atan2(y, −(x − b₁))` (degrees) of the points within 0.015–0.025 of L1.
fn launch_angle(l1: f64, points: impl Iterator<Item = [f64; 2]>) -> (f64, usize) {
    let (mut sum, mut n) = (0.0, 0);
    for [x, y] in points {
        let d = (x - l1).hypot(y);
        if (0.015..=0.025).contains(&d) {
            sum += y.atan2(-(x - l1)).to_degrees();
            n += 1;
        }
    }
    (sum / n as f64, n)
}

/// RK4 (dt = 1e-5) from `start` to the first pericentre; the launch angle from every step.
fn reference_trajectory(mu2: f64, l1: f64, coriolis: bool, start: State) -> Trajectory {
    let dt = 1e-5;
    let f = |s: State| three_body(mu2, coriolis, s);
    let add = |a: State, k: State, h: f64| -> State { std::array::from_fn(|i| a[i] + h * k[i]) };
    let mut s = start;
    let mut r_min = f64::INFINITY;
    let mut path = Vec::new();
    for _ in 0..2_000_000 {
        let k1 = f(s);
        let k2 = f(add(s, k1, 0.5 * dt));
        let k3 = f(add(s, k2, 0.5 * dt));
        let k4 = f(add(s, k3, dt));
        s = std::array::from_fn(|i| s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        path.push([s[0], s[1]]);
        let r = s[0].hypot(s[1]);
        if r < r_min {
            r_min = r;
        } else if r > 1.2 * r_min || r < 1e-3 {
            break;
        }
    }
    Trajectory {
        pericentre: r_min,
        launch_angle: launch_angle(l1, path.into_iter()).0,
    }
}

/// The SPH stream of `q`: the first particle's first pericentre, and the launch angle of all
/// particles at that moment, with the particle's launch state.
fn sph_stream(q: f64, t_end: f64) -> Result<(Trajectory, State, usize), Failure> {
    let scene = Scene::parse(&ballistic_scene(q, t_end), "stream-ballistic", &[]).map_err(user)?;
    let mut sim = Simulation::new(&scene).map_err(user)?;
    let stream = sim.boundaries().stream.ok_or_else(|| user("no stream"))?;
    let [x0, y0, px0, py0] = stream.particle(0);
    let start = [x0, y0, px0 + y0, py0 - x0];
    let l1 = Binary::new(q).map_err(user)?.l1();
    let mut r_min = f64::INFINITY;
    while sim.time() < t_end {
        sim.step_towards(t_end).map_err(numerical)?;
        let p = sim.particles();
        let Some(i) = p.id.iter().position(|&id| id == 0) else {
            continue;
        };
        let budget = sim.mass_budget();
        if budget.accreted_particles + budget.lost_particles > 0 {
            return Err(numerical(
                "a stream particle left before the first pericentre",
            ));
        }
        let r = p.x[i].hypot(p.y[i]);
        if r < r_min {
            r_min = r;
        } else if r > 1.2 * r_min {
            let (angle, n) = launch_angle(l1, (0..p.len()).map(|k| [p.x[k], p.y[k]]));
            return Ok((
                Trajectory {
                    pericentre: r_min,
                    launch_angle: angle,
                },
                start,
                n,
            ));
        }
    }
    Err(numerical(format!(
        "the first stream particle did not pass pericentre by t = {t_end}"
    )))
}

/// `stream-ballistic` (see the module documentation).
/// One size for both forms: the stream reaches its first pericentre in ~2.5 time units and a
/// few thousand steps.
pub fn stream_figures(_quick: bool, _dir: &Path) -> Result<Summary, Failure> {
    let q = 0.1;
    let b = Binary::new(q).map_err(user)?;
    let lubow_shu = -b.stream_angle().to_degrees();
    let (sph, start, in_annulus) = sph_stream(q, 4.0)?;
    let reference = reference_trajectory(b.m2(), b.l1(), true, start);
    let mut s = Summary::new();
    s.push("q", q, "1", "mass ratio M2/M1");
    s.push(
        "lubow_shu_angle_degrees",
        lubow_shu,
        "deg",
        "Lubow & Shu (1975) stream angle from the line of centres",
    );
    s.push(
        "launch_angle_degrees",
        sph.launch_angle,
        "deg",
        "mean direction from L1 of the stream particles 0.015-0.025 a from L1",
    );
    s.push(
        "launch_particles",
        in_annulus as i64,
        "1",
        "stream particles in that annulus",
    );
    s.push(
        "launch_angle_error_degrees",
        (sph.launch_angle - lubow_shu).abs(),
        "deg",
        "|launch angle - Lubow & Shu angle|",
    );
    s.push(
        "reference_launch_angle_degrees",
        reference.launch_angle,
        "deg",
        "the same direction of the RK4 trajectory",
    );
    s.push(
        "pericentre",
        sph.pericentre,
        "a",
        "first pericentre of the first stream particle about the primary",
    );
    s.push(
        "reference_pericentre",
        reference.pericentre,
        "a",
        "first pericentre of the RK4 test particle (dt = 1e-5) from the same launch state",
    );
    s.push(
        "pericentre_ratio",
        sph.pericentre / reference.pericentre,
        "1",
        "SPH / RK4",
    );

    let (other, _, _) = sph_stream(0.2, 4.0)?;
    s.push(
        "control_q0.2.pericentre_ratio",
        other.pericentre / reference.pericentre,
        "1",
        "control: the q = 0.2 stream against the q = 0.1 reference",
    );
    s.push(
        "control_q0.2.launch_angle_error_degrees",
        (other.launch_angle - lubow_shu).abs(),
        "deg",
        "control: the q = 0.2 stream's angle against the q = 0.1 angle",
    );
    let lost = reference_trajectory(b.m2(), b.l1(), false, start);
    s.push(
        "control_no_coriolis.launch_angle_error_degrees",
        (lost.launch_angle - lubow_shu).abs(),
        "deg",
        "control: the trajectory without the Coriolis force",
    );
    s.push(
        "control_no_coriolis.pericentre_ratio",
        lost.pericentre / reference.pericentre,
        "1",
        "control: its pericentre / the ballistic one",
    );
    Ok(s)
}

/// The stream-fed scene of the budget problem.
fn budget_scene(t_end: f64) -> String {
    format!(
        r#"name = "mass-budget"
description = "a ring and an L1 stream with accretion and the Roche-lobe sink"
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
accretion_radius = 0.12
[stream]
speed = 0.05
mdot = 1e-4
particles = {n}
offset = 0.01
[run]
t_end = {t_end}
snapshots = 2
[output]
plots = false
"#,
        n = (600.0 * t_end) as usize
    )
}

/// `mass-budget` (see the module documentation).
pub fn budget_figures(quick: bool, dir: &Path) -> Result<Summary, Failure> {
    let t_end = if quick { 1.6 } else { 4.0 };
    let text = budget_scene(t_end);
    let scene = Scene::parse(&text, "mass-budget", &[]).map_err(user)?;
    let mut sim = Simulation::new(&scene).map_err(user)?;
    let (mut worst, mut no_accreted, mut no_lost) = (0.0f64, 0.0f64, 0.0f64);
    let (mut steps, mut max_particles) = (0u64, 0usize);
    while sim.time() < t_end {
        sim.step_towards(t_end).map_err(numerical)?;
        let b = sim.mass_budget();
        let on_mesh = total_mass(&sim.particles().mass);
        let total = b.initial + b.injected;
        worst = worst.max((on_mesh + b.accreted + b.lost - total).abs() / total);
        no_accreted = no_accreted.max((on_mesh + b.lost - total).abs() / total);
        no_lost = no_lost.max((on_mesh + b.accreted - total).abs() / total);
        steps += 1;
        max_particles = max_particles.max(sim.len());
    }
    let b = sim.mass_budget();
    let mut s = Summary::new();
    s.push("steps", steps as i64, "1", "steps checked");
    s.push(
        "step_residual",
        worst,
        "1",
        "max over steps of |M + M_acc + M_lost - M_0 - M_inj| / (M_0 + M_inj)",
    );
    s.push("mass_initial", b.initial, "M", "initial ring");
    s.push("mass_injected", b.injected, "M", "injected through L1");
    s.push("mass_accreted", b.accreted, "M", "accreted inside r = 0.12");
    s.push("mass_lost", b.lost, "M", "lost from the Roche lobe");
    s.push(
        "particles_injected",
        b.injected_particles as i64,
        "1",
        "stream particles injected",
    );
    s.push(
        "particles_accreted",
        b.accreted_particles as i64,
        "1",
        "particles accreted",
    );
    s.push(
        "particles_lost",
        b.lost_particles as i64,
        "1",
        "particles lost",
    );
    s.push(
        "max_particles",
        max_particles as i64,
        "1",
        "largest particle count",
    );
    s.push(
        "particle_capacity",
        sim.capacity() as i64,
        "1",
        "storage capacity at the end (grows by doubling)",
    );
    s.push(
        "control_forgets_accreted.step_residual",
        no_accreted,
        "1",
        "control: the budget without the accreted term",
    );
    s.push(
        "control_forgets_lost.step_residual",
        no_lost,
        "1",
        "control: the budget without the lost term",
    );

    // The same scene through `roche run`: the budget columns of series.nc close too.
    let run = run_scene(&scene, "mass-budget", &dir.join("run"), false)?;
    let series_residual = match run.summary.get("mass_budget_residual").map(|f| &f.value) {
        Some(FigureValue::Number(v)) => *v,
        _ => f64::NAN,
    };
    s.push(
        "series_residual",
        series_residual,
        "1",
        "mass_budget_residual of the run directory (series.nc samples)",
    );
    Ok(s)
}
