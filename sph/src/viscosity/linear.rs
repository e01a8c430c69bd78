//! The seed's term: linear artificial viscosity with the compressive switch disabled.

use super::ArtificialViscosity;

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
    fn pi(&self, vdotr: f64, r2: f64, hbar: f64, cbar: f64, rhobar: f64) -> (f64, f64) {
        let eh = self.eta * hbar;
        let mu = hbar * vdotr / (r2 + eh * eh);
        (-self.zeta * cbar * mu / rhobar, mu)
    }

    #[inline(always)]
    fn signal_speed(&self, c: f64, _mu_max: f64) -> f64 {
        1.2 * self.zeta * c
    }
}
