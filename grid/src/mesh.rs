//! The mesh and its geometry: cell centres, face positions, face areas and cell volumes in one
//! place, for Cartesian `(x, y)` and polar `(r, φ)` coordinates.
//!
//! Direction 1 is `x` or `r`, direction 2 is `y` or `φ`. Cells are stored row by row, a row
//! being one value of direction 1, so that each row (fixed `r`) is contiguous in memory and
//! the solver parallelises over rows. There are `GHOSTS` ghost rows at both ends of
//! direction 1, and every row carries `GHOSTS` ghost cells on both sides of direction 2
//! unless direction 2 has one cell (a 1-D problem, or an axisymmetric polar run): then it
//! has no ghosts and no fluxes.
//!
//! Polar geometry (per unit Δφ where noted): a radial face at `r_f` has area `r_f Δφ`; an
//! azimuthal face has area `Δr`; a cell has volume `(r₊² − r₋²) Δφ / 2`; the cell's
//! reference radius is the mid-point `r_c = (r₋ + r₊)/2`, so that
//! `(A₊ − A₋)/V = 1/r_c` exactly as the geometric source `(Σ v_φ² + P)/r` needs.
//!
//! A polar mesh may rotate about its origin at a constant rate Ω (the corotating frame of a
//! binary, centred on the primary): velocities are then measured relative to the mesh, and
//! the frame velocity `Ω r` is the one place the rotation enters (see [`crate::state`]).

use std::f64::consts::TAU;

/// Ghost cells on each side of a direction that has more than one cell: two, as the
/// piecewise-linear reconstruction of the face next to the edge needs.
pub const GHOSTS: usize = 2;

/// The coordinate system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Geometry {
    /// `(x, y)`.
    Cartesian,
    /// `(r, φ)` about the origin, periodic in φ.
    Polar,
}

/// A logically rectangular mesh with its geometric factors.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Cartesian or polar.
    pub geometry: Geometry,
    /// Interior cells in direction 1 (x or r).
    pub n1: usize,
    /// Interior cells in direction 2 (y or φ).
    pub n2: usize,
    /// Ghost cells at each end of direction 1.
    pub g1: usize,
    /// Ghost cells at each end of direction 2.
    pub g2: usize,
    /// Positions of the direction-1 faces, ghost faces included (`rows + 1` values).
    pub face1: Vec<f64>,
    /// Cell centres in direction 1 (the mid-point of the two faces), ghosts included.
    pub centre1: Vec<f64>,
    /// Lower edge of direction 2 (y_min, or φ = 0).
    pub min2: f64,
    /// Uniform cell width in direction 2 (Δy or Δφ).
    pub delta2: f64,
    /// Area of a direction-1 face (length in 2-D), per face (`rows + 1`): `Δy` or `r_f Δφ`.
    pub area1: Vec<f64>,
    /// Area of a direction-2 face, per row: `Δx` or `Δr`.
    pub area2: Vec<f64>,
    /// Cell volume (area in 2-D), per row: `Δx Δy` or `(r₊² − r₋²) Δφ / 2`.
    pub volume: Vec<f64>,
    /// Metric factor of direction 2, per row: 1 or `r_c` (the physical width is
    /// `metric2 · delta2`, and the φ momentum variable is `Σ r_c v_φ`).
    pub metric2: Vec<f64>,
    /// Angular velocity Ω of the mesh about its origin (0 unless a polar mesh corotates).
    pub rotation: f64,
}

impl Mesh {
    /// A Cartesian mesh of `n1 × n2` cells on `[x_min, x_max] × [y_min, y_max]`.
    pub fn cartesian(n1: usize, n2: usize, x: (f64, f64), y: (f64, f64)) -> Self {
        let g1 = GHOSTS;
        let dx = (x.1 - x.0) / n1 as f64;
        let face1: Vec<f64> = (0..=n1 + 2 * g1)
            .map(|k| x.0 + (k as f64 - g1 as f64) * dx)
            .collect();
        let dy = (y.1 - y.0) / n2 as f64;
        Self::assemble(Geometry::Cartesian, n1, n2, face1, y.0, dy)
    }

    /// A polar mesh of `n_r × n_φ` cells on `[r_in, r_out]`, uniform or logarithmic in r.
    /// Ghost rows continue the spacing inwards; they must stay at `r > 0`.
    pub fn polar(
        n_r: usize,
        n_phi: usize,
        r_in: f64,
        r_out: f64,
        log: bool,
    ) -> Result<Self, String> {
        let g1 = GHOSTS;
        let face1: Vec<f64> = if log {
            let ratio = (r_out / r_in).ln() / n_r as f64;
            (0..=n_r + 2 * g1)
                .map(|k| r_in * ((k as f64 - g1 as f64) * ratio).exp())
                .collect()
        } else {
            let dr = (r_out - r_in) / n_r as f64;
            (0..=n_r + 2 * g1)
                .map(|k| r_in + (k as f64 - g1 as f64) * dr)
                .collect()
        };
        if face1[0] <= 0.0 {
            return Err(format!(
                "grid.mesh.r_in = {r_in} is too small for {n_r} uniform cells out to {r_out}: \
                 the inner ghost cells would reach r = {:.4} <= 0; use spacing = \"log\" or \
                 more cells",
                face1[0]
            ));
        }
        Ok(Self::assemble(
            Geometry::Polar,
            n_r,
            n_phi,
            face1,
            0.0,
            TAU / n_phi as f64,
        ))
    }

