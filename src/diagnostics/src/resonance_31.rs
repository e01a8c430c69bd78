//! The disk at the 3:1 resonance, from particles: the m = 3 amplitude of the mass about r₃₁
//! and the mass beyond r₃₁.
//!
//! The eccentric instability is driven where the disk overlaps the 3:1 eccentric inner
//! Lindblad resonance at r₃₁ (Lubow 1991, ApJ 381, 259): the tide's m = 3 term there couples to
//! the eccentric mode, and the response shows as an m = 3 pattern of the mass at r₃₁. How much
//! mass lies beyond r₃₁ sets how strongly the mode is driven (Whitehurst 1988; Murray 1996,
//! MNRAS 279, 402, who find the resonance region is not cleared). Both are read at each sample
//! of a run, from positions about the primary in the binary frame:
//!
//! ```text
//! A₃(r₃₁) = |Σ_a m_a e^{−3iφ_a}| / Σ_a m_a        over |r_a − r₃₁| ≤ w r₃₁,
//! M(> r₃₁) = Σ_a m_a [r₃₁ < r_a < r_d],   f = M(> r₃₁) / Σ_a m_a [r_a < r_d],
//! ```
//!
//! with the annulus half-width [`ANNULUS_HALF_WIDTH`] and `r_d` the disk's outer bound (the
//! truncation radius). `A₃` of particles placed at random has the shot-noise floor
//! `(Σ m²)^{1/2} / Σ m` (1/√N for equal masses), reported beside it.

/// The annulus about r₃₁ over which `A₃` is taken, as a fraction of r₃₁ on either side.
pub const ANNULUS_HALF_WIDTH: f64 = 0.05;

/// The resonance figures of one state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ResonanceSample {
    /// `A₃` of the mass within the annulus about r₃₁ (0 if the annulus is empty).
    pub m3_amplitude: f64,
    /// Its shot-noise floor `(Σ m²)^{1/2} / Σ m` over the annulus (∞ if empty).
    pub m3_floor: f64,
    /// The mass between r₃₁ and the disk's outer bound.
    pub mass_beyond: f64,
    /// That mass over the mass inside the outer bound (0 for an empty disk).
    pub mass_fraction_beyond: f64,
}

/// The resonance figures of particles at `(x, y)` (about the primary, binary-frame axes) with
/// masses `mass`, for the resonance radius `r31` and the disk's outer bound `disk_radius`.
///
/// # Panics
/// If the slices differ in length.
pub fn particle_resonance_sample(
    x: &[f64],
    y: &[f64],
    mass: &[f64],
    r31: f64,
    disk_radius: f64,
) -> ResonanceSample {
    assert!(
        x.len() == y.len() && y.len() == mass.len(),
        "positions and masses must match"
    );
    let (lo, hi) = (
        (r31 * (1.0 - ANNULUS_HALF_WIDTH)).powi(2),
        (r31 * (1.0 + ANNULUS_HALF_WIDTH)).powi(2),
    );
    let (r31_2, rd_2) = (r31 * r31, disk_radius * disk_radius);
    let (mut re, mut im, mut ring, mut ring_2) = (0.0, 0.0, 0.0, 0.0);
    let (mut beyond, mut inside) = (0.0, 0.0);
    for ((&x, &y), &m) in x.iter().zip(y).zip(mass) {
        let r2 = x * x + y * y;
        if r2 < rd_2 {
            inside += m;
            if r2 > r31_2 {
                beyond += m;
            }
        }
        if (lo..=hi).contains(&r2) {
            // e^{−3iφ} = ((x − iy)/r)³.
            let r = r2.sqrt();
            let (c, s) = (x / r, -y / r);
            let (c2, s2) = (c * c - s * s, 2.0 * c * s);
            re += m * (c2 * c - s2 * s);
            im += m * (c2 * s + s2 * c);
            ring += m;
            ring_2 += m * m;
        }
    }
    ResonanceSample {
        m3_amplitude: if ring > 0.0 { re.hypot(im) / ring } else { 0.0 },
        m3_floor: if ring > 0.0 {
            ring_2.sqrt() / ring
        } else {
            f64::INFINITY
        },
        mass_beyond: beyond,
        mass_fraction_beyond: if inside > 0.0 { beyond / inside } else { 0.0 },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// Particles of equal mass on a polar lattice over 0.3 < r < 0.6 (60 rings × 360), their
    /// masses modulated by `1 + a cos 3(φ − φ₀)`.
    fn lattice(a: f64, phase: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let (mut x, mut y, mut m) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..60 {
            let r = 0.3 + 0.3 * (i as f64 + 0.5) / 60.0;
            for j in 0..360 {
                let phi = TAU * (j as f64 + 0.5) / 360.0;
                x.push(r * phi.cos());
                y.push(r * phi.sin());
                m.push(1e-6 * (1.0 + a * (3.0 * (phi - phase)).cos()));
            }
        }
        (x, y, m)
    }

    #[test]
    fn a_planted_m3_pattern_and_the_mass_beyond_are_recovered() {
        // A = a/2 for a mass modulated by 1 + a cos 3φ: 0.05 for a = 0.1, to round-off on the
        // lattice (whose azimuthal sum of cos 6φ vanishes). Rings every 0.005 from 0.3025: the
        // annulus 0.451 ± 5 % holds 9 of them, and 20 of the 50 inside 0.55 lie beyond 0.451.
        let (x, y, m) = lattice(0.1, 0.4);
        let s = particle_resonance_sample(&x, &y, &m, 0.451, 0.55);
        assert!((s.m3_amplitude - 0.05).abs() < 1e-12, "{s:?}");
        assert!((s.mass_fraction_beyond - 0.4).abs() < 1e-12, "{s:?}");
        // The control: the unmodulated lattice has no m = 3 (the planted one is 1e10 above).
        let (x, y, m) = lattice(0.0, 0.0);
        let s = particle_resonance_sample(&x, &y, &m, 0.451, 0.55);
        assert!(s.m3_amplitude < 1e-12, "{s:?}");
        // 9 rings × 360 equal masses in the annulus: floor 1/√3240.
        assert!((s.m3_floor - 1.0 / 3240f64.sqrt()).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn an_empty_annulus_reads_zero_with_an_infinite_floor() {
        let s = particle_resonance_sample(&[0.1], &[0.0], &[1.0], 0.45, 0.55);
        assert_eq!(s.m3_amplitude, 0.0);
        assert!(s.m3_floor.is_infinite());
        assert_eq!(s.mass_fraction_beyond, 0.0);
    }
}
