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
//! the choice costs no branch in the loop and `none` costs nothing at all.

mod linear;
mod monaghan;
mod none;

pub use linear::LinearNoSwitch;
pub use monaghan::Monaghan;
pub use none::NoViscosity;

/// One artificial-viscosity form.
pub trait ArtificialViscosity: Copy + Send + Sync {
    /// Whether the form is identically zero (its terms are then compiled out).
    const IS_ZERO: bool = false;

    /// `(Π_ab, μ_ab)` for a pair with `v_ab·r_ab = vdotr`, `|r_ab|² = r2`, mean smoothing
    /// length `hbar`, mean sound speed `cbar` and mean density `rhobar`.
    fn pi(&self, vdotr: f64, r2: f64, hbar: f64, cbar: f64, rhobar: f64) -> (f64, f64);

    /// Signal speed of the viscous term for the Courant time step (Monaghan 1992, eq. 10.3):
    /// `1.2 (ζ c + β max|μ|)`.
    fn signal_speed(&self, c: f64, mu_max: f64) -> f64;
}
