//! Analytic solutions for a viscously spreading ring in a thin Keplerian disk
//! (Lynden-Bell & Pringle 1974, MNRAS 168, 603; Pringle 1981, ARA&A 19, 137), the
//! reference the seed paper's ring test (Murray, "Angular Momentum Transport in
//! Simulations of Accretion Disks", §3, eq. 8 and Fig. 1) is compared with.
//! The reference numbers in the tests come from an independent SciPy computation and,
//! where stated, mpmath.
//!
//! Units: any consistent set (the code's are G M = 1, lengths in the binary
//! separation). Radii `r`, `r0` and widths are lengths; `nu` is a kinematic viscosity
//! (length²/time); `t` a time; `mass` a mass; surface densities Σ are mass/length²;
//! velocities length/time.
//!
//! The surface density obeys (Pringle 1981, §2)
//!
//! ```text
//! ∂Σ/∂t = (3/R) ∂/∂R [ R^{1/2} ∂/∂R (ν Σ R^{1/2}) ],
//! v_R   = −3 / (Σ R^{1/2}) ∂/∂R (ν Σ R^{1/2}).
//! ```
//!
//! A ring of mass m released at R0 at t = 0 spreads as (x = R/R0, τ = 12νt/R0²)
//!
//! ```text
//! Σ(x, τ) = m/(π R0²) τ^{-1} x^{-1/4} exp(−(1 + x²)/τ) I_{±1/4}(2x/τ)
//!         = m/(π R0²) τ^{-1} x^{-1/4} exp(−(1 − x)²/τ) Ĩ_{±1/4}(2x/τ),
//! ```
//!
//! where `Ĩ_ν(z) = e^{-z} I_ν(z)` is [`bessel_i_scaled`]. The second form never
//! overflows (`I_ν(z)` itself overflows an `f64` once z passes about 700), and it is
//! the form evaluated here,
//! with `(1 − x)²/τ` computed as `(R − R0)²/(12νt)`. The order selects the inner
//! boundary condition at R = 0 ([`InnerBoundary`]).

use std::f64::consts::PI;
use std::ops::Range;
use std::sync::OnceLock;

use crate::bessel::bessel_i_scaled;
use crate::quadrature::GaussLegendre;

/// The condition at R = 0 that picks the Bessel order of the ring solution (derived
/// from the small-argument behaviour of `I_{±1/4}`: the torque `∝ ν Σ R^{1/2}` vanishes
/// at the origin for `+1/4`, the mass flux for `−1/4`; checked numerically).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum InnerBoundary {
    /// Zero viscous torque at the origin, `I_{+1/4}` (Pringle 1981's standard
    /// solution): Σ is finite at R = 0 and mass drains into the origin, so the disk
    /// mass falls while the total angular momentum is conserved exactly.
    ZeroTorque,
    /// Zero mass flux at the origin, `I_{−1/4}`: Σ ∝ R^{−1/2} near R = 0, the mass is
    /// conserved exactly and the angular momentum grows (a torque acts at the origin).
    ZeroFlux,
}

impl InnerBoundary {
    /// +1 for zero torque, −1 for zero flux: the solution uses `I_{sign·l}`.
    fn order_sign(self) -> f64 {
        match self {
            Self::ZeroTorque => 1.0,
            Self::ZeroFlux => -1.0,
        }
    }
}

/// Γ(5/4), from mpmath 1.3.0 (`mpmath.gamma(1.25)` = 0.906402477055477...).
const GAMMA_5_4: f64 = 0.906_402_477_055_477;

/// The constant-ν spreading kernel (derived from the ring solution by linearity;
/// checked against an independent finite-volume solution to 6 significant figures),
///
/// ```text
/// K(R, R', t) = (R'/(6νt)) (R'/R)^{1/4} exp(−(R − R')²/(12νt)) Ĩ_{±1/4}(R R'/(6νt)),
/// ```
///
/// i.e. `2π R'` times the ring solution of unit mass at R' (units 1/length). `delta`
/// is `R' − R`, passed separately so that callers whose kernel is narrow can supply
/// it without the cancellation of subtracting two nearly equal radii. At R = 0 the
/// zero-torque kernel takes its finite limit
/// `(R'/a) R'^{1/2} (2a)^{−1/4} exp(−R'²/(2a)) / Γ(5/4)` with a = 6νt (from
/// `Ĩ_ν(z) → (z/2)^ν / Γ(1 + ν)`), and the zero-flux kernel diverges (+∞).
fn spreading_kernel(r: f64, r_source: f64, delta: f64, nu_t: f64, boundary: InnerBoundary) -> f64 {
    let a = 6.0 * nu_t;
    let gaussian = (-(delta * delta) / (2.0 * a)).exp();
    if r == 0.0 {
        return match boundary {
            InnerBoundary::ZeroTorque => {
                (r_source / a) * r_source.sqrt() * (2.0 * a).sqrt().sqrt().recip() * gaussian
                    / GAMMA_5_4
            }
            InnerBoundary::ZeroFlux => f64::INFINITY,
        };
    }
    let order = 0.25 * boundary.order_sign();
    (r_source / a)
        * (r_source / r).sqrt().sqrt()
        * gaussian
        * bessel_i_scaled(order, r * r_source / a)
}

