//! Gauss–Legendre quadrature on a finite interval.
//!
//! An n-point rule integrates polynomials of degree ≤ 2n − 1 exactly, and smooth
//! (analytic) integrands with an error that falls exponentially with n. The nodes are
//! the roots of the Legendre polynomial P_n, found by Newton's method from the
//! Tricomi-type starting guess `cos(π (i − 1/4)/(n + 1/2))` (Abramowitz & Stegun
//! 22.16.6; Press et al., Numerical Recipes §4.6); the weights are
//! `w_i = 2 / ((1 − x_i²) P_n'(x_i)²)` (A&S 25.4.29).

/// An n-point Gauss–Legendre rule on [−1, 1], nodes in increasing order.
#[derive(Clone, Debug, PartialEq)]
pub struct GaussLegendre {
    nodes: Vec<f64>,
    weights: Vec<f64>,
}

impl GaussLegendre {
    /// The n-point rule. Nodes and weights are accurate to a few ulps for n up to
    /// several thousand; the cost of building the rule is O(n²).
    ///
    /// # Panics
    /// If `n == 0`.
    pub fn new(n: usize) -> Self {
        assert!(n > 0, "a Gauss–Legendre rule needs at least one node");
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        let nf = n as f64;
        // Roots come in ± pairs; find the positive ones (and zero for odd n).
        for i in 0..n.div_ceil(2) {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre_with_derivative(n, x);
                let step = p / dp;
                x -= step;
                if step.abs() <= 4.0 * f64::EPSILON {
                    break;
                }
            }
            let (_, derivative) = legendre_with_derivative(n, x);
            let w = 2.0 / ((1.0 - x * x) * derivative * derivative);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        Self { nodes, weights }
    }

    /// Nodes on [−1, 1], increasing.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// Weights matching [`GaussLegendre::nodes`]; they sum to 2.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// `∫_a^b f(x) dx` by the rule mapped to [a, b]; the terms are summed in node order.
    pub fn integrate(&self, a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let sum: f64 = self
            .nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(mid + half * x))
            .sum();
        half * sum
    }
}

/// `(P_n(x), P_n'(x))` by the three-term recurrence
/// `k P_k = (2k − 1) x P_{k−1} − (k − 1) P_{k−2}` and
/// `P_n' = n (x P_n − P_{n−1}) / (x² − 1)`.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let mut p_prev = 1.0;
    let mut p = x;
    for k in 2..=n {
        let kf = k as f64;
        let next = ((2.0 * kf - 1.0) * x * p - (kf - 1.0) * p_prev) / kf;
        p_prev = p;
        p = next;
    }
    if n == 1 {
        return (x, 1.0);
    }
    let nf = n as f64;
    (p, nf * (x * p - p_prev) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_point_rule_is_the_textbook_one() {
        let rule = GaussLegendre::new(3);
        let r = (0.6_f64).sqrt();
        let expected_nodes = [-r, 0.0, r];
        let expected_weights = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        for i in 0..3 {
            assert!((rule.nodes()[i] - expected_nodes[i]).abs() < 1e-15);
            assert!((rule.weights()[i] - expected_weights[i]).abs() < 1e-15);
        }
    }

    #[test]
    fn one_point_rule_is_the_midpoint_rule() {
        let rule = GaussLegendre::new(1);
        assert_eq!(rule.nodes(), &[0.0]);
        assert_eq!(rule.weights(), &[2.0]);
    }

    #[test]
    fn integrates_polynomials_of_degree_2n_minus_1_exactly() {
        for n in [2, 5, 16, 64, 200] {
            let rule = GaussLegendre::new(n);
            let weight_sum: f64 = rule.weights().iter().sum();
            assert!((weight_sum - 2.0).abs() < 1e-13, "n = {n}");
            // ∫_0^2 x^(2n-1) dx = 2^(2n) / (2n), compared relatively.
            let degree = (2 * n - 1) as i32;
            let exact = 2.0_f64.powi(degree + 1) / f64::from(degree + 1);
            let value = rule.integrate(0.0, 2.0, |x| x.powi(degree));
            assert!(((value - exact) / exact).abs() < 1e-12, "n = {n}");
        }
    }

    #[test]
    fn converges_exponentially_for_a_gaussian() {
        // ∫_{-8}^{8} e^{-u²} du = √π erf(8) = √π to 1e-29.
        let rule = GaussLegendre::new(64);
        let value = rule.integrate(-8.0, 8.0, |u| (-u * u).exp());
        assert!((value / std::f64::consts::PI.sqrt() - 1.0).abs() < 1e-14);
    }
}
