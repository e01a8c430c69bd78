//! The secondary's tidal potential about the primary, split into azimuthal Fourier
//! components, so that a scene can keep only chosen `m` (Heemskerk 1994, A&A 288, 807, ran
//! with the `m = 3` component alone; seed paper §1).
//!
//! # Which terms
//! With the primary at the origin and the secondary at unit distance in direction `φ = 0`,
//! the tidal potential is the secondary's direct gravity plus the **indirect term** (the
//! fictitious potential of the primary's acceleration `μ₂ r̂₂` towards the secondary, which
//! the public Athena set-up `cylcvmri.c` of Ju, Stone & Zhu 2016, ApJ 823, 81, leaves out):
//!
//! `Φ_T(r, φ) = −μ₂ / |r − r̂₂| + μ₂ r cos φ`, `μ₂ = q/(1+q)` (code units, `a = 1`).
//!
//! It does **not** contain the primary's own `−μ₁/r`, the centrifugal `−½ Ω² r²` or the
//! Coriolis force, which depend on the frame:
//!
//! - corotating frame about the primary: `Φ_Roche,p = −μ₁/r − ½ r² + Φ_T(r, φ)` (this equals
//!   [`Binary::roche_potential_primary`]); `φ` is then the ordinary azimuth;
//! - non-rotating frame moving with the primary: `Φ = −μ₁/r + Φ_T(r, φ_in − φ₂(t))`, with
//!   `φ₂(t) = t + φ₂(0)` the secondary's azimuth (`Ω_orb = 1`).
//!
//! # Fourier components
//! With `1/|r − r̂₂| = (1 − 2r cos φ + r²)^{−1/2} = ½ b^{(0)}(r) + Σ_{m≥1} b^{(m)}(r) cos mφ`
//! for `r < 1`, and `= r^{−1} (1 − 2r^{−1} cos φ + r^{−2})^{−1/2}` for `r > 1`
//! (`b^{(m)} = b_{1/2}^{(m)}`, the Laplace coefficients; Murray & Dermott 1999 §6.4),
//!
//! `Φ_T(r, φ) = Σ_{m≥0} Φ_m(r) cos mφ`, with
//!
//! - `r < 1`: `Φ_0 = −½ μ₂ b^{(0)}(r)`, `Φ_m = −μ₂ b^{(m)}(r)` (`m ≥ 1`);
//! - `r > 1`: `Φ_0 = −½ μ₂ b^{(0)}(1/r) / r`, `Φ_m = −μ₂ b^{(m)}(1/r) / r`;
//! - plus, in `m = 1` only, the indirect term `+μ₂ r`.
//!
//! For `r < 1` the indirect term cancels the leading `−μ₂ r` of the direct `m = 1` part, so
//! `Φ_1 = −μ₂ (b^{(1)}(r) − r) = −μ₂ (3r³/8 + 15r⁵/64 + …)`: what remains of `m = 1` is the
//! octupole, and the tidal acceleration vanishes at the primary. The series in `m` converges
//! like `r^m` (or `r^{−m}`); it diverges on the secondary's orbit `r = 1`, where the
//! amplitudes are returned as `NaN`.

use crate::Binary;
use crate::laplace::laplace_coefficients_half_with_derivatives;

/// Amplitudes `Φ_m(r)` and radial derivatives `dΦ_m/dr` of the tidal potential for
/// `m = 0 … m_max` (see the module documentation; code units, `μ₂ = G M₂ = q/(1+q)`), the
/// indirect term included in `m = 1`. `NaN` where `r = 1` or `r` is not finite and `≥ 0`.
pub fn tidal_mode_amplitudes(mu2: f64, r: f64, m_max: usize) -> (Vec<f64>, Vec<f64>) {
    let n = m_max + 1;
    if !(r.is_finite() && r >= 0.0) || r == 1.0 {
        return (vec![f64::NAN; n], vec![f64::NAN; n]);
    }
    let weight = |m: usize| if m == 0 { 0.5 * mu2 } else { mu2 };
    let (mut phi, mut dphi): (Vec<f64>, Vec<f64>);
    if r < 1.0 {
        let (b, d) = laplace_coefficients_half_with_derivatives(r, m_max);
        phi = (0..n).map(|m| -weight(m) * b[m]).collect();
        dphi = (0..n).map(|m| -weight(m) * d[m]).collect();
    } else {
        // Φ = −w b(1/r)/r;  dΦ/dr = w (b(1/r)/r² + b'(1/r)/r³).
        let alpha = 1.0 / r;
        let (b, d) = laplace_coefficients_half_with_derivatives(alpha, m_max);
        phi = (0..n).map(|m| -weight(m) * b[m] * alpha).collect();
        dphi = (0..n)
            .map(|m| weight(m) * alpha * alpha * (b[m] + d[m] * alpha))
            .collect();
    }
    if m_max >= 1 {
        phi[1] += mu2 * r;
        dphi[1] += mu2;
    }
    (phi, dphi)
}

