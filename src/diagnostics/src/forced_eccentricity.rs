//! The tide's forced eccentricity and the disk's free eccentric mode, told apart.
//!
//! A disk in a binary carries an eccentricity vector even when it has no eccentric mode of its
//! own: the tide's m = 1 part forces one that is fixed in the binary frame and so turns at
//! `Ω_orb` in inertial axes. A free eccentric mode, grown at the 3:1 resonance, precesses
//! slowly (at `ω ≪ Ω_orb`) in inertial axes (Lubow 1991, ApJ 381, 259). Their sum
//! beats at the synodic (superhump) period: `|e|` swings by twice the forced part, which
//! hides the exponential growth of the free part while it is small.
//!
//! In the binary frame, `e_b(t) = R(−Ω t) e(t)`, the forced part stands still and the free
//! part turns at `−(Ω − ω)`. The mean of `e_b` over one synodic period `P = 2π/(Ω − ω)`
//! centred on `t` keeps the forced part and, of the free part, only what its growth over the
//! window leaves (a fraction of about `λ/(Ω − ω)` for `e_free ∝ e^{λt}`); with `ω` not yet
//! known, `P = 2π/Ω` leaves a further `ω/(πΩ)` or so. What is left after subtracting the
//! mean, turned back to inertial axes, is the free vector
//!
//! ```text
//! e_free(t) = e(t) − R(Ω t) ⟨e_b⟩_{[t − P/2, t + P/2]}.
//! ```
//!
//! The mean is the trapezoid rule over the samples (which need not be evenly spaced), with the
//! window's ends interpolated linearly; it exists only for samples at least `P/2` from both
//! ends of the record.

/// The forced and free parts of a disk's eccentricity-vector history.
#[derive(Clone, Debug, PartialEq)]
pub struct EccentricitySplit {
    /// The samples at least half an orbit from both ends of the record (indices into the
    /// input).
    pub valid: std::ops::Range<usize>,
    /// The forced vector `⟨e_b⟩` in binary-frame axes, per valid sample.
    pub forced: Vec<[f64; 2]>,
    /// The free vector `e_free` in inertial axes, per valid sample.
    pub free: Vec<[f64; 2]>,
}

/// Splits the eccentricity vectors `vectors` (inertial axes) sampled at increasing `times` into
/// the forced part, fixed in the frame that turns at `orbital_angular_frequency` (angle Ω t,
/// aligned with the inertial axes at t = 0), and the free part (module documentation), with
/// the mean taken over `window` (the synodic period `2π/(Ω − ω)` of the free mode where its
/// precession rate ω is known, `2π/Ω` otherwise). `valid` is empty when the record is shorter
/// than one window.
///
/// # Panics
/// If the slices differ in length.
pub fn split_forced_eccentricity(
    times: &[f64],
    vectors: &[[f64; 2]],
    orbital_angular_frequency: f64,
    window: f64,
) -> EccentricitySplit {
    assert_eq!(times.len(), vectors.len(), "times and vectors must match");
    let omega = orbital_angular_frequency;
    let half = 0.5 * window;
    let binary: Vec<[f64; 2]> = times
        .iter()
        .zip(vectors)
        .map(|(&t, &v)| rotate(v, -omega * t))
        .collect();
    let (Some(&first), Some(&last)) = (times.first(), times.last()) else {
        return EccentricitySplit {
            valid: 0..0,
            forced: Vec::new(),
            free: Vec::new(),
        };
    };
    let start = times.partition_point(|&t| t < first + half);
    let end = times.partition_point(|&t| t <= last - half).max(start);
    let (mut forced, mut free) = (Vec::new(), Vec::new());
    for i in start..end {
        let mean = window_mean(times, &binary, times[i] - half, times[i] + half);
        forced.push(mean);
        let back = rotate(mean, omega * times[i]);
        free.push([vectors[i][0] - back[0], vectors[i][1] - back[1]]);
    }
    EccentricitySplit {
        valid: start..end,
        forced,
        free,
    }
}

