//! No artificial viscosity.

use super::ArtificialViscosity;

/// `Π_ab = 0`: an inviscid particle run.
#[derive(Debug, Clone, Copy)]
pub struct NoViscosity;

impl ArtificialViscosity for NoViscosity {
    const IS_ZERO: bool = true;

    #[inline(always)]
    fn particle_zeta(&self, _x: f64, _y: f64, _h: f64, _c: f64) -> f64 {
        0.0
    }

    #[inline(always)]
    fn pi(&self, _: f64, _: f64, _: f64, _: f64, _: f64, _: f64) -> (f64, f64) {
        (0.0, 0.0)
    }

    #[inline(always)]
    fn signal_speed(&self, _zeta: f64, _c: f64, _mu_max: f64) -> f64 {
        0.0
    }
}
