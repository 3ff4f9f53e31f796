//! The mobility problem for arrays of many cilia: conjugate gradients preconditioned by the
//! cilia's own blocks, and the local resistance of a cilium alone.
//!
//! The dense Cholesky of [`crate::MobilitySolver`] costs $(3n)^3/3$ flops per evaluation:
//! 1.5 s at 64 cilia of 20 free nodes, minutes at 256. Here the same system $M g = v$ is solved
//! by conjugate gradients ($M$ is symmetric positive definite). The matrix is assembled by
//! direct summation as before, but all of it (row by row, parallel over target nodes, so that
//! the product $M p$ is a parallel pass over rows), and the preconditioner is block Jacobi
//! by cilium: the Cholesky factor of each cilium's own $3n_c\times3n_c$ block $M_{cc}$ (the
//! cilium alone above the wall). What is left to the iteration is the interaction between
//! cilia, which is weak next to a cilium's own mobility (the wall screens it to $1/\rho^3$): in a
//! row 2 um apart the iterations to a residual of 1e-10 grow from 13 at 4 cilia to 17 at 16
//! and 21 at 64, and a row 1 mm apart converges at once (`tests/iterative.rs`). The cost per evaluation is the assembly, $n^2$ kernel evaluations,
//! plus $2 (3n)^2$ flops per iteration; the memory $8 (3n)^2$ bytes.
//!
//! The same blocks give `CiliumBlocks::isolated_translation_resistance`: the force on each
//! node when its cilium, alone above the wall, translates with unit velocity,
//! $\mathrm{sym}\sum_{k\in c}(M_{cc}^{-1})_{jk}$. It needs no solve with the whole matrix,
//! which is why the iterative solver uses it as the interface's `R`
//! ([`crate::ResistanceEstimate::IsolatedCilium`]).

use std::ops::Range;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::{
    LltError, LltRegularization, cholesky_in_place, cholesky_in_place_scratch,
};
use faer::linalg::cholesky::llt::solve::solve_in_place;
use faer::{Mat, MatMut, Par};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::fluid::{bounding_sphere, distance};
use crate::kernel::{Mat3, Vec3};
use crate::mobility::{NotPositiveDefinite, positive_definite, self_resistance_from_factor};
use crate::periodic::ImageLattice;

/// How the mobility problem is solved: `solver = "cholesky"`, or a table
/// `[stokeslet.solver.conjugate-gradients]` with the fields of that variant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum Solver {
    /// Dense Cholesky of the whole matrix ([`crate::MobilitySolver`]): exact, $(3n)^3/3$
    /// flops. The right tool up to a few hundred nodes (a row of 8 to 16 cilia).
    Cholesky,
    /// Conjugate gradients preconditioned by the cilia's own blocks (module docs).
    ConjugateGradients {
        /// Stop when the residual's 2-norm is below `tolerance` times the right-hand side's
        /// \[-\]. Preset: `1e-10`.
        tolerance: f64,
        /// More iterations than this is an error ([`crate::StokesletError::NotConverged`]).
        /// Preset: `200`.
        max_iterations: usize,
        /// The coarse far field between distant cilia; absent: every pair exact.
        far_field: Option<FarField>,
    },
}

/// The Cholesky factors of each group's own block of $8\pi\mu M$ (one group per cilium).
#[derive(Debug, Clone)]
pub struct CiliumBlocks {
    viscosity: f64,
    ranges: Vec<Range<usize>>,
    factors: Vec<Mat<f64>>,
}

impl CiliumBlocks {
    /// Blocks of no group.
    pub(crate) fn new(viscosity: f64) -> Self {
        Self {
            viscosity,
            ranges: Vec::new(),
            factors: Vec::new(),
        }
    }

