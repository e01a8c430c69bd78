//! Apsidal precession measured from the phase of the mass-weighted eccentricity vector.
//!
//! The disc's eccentricity vector `E = Σ m_i e_i / Σ m_i`, with the two-body vector
//! `e_i = [(|v|² − G M₁/r) r − (r·v) v] / G M₁` of each particle from its position and
//! inertial velocity about the primary ([`disc_eccentricity`](crate::disc_eccentricity), the shared measurement of
//! Murray 1996-style SPH discs and of grid cells alike), points to the disc's periastron, at
//! longitude `ϖ = atan2(E_y, E_x)`. A code in the corotating frame (`Ω_orb = 1`, secondary on
//! `+x`) measures `ϖ_rot` against rotating axes; the inertial longitude is `ϖ = ϖ_rot + Ω t`.
//! The precession rate is the slope of the unwrapped `ϖ(t)` by least squares
//! ([`line_fit`]); its uncertainty is the slope's standard error from the residuals
//! ([`slope_standard_error`]).
//!
//! Inputs are plain slices, so both solvers (and the polar-binned view) use the same code.

use crate::azimuthal_modes::{DiscEccentricity, disc_eccentricity_within, unwrap_phase};
use crate::line_fit::{line_fit, slope_standard_error};

/// The disc eccentricity of particles at corotating positions `(x, y)` about the primary,
/// with **inertial** velocities `(vx, vy)` in the same (rotating) axes and masses `mass`,
/// about `G M₁ = gm`, in axes turned by `frame_angle = Ω t` from the inertial ones (0 for an
/// inertial code): [`disc_eccentricity`](crate::disc_eccentricity) with the vector and its longitude turned to inertial
/// axes.
pub fn inertial_disc_eccentricity(
    gm: f64,
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    frame_angle: f64,
) -> DiscEccentricity {
    inertial_disc_eccentricity_within(gm, x, y, vx, vy, mass, f64::INFINITY, frame_angle)
}

/// [`inertial_disc_eccentricity`] of the particles closer than `radius` to the primary (the
/// disk without the stream's far end).
#[allow(clippy::too_many_arguments)]
pub fn inertial_disc_eccentricity_within(
    gm: f64,
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    radius: f64,
    frame_angle: f64,
) -> DiscEccentricity {
    let mut e = disc_eccentricity_within(gm, x, y, vx, vy, mass, radius);
    let (s, c) = frame_angle.sin_cos();
    let [ex, ey] = e.vector;
    e.vector = [c * ex - s * ey, s * ex + c * ey];
    e.longitude_of_periastron = e.vector[1].atan2(e.vector[0]);
    e
}

/// The apsidal precession rate fitted to a sampled longitude of periastron.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ApsidalPrecession {
    /// `dϖ/dt` (radians per unit time; > 0 prograde).
    pub rate: f64,
    /// Standard error of `rate` from the fit residuals (radians per unit time).
    pub rate_error: f64,
    /// Total angle turned over the samples, `|ϖ_last − ϖ_first|` unwrapped (radians).
    pub angle_turned: f64,
    /// The rms residual of the line (radians).
    pub rms: f64,
}

/// Fits `ϖ(t) = ϖ₀ + ω t` to longitudes of periastron `longitude` (radians, each in
/// `(−π, π]`) sampled at `times`, unwrapping steps of less than `π` between samples (sample at
/// least twice per precession period).
///
/// # Panics
/// If the slices differ in length or hold fewer than three samples.
pub fn apsidal_precession(times: &[f64], longitude: &[f64]) -> ApsidalPrecession {
    assert!(
        times.len() == longitude.len() && times.len() >= 3,
        "apsidal_precession needs matching series of at least 3 samples"
    );
    let unwrapped = unwrap_phase(longitude, 1);
    let fit = line_fit(times, &unwrapped);
    let rate_error = slope_standard_error(times, &fit);
    let turned = (unwrapped[unwrapped.len() - 1] - unwrapped[0]).abs();
    ApsidalPrecession {
        rate: fit.slope,
        rate_error,
        angle_turned: turned,
        rms: fit.rms,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use roche_potential::KeplerElements;

    #[test]
    fn a_planted_precessing_ring_is_measured() {
        // A ring of 64 particles on one Kepler ellipse (e = 0.05, spread in true anomaly) whose
        // apse turns at ω = 0.03 (inertial), seen from axes rotating at Ω = 1: every particle
        // of an ellipse has the same e vector, so the disc e is 0.05 and the fitted rate ω to
        // round-off (1e-12); without the frame rotation the rate would read ω − 1.
        let (gm, a, e, omega) = (1.0 / 1.1, 0.3, 0.05, 0.03);
        let (mut times, mut lon, mut lon_rot) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..200 {
            let t = 0.25 * k as f64;
            let varpi_in = 0.4 + omega * t;
            let (mut x, mut y, mut vx, mut vy, mut m) = (vec![], vec![], vec![], vec![], vec![]);
            for j in 0..64 {
                let nu = std::f64::consts::TAU * j as f64 / 64.0;
                let el = KeplerElements::new(gm, a, e, varpi_in - t, nu, true);
                let ([px, py], [ux, uy]) = el.to_state();
                x.push(px);
                y.push(py);
                vx.push(ux);
                vy.push(uy);
                m.push(1.0);
            }
            let d = inertial_disc_eccentricity(gm, &x, &y, &vx, &vy, &m, t);
            assert!((d.eccentricity - e).abs() < 1e-12, "{}", d.eccentricity);
            times.push(t);
            lon.push(d.longitude_of_periastron);
            let r = inertial_disc_eccentricity(gm, &x, &y, &vx, &vy, &m, 0.0);
            lon_rot.push(r.longitude_of_periastron);
        }
        let fit = apsidal_precession(&times, &lon);
        assert!((fit.rate - omega).abs() < 1e-12 && fit.rate_error < 1e-12);
        assert!((fit.angle_turned - omega * 49.75).abs() < 1e-10);
        let rot = apsidal_precession(&times, &lon_rot);
        assert!((rot.rate - (omega - 1.0)).abs() < 1e-12);
    }
}
