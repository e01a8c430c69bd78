//! Monaghan's (1992) artificial viscosity with the compressive switch on.

use super::ArtificialViscosity;

/// `Π_ab = (β μ² - ζ c̄ μ) / ρ̄` for approaching pairs (`v_ab·r_ab < 0`), zero otherwise
/// (Monaghan 1992, eq. 4.1). Designed for shocks: in a shear flow only the approaching
/// half of the pairs is damped, so the effective shear viscosity is smaller than ζ c h / 8.
#[derive(Debug, Clone, Copy)]
pub struct Monaghan {
    /// Linear coefficient `ζ` (Monaghan's α).
    pub zeta: f64,
    /// Quadratic coefficient `β`.
    pub beta: f64,
    /// Softening `η` of μ in units of h.
    pub eta: f64,
}

impl ArtificialViscosity for Monaghan {
    #[inline(always)]
    fn particle_zeta(&self, _x: f64, _y: f64, _h: f64, _c: f64) -> f64 {
        self.zeta
    }

    #[inline(always)]
    fn pi(&self, zeta: f64, vdotr: f64, r2: f64, hbar: f64, cbar: f64, rhobar: f64) -> (f64, f64) {
        if vdotr >= 0.0 {
            return (0.0, 0.0);
        }
        let eh = self.eta * hbar;
        let mu = hbar * vdotr / (r2 + eh * eh);
        ((self.beta * mu * mu - zeta * cbar * mu) / rhobar, mu)
    }

    #[inline(always)]
    fn signal_speed(&self, zeta: f64, c: f64, mu_max: f64) -> f64 {
        1.2 * (zeta * c + self.beta * mu_max)
    }
}
