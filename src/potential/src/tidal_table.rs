//! A filtered tide ([`TidalField`]) tabulated in radius, for evaluation at many scattered
//! points (particles) without allocation.
//!
//! Each kept amplitude `Φ_m(r)` is stored with its derivative at nodes `r_k = k δ`,
//! `k = 0 … K` (`K δ = r_max`), and interpolated by the cubic Hermite polynomial through
//! `(Φ_m, Φ_m′)` at the two nodes of the interval. The interpolant `Φ̃_m` is C¹, so the field
//! returned is **exactly** the gradient of the tabulated potential
//! `Φ̃ = Σ_m Φ̃_m(r) cos mφ`:
//!
//! `g_r = −Σ_m Φ̃_m′(r) cos mφ`, `g_φ = r⁻¹ Σ_m m Φ̃_m(r) sin mφ`,
//!
//! and a symplectic integrator conserves the corresponding Jacobi constant without drift.
//! The interpolation error is `O(δ⁴ Φ_m⁗)` in the potential and `O(δ³ Φ_m⁗)` in the force
//! (Hermite interpolation; e.g. Press et al. 2007, Numerical Recipes, §3.5). `cos mφ` and
//! `sin mφ` come from `(x + i y)/r` raised to the power `m` by repeated multiplication, so no
//! trigonometric call is made. Code units as in [`crate::tidal`]: `a = 1`, `μ₂ = q/(1+q)`,
//! primary at the origin, secondary on `+x`.

use crate::tidal::{TidalField, tidal_mode_amplitudes};

/// The kept Fourier amplitudes of a [`TidalField`] tabulated on `[0, r_max]`.
#[derive(Debug, Clone, PartialEq)]
pub struct TidalTable {
    field: TidalField,
    orders: Vec<usize>,
    spacing: f64,
    r_max: f64,
    /// `[node][order][Φ_m, Φ_m′]`, row-major.
    values: Vec<f64>,
}

impl TidalTable {
    /// Tabulates `field` at nodes `0, δ, 2δ, …` up to the first node `≥ r_max`, with
    /// `δ ≤ spacing` (`0 < r_max < 1`, `spacing > 0`). Points beyond the table are evaluated
    /// from `field` directly (slow: it allocates).
    ///
    /// # Panics
    /// If `r_max` is not in `(0, 1)` or `spacing` is not positive.
    pub fn new(field: &TidalField, r_max: f64, spacing: f64) -> Self {
        assert!(
            r_max > 0.0 && r_max < 1.0 && spacing > 0.0,
            "TidalTable::new: r_max = {r_max} must be in (0, 1) and spacing = {spacing} > 0"
        );
        let nodes = (r_max / spacing).ceil() as usize;
        let spacing = r_max / nodes as f64;
        let orders = field.keep().to_vec();
        let m_max = orders.last().copied().unwrap_or(0);
        let mu2 = field.mu2();
        let mut values = Vec::with_capacity((nodes + 1) * orders.len() * 2);
        for k in 0..=nodes {
            let (phi, dphi) = tidal_mode_amplitudes(mu2, k as f64 * spacing, m_max);
            for &m in &orders {
                values.push(phi[m]);
                values.push(dphi[m]);
            }
        }
        Self {
            field: field.clone(),
            orders,
            spacing,
            r_max: nodes as f64 * spacing,
            values,
        }
    }

    /// The largest tabulated radius.
    pub fn r_max(&self) -> f64 {
        self.r_max
    }

    /// The node spacing `δ`.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// Calls `each(m, Φ̃_m, Φ̃_m′, cos mφ, sin mφ)` for every kept order at `(x, y)`, `r ≤ r_max`.
    #[inline]
    fn for_each_order(
        &self,
        x: f64,
        y: f64,
        r: f64,
        mut each: impl FnMut(usize, f64, f64, f64, f64),
    ) {
        let u = r / self.spacing;
        let k = (u as usize).min(self.values.len() / (2 * self.orders.len().max(1)) - 2);
        let t = u - k as f64;
        let (t2, t3) = (t * t, t * t * t);
        let (h00, h10, h01, h11) = (
            2.0 * t3 - 3.0 * t2 + 1.0,
            t3 - 2.0 * t2 + t,
            -2.0 * t3 + 3.0 * t2,
            t3 - t2,
        );
        let (d00, d10, d01, d11) = (
            6.0 * t2 - 6.0 * t,
            3.0 * t2 - 4.0 * t + 1.0,
            -6.0 * t2 + 6.0 * t,
            3.0 * t2 - 2.0 * t,
        );
        let n = self.orders.len();
        let lo = &self.values[2 * n * k..2 * n * (k + 1)];
        let hi = &self.values[2 * n * (k + 1)..2 * n * (k + 2)];
        let (c1, s1) = (x / r, y / r);
        let (mut cm, mut sm, mut m_at) = (1.0, 0.0, 0usize);
        let d = self.spacing;
        for (j, &m) in self.orders.iter().enumerate() {
            while m_at < m {
                (cm, sm) = (cm * c1 - sm * s1, sm * c1 + cm * s1);
                m_at += 1;
            }
            let (f0, g0, f1, g1) = (lo[2 * j], lo[2 * j + 1], hi[2 * j], hi[2 * j + 1]);
            let phi = h00 * f0 + h10 * d * g0 + h01 * f1 + h11 * d * g1;
            let dphi = (d00 * f0 + d01 * f1) / d + d10 * g0 + d11 * g1;
            each(m, phi, dphi, cm, sm);
        }
    }

