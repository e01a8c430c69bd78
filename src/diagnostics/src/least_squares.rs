//! Linear least squares, `min_c ‖A c − y‖₂`, by Householder QR (Golub & Van Loan 2013,
//! *Matrix Computations*, 4th ed., §5.3.3): the one module of the workspace that calls
//! `faer`, whose API changes between minor versions. Every fit of the diagnostics (the
//! straight line of [`crate::line_fit`](fn@crate::line_fit), and through it the power laws, convergence orders,
//! trends and pattern drifts the program reports) solves its normal problem here.

use faer::Mat;
use faer::prelude::SolveLstsq;

/// The coefficients `c` (one per column of `A`) minimising `‖A c − y‖₂`, with `A` given by
/// its `columns` (each `y.len()` long). QR keeps the accuracy the normal equations
/// `AᵀA c = Aᵀy` lose (their condition number is that of `A` squared). A rank-deficient `A`
/// gives non-finite coefficients: callers rule it out (e.g. a line through points that
/// share one abscissa).
///
/// # Panics
/// If there is no column, a column's length differs from `y`'s, or there are fewer rows
/// than columns.
pub fn linear_least_squares(columns: &[&[f64]], y: &[f64]) -> Vec<f64> {
    let (rows, cols) = (y.len(), columns.len());
    assert!(cols > 0, "a least-squares fit needs at least one column");
    assert!(
        columns.iter().all(|c| c.len() == rows),
        "every column of a least-squares fit needs {rows} rows"
    );
    assert!(
        rows >= cols,
        "a least-squares fit of {cols} coefficients needs at least {cols} points, got {rows}"
    );
    let a = Mat::from_fn(rows, cols, |i, j| columns[j][i]);
    let b = Mat::from_fn(rows, 1, |i, _| y[i]);
    let c = a.qr().solve_lstsq(&b);
    (0..cols).map(|j| c[(j, 0)]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_an_exact_quadratic() {
        // y = 2 − 3 x + 0.5 x² exactly: the residual is zero, so the fit is the polynomial
        // to round-off (1e-12 allows the conditioning of the Vandermonde columns, ~1e2).
        let x: Vec<f64> = (0..7).map(|k| k as f64 * 0.5).collect();
        let x2: Vec<f64> = x.iter().map(|v| v * v).collect();
        let ones = vec![1.0; x.len()];
        let y: Vec<f64> = x.iter().map(|v| 2.0 - 3.0 * v + 0.5 * v * v).collect();
        let c = linear_least_squares(&[&ones, &x, &x2], &y);
        for (got, want) in c.iter().zip([2.0, -3.0, 0.5]) {
            assert!((got - want).abs() < 1e-12, "{c:?}");
        }
    }

    #[test]
    fn the_residual_is_orthogonal_to_the_columns() {
        // The least-squares condition Aᵀ(y − A c) = 0, for data off any line.
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [1.0, 0.0, 2.5, 1.0, 4.0];
        let ones = [1.0; 5];
        let c = linear_least_squares(&[&ones, &x], &y);
        let r: Vec<f64> = (0..5).map(|i| y[i] - c[0] - c[1] * x[i]).collect();
        assert!(r.iter().sum::<f64>().abs() < 1e-13);
        assert!(r.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>().abs() < 1e-13);
    }
}
