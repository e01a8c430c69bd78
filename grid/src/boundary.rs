//! Boundary conditions: filling the ghost cells of the primitive state before each stage.
//!
//! Direction 1 (x or r) is filled first, for the interior columns; direction 2 (y or φ) next,
//! for every row including the ghost rows, so the corners hold consistent values for the
//! viscous stencil.

use roche_scene::Boundary;

use crate::mesh::{Geometry, Mesh};
use crate::state::Primitive;

/// An inflow sector of the outer polar edge: the ghost cells with `|φ − φ₀| < half_width`
/// hold `state` (the L1 stream of a binary).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inflow {
    /// Azimuth of the sector's centre (rad).
    pub azimuth: f64,
    /// Half of the sector's angular width (rad).
    pub half_width: f64,
    /// The inflowing gas, velocities relative to the mesh.
    pub state: Primitive,
}

impl Inflow {
    /// Whether a ghost cell at azimuth `phi` lies in the sector.
    fn covers(&self, phi: f64) -> bool {
        let d = (phi - self.azimuth).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) < self.half_width
    }
}

/// The boundary of each mesh edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Boundaries {
    /// At the lower edge of direction 1 (x_min, or r_in).
    pub lower1: Boundary,
    /// At the upper edge of direction 1 (x_max, or r_out).
    pub upper1: Boundary,
    /// At the lower edge of direction 2 (periodic on a polar mesh).
    pub lower2: Boundary,
    /// At the upper edge of direction 2 (periodic on a polar mesh).
    pub upper2: Boundary,
    /// An inflow sector overriding the upper direction-1 edge (polar meshes).
    pub inflow: Option<Inflow>,
}

impl Boundaries {
    /// Whether the face at the lower (`upper = false`) or upper edge of direction 1 is a wall,
    /// through which no mass, energy or transverse momentum passes.
    pub fn wall1(&self, upper: bool) -> bool {
        (if upper { self.upper1 } else { self.lower1 }) == Boundary::Reflecting
    }

    /// Whether the face at the lower or upper edge of direction 2 is a wall.
    pub fn wall2(&self, upper: bool) -> bool {
        (if upper { self.upper2 } else { self.lower2 }) == Boundary::Reflecting
    }

    /// Whether the viscous torque through the lower or upper direction-1 face is zero: a
    /// zero-torque edge, or a (free-slip) wall.
    pub fn torque_free1(&self, upper: bool) -> bool {
        matches!(
            if upper { self.upper1 } else { self.lower1 },
            Boundary::ZeroTorque | Boundary::Reflecting
        )
    }
}

/// Fills every ghost cell of `w`. `fixed` is the initial state, which `fixed` edges keep.
pub fn fill_ghosts(mesh: &Mesh, bc: &Boundaries, w: &mut [Primitive], fixed: &[Primitive]) {
    if mesh.g1 > 0 {
        fill_direction1(mesh, bc.lower1, false, w, fixed);
        fill_direction1(mesh, bc.upper1, true, w, fixed);
        if let Some(inflow) = &bc.inflow {
            for k in 0..mesh.g1 {
                let ghost = mesh.g1 + mesh.n1 + k;
                for i2 in mesh.interior2() {
                    if inflow.covers(mesh.centre2(i2)) {
                        w[mesh.index(ghost, i2)] = inflow.state;
                    }
                }
            }
        }
    }
    if mesh.g2 > 0 {
        for i1 in 0..mesh.rows() {
            let row = &mut w[i1 * mesh.stride()..(i1 + 1) * mesh.stride()];
            let fixed_row = &fixed[i1 * mesh.stride()..(i1 + 1) * mesh.stride()];
            fill_row(mesh, bc.lower2, false, row, fixed_row);
            fill_row(mesh, bc.upper2, true, row, fixed_row);
        }
    }
}

/// The ghost row `k` cells beyond the edge (k = 0 adjacent) and its mirror/copy sources.
fn fill_direction1(
    mesh: &Mesh,
    kind: Boundary,
    upper: bool,
    w: &mut [Primitive],
    fixed: &[Primitive],
) {
    let (g, n) = (mesh.g1, mesh.n1);
    let polar = mesh.geometry == Geometry::Polar;
    for k in 0..g {
        let (ghost, mirror, nearest, periodic) = if upper {
            (g + n + k, g + n - 1 - k, g + n - 1, g + k)
        } else {
            (g - 1 - k, g + k, g, g + n - 1 - k)
        };
        for i2 in mesh.interior2() {
            let gi = mesh.index(ghost, i2);
            w[gi] = match kind {
                Boundary::Periodic => w[mesh.index(periodic, i2)],
                Boundary::Reflecting => {
                    let m = w[mesh.index(mirror, i2)];
                    Primitive {
                        velocity1: -m.velocity1,
                        ..m
                    }
                }
                Boundary::Outflow => w[mesh.index(nearest, i2)],
                Boundary::Absorbing => {
                    let m = w[mesh.index(nearest, i2)];
                    Primitive {
                        velocity1: if upper {
                            m.velocity1.max(0.0)
                        } else {
                            m.velocity1.min(0.0)
                        },
                        // The inertial v_φ continues (the mesh may rotate).
                        velocity2: m.velocity2 + mesh.frame_velocity(nearest)
                            - mesh.frame_velocity(ghost),
                        ..m
                    }
                }
                Boundary::Fixed => fixed[gi],
                Boundary::ZeroTorque => {
                    let m = w[mesh.index(nearest, i2)];
                    // Gas may leave through the edge but not enter; beyond it the orbits are
                    // circular and Keplerian, v_φ ∝ r^{-1/2}.
                    let velocity1 = if upper {
                        m.velocity1.max(0.0)
                    } else {
                        m.velocity1.min(0.0)
                    };
                    // The inertial v_φ is Keplerian; the mesh may rotate.
                    let velocity2 = if polar {
                        let (frame_n, frame_g) =
                            (mesh.frame_velocity(nearest), mesh.frame_velocity(ghost));
                        (m.velocity2 + frame_n)
                            * (mesh.centre1[nearest] / mesh.centre1[ghost]).sqrt()
                            - frame_g
                    } else {
                        m.velocity2
                    };
                    Primitive {
                        velocity1,
                        velocity2,
                        ..m
                    }
                }
            };
        }
    }
}

fn fill_row(mesh: &Mesh, kind: Boundary, upper: bool, row: &mut [Primitive], fixed: &[Primitive]) {
    let (g, n) = (mesh.g2, mesh.n2);
    for k in 0..g {
        let (ghost, mirror, nearest, periodic) = if upper {
            (g + n + k, g + n - 1 - k, g + n - 1, g + k)
        } else {
            (g - 1 - k, g + k, g, g + n - 1 - k)
        };
        row[ghost] = match kind {
            Boundary::Periodic => row[periodic],
            Boundary::Reflecting => {
                let m = row[mirror];
                Primitive {
                    velocity2: -m.velocity2,
                    ..m
                }
            }
            Boundary::Outflow | Boundary::ZeroTorque => row[nearest],
            Boundary::Absorbing => {
                let m = row[nearest];
                Primitive {
                    velocity2: if upper {
                        m.velocity2.max(0.0)
                    } else {
                        m.velocity2.min(0.0)
                    },
                    ..m
                }
            }
            Boundary::Fixed => fixed[ghost],
        };
    }
}
