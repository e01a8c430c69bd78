//! A central point mass fixed at the origin.

/// A point mass at the origin with gravitational parameter `gm` (`G M`, code units).
///
/// The potential is `Φ(r) = -G M / r`; the acceleration `g = -G M r / |r|³` is central, so
/// it exerts no torque about the origin and total angular momentum is conserved by it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// Gravitational parameter `G M` (code units; 1 in the seed's units).
    pub gm: f64,
}

impl PointMass {
    /// A point mass with gravitational parameter `gm`.
    pub fn new(gm: f64) -> Self {
        Self { gm }
    }

    /// Gravitational potential `Φ = -G M / r` at `(x, y)`.
    pub fn potential(&self, x: f64, y: f64) -> f64 {
        -self.gm / x.hypot(y)
    }

    /// Acceleration `(g_x, g_y) = -G M (x, y) / r³` at `(x, y)`.
    #[inline]
    pub fn acceleration(&self, x: f64, y: f64) -> [f64; 2] {
        let r2 = x * x + y * y;
        let f = -self.gm / (r2 * r2.sqrt());
        [f * x, f * y]
    }

    /// Keplerian angular frequency `Ω_K = (G M / r³)^{1/2}` at radius `r`.
    pub fn angular_frequency(&self, r: f64) -> f64 {
        (self.gm / (r * r * r)).sqrt()
    }

    /// Circular (Keplerian) orbital speed `v_K = (G M / r)^{1/2}` at radius `r`.
    pub fn circular_speed(&self, r: f64) -> f64 {
        (self.gm / r).sqrt()
    }

    /// Orbital period `2π / Ω_K` at radius `r`.
    pub fn orbital_period(&self, r: f64) -> f64 {
        std::f64::consts::TAU / self.angular_frequency(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn acceleration_is_minus_gradient_of_potential() {
        // Central differences with step 1e-5 are accurate to O(step²) ≈ 1e-10 relative.
        let p = PointMass::new(1.0);
        let (x, y, d) = (0.6, -0.45, 1e-5);
        let gx = -(p.potential(x + d, y) - p.potential(x - d, y)) / (2.0 * d);
        let gy = -(p.potential(x, y + d) - p.potential(x, y - d)) / (2.0 * d);
        let [ax, ay] = p.acceleration(x, y);
        assert!((gx - ax).abs() < 1e-9 * ax.abs());
        assert!((gy - ay).abs() < 1e-9 * ay.abs());
    }

    #[test]
    fn circular_orbit_balances_gravity() {
        // v²/r = G M / r² for the circular speed, to round-off.
        let p = PointMass::new(2.5);
        let r = 0.85;
        let v = p.circular_speed(r);
        let [ax, _] = p.acceleration(r, 0.0);
        assert!((v * v / r + ax).abs() < 1e-14 * ax.abs());
        assert!(
            (p.orbital_period(r) - std::f64::consts::TAU * (r.powi(3) / 2.5).sqrt()).abs() < 1e-14
        );
    }
}