/// Surface density of a ring of mass `mass` released at radius `r0` at t = 0 and
/// spread for a time `t` by a constant kinematic viscosity `nu`, at radius `r`
/// (Lynden-Bell & Pringle 1974, MNRAS 168, 603; Pringle 1981, ARA&A 19, 137, his
/// eq. 2.13, equation number not checked):
///
/// ```text
/// Σ(R, t) = m/(π R0² τ) x^{−1/4} exp(−(1 − x)²/τ) Ĩ_{±1/4}(2x/τ),  x = R/R0,  τ = 12νt/R0².
/// ```
///
/// Units: mass/length². Requires `r ≥ 0`, `r0 > 0`, `nu ≥ 0`, `t ≥ 0`.
///
/// - At `t = 0` (or `nu = 0`) the solution is the Dirac ring itself, which is not a
///   function: this returns 0 for every `r ≠ r0` and +∞ at `r == r0`.
/// - At `r = 0` the zero-torque solution takes its finite limit
///   `m/(π R0²) τ^{−5/4} e^{−1/τ} / Γ(5/4)`; the zero-flux one is +∞ (Σ ∝ R^{−1/2}).
pub fn ring_green_constant_nu(
    r: f64,
    r0: f64,
    mass: f64,
    nu: f64,
    t: f64,
    boundary: InnerBoundary,
) -> f64 {
    let nu_t = nu * t;
    if nu_t == 0.0 {
        return if r == r0 { f64::INFINITY } else { 0.0 };
    }
    mass / (2.0 * PI * r0) * spreading_kernel(r, r0, r0 - r, nu_t, boundary)
}

/// The variables of the power-law ring solution: `γ = 1 − n/2` and `D t = 3 ν0 γ² t`, the
/// diffusivity in `z = R^γ` times the time (length^{2γ}).
fn power_law_diffusion(nu0: f64, n: f64, t: f64) -> (f64, f64) {
    let gamma = 1.0 - 0.5 * n;
    (gamma, 3.0 * nu0 * gamma * gamma * t)
}

/// Surface density of a spreading ring for the power-law viscosity
/// `ν(R) = nu0 · R^n` with `n < 2` (our derivation, which reduces to the constant-ν
/// solution for n = 0; checked against an independent finite-volume solver to about
/// 1e-6 for n = 0.5, 1 and −0.5):
///
/// ```text
/// Σ(R, t) = (γ m / 2π) R^{−1/2−n} (1/(2Dt)) (z z0)^l exp(−(z − z0)²/(4Dt)) Ĩ_{±l}(z z0/(2Dt)),
/// γ = 1 − n/2,  z = R^γ,  z0 = R0^γ,  D = 3 ν0 γ²,  l = 1/(4γ) = 1/(4 − 2n),
/// ```
///
/// the scaled-Bessel form of `exp(−(z² + z0²)/(4Dt)) I_{±l}(z z0/(2Dt))`; `+l` for
/// [`InnerBoundary::ZeroTorque`], `−l` for [`InnerBoundary::ZeroFlux`]. For n = 0 it
/// is [`ring_green_constant_nu`] exactly. Orders: n = 1/2 gives l = 1/3, n = 1 gives
/// 1/2, n = −3/2 gives 1/7.
///
/// Units: mass/length², with `nu0` in length^{2−n}/time. Requires `r > 0` (the limit
/// at R = 0 depends on n and is not evaluated: `r = 0` gives NaN), `r0 > 0`,
/// `nu0 ≥ 0`, `t ≥ 0`, `n < 2`. At `t = 0` it returns 0 for `r ≠ r0` and +∞ at
/// `r == r0`, as [`ring_green_constant_nu`] does.
pub fn ring_green_power_law(
    r: f64,
    r0: f64,
    mass: f64,
    nu0: f64,
    n: f64,
    t: f64,
    boundary: InnerBoundary,
) -> f64 {
    let (gamma, d_t) = power_law_diffusion(nu0, n, t);
    if d_t == 0.0 {
        return if r == r0 { f64::INFINITY } else { 0.0 };
    }
    if r == 0.0 {
        return f64::NAN;
    }
    let l = 0.25 / gamma;
    let z = r.powf(gamma);
    let z0 = r0.powf(gamma);
    let dz = z - z0;
    gamma * mass / (2.0 * PI)
        * r.powf(-0.5 - n)
        * (0.5 / d_t)
        * (z * z0).powf(l)
        * (-(dz * dz) / (4.0 * d_t)).exp()
        * bessel_i_scaled(l * boundary.order_sign(), z * z0 / (2.0 * d_t))
}

/// Radial velocity of the constant-ν spreading ring, positive outwards (derived from
/// the ring solution and `v_R = −3/(Σ R^{1/2}) ∂(ν Σ R^{1/2})/∂R`; continuity checked
/// to 1e-9; the zero-torque form is also that of fosite's `tests/pringle.f90`):
///
/// ```text
/// zero torque:  v_R = (6ν/(R0 τ)) [x − I_{−3/4}(2x/τ) / I_{1/4}(2x/τ)],
/// zero flux:    v_R = (6ν/(R0 τ)) [x − I_{3/4}(2x/τ) / I_{−1/4}(2x/τ)],
/// ```
///
/// with x = R/R0, τ = 12νt/R0² (the ratio is evaluated with scaled Bessel functions,
/// whose exponential factors cancel). Gas moves inwards inside R ≈ R0 and outwards
/// outside. Independent of the ring mass. Units: length/time.
///
/// Requires `r ≥ 0`, `r0 > 0`, `nu > 0` and `t > 0`; at `t = 0` the delta ring has no
/// velocity field and NaN is returned. At r = 0: −∞ for zero torque (mass drains into
/// the origin through a vanishing area at a finite rate), 0 for zero flux. For
/// τ ≪ 1 the bracket cancels to about τ of its terms, so the relative round-off is
/// about ε/τ.
pub fn ring_radial_velocity_constant_nu(
    r: f64,
    r0: f64,
    nu: f64,
    t: f64,
    boundary: InnerBoundary,
) -> f64 {
    let tau = 12.0 * nu * t / (r0 * r0);
    let x = r / r0;
    let z = 2.0 * x / tau;
    let ratio = match boundary {
        InnerBoundary::ZeroTorque => bessel_i_scaled(-0.75, z) / bessel_i_scaled(0.25, z),
        InnerBoundary::ZeroFlux => bessel_i_scaled(0.75, z) / bessel_i_scaled(-0.25, z),
    };
    6.0 * nu / (r0 * tau) * (x - ratio)
}

/// How far the kernel of [`convolve_initial_profile`] and the Gaussian of
/// [`GaussianRing`] are integrated, in units of their e-folding widths:
/// `exp(−8²) ≈ 1.6e-28` of the peak is left out.
pub const TRUNCATION_WIDTHS: f64 = 8.0;