    /// Assembles and factors the own block of each group; `groups[k]` is the group of point
    /// k, and each group's points must be contiguous. On failure the point (0-based, in the
    /// order given) whose pivot failed.
    pub(crate) fn factor(
        &mut self,
        lattice: &ImageLattice,
        eps: f64,
        points: &[Vec3],
        groups: &[usize],
    ) -> Result<(), NotPositiveDefinite> {
        assert_eq!(points.len(), groups.len(), "groups");
        self.ranges.clear();
        let mut start = 0;
        for k in 1..=groups.len() {
            if k == groups.len() || groups[k] != groups[start] {
                self.ranges.push(start..k);
                start = k;
            }
        }
        self.factors
            .resize_with(self.ranges.len(), || Mat::zeros(0, 0));
        self.ranges
            .par_iter()
            .zip(self.factors.par_iter_mut())
            .try_for_each(|(range, factor)| {
                let p = &points[range.clone()];
                let dim = 3 * p.len();
                if factor.nrows() != dim {
                    *factor = Mat::zeros(dim, dim);
                }
                for (i, &x) in p.iter().enumerate() {
                    for (k, &y) in p.iter().enumerate().skip(i) {
                        let s = lattice.sum(x, y, eps);
                        for (a, row) in s.iter().enumerate() {
                            for (b, &v) in row.iter().enumerate() {
                                factor[(3 * k + b, 3 * i + a)] = v;
                            }
                        }
                    }
                }
                let mut scratch = MemBuffer::new(cholesky_in_place_scratch::<f64>(
                    dim,
                    Par::Seq,
                    Default::default(),
                ));
                match cholesky_in_place(
                    factor.as_mut(),
                    LltRegularization::default(),
                    Par::Seq,
                    MemStack::new(&mut scratch),
                    Default::default(),
                ) {
                    Ok(_) => Ok(()),
                    Err(LltError::NonPositivePivot { index }) => Err(NotPositiveDefinite {
                        point: range.start + index / 3,
                    }),
                }
            })
    }

    /// `z = P^{-1} r` block by block, in place (flat, 3 entries per point). Sequential: it
    /// costs $\sum_c (3n_c)^2$ flops per iteration against the product's $(3n)^2$.
    fn precondition(&self, z: &mut [f64]) {
        let mut rest = z;
        for factor in &self.factors {
            let (chunk, tail) = rest.split_at_mut(factor.nrows());
            let rhs = MatMut::from_column_major_slice_mut(chunk, factor.nrows(), 1);
            solve_in_place(factor.as_ref(), rhs, Par::Seq, MemStack::new(&mut []));
            rest = tail;
        }
    }

    /// For each point, the force on it \[N s/m\] when its group alone (the other groups
    /// absent) translates with unit velocity along each axis:
    /// $\mathrm{sym}\sum_{k \in g(j)} (M_{gg}^{-1})_{jk}$. A tensor that is not positive
    /// definite is replaced by the inverse of the point's self-mobility block; the number of
    /// replacements is returned.
    pub(crate) fn isolated_translation_resistance(&self, out: &mut [Mat3]) -> usize {
        let scale = 8.0 * std::f64::consts::PI * self.viscosity;
        let mut replaced = 0;
        for (range, factor) in self.ranges.iter().zip(&self.factors) {
            let dim = factor.nrows();
            let mut rhs = Mat::<f64>::zeros(dim, 3);
            for k in 0..range.len() {
                for a in 0..3 {
                    rhs[(3 * k + a, a)] = 1.0;
                }
            }
            solve_in_place(
                factor.as_ref(),
                rhs.as_mut(),
                Par::Seq,
                MemStack::new(&mut []),
            );
            for (k, block) in out[range.clone()].iter_mut().enumerate() {
                let mut r = [[0.0; 3]; 3];
                for (b, row) in r.iter_mut().enumerate() {
                    for (a, rba) in row.iter_mut().enumerate() {
                        *rba = 0.5 * scale * (rhs[(3 * k + b, a)] + rhs[(3 * k + a, b)]);
                    }
                }
                if !positive_definite(&r) {
                    replaced += 1;
                    r = self_resistance_from_factor(factor.as_ref(), k, self.viscosity);
                }
                *block = r;
            }
        }
        replaced
    }
}

/// The iteration did not reach its tolerance.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "conjugate gradients: residual {residual:e} of the right-hand side after {iterations} iterations"
)]
pub struct NotConverged {
    /// Iterations made.
    pub iterations: usize,
    /// The relative residual reached (NaN when the iteration broke down).
    pub residual: f64,
}

