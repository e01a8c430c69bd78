//! The mass budget of a run with sources and sinks:
//! `on the mesh + accreted + lost = initial + injected`, each term summed with compensation
//! (Neumaier 1974, ZAMM 54, 39) so that the budget closes to round-off of the total, not of
//! the number of particles that crossed.

/// A Neumaier-compensated running sum.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Compensated {
    sum: f64,
    carry: f64,
}

impl Compensated {
    pub(crate) fn add(&mut self, v: f64) {
        let t = self.sum + v;
        if self.sum.abs() >= v.abs() {
            self.carry += (self.sum - t) + v;
        } else {
            self.carry += (v - t) + self.sum;
        }
        self.sum = t;
    }

    pub(crate) fn value(&self) -> f64 {
        self.sum + self.carry
    }
}

/// Mass and angular momentum that entered and left, and how many particles (code units).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MassBudget {
    /// Mass of the initial particles.
    pub initial: f64,
    /// Mass injected by the stream so far.
    pub injected: f64,
    /// Mass removed inside the accretion radius so far.
    pub accreted: f64,
    /// Mass removed outside the lobe or the outer radius so far.
    pub lost: f64,
    /// Angular momentum `Σ m (x p_y − y p_x)` about the primary of the accreted particles
    /// (canonical momentum `p`: the inertial velocity relative to the primary).
    pub accreted_angular_momentum: f64,
    /// Particles injected so far.
    pub injected_particles: u64,
    /// Particles accreted so far.
    pub accreted_particles: u64,
    /// Particles lost so far.
    pub lost_particles: u64,
}

/// The running sums behind a [`MassBudget`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct BudgetSums {
    pub initial: f64,
    pub injected: Compensated,
    pub accreted: Compensated,
    pub lost: Compensated,
    pub accreted_angular_momentum: Compensated,
    pub injected_particles: u64,
    pub accreted_particles: u64,
    pub lost_particles: u64,
}

impl BudgetSums {
    pub(crate) fn budget(&self) -> MassBudget {
        MassBudget {
            initial: self.initial,
            injected: self.injected.value(),
            accreted: self.accreted.value(),
            lost: self.lost.value(),
            accreted_angular_momentum: self.accreted_angular_momentum.value(),
            injected_particles: self.injected_particles,
            accreted_particles: self.accreted_particles,
            lost_particles: self.lost_particles,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compensation_keeps_many_small_terms() {
        // 10⁶ additions of 0.1 to 1e8: a plain sum loses ~1e-9 relative of the added part,
        // the compensated one keeps it to ~1e-16 of the total.
        let mut c = Compensated::default();
        c.add(1e8);
        for _ in 0..1_000_000 {
            c.add(0.1);
        }
        assert!((c.value() - 100_100_000.0).abs() < 1e-7);
    }
}
