//! Azimuthally averaged surface density with a Gaussian radial kernel, for particle sets
//! whose radial sampling is coarse or structured.
//!
//! A particle disk laid in rings (the seed's set-up) stays a set of Lagrangian rings when
//! the flow is pressure-free: as it spreads, the ring spacing grows past any fixed annulus
//! width and a binned profile alternates between full and empty bins. Spreading each
//! particle's mass over radius with a normalised Gaussian of standard deviation `w`,
//!
//! ```text
//! Σ_w(r) = (1 / 2π r) Σ_a m_a g_w(r - r_a),   g_w(x) = exp(-x²/2w²) / (w √(2π)),
//! ```
//!
//! removes that aliasing once `w` is comparable to the ring spacing (the ripple of a
//! Gaussian sampled at spacing Δ is about `exp(-2π² w²/Δ²)`: 1e-4 at Δ = 1.5 w). The same
//! smoothing applied to an exact profile,
//!
//! ```text
//! Σ_w(r) = (1 / r) ∫ r' Σ(r') g_w(r - r') dr',
//! ```
//!
//! gives the quantity to compare with, so the smoothing introduces no bias into a fit or an
//! L1 error; it only limits the radial resolution to about `w`.

use std::f64::consts::PI;

use crate::gauss_hermite::GaussHermite;

/// The kernel is cut at ±`CUTOFF` standard deviations (its weight beyond is 6e-16).
pub const CUTOFF: f64 = 8.0;

/// Σ_w at each radius in `radii` from particles at `(x, y)` with masses `mass`, for a
/// Gaussian radial kernel of standard deviation `width` (length). Units: mass/length².
///
/// Particles are sorted by radius once, so the cost is `O(N log N + n_r · k)` with `k` the
/// particles within ±8 w of a radius. Sums run in radius order, so the result does not
/// depend on the particle order beyond round-off of equal radii.
///
/// # Panics
/// If the slices differ in length or `width` is not positive.
pub fn smoothed_surface_density(
    x: &[f64],
    y: &[f64],
    mass: &[f64],
    radii: &[f64],
    width: f64,
) -> Vec<f64> {
    assert!(
        x.len() == y.len() && y.len() == mass.len(),
        "particle slices differ in length"
    );
    let radius: Vec<f64> = x.iter().zip(y).map(|(&x, &y)| x.hypot(y)).collect();
    smoothed_radial_density(&radius, mass, radii, width)
}

/// Σ_w at each radius in `radii` of masses `mass` placed at radii `radius` (each spread
/// over its annulus): the same estimate as [`smoothed_surface_density`] for any radial
/// coordinate, e.g. the guiding-centre radius of [`crate::guiding_centre`].
/// Units: mass/length².
///
/// # Panics
/// If the slices differ in length or `width` is not positive.
pub fn smoothed_radial_density(
    radius: &[f64],
    mass: &[f64],
    radii: &[f64],
    width: f64,
) -> Vec<f64> {
    assert_eq!(radius.len(), mass.len(), "mass slices differ in length");
    assert!(width > 0.0, "smoothing width must be > 0");
    let mut by_radius: Vec<(f64, f64)> = radius.iter().copied().zip(mass.iter().copied()).collect();
    by_radius.sort_by(|a, b| a.0.total_cmp(&b.0));
    let norm = 1.0 / (width * (2.0 * PI).sqrt());
    radii
        .iter()
        .map(|&r| {
            let lo = by_radius.partition_point(|p| p.0 < r - CUTOFF * width);
            let hi = by_radius.partition_point(|p| p.0 <= r + CUTOFF * width);
            let sum: f64 = by_radius[lo..hi]
                .iter()
                .map(|&(ra, m)| m * (-0.5 * ((r - ra) / width).powi(2)).exp())
                .sum();
            sum * norm / (2.0 * PI * r)
        })
        .collect()
}

