//! The M4 cubic spline (Monaghan & Lattanzio 1985) in 2-D, support radius `2h`.
//!
//! With `q = r / h` and `σ = 10 / (7π h²)`:
//!
//! ```text
//! W = σ (1 - 3/2 q² + 3/4 q³)   0 ≤ q < 1
//! W = σ (2 - q)³ / 4            1 ≤ q < 2
//! W = 0                         q ≥ 2
//! ```

use super::Kernel;

/// The cubic-spline kernel (Monaghan 1992), the seed's kernel.
#[derive(Debug, Clone, Copy, Default)]
pub struct CubicSpline;

const NORM_2D: f64 = 10.0 / (7.0 * std::f64::consts::PI);

impl Kernel for CubicSpline {
    const SUPPORT: f64 = 2.0;

    #[inline(always)]
    fn w(r: f64, h: f64) -> f64 {
        let q = r / h;
        let sigma = NORM_2D / (h * h);
        if q < 1.0 {
            sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            sigma * 0.25 * t * t * t
        } else {
            0.0
        }
    }

    #[inline(always)]
    fn grad_over_r(r: f64, h: f64) -> f64 {
        let q = r / h;
        let s = NORM_2D / (h * h * h * h);
        if q < 1.0 {
            s * (-3.0 + 2.25 * q)
        } else if q < 2.0 {
            let t = 2.0 - q;
            -s * 0.75 * t * t / q
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫ W d²r = 2π ∫₀^{2h} W r dr by composite Simpson with 4000 panels: error ~1e-12
    /// (the spline is C² with piecewise-cubic pieces; its breakpoint at q = 1 falls on a node).
    fn radial_integral(f: impl Fn(f64) -> f64, h: f64) -> f64 {
        let n = 4000;
        let dr = 2.0 * h / n as f64;
        let mut s = 0.0;
        for i in 0..=n {
            let r = i as f64 * dr;
            let wgt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            s += wgt * f(r);
        }
        s * dr / 3.0
    }

    #[test]
    fn normalised_in_two_dimensions() {
        for h in [0.01, 0.37, 2.0] {
            let m = radial_integral(|r| std::f64::consts::TAU * r * CubicSpline::w(r, h), h);
            assert!((m - 1.0).abs() < 1e-10, "h = {h}: ∫W = {m}");
        }
    }

    #[test]
    fn gradient_matches_finite_difference() {
        // Central difference with step 1e-7 h: truncation ~1e-13, round-off ~1e-9 relative.
        let h = 0.3;
        for q in [0.1, 0.5, 0.9, 1.2, 1.7, 1.99] {
            let r = q * h;
            let d = 1e-7 * h;
            let fd = (CubicSpline::w(r + d, h) - CubicSpline::w(r - d, h)) / (2.0 * d);
            let an = r * CubicSpline::grad_over_r(r, h);
            assert!(
                (fd - an).abs() < 1e-6 * an.abs().max(1e-3),
                "q = {q}: {fd} vs {an}"
            );
        }
        assert_eq!(CubicSpline::w(2.0 * h, h), 0.0);
        assert_eq!(CubicSpline::grad_over_r(2.5 * h, h), 0.0);
    }

    #[test]
    fn second_moment_of_gradient_gives_the_viscosity_constant() {
        // 2π ∫ r² ∂W/∂r dr = -2 for any normalised 2-D kernel: this integral is what makes the
        // continuum limit of the linear viscosity term ζ c h / 8 (Murray 1996, eq. 7).
        let h = 0.01;
        let m = radial_integral(
            |r| std::f64::consts::TAU * r * r * r * CubicSpline::grad_over_r(r, h),
            h,
        );
        assert!((m + 2.0).abs() < 1e-9, "{m}");
    }
}