/// The coarse far field of [`Solver::ConjugateGradients`]: cilia whose bounding spheres
/// (centred on the mean of the free nodes) are more than `distance` apart interact through
/// groups of `group` consecutive nodes, each a single Stokeslet at the group's centroid that
/// carries the group's total force, and every node of a target group moves with the velocity
/// at its centroid. The operator stays symmetric (the same aggregation on both sides).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FarField {
    /// Gap between bounding spheres beyond which two cilia interact coarsely \[m\].
    pub distance: f64,
    /// Consecutive nodes per coarse group \[-\].
    pub group: usize,
}

/// Conjugate gradients on the mobility matrix, preconditioned by [`CiliumBlocks`]: exact
/// blocks between near cilia (each cilium with itself included), the coarse [`FarField`]
/// between far ones. The buffers are kept between solves.
#[derive(Debug, Clone)]
pub struct ConjugateGradients {
    tolerance: f64,
    max_iterations: usize,
    far_field: Option<FarField>,
    dim: usize,
    /// Per cilium: its points, the start of its rows in `near`, and their width.
    cilia: Vec<CiliumRows>,
    /// The cilium of each point.
    point_cilium: Vec<usize>,
    /// Per cilium, the near cilia (itself first), as indices into `cilia`, flattened.
    near_sources: Vec<usize>,
    /// Whether cilia a and b are near (exact blocks), at `a * count + b`.
    near_pairs: Vec<bool>,
    /// Exact blocks of $8\pi\mu M$ from each cilium's near sources, row major per cilium.
    near: Vec<f64>,
    /// Coarse groups: their points, their cilium.
    groups: Vec<(Range<usize>, usize)>,
    /// The group of each point.
    point_group: Vec<usize>,
    /// $8\pi\mu M$ between the centroids of groups of far cilia (zero between near ones),
    /// row major, $3m \times 3m$.
    coarse: Vec<f64>,
    coarse_force: Vec<f64>,
    coarse_velocity: Vec<f64>,
    r: Vec<f64>,
    z: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
    iterations: usize,
}

#[derive(Debug, Clone, Default)]
struct CiliumRows {
    points: Range<usize>,
    offset: usize,
    width: usize,
    sources: Range<usize>,
}

impl ConjugateGradients {
    pub(crate) fn new(tolerance: f64, max_iterations: usize, far_field: Option<FarField>) -> Self {
        Self {
            tolerance,
            max_iterations,
            far_field,
            dim: 0,
            cilia: Vec::new(),
            point_cilium: Vec::new(),
            near_sources: Vec::new(),
            near_pairs: Vec::new(),
            near: Vec::new(),
            groups: Vec::new(),
            point_group: Vec::new(),
            coarse: Vec::new(),
            coarse_force: Vec::new(),
            coarse_velocity: Vec::new(),
            r: Vec::new(),
            z: Vec::new(),
            p: Vec::new(),
            q: Vec::new(),
            iterations: 0,
        }
    }

    /// Iterations of the last solve.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// Number of cilium pairs (ordered, a cilium with itself included) with exact blocks, and
    /// the number of coarse groups: a measure of the operator's size.
    pub fn near_pairs_and_groups(&self) -> (usize, usize) {
        (self.near_sources.len(), self.groups.len())
    }

