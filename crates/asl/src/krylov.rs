//! A hand-written GMRES (Saad & Schultz 1986) for the small interface systems of the full
//! viscous stress (see [`crate::stokes::InterfaceCoupling`]): Arnoldi with modified Gram-Schmidt,
//! Givens rotations for the least-squares problem, no restart. All vectors are allocated once in
//! [`Gmres::new`]; a solve allocates nothing.

/// Result of a [`Gmres::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GmresOutcome {
    /// Arnoldi iterations done (applications of the operator).
    pub iterations: usize,
    /// Euclidean norm of the final residual $\|b - A x\|_2$ (the Arnoldi estimate).
    pub residual: f64,
    /// Whether `residual <= tolerance` was reached.
    pub converged: bool,
}

/// GMRES work space for systems of a fixed size.
#[derive(Debug, Clone)]
pub struct Gmres {
    n: usize,
    max_iterations: usize,
    /// Orthonormal Krylov basis, `max_iterations + 1` vectors of length `n`.
    basis: Vec<Vec<f64>>,
    /// Hessenberg matrix, column-major, `(max_iterations + 1) x max_iterations`.
    hessenberg: Vec<f64>,
    cosines: Vec<f64>,
    sines: Vec<f64>,
    /// Rotated right-hand side of the least-squares problem.
    g: Vec<f64>,
    y: Vec<f64>,
}

impl Gmres {
    /// Work space for systems of `n` unknowns and at most `max_iterations` iterations.
    pub fn new(n: usize, max_iterations: usize) -> Self {
        let m = max_iterations.max(1);
        Self {
            n,
            max_iterations: m,
            basis: vec![vec![0.0; n]; m + 1],
            hessenberg: vec![0.0; (m + 1) * m],
            cosines: vec![0.0; m],
            sines: vec![0.0; m],
            g: vec![0.0; m + 1],
            y: vec![0.0; m],
        }
    }

    /// Changes the system size to `n`; the vectors keep their capacity, so after the largest
    /// size has been seen once, resizing allocates nothing.
    pub fn resize(&mut self, n: usize) {
        self.n = n;
        self.basis.iter_mut().for_each(|v| v.resize(n, 0.0));
    }

    /// System size.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the system has no unknowns.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Bytes held.
    pub fn memory_bytes(&self) -> usize {
        8 * (self.basis.len() * self.n + self.hessenberg.len() + 4 * self.max_iterations + 1)
    }

    /// Solves `A x = b` from `x = 0`, where `apply(q, out)` writes `out = A q`, until the residual
    /// norm is at most `tolerance` or `max_iterations` are spent; `x` receives the iterate.
    ///
    /// # Panics
    /// If `b` or `x` do not have the planned length (a programming error).
    pub fn solve(
        &mut self,
        mut apply: impl FnMut(&[f64], &mut [f64]),
        b: &[f64],
        x: &mut [f64],
        tolerance: f64,
    ) -> GmresOutcome {
        assert!(b.len() == self.n && x.len() == self.n, "GMRES sizes differ");
        x.fill(0.0);
        let beta = norm(b);
        if beta <= tolerance {
            return GmresOutcome {
                iterations: 0,
                residual: beta,
                converged: true,
            };
        }
        let m1 = self.max_iterations + 1;
        self.basis[0]
            .iter_mut()
            .zip(b)
            .for_each(|(v, b)| *v = b / beta);
        self.g.fill(0.0);
        self.g[0] = beta;
        let mut residual = beta;
        let mut k = 0;
        while k < self.max_iterations {
            let (done, rest) = self.basis.split_at_mut(k + 1);
            let w = &mut rest[0];
            apply(&done[k], w);
            let col = &mut self.hessenberg[k * m1..(k + 1) * m1];
            for (i, v) in done.iter().enumerate() {
                let h = dot(w, v);
                col[i] = h;
                w.iter_mut().zip(v).for_each(|(w, v)| *w -= h * v);
            }
            let hn = norm(w);
            col[k + 1] = hn;
            if hn > 0.0 {
                w.iter_mut().for_each(|w| *w /= hn);
            }
            for i in 0..k {
                let (c, s) = (self.cosines[i], self.sines[i]);
                let (a, b) = (col[i], col[i + 1]);
                col[i] = c * a + s * b;
                col[i + 1] = -s * a + c * b;
            }
            let (a, b) = (col[k], col[k + 1]);
            let r = a.hypot(b);
            let (c, s) = if r > 0.0 { (a / r, b / r) } else { (1.0, 0.0) };
            self.cosines[k] = c;
            self.sines[k] = s;
            col[k] = r;
            col[k + 1] = 0.0;
            self.g[k + 1] = -s * self.g[k];
            self.g[k] *= c;
            residual = self.g[k + 1].abs();
            k += 1;
            if residual <= tolerance || hn == 0.0 {
                break;
            }
        }
        // Back substitution R y = g, then x = V y.
        for i in (0..k).rev() {
            let mut s = self.g[i];
            for j in i + 1..k {
                s -= self.hessenberg[j * m1 + i] * self.y[j];
            }
            self.y[i] = s / self.hessenberg[i * m1 + i];
        }
        for (v, &yi) in self.basis.iter().zip(&self.y[..k]) {
            x.iter_mut().zip(v).for_each(|(x, v)| *x += yi * v);
        }
        GmresOutcome {
            iterations: k,
            residual,
            converged: residual <= tolerance,
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_nonsymmetric_system_to_tolerance() {
        let n = 12;
        // A = I + strictly upper band + a skew part: nonsymmetric, well conditioned.
        let a = |i: usize, j: usize| -> f64 {
            if i == j {
                2.0 + i as f64 * 0.1
            } else if j == i + 1 {
                0.7
            } else if i == j + 2 {
                -0.4
            } else {
                0.0
            }
        };
        let exact: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
        let b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| a(i, j) * exact[j]).sum())
            .collect();
        let mut gm = Gmres::new(n, n);
        let mut x = vec![0.0; n];
        let out = gm.solve(
            |q, o| {
                for (i, o) in o.iter_mut().enumerate() {
                    *o = (0..n).map(|j| a(i, j) * q[j]).sum();
                }
            },
            &b,
            &mut x,
            1e-13,
        );
        assert!(out.converged && out.iterations <= n, "{out:?}");
        let err = x
            .iter()
            .zip(&exact)
            .map(|(x, e)| (x - e).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "error {err:e}");
    }
}
