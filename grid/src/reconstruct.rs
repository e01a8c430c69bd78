//! Piecewise-linear (MUSCL; van Leer 1979) reconstruction of the primitive variables, with
//! the slope limiters a scene can choose, and the piecewise-constant (first-order) case.
//!
//! For a cell at `x₀` with neighbours at `x₋`, `x₊` the one-sided and central slopes are
//! `s₋ = (q₀ − q₋)/(x₀ − x₋)`, `s₊ = (q₊ − q₀)/(x₊ − x₀)`, `s_c = (q₊ − q₋)/(x₊ − x₋)`;
//! the limited slope `σ` gives the face values `q₀ + σ (x_f − x₀)`. Non-uniform (logarithmic)
//! radial spacing enters through the distances. On a non-uniform mesh a face can lie further
//! from the centre than half the centre spacing, where a slope that is TVD on a uniform mesh
//! would overshoot the neighbour (and give a negative density next to a floor), so each face
//! value is finally clamped between the cell's own value and its neighbour's across that face
//! (the monotonicity condition of van Leer 1979; cf. Mignone 2014 for non-uniform meshes).

use crate::state::Primitive;

/// A slope limiter; `SECOND_ORDER = false` is the piecewise-constant reconstruction.
pub trait Limiter: Copy + Send + Sync + 'static {
    /// Whether the reconstruction is linear (else constant: `σ = 0`).
    const SECOND_ORDER: bool;
    /// The limited slope from the one-sided slopes `minus`, `plus` and the central one.
    fn slope(minus: f64, plus: f64, central: f64) -> f64;
}

/// Piecewise constant: first order (Godunov 1959).
#[derive(Debug, Clone, Copy)]
pub struct Constant;

/// `minmod(s₋, s₊)`: the most diffusive TVD limiter (Roe 1986).
#[derive(Debug, Clone, Copy)]
pub struct Minmod;

/// Van Leer's (1974) harmonic mean `2 s₋ s₊ / (s₋ + s₊)` where the slopes agree in sign.
#[derive(Debug, Clone, Copy)]
pub struct VanLeer;

/// Van Leer's (1977) monotonised central limiter `minmod(2 s₋, 2 s₊, s_c)`.
#[derive(Debug, Clone, Copy)]
pub struct MonotonisedCentral;

impl Limiter for Constant {
    const SECOND_ORDER: bool = false;
    #[inline(always)]
    fn slope(_: f64, _: f64, _: f64) -> f64 {
        0.0
    }
}

impl Limiter for Minmod {
    const SECOND_ORDER: bool = true;
    #[inline(always)]
    fn slope(minus: f64, plus: f64, _: f64) -> f64 {
        if minus * plus > 0.0 {
            minus.abs().min(plus.abs()).copysign(minus)
        } else {
            0.0
        }
    }
}

impl Limiter for VanLeer {
    const SECOND_ORDER: bool = true;
    #[inline(always)]
    fn slope(minus: f64, plus: f64, _: f64) -> f64 {
        let product = minus * plus;
        if product > 0.0 {
            2.0 * product / (minus + plus)
        } else {
            0.0
        }
    }
}

impl Limiter for MonotonisedCentral {
    const SECOND_ORDER: bool = true;
    #[inline(always)]
    fn slope(minus: f64, plus: f64, central: f64) -> f64 {
        if minus * plus > 0.0 {
            (2.0 * minus.abs())
                .min(2.0 * plus.abs())
                .min(central.abs())
                .copysign(minus)
        } else {
            0.0
        }
    }
}

/// The geometry of one reconstruction: distances from the cell centre to its neighbours'
/// centres and to its two faces.
#[derive(Debug, Clone, Copy)]
pub struct Stencil {
    /// `1/(x₀ − x₋)`.
    pub inv_minus: f64,
    /// `1/(x₊ − x₀)`.
    pub inv_plus: f64,
    /// `1/(x₊ − x₋)`.
    pub inv_central: f64,
    /// `x_lo − x₀` (negative).
    pub to_lower: f64,
    /// `x_hi − x₀` (positive).
    pub to_upper: f64,
}

impl Stencil {
    /// A uniform direction, in units of the cell width.
    pub const UNIFORM: Stencil = Stencil {
        inv_minus: 1.0,
        inv_plus: 1.0,
        inv_central: 0.5,
        to_lower: -0.5,
        to_upper: 0.5,
    };

    /// The stencil of a cell at `x0` between faces `lo`, `hi`, neighbours at `xm`, `xp`.
    pub fn new(xm: f64, x0: f64, xp: f64, lo: f64, hi: f64) -> Self {
        Self {
            inv_minus: 1.0 / (x0 - xm),
            inv_plus: 1.0 / (xp - x0),
            inv_central: 1.0 / (xp - xm),
            to_lower: lo - x0,
            to_upper: hi - x0,
        }
    }
}