/// Gauss–Legendre nodes used by [`GaussianRing::surface_density`] and
/// [`GaussianRing::mass`].
///
/// The integrand of the convolution is the product of two Gaussians, the initial
/// ring (e-folding width l) and the kernel (width `w = √(12νt)`), times factors that
/// vary slowly on either scale. The integral runs over the overlap of their windows,
/// `±8 l` around R0 and `±8 w` around R, so it never spans more than 16 e-folding
/// widths of the narrower factor (about 23 of the product), whatever τ is: a rule
/// that resolves this one shape is accurate for every t. The hardest case is
/// `w ≈ l`. Measured against a 1024-node rule for 1e-8 ≤ 12νt/R0² ≤ 1 and
/// l/R0 = 0.029, 0.03, 0.1, 0.14, both boundary conditions: 64 nodes err by at most
/// 1.3e-13 relative at the peak and 1.3e-13 of the peak anywhere (48 nodes: 4e-8,
/// 32 nodes: 6e-4), against the 1e-8 needed at 12νt/R0² ≥ 1e-4. More nodes only
/// cost time in the viscosity fit, which evaluates this thousands of times.
pub const GAUSSIAN_RING_NODES: usize = 64;

fn gaussian_ring_rule() -> &'static GaussLegendre {
    static RULE: OnceLock<GaussLegendre> = OnceLock::new();
    RULE.get_or_init(|| GaussLegendre::new(GAUSSIAN_RING_NODES))
}

/// Surface density at radius `r` and time `t` grown from an arbitrary initial profile
/// `sigma0(R')` that vanishes outside `support`, under a constant viscosity `nu`:
/// by linearity of the diffusion equation
///
/// ```text
/// Σ(R, t) = ∫ K(R, R', t) Σ0(R') dR',
/// K(R, R', t) = (R'/(6νt)) (R'/R)^{1/4} exp(−(R − R')²/(12νt)) Ĩ_{±1/4}(R R'/(6νt)).
/// ```
///
/// The integral is evaluated with `rule` over the part of `support` (clipped at 0)
/// that lies within `±8 √(12νt)` of `r`, outside which the kernel is below
/// `e^{−64}` of its peak; the nodes are placed by their offset `R' − R`, so a
/// narrow kernel loses nothing to cancellation. How many nodes are needed depends on
/// how smooth `sigma0` is on the scale of that window (see [`GAUSSIAN_RING_NODES`]
/// for a Gaussian). If `support` reaches R' = 0, the kernel's `R'^{3/2}` (zero
/// torque) or `R'` (zero flux) behaviour there slows the convergence.
///
/// When the kernel is narrower than the floating-point spacing at `r`
/// (`8 √(12νt) ≤ ε r`, in particular at t = 0) the result is the initial profile
/// `sigma0(r)` (0 outside `support`). Units: those of `sigma0`.
pub fn convolve_initial_profile(
    sigma0: impl Fn(f64) -> f64,
    support: Range<f64>,
    rule: &GaussLegendre,
    r: f64,
    nu: f64,
    t: f64,
    boundary: InnerBoundary,
) -> f64 {
    let nu_t = nu * t;
    let reach = TRUNCATION_WIDTHS * (12.0 * nu_t).sqrt();
    if nu_t == 0.0 || reach <= f64::EPSILON * r {
        return if support.contains(&r) { sigma0(r) } else { 0.0 };
    }
    // The window as offsets R' − R from the evaluation radius.
    let lo = (support.start.max(0.0) - r).max(-reach);
    let hi = (support.end - r).min(reach);
    if hi <= lo {
        return 0.0;
    }
    let mid = 0.5 * (lo + hi);
    let half = 0.5 * (hi - lo);
    let sum: f64 = rule
        .nodes()
        .iter()
        .zip(rule.weights())
        .map(|(&node, &weight)| {
            let delta = mid + half * node;
            let r_source = r + delta;
            weight * spreading_kernel(r, r_source, delta, nu_t, boundary) * sigma0(r_source)
        })
        .sum();
    half * sum
}

/// Surface density at radius `r` and time `t` grown from an initial profile `sigma0(R')` that
/// vanishes outside `support`, under the power-law viscosity `ν(R) = nu0 · R^n` (`n < 2`),
/// by linearity (the kernel is `2π R'` times [`ring_green_power_law`] of unit mass at R'):
///
/// ```text
/// Σ(R, t) = ∫ 2π R' G_n(R; R', t) Σ0(R') dR'.
/// ```
///
/// The kernel is a Gaussian in `z' = R'^γ` (γ = 1 − n/2) of e-folding width `√(4 D t)`,
/// `D = 3 ν0 γ²`, times slowly varying factors; the integral runs with `rule` over the part of
/// `support` (clipped at 0) whose `z'` lies within `±8 √(4 D t)` of `R^γ`, outside which the
/// kernel is below `e^{−64}` of its peak. For n = 0 this is [`convolve_initial_profile`] (the
/// two agree to round-off, but this one places its nodes by `R'`, not by `R' − R`, and so
/// loses relative accuracy once the kernel is narrower than about `1e-8 R`). At t = 0 (or
/// `nu0 = 0`) the result is the initial profile. Units: those of `sigma0`; `nu0` in
/// length^{2−n}/time. Requires `r > 0`.
#[allow(clippy::too_many_arguments)]
pub fn convolve_initial_profile_power_law(
    sigma0: impl Fn(f64) -> f64,
    support: Range<f64>,
    rule: &GaussLegendre,
    r: f64,
    nu0: f64,
    n: f64,
    t: f64,
    boundary: InnerBoundary,
) -> f64 {
    let (gamma, d_t) = power_law_diffusion(nu0, n, t);
    if d_t == 0.0 {
        return if support.contains(&r) { sigma0(r) } else { 0.0 };
    }
    let z = r.powf(gamma);
    let reach = TRUNCATION_WIDTHS * (4.0 * d_t).sqrt();
    let lo = support
        .start
        .max(0.0)
        .max((z - reach).max(0.0).powf(1.0 / gamma));
    let hi = support.end.min((z + reach).powf(1.0 / gamma));
    if hi <= lo {
        return 0.0;
    }
    2.0 * PI
        * rule.integrate(lo, hi, |r_source| {
            r_source
                * ring_green_power_law(r, r_source, 1.0, nu0, n, t, boundary)
                * sigma0(r_source)
        })
}

