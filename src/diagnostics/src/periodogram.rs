//! The amplitude spectrum of an evenly sampled series, and its strongest line in a band: the
//! periodogram of a superhump light curve.
//!
//! The series `y_k` (`k = 0 … n−1`, spacing `Δt`, record `T = n Δt`) has its mean removed and
//! is tapered by the Hann window `w_k = sin²(π (k + ½) / n)`, which lowers the sidelobes of a
//! strong line (the orbital signal) from −13 dB to −31 dB, so that a weak neighbour is not
//! buried in them (Harris 1978, Proc. IEEE 66, 51, §IV). It is then padded with zeros to
//! `M ≥ p n` samples (`p` the padding factor), which samples the same spectrum `p` times more
//! finely without changing its resolution, and transformed ([realfft]):
//!
//! ```text
//! X_j = Σ_k w_k (y_k − ȳ) e^{−2πi jk/M},   f_j = j / (M Δt),   A_j = 2 |X_j| / Σ_k w_k
//! ```
//!
//! so a sinusoid `A cos(2π f t + φ)` at a bin frequency, far from other lines, reads `A_j = A`.
//! A line's frequency is refined between bins by the parabola through `ln A` at the highest
//! bin and its two neighbours (the Hann main lobe is nearly Gaussian, so the parabola in
//! `ln A` is nearly exact: better than 1 % of a bin with `p ≥ 4`). Where a neighbour is below
//! a tenth of the peak (a narrow sidelobe next to a null, where `ln A` plunges) the parabola
//! is taken through `A` itself, which cannot overshoot the highest bin by more than 1/8.
//!
//! Two lines closer than about `2/T` (the Hann main lobe's half width) are not separated, and
//! the frequency of a line is quoted with the Rayleigh resolution `1/T` as its uncertainty. A
//! peak is a line's main lobe, rather than a sidelobe leaked from a stronger line nearby, when
//! the amplitude half a resolution either side stays above half its own: the Hann main lobe
//! keeps 0.85 there, while a sidelobe, `1/T` wide between its nulls, falls to nothing.

use std::ops::RangeInclusive;

use realfft::RealFftPlanner;

/// The amplitude spectrum `A(f)` of an evenly sampled series.
#[derive(Clone, Debug, PartialEq)]
pub struct AmplitudeSpectrum {
    /// Bin spacing `1 / (M Δt)` (cycles per unit time).
    frequency_step: f64,
    /// `A_j` at `f_j = j · frequency_step`, `j = 0 … M/2` (units of the series).
    amplitude: Vec<f64>,
    /// The record length `T = n Δt`.
    record: f64,
}

/// The strongest line of a spectrum in a band.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralPeak {
    /// Its frequency, refined between bins (cycles per unit time).
    pub frequency: f64,
    /// Its semi-amplitude (units of the series).
    pub amplitude: f64,
    /// The Rayleigh resolution `1/T`: the frequency's uncertainty.
    pub resolution: f64,
    /// The peak amplitude over the median amplitude of the band's bins: how far the line
    /// stands above the band's noise.
    pub contrast: f64,
    /// Whether the peak has the width of a line's main lobe (above half its amplitude half a
    /// resolution either side), not that of a sidelobe.
    pub main_lobe: bool,
}

impl AmplitudeSpectrum {
    /// The spectrum of `values` sampled every `dt`, zero-padded `padding` times.
    ///
    /// # Panics
    /// If `dt` is not positive and finite, `padding` is 0, or there are fewer than 4 values.
    pub fn of_even_series(dt: f64, values: &[f64], padding: usize) -> Self {
        assert!(
            dt.is_finite() && dt > 0.0,
            "the sampling interval must be positive"
        );
        assert!(padding >= 1, "the padding factor must be at least 1");
        let n = values.len();
        assert!(n >= 4, "a spectrum needs at least 4 samples");
        let m = (padding * n).next_multiple_of(2);
        let mean = values.iter().sum::<f64>() / n as f64;
        let window = |k: usize| {
            (std::f64::consts::PI * (k as f64 + 0.5) / n as f64)
                .sin()
                .powi(2)
        };
        let mut input = vec![0.0; m];
        let mut weight = 0.0;
        for (k, (x, &y)) in input.iter_mut().zip(values).enumerate() {
            let w = window(k);
            *x = w * (y - mean);
            weight += w;
        }
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(m);
        let mut output = fft.make_output_vec();
        fft.process(&mut input, &mut output)
            .expect("the buffers come from the plan");
        Self {
            frequency_step: 1.0 / (m as f64 * dt),
            amplitude: output.iter().map(|x| 2.0 * x.norm() / weight).collect(),
            record: n as f64 * dt,
        }
    }

    /// The bin frequencies `f_j` (cycles per unit time).
    pub fn frequencies(&self) -> Vec<f64> {
        (0..self.amplitude.len())
            .map(|j| j as f64 * self.frequency_step)
            .collect()
    }

    /// The amplitudes `A_j` (units of the series).
    pub fn amplitudes(&self) -> &[f64] {
        &self.amplitude
    }

