//! The superhump period excess `ε = P_sh / P_orb − 1`, from a light curve and from the
//! disk's apsidal precession.
//!
//! An eccentric disk whose apse turns prograde at `ω` (inertial) meets the secondary at the
//! synodic frequency `Ω_orb − ω`, so the tidal stress, and the dissipation it drives, repeat
//! at the superhump period `P_sh = 2π / (Ω_orb − ω)`, a little longer than the orbit
//! (Whitehurst 1988, MNRAS 232, 35; Hirose & Osaki 1990, PASJ 42, 135):
//!
//! ```text
//! ε = (P_sh − P_orb) / P_orb = ω / (Ω_orb − ω),     σ_ε = Ω_orb σ_ω / (Ω_orb − ω)²
//! ```
//!
//! From the light curve, the strongest line of its spectrum ([`crate::periodogram`]) with
//! `f_orb / (1 + ε_max) ≤ f ≤ f_orb − 1/T` is the superhump, and
//!
//! ```text
//! ε = f_orb / f_sh − 1,     σ_ε = f_orb σ_f / f_sh²,   σ_f = 1/T (the Rayleigh resolution)
//! ```
//!
//! The band stops short of `f_orb` by one resolution `1/T`, so that an orbital line cannot pass
//! for the superhump: its peak lies within a fraction of a bin of `f_orb`, outside the band,
//! and its Hann main lobe falls without a local maximum to its first null at `2/T` (halved at
//! `1/T`); its sidelobes, beyond `2/T`, fail the main-lobe test below. A superhump is found
//! only in a record `T > (1 + ε) / (ε f_orb)`, about 18 orbits at `ε = 0.06` and 34 at
//! `ε = 0.03`. Where an orbital line is present within `2/T` of the superhump, their main lobes
//! overlap and pull the superhump's frequency by a fraction of `1/T`, its quoted error. A line
//! is detected when it
//! stands [`DETECTION_CONTRAST`] times above the band's median amplitude (for noise alone the
//! amplitudes are Rayleigh-distributed, and a bin reaches that level with probability
//! `exp(−(5 · 1.18)² / 2) ≈ 3e-8`) and is a main lobe, not a sidelobe of the orbital line. The two measurements agree within their errors when the
//! modulation is the precessing disk's.

use crate::periodogram::{AmplitudeSpectrum, SpectralPeak};

/// The largest period excess searched for in a light curve: above the dynamical `ε` at the
/// 3:1 resonance for every mass ratio that superhumps (0.095 at q = 0.3).
pub const MAX_PERIOD_EXCESS: f64 = 0.25;

/// How many times the band's median amplitude a line must stand to count as a superhump.
pub const DETECTION_CONTRAST: f64 = 5.0;

/// A period excess and its uncertainty.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodExcess {
    /// `ε = P_sh / P_orb − 1`.
    pub epsilon: f64,
    /// Its standard error (from the precession fit) or resolution (from the periodogram).
    pub error: f64,
    /// `P_sh` (units of time).
    pub superhump_period: f64,
}

/// The superhump line of a light curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightCurveSuperhump {
    /// The line (frequency in cycles per unit time).
    pub peak: SpectralPeak,
    /// The period excess it gives.
    pub excess: PeriodExcess,
    /// Whether the line is a main lobe standing [`DETECTION_CONTRAST`] times above the
    /// band's median.
    pub detected: bool,
}

/// The superhump of a light curve's spectrum against the orbital frequency `orbital_frequency`
/// (cycles per unit time, `1/P_orb`): its strongest line with
/// `f_orb / (1 + MAX_PERIOD_EXCESS) ≤ f ≤ f_orb − 1/T`, or `None` if that band holds no peak
/// (as when the record is too short to separate a superhump from the orbit).
pub fn light_curve_superhump(
    spectrum: &AmplitudeSpectrum,
    orbital_frequency: f64,
) -> Option<LightCurveSuperhump> {
    let band =
        orbital_frequency / (1.0 + MAX_PERIOD_EXCESS)..=orbital_frequency - spectrum.resolution();
    let peak = spectrum.peak(band)?;
    let f_sh = peak.frequency;
    Some(LightCurveSuperhump {
        peak,
        excess: PeriodExcess {
            epsilon: orbital_frequency / f_sh - 1.0,
            error: orbital_frequency * peak.resolution / (f_sh * f_sh),
            superhump_period: 1.0 / f_sh,
        },
        detected: peak.main_lobe && peak.contrast >= DETECTION_CONTRAST,
    })
}