/// A Gaussian ring, the initial condition of the seed paper's ring test
/// (Murray, §3 eq. 8; its Fig. 1 uses r0 = 0.85, l = 0.025, Σ0 = 1):
///
/// ```text
/// Σ0(R) = sigma0 · exp(−(R − r0)² / width²).
/// ```
///
/// Note that `width` is the e-folding length l of eq. 8, not a standard deviation: a
/// profile written `exp(−(R − R0)²/(2σ²))` has `width = σ√2`.
/// Units: `sigma0` mass/length², `r0` and `width` lengths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaussianRing {
    /// Peak surface density Σ0 (mass/length²).
    pub sigma0: f64,
    /// Radius of the peak (length).
    pub r0: f64,
    /// E-folding half-width l (length).
    pub width: f64,
}

impl GaussianRing {
    /// The initial profile `Σ0(R) = sigma0 · exp(−(R − r0)²/width²)` (mass/length²).
    pub fn initial(&self, r: f64) -> f64 {
        let u = (r - self.r0) / self.width;
        self.sigma0 * (-u * u).exp()
    }

    /// The radii the ring is integrated over: `[r0 − 8 l, r0 + 8 l]` clipped at 0.
    /// Outside it Σ0 is below `e^{−64} ≈ 1.6e-28` of its peak.
    pub fn support(&self) -> Range<f64> {
        let reach = TRUNCATION_WIDTHS * self.width;
        (self.r0 - reach).max(0.0)..self.r0 + reach
    }

    /// Total mass `M0 = 2π ∫_0^∞ R Σ0(R) dR` (mass), by [`GAUSSIAN_RING_NODES`]-point
    /// Gauss–Legendre quadrature over [`GaussianRing::support`]; accurate to about
    /// 1e-15 relative. When the ring is well clear of the origin (r0 ≫ l) this is
    /// `π^{3/2} sigma0 r0 l (1 + erf(r0/l)) + π sigma0 l² e^{−r0²/l²}` ≈
    /// `2 π^{3/2} sigma0 r0 l`.
    pub fn mass(&self) -> f64 {
        let support = self.support();
        2.0 * PI
            * gaussian_ring_rule().integrate(support.start, support.end, |r| r * self.initial(r))
    }