#[inline(always)]
fn limited<L: Limiter>(m: f64, c: f64, p: f64, s: &Stencil) -> f64 {
    L::slope(
        (c - m) * s.inv_minus,
        (p - c) * s.inv_plus,
        (p - m) * s.inv_central,
    )
}

/// The value of the centre cell `c` at its upper face, given its neighbours `m`, `p`.
#[inline(always)]
pub fn upper_face<L: Limiter, const ADIABATIC: bool>(
    m: &Primitive,
    c: &Primitive,
    p: &Primitive,
    s: &Stencil,
) -> Primitive {
    face::<L, ADIABATIC>(m, c, p, s, s.to_upper, p)
}

/// The value of the centre cell `c` at its lower face, given its neighbours `m`, `p`.
#[inline(always)]
pub fn lower_face<L: Limiter, const ADIABATIC: bool>(
    m: &Primitive,
    c: &Primitive,
    p: &Primitive,
    s: &Stencil,
) -> Primitive {
    face::<L, ADIABATIC>(m, c, p, s, s.to_lower, m)
}

/// `c + dx σ`, clamped between `c` and the neighbour `across` the face.
#[inline(always)]
fn value<L: Limiter>(m: f64, c: f64, p: f64, s: &Stencil, dx: f64, across: f64) -> f64 {
    (c + dx * limited::<L>(m, c, p, s)).clamp(c.min(across), c.max(across))
}

#[inline(always)]
fn face<L: Limiter, const ADIABATIC: bool>(
    m: &Primitive,
    c: &Primitive,
    p: &Primitive,
    s: &Stencil,
    dx: f64,
    across: &Primitive,
) -> Primitive {
    if !L::SECOND_ORDER {
        return *c;
    }
    Primitive {
        density: value::<L>(m.density, c.density, p.density, s, dx, across.density),
        velocity1: value::<L>(
            m.velocity1,
            c.velocity1,
            p.velocity1,
            s,
            dx,
            across.velocity1,
        ),
        velocity2: value::<L>(
            m.velocity2,
            c.velocity2,
            p.velocity2,
            s,
            dx,
            across.velocity2,
        ),
        pressure: if ADIABATIC {
            value::<L>(m.pressure, c.pressure, p.pressure, s, dx, across.pressure)
        } else {
            c.pressure
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linear_is_exact<L: Limiter>() {
        // A linear profile on a non-uniform stencil is reproduced exactly by every limiter.
        let q = |x: f64| 2.0 + 3.0 * x;
        let (xm, x0, xp, lo, hi) = (0.9, 1.0, 1.15, 0.95, 1.07);
        let s = Stencil::new(xm, x0, xp, lo, hi);
        let got = L::slope(
            (q(x0) - q(xm)) * s.inv_minus,
            (q(xp) - q(x0)) * s.inv_plus,
            (q(xp) - q(xm)) * s.inv_central,
        );
        assert!((got - 3.0).abs() < 1e-12, "{got}");
    }

    #[test]
    fn faces_stay_between_neighbours_on_a_stretched_mesh() {
        // A cell much wider than its lower neighbour, next to a near-vacuum: the face value
        // must not undershoot the neighbour (it would be a negative density).
        let s = Stencil::new(0.99, 1.0, 1.2, 0.95, 1.05);
        let (m, c, p) = (
            Primitive {
                density: 1e-12,
                ..Primitive::default()
            },
            Primitive {
                density: 1e-4,
                ..Primitive::default()
            },
            Primitive {
                density: 0.5,
                ..Primitive::default()
            },
        );
        let lo = lower_face::<VanLeer, false>(&m, &c, &p, &s);
        let hi = upper_face::<MonotonisedCentral, false>(&m, &c, &p, &s);
        assert!(lo.density >= 1e-12 && lo.density <= 1e-4, "{}", lo.density);
        assert!(hi.density >= 1e-4 && hi.density <= 0.5, "{}", hi.density);
    }

    #[test]
    fn limiters_keep_linear_profiles_and_clip_extrema() {
        linear_is_exact::<Minmod>();
        linear_is_exact::<VanLeer>();
        linear_is_exact::<MonotonisedCentral>();
        for slope in [Minmod::slope, VanLeer::slope, MonotonisedCentral::slope] {
            assert_eq!(slope(1.0, -1.0, 0.0), 0.0);
            // TVD bound: |σ| ≤ 2 min(|s₋|, |s₊|).
            let s = slope(1.0, 10.0, 5.5);
            assert!(s > 0.0 && s <= 2.0);
        }
    }
}
