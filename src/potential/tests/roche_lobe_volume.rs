//! Eggleton's (1983) fit against the volume-equivalent radius of the Roche lobe measured
//! directly: the 3-D region about the primary bounded by the equipotential through L1.
//!
//! The 3-D Roche potential about the primary (corotating, secondary at (1, 0, 0)) is
//! `Φ = −μ₁/r − μ₂/|r − x̂| + μ₂ x − ½ (x² + y²)`, whose `z = 0` section is
//! `Binary::roche_potential_primary`. Along each ray from the primary the lobe surface is the
//! first radius where `Φ = Φ(L1)`; `V = ∫ r³/3 dΩ` by the midpoint rule in `μ = cos θ` (polar
//! axis along the line of centres) and azimuth. Eggleton claims better than 1 % for all
//! mass ratios; the quadrature is good to ~1e-4 here, so the test asserts 1 %.

use roche_potential::Binary;

fn potential_3d(b: &Binary, x: f64, y: f64, z: f64) -> f64 {
    let r = (x * x + y * y + z * z).sqrt();
    let d2 = ((x - 1.0) * (x - 1.0) + y * y + z * z).sqrt();
    -b.m1() / r - b.m2() / d2 + b.m2() * x - 0.5 * (x * x + y * y)
}

fn lobe_volume_radius(b: &Binary) -> f64 {
    let b1 = b.l1();
    let phi_l1 = b.roche_potential_primary(b1, 0.0);
    // Consistency: the 3-D form agrees with the crate's 2-D one in the orbital plane.
    assert!((potential_3d(b, b1, 0.0, 0.0) - phi_l1).abs() < 1e-14);
    let (n_mu, n_psi) = (600, 48);
    let step = 0.01 * b1;
    let mut volume = 0.0;
    for i in 0..n_mu {
        let mu = -1.0 + 2.0 * (i as f64 + 0.5) / n_mu as f64;
        let s = (1.0 - mu * mu).sqrt();
        // y → −y and z → −z symmetry: azimuth ψ ∈ [0, π/2], weight 4.
        for k in 0..n_psi {
            let psi = std::f64::consts::FRAC_PI_2 * (k as f64 + 0.5) / n_psi as f64;
            let n = [mu, s * psi.cos(), s * psi.sin()];
            let f = |r: f64| potential_3d(b, r * n[0], r * n[1], r * n[2]) - phi_l1;
            // March out to the first sign change, then bisect.
            let (mut lo, mut hi) = (step, step);
            while f(hi) < 0.0 && hi < 1.0 {
                lo = hi;
                hi += step;
            }
            let r = if f(hi) < 0.0 {
                b1
            } else {
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if f(mid) < 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                0.5 * (lo + hi)
            };
            volume += 4.0 * r.powi(3) / 3.0;
        }
    }
    volume *= (2.0 / n_mu as f64) * (std::f64::consts::FRAC_PI_2 / n_psi as f64);
    (3.0 * volume / (4.0 * std::f64::consts::PI)).cbrt()
}

#[test]
fn eggleton_fits_the_measured_lobe_to_one_percent() {
    for q in [0.05, 0.2, 1.0, 5.0] {
        let b = Binary::new(q).unwrap();
        let measured = lobe_volume_radius(&b);
        let fit = b.roche_lobe_primary();
        assert!(
            (fit / measured - 1.0).abs() < 0.01,
            "q = {q}: Eggleton {fit}, measured {measured}"
        );
    }
}
