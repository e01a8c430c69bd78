//! Where particles leave the simulation: accreted by the primary, or lost from its lobe.
//!
//! - **Accretion**: a particle closer to the primary (the origin) than the accretion radius
//!   `r_acc` is removed and its mass and angular momentum are counted as accreted (the
//!   practice of SPH disc codes, e.g. Murray 1996, MNRAS 279, 402; Phantom's `accradius1`).
//! - **Loss**: a particle farther than the outer radius, or (binary) outside the primary's
//!   Roche lobe, is removed and counted as lost. The lobe is the region about the primary
//!   where the Roche potential `Φ_p` (whole tide, [`Binary::roche_potential_primary`]) is
//!   below its value at L1, on the primary's side of L1 (`x < b₁`): the two lobes touch only
//!   at L1, so the plane `x = b₁` separates them. The lobe is that of the whole binary even
//!   when the scene filters the tide: it is geometry, not dynamics.

use roche_potential::Binary;

/// What happens to a particle at the end of a drift.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Fate {
    /// It stays.
    Stays,
    /// It is inside the accretion radius.
    Accreted,
    /// It has left the primary's lobe or passed the outer radius.
    Lost,
}

/// The primary's Roche lobe (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RocheLobe {
    binary: Binary,
    l1: f64,
    potential_l1: f64,
}

impl RocheLobe {
    /// The lobe of `binary`'s primary.
    pub fn new(binary: &Binary) -> Self {
        let l1 = binary.l1();
        Self {
            binary: *binary,
            l1,
            potential_l1: binary.roche_potential_primary(l1, 0.0),
        }
    }

    /// Whether `(x, y)` (primary-centred, corotating) is inside the lobe.
    #[inline]
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x < self.l1 && self.binary.roche_potential_primary(x, y) < self.potential_l1
    }
}

/// The sinks of a run; each is optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sinks {
    /// Accretion radius about the primary (length).
    pub accretion_radius: Option<f64>,
    /// Particles beyond this distance from the origin are lost (length).
    pub outer_radius: Option<f64>,
    /// Particles outside this lobe are lost.
    pub roche_lobe: Option<RocheLobe>,
}

impl Sinks {
    /// Whether any sink acts.
    pub fn any(&self) -> bool {
        self.accretion_radius.is_some() || self.outer_radius.is_some() || self.roche_lobe.is_some()
    }

    /// The fate of a particle at `(x, y)`.
    #[inline]
    pub(crate) fn fate(&self, x: f64, y: f64) -> Fate {
        let r2 = x * x + y * y;
        if self.accretion_radius.is_some_and(|ra| r2 < ra * ra) {
            return Fate::Accreted;
        }
        if self.outer_radius.is_some_and(|ro| r2 > ro * ro) {
            return Fate::Lost;
        }
        if self.roche_lobe.is_some_and(|lobe| !lobe.contains(x, y)) {
            return Fate::Lost;
        }
        Fate::Stays
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lobe_is_bounded_by_l1_and_its_equipotential() {
        // On the line of centres the lobe runs from the primary to L1; behind the primary to
        // the far side of the critical surface (Φ_p = Φ(L1) at x < 0), and its volume radius
        // (Eggleton 1983, 0.578 at q = 0.1) lies between the two.
        let b = Binary::new(0.1).unwrap();
        let lobe = RocheLobe::new(&b);
        let l1 = b.l1();
        assert!(lobe.contains(l1 - 1e-6, 0.0) && !lobe.contains(l1 + 1e-6, 0.0));
        assert!(lobe.contains(0.3, 0.3) && lobe.contains(-0.5, 0.0));
        assert!(!lobe.contains(0.0, 0.7) && !lobe.contains(-0.7, 0.0));
        let sinks = Sinks {
            accretion_radius: Some(0.02),
            outer_radius: None,
            roche_lobe: Some(lobe),
        };
        assert_eq!(sinks.fate(0.01, 0.0), Fate::Accreted);
        assert_eq!(sinks.fate(0.2, 0.1), Fate::Stays);
        assert_eq!(sinks.fate(0.8, 0.0), Fate::Lost);
        assert!(!Sinks::default().any());
    }
}
