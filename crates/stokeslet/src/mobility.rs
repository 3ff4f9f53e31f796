//! The mobility problem: node forces from node velocities, by a dense Cholesky solve.
//!
//! For points $x_1 \dots x_n$ in the liquid with forces $g_k$ (exerted **on** the liquid) the
//! velocities are $v_i = \sum_k M(x_i, x_k)\, g_k$ with the wall mobility
//! $M = S^{\text{wall}}/(8\pi\mu)$ ([`crate::kernel`], summed over periodic copies by
//! [`crate::periodic`]). $M$ is symmetric (Lorentz reciprocity, which the regularized image
//! system keeps to round-off) and positive definite for distinct points, so the $3n\times 3n$
//! system $M g = v$ is solved by Cholesky ($n^3/3$ flops, faer, parallel). Assembly is direct
//! summation, parallel (rayon) over target nodes, allocation-free: $n^2/2$ kernel
//! evaluations (3x3 blocks) for the lower triangle, times the number of periodic copies.
//!
//! Two local resistances for the cilia interface's `R`:
//! [`MobilitySolver::translation_resistance`] gives, for each point, the force on it when its
//! whole group (its cilium) translates, $\sum_{k \in g(j)} (M^{-1})_{jk}$, symmetrized, from 3
//! solves per group; [`MobilitySolver::resistance_blocks`] gives the diagonal $3\times3$
//! blocks of the resistance matrix $M^{-1}$, block $j$ exactly $-\partial F_j/\partial v_j$
//! (the change of the force on node j with its own velocity when the others are held), from
//! $L^{-1}$ ($n^3/3$ more flops): $(M^{-1})_{jj} = \sum_r (L^{-1})_{r j}^{\mathsf T}
//! (L^{-1})_{r j}$.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    LltError, LltRegularization, cholesky_in_place, cholesky_in_place_scratch,
};
use faer::linalg::cholesky::llt::solve::solve_in_place;
use faer::linalg::triangular_inverse::invert_lower_triangular;
use faer::{Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

use crate::error::StokesletError;
use crate::kernel::{Mat3, Vec3};
use crate::periodic::{ImageLattice, Periodicity};

/// The mobility matrix is not positive definite: the Cholesky pivot of `point` (0-based, in
/// the order the points were given) is not positive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the mobility matrix is not positive definite at point {point}")]
pub struct NotPositiveDefinite {
    /// The point whose pivot failed, 0-based.
    pub point: usize,
}

/// Dense mobility solver for regularized Stokeslets above a no-slip wall. The buffers are
/// kept between solves (reallocated only when the number of points changes).
pub struct MobilitySolver {
    viscosity: f64,
    eps: f64,
    lattice: ImageLattice,
    points: usize,
    /// $8\pi\mu M$, column major, then its Cholesky factor L (lower triangle).
    factor: Vec<f64>,
    /// $L^{-1}$ (computed on demand by [`MobilitySolver::resistance_blocks`]).
    inverse: Mat<f64>,
    inverse_current: bool,
    scratch: MemBuffer,
}

impl std::fmt::Debug for MobilitySolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MobilitySolver")
            .field("viscosity", &self.viscosity)
            .field("eps", &self.eps)
            .field("copies", &self.lattice.copies())
            .field("points", &self.points)
            .finish_non_exhaustive()
    }
}

impl Clone for MobilitySolver {
    fn clone(&self) -> Self {
        let mut s = Self::with_lattice(self.viscosity, self.eps, self.lattice.clone());
        s.points = self.points;
        s.factor.clone_from(&self.factor);
        s.inverse = self.inverse.clone();
        s.inverse_current = self.inverse_current;
        s.scratch = MemBuffer::new(Self::scratch_req(self.points));
        s
    }
}

