//! The Spruit figures of a binary disk that a sweep compares across Mach numbers (Spruit
//! 1987, A&A 184, 173): the Mach number, the m = 2 pitch angle and the three α, read from
//! the typed figures of `roche-diagnostics`, with the references they are drawn against.

use roche_diagnostics::BinaryDiskFigures;

/// The disk Mach number `v_K / c` (its name in tables and `sweep.json`).
pub(crate) const MACH: &str = "mach_number";
/// The measured spiral pitch angle in degrees (its name in tables and `sweep.json`).
pub(crate) const PITCH: &str = "pitch_angle_degrees";
/// The three α measurements (all Shakura–Sunyaev normalised), in plotting order.
pub(crate) const ALPHAS: [&str; 3] = [
    "alpha_reynolds",
    "alpha_mass_flux",
    "alpha_angular_momentum",
];
/// Prefactor of the scaling α ≈ 2.7 M⁻³ = 0.1 (3/M)³ from Hennebelle, Lesur & Fromang (2016,
/// A&A 590, A22, abstract): α ∝ (h/r)³ with α ≈ 0.1 at h/r ≈ 1/3, and h/r = 1/M. Whether their
/// α is the Shakura–Sunyaev coefficient or a stress over the pressure (a factor 3/2) is not
/// checked here, so the line is an order of magnitude only.
pub(crate) const ALPHA_SCALING_PREFACTOR: f64 = 2.7;
/// Exponent of that scaling.
pub(crate) const ALPHA_SCALING_SLOPE: f64 = -3.0;

/// The linear WKB pitch angle of an m = 2 tidal wave in a Keplerian disk of Mach number `mach`,
/// in degrees: tan i = 2 / (√3 M), from the WKB dispersion relation
/// m²(Ω − Ω_p)² = κ² + k²c² with κ = Ω ≫ Ω_p.
pub(crate) fn wkb_pitch_degrees(mach: f64) -> f64 {
    (2.0 / (3.0f64.sqrt() * mach)).atan().to_degrees()
}

/// One run's Spruit figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SpruitFigures {
    /// `v_K / c` at the annulus's mid radius.
    pub mach: f64,
    /// The pitch angle of the m = 2 spiral (degrees), where fitted.
    pub pitch_degrees: Option<f64>,
    /// α_R, α_M, α_J over the annulus (the order of [`ALPHAS`]).
    pub alphas: [f64; 3],
}

impl SpruitFigures {
    /// The figures of a binary disk whose annulus holds a ring.
    pub fn of(b: &BinaryDiskFigures) -> Option<Self> {
        let o = b.outer.as_ref()?;
        Some(Self {
            mach: o.mach_number,
            pitch_degrees: o.spiral.map(|s| s.pitch.pitch.to_degrees()),
            alphas: [
                o.alpha.alpha_reynolds,
                o.alpha.alpha_mass_flux,
                o.alpha.alpha_angular_momentum,
            ],
        })
    }

    /// The figure called `name` ([`MACH`], [`PITCH`] or one of [`ALPHAS`]).
    pub fn get(&self, name: &str) -> Option<f64> {
        match name {
            MACH => Some(self.mach),
            PITCH => self.pitch_degrees,
            _ => ALPHAS
                .iter()
                .position(|a| *a == name)
                .map(|k| self.alphas[k]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wkb_pitch_matches_the_references_table() {
        // tan i = 2/(√3 M): i = 6.6 degrees at M = 10, 3.3 degrees at M = 20.
        assert!((wkb_pitch_degrees(10.0) - 6.6).abs() < 0.05);
        assert!((wkb_pitch_degrees(20.0) - 3.3).abs() < 0.05);
    }
}
