//! The HLLC flux (Toro, Spruce & Speares 1994) with Einfeldt's wave-speed estimates, and its
//! isothermal counterpart.
//!
//! # Adiabatic
//!
//! Two outer waves `S_L ≤ S* ≤ S_R` bound three constant states: HLL's single intermediate
//! state is split at the contact `S*` into `U*_L`, `U*_R` (Toro 2009, §10.4). The flux is
//!
//! ```text
//! F = F_L                          0 ≤ S_L
//! F = F_L + S_L (U*_L - U_L)       S_L ≤ 0 ≤ S*
//! F = F_R + S_R (U*_R - U_R)       S* ≤ 0 ≤ S_R
//! F = F_R                          S_R ≤ 0
//! ```
//!
//! with the contact speed (Toro 10.37)
//!
//! ```text
//! S* = [p_R - p_L + ρ_L u_L (S_L - u_L) - ρ_R u_R (S_R - u_R)]
//!      / [ρ_L (S_L - u_L) - ρ_R (S_R - u_R)]
//! ```
//!
//! and the star states
//!
//! ```text
//! U*_K = ρ_K (S_K - u_K)/(S_K - S*)
//!        × [1, S*, v_K, E_K/ρ_K + (S* - u_K)(S* + p_K/(ρ_K (S_K - u_K)))].
//! ```
//!
//! The transverse velocity `v_K` of each star state is that of its own side, so it is
//! upwinded by the sign of `S*` and jumps at the contact only.
//!
//! `S*` is evaluated as `ū + [Δp - δ (m_L + m_R)] / (m_L - m_R)` with `ū = (u_L + u_R)/2`,
//! `δ = (u_R - u_L)/2`, `m_K = ρ_K (S_K - u_K)`: the same number as 10.37, but exactly `u`
//! for identical states (so that `F(U, U) = F(U)` to the last bit), exactly 0 for a
//! stationary contact and exactly odd under the mirror `L ↔ R, u → -u`.
//!
//! ## Wave speeds
//!
//! Einfeldt's (1988) estimates, as recommended for HLLC by Batten, Clarke, Lambert & Causon
//! (1997):
//!
//! ```text
//! S_L = min(u_L - a_L, ũ - ã),    S_R = max(u_R + a_R, ũ + ã)
//! ```
//!
//! with Roe's averages `ũ = (√ρ_L u_L + √ρ_R u_R)/(√ρ_L + √ρ_R)` and `ã` from the Roe-averaged
//! enthalpy. `ã²` is computed in the form
//! `ã² = (√ρ_L a_L² + √ρ_R a_R²)/(√ρ_L + √ρ_R) + (γ-1)/2 √(ρ_L ρ_R)/(√ρ_L + √ρ_R)² |Δq|²`
//! (`q` the full velocity, transverse part included), which equals
//! `(γ-1)(H̃ - |q̃|²/2)` and is positive by construction: no cancellation, no negative `ã²`.
//!
//! Why Einfeldt rather than Davis's `min(u_L - a_L, u_R - a_R)`, `max(u_L + a_L, u_R + a_R)`:
//! Roe's linearisation satisfies the Rankine–Hugoniot conditions, so for an isolated shock
//! `ũ ± ã` *is* the shock speed and HLLC returns the exact flux of isolated shocks as well as
//! of isolated contacts. Davis's speeds, built from the data states only, underestimate the
//! speed of strong shocks (the right-moving shock of Toro's left blast wave travels at ~24
//! while `u_R + a_R ≈ 0.12`), which can lose positivity; Einfeldt's speeds bound the physical
//! signal speeds, and Batten et al. (1997) prove HLLC positively conservative with them.
//!
//! # Isothermal
//!
//! The isothermal system has no contact: mass and normal momentum take the HLL flux
//! (Harten, Lax & van Leer 1983; Toro §10.3) with the isothermal Einfeldt speeds
//! `S_L = min(u_L - c, ũ - c)`, `S_R = max(u_R + c, ũ + c)` (the isothermal Roe matrix has
//! eigenvalues `ũ ± c`), and the transverse momentum flux is the HLL mass flux times the
//! upwind transverse velocity, `v_L` if the mass flux is ≥ 0, `v_R` otherwise. This is the
//! usual isothermal "HLLC": it is what Mignone's (2007) isothermal HLLD solver reduces to
//! without magnetic field, where the two rotational waves collapse onto the middle wave of
//! speed `u* = F_ρ^hll / ρ^hll` (Mignone's choice, made between his eqs. 23 and 24, rather
//! than `(ρu)^hll / ρ^hll`), whose sign is that of the HLL mass flux, and the transverse
//! flux of the star state on either side is `F_ρ^hll v_K`.
//!
//! The HLL flux is written
//!
//! ```text
//! F = (F_L + F_R)/2 - (S_R + S_L)/(2 (S_R - S_L)) ΔF + S_L S_R/(S_R - S_L) ΔU,
//! ```
//!
//! algebraically the usual HLL flux `(S_R F_L - S_L F_R + S_L S_R ΔU)/(S_R - S_L)`, which
//! returns `F(U)` exactly for identical states and is exactly mirror-symmetric.
//!
//! # References
//!
//! - E. F. Toro, M. Spruce & W. Speares, Shock Waves 4 (1994) 25.
//! - E. F. Toro, *Riemann Solvers and Numerical Methods for Fluid Dynamics*, 3rd ed. (2009),
//!   §10.3 – 10.6.
//! - B. Einfeldt, SIAM J. Numer. Anal. 25 (1988) 294.
//! - P. Batten, N. Clarke, C. Lambert & D. M. Causon, SIAM J. Sci. Comput. 18 (1997) 1553.
//! - A. Harten, P. D. Lax & B. van Leer, SIAM Rev. 25 (1983) 35.
//! - A. Mignone, J. Comput. Phys. 225 (2007) 1427.

