//! Neighbour search with a uniform cell list.
//!
//! Space is cut into square cells at least one kernel support wide, so every neighbour of a
//! particle lies in its own cell or one of the eight around it. Particles are sorted by cell
//! (a stable counting sort), which makes the three cells of each neighbouring row one
//! contiguous index range: the gather loops then stream through memory.
//!
//! The cells are sized for the largest smoothing length, so a particle whose own support is
//! much smaller than a cell would scan mostly particles out of its reach. Each particle's
//! candidates are therefore trimmed to the columns and rows of the 3 × 3 block that its
//! search radius overlaps ([`CellList::candidate_ranges_within`]), and each cell records its
//! largest smoothing length, which bounds the reach of any neighbour's support
//! ([`CellList::neighbour_reach`]).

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
    /// Largest smoothing length of the particles in each cell (0 for an empty one).
    h_max_in_cell: Vec<f64>,
    /// `order[i]` is the pre-sort index of the particle now at sorted position `i`.
    order: Vec<u32>,
    /// Scratch for the counting sort.
    unsorted_cell: Vec<u32>,
}

impl CellList {
    /// Bins the particles at `(x, y)` with smoothing lengths `h` into cells of side at least
    /// `support · max h` (`support`: the kernel's support in units of `h`), and computes the
    /// sorting permutation ([`CellList::order`]). The caller must then permute every
    /// particle array by it, and keep the positions and `h` as they were, before asking for
    /// neighbours.
    ///
    /// The grid is capped at about `4 N + 1024` cells (cells grow if particles spread very
    /// far), so memory stays proportional to the particle count.
    pub fn build(&mut self, x: &[f64], y: &[f64], h: &[f64], support: f64) {
        let n = x.len();
        let support = support * h.iter().fold(0.0f64, |m, &h| m.max(h));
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
        self.h_max_in_cell.clear();
        self.h_max_in_cell.resize(ncell, 0.0);
        for i in 0..n {
            let c = self.cell_index(x[i], y[i]);
            self.unsorted_cell[i] = c as u32;
            self.start[c + 1] += 1;
            self.h_max_in_cell[c] = self.h_max_in_cell[c].max(h[i]);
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

    /// The candidates of the sorted particle `a` at `(xa, ya)` (its position at the build)
    /// that can lie within `radius` of it (`radius` at most the cell size): the part of
    /// [`CellList::candidate_ranges`] in the columns and rows that the square
    /// `[xa ± radius] × [ya ± radius]` overlaps, in the same order.
    #[inline]
    pub fn candidate_ranges_within(
        &self,
        a: usize,
        xa: f64,
        ya: f64,
        radius: f64,
    ) -> [Range<usize>; 3] {
        let c = self.cell_of[a] as usize;
        let (i, j) = (c % self.nx, c / self.nx);
        // Float-to-integer casts saturate, so a coordinate below the grid maps to 0.
        let column = |x: f64| ((x - self.x0) * self.inv_cell) as usize;
        let row = |y: f64| ((y - self.y0) * self.inv_cell) as usize;
        let lo = column(xa - radius).max(i.saturating_sub(1));
        let hi = column(xa + radius).min(i + 1).min(self.nx - 1);
        let (row_lo, row_hi) = (
            row(ya - radius).max(j.saturating_sub(1)),
            row(ya + radius).min(j + 1).min(self.ny - 1),
        );
        let span = |jj: usize| {
            if jj >= row_lo && jj <= row_hi && lo <= hi {
                self.start[jj * self.nx + lo] as usize..self.start[jj * self.nx + hi + 1] as usize
            } else {
                0..0
            }
        };
        [span(j.wrapping_sub(1)), span(j), span(j + 1)]
    }

    /// `support` times the largest smoothing length among the candidates of the sorted
    /// particle `a` (the 3 × 3 block of cells around it): no neighbour's support reaches
    /// farther.
    #[inline]
    pub fn neighbour_reach(&self, a: usize, support: f64) -> f64 {
        let c = self.cell_of[a] as usize;
        let (i, j) = (c % self.nx, c / self.nx);
        let mut h = 0.0f64;
        for jj in j.saturating_sub(1)..=(j + 1).min(self.ny - 1) {
            for ii in i.saturating_sub(1)..=(i + 1).min(self.nx - 1) {
                h = h.max(self.h_max_in_cell[jj * self.nx + ii]);
            }
        }
        support * h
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

    const SUPPORT: f64 = 2.0;

    /// Sorted positions and smoothing lengths, and the cell list they were sorted by.
    fn sorted(pts: Vec<(f64, f64, f64)>) -> (Vec<f64>, Vec<f64>, Vec<f64>, CellList) {
        let mut x: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let mut y: Vec<f64> = pts.iter().map(|p| p.1).collect();
        let mut h: Vec<f64> = pts.iter().map(|p| p.2).collect();
        let mut cells = CellList::default();
        cells.build(&x, &y, &h, SUPPORT);
        let mut s = Vec::new();
        for v in [&mut x, &mut y, &mut h] {
            permute(v, cells.order(), &mut s);
        }
        (x, y, h, cells)
    }

    /// Every `b` for which `within(a, b, r2)` holds, found among the listed candidates.
    fn found(
        ranges: [Range<usize>; 3],
        x: &[f64],
        y: &[f64],
        a: usize,
        within: impl Fn(usize, f64) -> bool,
    ) -> Vec<usize> {
        let mut found: Vec<usize> = ranges
            .into_iter()
            .flatten()
            .filter(|&b| within(b, (x[a] - x[b]).powi(2) + (y[a] - y[b]).powi(2)))
            .collect();
        found.sort_unstable();
        found
    }

    fn brute_force(
        x: &[f64],
        y: &[f64],
        a: usize,
        within: impl Fn(usize, f64) -> bool,
    ) -> Vec<usize> {
        (0..x.len())
            .filter(|&b| within(b, (x[a] - x[b]).powi(2) + (y[a] - y[b]).powi(2)))
            .collect()
    }

    proptest! {
        /// The gather (`r < 2 h_a`) and the pair search (`r < 2 max(h_a, h_b)`) each find
        /// exactly the brute-force neighbours, with smoothing lengths spread over a factor 30.
        #[test]
        fn finds_exactly_the_brute_force_neighbours(
            pts in proptest::collection::vec(
                (-1.0f64..1.0, -0.5f64..0.5, 0.01f64..0.3), 1..300),
        ) {
            let (x, y, h, cells) = sorted(pts);
            for a in 0..x.len() {
                let gather = |_: usize, r2: f64| r2 < (SUPPORT * h[a]).powi(2);
                let ranges = cells.candidate_ranges_within(a, x[a], y[a], SUPPORT * h[a]);
                prop_assert_eq!(found(ranges, &x, &y, a, gather), brute_force(&x, &y, a, gather));

                let pair = |b: usize, r2: f64| r2 < (SUPPORT * h[a].max(h[b])).powi(2);
                let reach = cells.neighbour_reach(a, SUPPORT).max(SUPPORT * h[a]);
                let ranges = cells.candidate_ranges_within(a, x[a], y[a], reach);
                prop_assert_eq!(found(ranges.clone(), &x, &y, a, pair), brute_force(&x, &y, a, pair));
                // The trimmed search is part of the whole 3 × 3 block, in its order.
                let whole: Vec<usize> = cells.candidate_ranges(a).into_iter().flatten().collect();
                let trimmed: Vec<usize> = ranges.into_iter().flatten().collect();
                let mut rest = whole.iter();
                prop_assert!(trimmed.iter().all(|b| rest.any(|c| c == b)));
            }
        }
    }

    #[test]
    fn a_far_outlier_does_not_blow_up_the_grid() {
        let mut pts: Vec<(f64, f64, f64)> =
            (0..100).map(|i| (i as f64 * 1e-3, 0.0, 5e-4)).collect();
        pts.push((1e9, 1e9, 5e-4));
        let (x, y, h, cells) = sorted(pts);
        assert!(cells.start.len() <= 4 * 101 + 1024 + 1 + 2 * 1024);
        for a in 0..x.len() {
            let gather = |_: usize, r2: f64| r2 < 1e-6;
            let ranges = cells.candidate_ranges_within(a, x[a], y[a], SUPPORT * h[a]);
            assert_eq!(
                found(ranges, &x, &y, a, gather),
                brute_force(&x, &y, a, gather)
            );
        }
    }
}