impl Binary {
    /// The tidal potential `Φ_T = −μ₂/|r − x̂| + μ₂ x` about the primary, in closed form (all
    /// `m`; primary-centred coordinates, secondary at `(1, 0)`; code units).
    pub fn tidal_potential(&self, x: f64, y: f64) -> f64 {
        -self.m2() / (x - 1.0).hypot(y) + self.m2() * x
    }

    /// `−∇Φ_T = −μ₂ (r − x̂)/|r − x̂|³ − μ₂ x̂`: the secondary's pull minus the primary's
    /// acceleration, in closed form (primary-centred coordinates; code units).
    pub fn tidal_acceleration(&self, x: f64, y: f64) -> [f64; 2] {
        let (dx, m2) = (x - 1.0, self.m2());
        let d2 = dx * dx + y * y;
        let f = -m2 / (d2 * d2.sqrt());
        [f * dx - m2, f * y]
    }
}

/// The tidal field of a binary's secondary about its primary, restricted to the azimuthal
/// orders `m` in [`TidalField::keep`] (see the module documentation for the terms included).
#[derive(Debug, Clone, PartialEq)]
pub struct TidalField {
    mu2: f64,
    keep: Vec<usize>,
}

impl TidalField {
    /// The field of `binary`'s secondary keeping only the orders in `keep` (sorted and
    /// de-duplicated; an empty set gives no tidal field). `keep = [3]` is Heemskerk's (1994)
    /// resonant-only run; `0..=m_max` with a large `m_max` approaches the full field.
    pub fn new(binary: &Binary, keep: impl IntoIterator<Item = usize>) -> Self {
        let mut keep: Vec<usize> = keep.into_iter().collect();
        keep.sort_unstable();
        keep.dedup();
        Self {
            mu2: binary.m2(),
            keep,
        }
    }

    /// The orders `m` kept, ascending.
    pub fn keep(&self) -> &[usize] {
        &self.keep
    }

    /// `μ₂ = G M₂ = q/(1+q)` of the secondary (code units).
    pub fn mu2(&self) -> f64 {
        self.mu2
    }

    /// The kept amplitudes at radius `r` (distance from the primary, units of `a`): evaluate
    /// once per radius (a grid ring) and reuse for every azimuth.
    pub fn modes(&self, r: f64) -> TidalModes {
        let m_max = self.keep.last().copied().unwrap_or(0);
        let (phi, dphi) = if self.keep.is_empty() {
            (Vec::new(), Vec::new())
        } else {
            tidal_mode_amplitudes(self.mu2, r, m_max)
        };
        TidalModes {
            r,
            orders: self.keep.clone(),
            amplitudes: self.keep.iter().map(|&m| phi[m]).collect(),
            derivatives: self.keep.iter().map(|&m| dphi[m]).collect(),
        }
    }

    /// Filtered tidal potential `Σ_{m ∈ keep} Φ_m(r) cos mφ` at distance `r` from the primary
    /// and azimuth `φ` from the direction of the secondary (code units).
    pub fn potential(&self, r: f64, phi: f64) -> f64 {
        self.modes(r).potential(phi)
    }

    /// Polar components `[g_r, g_φ]` of the filtered tidal acceleration `−∇Φ` at `(r, φ)`.
    pub fn acceleration(&self, r: f64, phi: f64) -> [f64; 2] {
        self.modes(r).acceleration(phi)
    }

    /// Cartesian components `[g_x, g_y]` of the filtered tidal acceleration at `(x, y)` about
    /// the primary (secondary on the `+x` axis).
    pub fn acceleration_xy(&self, x: f64, y: f64) -> [f64; 2] {
        let r = x.hypot(y);
        if r == 0.0 {
            return [0.0, 0.0];
        }
        let (s, c) = (y / r, x / r);
        let [gr, gp] = self.acceleration(r, y.atan2(x));
        [gr * c - gp * s, gr * s + gp * c]
    }
}

