//! `block-shock`: can a shock overrun sleeping particles under block time steps?
//!
//! Two uniform isothermal slabs collide head-on at `±u`, Mach `u / c = 20`, the speed at
//! which the L1 stream of a cataclysmic variable strikes its disk. Behind the two shocks the
//! gas is at rest; each shock moves into its slab at `V_s = (−u + (u² + 4c²)^{1/2}) / 2`
//! (from the isothermal jump condition `w₁ w₂ = c²` in the shock's frame), so per unit
//! length of the interface the slabs feed `2 Σ₁ (u + V_s)` of mass per unit time into the
//! layer, each unit losing its kinetic energy `u²/2`:
//!
//! `E_diss(t) = Σ₁ (u + V_s) u² W t`
//!
//! for an interface of length `W`. The upstream particles see no gradient and sit on long
//! steps (`0.3 h / c`, in which the flow moves 6 h), while the shocked layer needs steps
//! hundreds of times shorter. With Saitoh & Makino's (2009, ApJ 697, L99) neighbour limiter
//! and waking, block steps dissipate what global steps do. Two controls: the limiter alone
//! (a sleeper shortens its step only when its own step ends), and neither; in both the
//! sleepers run into the layer late.
//!
//! The figures are the kinetic energy dissipated against the jump conditions (global steps)
//! and against the global run (block steps and the control), and the linear-momentum drift
//! `|ΔP_x| / Σ m |v_x|` (round-off with global steps).

use roche_io::Summary;
use roche_scene::Timestepping;
use roche_sph::viscosity::Monaghan;
use roche_sph::{ExternalGravity, Particles, Physics, Simulation, SmoothingLength, ViscosityForm};

use crate::Failure;

/// Lattice spacing, columns and rows: a 2 × 0.4 box of 8000 particles, `Σ₁ = 1`.
const SPACING: f64 = 0.01;
const COLUMNS: usize = 200;
const ROWS: usize = 40;
/// `h = H_FACTOR · (m / Σ)^{1/2}`: about 18 neighbours.
const H_FACTOR: f64 = 1.2;
/// Sound speed and collision speed of each slab (Mach 20).
const SOUND_SPEED: f64 = 1.0;
const SPEED: f64 = 20.0;

/// The two slabs on a staggered lattice, `x < 0` moving at `+u`, `x > 0` at `−u`.
fn slabs() -> Particles {
    let mut p = Particles::with_capacity(COLUMNS * ROWS);
    for j in 0..ROWS {
        for i in 0..COLUMNS {
            let x = -1.0 + (i as f64 + 0.5 + 0.5 * (j % 2) as f64) * SPACING;
            let y = (j as f64 + 0.5) * SPACING;
            let v = if x < 0.0 { SPEED } else { -SPEED };
            p.push(x, y, v, 0.0, SPACING * SPACING, H_FACTOR * SPACING);
        }
    }
    p
}

fn physics(timestepping: Timestepping) -> Physics {
    Physics {
        gravity: ExternalGravity::None,
        sound_speed: SOUND_SPEED,
        pressure: true,
        viscosity: ViscosityForm::Monaghan(Monaghan {
            zeta: 1.0,
            beta: 2.0,
            eta: 0.1,
        }),
        smoothing: SmoothingLength::Variable {
            h_factor: H_FACTOR,
            h_max: f64::INFINITY,
        },
        courant: 0.3,
        force_factor: 0.25,
        timestepping,
    }
}

/// Kinetic energy `Σ ½ m v²` and x-momentum `Σ m v_x` with its scale `Σ m |v_x|`.
fn energy_and_momentum(p: &Particles) -> (f64, f64, f64) {
    (0..p.len()).fold((0.0, 0.0, 0.0), |(e, px, scale), i| {
        let (vx, vy) = (p.vx[i], p.vy[i]);
        (
            e + 0.5 * p.mass[i] * (vx * vx + vy * vy),
            px + p.mass[i] * vx,
            scale + p.mass[i] * vx.abs(),
        )
    })
}

/// What one run measures at `t_end`.
struct Outcome {
    dissipated: f64,
    momentum_drift: f64,
    levels_used: usize,
    woken: u64,
}

/// How much of Saitoh & Makino's protection a block run has.
#[derive(Clone, Copy, PartialEq)]
enum Protection {
    LimiterAndWaking,
    LimiterOnly,
    None,
}

fn run(timestepping: Timestepping, protection: Protection, t_end: f64) -> Result<Outcome, Failure> {
    let fail = |e: String| Failure::User(format!("validation problem block-shock: {e}"));
    let mut sim = Simulation::from_particles(slabs(), physics(timestepping))
        .map_err(|e| fail(e.to_string()))?;
    match protection {
        Protection::LimiterAndWaking => {}
        Protection::LimiterOnly => sim.disable_waking(),
        Protection::None => sim.disable_neighbour_limiter(),
    }
    let (e0, p0, _) = energy_and_momentum(sim.particles());
    sim.run_until(t_end).map_err(|e| fail(e.to_string()))?;
    let (e, p, scale) = energy_and_momentum(sim.particles());
    Ok(Outcome {
        dissipated: e0 - e,
        momentum_drift: (p - p0).abs() / scale,
        levels_used: sim.level_histogram().iter().filter(|&&n| n > 0).count(),
        woken: sim.woken(),
    })
}

/// `block-shock`: global steps, block steps and the two controls, at
/// `t = 0.01` (`--quick`: 0.005), when each slab has fed 20 (10) columns into the layer.
pub fn figures(quick: bool) -> Result<Summary, Failure> {
    let t_end = if quick { 0.005 } else { 0.01 };
    let (u, c) = (SPEED, SOUND_SPEED);
    let shock_speed = 0.5 * (-u + (u * u + 4.0 * c * c).sqrt());
    let width = ROWS as f64 * SPACING;
    let jump = (u + shock_speed) * u * u * width * t_end;
    let global = run(Timestepping::Global, Protection::LimiterAndWaking, t_end)?;
    let block = run(Timestepping::Block, Protection::LimiterAndWaking, t_end)?;
    let limiter_only = run(Timestepping::Block, Protection::LimiterOnly, t_end)?;
    let control = run(Timestepping::Block, Protection::None, t_end)?;
    let mut out = Summary::new();
    out.push(
        "global.dissipation_over_jump",
        global.dissipated / jump,
        "1",
        "kinetic energy dissipated / Sigma1 (u + V_s) u^2 W t (isothermal jump conditions)",
    );
    out.push(
        "global.momentum_drift",
        global.momentum_drift,
        "1",
        "|P_x(t) - P_x(0)| / sum m |v_x|, global steps",
    );
    for (label, o, about) in [
        ("block", &block, "block steps"),
        (
            "control_limiter_only",
            &limiter_only,
            "block steps with the limiter, without waking",
        ),
        (
            "control",
            &control,
            "block steps without the limiter and waking",
        ),
    ] {
        out.push(
            format!("{label}.dissipation_over_global"),
            o.dissipated / global.dissipated,
            "1",
            format!("kinetic energy dissipated / that of global steps, {about}"),
        );
        out.push(
            format!("{label}.momentum_drift"),
            o.momentum_drift,
            "1",
            format!("|P_x(t) - P_x(0)| / sum m |v_x|, {about}"),
        );
        out.push(
            format!("{label}.levels_used"),
            o.levels_used as f64,
            "1",
            format!("levels on which particle-steps were taken, {about}"),
        );
    }
    out.push(
        "block.woken",
        block.woken as f64,
        "1",
        "sleepers woken early by a neighbour's short step",
    );
    Ok(out)
}
