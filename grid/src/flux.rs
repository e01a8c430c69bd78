//! The Godunov fluxes through every face: reconstruction on both sides, then the Riemann
//! solver in the face frame.
//!
//! Direction-1 faces are stored face-row by face-row (`n1 + 1` rows of `n2` faces),
//! direction-2 faces row by row (`n1` rows of `n2 + 1` faces). A flux is stored as the flux
//! of each conserved variable per unit face area; the direction-2 momentum flux carries the
//! metric factor of its face (`r_f` or `r_c` on a polar mesh), so the update is a pure
//! difference of area-weighted fluxes.
//!
//! The Riemann problems are solved in the mesh's frame. On a mesh rotating at Ω the angular
//! momentum variable is inertial, so its flux gains the frame's share of the mass flux:
//! `r (F_v + Ω r F_Σ)` (Kley 1998). With orbital advection the azimuthal faces of row `i`
//! move at `v̄_i` (see [`crate::orbital_advection`]): the Riemann problem is posed in
//! `ṽ = v_φ − v̄_i`, and its fluxes through the moving face return to the mesh frame by the
//! Galilean transformation `F_v → F_v + v̄ F_Σ`, `F_E → F_E + v̄ F_v + ½ v̄² F_Σ`.

use rayon::prelude::*;

use crate::mesh::{Geometry, Mesh};
use crate::reconstruct::{Limiter, Stencil, lower_face, upper_face};
use crate::riemann::{FaceState, Flux, Hllc, RiemannSolver};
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

/// What a direction-1 face needs besides its two states.
#[derive(Clone, Copy)]
struct Face1 {
    gamma: f64,
    sound_speed: f64,
    /// `r_f` (polar) or 1.
    metric: f64,
    /// `Ω r_f`, the frame velocity at the face.
    spin: f64,
    wall: bool,
}

impl Face1 {
    fn new<const ADIABATIC: bool>(
        mesh: &Mesh,
        i: usize,
        gamma: f64,
        sound_face: &[f64],
        wall: bool,
    ) -> Self {
        let metric = if mesh.geometry == Geometry::Polar {
            mesh.face1[i]
        } else {
            1.0
        };
        Self {
            gamma,
            sound_speed: if ADIABATIC { 0.0 } else { sound_face[i] },
            metric,
            spin: mesh.rotation * metric,
            wall,
        }
    }

    /// The mesh-frame flux through the face between states `l` (below) and `r` (above).
    #[inline(always)]
    fn flux<R: RiemannSolver, const ADIABATIC: bool>(
        &self,
        l: &Primitive,
        r: &Primitive,
    ) -> Conserved {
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
            self.gamma,
            self.sound_speed,
        );
        if self.wall {
            Conserved {
                momentum1: flux.momentum_normal,
                ..Conserved::default()
            }
        } else {
            Conserved {
                density: flux.mass,
                momentum1: flux.momentum_normal,
                momentum2: (flux.momentum_transverse + self.spin * flux.mass) * self.metric,
                energy: flux.energy,
            }
        }
    }
}

/// What a direction-2 face needs besides its two states.
#[derive(Clone, Copy)]
struct Face2 {
    gamma: f64,
    sound_speed: f64,
    /// `r_c` (polar) or 1.
    metric: f64,
    /// `v̄`, the velocity the face moves at (orbital advection; 0 otherwise).
    face_velocity: f64,
    /// `Ω r_c + v̄`: the inertial velocity of the face.
    spin: f64,
}

impl Face2 {
    fn new<const ADIABATIC: bool>(
        mesh: &Mesh,
        i: usize,
        gamma: f64,
        sound_cell: &[f64],
        orbital: &[f64],
    ) -> Self {
        let face_velocity = orbital.get(i).copied().unwrap_or(0.0);
        Self {
            gamma,
            sound_speed: if ADIABATIC { 0.0 } else { sound_cell[i] },
            metric: mesh.metric2[i],
            face_velocity,
            spin: mesh.frame_velocity(i) + face_velocity,
        }
    }

