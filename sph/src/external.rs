//! The external gravitational field and the frame the particles move in.
//!
//! Two frames:
//!
//! - **inertial** about a fixed point mass (the ring tests), `ẍ = −∇Φ`;
//! - **corotating about the primary** of a circular binary (`Ω = ẑ`, secondary fixed at
//!   `(1, 0)`; code units `G (M₁+M₂) = a = Ω_orb = 1`), the frame of the grid solver, so the
//!   two methods are compared in the same coordinates and the stream enters at a fixed point
//!   (L1). The equation of motion is `ẍ = −∇Φ_p − 2 ẑ × ẋ` with the Roche potential about the
//!   primary `Φ_p = −μ₁/r − ½ r² + Φ_T` and the tide `Φ_T = −μ₂/|r − x̂| + μ₂ x` (indirect
//!   term included), whole or filtered to chosen azimuthal orders (`gravity.tidal_modes`;
//!   Heemskerk 1994, A&A 288, 807).
//!
//! # Why this frame, and how Coriolis is integrated
//! An orbiting secondary in the inertial frame would need a time-dependent potential and a
//! moving injection point, and the measurements about the primary would have to follow it.
//! The corotating frame keeps both fixed, at the price of the velocity-dependent Coriolis
//! force, which plain kick–drift–kick does not integrate symplectically. Instead the particles
//! carry the canonical momentum `p = ẋ + Ω × x` (their velocity relative to the primary in a
//! non-rotating frame, written in corotating axes: exactly the inertial velocity the
//! eccentricity vector needs), whose Hamiltonian is
//!
//! `H = ½ |p|² − Ω · (x × p) + Φ_g(x)`, `Φ_g = −μ₁/r + Φ_T`,
//!
//! and `H = ½ |ẋ|² + Φ_p` is the Jacobi integral (`C_J = −2H` up to a constant; Murray &
//! Dermott 1999, §3.3). The split `H = [½ |p|² − Ω·(x × p)] + Φ_g` has two exactly solvable
//! parts: the first is free motion in the inertial frame seen from rotating axes,
//! `x(t) = R(−Ω t)(x₀ + t p₀)`, `p(t) = R(−Ω t) p₀` (the **drift**, which carries the
//! centrifugal and Coriolis forces exactly); the second is the **kick** `p ← p − t ∇Φ_g` (and
//! the pair forces). Their symmetric composition kick–drift–kick is symplectic and
//! time-reversible (e.g. Hairer, Lubich & Wanner 2006, Geometric Numerical Integration,
//! §II.5), so a test particle's Jacobi constant oscillates at `O(dt²)` without secular drift
//! (tested over 100 orbits in `sph/tests/binary_frame.rs`). The pair forces depend on `ẋ` only
//! through `(ẋ_a − ẋ_b)·(x_a − x_b) = (p_a − p_b)·(x_a − x_b)` (the `Ω × x` parts cancel), so
//! they are evaluated with `p` and stay antisymmetric.
//!
//! The field kind is a type parameter of the step, chosen once per step outside the particle
//! loops, so a scene pays only for the physics it uses.

use std::sync::Arc;

use roche_potential::{Binary, PointMass, TidalTable};

/// An external field as the step uses it.
pub(crate) trait ExternalField: Sync {
    /// Whether there is a field at all (the force loop skips it otherwise).
    const PRESENT: bool = true;
    /// Whether the frame corotates with `Ω = ẑ` (then the drift rotates).
    const COROTATING: bool;
    /// The field's acceleration `−∇Φ_g` at `(x, y)` (no centrifugal or Coriolis term).
    fn acceleration(&self, x: f64, y: f64) -> [f64; 2];
}

/// No external field (force-free tests).
pub(crate) struct NoField;

impl ExternalField for NoField {
    const PRESENT: bool = false;
    const COROTATING: bool = false;
    #[inline]
    fn acceleration(&self, _: f64, _: f64) -> [f64; 2] {
        [0.0, 0.0]
    }
}

impl ExternalField for PointMass {
    const COROTATING: bool = false;
    #[inline]
    fn acceleration(&self, x: f64, y: f64) -> [f64; 2] {
        PointMass::acceleration(self, x, y)
    }
}

/// The tide of a [`BinaryFrame`].
#[derive(Debug, Clone, PartialEq)]
pub enum Tide {
    /// The whole tide in closed form, `−μ₂/|r − x̂| + μ₂ x`.
    Whole,
    /// The kept azimuthal orders, tabulated in radius ([`TidalTable`]).
    Filtered(Arc<TidalTable>),
}

/// The corotating frame about the primary of a binary (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct BinaryFrame {
    /// The binary.
    pub binary: Binary,
    /// The secondary's tide.
    pub tide: Tide,
}

impl BinaryFrame {
    /// `Φ_g + Φ_centrifugal = −μ₁/r + Φ_T − ½ r²`: the Roche potential about the primary with
    /// this frame's tide.
    pub fn roche_potential(&self, x: f64, y: f64) -> f64 {
        let tide = match &self.tide {
            Tide::Whole => self.binary.tidal_potential(x, y),
            Tide::Filtered(table) => table.potential(x, y),
        };
        -self.binary.m1() / x.hypot(y) + tide - 0.5 * (x * x + y * y)
    }

    /// The Jacobi energy `H = ½ |ẋ|² + Φ_p` of a particle at `(x, y)` with canonical momentum
    /// `p` (the state the simulation carries): `ẋ = p − ẑ × x = (p_x + y, p_y − x)`.
    pub fn jacobi_energy(&self, x: f64, y: f64, px: f64, py: f64) -> f64 {
        let (vx, vy) = (px + y, py - x);
        0.5 * (vx * vx + vy * vy) + self.roche_potential(x, y)
    }
}

/// The primary's pull plus the whole tide.
pub(crate) struct WholeTide<'a>(pub &'a Binary);

impl ExternalField for WholeTide<'_> {
    const COROTATING: bool = true;
    #[inline]
    fn acceleration(&self, x: f64, y: f64) -> [f64; 2] {
        let [gx, gy] = PointMass::new(self.0.m1()).acceleration(x, y);
        let [tx, ty] = self.0.tidal_acceleration(x, y);
        [gx + tx, gy + ty]
    }
}

/// The primary's pull plus a filtered, tabulated tide.
pub(crate) struct FilteredTide<'a>(pub &'a Binary, pub &'a TidalTable);

impl ExternalField for FilteredTide<'_> {
    const COROTATING: bool = true;
    #[inline]
    fn acceleration(&self, x: f64, y: f64) -> [f64; 2] {
        let [gx, gy] = PointMass::new(self.0.m1()).acceleration(x, y);
        let [tx, ty] = self.1.acceleration_xy(x, y);
        [gx + tx, gy + ty]
    }
}

/// The exact flow of `½|p|² − Ω·(x × p)` over `dt` for one particle (`Ω = 1`):
/// `x ← R(−dt)(x + dt p)`, `p ← R(−dt) p`, with `(cos dt, sin dt) = rot`.
#[inline]
pub(crate) fn corotating_drift(
    rot: (f64, f64),
    dt: f64,
    x: &mut f64,
    y: &mut f64,
    px: &mut f64,
    py: &mut f64,
) {
    let (c, s) = rot;
    let (ux, uy) = (*x + dt * *px, *y + dt * *py);
    *x = c * ux + s * uy;
    *y = -s * ux + c * uy;
    let (qx, qy) = (*px, *py);
    *px = c * qx + s * qy;
    *py = -s * qx + c * qy;
}