impl MobilitySolver {
    /// A solver for viscosity mu \[Pa s\] and regularization length epsilon \[m\], optionally
    /// periodic along the wall.
    pub fn new(
        viscosity: f64,
        regularization: f64,
        periodic: Option<&Periodicity>,
    ) -> Result<Self, StokesletError> {
        for (name, value) in [("viscosity", viscosity), ("regularization", regularization)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(StokesletError::InvalidParameter {
                    name,
                    value,
                    reason: "must be positive and finite",
                });
            }
        }
        let lattice = match periodic {
            None => ImageLattice::none(),
            Some(p) => {
                let l = ImageLattice::new(p)?;
                if l.shortest_period() <= 2.0 * regularization {
                    return Err(StokesletError::InvalidParameter {
                        name: "periodic",
                        value: l.shortest_period(),
                        reason: "a period must exceed twice the regularization length",
                    });
                }
                l
            }
        };
        Ok(Self::with_lattice(viscosity, regularization, lattice))
    }

    fn with_lattice(viscosity: f64, eps: f64, lattice: ImageLattice) -> Self {
        Self {
            viscosity,
            eps,
            lattice,
            points: 0,
            factor: Vec::new(),
            inverse: Mat::zeros(0, 0),
            inverse_current: false,
            scratch: MemBuffer::new(Self::scratch_req(0)),
        }
    }

    fn scratch_req(points: usize) -> faer::dyn_stack::StackReq {
        cholesky_in_place_scratch::<f64>(3 * points, Par::rayon(0), Default::default())
    }

    /// The regularization length epsilon \[m\].
    pub fn regularization(&self) -> f64 {
        self.eps
    }

    pub(crate) fn lattice(&self) -> &ImageLattice {
        &self.lattice
    }

    /// The viscosity mu \[Pa s\].
    pub fn viscosity(&self) -> f64 {
        self.viscosity
    }

    /// Number of periodic copies a mobility entry may sum (1 without periodicity).
    pub fn copies(&self) -> usize {
        self.lattice.copies()
    }

    /// The mobility block $M(x, y)$: velocity at `target` per unit force on the liquid at
    /// `source`, with the periodic copies \[m/(N s)\].
    pub fn mobility(&self, target: Vec3, source: Vec3) -> Mat3 {
        let mut m = self.lattice.sum(target, source, self.eps);
        let scale = 1.0 / (8.0 * std::f64::consts::PI * self.viscosity);
        for row in &mut m {
            for v in row {
                *v *= scale;
            }
        }
        m
    }

    /// The velocity \[m/s\] at `at` that forces `forces` \[N\] on the liquid at `points` drive.
    pub fn velocity(&self, points: &[Vec3], forces: &[Vec3], at: Vec3) -> Vec3 {
        let mut u = [0.0; 3];
        for (p, g) in points.iter().zip(forces) {
            let s = self.lattice.sum(at, *p, self.eps);
            for (ui, row) in u.iter_mut().zip(&s) {
                *ui += row[0] * g[0] + row[1] * g[1] + row[2] * g[2];
            }
        }
        let scale = 1.0 / (8.0 * std::f64::consts::PI * self.viscosity);
        u.map(|x| x * scale)
    }

    /// The mobility matrix $M$ of `points` (test and diagnostic use; allocates) \[m/(N s)\],
    /// row major, $3n \times 3n$.
    pub fn matrix(&self, points: &[Vec3]) -> Vec<Vec<f64>> {
        let n = points.len();
        let mut m = vec![vec![0.0; 3 * n]; 3 * n];
        for (i, &x) in points.iter().enumerate() {
            for (k, &y) in points.iter().enumerate() {
                let b = self.mobility(x, y);
                for a in 0..3 {
                    m[3 * i + a][3 * k..3 * k + 3].copy_from_slice(&b[a]);
                }
            }
        }
        m
    }

    /// Assembles $M$ for `points` (all in the liquid, x > 0) and factors it.
    pub fn factor(&mut self, points: &[Vec3]) -> Result<(), NotPositiveDefinite> {
        let n = points.len();
        let dim = 3 * n;
        if n != self.points {
            self.points = n;
            self.factor = vec![0.0; dim * dim];
            self.scratch = MemBuffer::new(Self::scratch_req(n));
        }
        self.inverse_current = false;
        let (lattice, eps) = (&self.lattice, self.eps);
        // Column 3i + a of the column-major storage holds target node i, component a; by
        // symmetry it is also row 3i + a. Only rows r >= column (sources k >= i) are read by
        // the Cholesky factorization, so only those are assembled.
        self.factor
            .par_chunks_mut(3 * dim)
            .enumerate()
            .for_each(|(i, columns)| {
                let x = points[i];
                for (k, &y) in points.iter().enumerate().skip(i) {
                    let s = lattice.sum(x, y, eps);
                    for (a, column) in columns.chunks_exact_mut(dim).enumerate() {
                        column[3 * k..3 * k + 3].copy_from_slice(&s[a]);
                    }
                }
            });
        let a = MatMut::from_column_major_slice_mut(&mut self.factor, dim, dim);
        let stack = MemStack::new(&mut self.scratch);
        match cholesky_in_place(
            a,
            LltRegularization::default(),
            Par::rayon(0),
            stack,
            Default::default(),
        ) {
            Ok(_) => Ok(()),
            Err(LltError::NonPositivePivot { index }) => {
                self.points = 0;
                self.factor.clear();
                Err(NotPositiveDefinite { point: index / 3 })
            }
        }
    }

    fn l(&self) -> MatRef<'_, f64> {
        let dim = 3 * self.points;
        MatRef::from_column_major_slice(&self.factor, dim, dim)
    }

    /// Forces on the liquid `forces` \[N\] that move the factored points with `velocities`
    /// \[m/s\]: $g = M^{-1} v$. Panics if the lengths differ from the factored points.
    pub fn solve(&self, velocities: &[Vec3], forces: &mut [Vec3]) {
        assert_eq!(velocities.len(), self.points, "velocities");
        assert_eq!(forces.len(), self.points, "forces");
        let scale = 8.0 * std::f64::consts::PI * self.viscosity;
        for (g, v) in forces.iter_mut().zip(velocities) {
            *g = v.map(|x| x * scale);
        }
        let flat = forces.as_flattened_mut();
        let rhs = MatMut::from_column_major_slice_mut(flat, flat.len(), 1);
        solve_in_place(self.l(), rhs, Par::Seq, MemStack::new(&mut []));
    }

    /// The collective resistance of each point's group (e.g. its cilium) \[N s/m\]: block
    /// column a of point j's tensor is the force on j when every point of j's group moves
    /// with unit velocity along a and the others rest, $\sum_{k \in g(j)} (M^{-1})_{jk}$,
    /// symmetrized. `groups[k]` is the group of factored point k. 3 solves per group
    /// ($6 n^2$ flops each, one blocked triangular solve for all). A tensor that is not
    /// positive definite (a point shielded by its neighbours) is replaced by the inverse of
    /// the point's self-mobility block, which is; the number of replacements is returned.
    pub fn translation_resistance(&self, groups: &[usize], out: &mut [Mat3]) -> usize {
        assert_eq!(groups.len(), self.points, "groups");
        assert_eq!(out.len(), self.points, "resistance blocks");
        let dim = 3 * self.points;
        let count = groups.iter().max().map_or(0, |g| g + 1);
        let mut rhs = Mat::<f64>::zeros(dim, 3 * count);
        for (k, &g) in groups.iter().enumerate() {
            for a in 0..3 {
                rhs[(3 * k + a, 3 * g + a)] = 1.0;
            }
        }
        solve_in_place(
            self.l(),
            rhs.as_mut(),
            Par::rayon(0),
            MemStack::new(&mut []),
        );
        let scale = 8.0 * std::f64::consts::PI * self.viscosity;
        let mut replaced = 0;
        for (k, (&g, block)) in groups.iter().zip(out.iter_mut()).enumerate() {
            let mut r = [[0.0; 3]; 3];
            for (b, row) in r.iter_mut().enumerate() {
                for (a, rba) in row.iter_mut().enumerate() {
                    *rba =
                        0.5 * scale * (rhs[(3 * k + b, 3 * g + a)] + rhs[(3 * k + a, 3 * g + b)]);
                }
            }
            if !positive_definite(&r) {
                replaced += 1;
                r = self.self_resistance(k);
            }
            *block = r;
        }
        replaced
    }

    /// The inverse of the self-mobility block of factored point k \[N s/m\].
    fn self_resistance(&self, k: usize) -> Mat3 {
        self_resistance_from_factor(self.l(), k, self.viscosity)
    }

    /// The diagonal blocks of the resistance matrix $M^{-1}$ \[N s/m\] (module docs), one per
    /// factored point.
    pub fn resistance_blocks(&mut self, out: &mut [Mat3]) {
        assert_eq!(out.len(), self.points, "resistance blocks");
        let dim = 3 * self.points;
        if !self.inverse_current {
            if self.inverse.nrows() != dim {
                self.inverse = Mat::zeros(dim, dim);
            }
            let l = MatRef::from_column_major_slice(&self.factor, dim, dim);
            invert_lower_triangular(self.inverse.as_mut(), l, Par::rayon(0));
            self.inverse_current = true;
        }
        let scale = 8.0 * std::f64::consts::PI * self.viscosity;
        let inv = self.inverse.as_ref();
        out.par_iter_mut().enumerate().for_each(|(j, block)| {
            let mut b = [[0.0; 3]; 3];
            for r in 3 * j..dim {
                let row = [inv[(r, 3 * j)], inv[(r, 3 * j + 1)], inv[(r, 3 * j + 2)]];
                for (a, brow) in b.iter_mut().enumerate() {
                    for (c, bac) in brow.iter_mut().enumerate() {
                        *bac += row[a] * row[c];
                    }
                }
            }
            *block = b.map(|row| row.map(|x| x * scale));
        });
    }
}