    /// Assembles the operator for `points`, whose groups (`groups[k]`, the cilium of point
    /// k) are contiguous.
    pub(crate) fn assemble(
        &mut self,
        lattice: &ImageLattice,
        eps: f64,
        points: &[Vec3],
        groups: &[usize],
    ) {
        let dim = 3 * points.len();
        if dim != self.dim {
            self.dim = dim;
            for v in [&mut self.r, &mut self.z, &mut self.p, &mut self.q] {
                *v = vec![0.0; dim];
            }
        }
        // The cilia, their bounding spheres and which pairs are near.
        self.cilia.clear();
        self.point_cilium.clear();
        let mut start = 0;
        for k in 1..=groups.len() {
            if k == groups.len() || groups[k] != groups[start] {
                self.cilia.push(CiliumRows {
                    points: start..k,
                    ..CiliumRows::default()
                });
                start = k;
            }
        }
        for (c, cilium) in self.cilia.iter().enumerate() {
            self.point_cilium.extend(cilium.points.clone().map(|_| c));
        }
        let spheres: Vec<(Vec3, f64)> = self
            .cilia
            .iter()
            .map(|c| bounding_sphere(&points[c.points.clone()]))
            .collect();
        let far = |a: usize, b: usize| match self.far_field {
            None => false,
            Some(f) => {
                let ((ca, ra), (cb, rb)) = (spheres[a], spheres[b]);
                let (image, _) = lattice.nearest_image(ca, cb);
                distance(ca, image) - ra - rb > f.distance
            }
        };
        self.near_sources.clear();
        let count = self.cilia.len();
        self.near_pairs.clear();
        self.near_pairs.resize(count * count, false);
        let mut offset = 0;
        for a in 0..count {
            let first = self.near_sources.len();
            self.near_sources.push(a);
            self.near_sources
                .extend((0..self.cilia.len()).filter(|&b| b != a && !far(a, b)));
            let sources = first..self.near_sources.len();
            for &b in &self.near_sources[sources.clone()] {
                self.near_pairs[a * count + b] = true;
            }
            let width = 3 * self.near_sources[sources.clone()]
                .iter()
                .map(|&b| self.cilia[b].points.len())
                .sum::<usize>();
            let rows = 3 * self.cilia[a].points.len();
            let c = &mut self.cilia[a];
            (c.offset, c.width, c.sources) = (offset, width, sources);
            offset += rows * width;
        }
        self.near.resize(offset, 0.0);
        // The exact near blocks, parallel over target points.
        let (cilia, sources) = (&self.cilia, &self.near_sources);
        let mut rest = &mut self.near[..];
        let mut per_cilium = Vec::with_capacity(cilia.len());
        for c in cilia {
            let (head, tail) = rest.split_at_mut(3 * c.points.len() * c.width);
            per_cilium.push(head);
            rest = tail;
        }
        per_cilium
            .into_par_iter()
            .zip(cilia.par_iter())
            .for_each(|(rows, c)| {
                for (i, row3) in c.points.clone().zip(rows.chunks_exact_mut(3 * c.width)) {
                    let x = points[i];
                    let mut column = 0;
                    for &b in &sources[c.sources.clone()] {
                        for y in &points[cilia[b].points.clone()] {
                            let s = lattice.sum(x, *y, eps);
                            for (a, row) in row3.chunks_exact_mut(c.width).enumerate() {
                                row[column..column + 3].copy_from_slice(&s[a]);
                            }
                            column += 3;
                        }
                    }
                }
            });
        // The coarse groups and their matrix.
        self.groups.clear();
        self.point_group.clear();
        if let Some(f) = self.far_field {
            for (ci, c) in self.cilia.iter().enumerate() {
                let mut s = c.points.start;
                while s < c.points.end {
                    let e = (s + f.group).min(c.points.end);
                    self.point_group.extend((s..e).map(|_| self.groups.len()));
                    self.groups.push((s..e, ci));
                    s = e;
                }
            }
        }
        let m = 3 * self.groups.len();
        self.coarse.resize(m * m, 0.0);
        self.coarse_force.resize(m, 0.0);
        self.coarse_velocity.resize(m, 0.0);
        if m > 0 {
            let centroids: Vec<Vec3> = self
                .groups
                .iter()
                .map(|(r, _)| bounding_sphere(&points[r.clone()]).0)
                .collect();
            let (near_pairs, count) = (&self.near_pairs, self.cilia.len());
            let near_pair = |a: usize, b: usize| near_pairs[a * count + b];
            let groups = &self.groups;
            self.coarse
                .par_chunks_mut(3 * m)
                .zip(groups.par_iter().zip(&centroids))
                .for_each(|(rows, ((_, a), &x))| {
                    for (k, ((_, b), &y)) in groups.iter().zip(&centroids).enumerate() {
                        let s = if near_pair(*a, *b) {
                            [[0.0; 3]; 3]
                        } else {
                            lattice.sum(x, y, eps)
                        };
                        for (c, row) in rows.chunks_exact_mut(m).enumerate() {
                            row[3 * k..3 * k + 3].copy_from_slice(&s[c]);
                        }
                    }
                });
        }
    }

