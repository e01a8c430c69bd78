//! The seed's term: linear artificial viscosity with the compressive switch disabled.

use super::{ArtificialViscosity, linear_pi};

/// `Π_ab = -ζ c̄ μ_ab / ρ̄` for every pair, approaching or receding (Murray 1996, §3).
///
/// Because receding pairs are damped as well as approaching ones, the term acts in shear
/// flow as a Navier–Stokes viscosity with `ν = ζ c h / 8` and bulk viscosity in the fixed
/// ratio of eq. 6, `a = (ζ c h / 8)(∇²v + 2∇(∇·v))`.
#[derive(Debug, Clone, Copy)]
pub struct LinearNoSwitch {
    /// Linear coefficient `ζ`.
    pub zeta: f64,
    /// Softening `η` of μ in units of h (the seed uses 0.1).
    pub eta: f64,
}

impl ArtificialViscosity for LinearNoSwitch {
    #[inline(always)]
    fn particle_zeta(&self, _x: f64, _y: f64, _h: f64, _c: f64) -> f64 {
        self.zeta
    }

    #[inline(always)]
    fn pi(&self, zeta: f64, vdotr: f64, r2: f64, hbar: f64, cbar: f64, rhobar: f64) -> (f64, f64) {
        linear_pi(zeta, self.eta, vdotr, r2, hbar, cbar, rhobar)
    }

    #[inline(always)]
    fn signal_speed(&self, zeta: f64, c: f64, _mu_max: f64) -> f64 {
        1.2 * zeta * c
    }
}