/// The kept Fourier amplitudes of the tidal potential at one radius (from
/// [`TidalField::modes`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TidalModes {
    r: f64,
    orders: Vec<usize>,
    amplitudes: Vec<f64>,
    derivatives: Vec<f64>,
}

impl TidalModes {
    /// The radius `r` (from the primary, units of `a`).
    pub fn radius(&self) -> f64 {
        self.r
    }

    /// The orders `m`, ascending.
    pub fn orders(&self) -> &[usize] {
        &self.orders
    }

    /// `Φ_m(r)` for each order (code units).
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitudes
    }

    /// `dΦ_m/dr` for each order (code units).
    pub fn derivatives(&self) -> &[f64] {
        &self.derivatives
    }

    /// `Σ_m Φ_m(r) cos mφ` at azimuth `φ` (from the secondary's direction).
    pub fn potential(&self, phi: f64) -> f64 {
        self.orders
            .iter()
            .zip(&self.amplitudes)
            .map(|(&m, &a)| a * (m as f64 * phi).cos())
            .sum()
    }

    /// `[g_r, g_φ] = [−Σ Φ_m′ cos mφ, (1/r) Σ m Φ_m sin mφ]` at azimuth `φ`; `[0, 0]` at
    /// `r = 0`, where every kept order's force vanishes.
    pub fn acceleration(&self, phi: f64) -> [f64; 2] {
        if self.r == 0.0 {
            return [0.0, 0.0];
        }
        let (mut gr, mut gp) = (0.0, 0.0);
        for ((&m, &a), &d) in self
            .orders
            .iter()
            .zip(&self.amplitudes)
            .zip(&self.derivatives)
        {
            let (s, c) = (m as f64 * phi).sin_cos();
            gr -= d * c;
            gp += m as f64 * a * s;
        }
        [gr, gp / self.r]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn all_orders_reproduce_the_closed_form() {
        // Σ_{m ≤ 160} reproduces Φ_T and −∇Φ_T to 1e-10 (absolute, code units) for r < 0.7 and
        // for 1.45 < r < 3 (the truncated tail is ~r^{161} resp. r^{−161}).
        let b = Binary::new(0.2).unwrap();
        let field = TidalField::new(&b, 0..=160);
        let mut radii: Vec<f64> = (0..35).map(|k| 0.02 * k as f64).collect();
        radii.extend((0..16).map(|k| 1.45 + 0.1 * k as f64));
        for r in radii {
            for k in 0..24 {
                let phi = -PI + 2.0 * PI * (k as f64 + 0.37) / 24.0;
                let (x, y) = (r * phi.cos(), r * phi.sin());
                let exact = b.tidal_potential(x, y);
                assert!(
                    (field.potential(r, phi) - exact).abs() < 1e-10,
                    "r = {r}, φ = {phi}"
                );
                let g = field.acceleration_xy(x, y);
                let ge = b.tidal_acceleration(x, y);
                assert!((g[0] - ge[0]).abs() < 1e-10 && (g[1] - ge[1]).abs() < 1e-10);
            }
        }
    }

    #[test]
    fn modes_with_the_primary_rebuild_the_roche_potential() {
        // −μ₁/r − ½ r² + Σ_m Φ_m cos mφ = Φ_Roche,p (1e-10 absolute).
        let b = Binary::new(0.1).unwrap();
        let field = TidalField::new(&b, 0..=160);
        for (r, phi) in [(0.1, 0.3), (0.45, 2.0), (0.69, -1.0), (2.0, 0.5)] {
            let (x, y) = (r * f64::cos(phi), r * f64::sin(phi));
            let rebuilt = -b.m1() / r - 0.5 * r * r + field.potential(r, phi);
            assert!((rebuilt - b.roche_potential_primary(x, y)).abs() < 1e-10);
        }
    }

    #[test]
    fn amplitudes_are_the_fourier_coefficients_of_the_closed_form() {
        // Φ_m = (ε_m/2π) ∫ Φ_T cos mφ dφ (ε_0 = 1, ε_m = 2) by the trapezoidal rule with 512
        // points (aliasing ~r^{512−m}); 1e-13 absolute.
        let b = Binary::new(0.3).unwrap();
        let n = 512;
        for r in [0.2, 0.5, 0.7, 1.6] {
            let (amp, _) = tidal_mode_amplitudes(b.m2(), r, 20);
            for (m, &a) in amp.iter().enumerate() {
                let mut sum = 0.0;
                for k in 0..n {
                    let phi = 2.0 * PI * k as f64 / n as f64;
                    sum += b.tidal_potential(r * phi.cos(), r * phi.sin()) * (m as f64 * phi).cos();
                }
                let eps = if m == 0 { 1.0 } else { 2.0 };
                assert!((a - eps * sum / n as f64).abs() < 1e-13, "r = {r}, m = {m}");
            }
        }
    }

    #[test]
    fn indirect_term_cancels_the_dipole() {
        // Φ_1 = −μ₂(b^{(1)}(r) − r) = −μ₂ (3r³/8 + 15r⁵/64 + O(r⁷)); at r = 0.05 the O(r⁷)
        // remainder is ~3e-6 relative: tolerance 1e-5. Low orders approach the multipoles:
        // Φ_0 → −μ₂ (1 + r²/4), Φ_2 → −(3/4) μ₂ r².
        let b = Binary::new(0.25).unwrap();
        let r = 0.05;
        let (amp, der) = tidal_mode_amplitudes(b.m2(), r, 3);
        let oct = -b.m2() * (0.375 * r.powi(3) + 15.0 / 64.0 * r.powi(5));
        assert!((amp[1] / oct - 1.0).abs() < 1e-5);
        assert!((der[1] / (-b.m2() * 1.125 * r * r) - 1.0).abs() < 1e-2);
        assert!((amp[0] / (-b.m2() * (1.0 + 0.25 * r * r)) - 1.0).abs() < 1e-6);
        assert!((amp[2] / (-0.75 * b.m2() * r * r) - 1.0).abs() < 1e-2);
        // Without the indirect term, m = 1 would be the dipole −μ₂ r: 266 times larger here.
        assert!((amp[1] - b.m2() * r).abs() > 200.0 * amp[1].abs());
        // The full tidal force vanishes at the primary.
        let field = TidalField::new(&b, 0..=10);
        assert_eq!(field.acceleration_xy(0.0, 0.0), [0.0, 0.0]);
        let g = field.acceleration_xy(1e-4, 0.0);
        assert!(g[0].abs() < 1e-3 * b.m2() && g[1].abs() < 1e-12);
    }

    #[test]
    fn filtered_field_is_conservative() {
        // For keep = [3] (Heemskerk 1994) and keep = [0, 2, 3], g = −∇Φ by central
        // differences in x, y (step 1e-5; 1e-8 absolute).
        let b = Binary::new(0.15).unwrap();
        for keep in [vec![3], vec![0, 2, 3]] {
            let field = TidalField::new(&b, keep);
            let pot = |x: f64, y: f64| field.potential(x.hypot(y), y.atan2(x));
            for (x, y) in [(0.3, 0.1), (-0.2, 0.45), (0.05, -0.6), (1.8, 0.4)] {
                let h = 1e-5;
                let gx = -(pot(x + h, y) - pot(x - h, y)) / (2.0 * h);
                let gy = -(pot(x, y + h) - pot(x, y - h)) / (2.0 * h);
                let g = field.acceleration_xy(x, y);
                assert!(
                    (g[0] - gx).abs() < 1e-8 && (g[1] - gy).abs() < 1e-8,
                    "{x} {y}"
                );
            }
        }
        // The m = 3 field alone has three-fold symmetry and no azimuthal mean.
        let field = TidalField::new(&b, [3, 3]);
        assert_eq!(field.keep(), &[3]);
        let r = 0.45;
        let p0 = field.potential(r, 0.2);
        assert!((field.potential(r, 0.2 + 2.0 * PI / 3.0) - p0).abs() < 1e-15);
        let mean: f64 = (0..12)
            .map(|k| field.potential(r, k as f64 * PI / 6.0))
            .sum();
        assert!(mean.abs() < 1e-15);
    }

    #[test]
    fn no_orders_no_field_and_nan_on_the_orbit() {
        let b = Binary::new(0.5).unwrap();
        let none = TidalField::new(&b, []);
        assert_eq!(none.potential(0.3, 1.0), 0.0);
        assert_eq!(none.acceleration(0.3, 1.0), [0.0, 0.0]);
        let all = TidalField::new(&b, 0..=4);
        assert!(all.potential(1.0, 0.3).is_nan());
    }
}
