//! Conserved and primitive variables of one cell, and the equation of state that links them.
//!
//! Conserved (per unit area in 2-D): surface density `Σ`, the direction-1 momentum `Σ v₁`
//! (`Σ v_x` or `Σ v_r`), the direction-2 momentum `Σ h v₂` with the metric factor `h`
//! (`Σ v_y`, or the angular momentum density `Σ r v_φ`, so that a torque-free flow conserves
//! it to round-off), and the total energy `E = P/(γ−1) + Σ v²/2` when the gas is adiabatic
//! (unused, and never computed, when it is isothermal).
//!
//! On a mesh rotating at Ω the velocities are those relative to the mesh, but the angular
//! momentum variable is the inertial one, `Σ r (v_φ + Ω r)` (Kley 1998): its equation has no
//! Coriolis term, so angular momentum is conserved by the fluxes alone. The energy is the
//! corotating one, `P/(γ−1) + Σ v²/2` with the relative `v`, whose potential includes the
//! centrifugal `−½ Ω² r²` (the Jacobi integral of the gas). The conversions take the frame
//! velocity `w = Ω r` (0 on a mesh at rest).

/// The conserved variables of one cell (also used for a flux of them, and a rate of change).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Conserved {
    /// `Σ`.
    pub density: f64,
    /// `Σ v₁`.
    pub momentum1: f64,
    /// `Σ h v₂` (`h = r` on a polar mesh).
    pub momentum2: f64,
    /// Total energy density (adiabatic only).
    pub energy: f64,
}

/// The primitive variables of one cell.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Primitive {
    /// `Σ`.
    pub density: f64,
    /// `v₁` (`v_x` or `v_r`).
    pub velocity1: f64,
    /// `v₂` (`v_y` or `v_φ`).
    pub velocity2: f64,
    /// `P`.
    pub pressure: f64,
}

/// The thermodynamic closure the solver runs with.
#[derive(Debug, Clone)]
pub enum Thermo {
    /// `P = c² Σ`, with `c` per row (cell centres) and per direction-1 face: one value for a
    /// globally isothermal gas, `c₀ r^index` for a locally isothermal disk.
    Isothermal {
        /// Sound speed at each row's centre.
        cell: Vec<f64>,
        /// Sound speed at each direction-1 face.
        face: Vec<f64>,
    },
    /// Ideal gas `P = (γ − 1) Σ e`.
    Adiabatic {
        /// Adiabatic index γ.
        gamma: f64,
    },
}

impl Thermo {
    /// Whether the energy equation is carried.
    pub fn is_adiabatic(&self) -> bool {
        matches!(self, Thermo::Adiabatic { .. })
    }
}

impl Primitive {
    /// The conserved state, with metric `h` of direction 2, frame velocity `w` of direction 2
    /// and (adiabatic) index `gamma`; `gamma = None` leaves the energy at 0.
    #[inline(always)]
    pub fn to_conserved(&self, metric2: f64, frame: f64, gamma: Option<f64>) -> Conserved {
        let energy = match gamma {
            Some(g) => {
                self.pressure / (g - 1.0)
                    + 0.5 * self.density * (self.velocity1.powi(2) + self.velocity2.powi(2))
            }
            None => 0.0,
        };
        Conserved {
            density: self.density,
            momentum1: self.density * self.velocity1,
            momentum2: self.density * metric2 * (self.velocity2 + frame),
            energy,
        }
    }
}

impl Conserved {
    /// The primitive state (velocities relative to a mesh whose frame velocity is `frame`):
    /// adiabatic with index `gamma` (`ADIABATIC`), else isothermal with sound speed `c`.
    #[inline(always)]
    pub fn to_primitive<const ADIABATIC: bool>(
        &self,
        metric2: f64,
        frame: f64,
        gamma: f64,
        c: f64,
    ) -> Primitive {
        let inv = 1.0 / self.density;
        let velocity1 = self.momentum1 * inv;
        let velocity2 = self.momentum2 * inv / metric2 - frame;
        let pressure = if ADIABATIC {
            (gamma - 1.0)
                * (self.energy
                    - 0.5 * self.density * (velocity1 * velocity1 + velocity2 * velocity2))
        } else {
            c * c * self.density
        };
        Primitive {
            density: self.density,
            velocity1,
            velocity2,
            pressure,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_invert() {
        let w = Primitive {
            density: 0.7,
            velocity1: -0.3,
            velocity2: 1.9,
            pressure: 0.45,
        };
        let u = w.to_conserved(1.7, 0.6, Some(1.4));
        assert!((u.momentum2 - 0.7 * 1.7 * (1.9 + 0.6)).abs() < 1e-14);
        let back = u.to_primitive::<true>(1.7, 0.6, 1.4, 0.0);
        for (a, b) in [
            (w.density, back.density),
            (w.velocity1, back.velocity1),
            (w.velocity2, back.velocity2),
            (w.pressure, back.pressure),
        ] {
            assert!((a - b).abs() < 1e-14, "{a} vs {b}");
        }
        let iso = w
            .to_conserved(1.7, 0.0, None)
            .to_primitive::<false>(1.7, 0.0, 0.0, 0.5);
        assert!((iso.pressure - 0.25 * 0.7).abs() < 1e-15);
    }
}
