//! SPH smoothing kernels in two dimensions.
//!
//! A kernel is chosen once, outside the hot loops: the density and force passes are generic
//! over [`Kernel`], so each choice compiles to its own loop with no branch on the kernel.

mod cubic_spline;

pub use cubic_spline::CubicSpline;

/// A 2-D smoothing kernel `W(r, h)` normalised so that `∫ W d²r = 1`.
pub trait Kernel: Copy + Send + Sync + 'static {
    /// Support radius in units of `h`: `W = 0` for `r ≥ SUPPORT · h`.
    const SUPPORT: f64;

    /// `W(r, h)` in units of length⁻².
    fn w(r: f64, h: f64) -> f64;

    /// `(1/r) ∂W/∂r` in units of length⁻⁴, finite at `r = 0`, so that
    /// `∇_a W(r_a - r_b) = (r_a - r_b) · grad_over_r(|r_a - r_b|, h)`.
    fn grad_over_r(r: f64, h: f64) -> f64;
}
