//! The dynamical (pressure-free) apsidal precession of a near-circular orbit about the
//! primary, driven by the axisymmetric part of the secondary's tide.
//!
//! A test particle on a near-circular orbit of radius `r` about `M₁`, perturbed by `M₂` on a
//! circular orbit of radius `a = 1`, has its apse line turn prograde (in the inertial frame)
//! at the secular rate
//!
//! `ω_dyn / Ω_orb = q (1+q)^{−1/2} (4 r^{1/2})^{−1} d/dr [r² d b_{1/2}^{(0)}(r) / dr]`
//!              `= q / (4 (1+q)^{1/2}) · r^{1/2} b_{3/2}^{(1)}(r)`
//!              `≈ (3/4) q (1+q)^{−1/2} r^{3/2}` (lowest order in `r`),
//!
//! from `ω = −(2 Ω_K r²)^{−1} d/dr (r² dΦ₀/dr)` with the azimuthal mean of the tide
//! `Φ₀ = −½ μ₂ b_{1/2}^{(0)}(r)` (Hirose & Osaki 1990, PASJ 42, 135, whose dynamical
//! precession Murray 2000, MNRAS 314, L1, uses as the upper limit of superhump period
//! excesses). Code units: `G (M₁ + M₂) = a = Ω_orb = 1`; the Laplace coefficients
//! `b_s^{(j)}` are those of Murray & Dermott (1999, eq. 6.67) ([`crate::laplace`]).

use crate::Binary;
use crate::laplace::laplace_coefficient;

impl Binary {
    /// The dynamical apsidal precession rate `ω_dyn = q/(4 (1+q)^{1/2}) r^{1/2} b_{3/2}^{(1)}(r)`
    /// (units of `Ω_orb`, prograde positive, inertial frame) of a near-circular orbit of radius
    /// `r` (from the primary, units of `a`, `0 ≤ r < 1`) in the tide of the secondary (module
    /// documentation; Hirose & Osaki 1990). `NaN` outside `[0, 1)`.
    pub fn dynamical_precession_rate(&self, r: f64) -> f64 {
        if !(0.0..1.0).contains(&r) {
            return f64::NAN;
        }
        let q = self.q();
        q / (4.0 * (1.0 + q).sqrt()) * r.sqrt() * laplace_coefficient(1.5, 1, r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::laplace::laplace_coefficients_half_with_derivatives;

    #[test]
    fn equals_the_hirose_osaki_form_and_its_lowest_order() {
        // The b_{3/2}^{(1)} form against the derivative form (outer d/dr by central differences
        // of this crate's db_{1/2}^{(0)}/dr, step 1e-5: error ~1e-10 relative; tolerance 1e-8)
        // and, at small r, the lowest order (3/4) q (1+q)^{-1/2} r^{3/2}, whose next term is
        // (15/8) r² relative: 2e-4 at r = 0.01 (tolerance 3e-4).
        for q in [0.05, 0.1, 0.3] {
            let b = Binary::new(q).unwrap();
            let pre = q / (1.0 + q).sqrt();
            let g = |r: f64| {
                let (_, d) = laplace_coefficients_half_with_derivatives(r, 0);
                r * r * d[0]
            };
            for r in [0.1f64, 0.2, 0.3, 0.38, 0.46] {
                let h = 1e-5;
                let ho = pre / (4.0 * r.sqrt()) * (g(r + h) - g(r - h)) / (2.0 * h);
                let w = b.dynamical_precession_rate(r);
                assert!((w / ho - 1.0).abs() < 1e-8, "q = {q}, r = {r}: {w} vs {ho}");
            }
            let r = 0.01f64;
            let lowest = 0.75 * pre * r.powf(1.5);
            assert!((b.dynamical_precession_rate(r) / lowest - 1.0).abs() < 3e-4);
        }
        // The independently computed value at r_31 for q = 0.1: 0.036026 (six digits).
        let b = Binary::new(0.1).unwrap();
        let w = b.dynamical_precession_rate(b.resonance_radius_31());
        assert!((w - 0.036026).abs() < 5e-7, "{w}");
        assert!(b.dynamical_precession_rate(1.0).is_nan());
    }
}
