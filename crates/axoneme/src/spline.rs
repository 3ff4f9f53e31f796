//! Natural cubic spline through values at the beam nodes: the dynein amplitude `p^(m)(s)` of
//! eq. 12 ("a cubic spline interpolant defined at the same nodal positions as used for the
//! microtubule beam").

/// Natural cubic spline on equally or unequally spaced knots.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    knots: Vec<f64>,
    values: Vec<f64>,
    second: Vec<f64>,
}

impl CubicSpline {
    /// Spline through `(knots[i], values[i])`; knots strictly increasing, at least 2.
    /// Returns `None` for fewer than two knots, unequal lengths or non-increasing knots.
    pub fn natural(knots: &[f64], values: &[f64]) -> Option<Self> {
        let n = knots.len();
        if n < 2
            || values.len() != n
            || knots
                .windows(2)
                .any(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return None;
        }
        // Tridiagonal system for the second derivatives (natural: zero at both ends).
        let mut second = vec![0.0; n];
        if n > 2 {
            let m = n - 2;
            let mut diag = vec![0.0; m];
            let mut upper = vec![0.0; m];
            let mut rhs = vec![0.0; m];
            for k in 0..m {
                let i = k + 1;
                let h0 = knots[i] - knots[i - 1];
                let h1 = knots[i + 1] - knots[i];
                diag[k] = 2.0 * (h0 + h1);
                upper[k] = h1;
                rhs[k] =
                    6.0 * ((values[i + 1] - values[i]) / h1 - (values[i] - values[i - 1]) / h0);
            }
            // Thomas algorithm (lower = h0 of the next row = upper of this row).
            for k in 1..m {
                let w = upper[k - 1] / diag[k - 1];
                diag[k] -= w * upper[k - 1];
                rhs[k] -= w * rhs[k - 1];
            }
            let mut sol = vec![0.0; m];
            sol[m - 1] = rhs[m - 1] / diag[m - 1];
            for k in (0..m - 1).rev() {
                sol[k] = (rhs[k] - upper[k] * sol[k + 1]) / diag[k];
            }
            second[1..n - 1].copy_from_slice(&sol);
        }
        Some(CubicSpline {
            knots: knots.to_vec(),
            values: values.to_vec(),
            second,
        })
    }

    /// Value at `s` (clamped to the knot range).
    pub fn eval(&self, s: f64) -> f64 {
        let n = self.knots.len();
        let s = s.clamp(self.knots[0], self.knots[n - 1]);
        let i = match self.knots.partition_point(|k| *k <= s) {
            0 => 0,
            p => (p - 1).min(n - 2),
        };
        let h = self.knots[i + 1] - self.knots[i];
        let a = (self.knots[i + 1] - s) / h;
        let b = (s - self.knots[i]) / h;
        a * self.values[i]
            + b * self.values[i + 1]
            + ((a * a * a - a) * self.second[i] + (b * b * b - b) * self.second[i + 1]) * h * h
                / 6.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_linear_and_interpolates_cubic_closely() {
        let k: Vec<f64> = (0..=10).map(|i| i as f64 * 0.7).collect();
        let lin: Vec<f64> = k.iter().map(|x| 2.0 * x - 1.0).collect();
        let s = CubicSpline::natural(&k, &lin).unwrap();
        assert!((s.eval(3.33) - (2.0 * 3.33 - 1.0)).abs() < 1e-12);
        let sin: Vec<f64> = k.iter().map(|x| x.sin()).collect();
        let s = CubicSpline::natural(&k, &sin).unwrap();
        for (x, y) in k.iter().zip(&sin) {
            assert!((s.eval(*x) - y).abs() < 1e-12);
        }
        assert!((s.eval(3.5) - 3.5f64.sin()).abs() < 5e-3);
        assert!(CubicSpline::natural(&[0.0], &[1.0]).is_none());
        assert!(CubicSpline::natural(&[0.0, 0.0], &[1.0, 2.0]).is_none());
    }
}
