//! The Godunov fluxes through every face: reconstruction on both sides, then the Riemann
//! solver in the face frame.
//!
//! Direction-1 faces are stored face-row by face-row (`n1 + 1` rows of `n2` faces),
//! direction-2 faces row by row (`n1` rows of `n2 + 1` faces). A flux is stored as the flux
//! of each conserved variable per unit face area; the direction-2 momentum flux carries the
//! metric factor of its face (`r_f` or `r_c` on a polar mesh), so the update is a pure
//! difference of area-weighted fluxes.

use rayon::prelude::*;

use crate::mesh::{Geometry, Mesh};
use crate::reconstruct::{Limiter, Stencil, lower_face, upper_face};
use crate::riemann::{FaceState, Flux, RiemannSolver};
use crate::state::{Conserved, Primitive};

/// The closure seen by a face: `γ` (adiabatic) or the sound speed there (isothermal).
#[inline(always)]
fn solve<R: RiemannSolver, const ADIABATIC: bool>(
    left: &FaceState,
    right: &FaceState,
    gamma: f64,
    sound_speed: f64,
) -> Flux {
    if ADIABATIC {
        R::flux_adiabatic(left, right, gamma)
    } else {
        R::flux_isothermal(left, right, sound_speed)
    }
}

/// The direction-1 stencil of row `i`.
#[inline]
fn stencil1(mesh: &Mesh, i: usize) -> Stencil {
    Stencil::new(
        mesh.centre1[i - 1],
        mesh.centre1[i],
        mesh.centre1[i + 1],
        mesh.face1[i],
        mesh.face1[i + 1],
    )
}

/// Fluxes through the direction-1 faces (x or r) into `out`; `walls` says whether the
/// lower and upper edge faces are reflecting walls (no mass, energy or transverse momentum
/// through them: the exact solution of the mirrored Riemann problem).
#[allow(clippy::too_many_arguments)]
pub fn direction1<R: RiemannSolver, L: Limiter, const ADIABATIC: bool>(
    mesh: &Mesh,
    w: &[Primitive],
    gamma: f64,
    sound_face: &[f64],
    walls: (bool, bool),
    out: &mut [Conserved],
) {
    let (g1, n1, n2, stride) = (mesh.g1, mesh.n1, mesh.n2, mesh.stride());
    let polar = mesh.geometry == Geometry::Polar;
    let columns = mesh.interior2();
    out.par_chunks_mut(n2).enumerate().for_each(|(f, out_row)| {
        let i = g1 + f;
        let (sl, sr) = (stencil1(mesh, i - 1), stencil1(mesh, i));
        let row = |k: usize| &w[k * stride..(k + 1) * stride];
        let (rm2, rm1, r0, rp1) = (row(i - 2), row(i - 1), row(i), row(i + 1));
        let c = if ADIABATIC { 0.0 } else { sound_face[i] };
        let metric = if polar { mesh.face1[i] } else { 1.0 };
        let wall = (f == 0 && walls.0) || (f == n1 && walls.1);
        for (o, j) in out_row.iter_mut().zip(columns.clone()) {
            let l = upper_face::<L, ADIABATIC>(&rm2[j], &rm1[j], &r0[j], &sl);
            let r = lower_face::<L, ADIABATIC>(&rm1[j], &r0[j], &rp1[j], &sr);
            let flux = solve::<R, ADIABATIC>(
                &FaceState {
                    density: l.density,
                    velocity_normal: l.velocity1,
                    velocity_transverse: l.velocity2,
                    pressure: l.pressure,
                },
                &FaceState {
                    density: r.density,
                    velocity_normal: r.velocity1,
                    velocity_transverse: r.velocity2,
                    pressure: r.pressure,
                },
                gamma,
                c,
            );
            *o = if wall {
                Conserved {
                    momentum1: flux.momentum_normal,
                    ..Conserved::default()
                }
            } else {
                Conserved {
                    density: flux.mass,
                    momentum1: flux.momentum_normal,
                    momentum2: flux.momentum_transverse * metric,
                    energy: flux.energy,
                }
            };
        }
    });
}

/// Fluxes through the direction-2 faces (y or φ) of the interior rows into `out`.
#[allow(clippy::too_many_arguments)]
pub fn direction2<R: RiemannSolver, L: Limiter, const ADIABATIC: bool>(
    mesh: &Mesh,
    w: &[Primitive],
    gamma: f64,
    sound_cell: &[f64],
    walls: (bool, bool),
    out: &mut [Conserved],
) {
    let (g1, g2, n2, stride) = (mesh.g1, mesh.g2, mesh.n2, mesh.stride());
    let s = Stencil::UNIFORM;
    out.par_chunks_mut(n2 + 1)
        .enumerate()
        .for_each(|(ii, out_row)| {
            let i = g1 + ii;
            let row = &w[i * stride..(i + 1) * stride];
            let c = if ADIABATIC { 0.0 } else { sound_cell[i] };
            let metric = mesh.metric2[i];
            for (k, o) in out_row.iter_mut().enumerate() {
                let j = g2 + k;
                let l = upper_face::<L, ADIABATIC>(&row[j - 2], &row[j - 1], &row[j], &s);
                let r = lower_face::<L, ADIABATIC>(&row[j - 1], &row[j], &row[j + 1], &s);
                let flux = solve::<R, ADIABATIC>(
                    &FaceState {
                        density: l.density,
                        velocity_normal: l.velocity2,
                        velocity_transverse: l.velocity1,
                        pressure: l.pressure,
                    },
                    &FaceState {
                        density: r.density,
                        velocity_normal: r.velocity2,
                        velocity_transverse: r.velocity1,
                        pressure: r.pressure,
                    },
                    gamma,
                    c,
                );
                let wall = (k == 0 && walls.0) || (k == n2 && walls.1);
                *o = if wall {
                    Conserved {
                        momentum2: flux.momentum_normal * metric,
                        ..Conserved::default()
                    }
                } else {
                    Conserved {
                        density: flux.mass,
                        momentum1: flux.momentum_transverse,
                        momentum2: flux.momentum_normal * metric,
                        energy: flux.energy,
                    }
                };
            }
        });
}