    fn assemble(
        geometry: Geometry,
        n1: usize,
        n2: usize,
        face1: Vec<f64>,
        min2: f64,
        delta2: f64,
    ) -> Self {
        let rows = face1.len() - 1;
        let g1 = (rows - n1) / 2;
        let g2 = if n2 > 1 { GHOSTS } else { 0 };
        let centre1: Vec<f64> = face1.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let (area1, area2, volume, metric2) = match geometry {
            Geometry::Cartesian => (
                vec![delta2; rows + 1],
                face1.windows(2).map(|w| w[1] - w[0]).collect(),
                face1.windows(2).map(|w| (w[1] - w[0]) * delta2).collect(),
                vec![1.0; rows],
            ),
            Geometry::Polar => (
                face1.iter().map(|r| r * delta2).collect(),
                face1.windows(2).map(|w| w[1] - w[0]).collect(),
                face1
                    .windows(2)
                    .map(|w| 0.5 * (w[1] + w[0]) * (w[1] - w[0]) * delta2)
                    .collect(),
                centre1.clone(),
            ),
        };
        Self {
            geometry,
            n1,
            n2,
            g1,
            g2,
            face1,
            centre1,
            min2,
            delta2,
            area1,
            area2,
            volume,
            metric2,
            rotation: 0.0,
        }
    }

    /// The same mesh rotating about its origin at angular velocity `omega` (polar only).
    pub fn rotating(self, omega: f64) -> Self {
        debug_assert!(self.geometry == Geometry::Polar || omega == 0.0);
        Self {
            rotation: omega,
            ..self
        }
    }

    /// The azimuthal frame velocity `Ω r_c` of row `i1`: the inertial `v_φ` is the mesh's
    /// `v_φ` plus this.
    #[inline(always)]
    pub fn frame_velocity(&self, i1: usize) -> f64 {
        self.rotation * self.centre1[i1]
    }

    /// Rows, ghosts included.
    #[inline]
    pub fn rows(&self) -> usize {
        self.n1 + 2 * self.g1
    }

    /// Cells per row, ghosts included (the row stride).
    #[inline]
    pub fn stride(&self) -> usize {
        self.n2 + 2 * self.g2
    }

    /// Cells, ghosts included.
    #[inline]
    pub fn len(&self) -> usize {
        self.rows() * self.stride()
    }

    /// Whether the mesh has no cells (never, for a mesh built from a scene).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Interior cells `n1 · n2`.
    #[inline]
    pub fn cells(&self) -> usize {
        self.n1 * self.n2
    }

    /// Storage index of cell `(i1, i2)`, ghost-inclusive indices.
    #[inline(always)]
    pub fn index(&self, i1: usize, i2: usize) -> usize {
        i1 * self.stride() + i2
    }

    /// The interior rows, as ghost-inclusive indices.
    #[inline]
    pub fn interior1(&self) -> std::ops::Range<usize> {
        self.g1..self.g1 + self.n1
    }

    /// The interior columns of a row, as ghost-inclusive indices.
    #[inline]
    pub fn interior2(&self) -> std::ops::Range<usize> {
        self.g2..self.g2 + self.n2
    }

    /// Centre of column `i2` (ghost-inclusive) in direction 2: y, or φ.
    #[inline]
    pub fn centre2(&self, i2: usize) -> f64 {
        self.min2 + (i2 as f64 - self.g2 as f64 + 0.5) * self.delta2
    }

    /// Width of row `i1` in direction 1.
    #[inline]
    pub fn width1(&self, i1: usize) -> f64 {
        self.face1[i1 + 1] - self.face1[i1]
    }

    /// `(x, y)` of the centre of cell `(i1, i2)`.
    pub fn cartesian_position(&self, i1: usize, i2: usize) -> (f64, f64) {
        match self.geometry {
            Geometry::Cartesian => (self.centre1[i1], self.centre2(i2)),
            Geometry::Polar => {
                let (s, c) = self.centre2(i2).sin_cos();
                (self.centre1[i1] * c, self.centre1[i1] * s)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_volumes_tile_the_annulus() {
        for log in [false, true] {
            let m = Mesh::polar(37, 16, 0.4, 2.5, log).unwrap();
            let total: f64 = m.interior1().map(|i| m.volume[i] * m.n2 as f64).sum();
            let exact = 0.5 * TAU * (2.5f64.powi(2) - 0.4f64.powi(2));
            assert!((total - exact).abs() < 1e-13 * exact, "{total} vs {exact}");
            assert!((m.face1[m.g1] - 0.4).abs() < 1e-15);
            assert!((m.face1[m.g1 + m.n1] - 2.5).abs() < 1e-14);
            // The geometric identity the well-balanced radial momentum update relies on.
            for i in m.interior1() {
                let lhs = (m.area1[i + 1] - m.area1[i]) / m.volume[i];
                assert!((lhs * m.centre1[i] - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn uniform_polar_refuses_ghosts_at_negative_radius() {
        assert!(Mesh::polar(10, 8, 0.1, 1.1, false).is_err());
        assert!(Mesh::polar(10, 8, 0.1, 1.1, true).is_ok());
    }

    #[test]
    fn one_cell_directions_have_no_ghosts() {
        let m = Mesh::cartesian(100, 1, (0.0, 1.0), (0.0, 1.0));
        assert_eq!((m.g1, m.g2, m.stride(), m.rows()), (2, 0, 1, 104));
        assert_eq!(m.len(), 104);
        assert!((m.centre1[m.g1] - 0.005).abs() < 1e-15);
    }
}
