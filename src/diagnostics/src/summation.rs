//! Compensated (Neumaier) summation.
//!
//! Kahan–Babuška summation as improved by Neumaier (1974, ZAMM 54, 39): a running
//! sum `s` and a correction `c` that collects the low-order bits each addition
//! rounds away, including when the new term is larger than the sum. The result is
//! accurate to about one rounding of the exact sum, `|error| ≲ ε |Σ x| + O(n ε²) Σ |x|`,
//! independent of the number of terms to first order, where plain summation errs by
//! up to `n ε Σ |x|`.
//!
//! Terms are always added in the order given, so the same input gives the same bits
//! on every run and every thread count.

/// A running compensated sum. Add terms with [`NeumaierSum::add`], read the result
/// with [`NeumaierSum::total`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NeumaierSum {
    sum: f64,
    compensation: f64,
}

impl NeumaierSum {
    /// An empty sum (total 0).
    pub const fn new() -> Self {
        Self {
            sum: 0.0,
            compensation: 0.0,
        }
    }

    /// Adds one term.
    pub fn add(&mut self, term: f64) {
        let t = self.sum + term;
        if self.sum.abs() >= term.abs() {
            self.compensation += (self.sum - t) + term;
        } else {
            self.compensation += (term - t) + self.sum;
        }
        self.sum = t;
    }

    /// The compensated total of the terms added so far.
    pub fn total(&self) -> f64 {
        self.sum + self.compensation
    }
}

/// Compensated sum of `terms`, added in iteration order.
pub fn compensated_sum(terms: impl IntoIterator<Item = f64>) -> f64 {
    let mut acc = NeumaierSum::new();
    for term in terms {
        acc.add(term);
    }
    acc.total()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_terms_lost_by_plain_summation() {
        // 1 + 1e100 + 1 - 1e100 = 2 exactly; plain summation gives 0.
        let terms = [1.0, 1e100, 1.0, -1e100];
        assert_eq!(terms.iter().sum::<f64>(), 0.0);
        assert_eq!(compensated_sum(terms), 2.0);
    }

    #[test]
    fn sums_many_small_terms_to_round_off() {
        // Σ 0.1 over 10^6 terms: plain summation drifts by ~1e-6 relative.
        let n = 1_000_000;
        let total = compensated_sum(std::iter::repeat_n(0.1, n));
        assert_eq!(total, 100_000.0);
    }

    #[test]
    fn empty_sum_is_zero() {
        assert_eq!(compensated_sum(std::iter::empty()), 0.0);
        assert_eq!(NeumaierSum::default().total(), 0.0);
    }
}