/// The same smoothing applied to a continuous profile `sigma(r')`, at radius `r`:
/// `(1/r) ∫ r' Σ(r') g_w(r - r') dr'`, the Gaussian average of `r' Σ(r')` about `r`
/// (`Σ = 0` for `r' ≤ 0`) by the given Gauss–Hermite rule. It is exact for polynomials of
/// degree below twice its node count; for a ring of e-folding width `l ≥ 2.5 w`, 10 nodes
/// give 1e-9 of the peak.
pub fn smooth_profile(sigma: impl Fn(f64) -> f64, r: f64, width: f64, rule: &GaussHermite) -> f64 {
    rule.gaussian_average(r, width, |rp| if rp > 0.0 { rp * sigma(rp) } else { 0.0 }) / r
}

/// Gauss–Legendre nodes per panel of [`smoothed_binned_density`]; panels are at most half a
/// smoothing width long, over which 4 nodes integrate the Gaussian to ~1e-9 of itself.
const PANEL_NODES: usize = 4;

/// A binned profile smoothed as [`smooth_profile`] smooths a continuous one: `Σ_w(r) = (1/r)
/// ∫ r' Σ(r') g_w(r − r') dr'` at each radius in `radii`, with `Σ(r')` the step function
/// that is `sigma[k]` on `[edges[k], edges[k + 1])` (a mesh's azimuthal average) and zero
/// outside the bins. Each cell's part of the integral is taken exactly enough by
/// Gauss–Legendre panels at most `width / 2` long, within ±8 w of `r`. The particles'
/// [`smoothed_surface_density`] with the same `width` then measures the same thing on the
/// same radii, so the two methods' profiles can be compared point by point with no bias from
/// the smoothing. Units: those of `sigma`.
///
/// # Panics
/// If `edges` is not one longer than `sigma` and ascending, or `width` is not positive.
pub fn smoothed_binned_density(
    edges: &[f64],
    sigma: &[f64],
    radii: &[f64],
    width: f64,
) -> Vec<f64> {
    assert_eq!(edges.len(), sigma.len() + 1, "one more edge than bins");
    assert!(edges.windows(2).all(|w| w[1] > w[0]), "edges must ascend");
    assert!(width > 0.0, "smoothing width must be > 0");
    assert!(radii.iter().all(|&r| r > 0.0), "radii must be > 0");
    let rule = crate::quadrature::GaussLegendre::new(PANEL_NODES);
    let norm = 1.0 / (width * (2.0 * PI).sqrt());
    radii
        .iter()
        .map(|&r| {
            let (lo, hi) = (r - CUTOFF * width, r + CUTOFF * width);
            let first = edges.partition_point(|&e| e <= lo).saturating_sub(1);
            let mut sum = 0.0;
            for (k, &value) in sigma.iter().enumerate().skip(first) {
                let (a, b) = (edges[k].max(lo).max(0.0), edges[k + 1].min(hi));
                if edges[k] >= hi {
                    break;
                }
                if b <= a {
                    continue;
                }
                let panels = ((b - a) / (0.5 * width)).ceil() as usize;
                let step = (b - a) / panels as f64;
                for p in 0..panels {
                    let a_p = a + p as f64 * step;
                    sum += value
                        * rule.integrate(a_p, a_p + step, |rp| {
                            rp * (-0.5 * ((r - rp) / width).powi(2)).exp()
                        });
                }
            }
            sum * norm / r
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cells wider than the kernel (3 w, six panels each) with unequal values, at radii by the
    /// first edge (part of the kernel beyond the mesh) and across cell boundaries: the panels
    /// against composite Simpson with 20,000 intervals per cell (the reference is converged to
    /// 1e-12), to 1e-9 of the values.
    #[test]
    fn wide_cells_and_the_mesh_edge_are_integrated_exactly_enough() {
        let w = 0.01;
        let edges = [0.1, 0.13, 0.16, 0.19];
        let sigma = [1.0, 3.0, 0.5];
        let simpson = |r: f64| {
            let mut total = 0.0;
            for (k, &s) in sigma.iter().enumerate() {
                let (a, b) = (edges[k], edges[k + 1]);
                let n = 20_000;
                let h = (b - a) / n as f64;
                let f = |rp: f64| rp * (-0.5 * ((r - rp) / w).powi(2)).exp();
                let mut sum = f(a) + f(b);
                for i in 1..n {
                    sum += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
                }
                total += s * sum * h / 3.0;
            }
            total / (w * (2.0 * PI).sqrt() * r)
        };
        let radii = [0.1005, 0.105, 0.13, 0.1444, 0.16, 0.1899, 0.2];
        for (&r, &s) in radii
            .iter()
            .zip(&smoothed_binned_density(&edges, &sigma, &radii, w))
        {
            let exact = simpson(r);
            assert!((s - exact).abs() < 1e-9, "r = {r}: {s} against {exact}");
        }
    }

    /// A uniform binned profile smooths to itself away from its ends (to the ±8 w cut, 6e-16):
    /// the kernel's weight of `r'` averages to `r` exactly. Binned values of a Gaussian ring
    /// (each bin's value at its centre) smooth to the smoothed continuous ring to the
    /// midpoint error of the bins, `Δ² |Σ_w''| / 24`: at most 5.5e-4 of the peak for the
    /// seed's ring (l = 2.5 w, Δ = w/4; `Σ_w` a Gaussian of standard deviation
    /// (l²/2 + w²)^½ and 0.87 of the peak), the bound's 6e-4.
    #[test]
    fn binned_profiles_smooth_like_continuous_ones() {
        let w = 0.01;
        let edges: Vec<f64> = (0..=400).map(|k| 0.4 + 0.0025 * k as f64).collect();
        let ones = vec![1.0; 400];
        let at = [0.6, 0.85, 1.1];
        for s in smoothed_binned_density(&edges, &ones, &at, w) {
            assert!((s - 1.0).abs() < 1e-12, "{s}");
        }
        let ring = |r: f64| (-((r - 0.85) / 0.025).powi(2)).exp();
        let cells: Vec<f64> = edges
            .windows(2)
            .map(|e| ring(0.5 * (e[0] + e[1])))
            .collect();
        let rule = GaussHermite::new(10);
        let radii: Vec<f64> = (0..50).map(|k| 0.75 + 0.004 * k as f64).collect();
        let binned = smoothed_binned_density(&edges, &cells, &radii, w);
        for (&r, &s) in radii.iter().zip(&binned) {
            let exact = smooth_profile(ring, r, w, &rule);
            assert!((s - exact).abs() < 6e-4, "r = {r}: {s} against {exact}");
        }
    }

    /// Particles laid in rings of equal spacing Δ = w: the smoothed estimate of a smooth
    /// profile equals the smoothed exact profile to the ripple level (~e^{-2π²} ≈ 3e-9) plus
    /// the midpoint error of representing each annulus by one ring (~Δ² Σ''/24).
    #[test]
    fn ringed_particles_match_the_smoothed_exact_profile() {
        let sigma = |r: f64| (-((r - 1.0) / 0.2).powi(2)).exp();
        let dr = 0.005;
        let (mut x, mut y, mut m) = (Vec::new(), Vec::new(), Vec::new());
        let mut r = 0.2 + 0.5 * dr;
        while r < 1.8 {
            let n = 400;
            let ring_mass = 2.0 * PI * r * dr * sigma(r);
            for j in 0..n {
                let phi = 2.0 * PI * j as f64 / n as f64;
                x.push(r * phi.cos());
                y.push(r * phi.sin());
                m.push(ring_mass / n as f64);
            }
            r += dr;
        }
        let rule = GaussHermite::new(16);
        let radii = [0.6, 0.8, 1.0, 1.2, 1.4];
        let est = smoothed_surface_density(&x, &y, &m, &radii, dr);
        for (&r, &e) in radii.iter().zip(&est) {
            let exact = smooth_profile(sigma, r, dr, &rule);
            assert!((e - exact).abs() < 2e-4 * exact, "r = {r}: {e} vs {exact}");
        }
    }

    #[test]
    fn smoothing_a_linear_profile_in_r_sigma_is_exact() {
        // r Σ linear in r: the Gaussian average of a linear function is exact.
        let sigma = |r: f64| 3.0 - 1.0 / r;
        let rule = GaussHermite::new(16);
        let r = 1.3;
        let s = smooth_profile(sigma, r, 0.01, &rule);
        assert!((s - sigma(r)).abs() < 1e-10, "{s} vs {}", sigma(r));
    }
}
