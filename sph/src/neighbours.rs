//! Neighbour search with a uniform cell list.
//!
//! Space is cut into square cells at least one kernel support wide, so every neighbour of a
//! particle lies in its own cell or one of the eight around it. Particles are sorted by cell
//! (a stable counting sort), which makes the three cells of each neighbouring row one
//! contiguous index range: the gather loops then stream through memory.

use std::ops::Range;

/// A cell list over particles that have been put in cell order.
#[derive(Debug, Clone, Default)]
pub struct CellList {
    x0: f64,
    y0: f64,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c + 1]` are the (sorted) particles in cell `c`; length `nx·ny + 1`.
    start: Vec<u32>,
    /// Cell of each particle, in sorted order.
    cell_of: Vec<u32>,
    /// `order[i]` is the pre-sort index of the particle now at sorted position `i`.
    order: Vec<u32>,
    /// Scratch for the counting sort.
    unsorted_cell: Vec<u32>,
}

impl CellList {
    /// Bins the particles at `(x, y)` into cells of side at least `support`, and computes the
    /// sorting permutation ([`CellList::order`]). The caller must then permute every
    /// particle array by it before asking for neighbours.
    ///
    /// The grid is capped at about `4 N + 1024` cells (cells grow if particles spread very
    /// far), so memory stays proportional to the particle count.
    pub fn build(&mut self, x: &[f64], y: &[f64], support: f64) {
        let n = x.len();
        let (mut xmin, mut xmax, mut ymin, mut ymax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for i in 0..n {
            xmin = xmin.min(x[i]);
            xmax = xmax.max(x[i]);
            ymin = ymin.min(y[i]);
            ymax = ymax.max(y[i]);
        }
        if n == 0 {
            (xmin, xmax, ymin, ymax) = (0.0, 0.0, 0.0, 0.0);
        }
        let (wx, wy) = (xmax - xmin, ymax - ymin);
        let max_cells = (4 * n + 1024) as f64;
        let mut cell = support;
        if (wx / cell + 1.0) * (wy / cell + 1.0) > max_cells {
            cell = ((wx * wy) / max_cells)
                .sqrt()
                .max(wx.max(wy) / max_cells)
                .max(support);
        }
        self.x0 = xmin;
        self.y0 = ymin;
        self.inv_cell = 1.0 / cell;
        self.nx = (wx * self.inv_cell) as usize + 1;
        self.ny = (wy * self.inv_cell) as usize + 1;
        let ncell = self.nx * self.ny;

        self.unsorted_cell.resize(n, 0);
        self.start.clear();
        self.start.resize(ncell + 1, 0);
        for i in 0..n {
            let c = self.cell_index(x[i], y[i]);
            self.unsorted_cell[i] = c as u32;
            self.start[c + 1] += 1;
        }
        for c in 0..ncell {
            self.start[c + 1] += self.start[c];
        }
        // Stable placement: `cell_of` doubles as the per-cell fill cursor.
        self.order.resize(n, 0);
        self.cell_of.clear();
        self.cell_of.extend_from_slice(&self.start[..ncell]);
        for i in 0..n {
            let c = self.unsorted_cell[i] as usize;
            let slot = self.cell_of[c] as usize;
            self.order[slot] = i as u32;
            self.cell_of[c] += 1;
        }
        self.cell_of.resize(n, 0);
        for (slot, &i) in self.order.iter().enumerate() {
            self.cell_of[slot] = self.unsorted_cell[i as usize];
        }
    }

    #[inline]
    fn cell_index(&self, x: f64, y: f64) -> usize {
        let i = (((x - self.x0) * self.inv_cell) as usize).min(self.nx - 1);
        let j = (((y - self.y0) * self.inv_cell) as usize).min(self.ny - 1);
        j * self.nx + i
    }

    /// The sorting permutation: sorted position `i` holds pre-sort particle `order()[i]`.
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// The cell side length.
    pub fn cell_size(&self) -> f64 {
        1.0 / self.inv_cell
    }

    /// The three index ranges (one per neighbouring row) that hold every possible neighbour
    /// of the sorted particle `a`, itself included.
    #[inline]
    pub fn candidate_ranges(&self, a: usize) -> [Range<usize>; 3] {
        let c = self.cell_of[a] as usize;
        let (i, j) = (c % self.nx, c / self.nx);
        let lo = i.saturating_sub(1);
        let hi = (i + 1).min(self.nx - 1);
        let row = |jj: Option<usize>| match jj {
            Some(jj) if jj < self.ny => {
                self.start[jj * self.nx + lo] as usize..self.start[jj * self.nx + hi + 1] as usize
            }
            _ => 0..0,
        };
        [row(j.checked_sub(1)), row(Some(j)), row(Some(j + 1))]
    }
}

/// Reorders `v` by `order` (`v[i] ← v_old[order[i]]`), using `scratch` to avoid allocating.
pub(crate) fn permute<T: Copy + Default>(v: &mut Vec<T>, order: &[u32], scratch: &mut Vec<T>) {
    scratch.clear();
    scratch.extend(order.iter().map(|&i| v[i as usize]));
    std::mem::swap(v, scratch);
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn brute_force(x: &[f64], y: &[f64], a: usize, radius: f64) -> Vec<usize> {
        (0..x.len())
            .filter(|&b| (x[a] - x[b]).powi(2) + (y[a] - y[b]).powi(2) < radius * radius)
            .collect()
    }

    proptest! {
        #[test]
        fn finds_exactly_the_brute_force_neighbours(
            pts in proptest::collection::vec((-1.0f64..1.0, -0.5f64..0.5), 1..300),
            radius in 0.01f64..0.6,
        ) {
            let (mut x, mut y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
            let mut cells = CellList::default();
            cells.build(&x, &y, radius);
            let mut s = Vec::new();
            permute(&mut x, cells.order(), &mut s);
            permute(&mut y, cells.order(), &mut s);
            for a in 0..x.len() {
                let mut found: Vec<usize> = cells
                    .candidate_ranges(a)
                    .into_iter()
                    .flatten()
                    .filter(|&b| (x[a] - x[b]).powi(2) + (y[a] - y[b]).powi(2) < radius * radius)
                    .collect();
                found.sort_unstable();
                prop_assert_eq!(found, brute_force(&x, &y, a, radius));
            }
        }
    }

    #[test]
    fn a_far_outlier_does_not_blow_up_the_grid() {
        let mut x: Vec<f64> = (0..100).map(|i| i as f64 * 1e-3).collect();
        let mut y = vec![0.0; 100];
        x.push(1e9);
        y.push(1e9);
        let mut cells = CellList::default();
        cells.build(&x, &y, 1e-3);
        assert!(cells.start.len() <= 4 * 101 + 1024 + 1 + 2 * 1024);
        let mut s = Vec::new();
        permute(&mut x, cells.order(), &mut s);
        permute(&mut y, cells.order(), &mut s);
        for a in 0..x.len() {
            let mut found: Vec<usize> = cells.candidate_ranges(a).into_iter().flatten().collect();
            found.retain(|&b| (x[a] - x[b]).powi(2) + (y[a] - y[b]).powi(2) < 1e-6);
            found.sort_unstable();
            assert_eq!(found, brute_force(&x, &y, a, 1e-3));
        }
    }
}
