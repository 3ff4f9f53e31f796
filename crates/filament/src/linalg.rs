//! Dense LU factorisation with partial pivoting for the Newton systems.
//!
//! In angle coordinates the Newton Jacobian of an N_s-segment filament is a dense
//! N_s x N_s matrix (every node position depends on all angles below it); with the packaging
//! default N_s = 20 a hand-written LU (2.7 kflop) beats pulling in a linear-algebra crate.

/// A square matrix stored row-major, factorised in place.
#[derive(Debug, Clone)]
pub(crate) struct DenseMatrix {
    n: usize,
    a: Vec<f64>,
}

/// Zero pivot found at this row (0-based) while factorising.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ZeroPivot(pub usize);

impl DenseMatrix {
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            n,
            a: vec![0.0; n * n],
        }
    }

    pub(crate) fn fill_zero(&mut self) {
        self.a.iter_mut().for_each(|x| *x = 0.0);
    }

    #[inline]
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.n + j] += v;
    }

    /// Solves `A x = b` in place of `b`, destroying `A` (Doolittle LU, partial pivoting).
    pub(crate) fn solve_in_place(&mut self, b: &mut [f64]) -> Result<(), ZeroPivot> {
        let n = self.n;
        let a = &mut self.a;
        // Scale for the zero-pivot test: the largest entry of the matrix.
        let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for k in 0..n {
            let (p, pmax) = (k..n)
                .map(|i| (i, a[i * n + k].abs()))
                .fold((k, -1.0), |best, c| if c.1 > best.1 { c } else { best });
            if !pmax.is_finite() || pmax <= scale * 1e-300 {
                return Err(ZeroPivot(k));
            }
            if p != k {
                for j in 0..n {
                    a.swap(k * n + j, p * n + j);
                }
                b.swap(k, p);
            }
            let akk = a[k * n + k];
            for i in k + 1..n {
                let l = a[i * n + k] / akk;
                if l != 0.0 {
                    for j in k + 1..n {
                        a[i * n + j] -= l * a[k * n + j];
                    }
                    b[i] -= l * b[k];
                }
            }
        }
        for k in (0..n).rev() {
            let mut s = b[k];
            for j in k + 1..n {
                s -= a[k * n + j] * b[j];
            }
            b[k] = s / a[k * n + k];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        let mut m = DenseMatrix::zeros(3);
        let rows = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        for (i, r) in rows.iter().enumerate() {
            for (j, v) in r.iter().enumerate() {
                m.add(i, j, *v);
            }
        }
        let x = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = rows
            .iter()
            .map(|r| r.iter().zip(&x).map(|(a, b)| a * b).sum())
            .collect();
        m.solve_in_place(&mut b).unwrap();
        for (got, want) in b.iter().zip(&x) {
            assert!((got - want).abs() < 1e-14);
        }
    }

    #[test]
    fn reports_singular_matrix() {
        let mut m = DenseMatrix::zeros(2);
        m.add(0, 0, 1.0);
        m.add(0, 1, 2.0);
        m.add(1, 0, 2.0);
        m.add(1, 1, 4.0);
        assert_eq!(m.solve_in_place(&mut [1.0, 1.0]), Err(ZeroPivot(1)));
    }
}
