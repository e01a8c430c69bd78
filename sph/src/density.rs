//! Surface density by kernel summation (2-D): `Σ_a = Σ_b m_b W(|r_a - r_b|, h_a)`, the sum
//! including the particle itself (Monaghan 1992, eq. 2.4).

use rayon::prelude::*;

use crate::kernel::Kernel;
use crate::neighbours::CellList;

/// Minimum number of particles per rayon task: big enough to amortise scheduling.
pub(crate) const PAR_MIN_LEN: usize = 256;

/// Minimum number of listed (active) particles per rayon task.
const LIST_MIN_LEN: usize = 32;

/// `Σ_a` of particle `a` (cell order), summed over its neighbours in a fixed order.
#[inline(always)]
fn density_of<K: Kernel>(
    a: usize,
    x: &[f64],
    y: &[f64],
    mass: &[f64],
    h: &[f64],
    cells: &CellList,
) -> f64 {
    let (xa, ya, ha) = (x[a], y[a], h[a]);
    let s2 = (K::SUPPORT * ha) * (K::SUPPORT * ha);
    let mut sum = 0.0;
    for range in cells.candidate_ranges_within(a, xa, ya, K::SUPPORT * ha) {
        for b in range {
            let dx = xa - x[b];
            let dy = ya - y[b];
            let r2 = dx * dx + dy * dy;
            if r2 < s2 {
                sum += mass[b] * K::w(r2.sqrt(), ha);
            }
        }
    }
    sum
}

/// Fills `density` for particles in cell order: every particle, or with block steps the
/// listed (active) ones, through `scratch`. Each particle gathers its own sum in a fixed
/// neighbour order, so the result does not depend on the thread count.
#[allow(clippy::too_many_arguments)]
pub(crate) fn surface_density<K: Kernel>(
    x: &[f64],
    y: &[f64],
    mass: &[f64],
    h: &[f64],
    cells: &CellList,
    active: Option<&[u32]>,
    scratch: &mut Vec<f64>,
    density: &mut [f64],
) {
    let Some(list) = active else {
        density
            .par_iter_mut()
            .with_min_len(PAR_MIN_LEN)
            .enumerate()
            .for_each(|(a, rho)| *rho = density_of::<K>(a, x, y, mass, h, cells));
        return;
    };
    list.par_iter()
        .with_min_len(LIST_MIN_LEN)
        .map(|&a| density_of::<K>(a as usize, x, y, mass, h, cells))
        .collect_into_vec(scratch);
    for (&a, &rho) in list.iter().zip(scratch.iter()) {
        density[a as usize] = rho;
    }
}