    /// Cartesian tidal acceleration `[g_x, g_y] = −∇Φ̃` at `(x, y)` about the primary (code
    /// units); `[0, 0]` at the origin.
    #[inline]
    pub fn acceleration_xy(&self, x: f64, y: f64) -> [f64; 2] {
        let r = x.hypot(y);
        if r == 0.0 || self.orders.is_empty() {
            return [0.0, 0.0];
        }
        if r > self.r_max {
            return self.field.acceleration_xy(x, y);
        }
        let (mut gr, mut gp) = (0.0, 0.0);
        self.for_each_order(x, y, r, |m, phi, dphi, c, s| {
            gr -= dphi * c;
            gp += m as f64 * phi * s;
        });
        gp /= r;
        let (c, s) = (x / r, y / r);
        [gr * c - gp * s, gr * s + gp * c]
    }

    /// The tabulated tidal potential `Φ̃(x, y)` (code units), whose gradient
    /// [`TidalTable::acceleration_xy`] is.
    pub fn potential(&self, x: f64, y: f64) -> f64 {
        let r = x.hypot(y);
        if r > self.r_max {
            return self.field.potential(r, y.atan2(x));
        }
        if r == 0.0 {
            return self.field.potential(0.0, 0.0);
        }
        let mut sum = 0.0;
        self.for_each_order(x, y, r, |_, phi, _, c, _| sum += phi * c);
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Binary;

    #[test]
    fn matches_the_field_and_is_its_own_gradient() {
        // δ = 1e-3: the Hermite error in the force is ~δ³ Φ⁗ ≲ 1e-8 for r ≤ 0.9 (Φ_m⁗ grows like
        // (1 − r)⁻⁴ μ₂): tolerance 1e-7 absolute against the direct field. The table's own
        // potential and force agree by central differences (step 1e-6 inside one interval
        // mostly; error ~1e-9): tolerance 1e-7.
        let b = Binary::new(0.1).unwrap();
        for keep in [vec![3], vec![0, 1, 2, 3, 4, 5, 6, 7, 8], (0..=40).collect()] {
            let field = TidalField::new(&b, keep.clone());
            let table = TidalTable::new(&field, 0.95, 1e-3);
            for (x, y) in [
                (0.3, 0.1),
                (-0.2, 0.45),
                (0.05, -0.6),
                (0.7, 0.02),
                (1e-4, 2e-4),
            ] {
                let g = table.acceleration_xy(x, y);
                let ge = field.acceleration_xy(x, y);
                assert!(
                    (g[0] - ge[0]).abs() < 1e-7 && (g[1] - ge[1]).abs() < 1e-7,
                    "{keep:?} at ({x}, {y}): {g:?} vs {ge:?}"
                );
                let pe = field.potential(x.hypot(y), y.atan2(x));
                assert!((table.potential(x, y) - pe).abs() < 1e-9);
                let h = 1e-6;
                let gx = -(table.potential(x + h, y) - table.potential(x - h, y)) / (2.0 * h);
                let gy = -(table.potential(x, y + h) - table.potential(x, y - h)) / (2.0 * h);
                assert!((g[0] - gx).abs() < 1e-7 && (g[1] - gy).abs() < 1e-7);
            }
            // Beyond the table: the field itself.
            assert_eq!(
                table.acceleration_xy(0.98, 0.0),
                field.acceleration_xy(0.98, 0.0)
            );
        }
        let none = TidalTable::new(&TidalField::new(&b, []), 0.9, 0.01);
        assert_eq!(none.acceleration_xy(0.3, 0.2), [0.0, 0.0]);
    }
}
