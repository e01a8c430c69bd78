//! The time step: the Courant condition of the unsplit update and, for a viscous gas, the
//! explicit diffusion limit; and the health check that stops a run whose state went bad.
//!
//! Hydrodynamic limit (unsplit, 2-D): `dt = C / max[(|v₁| + c)/Δx₁ + (|v₂| + c)/(h Δx₂)]`.
//! Viscous limit: `dt = C / max[(8/3) ν (1/Δx₁² + 1/(h Δx₂)²)]`, the forward-Euler bound
//! `Δx²/(2 ν_eff)` for the stiffest stress component (`ν_eff = 4ν/3` in `τ_rr`) with the
//! same safety factor.

use rayon::prelude::*;

use crate::mesh::Mesh;
use crate::state::Primitive;

/// The largest signal rate `1/dt` of the interior, or the first bad cell `(i1, i2)` with
/// what is wrong there.
pub fn max_rate(
    mesh: &Mesh,
    w: &[Primitive],
    gamma: Option<f64>,
    sound_cell: &[f64],
    nu_max: f64,
) -> Result<f64, ((usize, usize), String)> {
    let stride = mesh.stride();
    let azimuthal = mesh.g2 > 0;
    mesh.interior1()
        .into_par_iter()
        .map(|i| {
            let inv1 = 1.0 / mesh.width1(i);
            let inv2 = if azimuthal {
                1.0 / (mesh.metric2[i] * mesh.delta2)
            } else {
                0.0
            };
            let viscous = 8.0 / 3.0 * nu_max * (inv1 * inv1 + inv2 * inv2);
            let mut rate: f64 = viscous;
            for j in mesh.interior2() {
                let p = &w[i * stride + j];
                let c = match gamma {
                    Some(g) => (g * p.pressure / p.density).sqrt(),
                    None => sound_cell[i],
                };
                let finite = p.density.is_finite()
                    && c.is_finite()
                    && p.velocity1.is_finite()
                    && p.velocity2.is_finite();
                let positive = p.density > 0.0 && (gamma.is_none() || p.pressure > 0.0);
                let bad = !(finite && positive);
                if bad {
                    let what = format!(
                        "density {:.3e}, pressure {:.3e}, velocity ({:.3e}, {:.3e})",
                        p.density, p.pressure, p.velocity1, p.velocity2
                    );
                    return Err(((i - mesh.g1, j - mesh.g2), what));
                }
                let r = (p.velocity1.abs() + c) * inv1 + (p.velocity2.abs() + c) * inv2;
                rate = rate.max(r);
            }
            Ok(rate)
        })
        .reduce(
            || Ok(0.0),
            |a, b| match (a, b) {
                (Ok(x), Ok(y)) => Ok(x.max(y)),
                // The first bad cell in row order, whatever the thread count.
                (Err(x), Err(y)) => Err(if x.0 <= y.0 { x } else { y }),
                (Err(x), _) | (_, Err(x)) => Err(x),
            },
        )
}
