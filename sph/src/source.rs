//! Mass added on circular Keplerian orbits about the primary: the inner-disk feeding of
//! Murray (1996, MNRAS 279, 402), run (ii), where a disk is built without an L1 stream.
//!
//! Particle `k = 0, 1, 2, …` is born when `Ṁ t` first reaches `(k + 1) m`, as for the
//! stream ([`crate::stream`]). It is placed at radius `r_k = r_s + w (2 u₁ − 1)` (uniform over
//! the annulus `r_s ± w`) and azimuth `φ_k = 2π u₂` from the two-dimensional R2
//! low-discrepancy sequence (Roberts 2018), and moves on the circular Kepler orbit of the
//! primary alone, `|p| = (G M₁ / r_k)^{1/2}` along `φ̂`. The canonical momentum `p` of the
//! corotating frame is the velocity relative to the primary in non-rotating axes, so the
//! same `p` serves the point-mass (inertial) frame. The tide and the pressure of the disk
//! make the orbit slightly non-circular; that is the "Keplerian" of the paper.

use std::f64::consts::TAU;

use crate::stream::{births_due, r2_point};

/// The source of a run (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeplerianSource {
    /// Mass rate `Ṁ` (mass per time).
    pub mdot: f64,
    /// Particle mass `m`.
    pub particle_mass: f64,
    /// Centre `r_s` of the annulus the particles are born in.
    pub radius: f64,
    /// Half-width `w` of that annulus.
    pub half_width: f64,
    /// `G M₁` of the primary.
    pub gm: f64,
    /// Smoothing length of the new particles.
    pub h: f64,
}

impl KeplerianSource {
    /// Particles due by time `t`: `⌊Ṁ t / m⌋`.
    pub(crate) fn due(&self, t: f64) -> u64 {
        births_due(self.mdot, self.particle_mass, t)
    }

    /// Position and canonical momentum `[x, y, p_x, p_y]` of particle `k`.
    pub fn particle(&self, k: u64) -> [f64; 4] {
        let [u1, u2] = r2_point(k);
        let r = self.radius + self.half_width * (2.0 * u1 - 1.0);
        let (s, c) = (TAU * u2).sin_cos();
        let v = (self.gm / r).sqrt();
        [r * c, r * s, -v * s, v * c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn particles_are_born_on_circular_orbits_over_the_annulus() {
        let source = KeplerianSource {
            mdot: 1e-3,
            particle_mass: 1e-6,
            radius: 0.24,
            half_width: 0.02,
            gm: 0.85,
            h: 0.01,
        };
        assert_eq!(source.due(0.5), 500);
        let (mut r_min, mut r_max, mut mean_x) = (f64::MAX, 0.0f64, 0.0);
        for k in 0..2000 {
            let [x, y, px, py] = source.particle(k);
            let r = x.hypot(y);
            r_min = r_min.min(r);
            r_max = r_max.max(r);
            mean_x += x / 2000.0;
            // Circular: p ⟂ r, |p| = (G M / r)^{1/2}.
            assert!((x * px + y * py).abs() < 1e-14);
            assert!((px.hypot(py) - (0.85 / r).sqrt()).abs() < 1e-14);
            // Prograde: L_z > 0.
            assert!(x * py - y * px > 0.0);
        }
        assert!(r_min >= 0.22 - 1e-12 && r_max <= 0.26 + 1e-12);
        assert!(r_min < 0.221 && r_max > 0.259, "the annulus is filled");
        // Quasi-random azimuths: the centre of mass lies near the primary.
        assert!(mean_x.abs() < 0.01 * 0.24);
    }
}
