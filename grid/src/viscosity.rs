//! Explicit Navier–Stokes shear viscosity on the polar mesh.
//!
//! The viscous stress of a 2-D flow with kinematic viscosity ν (Landau & Lifshitz §15, in
//! polar coordinates; the 2/3 trace as in Kley 1999):
//!
//! - `τ_rr = 2 Σ ν (∂v_r/∂r − ∇·v/3)`
//! - `τ_φφ = 2 Σ ν ((1/r) ∂v_φ/∂φ + v_r/r − ∇·v/3)`
//! - `τ_rφ = Σ ν (r ∂(v_φ/r)/∂r + (1/r) ∂v_r/∂φ)`
//! - `∇·v = (1/r) ∂(r v_r)/∂r + (1/r) ∂v_φ/∂φ`
//!
//! A bulk viscosity `ζ_b = b ν` adds `b Σ ν (∇·v)` to `τ_rr` and `τ_φφ` (scene key
//! `viscosity.bulk`; 0 for the Navier–Stokes fluid, 5/3 for the operator
//! `ν [∇²v + 2∇(∇·v)]` of Murray's (1996) SPH linear viscosity).
//!
//! It enters as fluxes: `−τ_rr`, `−r τ_rφ` (angular momentum) and `−(v·τ)_r` (energy)
//! through radial faces, `−τ_rφ`, `−r τ_φφ` and `−(v·τ)_φ` through azimuthal faces, plus
//! the `−τ_φφ/r` part of the radial geometric source. The angular momentum therefore
//! changes only by fluxes, as for the inviscid scheme. The torque through an edge that is
//! zero-torque or a (free-slip) wall is set to zero (Pringle 1981).
//!
//! The density at a face is the harmonic mean of its two cells, `2 Σ_a Σ_b / (Σ_a + Σ_b)`:
//! second order where Σ is smooth, and never more than twice the smaller density, so the
//! stress of a dense cell cannot accelerate a near-empty neighbour beyond the explicit
//! stability limit (the arithmetic mean can, at a disk edge against the density floor).

use rayon::prelude::*;

use crate::mesh::Mesh;
use crate::state::{Conserved, Primitive};

/// The kinematic viscosity law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KinematicViscosity {
    /// `ν` everywhere.
    Constant(f64),
    /// `ν = ν₀ r^index`.
    PowerLaw {
        /// `ν` at r = 1.
        nu0: f64,
        /// Exponent.
        index: f64,
    },
    /// `ν = α c² / Ω_K` with `Ω_K = (G M / r³)^{1/2}` (Shakura & Sunyaev 1973).
    Alpha {
        /// α.
        alpha: f64,
        /// `G M` of the central star.
        gm: f64,
    },
}

/// The viscosity of a run: the shear law and the bulk-to-shear ratio `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViscosityModel {
    /// The kinematic shear viscosity ν(r).
    pub shear: KinematicViscosity,
    /// `ζ_b / ν`.
    pub bulk: f64,
}

impl ViscosityModel {
    /// The factor by which the stiffest stress component, `τ_rr = (4/3 + b) Σ ν ∂v_r/∂r + …`,
    /// exceeds the Navier–Stokes `(4/3) Σ ν ∂v_r/∂r`, for the explicit time-step limit.
    pub fn stiffness(&self) -> f64 {
        1.0 + 0.75 * self.bulk
    }
}

impl KinematicViscosity {
    /// `ν` at radius `r` where the squared sound speed is `c2`.
    #[inline]
    pub fn at(&self, r: f64, c2: f64) -> f64 {
        match *self {
            KinematicViscosity::Constant(nu) => nu,
            KinematicViscosity::PowerLaw { nu0, index } => nu0 * r.powf(index),
            KinematicViscosity::Alpha { alpha, gm } => alpha * c2 * (r * r * r / gm).sqrt(),
        }
    }
}

/// What the viscous stress needs from the closure: `c²` at a direction-1 face or a row.
#[derive(Debug, Clone, Copy)]
pub struct SoundSpeeds<'a> {
    /// `γ` for an adiabatic gas (`c² = γ P / Σ`), else `None`.
    pub gamma: Option<f64>,
    /// Isothermal sound speed per direction-1 face.
    pub face: &'a [f64],
    /// Isothermal sound speed per row.
    pub cell: &'a [f64],
}

impl SoundSpeeds<'_> {
    #[inline]
    fn squared(&self, isothermal: f64, density: f64, pressure: f64) -> f64 {
        match self.gamma {
            Some(g) => g * pressure / density,
            None => isothermal * isothermal,
        }
    }
}