    /// Surface density at radius `r` after spreading for a time `t` under the constant
    /// viscosity `nu` (mass/length²): [`convolve_initial_profile`] of
    /// [`GaussianRing::initial`] over [`GaussianRing::support`] with
    /// [`GAUSSIAN_RING_NODES`] nodes (accuracy stated there). As t → 0 the kernel
    /// narrows to a delta and the result tends continuously to the initial profile,
    /// which is returned at t = 0.
    pub fn surface_density(&self, r: f64, nu: f64, t: f64, boundary: InnerBoundary) -> f64 {
        convolve_initial_profile(
            |r_source| self.initial(r_source),
            self.support(),
            gaussian_ring_rule(),
            r,
            nu,
            t,
            boundary,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn relative_error(value: f64, reference: f64) -> f64 {
        ((value - reference) / reference).abs()
    }

    /// `2π ∫_0^{r_max} R f(R) R^{p} dR` with R = s², dR = 2s ds, which removes the
    /// R^{1/2} behaviour of the integrand at the origin (zero flux: Σ ∝ R^{−1/2}).
    fn radial_moment(f: impl Fn(f64) -> f64, r_max: f64, power: f64) -> f64 {
        let rule = GaussLegendre::new(600);
        2.0 * PI
            * rule.integrate(0.0, r_max.sqrt(), |s| {
                let r = s * s;
                if r == 0.0 {
                    0.0
                } else {
                    r * f(r) * r.powf(power) * 2.0 * s
                }
            })
    }

    /// τ = 12νt/R0² with ν = 1, R0 = 1: t = τ/12.
    fn time_for_tau(tau: f64) -> f64 {
        tau / 12.0
    }

    /// Independent SciPy table, m = 1, R0 = 1: (τ, [π Σ(0.5), π Σ(1.0), π Σ(1.5)])
    /// as printed, and the same recomputed with mpmath 1.3.0 at 30 digits
    /// (`m/(π τ) x^{-1/4} exp(-(1+x²)/τ) besseli(1/4, 2x/τ)`).
    const TABLE_1_2: &[(f64, [f64; 3], [f64; 3])] = &[
        (
            0.016,
            [6.1505e-07, 2.231835, 2.6955e-07],
            [
                6.150536995377526e-7,
                2.231835140365323,
                2.6954611839525583e-7,
            ],
        ),
        (
            0.064,
            [3.795859e-02, 1.118483, 1.658257e-02],
            [
                0.037958587468093365,
                1.1184833795635167,
                0.01658257161443152,
            ],
        ),
        (
            0.128,
            [1.905165e-01, 0.7933875, 8.284498e-02],
            [0.1905164869305568, 0.7933875264278035, 0.08284498341880023],
        ),
        (
            0.256,
            [3.632740e-01, 0.5647763, 1.562171e-01],
            [0.36327402894473665, 0.5647763209797234, 0.15621714181327945],
        ),
        (
            0.512,
            [4.304363e-01, 0.4055670, 1.816873e-01],
            [0.4304363200362489, 0.405566953937602, 0.18168730934057678],
        ),
        (
            1.0,
            [3.829116e-01, 0.2981916, 1.684468e-01],
            [
                0.38291155290141005,
                0.29819159878790213,
                0.16844682296430066,
            ],
        ),
    ];

    #[test]
    fn green_function_reproduces_the_references_table() {
        for &(tau, printed, mpmath) in TABLE_1_2 {
            for (i, x) in [0.5, 1.0, 1.5].into_iter().enumerate() {
                let value = PI
                    * ring_green_constant_nu(
                        x,
                        1.0,
                        1.0,
                        1.0,
                        time_for_tau(tau),
                        InnerBoundary::ZeroTorque,
                    );
                // Half a unit in the last printed figure: two entries are printed to
                // 5 figures, the rest to 7 (which is 1e-6 relative or better).
                let figures = if printed[i] < 1e-6 { 5 } else { 7 };
                let last_digit = 10_f64.powi(printed[i].log10().floor() as i32 + 1 - figures);
                assert!(
                    (value - printed[i]).abs() <= 0.5 * last_digit,
                    "tau = {tau}, x = {x}: {value} vs printed {}",
                    printed[i]
                );
                assert!(
                    relative_error(value, mpmath[i]) < 1e-12,
                    "tau = {tau}, x = {x}: {value} vs mpmath {}",
                    mpmath[i]
                );
            }
        }
    }

    #[test]
    fn zero_flux_green_function_at_tau_0256() {
        // Independent SciPy value: π Σ(0.5) = 3.634718e-01; mpmath: 0.36347180511112936.
        let value = PI
            * ring_green_constant_nu(
                0.5,
                1.0,
                1.0,
                1.0,
                time_for_tau(0.256),
                InnerBoundary::ZeroFlux,
            );
        assert!(relative_error(value, 3.634718e-01) < 1e-6);
        assert!(relative_error(value, 0.36347180511112936) < 1e-12);
    }

    #[test]
    fn green_function_mass_and_angular_momentum_match_the_table() {
        // M(τ) zero torque (independent SciPy table, printed to 6 decimals); J = 1 for
        // zero torque; for zero flux M = 1 and J = 1.008379 (τ = 0.512), 1.040188
        // (τ = 1).
        let zero_torque_mass = [
            (0.016, 1.000000),
            (0.064, 1.000000),
            (0.128, 0.999978),
            (0.256, 0.998280),
            (0.512, 0.981639),
            (1.0, 0.932079),
        ];
        for (tau, expected) in zero_torque_mass {
            let t = time_for_tau(tau);
            let r_max = 1.0 + 8.0 * tau.sqrt();
            let sigma = |b| move |r| ring_green_constant_nu(r, 1.0, 1.0, 1.0, t, b);
            let mass = radial_moment(sigma(InnerBoundary::ZeroTorque), r_max, 0.0);
            assert!((mass - expected).abs() < 5e-7, "tau = {tau}: M = {mass}");
            let j = radial_moment(sigma(InnerBoundary::ZeroTorque), r_max, 0.5);
            assert!((j - 1.0).abs() < 1e-10, "tau = {tau}: J = {j}");
            let flux_mass = radial_moment(sigma(InnerBoundary::ZeroFlux), r_max, 0.0);
            assert!(
                (flux_mass - 1.0).abs() < 1e-10,
                "tau = {tau}: M = {flux_mass}"
            );
        }
        for (tau, expected) in [(0.512, 1.008379), (1.0, 1.040188)] {
            let t = time_for_tau(tau);
            let sigma =
                move |r| ring_green_constant_nu(r, 1.0, 1.0, 1.0, t, InnerBoundary::ZeroFlux);
            let j = radial_moment(sigma, 1.0 + 8.0 * tau.sqrt(), 0.5);
            assert!((j - expected).abs() < 5e-7, "tau = {tau}: J = {j}");
        }
    }

    #[test]
    fn radial_velocity_at_the_ring_radius() {
        // Independent SciPy values: v_R R0/ν at x = 1 is 0.757214 (τ = 0.05), 0.781497
        // (τ = 0.2); mpmath 1.3.0 (30 digits): 0.7572142035242327, 0.7814966382623557,
        // and 0.7814968097276086 for zero flux at τ = 0.2.
        let v = |tau: f64, b| ring_radial_velocity_constant_nu(1.0, 1.0, 1.0, time_for_tau(tau), b);
        let torque_005 = v(0.05, InnerBoundary::ZeroTorque);
        let torque_02 = v(0.2, InnerBoundary::ZeroTorque);
        let flux_02 = v(0.2, InnerBoundary::ZeroFlux);
        assert!((torque_005 - 0.757214).abs() < 5e-7);
        assert!((torque_02 - 0.781497).abs() < 5e-7);
        assert!(relative_error(torque_005, 0.7572142035242327) < 1e-12);
        assert!(relative_error(torque_02, 0.7814966382623557) < 1e-12);
        assert!(relative_error(flux_02, 0.7814968097276086) < 1e-12);
    }

    #[test]
    fn radial_velocity_satisfies_continuity() {
        // ∂Σ/∂t + (1/R) ∂(R Σ v_R)/∂R = 0, by central differences (ν = 1e-3, R0 = 1.2).
        let (r0, nu) = (1.2, 1e-3);
        for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
            for tau in [0.01, 0.1, 0.5] {
                let t = tau * r0 * r0 / (12.0 * nu);
                let sigma = |r: f64, t: f64| ring_green_constant_nu(r, r0, 1.0, nu, t, boundary);
                let flux = |r: f64| {
                    r * sigma(r, t) * ring_radial_velocity_constant_nu(r, r0, nu, t, boundary)
                };
                for x in [0.6, 0.9, 1.0, 1.1, 1.5] {
                    let r = x * r0;
                    let (hr, ht) = (1e-5 * r0, 1e-5 * t);
                    let d_sigma_dt = (sigma(r, t + ht) - sigma(r, t - ht)) / (2.0 * ht);
                    let d_flux_dr = (flux(r + hr) - flux(r - hr)) / (2.0 * hr) / r;
                    let scale = d_sigma_dt.abs().max(d_flux_dr.abs());
                    assert!(
                        (d_sigma_dt + d_flux_dr).abs() < 1e-6 * scale,
                        "{boundary:?}, tau = {tau}, x = {x}: {d_sigma_dt} vs {d_flux_dr}"
                    );
                }
            }
        }
    }

    #[test]
    fn radial_velocity_limits() {
        let t = time_for_tau(0.1);
        assert_eq!(
            ring_radial_velocity_constant_nu(0.0, 1.0, 1.0, t, InnerBoundary::ZeroTorque),
            f64::NEG_INFINITY
        );
        assert_eq!(
            ring_radial_velocity_constant_nu(0.0, 1.0, 1.0, t, InnerBoundary::ZeroFlux),
            0.0
        );
        assert!(
            ring_radial_velocity_constant_nu(0.9, 1.0, 1.0, 0.0, InnerBoundary::ZeroTorque)
                .is_nan()
        );
        // Inflow inside the ring, outflow outside.
        assert!(
            ring_radial_velocity_constant_nu(0.5, 1.0, 1.0, t, InnerBoundary::ZeroTorque) < 0.0
        );
        assert!(
            ring_radial_velocity_constant_nu(1.5, 1.0, 1.0, t, InnerBoundary::ZeroTorque) > 0.0
        );
    }

    #[test]
    fn green_function_at_t_zero_and_at_the_origin() {
        let b = InnerBoundary::ZeroTorque;
        assert_eq!(ring_green_constant_nu(0.9, 1.0, 1.0, 1.0, 0.0, b), 0.0);
        assert_eq!(
            ring_green_constant_nu(1.0, 1.0, 1.0, 1.0, 0.0, b),
            f64::INFINITY
        );
        assert_eq!(
            ring_green_constant_nu(1.0, 1.0, 1.0, 0.0, 5.0, b),
            f64::INFINITY
        );
        assert_eq!(ring_green_power_law(0.9, 1.0, 1.0, 1.0, 0.5, 0.0, b), 0.0);
        let t = time_for_tau(0.5);
        let at_origin = ring_green_constant_nu(0.0, 1.0, 1.0, 1.0, t, b);
        let near_origin = ring_green_constant_nu(1e-9, 1.0, 1.0, 1.0, t, b);
        assert!(relative_error(at_origin, near_origin) < 1e-12);
        // Closed form m/(π R0²) τ^{-5/4} e^{-1/τ} / Γ(5/4).
        let closed = 0.5_f64.powf(-1.25) * (-2.0_f64).exp() / (PI * GAMMA_5_4);
        assert!(relative_error(at_origin, closed) < 1e-14);
        assert_eq!(
            ring_green_constant_nu(0.0, 1.0, 1.0, 1.0, t, InnerBoundary::ZeroFlux),
            f64::INFINITY
        );
    }

    #[test]
    fn narrow_ring_does_not_overflow() {
        // τ = 1e-6: the unscaled I_{1/4}(2x/τ) would be ~e^{2e6}. Near the peak the
        // solution is a Gaussian of unit-mass area: Σ ≈ m/(2π R0 √(π τ) R0).
        let tau = 1e-6;
        let value = ring_green_constant_nu(
            1.0,
            1.0,
            1.0,
            1.0,
            time_for_tau(tau),
            InnerBoundary::ZeroTorque,
        );
        let gaussian_peak = 1.0 / (2.0 * PI * (PI * tau).sqrt());
        assert!(value.is_finite());
        assert!(relative_error(value, gaussian_peak) < 1e-5);
    }

    #[test]
    fn power_law_with_n_zero_is_the_constant_nu_solution() {
        for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
            for tau in [1e-4, 0.016, 0.256, 1.0] {
                for x in [0.05, 0.5, 0.97, 1.0, 1.03, 1.5, 3.0] {
                    let (r0, nu) = (0.7, 2e-3);
                    let t = tau * r0 * r0 / (12.0 * nu);
                    let constant = ring_green_constant_nu(x * r0, r0, 2.0, nu, t, boundary);
                    let power = ring_green_power_law(x * r0, r0, 2.0, nu, 0.0, t, boundary);
                    assert!(
                        (power - constant).abs() <= 1e-13 * constant.abs(),
                        "{boundary:?}, tau = {tau}, x = {x}: {power} vs {constant}"
                    );
                }
            }
        }
    }