use super::{FaceState, Flux, RiemannSolver, physical_flux_isothermal};

/// The HLLC flux of Toro, Spruce & Speares (1994) with Einfeldt (Roe-average) wave speeds;
/// isothermal: HLL with the transverse momentum upwinded by the sign of the mass flux.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Hllc;

impl RiemannSolver for Hllc {
    const NAME: &'static str = "hllc";

    #[inline]
    fn flux_adiabatic(left: &FaceState, right: &FaceState, gamma: f64) -> Flux {
        let gm1 = gamma - 1.0;
        let (rl, ul, vl, pl) = unpack(left);
        let (rr, ur, vr, pr) = unpack(right);
        let al2 = gamma * pl / rl;
        let ar2 = gamma * pr / rr;
        let (al, ar) = (al2.sqrt(), ar2.sqrt());

        // Roe averages (Toro §11.2) and Einfeldt's speeds.
        let (wl, wr) = (rl.sqrt(), rr.sqrt());
        let inv_w = 1.0 / (wl + wr);
        let u_roe = (wl * ul + wr * ur) * inv_w;
        let dq2 = (ur - ul) * (ur - ul) + (vr - vl) * (vr - vl);
        let a_roe =
            ((wl * al2 + wr * ar2) * inv_w + 0.5 * gm1 * (wl * wr) * (inv_w * inv_w) * dq2).sqrt();
        let sl = (ul - al).min(u_roe - a_roe);
        let sr = (ur + ar).max(u_roe + a_roe);

        let ke_l = 0.5 * rl * (ul * ul + vl * vl);
        let el = pl / gm1 + ke_l;
        if sl >= 0.0 {
            return euler_flux(rl, ul, vl, pl, el);
        }
        let ke_r = 0.5 * rr * (ur * ur + vr * vr);
        let er = pr / gm1 + ke_r;
        if sr <= 0.0 {
            return euler_flux(rr, ur, vr, pr, er);
        }

        let ml = rl * (sl - ul);
        let mr = rr * (sr - ur);
        let s_star = 0.5 * (ul + ur) + ((pr - pl) - 0.5 * (ur - ul) * (ml + mr)) / (ml - mr);

        let (rho, u, v, p, e, s) = if s_star >= 0.0 {
            (rl, ul, vl, pl, el, sl)
        } else {
            (rr, ur, vr, pr, er, sr)
        };
        // U*_K - U_K, with χ = (S_K - u_K)/(S_K - S*) formed first so that it is
        // exactly 1 when S* = u_K (identical states, a stationary contact).
        let chi = (s - u) / (s - s_star);
        let d_mass = rho * (chi - 1.0);
        let d_mom = rho * (chi * s_star - u);
        let d_trans = d_mass * v;
        let d_energy = (chi - 1.0) * e + chi * (s_star - u) * (rho * s_star + p / (s - u));
        let f = euler_flux(rho, u, v, p, e);
        Flux {
            mass: f.mass + s * d_mass,
            momentum_normal: f.momentum_normal + s * d_mom,
            momentum_transverse: f.momentum_transverse + s * d_trans,
            energy: f.energy + s * d_energy,
        }
    }

    #[inline]
    fn flux_isothermal(left: &FaceState, right: &FaceState, sound_speed: f64) -> Flux {
        let c = sound_speed;
        let (rl, ul, vl, _) = unpack(left);
        let (rr, ur, vr, _) = unpack(right);
        let (wl, wr) = (rl.sqrt(), rr.sqrt());
        let u_roe = (wl * ul + wr * ur) / (wl + wr);
        let sl = (ul - c).min(u_roe - c);
        let sr = (ur + c).max(u_roe + c);
        if sl >= 0.0 {
            return physical_flux_isothermal(left, c);
        }
        if sr <= 0.0 {
            return physical_flux_isothermal(right, c);
        }
        let fl = physical_flux_isothermal(left, c);
        let fr = physical_flux_isothermal(right, c);
        let inv = 1.0 / (sr - sl);
        let k_flux = 0.5 * (sr + sl) * inv;
        let k_state = sl * sr * inv;
        let mass = 0.5 * (fl.mass + fr.mass) - k_flux * (fr.mass - fl.mass) + k_state * (rr - rl);
        let momentum_normal = 0.5 * (fl.momentum_normal + fr.momentum_normal)
            - k_flux * (fr.momentum_normal - fl.momentum_normal)
            + k_state * (rr * ur - rl * ul);
        let v = if mass >= 0.0 { vl } else { vr };
        Flux {
            mass,
            momentum_normal,
            momentum_transverse: mass * v,
            energy: 0.0,
        }
    }
}