/// The period excess of a disk precessing at `rate ± rate_error` (radians per unit time,
/// inertial, prograde > 0) in a binary of angular frequency `orbital_angular_frequency`.
///
/// # Panics
/// If the disk precesses as fast as the binary turns (`rate ≥ Ω_orb`).
pub fn precession_period_excess(
    rate: f64,
    rate_error: f64,
    orbital_angular_frequency: f64,
) -> PeriodExcess {
    let synodic = orbital_angular_frequency - rate;
    assert!(
        synodic > 0.0,
        "a disk precessing at {rate} is not slower than the binary ({orbital_angular_frequency})"
    );
    PeriodExcess {
        epsilon: rate / synodic,
        error: orbital_angular_frequency * rate_error / (synodic * synodic),
        superhump_period: std::f64::consts::TAU / synodic,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_noise::deterministic_noise;
    use std::f64::consts::TAU;

    /// A light curve sampled 20 times per orbit (Ω_orb = 1) for `orbits` orbits: a 3 %
    /// modulation at the synodic frequency of a disk precessing at `omega`, its first
    /// harmonic, a modulation at the orbital frequency of `orbital` (relative), and 2 % noise.
    fn light_curve(omega: f64, orbital: f64, orbits: usize) -> (f64, Vec<f64>) {
        let dt = TAU / 20.0;
        let n = 20 * orbits;
        let e = deterministic_noise(n, 0x2545_f491_4f6c_dd1d);
        let l = (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                let s = (1.0 - omega) * t;
                1.0 + 0.03 * (s + 0.3).cos()
                    + 0.01 * (2.0 * s).cos()
                    + orbital * t.cos()
                    + 0.02 * e[k]
            })
            .collect();
        (dt, l)
    }

    #[test]
    fn the_dynamical_excess_at_the_resonance_is_the_tabulated_one() {
        // q = 3/17: ω/Ω_orb = 0.058101 at r₃₁ (Hirose & Osaki's pressure-free precession)
        // gives ε = 0.06168.
        let e = precession_period_excess(0.058101, 0.0, 1.0);
        assert!((e.epsilon - 0.06168).abs() < 1e-5, "{}", e.epsilon);
        assert!((e.superhump_period / TAU - 1.06168).abs() < 1e-5);
    }

    #[test]
    fn a_planted_superhump_is_recovered_beside_an_orbital_line() {
        // ω = 0.058101 (ε = 0.06168), 100 orbits, and an orbital modulation twice the
        // superhump's: the light curve's ε matches the precession's to a tenth of its
        // resolution (σ_ε = 0.0113), and the line is detected. The control, the same light
        // curve from a disk that does not precess (all its modulation at f_orb), shows no
        // superhump: its strongest line in the band is noise, below the detection contrast.
        let omega = 0.058101;
        let from_precession = precession_period_excess(omega, 0.0, 1.0);
        let (dt, l) = light_curve(omega, 0.06, 100);
        let spectrum = AmplitudeSpectrum::of_even_series(dt, &l, 8);
        let sh = light_curve_superhump(&spectrum, 1.0 / TAU).expect("a superhump");
        let (e, de) = (sh.excess.epsilon, sh.excess.error);
        assert!((de - 0.0113).abs() < 5e-4, "{de}");
        assert!((e - from_precession.epsilon).abs() < 0.1 * de, "{e} ± {de}");
        assert!(sh.detected, "{}", sh.peak.contrast);
        assert!((sh.peak.amplitude / 0.03 - 1.0).abs() < 0.05);

        let (dt, l) = light_curve(0.0, 0.06, 100);
        let spectrum = AmplitudeSpectrum::of_even_series(dt, &l, 8);
        let still = light_curve_superhump(&spectrum, 1.0 / TAU);
        assert!(still.is_none_or(|s| !s.detected), "{still:?}");
    }

    #[test]
    fn a_short_record_does_not_resolve_the_superhump() {
        // 12 orbits at ε = 0.062: f_orb − f_sh = 0.0093 < 1/T = 0.0133, so the line falls
        // outside the band and no superhump is detected; 30 orbits (1/T = 0.0053) detect it
        // (contrast 13). Between, at 20–24 orbits, the line is in the band but the band is only
        // 4–5 resolutions wide and the line's own lobe raises its median: contrast 3–4.4, not
        // detected.
        let (dt, l) = light_curve(0.058101, 0.0, 12);
        let spectrum = AmplitudeSpectrum::of_even_series(dt, &l, 8);
        let sh = light_curve_superhump(&spectrum, 1.0 / TAU);
        assert!(sh.is_none_or(|s| !s.detected), "{sh:?}");
        let (dt, l) = light_curve(0.058101, 0.0, 30);
        let spectrum = AmplitudeSpectrum::of_even_series(dt, &l, 8);
        assert!(light_curve_superhump(&spectrum, 1.0 / TAU).is_some_and(|s| s.detected));
    }

    #[test]
    fn the_skirt_of_an_orbital_line_is_no_superhump() {
        // The band's edge at f_orb − 1/T lies on the main lobe of a strong orbital line
        // (0.1, over 2 % noise and no superhump) for records of 10 to 60 orbits: no line is
        // detected there. The control: the band taken to f_orb itself finds the orbital line.
        for orbits in [10, 15, 20, 30, 45, 60] {
            let dt = TAU / 20.0;
            let n = 20 * orbits;
            let e = deterministic_noise(n, 0x9e37_79b9_7f4a_7c15);
            let l: Vec<f64> = (0..n)
                .map(|k| 1.0 + 0.1 * (k as f64 * dt).cos() + 0.02 * e[k])
                .collect();
            let spectrum = AmplitudeSpectrum::of_even_series(dt, &l, 8);
            let sh = light_curve_superhump(&spectrum, 1.0 / TAU);
            assert!(sh.is_none_or(|s| !s.detected), "{orbits} orbits: {sh:?}");
            let whole = spectrum
                .peak(1.0 / TAU / 1.25..=1.0 / TAU)
                .expect("the orbital line");
            assert!((whole.frequency * TAU - 1.0).abs() < 0.1 / orbits as f64);
        }
    }
}
