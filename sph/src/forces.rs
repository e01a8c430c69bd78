//! The momentum equation (Murray 1996, eq. 2) with an external point-mass field, and the
//! time-step limits that come out of the same pass.
//!
//! ```text
//! dv_a/dt = -Σ_b m_b (P_a/Σ_a² + P_b/Σ_b² + Π_ab) ∇_a W̄_ab  -  G M r_a / |r_a|³
//! du_a/dt = ½ Σ_b m_b Π_ab (v_a - v_b)·∇_a W̄_ab            (viscous heating, ≥ 0)
//! ```
//!
//! When every particle has the same `h`, `W̄_ab = W(r_ab, h)`; otherwise the kernel gradient
//! is the mean of the two particles' (Hernquist & Katz 1989), which keeps the pair force
//! antisymmetric. The pressure term is isothermal, `P/Σ² = c²/Σ`, and is compiled out when
//! the scene switches pressure off; so is everything viscous when the viscosity is `none`.

use crate::density::PAR_MIN_LEN;
use crate::external::ExternalField;
use crate::kernel::Kernel;
use crate::neighbours::CellList;
use crate::viscosity::ArtificialViscosity;
use rayon::prelude::*;

/// Read-only particle fields the force pass needs (cell order).
pub(crate) struct ForceInputs<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    /// Velocities at which the viscous term is evaluated (the predicted v^{n+1}).
    pub vx: &'a [f64],
    pub vy: &'a [f64],
    pub mass: &'a [f64],
    pub h: &'a [f64],
    pub density: &'a [f64],
    /// Each particle's linear coefficient `ζ_a` when the viscosity form sets one per particle
    /// (`ArtificialViscosity::PER_PARTICLE`); empty otherwise.
    pub zeta: &'a [f64],
    /// Block steps: the particles evaluated, in increasing order (the others keep their
    /// outputs).
    pub active: Option<&'a [u32]>,
    /// Block steps: each particle's current step, for the neighbour limiter
    /// `dt_a ≤ NEIGHBOUR_STEP_RATIO · min_b dt_b` (Saitoh & Makino 2009, ApJ 697, L99).
    pub neighbour_step: Option<&'a [f64]>,
}

/// How many times longer than its shortest neighbour's a particle's step may be: two levels.
pub(crate) const NEIGHBOUR_STEP_RATIO: f64 = 4.0;

/// Per-particle results of the force pass.
pub(crate) struct ForceOutputs<'a> {
    pub ax: &'a mut [f64],
    pub ay: &'a mut [f64],
    /// Specific viscous heating rate `du/dt`.
    pub heating: &'a mut [f64],
    /// The particle's own step limit (Courant, force and, with block steps, neighbour).
    pub dt_limit: &'a mut [f64],
}

/// Constants of one force evaluation.
pub(crate) struct ForceParams<'a, V, G> {
    pub viscosity: V,
    pub sound_speed: f64,
    pub gravity: &'a G,
    pub courant: f64,
    pub force_factor: f64,
}

/// What the force pass reports besides the accelerations.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ForceSummary {
    /// The largest stable time step: min over particles of the Courant and force limits.
    pub dt: f64,
    /// Total neighbour count (pairs within the support, self excluded).
    pub neighbours: u64,
}

/// One particle's results of the force pass.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ParticleForce {
    pub ax: f64,
    pub ay: f64,
    /// Specific viscous heating rate `du/dt`.
    pub heating: f64,
    /// The particle's own step limit.
    pub dt: f64,
    /// Neighbours within the support, self excluded.
    pub neighbours: u64,
}

/// Minimum number of listed (active) particles per rayon task: the shortest levels hold
/// few particles, and their events must still split across the threads.
const LIST_MIN_LEN: usize = 16;

/// The acceleration, heating rate and time-step limit of particle `a` (cell order).
///
/// Generic over the kernel `K`, the viscosity form `V`, the external field `G`, whether
/// pressure is on and whether every particle has the same smoothing length, so each scene
/// runs a loop with no physics branches it does not need.
#[inline(always)]
fn particle_force<
    K: Kernel,
    V: ArtificialViscosity,
    G: ExternalField,
    const PRESSURE: bool,
    const UNIFORM_H: bool,
