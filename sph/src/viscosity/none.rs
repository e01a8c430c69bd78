//! No artificial viscosity.

use super::ArtificialViscosity;

/// `Π_ab = 0`: an inviscid particle run.
#[derive(Debug, Clone, Copy)]
pub struct NoViscosity;

impl ArtificialViscosity for NoViscosity {
    const IS_ZERO: bool = true;

    #[inline(always)]
    fn pi(&self, _vdotr: f64, _r2: f64, _hbar: f64, _cbar: f64, _rhobar: f64) -> (f64, f64) {
        (0.0, 0.0)
    }

    #[inline(always)]
    fn signal_speed(&self, _c: f64, _mu_max: f64) -> f64 {
        0.0
    }
}
