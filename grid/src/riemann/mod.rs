//! Riemann solvers: the numerical flux through one face from the reconstructed states on its
//! two sides.
//!
//! Every solver implements [`RiemannSolver`] with the same two associated functions, one per
//! closure, so the integrator picks solver and closure once, as type parameters, and the hot
//! loop carries no branch on either:
//!
//! - [`RiemannSolver::flux_adiabatic`]: the Euler equations with an ideal gas of index γ;
//! - [`RiemannSolver::flux_isothermal`]: the isothermal equations `P = c² ρ` with the face's
//!   sound speed `c` (one value for a globally isothermal gas, `c(r_face)` for a locally
//!   isothermal one). The `pressure` fields of the states are ignored and the energy flux is 0.
//!
//! States are given in the face frame: `velocity_normal` along the face normal (from the left
//! cell to the right cell), `velocity_transverse` along the face. The transverse velocity is a
//! passive scalar of the 1-D problem and is upwinded with the contact (or, for the isothermal
//! equations, with the sign of the mass flux).
//!
//! | file | solver |
//! |---|---|
//! | [`exact`] | Toro's (2009, ch. 4) exact solver: the Godunov flux, the reference |
//! | [`hllc`] | Toro, Spruce & Speares (1994) HLLC with Davis/Einfeldt wave-speed estimates |
//! | [`osher`] | Osher & Solomon (1982) with the P (physical) ordering of the sub-paths (Toro 2009, ch. 12) |

pub mod exact;
pub mod hllc;
pub mod osher;

pub use exact::Exact;
pub use hllc::Hllc;
pub use osher::Osher;

/// The primitive state on one side of a face, in the face frame (code units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceState {
    /// Density ρ (surface density Σ in 2-D), > 0.
    pub density: f64,
    /// Velocity along the face normal, left → right.
    pub velocity_normal: f64,
    /// Velocity along the face (passively advected).
    pub velocity_transverse: f64,
    /// Pressure `P` (> 0); ignored by the isothermal fluxes, which use `c² ρ`.
    pub pressure: f64,
}

/// Flux through a face per unit face area (per unit length in 2-D) and unit time.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flux {
    /// Mass flux `ρ u_n`.
    pub mass: f64,
    /// Normal-momentum flux `ρ u_n² + P`.
    pub momentum_normal: f64,
    /// Transverse-momentum flux `ρ u_n u_t`.
    pub momentum_transverse: f64,
    /// Total-energy flux `(E + P) u_n`; 0 for the isothermal equations.
    pub energy: f64,
}

/// A numerical flux function. Implementors are zero-sized markers; the functions are pure.
pub trait RiemannSolver: Copy + Send + Sync + 'static {
    /// Name used in scene files (`[grid] riemann = "..."`).
    const NAME: &'static str;

    /// Flux of the adiabatic Euler equations, ideal gas `P = (γ - 1) ρ e`.
    fn flux_adiabatic(left: &FaceState, right: &FaceState, gamma: f64) -> Flux;

    /// Flux of the isothermal equations `P = c² ρ` (energy flux 0).
    fn flux_isothermal(left: &FaceState, right: &FaceState, sound_speed: f64) -> Flux;
}

/// The physical flux `F(U)` of one state, adiabatic (Toro 2009, eq. 3.3 with the transverse
/// velocity carried passively).
#[inline(always)]
pub fn physical_flux_adiabatic(s: &FaceState, gamma: f64) -> Flux {
    let mass = s.density * s.velocity_normal;
    let kinetic = 0.5 * s.density * (s.velocity_normal.powi(2) + s.velocity_transverse.powi(2));
    let energy = s.pressure / (gamma - 1.0) + kinetic;
    Flux {
        mass,
        momentum_normal: mass * s.velocity_normal + s.pressure,
        momentum_transverse: mass * s.velocity_transverse,
        energy: (energy + s.pressure) * s.velocity_normal,
    }
}

/// The physical flux `F(U)` of one state, isothermal with sound speed `c`.
#[inline(always)]
pub fn physical_flux_isothermal(s: &FaceState, sound_speed: f64) -> Flux {
    let mass = s.density * s.velocity_normal;
    Flux {
        mass,
        momentum_normal: mass * s.velocity_normal + s.density * sound_speed * sound_speed,
        momentum_transverse: mass * s.velocity_transverse,
        energy: 0.0,
    }
}