/// The inverse of the self-mobility block of point k \[N s/m\] from the Cholesky factor L
/// of $8\pi\mu M$: $M_{kk} = L_{k\cdot} L_{k\cdot}^{\mathsf T} / (8\pi\mu)$.
pub(crate) fn self_resistance_from_factor(l: MatRef<'_, f64>, k: usize, viscosity: f64) -> Mat3 {
    let mut m = [[0.0; 3]; 3];
    for (a, row) in m.iter_mut().enumerate() {
        for (b, mab) in row.iter_mut().enumerate() {
            let (ra, rb) = (3 * k + a, 3 * k + b);
            *mab = (0..=ra.min(rb))
                .map(|c| l[(ra, c)] * l[(rb, c)])
                .sum::<f64>()
                / (8.0 * std::f64::consts::PI * viscosity);
        }
    }
    invert3(&m)
}

/// Whether a symmetric 3x3 matrix is positive definite (leading minors).
pub(crate) fn positive_definite(r: &Mat3) -> bool {
    let m2 = r[0][0] * r[1][1] - r[0][1] * r[1][0];
    r[0][0] > 0.0 && m2 > 0.0 && det3(r) > 0.0
}

fn det3(m: &Mat3) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

pub(crate) fn invert3(m: &Mat3) -> Mat3 {
    let d = det3(m);
    let c = |i: usize, j: usize| {
        let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
        let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
        m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
    };
    let mut inv = [[0.0; 3]; 3];
    for (i, row) in inv.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = c(j, i) / d;
        }
    }
    inv
}