#[inline(always)]
fn unpack(s: &FaceState) -> (f64, f64, f64, f64) {
    (
        s.density,
        s.velocity_normal,
        s.velocity_transverse,
        s.pressure,
    )
}

/// The Euler flux of `(ρ, u, v, p)` with its total energy `e` already formed.
#[inline(always)]
fn euler_flux(rho: f64, u: f64, v: f64, p: f64, e: f64) -> Flux {
    let mass = rho * u;
    Flux {
        mass,
        momentum_normal: mass * u + p,
        momentum_transverse: mass * v,
        energy: (e + p) * u,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::riemann::physical_flux_adiabatic;

    fn st(density: f64, u: f64, v: f64, p: f64) -> FaceState {
        FaceState {
            density,
            velocity_normal: u,
            velocity_transverse: v,
            pressure: p,
        }
    }

    #[test]
    fn identical_states_give_the_physical_flux_bit_for_bit() {
        // Subsonic both ways, sonic and supersonic both ways: F(U, U) = F(U) exactly
        // (S* = u exactly, χ = 1), up to the ordering of the energy sum (≤ 2 ulp).
        for &u in &[0.0, 0.3, -0.7, 1.2, -5.0, 5.0] {
            let s = st(1.3, u, -0.4, 0.9);
            let a = Hllc::flux_adiabatic(&s, &s, 1.4);
            let b = physical_flux_adiabatic(&s, 1.4);
            assert_eq!(a.mass, b.mass);
            assert_eq!(a.momentum_normal, b.momentum_normal);
            assert_eq!(a.momentum_transverse, b.momentum_transverse);
            assert!((a.energy - b.energy).abs() <= 4.0 * f64::EPSILON * b.energy.abs());
            let a = Hllc::flux_isothermal(&s, &s, 0.6);
            let b = physical_flux_isothermal(&s, 0.6);
            assert_eq!(a, b);
        }
    }

    #[test]
    fn isolated_shock_is_resolved_exactly() {
        // Rankine–Hugoniot right-moving shock (pre-shock R at rest, Mach 3, γ = 1.4): with
        // Einfeldt's speeds S_R = ũ + ã is the shock speed, and the HLLC flux is the upwind
        // (post-shock) flux F_L to 1e-13 relative.
        let gamma: f64 = 1.4;
        let (rho_r, p_r) = (1.0, 1.0);
        let a_r = (gamma * p_r / rho_r).sqrt();
        let mach: f64 = 3.0;
        let p_l = p_r * (2.0 * gamma * mach * mach - (gamma - 1.0)) / (gamma + 1.0);
        let rho_l = rho_r * (gamma + 1.0) * mach * mach / ((gamma - 1.0) * mach * mach + 2.0);
        let speed = mach * a_r;
        let u_l = speed * (1.0 - rho_r / rho_l);
        let l = st(rho_l, u_l, 0.2, p_l);
        let r = st(rho_r, 0.0, 0.2, p_r);
        let f = Hllc::flux_adiabatic(&l, &r, gamma);
        let e = physical_flux_adiabatic(&l, gamma);
        for (x, y) in [
            (f.mass, e.mass),
            (f.momentum_normal, e.momentum_normal),
            (f.momentum_transverse, e.momentum_transverse),
            (f.energy, e.energy),
        ] {
            assert!((x - y).abs() <= 1e-13 * e.energy.abs(), "{x} vs {y}");
        }
    }

    #[test]
    fn isothermal_isolated_shock_is_resolved_exactly() {
        // Isothermal RH: ρ_L (u_L - S) = ρ_R (u_R - S) = c √(ρ_L ρ_R). Here S = ũ + c.
        let c = 0.5;
        let (rl, rr) = (4.0_f64, 1.0_f64);
        let s = 0.3;
        // Right-facing shock into the right state: u_R = S - c √(ρ_L/ρ_R),
        // u_L = S - c √(ρ_R/ρ_L).
        let ul = s - c * (rr / rl).sqrt();
        let ur = s - c * (rl / rr).sqrt();
        let l = st(rl, ul, 0.1, 0.0);
        let r = st(rr, ur, -0.3, 0.0);
        let f = Hllc::flux_isothermal(&l, &r, c);
        let e = physical_flux_isothermal(&l, c);
        assert!((f.mass - e.mass).abs() <= 1e-14);
        assert!((f.momentum_normal - e.momentum_normal).abs() <= 1e-14);
        assert!((f.momentum_transverse - e.momentum_transverse).abs() <= 1e-14);
    }
}