/// Adds the viscous fluxes to `flux1`, `flux2` and writes `τ_φφ` at the cell centres.
#[allow(clippy::too_many_arguments)]
pub fn add_viscous_fluxes(
    mesh: &Mesh,
    w: &[Primitive],
    model: &ViscosityModel,
    sound: SoundSpeeds<'_>,
    torque_free: (bool, bool),
    flux1: &mut [Conserved],
    flux2: &mut [Conserved],
    tau_phiphi: &mut [f64],
) {
    let (g1, g2, n1, n2, stride) = (mesh.g1, mesh.g2, mesh.n1, mesh.n2, mesh.stride());
    let (nu, bulk) = (&model.shear, model.bulk);
    let azimuthal = g2 > 0;
    let dphi2 = 2.0 * mesh.delta2;
    let rc = &mesh.centre1;
    let at = |i: usize, j: usize| &w[i * stride + j];
    // Azimuthal derivative at a cell, centred.
    let d_phi = |i: usize, j: usize, q: fn(&Primitive) -> f64| {
        if azimuthal {
            (q(at(i, j + 1)) - q(at(i, j - 1))) / dphi2
        } else {
            0.0
        }
    };
    let vr = |p: &Primitive| p.velocity1;
    let vphi = |p: &Primitive| p.velocity2;

    flux1.par_chunks_mut(n2).enumerate().for_each(|(f, out)| {
        let i = g1 + f;
        let rf = mesh.face1[i];
        let inv_dr = 1.0 / (rc[i] - rc[i - 1]);
        let torque = !((f == 0 && torque_free.0) || (f == n1 && torque_free.1));
        for (o, j) in out.iter_mut().zip(mesh.interior2()) {
            let (a, b) = (at(i - 1, j), at(i, j));
            let dvr_dr = (b.velocity1 - a.velocity1) * inv_dr;
            let domega_dr = (b.velocity2 / rc[i] - a.velocity2 / rc[i - 1]) * inv_dr;
            let dvr_dphi = 0.5 * (d_phi(i - 1, j, vr) + d_phi(i, j, vr));
            let dvphi_dphi = 0.5 * (d_phi(i - 1, j, vphi) + d_phi(i, j, vphi));
            let vr_f = 0.5 * (a.velocity1 + b.velocity1);
            let vphi_f = 0.5 * (a.velocity2 + b.velocity2);
            let density = harmonic_mean(a.density, b.density);
            let c2 = sound.squared(
                sound.face.get(i).copied().unwrap_or(0.0),
                density,
                0.5 * (a.pressure + b.pressure),
            );
            let mu = density * nu.at(rf, c2);
            let div = dvr_dr + (vr_f + dvphi_dphi) / rf;
            let tau_rr = 2.0 * mu * (dvr_dr - div / 3.0) + bulk * mu * div;
            let tau_rphi = if torque {
                mu * (rf * domega_dr + dvr_dphi / rf)
            } else {
                0.0
            };
            o.momentum1 -= tau_rr;
            o.momentum2 -= rf * tau_rphi;
            o.energy -= vr_f * tau_rr + vphi_f * tau_rphi;
        }
    });

    if azimuthal {
        flux2
            .par_chunks_mut(n2 + 1)
            .enumerate()
            .for_each(|(ii, out)| {
                let i = g1 + ii;
                let r = rc[i];
                let inv_2dr = 1.0 / (rc[i + 1] - rc[i - 1]);
                let d_r = |j: usize, q: fn(&Primitive) -> f64, scale_m: f64, scale_p: f64| {
                    (q(at(i + 1, j)) * scale_p - q(at(i - 1, j)) * scale_m) * inv_2dr
                };
                for (k, o) in out.iter_mut().enumerate() {
                    let j = g2 + k;
                    let (a, b) = (at(i, j - 1), at(i, j));
                    let dvr_dphi = (b.velocity1 - a.velocity1) / mesh.delta2;
                    let dvphi_dphi = (b.velocity2 - a.velocity2) / mesh.delta2;
                    let dvr_dr = 0.5 * (d_r(j - 1, vr, 1.0, 1.0) + d_r(j, vr, 1.0, 1.0));
                    let (sm, sp) = (1.0 / rc[i - 1], 1.0 / rc[i + 1]);
                    let domega_dr = 0.5 * (d_r(j - 1, vphi, sm, sp) + d_r(j, vphi, sm, sp));
                    let vr_f = 0.5 * (a.velocity1 + b.velocity1);
                    let vphi_f = 0.5 * (a.velocity2 + b.velocity2);
                    let density = harmonic_mean(a.density, b.density);
                    let c2 = sound.squared(
                        sound.cell.get(i).copied().unwrap_or(0.0),
                        density,
                        0.5 * (a.pressure + b.pressure),
                    );
                    let mu = density * nu.at(r, c2);
                    let div = dvr_dr + (vr_f + dvphi_dphi) / r;
                    let tau_pp = 2.0 * mu * ((dvphi_dphi + vr_f) / r - div / 3.0) + bulk * mu * div;
                    let tau_rphi = mu * (r * domega_dr + dvr_dphi / r);
                    o.momentum1 -= tau_rphi;
                    o.momentum2 -= r * tau_pp;
                    o.energy -= vr_f * tau_rphi + vphi_f * tau_pp;
                }
            });
    }

    tau_phiphi
        .par_chunks_mut(stride)
        .enumerate()
        .filter(|(i, _)| (g1..g1 + n1).contains(i))
        .for_each(|(i, out)| {
            let r = rc[i];
            let inv_2dr = 1.0 / (rc[i + 1] - rc[i - 1]);
            for j in mesh.interior2() {
                let p = at(i, j);
                let dvr_dr = (at(i + 1, j).velocity1 - at(i - 1, j).velocity1) * inv_2dr;
                let dvphi_dphi = d_phi(i, j, vphi);
                let c2 = sound.squared(
                    sound.cell.get(i).copied().unwrap_or(0.0),
                    p.density,
                    p.pressure,
                );
                let mu = p.density * nu.at(r, c2);
                let div = dvr_dr + (p.velocity1 + dvphi_dphi) / r;
                out[j] = 2.0 * mu * ((dvphi_dphi + p.velocity1) / r - div / 3.0) + bulk * mu * div;
            }
        });
}

#[inline]
fn harmonic_mean(a: f64, b: f64) -> f64 {
    2.0 * a * b / (a + b)
}