    #[test]
    fn power_law_conserves_what_its_boundary_conserves() {
        // Zero flux conserves mass and zero torque conserves J = ∫ 2πR Σ √R dR, for
        // n = 1/2 (order 1/3), 1 (order 1/2) and −1/2 (order 1/5); m = 1, R0 = 1.
        for n in [0.5, 1.0, -0.5] {
            for t in [0.01, 0.05] {
                let mass = radial_moment(
                    |r| ring_green_power_law(r, 1.0, 1.0, 1.0, n, t, InnerBoundary::ZeroFlux),
                    8.0,
                    0.0,
                );
                let j = radial_moment(
                    |r| ring_green_power_law(r, 1.0, 1.0, 1.0, n, t, InnerBoundary::ZeroTorque),
                    8.0,
                    0.5,
                );
                assert!((mass - 1.0).abs() < 1e-9, "n = {n}, t = {t}: M = {mass}");
                assert!((j - 1.0).abs() < 1e-9, "n = {n}, t = {t}: J = {j}");
            }
        }
    }

    #[test]
    fn power_law_satisfies_the_diffusion_equation() {
        // ∂Σ/∂t = (3/R) ∂/∂R [R^{1/2} ∂/∂R (ν Σ R^{1/2})] by central differences.
        for n in [0.5, 1.0, -1.5] {
            for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
                let (nu0, t) = (1.0, 0.02);
                let sigma = |r: f64, t: f64| ring_green_power_law(r, 1.0, 1.0, nu0, n, t, boundary);
                let g = |r: f64| nu0 * r.powf(n) * sigma(r, t) * r.sqrt();
                let h = 2e-4;
                let inner = |r: f64| r.sqrt() * (g(r + h) - g(r - h)) / (2.0 * h);
                for r in [0.6, 0.9, 1.0, 1.2] {
                    let rhs = 3.0 / r * (inner(r + h) - inner(r - h)) / (2.0 * h);
                    let ht = 1e-5 * t;
                    let lhs = (sigma(r, t + ht) - sigma(r, t - ht)) / (2.0 * ht);
                    assert!(
                        (lhs - rhs).abs() < 1e-4 * lhs.abs().max(rhs.abs()),
                        "n = {n}, {boundary:?}, r = {r}: {lhs} vs {rhs}"
                    );
                }
            }
        }
    }

    #[test]
    fn power_law_convolution_at_n_zero_is_the_constant_one() {
        // The same Gaussian ring through both routes: they differ only in node placement.
        let ring = references_gaussian();
        let rule = GaussLegendre::new(GAUSSIAN_RING_NODES);
        for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
            for tau in [0.005, 0.05, 0.3] {
                let t = tau / 12.0;
                for r in [0.6, 0.9, 1.0, 1.1, 1.4] {
                    let constant = ring.surface_density(r, 1.0, t, boundary);
                    let power = convolve_initial_profile_power_law(
                        |x| ring.initial(x),
                        ring.support(),
                        &rule,
                        r,
                        1.0,
                        0.0,
                        t,
                        boundary,
                    );
                    assert!(
                        (power - constant).abs() < 1e-12 * ring.sigma0,
                        "tau = {tau}, r = {r}: {power} vs {constant}"
                    );
                }
            }
        }
    }

    #[test]
    fn power_law_convolution_solves_the_diffusion_equation_and_keeps_its_invariants() {
        // A Gaussian ring (r0 = 0.85, l = 0.1: the SPH thin-disk ring) under ν = ν0 R^n for
        // Whitehurst's n = -3/2 and the α-disk's n = 1/2: the convolution must satisfy
        // ∂Σ/∂t = (3/R) ∂_R [R^{1/2} ∂_R (ν Σ R^{1/2})] (central differences; their truncation
        // error, ~1e-5 relative at these steps, sets the 1e-4 tolerance), tend to the initial
        // profile as t → 0, and conserve the mass (zero flux) and J = ∫ 2π R Σ R^{1/2} dR
        // (zero torque) to the quadrature's accuracy while nothing reaches R = 0.
        let ring = GaussianRing {
            sigma0: 1.0,
            r0: 0.85,
            width: 0.1,
        };
        let rule = GaussLegendre::new(GAUSSIAN_RING_NODES);
        for n in [-1.5, 0.5] {
            let nu0 = 5e-5 * 0.85_f64.powf(-n);
            for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
                let sigma = |r: f64, t: f64| {
                    convolve_initial_profile_power_law(
                        |x| ring.initial(x),
                        ring.support(),
                        &rule,
                        r,
                        nu0,
                        n,
                        t,
                        boundary,
                    )
                };
                let t = 60.0;
                let g = |r: f64| nu0 * r.powf(n) * sigma(r, t) * r.sqrt();
                let h = 2.5e-4;
                let inner = |r: f64| r.sqrt() * (g(r + h) - g(r - h)) / (2.0 * h);
                for r in [0.7, 0.8, 0.85, 0.9, 1.0] {
                    let rhs = 3.0 / r * (inner(r + h) - inner(r - h)) / (2.0 * h);
                    let ht = 1e-3 * t;
                    let lhs = (sigma(r, t + ht) - sigma(r, t - ht)) / (2.0 * ht);
                    assert!(
                        (lhs - rhs).abs() < 1e-4 * lhs.abs().max(rhs.abs()),
                        "n = {n}, {boundary:?}, r = {r}: {lhs} vs {rhs}"
                    );
                }
                let early = sigma(0.88, 1e-9);
                assert!((early - ring.initial(0.88)).abs() < 1e-8, "{early}");
                let moment = |p: f64| radial_moment(|r| sigma(r, t), 3.0, p);
                let conserved = match boundary {
                    InnerBoundary::ZeroFlux => (moment(0.0), ring.mass()),
                    InnerBoundary::ZeroTorque => {
                        (moment(0.5), radial_moment(|r| ring.initial(r), 3.0, 0.5))
                    }
                };
                assert!(
                    relative_error(conserved.0, conserved.1) < 1e-9,
                    "n = {n}, {boundary:?}: {} vs {}",
                    conserved.0,
                    conserved.1
                );
            }
        }
    }

    /// The Gaussian ring of the independent SciPy check: Σ0 = exp(−(R−1)²/(2·0.1²)),
    /// i.e. width l = 0.1·√2.
    fn references_gaussian() -> GaussianRing {
        GaussianRing {
            sigma0: 1.0,
            r0: 1.0,
            width: 0.1 * 2.0_f64.sqrt(),
        }
    }

    #[test]
    fn gaussian_ring_reproduces_the_references_table() {
        // (τ, printed row to 6 decimals, mpmath 1.3.0 quadrature at 25 digits).
        let radii = [0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5];
        let rows: [(f64, [f64; 7], [f64; 7]); 2] = [
            (
                0.02,
                [
                    0.016090, 0.284363, 0.573820, 0.707441, 0.532020, 0.243776, 0.001191,
                ],
                [
                    0.0160897835678305,
                    0.284362810618906,
                    0.573819623248736,
                    0.707441271180877,
                    0.532020079825568,
                    0.243775627484058,
                    0.00119081928556117,
                ],
            ),
            (
                0.10,
                [
                    0.151082, 0.338973, 0.403273, 0.409900, 0.355312, 0.262310, 0.039915,
                ],
                [
                    0.151082491033444,
                    0.33897320834023,
                    0.403273037674152,
                    0.409899622906171,
                    0.355311853300096,
                    0.262309678923119,
                    0.0399146066027605,
                ],
            ),
        ];
        let ring = references_gaussian();
        let nu = 1e-3;
        for (tau, printed, mpmath) in rows {
            let t = tau / (12.0 * nu);
            for (i, r) in radii.into_iter().enumerate() {
                let value = ring.surface_density(r, nu, t, InnerBoundary::ZeroTorque);
                assert!(
                    (value - printed[i]).abs() <= 5e-7,
                    "tau = {tau}, R = {r}: {value}"
                );
                assert!(
                    relative_error(value, mpmath[i]) < 1e-12,
                    "tau = {tau}, R = {r}: {value} vs {}",
                    mpmath[i]
                );
            }
        }
    }

    #[test]
    fn gaussian_ring_matches_mpmath_for_the_seed_ring() {
        // r0 = 0.85, l = 0.025, ν = 2.5e-4; τ = 12νt/r0² = 1e-4 and 1e-2. References:
        // mpmath 1.3.0 quadrature (25 digits) of the constant-ν kernel; at these τ the
        // two boundary conditions agree to all printed digits.
        let ring = GaussianRing {
            sigma0: 1.0,
            r0: 0.85,
            width: 0.025,
        };
        let nu = 2.5e-4;
        let cases = [
            (1e-4, 0.80, 0.026374212542027077),
            (1e-4, 0.85, 0.9467732047181356),
            (1e-4, 0.90, 0.02613341988785672),
            (1e-2, 0.80, 0.21409870023333358),
            (1e-2, 0.85, 0.2822884277969255),
            (1e-2, 0.90, 0.1973671395762163),
        ];
        for (tau, r, reference) in cases {
            let t = tau * 0.85 * 0.85 / (12.0 * nu);
            for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
                let value = ring.surface_density(r, nu, t, boundary);
                assert!(
                    relative_error(value, reference) < 1e-12,
                    "tau = {tau}, R = {r}, {boundary:?}: {value} vs {reference}"
                );
            }
        }
    }

    #[test]
    fn gaussian_ring_mass() {
        // Independent SciPy value: 1.574961 (printed); mpmath: 1.57496099457224.
        let mass = references_gaussian().mass();
        assert!((mass - 1.574961).abs() < 5e-7);
        assert!(relative_error(mass, 1.57496099457224) < 1e-13);
        // Far from the origin: 2 π^{3/2} Σ0 r0 l (erf(r0/l) = 1 to 1e-300).
        let ring = GaussianRing {
            sigma0: 3.0,
            r0: 0.85,
            width: 0.025,
        };
        let closed = 2.0 * PI.powf(1.5) * 3.0 * 0.85 * 0.025;
        assert!(relative_error(ring.mass(), closed) < 1e-14);
        // Centred on the origin: 2π ∫ R e^{−R²/l²} dR = π l².
        let centred = GaussianRing {
            sigma0: 1.0,
            r0: 0.0,
            width: 0.3,
        };
        assert!(relative_error(centred.mass(), PI * 0.09) < 1e-14);
    }

    #[test]
    fn zero_flux_gaussian_conserves_mass() {
        let ring = references_gaussian();
        let nu = 1e-3;
        for tau in [0.02_f64, 0.1, 0.5] {
            let t = tau / (12.0 * nu);
            let mass = radial_moment(
                |r| ring.surface_density(r, nu, t, InnerBoundary::ZeroFlux),
                1.0 + 8.0 * (0.02 + tau).sqrt(),
                0.0,
            );
            assert!(
                relative_error(mass, ring.mass()) < 1e-10,
                "tau = {tau}: {mass}"
            );
        }
    }

    #[test]
    fn gaussian_ring_tends_to_the_initial_profile() {
        let ring = GaussianRing {
            sigma0: 2.0,
            r0: 0.85,
            width: 0.025,
        };
        let b = InnerBoundary::ZeroTorque;
        for r in [0.8, 0.84, 0.85, 0.87, 0.9] {
            assert_eq!(ring.surface_density(r, 2.5e-4, 0.0, b), ring.initial(r));
            // Σ(t) − Σ0 ≈ t ∂Σ/∂t = O(12νt/l²) Σ0 = 5e-12 Σ0 here.
            let early = ring.surface_density(r, 2.5e-4, 1e-12, b);
            let change = (early - ring.initial(r)).abs();
            assert!(change < 3e-11 * ring.sigma0, "r = {r}: {change:e}");
        }
        assert_eq!(ring.surface_density(0.5, 2.5e-4, 0.0, b), 0.0);
    }

    #[test]
    fn narrow_gaussian_ring_approaches_the_green_function() {
        // A Gaussian much narrower than the kernel acts as a delta ring of its mass;
        // the difference is O(l²/(12νt)) = 1e-8 here.
        let ring = GaussianRing {
            sigma0: 1.0,
            r0: 1.0,
            width: 1e-5,
        };
        let (nu, t) = (1e-3, 0.01 / 12e-3);
        for boundary in [InnerBoundary::ZeroTorque, InnerBoundary::ZeroFlux] {
            for r in [0.8, 1.0, 1.2] {
                let convolved = ring.surface_density(r, nu, t, boundary);
                let green = ring_green_constant_nu(r, 1.0, ring.mass(), nu, t, boundary);
                assert!(relative_error(convolved, green) < 1e-7, "r = {r}");
            }
        }
    }

    #[test]
    fn convolution_of_a_general_profile() {
        // A top-hat annulus 0.9 ≤ R ≤ 1.1 is smooth only piecewise; split it into
        // its own support and check mass conservation for zero flux.
        let rule = GaussLegendre::new(128);
        let (nu, t) = (1e-3, 2.0);
        let sigma = |r: f64| {
            convolve_initial_profile(|_| 1.0, 0.9..1.1, &rule, r, nu, t, InnerBoundary::ZeroFlux)
        };
        let initial_mass = PI * (1.1_f64 * 1.1 - 0.9 * 0.9);
        let mass = radial_moment(sigma, 2.5, 0.0);
        assert!(
            relative_error(mass, initial_mass) < 1e-9,
            "{mass} vs {initial_mass}"
        );
        // At t = 0 the profile itself, zero outside its support.
        let at_zero = |r| {
            convolve_initial_profile(
                |_| 1.0,
                0.9..1.1,
                &rule,
                r,
                nu,
                0.0,
                InnerBoundary::ZeroFlux,
            )
        };
        assert_eq!(at_zero(1.0), 1.0);
        assert_eq!(at_zero(1.2), 0.0);
    }
}