    /// The mesh-frame flux through the face between states `l` (below) and `r` (above).
    #[inline(always)]
    fn flux<R: RiemannSolver, const ADIABATIC: bool>(
        &self,
        l: &Primitive,
        r: &Primitive,
        wall: bool,
    ) -> Conserved {
        let v = self.face_velocity;
        let flux = solve::<R, ADIABATIC>(
            &FaceState {
                density: l.density,
                velocity_normal: l.velocity2 - v,
                velocity_transverse: l.velocity1,
                pressure: l.pressure,
            },
            &FaceState {
                density: r.density,
                velocity_normal: r.velocity2 - v,
                velocity_transverse: r.velocity1,
                pressure: r.pressure,
            },
            self.gamma,
            self.sound_speed,
        );
        if wall {
            Conserved {
                momentum2: flux.momentum_normal * self.metric,
                ..Conserved::default()
            }
        } else {
            let energy = if ADIABATIC {
                flux.energy + v * (flux.momentum_normal + 0.5 * v * flux.mass)
            } else {
                0.0
            };
            Conserved {
                density: flux.mass,
                momentum1: flux.momentum_transverse,
                momentum2: (flux.momentum_normal + self.spin * flux.mass) * self.metric,
                energy,
            }
        }
    }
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
    let columns = mesh.interior2();
    out.par_chunks_mut(n2).enumerate().for_each(|(f, out_row)| {
        let i = g1 + f;
        let (sl, sr) = (stencil1(mesh, i - 1), stencil1(mesh, i));
        let row = |k: usize| &w[k * stride..(k + 1) * stride];
        let (rm2, rm1, r0, rp1) = (row(i - 2), row(i - 1), row(i), row(i + 1));
        let wall = (f == 0 && walls.0) || (f == n1 && walls.1);
        let face = Face1::new::<ADIABATIC>(mesh, i, gamma, sound_face, wall);
        for (o, j) in out_row.iter_mut().zip(columns.clone()) {
            let l = upper_face::<L, ADIABATIC>(&rm2[j], &rm1[j], &r0[j], &sl);
            let r = lower_face::<L, ADIABATIC>(&rm1[j], &r0[j], &rp1[j], &sr);
            *o = face.flux::<R, ADIABATIC>(&l, &r);
        }
    });
}

/// Fluxes through the direction-2 faces (y or φ) of the interior rows into `out`; `orbital`
/// is the orbital-advection velocity `v̄` of each row (empty without orbital advection).
#[allow(clippy::too_many_arguments)]
pub fn direction2<R: RiemannSolver, L: Limiter, const ADIABATIC: bool>(
    mesh: &Mesh,
    w: &[Primitive],
    gamma: f64,
    sound_cell: &[f64],
    orbital: &[f64],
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
            let face = Face2::new::<ADIABATIC>(mesh, i, gamma, sound_cell, orbital);
            for (k, o) in out_row.iter_mut().enumerate() {
                let j = g2 + k;
                let l = upper_face::<L, ADIABATIC>(&row[j - 2], &row[j - 1], &row[j], &s);
                let r = lower_face::<L, ADIABATIC>(&row[j - 1], &row[j], &row[j + 1], &s);
                let wall = (k == 0 && walls.0) || (k == n2 && walls.1);
                *o = face.flux::<R, ADIABATIC>(&l, &r, wall);
            }
        });
}

/// The first-order flux correction (after Lemaster & Stone 2009; Athena++'s "FOFC"): for
/// every cell in `broken` (`[n1][n2]`, a stage left it with negative density), the fluxes of
/// its faces are replaced by the first-order HLLC fluxes of the cell averages, which keep
/// the density positive under the Courant condition (Batten et al. 1997). Walls stay walls;
/// on a periodic direction 2 the two copies of the seam face are replaced together. A
/// viscous flux on those faces is dropped with the rest. Returns the number of cells.
#[allow(clippy::too_many_arguments)]
pub fn first_order_correction<const ADIABATIC: bool>(
    mesh: &Mesh,
    w: &[Primitive],
    gamma: f64,
    sound_face: &[f64],
    sound_cell: &[f64],
    orbital: &[f64],
    walls: ((bool, bool), (bool, bool)),
    broken: &[bool],
    face1: &mut [Conserved],
    face2: &mut [Conserved],
) -> u64 {
    let (g1, g2, n1, n2) = (mesh.g1, mesh.g2, mesh.n1, mesh.n2);
    let mut corrected = 0;
    for (c, _) in broken.iter().enumerate().filter(|(_, b)| **b) {
        corrected += 1;
        let (ii, k) = (c / n2, c % n2);
        let (i, j) = (g1 + ii, g2 + k);
        for f in [ii, ii + 1] {
            let wall = (f == 0 && walls.0.0) || (f == n1 && walls.0.1);
            let face = Face1::new::<ADIABATIC>(mesh, g1 + f, gamma, sound_face, wall);
            let (l, r) = (&w[mesh.index(g1 + f - 1, j)], &w[mesh.index(g1 + f, j)]);
            face1[f * n2 + k] = face.flux::<Hllc, ADIABATIC>(l, r);
        }
        if g2 == 0 {
            continue;
        }
        let face = Face2::new::<ADIABATIC>(mesh, i, gamma, sound_cell, orbital);
        let periodic = !(walls.1.0 || walls.1.1);
        for m in [k, k + 1] {
            let wall = (m == 0 && walls.1.0) || (m == n2 && walls.1.1);
            let (l, r) = (&w[mesh.index(i, g2 + m - 1)], &w[mesh.index(i, g2 + m)]);
            let flux = face.flux::<Hllc, ADIABATIC>(l, r, wall);
            let row = &mut face2[ii * (n2 + 1)..(ii + 1) * (n2 + 1)];
            row[m] = flux;
            if periodic && (m == 0 || m == n2) {
                row[n2 - m] = flux;
            }
        }
    }
    corrected
}
