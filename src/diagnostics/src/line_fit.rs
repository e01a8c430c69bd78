//! The ordinary least-squares straight line `y ≈ a + b x`, and the power law
//! `y ≈ A x^s` as that line in `(ln x, ln y)`: the one fit behind the quasi-steady trend, the
//! pattern drift of a binary disk, the power laws of α against the Mach number and the
//! orders of convergence. Solved by QR in [`crate::least_squares`].

use crate::least_squares::linear_least_squares;

/// A fitted line and its residual.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineFit {
    /// The slope `b` (units of y per unit of x); 0 when every x is the same.
    pub slope: f64,
    /// The intercept `a` at x = 0 (units of y).
    pub intercept: f64,
    /// The rms residual `(Σ (y − a − b x)² / n)^{1/2}` (units of y).
    pub rms: f64,
}

/// The least-squares line through the points `(x_i, y_i)`, fitted about the mean abscissa
/// `x̄` (the columns `1` and `x − x̄`), so that large offsets cost no accuracy. Points that
/// share one abscissa give slope 0 and the mean of y.
///
/// # Panics
/// If the slices differ in length or are empty.
pub fn line_fit(x: &[f64], y: &[f64]) -> LineFit {
    assert!(
        x.len() == y.len() && !x.is_empty(),
        "a fit needs matching, non-empty data"
    );
    let n = x.len() as f64;
    let mx = x.iter().sum::<f64>() / n;
    let centred: Vec<f64> = x.iter().map(|a| a - mx).collect();
    let [mean_y, slope] = if centred.iter().all(|&d| d == 0.0) {
        [y.iter().sum::<f64>() / n, 0.0]
    } else {
        let ones = vec![1.0; x.len()];
        let c = linear_least_squares(&[&ones, &centred], y);
        [c[0], c[1]]
    };
    let rms = (centred
        .iter()
        .zip(y)
        .map(|(d, b)| (b - mean_y - slope * d).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    LineFit {
        slope,
        intercept: mean_y - slope * mx,
        rms,
    }
}

/// The standard error of a fitted slope from its residuals,
/// `σ_b = [n rms² / ((n − 2) Σ (x − x̄)²)]^{1/2}` (units of y per unit of x): `NaN` with fewer
/// than three points or when they share one abscissa.
pub fn slope_standard_error(x: &[f64], fit: &LineFit) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|t| (t - mean) * (t - mean)).sum();
    if x.len() < 3 || sxx == 0.0 {
        return f64::NAN;
    }
    (fit.rms * fit.rms * n / ((n - 2.0) * sxx)).sqrt()
}

/// A least-squares power law `y = prefactor · x^slope`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLaw {
    /// `d ln y / d ln x`.
    pub slope: f64,
    /// y at x = 1 (units of y).
    pub prefactor: f64,
    /// The points fitted (those with x and y positive and finite).
    pub points: usize,
}

/// Fits `ln y = ln A + s ln x` by least squares ([`line_fit`]) over the pairs with `x` and
/// `y` positive and finite; `None` with fewer than two such points or when they share one
/// `x`.
///
/// # Panics
/// If the slices differ in length.
pub fn power_law_fit(x: &[f64], y: &[f64]) -> Option<PowerLaw> {
    assert_eq!(x.len(), y.len(), "a power-law fit needs matching data");
    let (lx, ly): (Vec<f64>, Vec<f64>) = x
        .iter()
        .zip(y)
        .filter(|&(&a, &b)| a.is_finite() && a > 0.0 && b.is_finite() && b > 0.0)
        .map(|(a, b)| (a.ln(), b.ln()))
        .unzip();
    if lx.len() < 2 || lx.iter().all(|&v| v == lx[0]) {
        return None;
    }
    let fit = line_fit(&lx, &ly);
    Some(PowerLaw {
        slope: fit.slope,
        prefactor: fit.intercept.exp(),
        points: lx.len(),
    })
}

/// The slope `d ln y / d ln x` of the least-squares line through `(ln x, ln y)` over all
/// the points: `NaN` if any is not positive and finite (the order of convergence of errors
/// `y` at resolutions `x` is minus this).
///
/// # Panics
/// If the slices differ in length or are empty.
pub fn log_log_slope(x: &[f64], y: &[f64]) -> f64 {
    let positive = |v: &f64| v.is_finite() && *v > 0.0;
    if !(x.iter().all(positive) && y.iter().all(positive)) {
        return f64::NAN;
    }
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    line_fit(&lx, &ly).slope
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_a_line() {
        // Exact data: the fit is the line to round-off (1e-14 on O(1) values).
        let x = [0.0, 1.0, 2.0, 3.0];
        let y: Vec<f64> = x.iter().map(|t| 0.5 - 0.25 * t).collect();
        let fit = line_fit(&x, &y);
        assert!((fit.slope + 0.25).abs() < 1e-14 && fit.rms < 1e-14);
        assert!((fit.intercept - 0.5).abs() < 1e-14);
        let flat = line_fit(&[1.0, 1.0], &[2.0, 4.0]);
        assert_eq!((flat.slope, flat.intercept, flat.rms), (0.0, 3.0, 1.0));
    }

    #[test]
    fn a_large_offset_costs_no_accuracy() {
        // Times near 1e6 with a slope of 1e-3: the centred columns keep the slope to 1e-9
        // relative (uncentred normal equations would lose ~12 digits here).
        let x: Vec<f64> = (0..50).map(|k| 1e6 + k as f64 * 0.1).collect();
        let y: Vec<f64> = x.iter().map(|t| 3.0 + 1e-3 * (t - 1e6)).collect();
        let fit = line_fit(&x, &y);
        assert!((fit.slope / 1e-3 - 1.0).abs() < 1e-9, "{}", fit.slope);
    }

    #[test]
    fn power_law_fit_recovers_an_exact_law() {
        // α = 2.7 M^-3 exactly (the Hennebelle et al. 2016 scaling): slope and prefactor to
        // round-off of the logarithms (1e-12).
        let m = [2.0, 5.0, 10.0, 20.0, 50.0, 100.0];
        let alpha: Vec<f64> = m.iter().map(|&x| 2.7 * f64::powf(x, -3.0)).collect();
        let law = power_law_fit(&m, &alpha).expect("six positive points");
        assert!((law.slope + 3.0).abs() < 1e-12, "slope {}", law.slope);
        assert!((law.prefactor / 2.7 - 1.0).abs() < 1e-12);
        assert_eq!(law.points, 6);
        assert!((log_log_slope(&m, &alpha) + 3.0).abs() < 1e-12);
    }

    #[test]
    fn power_law_fit_skips_non_positive_values() {
        let law = power_law_fit(&[1.0, 2.0, 3.0, 4.0], &[0.5, -1.0, f64::NAN, 0.5 * 16.0])
            .expect("two usable points");
        assert_eq!(law.points, 2);
        assert!((law.slope - 2.0).abs() < 1e-12);
        assert!(power_law_fit(&[1.0, 2.0], &[1.0, 0.0]).is_none());
        assert!(power_law_fit(&[3.0, 3.0], &[1.0, 2.0]).is_none());
        assert!(log_log_slope(&[1.0, 2.0], &[1.0, 0.0]).is_nan());
    }
}
