//! The solver-neutral view of a disk that the run-long measurements ([`crate::disk_alpha`],
//! [`crate::binary_disk`]) sample: the fields of one state on a polar mesh about the
//! accretor, as `ndarray` 2-D views.
//!
//! Each solver offers its state in this form. The grid hands over its cells (with `v_φ`
//! made inertial by adding the mesh's frame velocity `Ω r`); a particle code bins its
//! particles onto a [`PolarMesh`] (Σ the binned mass over the cell area, the velocities and
//! the pressure mass-weighted cell means) and fills the same view, so both are measured by
//! the same code.

use ndarray::ArrayView2;

use crate::alpha::PolarMesh;

/// One state of a disk on a [`PolarMesh`] about the accretor: each field `n_r × n_φ`
/// (row `i` the ring at `mesh.centres()[i]`, column `k` the azimuth `φ_k = (k + ½) Δφ`),
/// rows contiguous (standard layout: a view of a row-major `Vec` of `n_r n_φ` values, or of
/// an `Array2`).
///
/// The azimuth is measured in the frame the accumulator's tidal torque is computed in: for a
/// binary ([`crate::binary_disk`]), the binary frame, `φ = 0` towards the secondary (the
/// corotating grid's own angle; a particle code bins `atan2(y, x)` of its corotating
/// positions, or of inertial ones turned back by the orbital phase).
#[derive(Clone, Copy, Debug)]
pub struct PolarDiskView<'a> {
    /// The mesh the fields are given on.
    pub mesh: &'a PolarMesh,
    /// Surface density `Σ` (mass/length²); positive in every cell (`c² = P/Σ` is taken
    /// per cell, so a binned particle state gives its empty cells a floor density and the
    /// floor's pressure).
    pub sigma: ArrayView2<'a, f64>,
    /// Radial velocity `v_r` about the accretor (length/time).
    pub v_r: ArrayView2<'a, f64>,
    /// Azimuthal velocity `v_φ` about the accretor in the inertial frame (length/time): a
    /// corotating code adds `Ω r` back.
    pub v_phi: ArrayView2<'a, f64>,
    /// Vertically integrated pressure `P` (mass/time²); the α are measured against
    /// `c² = P/Σ`.
    pub pressure: ArrayView2<'a, f64>,
    /// The kinematic viscosity `ν` of an explicit Navier–Stokes viscosity at the cell
    /// centres (length²/time), for the viscous flux of the angular-momentum budget; `None`
    /// for an inviscid run (or one whose dissipation is not a shear stress).
    pub kinematic_viscosity: Option<ArrayView2<'a, f64>>,
}

impl PolarDiskView<'_> {
    /// Panics unless every field is `n_r × n_φ` of the mesh and has contiguous rows.
    pub(crate) fn check(&self) {
        let shape = [self.mesh.n_r(), self.mesh.n_phi()];
        let fields = [
            ("sigma", Some(&self.sigma)),
            ("v_r", Some(&self.v_r)),
            ("v_phi", Some(&self.v_phi)),
            ("pressure", Some(&self.pressure)),
            ("kinematic_viscosity", self.kinematic_viscosity.as_ref()),
        ];
        for (name, field) in fields {
            if let Some(f) = field {
                assert!(
                    f.shape() == shape && f.is_standard_layout(),
                    "PolarDiskView: {name} must be {} x {} with contiguous rows, got {:?}",
                    shape[0],
                    shape[1],
                    f.shape()
                );
            }
        }
    }
}

/// The cells of a standard-layout view, row-major (checked by [`PolarDiskView::check`]).
pub(crate) fn cells<'a>(field: &ArrayView2<'a, f64>) -> &'a [f64] {
    field
        .to_slice()
        .expect("PolarDiskView fields have contiguous rows")
}