/// `v` turned by `angle` (radians, anticlockwise).
fn rotate(v: [f64; 2], angle: f64) -> [f64; 2] {
    let (s, c) = angle.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// The trapezoid-rule mean of the piecewise-linear `values(t)` over `[a, b]`, inside the
/// sampled span.
fn window_mean(times: &[f64], values: &[[f64; 2]], a: f64, b: f64) -> [f64; 2] {
    let at = |t: f64| -> [f64; 2] {
        let k = times.partition_point(|&s| s <= t).clamp(1, times.len() - 1);
        let (t0, t1) = (times[k - 1], times[k]);
        let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        let (v0, v1) = (values[k - 1], values[k]);
        [v0[0] + w * (v1[0] - v0[0]), v0[1] + w * (v1[1] - v0[1])]
    };
    let mut knots = vec![(a, at(a))];
    let inside = times.partition_point(|&s| s <= a)..times.partition_point(|&s| s < b);
    knots.extend(inside.map(|i| (times[i], values[i])));
    knots.push((b, at(b)));
    let mut sum = [0.0; 2];
    for pair in knots.windows(2) {
        let ((t0, v0), (t1, v1)) = (pair[0], pair[1]);
        for c in 0..2 {
            sum[c] += 0.5 * (t1 - t0) * (v0[c] + v1[c]);
        }
    }
    [sum[0] / (b - a), sum[1] / (b - a)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// A forced vector (0.012, −0.004) fixed in the binary frame plus a free mode growing as
    /// `2e-3 e^{t/40}` and precessing at ω = 0.03 in inertial axes, sampled 20 times an orbit
    /// with a jitter of up to a tenth of the spacing (Ω = 1).
    fn planted(free_amplitude: f64) -> (Vec<f64>, Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let spacing = TAU / 20.0;
        let forced = [0.012, -0.004];
        let (mut t, mut e, mut free) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..400 {
            let time = (k as f64 + 0.1 * ((k * 7919) % 10) as f64 / 10.0) * spacing;
            let a = free_amplitude * (time / 40.0).exp();
            let varpi = 0.4 + 0.03 * time;
            let f = [a * varpi.cos(), a * varpi.sin()];
            let g = rotate(forced, time);
            t.push(time);
            e.push([f[0] + g[0], f[1] + g[1]]);
            free.push(f);
        }
        (t, e, free)
    }

    #[test]
    fn the_forced_part_is_removed_and_the_free_mode_kept() {
        // Over one orbit the free mode is recovered to 5 % of its size: the window's mean
        // keeps part of it, a near-full turn (short by ω/Ω of a turn, ~ω/πΩ ≈ 1 % of it) of a
        // vector that grows by λP over the window (~λ/Ω ≈ 2.5 %); measured at most 4 %. Over
        // the synodic period only the growth's part is left: 3 %. The forced vector comes out
        // to the same error (what the mean keeps of the free mode is what the free vector
        // lacks), while |e| itself swings by ±0.013 about the free mode.
        let (t, e, free) = planted(2e-3);
        for (window, tolerance) in [(TAU, 0.05), (TAU / 0.97, 0.03)] {
            let split = split_forced_eccentricity(&t, &e, 1.0, window);
            check(&split, &t, &e, &free, tolerance);
        }
    }

    fn check(
        split: &EccentricitySplit,
        t: &[f64],
        e: &[[f64; 2]],
        free: &[[f64; 2]],
        tolerance: f64,
    ) {
        assert!(split.valid.start >= 10 && split.valid.end <= 390);
        for (k, i) in split.valid.clone().enumerate() {
            let got = split.free[k];
            let want = free[i];
            let size = want[0].hypot(want[1]);
            let miss = (got[0] - want[0]).hypot(got[1] - want[1]);
            assert!(miss < tolerance * size, "t = {}: {got:?} vs {want:?}", t[i]);
            let f = split.forced[k];
            assert!(
                (f[0] - 0.012).hypot(f[1] + 0.004) < tolerance * size,
                "{f:?}"
            );
        }
        // The control: without the split the record is dominated by the forced part.
        let i = split.valid.start;
        assert!(e[i][0].hypot(e[i][1]) > 4.0 * free[i][0].hypot(free[i][1]));
    }

    #[test]
    fn a_disk_with_only_the_forced_part_has_no_free_mode() {
        let (t, e, _) = planted(0.0);
        let split = split_forced_eccentricity(&t, &e, 1.0, TAU);
        let largest = split
            .free
            .iter()
            .map(|v| v[0].hypot(v[1]))
            .fold(0.0, f64::max);
        assert!(largest < 1e-5, "{largest}");
    }

    #[test]
    fn a_record_shorter_than_an_orbit_has_no_valid_samples() {
        let t: Vec<f64> = (0..10).map(|k| k as f64 * 0.5).collect();
        let e = vec![[0.01, 0.0]; 10];
        assert!(split_forced_eccentricity(&t, &e, 1.0, TAU).valid.is_empty());
    }
}