    /// `y = A x` with the near blocks and the coarse far field.
    fn apply(&mut self, x: &[f64], y: &mut [f64]) {
        let m = self.coarse_force.len();
        if m > 0 {
            self.coarse_force.fill(0.0);
            for (i, &g) in self.point_group.iter().enumerate() {
                for a in 0..3 {
                    self.coarse_force[3 * g + a] += x[3 * i + a];
                }
            }
            let force = &self.coarse_force;
            self.coarse_velocity
                .par_iter_mut()
                .zip(self.coarse.par_chunks(m))
                .for_each(|(u, row)| *u = dot(row, force));
        }
        let (cilia, sources, near) = (&self.cilia, &self.near_sources, &self.near);
        let (point_cilium, point_group, coarse) =
            (&self.point_cilium, &self.point_group, &self.coarse_velocity);
        y.par_chunks_mut(3).enumerate().for_each(|(i, yi)| {
            let c = &cilia[point_cilium[i]];
            let local = i - c.points.start;
            for (a, ya) in yi.iter_mut().enumerate() {
                let row = &near[c.offset + (3 * local + a) * c.width..][..c.width];
                let mut column = 0;
                let mut sum = 0.0;
                for &b in &sources[c.sources.clone()] {
                    let pts = &cilia[b].points;
                    let len = 3 * pts.len();
                    sum += dot(&row[column..column + len], &x[3 * pts.start..3 * pts.end]);
                    column += len;
                }
                if !coarse.is_empty() {
                    sum += coarse[3 * point_group[i] + a];
                }
                *ya = sum;
            }
        });
    }

    /// Solves $A g = b$ for `g` (flat, 3 entries per point), starting from zero.
    pub(crate) fn solve(
        &mut self,
        blocks: &CiliumBlocks,
        b: &[f64],
        g: &mut [f64],
    ) -> Result<usize, NotConverged> {
        let dim = self.dim;
        assert_eq!(b.len(), dim, "right-hand side");
        assert_eq!(g.len(), dim, "solution");
        g.fill(0.0);
        self.iterations = 0;
        let norm_b = dot(b, b).sqrt();
        if norm_b == 0.0 {
            return Ok(0);
        }
        let target = self.tolerance * norm_b;
        let (mut r, mut z, mut p, mut q) = (
            std::mem::take(&mut self.r),
            std::mem::take(&mut self.z),
            std::mem::take(&mut self.p),
            std::mem::take(&mut self.q),
        );
        r.copy_from_slice(b);
        z.copy_from_slice(b);
        blocks.precondition(&mut z);
        p.copy_from_slice(&z);
        let mut rz = dot(&r, &z);
        let result = loop {
            self.apply(&p, &mut q);
            let pq = dot(&p, &q);
            let alpha = rz / pq;
            if !(alpha.is_finite() && pq > 0.0) {
                break Err(NotConverged {
                    iterations: self.iterations,
                    residual: f64::NAN,
                });
            }
            for ((gi, ri), (pi, qi)) in g.iter_mut().zip(r.iter_mut()).zip(p.iter().zip(&q)) {
                *gi += alpha * pi;
                *ri -= alpha * qi;
            }
            self.iterations += 1;
            let residual = dot(&r, &r).sqrt();
            if residual <= target {
                break Ok(self.iterations);
            }
            if self.iterations >= self.max_iterations || !residual.is_finite() {
                break Err(NotConverged {
                    iterations: self.iterations,
                    residual: residual / norm_b,
                });
            }
            z.copy_from_slice(&r);
            blocks.precondition(&mut z);
            let rz_next = dot(&r, &z);
            let beta = rz_next / rz;
            rz = rz_next;
            for (pi, zi) in p.iter_mut().zip(&z) {
                *pi = zi + beta * *pi;
            }
        };
        (self.r, self.z, self.p, self.q) = (r, z, p, q);
        result
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