>(
    a: usize,
    inp: &ForceInputs<'_>,
    cells: &CellList,
    params: &ForceParams<'_, V, G>,
) -> ParticleForce {
    let c = params.sound_speed;
    let c2 = c * c;
    let visc = params.viscosity;
    let pressure_signal = if PRESSURE { c } else { 0.0 };
    let (xa, ya, vxa, vya, ha, rhoa) = (
        inp.x[a],
        inp.y[a],
        inp.vx[a],
        inp.vy[a],
        inp.h[a],
        inp.density[a],
    );
    let press_a = if PRESSURE { c2 / rhoa } else { 0.0 };
    let (mut ax, mut ay, mut du, mut mu_max) = (0.0, 0.0, 0.0, 0.0f64);
    let zeta_a = if V::PER_PARTICLE {
        inp.zeta[a]
    } else {
        visc.particle_zeta(xa, ya, ha, c)
    };
    let mut zeta_max = zeta_a;
    let mut count = 0u64;
    let mut dt_neighbour = f64::INFINITY;
    // Uniform h: one support for all. Otherwise the larger of the pair's supports; the
    // cell list is built for the largest h, so it covers every pair, and each particle searches
    // only as far as the largest support among its candidate cells.
    let s_a = K::SUPPORT * ha;
    let reach = if UNIFORM_H {
        s_a
    } else {
        s_a.max(cells.neighbour_reach(a, K::SUPPORT))
    };
    for range in cells.candidate_ranges_within(a, xa, ya, reach) {
        for b in range {
            let dx = xa - inp.x[b];
            let dy = ya - inp.y[b];
            let r2 = dx * dx + dy * dy;
            let (hbar, gr) = if UNIFORM_H {
                if r2 >= s_a * s_a {
                    continue;
                }
                (ha, K::grad_over_r(r2.sqrt(), ha))
            } else {
                let hb = inp.h[b];
                let s = K::SUPPORT * ha.max(hb);
                if r2 >= s * s {
                    continue;
                }
                let r = r2.sqrt();
                (
                    0.5 * (ha + hb),
                    0.5 * (K::grad_over_r(r, ha) + K::grad_over_r(r, hb)),
                )
            };
            count += 1;
            if let Some(step) = inp.neighbour_step {
                dt_neighbour = dt_neighbour.min(step[b]);
            }
            let mut coeff = if PRESSURE {
                press_a + c2 / inp.density[b]
            } else {
                0.0
            };
            if !V::IS_ZERO {
                let vdotr = (vxa - inp.vx[b]) * dx + (vya - inp.vy[b]) * dy;
                let rhobar = 0.5 * (rhoa + inp.density[b]);
                let zeta = if V::PER_PARTICLE {
                    let z = 0.5 * (zeta_a + inp.zeta[b]);
                    zeta_max = zeta_max.max(z);
                    z
                } else {
                    zeta_a
                };
                let (pi, mu) = visc.pi(zeta, vdotr, r2, hbar, c, rhobar);
                coeff += pi;
                du += inp.mass[b] * pi * vdotr * gr;
                mu_max = mu_max.max(-mu);
            }
            let f = inp.mass[b] * coeff * gr;
            ax -= f * dx;
            ay -= f * dy;
        }
    }
    if G::PRESENT {
        let [gx, gy] = params.gravity.acceleration(xa, ya);
        ax += gx;
        ay += gy;
    }
    let signal = pressure_signal + visc.signal_speed(zeta_max, c, mu_max);
    let dt_courant = if signal > 0.0 {
        params.courant * ha / signal
    } else {
        f64::INFINITY
    };
    let dt_force = params.force_factor * (ha / (ax * ax + ay * ay).sqrt()).sqrt();
    let dt = dt_courant
        .min(dt_force)
        .min(NEIGHBOUR_STEP_RATIO * dt_neighbour);
    // The particle itself is always within its own support: do not count it.
    ParticleForce {
        ax,
        ay,
        heating: 0.5 * du,
        dt,
        neighbours: count - 1,
    }
}

/// Accelerations, heating rates and the time-step limits: of every particle, or with block
/// steps of the listed (active) ones only, the others keeping their outputs. `scratch`
/// holds the listed particles' results between the parallel pass and their scatter.
pub(crate) fn accelerations<
    K: Kernel,
    V: ArtificialViscosity,
    G: ExternalField,
    const PRESSURE: bool,
    const UNIFORM_H: bool,
>(
    inp: &ForceInputs<'_>,
    out: ForceOutputs<'_>,
    cells: &CellList,
    params: ForceParams<'_, V, G>,
    scratch: &mut Vec<ParticleForce>,
) -> ForceSummary {
    let force = |a: usize| particle_force::<K, V, G, PRESSURE, UNIFORM_H>(a, inp, cells, &params);
    let Some(list) = inp.active else {
        return out
            .ax
            .par_iter_mut()
            .with_min_len(PAR_MIN_LEN)
            .zip(out.ay.par_iter_mut())
            .zip(out.heating.par_iter_mut())
            .zip(out.dt_limit.par_iter_mut())
            .enumerate()
            .map(|(a, (((ax, ay), du), dt))| {
                let f = force(a);
                (*ax, *ay, *du, *dt) = (f.ax, f.ay, f.heating, f.dt);
                (f.dt, f.neighbours)
            })
            .reduce(|| (f64::INFINITY, 0), |p, q| (p.0.min(q.0), p.1 + q.1))
            .into();
    };
    list.par_iter()
        .with_min_len(LIST_MIN_LEN)
        .map(|&a| force(a as usize))
        .collect_into_vec(scratch);
    let (mut dt, mut neighbours) = (f64::INFINITY, 0);
    for (&a, f) in list.iter().zip(scratch.iter()) {
        let a = a as usize;
        (out.ax[a], out.ay[a], out.heating[a], out.dt_limit[a]) = (f.ax, f.ay, f.heating, f.dt);
        dt = f64::min(dt, f.dt);
        neighbours += f.neighbours;
    }
    ForceSummary { dt, neighbours }
}

impl From<(f64, u64)> for ForceSummary {
    fn from((dt, neighbours): (f64, u64)) -> Self {
        Self { dt, neighbours }
    }
}