    /// The Rayleigh resolution `1/T` (cycles per unit time).
    pub fn resolution(&self) -> f64 {
        1.0 / self.record
    }

    /// The highest local maximum of `A` with its bin in `band` (cycles per unit time), refined
    /// between bins; `None` if the band holds no bin that rises above both its neighbours.
    pub fn peak(&self, band: RangeInclusive<f64>) -> Option<SpectralPeak> {
        let a = &self.amplitude;
        let bins: Vec<usize> = (1..a.len().saturating_sub(1))
            .filter(|&j| band.contains(&(j as f64 * self.frequency_step)))
            .collect();
        let j = bins
            .iter()
            .copied()
            .filter(|&j| a[j] > a[j - 1] && a[j] > a[j + 1])
            .max_by(|&i, &k| a[i].total_cmp(&a[k]))?;
        let smooth = a[j - 1].min(a[j + 1]) >= 0.1 * a[j];
        let at = |k: usize| if smooth { a[k].ln() } else { a[k] };
        let (lo, mid, hi) = (at(j - 1), at(j), at(j + 1));
        // The highest bin is a strict local maximum, so the curvature is negative.
        let shift = 0.5 * (lo - hi) / (lo - 2.0 * mid + hi);
        let vertex = mid - 0.25 * (lo - hi) * shift;
        let mut in_band: Vec<f64> = bins.iter().map(|&k| a[k]).collect();
        in_band.sort_by(f64::total_cmp);
        let median = in_band[in_band.len() / 2];
        let amplitude = if smooth { vertex.exp() } else { vertex };
        let centre = j as f64 + shift;
        let half_width = 0.5 * self.resolution() / self.frequency_step;
        let main_lobe = [centre - half_width, centre + half_width]
            .into_iter()
            .all(|x| self.interpolate(x).is_some_and(|v| v > 0.5 * amplitude));
        Some(SpectralPeak {
            frequency: centre * self.frequency_step,
            amplitude,
            resolution: self.resolution(),
            contrast: amplitude / median,
            main_lobe,
        })
    }

    /// `A` at the fractional bin `x`, linear between bins; `None` off the spectrum.
    fn interpolate(&self, x: f64) -> Option<f64> {
        let a = &self.amplitude;
        if !(x >= 0.0 && x <= (a.len() - 1) as f64) {
            return None;
        }
        let k = (x as usize).min(a.len() - 2);
        let w = x - k as f64;
        Some(a[k] + w * (a[k + 1] - a[k]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    /// `A cos(2π f t + φ)` summed over `lines`, sampled `n` times every `dt`.
    fn series(lines: &[(f64, f64, f64)], n: usize, dt: f64) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                lines
                    .iter()
                    .map(|&(a, f, p)| a * (TAU * f * t + p).cos())
                    .sum::<f64>()
            })
            .collect()
    }

    #[test]
    fn a_line_between_bins_is_found_to_a_small_part_of_a_bin() {
        // A sinusoid at 0.137 cycles per unit time, between bins, on an offset: the refined
        // frequency is within 1 % of a padded bin (here 1/(8·1000·0.5) = 2.5e-4) and the
        // amplitude within 1 %. Without the refinement the error can be half a bin.
        let (dt, n) = (0.5, 1000);
        let y: Vec<f64> = series(&[(0.3, 0.137, 0.4)], n, dt)
            .iter()
            .map(|v| v + 2.0)
            .collect();
        let s = AmplitudeSpectrum::of_even_series(dt, &y, 8);
        let p = s.peak(0.05..=0.5).expect("a line");
        let bin = 1.0 / (8.0 * n as f64 * dt);
        assert!((p.frequency - 0.137).abs() < 0.01 * bin, "{}", p.frequency);
        assert!((p.amplitude / 0.3 - 1.0).abs() < 0.01, "{}", p.amplitude);
        assert!((p.resolution - 1.0 / 500.0).abs() < 1e-15);
        assert!(p.contrast > 100.0 && p.main_lobe, "{p:?}");
    }

    #[test]
    fn a_weak_line_is_separated_from_a_strong_neighbour() {
        // A strong line at f = 1 and one 20 times weaker at 0.94 (6/T apart, T = 100): the Hann
        // taper keeps the strong line's sidelobes below the weak one, which is found within
        // a tenth of the resolution.
        let (dt, n) = (0.05, 2000);
        let y = series(&[(1.0, 1.0, 0.0), (0.05, 0.94, 1.0)], n, dt);
        let s = AmplitudeSpectrum::of_even_series(dt, &y, 4);
        let p = s.peak(0.8..=0.98).expect("the weak line");
        assert!(
            (p.frequency - 0.94).abs() < 0.1 * p.resolution,
            "{}",
            p.frequency
        );
        assert!((p.amplitude / 0.05 - 1.0).abs() < 0.05, "{}", p.amplitude);
        assert!(p.main_lobe);
        // Between the lines, the first sidelobe of the strong one (2.5/T from it) is a peak
        // but not a main lobe.
        let leak = s.peak(0.97..=0.98).expect("a sidelobe");
        assert!(!leak.main_lobe, "{leak:?}");
    }
}
