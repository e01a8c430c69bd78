//! A prescribed kinematic viscosity ν(r) carried by the seed's linear term.

use super::{ArtificialViscosity, linear_pi};

/// The linear term with the switch disabled and a coefficient per particle,
/// `ζ_a = 8 ν(r_a) / (c h_a)`, so that the continuum shear viscosity `ν = ζ c h / 8`
/// (Murray 1996, MNRAS 279, 402, eq. 7) is the prescribed
///
/// ```text
/// ν(r) = ν₁ r^n,
/// ```
///
/// with r the distance from the central mass (the origin of both SPH frames). Constant ν is
/// n = 0; Whitehurst's (1988, MNRAS 232, 35) `ν ∝ r^{−3/2}` is n = −3/2; the Shakura &
/// Sunyaev (1973) `ν = α c² / Ω_K` of an isothermal disk is n = 3/2 with `ν₁ = α c² / √(G M)`.
/// A pair uses `ζ̄_ab = (ζ_a + ζ_b)/2`: with one h and one c, the viscosity across the pair is
/// the mean of the two particles' ν, and `Π_ab` stays symmetric, so linear and angular
/// momentum are conserved to round-off as for the constant-ζ term. The bulk part is that of
/// the linear term, `ν [∇²v + 2∇(∇·v)]` (eq. 6) for a constant ν.
#[derive(Debug, Clone, Copy)]
pub struct RadialLinear {
    /// `ν₁`, the viscosity at r = 1 (length^{2−n} / time).
    pub nu1: f64,
    /// The power-law index n.
    pub index: f64,
    /// Softening `η` of μ in units of h (the seed's 0.1).
    pub eta: f64,
}

impl RadialLinear {
    /// `ν(r) = ν₁ r^n` at `(x, y)` (length²/time).
    #[inline(always)]
    pub fn nu_at(&self, x: f64, y: f64) -> f64 {
        if self.index == 0.0 {
            self.nu1
        } else {
            self.nu1 * (x * x + y * y).powf(0.5 * self.index)
        }
    }
}

impl ArtificialViscosity for RadialLinear {
    const PER_PARTICLE: bool = true;

    #[inline(always)]
    fn particle_zeta(&self, x: f64, y: f64, h: f64, c: f64) -> f64 {
        8.0 * self.nu_at(x, y) / (c * h)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeta_gives_the_prescribed_viscosity() {
        // ν = ζ c h / 8 must return ν(r) = ν₁ r^n at any radius, h and c.
        let form = RadialLinear {
            nu1: 2e-5,
            index: -1.5,
            eta: 0.1,
        };
        for (x, y, h, c) in [(0.3, 0.4, 0.01, 0.02), (-1.2, 0.5, 0.03, 0.05)] {
            let r: f64 = f64::hypot(x, y);
            let nu = form.particle_zeta(x, y, h, c) * c * h / 8.0;
            let expected = 2e-5 * r.powf(-1.5);
            assert!(
                ((nu - expected) / expected).abs() < 1e-14,
                "{nu} vs {expected}"
            );
        }
    }
}
