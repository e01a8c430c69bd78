//! Artificial-viscosity forms `Π_ab` of the SPH momentum equation (Murray 1996, eq. 2):
//!
//! ```text
//! dv_a/dt = -Σ_b m_b (P_a/ρ_a² + P_b/ρ_b² + Π_ab) ∇_a W_ab,
//! Π_ab    = (β μ_ab² - ζ c̄_ab μ_ab) / ρ̄_ab,
//! μ_ab    = h̄ (v_a - v_b)·(r_a - r_b) / (|r_a - r_b|² + η² h̄²)      (eq. 3)
//! ```
//!
//! `Π_ab` is symmetric in a and b and multiplies `∇_a W_ab`, so every pair force is
//! antisymmetric and along the line of centres: linear and angular momentum are conserved to
//! round-off. The factor `h̄` in μ (Monaghan 1992, eq. 4.2) is what gives the continuum
//! viscosity `ν = ζ c h / 8` in 2-D (eq. 7); the seed's eq. 3 leaves it implicit.
//!
//! Each form is its own type and the force loop is generic over [`ArtificialViscosity`], so
//! the choice costs no branch in the loop and `none` costs nothing at all. A form whose ζ
//! varies from particle to particle ([`RadialLinear`]: a prescribed ν(r)) sets `ζ_a` per
//! particle and the pair uses the mean `ζ̄_ab = (ζ_a + ζ_b)/2`, which keeps `Π_ab` symmetric.

mod linear;
mod monaghan;
mod none;
mod radial;

pub use linear::LinearNoSwitch;
pub use monaghan::Monaghan;
pub use none::NoViscosity;
pub use radial::RadialLinear;

/// One artificial-viscosity form.
pub trait ArtificialViscosity: Copy + Send + Sync {
    /// Whether the form is identically zero (its terms are then compiled out).
    const IS_ZERO: bool = false;

    /// Whether ζ differs from particle to particle: the force pass then reads `ζ_a` from
    /// [`ArtificialViscosity::particle_zeta`], evaluated once per particle and force pass, and
    /// passes the pair mean to [`ArtificialViscosity::pi`].
    const PER_PARTICLE: bool = false;

    /// The linear coefficient ζ of a particle at `(x, y)` (relative to the central mass) with
    /// smoothing length `h` and sound speed `c`; the form's one ζ unless `PER_PARTICLE`.
    fn particle_zeta(&self, x: f64, y: f64, h: f64, c: f64) -> f64;

    /// `(Π_ab, μ_ab)` for a pair with linear coefficient `zeta`, `v_ab·r_ab = vdotr`,
    /// `|r_ab|² = r2`, mean smoothing length `hbar`, mean sound speed `cbar` and mean density
    /// `rhobar`.
    fn pi(&self, zeta: f64, vdotr: f64, r2: f64, hbar: f64, cbar: f64, rhobar: f64) -> (f64, f64);

    /// Signal speed of the viscous term for the Courant time step (Monaghan 1992, eq. 10.3):
    /// `1.2 (ζ c + β max|μ|)`, with the largest ζ of the particle's pairs.
    fn signal_speed(&self, zeta: f64, c: f64, mu_max: f64) -> f64;
}

/// `(Π_ab, μ_ab)` of the linear term with the switch disabled, `Π_ab = −ζ c̄ μ_ab / ρ̄`,
/// `μ_ab = h̄ v_ab·r_ab / (r_ab² + η² h̄²)` (Murray 1996, eqs. 2–3 with β = 0).
#[inline(always)]
fn linear_pi(
    zeta: f64,
    eta: f64,
    vdotr: f64,
    r2: f64,
    hbar: f64,
    cbar: f64,
    rhobar: f64,
) -> (f64, f64) {
    let eh = eta * hbar;
    let mu = hbar * vdotr / (r2 + eh * eh);
    (-zeta * cbar * mu / rhobar, mu)
}
