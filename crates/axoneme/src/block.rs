//! Dense block-tridiagonal LU of the tangent for structures whose nodes are grouped in
//! stations (the axoneme: all nodes of one cross-section, about 120 DOFs), where every
//! element couples only a station and its neighbours.
//!
//! With the DOFs ordered by station the Jacobian is block tridiagonal,
//! `J = tridiag(L_{b-1}, D_b, U_b)`, and the block Thomas algorithm
//!
//! $$ S_0 = D_0,\quad X_b = S_b^{-1} U_b,\quad S_{b+1} = D_{b+1} - L_b X_b $$
//!
//! factorises it with dense kernels (partial-pivoting LU of each Schur complement `S_b`,
//! matrix products for the updates) at `O(n_s m³)` cost for `n_s` stations of `m` DOFs; dense
//! kernels suit it because the fill of the station blocks is dense anyway. Pivoting is within the blocks only, which is stable for
//! the (nearly symmetric, positive definite) stiffness-dominated tangents of eq. 17.
//!
//! [`BlockLayout::factorise_symmetric`] factorises the symmetric part `(J + Jᵀ)/2` instead, by
//! the block `LDLᵀ` recursion without pivoting (only lower triangles are formed)
//!
//! $$ S_b = L_b D_b L_b^T,\quad Y_b = L_b^{-1} B_b^T,\quad W_b = D_b^{-1} Y_b,\quad
//!    S_{b+1} = D_{b+1} - Y_b^T W_b $$
//!
//! (`B_b` the symmetric part's block `(b+1, b)`): about `2.3 m³` per station against `4.7 m³`
//! for the LU. Without pivoting it is not stable for every indefinite matrix, so it gives up
//! (and the caller uses the LU) when a pivot is zero or an entry of `L_b` exceeds
//! [`LDLT_GROWTH_LIMIT`].

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::{
    cholesky_in_place as ldlt_in_place, cholesky_in_place_scratch as ldlt_scratch,
};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::lu::partial_pivoting::solve::{solve_in_place_scratch, solve_in_place_with_conj};
use faer::linalg::matmul::matmul;
use faer::linalg::matmul::triangular::{self, BlockStructure};
use faer::linalg::triangular_solve::{
    solve_unit_lower_triangular_in_place, solve_unit_upper_triangular_in_place,
};
use faer::perm::PermRef;
use faer::{Accum, Conj, MatMut, MatRef, Par};

/// Largest entry of a unit lower factor `L_b` that [`BlockLayout::factorise_symmetric`]
/// accepts (element growth: beyond it the unpivoted factorisation may have lost the digits the
/// Newton correction needs).
pub(crate) const LDLT_GROWTH_LIMIT: f64 = 1e6;

/// Layout of a block-tridiagonal matrix: contiguous DOF ranges per block and, for every entry
/// of the assembly pattern (in assembly order), its slot in the flat block storage.
#[derive(Debug, Clone)]
pub(crate) struct BlockLayout {
    /// First DOF of each block (length `blocks + 1`).
    offsets: Vec<usize>,
    /// Start of `D_b`, `L_b` (block `(b+1, b)`) and `U_b` (block `(b, b+1)`) in the storage.
    d_start: Vec<usize>,
    l_start: Vec<usize>,
    u_start: Vec<usize>,
    storage_len: usize,
    /// Storage slot of each assembled value.
    map: Vec<u32>,
}

impl BlockLayout {
    /// The layout for DOF blocks starting at `offsets` (increasing, last = DOF count) and the
    /// assembly pattern `entries` (row, column); `None` if an entry couples blocks that are not
    /// neighbours (then the general sparse LU is used).
    pub(crate) fn new(offsets: Vec<usize>, entries: &[(usize, usize)]) -> Option<Self> {
        let nb = offsets.len().checked_sub(1)?;
        if nb == 0 {
            return None;
        }
        let size = |b: usize| offsets[b + 1] - offsets[b];
        let mut d_start = Vec::with_capacity(nb);
        let mut l_start = Vec::with_capacity(nb);
        let mut u_start = Vec::with_capacity(nb);
        let mut len = 0;
        for b in 0..nb {
            d_start.push(len);
            len += size(b) * size(b);
        }
        for b in 0..nb - 1 {
            l_start.push(len);
            len += size(b + 1) * size(b);
            u_start.push(len);
            len += size(b) * size(b + 1);
        }
        if len > u32::MAX as usize {
            return None;
        }
        let n = *offsets.last()?;
        // block of each DOF
        let mut block = vec![0usize; n];
        for b in 0..nb {
            block[offsets[b]..offsets[b + 1]].fill(b);
        }
        let mut map = Vec::with_capacity(entries.len());
        for &(r, c) in entries {
            let (br, bc) = (block[r], block[c]);
            let (lr, lc) = (r - offsets[br], c - offsets[bc]);
            // column-major blocks
            let slot = if br == bc {
                d_start[br] + lr + size(br) * lc
            } else if br == bc + 1 {
                l_start[bc] + lr + size(br) * lc
            } else if bc == br + 1 {
                u_start[br] + lr + size(br) * lc
            } else {
                return None;
            };
            map.push(slot as u32);
        }
        Some(BlockLayout {
            offsets,
            d_start,
            l_start,
            u_start,
            storage_len: len,
            map,
        })
    }

    fn blocks(&self) -> usize {
        self.offsets.len() - 1
    }

    fn largest(&self) -> usize {
        (0..self.blocks()).map(|b| self.size(b)).max().unwrap_or(0)
    }

    fn size(&self, b: usize) -> usize {
        self.offsets[b + 1] - self.offsets[b]
    }

    /// Start assembling into `storage` (zeroed): push the values in assembly order.
    pub(crate) fn scatter<'a>(&'a self, storage: &'a mut Vec<f64>) -> BlockScatter<'a> {
        storage.clear();
        storage.resize(self.storage_len, 0.0);
        BlockScatter {
            map: &self.map,
            storage,
            next: 0,
        }
    }

    /// Scratch for the in-place LU of the largest block and solves with `rhs` columns
    /// (`None`: as many as the largest block, for the `X_b`).
    fn scratch(&self, rhs: Option<usize>) -> MemBuffer {
        let m = self.largest();
        MemBuffer::new(StackReq::any_of(&[
            lu_in_place_scratch::<usize, f64>(m, m, Par::Seq, Default::default()),
            solve_in_place_scratch::<usize, f64>(m, rhs.unwrap_or(m).max(1), Par::Seq),
        ]))
    }

    /// Factorise the matrix assembled into `storage` by [`BlockLayout::scatter`] in place
    /// (sequential kernels): each `D_b` becomes the LU of the Schur complement `S_b` and each
    /// `U_b` becomes `X_b = S_b^{-1} U_b`; the `L_b` stay. `storage` then holds the
    /// factorisation for [`BlockLayout::solve`] until it is assembled again.
    pub(crate) fn factorise(&self, storage: &mut [f64]) -> BlockFactor {
        let nb = self.blocks();
        let mut buffer = self.scratch(None);
        let mut perms = Vec::with_capacity(nb);
        // the diagonal blocks come first, then the off-diagonal ones
        let split = self.l_start.first().copied().unwrap_or(self.storage_len);
        let (diagonal, off) = storage.split_at_mut(split);
        for b in 0..nb {
            let m = self.size(b);
            let d0 = self.d_start[b];
            let mut s = MatMut::from_column_major_slice_mut(&mut diagonal[d0..d0 + m * m], m, m);
            if b > 0 {
                let mp = self.size(b - 1);
                let l0 = self.l_start[b - 1] - split;
                let x0 = self.u_start[b - 1] - split;
                let l = MatRef::from_column_major_slice(&off[l0..l0 + m * mp], m, mp);
                let x = MatRef::from_column_major_slice(&off[x0..x0 + mp * m], mp, m);
                matmul(s.as_mut(), Accum::Add, l, x, -1.0, Par::Seq);
            }
            let (mut forward, mut inverse) = (vec![0usize; m], vec![0usize; m]);
            lu_in_place(
                s.as_mut(),
                &mut forward,
                &mut inverse,
                Par::Seq,
                MemStack::new(&mut buffer),
                Default::default(),
            );
            if b + 1 < nb {
                let mn = self.size(b + 1);
                let u0 = self.u_start[b] - split;
                let x = MatMut::from_column_major_slice_mut(&mut off[u0..u0 + m * mn], m, mn);
                let lu = s.as_ref();
                solve_in_place_with_conj(
                    lu,
                    lu,
                    PermRef::new_checked(&forward, &inverse, m),
                    Conj::No,
                    x,
                    Par::Seq,
                    MemStack::new(&mut buffer),
                );
            }
            perms.push((forward, inverse));
        }
        BlockFactor::Lu { perms }
    }

    /// Factorise the symmetric part `(J + Jᵀ)/2` of the matrix assembled into `storage` in
    /// place by block `LDLᵀ` (module docs): the lower triangle of each `D_b` becomes `L_b`
    /// below the diagonal and `D_b` on it, each `U_b` becomes `W_b`. `None` (and `storage`
    /// spoilt) when a pivot is zero or an entry of `L_b` exceeds [`LDLT_GROWTH_LIMIT`].
    pub(crate) fn factorise_symmetric(&self, storage: &mut [f64]) -> Option<BlockFactor> {
        let nb = self.blocks();
        let split = self.l_start.first().copied().unwrap_or(self.storage_len);
        let (diagonal, off) = storage.split_at_mut(split);
        // the symmetric part: lower triangles of the D_b, and B_b^T = (U_b + L_b^T)/2 into U_b
        for b in 0..nb {
            let (m, d0) = (self.size(b), self.d_start[b]);
            let d = &mut diagonal[d0..d0 + m * m];
            for j in 0..m {
                for i in j + 1..m {
                    d[i + m * j] = 0.5 * (d[i + m * j] + d[j + m * i]);
                }
            }
            if b + 1 < nb {
                let mn = self.size(b + 1);
                let (l0, u0) = (self.l_start[b] - split, self.u_start[b] - split);
                let (l, u) = off.split_at_mut(u0);
                let (l, u) = (&l[l0..l0 + mn * m], &mut u[..m * mn]);
                for j in 0..mn {
                    for i in 0..m {
                        u[i + m * j] = 0.5 * (u[i + m * j] + l[j + mn * i]);
                    }
                }
            }
        }
        let largest = self.largest();
        let mut buffer = MemBuffer::new(ldlt_scratch::<f64>(largest, Par::Seq, Default::default()));
        // Y_b of the last block, for the next Schur complement
        let mut y = vec![0.0; largest * largest];
        for b in 0..nb {
            let (m, d0) = (self.size(b), self.d_start[b]);
            let mut s = MatMut::from_column_major_slice_mut(&mut diagonal[d0..d0 + m * m], m, m);
            if b > 0 {
                let mp = self.size(b - 1);
                let w0 = self.u_start[b - 1] - split;
                let w = MatRef::from_column_major_slice(&off[w0..w0 + mp * m], mp, m);
                let y = MatRef::from_column_major_slice(&y[..mp * m], mp, m);
                triangular::matmul(
                    s.as_mut(),
                    BlockStructure::TriangularLower,
                    Accum::Add,
                    y.transpose(),
                    BlockStructure::Rectangular,
                    w,
                    BlockStructure::Rectangular,
                    -1.0,
                    Par::Seq,
                );
            }
            ldlt_in_place(
                s.as_mut(),
                Default::default(),
                Par::Seq,
                MemStack::new(&mut buffer),
                Default::default(),
            )
            .ok()?;
            let grown = (0..m).any(|j| {
                !s[(j, j)].is_finite()
                    || s[(j, j)] == 0.0
                    || (j + 1..m)
                        .any(|i| !s[(i, j)].is_finite() || s[(i, j)].abs() > LDLT_GROWTH_LIMIT)
            });
            if grown {
                return None;
            }
            if b + 1 < nb {
                let mn = self.size(b + 1);
                let u0 = self.u_start[b] - split;
                let w = &mut off[u0..u0 + m * mn];
                let y = &mut y[..m * mn];
                y.copy_from_slice(w);
                solve_unit_lower_triangular_in_place(
                    s.as_ref(),
                    MatMut::from_column_major_slice_mut(y, m, mn),
                    Par::Seq,
                );
                for j in 0..mn {
                    for i in 0..m {
                        w[i + m * j] = y[i + m * j] / s[(i, i)];
                    }
                }
            }
        }
        Some(BlockFactor::Ldlt)
    }

    /// Solve `J δ = rhs` in place with the factorisation `factor` that
    /// [`BlockLayout::factorise`] left in `storage`.
    pub(crate) fn solve(&self, factor: &BlockFactor, storage: &[f64], rhs: &mut [f64]) {
        let perms = match factor {
            BlockFactor::Lu { perms } => perms,
            BlockFactor::Ldlt => return self.solve_symmetric(storage, rhs),
        };
        let nb = self.blocks();
        let mut buffer = self.scratch(Some(1));
        let block = |start: usize, rows: usize, cols: usize| -> MatRef<'_, f64> {
            MatRef::from_column_major_slice(&storage[start..start + rows * cols], rows, cols)
        };
        // forward: y_b = S_b^{-1} (r_b - L_{b-1} y_{b-1})
        for b in 0..nb {
            let (lo, hi) = (self.offsets[b], self.offsets[b + 1]);
            if b > 0 {
                let (prev, cur) = rhs.split_at_mut(lo);
                let y_prev = MatRef::from_column_major_slice(
                    &prev[self.offsets[b - 1]..],
                    self.size(b - 1),
                    1,
                );
                let y = MatMut::from_column_major_slice_mut(&mut cur[..hi - lo], hi - lo, 1);
                let l = block(self.l_start[b - 1], hi - lo, self.size(b - 1));
                matmul(y, Accum::Add, l, y_prev, -1.0, Par::Seq);
            }
            let y = MatMut::from_column_major_slice_mut(&mut rhs[lo..hi], hi - lo, 1);
            let lu = block(self.d_start[b], hi - lo, hi - lo);
            let (forward, inverse) = &perms[b];
            solve_in_place_with_conj(
                lu,
                lu,
                PermRef::new_checked(forward, inverse, hi - lo),
                Conj::No,
                y,
                Par::Seq,
                MemStack::new(&mut buffer),
            );
        }
        // backward: x_b = y_b - X_b x_{b+1}
        for b in (0..nb.saturating_sub(1)).rev() {
            let (lo, hi) = (self.offsets[b], self.offsets[b + 1]);
            let (cur, next) = rhs.split_at_mut(hi);
            let x_next =
                MatRef::from_column_major_slice(&next[..self.size(b + 1)], self.size(b + 1), 1);
            let y = MatMut::from_column_major_slice_mut(&mut cur[lo..], hi - lo, 1);
            let x = block(self.u_start[b], hi - lo, self.size(b + 1));
            matmul(y, Accum::Add, x, x_next, -1.0, Par::Seq);
        }
    }

    /// Solve with the block `LDLᵀ` of [`BlockLayout::factorise_symmetric`]:
    /// `u_b = L_b^{-1} (r_b - W_{b-1}^T u_{b-1})` forward, then
    /// `x_b = L_b^{-T} (D_b^{-1} u_b - W_b x_{b+1})` backward.
    fn solve_symmetric(&self, storage: &[f64], rhs: &mut [f64]) {
        let nb = self.blocks();
        let block = |start: usize, rows: usize, cols: usize| -> MatRef<'_, f64> {
            MatRef::from_column_major_slice(&storage[start..start + rows * cols], rows, cols)
        };
        for b in 0..nb {
            let (lo, hi) = (self.offsets[b], self.offsets[b + 1]);
            let m = hi - lo;
            let (prev, cur) = rhs.split_at_mut(lo);
            let mut u = MatMut::from_column_major_slice_mut(&mut cur[..m], m, 1);
            if b > 0 {
                let mp = self.size(b - 1);
                let u_prev = MatRef::from_column_major_slice(&prev[self.offsets[b - 1]..], mp, 1);
                let w = block(self.u_start[b - 1], mp, m);
                matmul(
                    u.as_mut(),
                    Accum::Add,
                    w.transpose(),
                    u_prev,
                    -1.0,
                    Par::Seq,
                );
            }
            solve_unit_lower_triangular_in_place(block(self.d_start[b], m, m), u, Par::Seq);
        }
        for b in (0..nb).rev() {
            let (lo, hi) = (self.offsets[b], self.offsets[b + 1]);
            let m = hi - lo;
            let ld = block(self.d_start[b], m, m);
            let (cur, next) = rhs.split_at_mut(hi);
            for (i, v) in cur[lo..].iter_mut().enumerate() {
                *v /= ld[(i, i)];
            }
            let mut x = MatMut::from_column_major_slice_mut(&mut cur[lo..], m, 1);
            if b + 1 < nb {
                let mn = self.size(b + 1);
                let x_next = MatRef::from_column_major_slice(&next[..mn], mn, 1);
                let w = block(self.u_start[b], m, mn);
                matmul(x.as_mut(), Accum::Add, w, x_next, -1.0, Par::Seq);
            }
            solve_unit_upper_triangular_in_place(ld.transpose(), x, Par::Seq);
        }
    }
}

/// Assembly into the dense blocks: the k-th pushed value is added to its slot.
pub(crate) struct BlockScatter<'a> {
    map: &'a [u32],
    storage: &'a mut [f64],
    next: usize,
}

impl BlockScatter<'_> {
    /// Add the next value of the assembly order.
    #[inline]
    pub(crate) fn push(&mut self, v: f64) {
        self.storage[self.map[self.next] as usize] += v;
        self.next += 1;
    }

    /// Add the tangent `k` of an element with global slots `slots` (column-major,
    /// `slots.len()` square): its entries between free slots, row by row, as that many
    /// [`BlockScatter::push`]es would.
    #[inline]
    pub(crate) fn push_element(&mut self, slots: &[Option<usize>], k: &[f64]) {
        let n = slots.len();
        let free = slots.iter().filter(|s| s.is_some()).count();
        let map = &self.map[self.next..self.next + free * free];
        self.next += free * free;
        if free == n {
            for (a, row) in map.chunks_exact(n).enumerate() {
                for (b, slot) in row.iter().enumerate() {
                    self.storage[*slot as usize] += k[a + n * b];
                }
            }
            return;
        }
        let mut slot = map.iter();
        for (a, ga) in slots.iter().enumerate() {
            if ga.is_none() {
                continue;
            }
            for (b, gb) in slots.iter().enumerate() {
                if gb.is_some()
                    && let Some(s) = slot.next()
                {
                    self.storage[*s as usize] += k[a + n * b];
                }
            }
        }
    }

    /// Add values in assembly order.
    pub(crate) fn extend(&mut self, values: &[f64]) {
        for v in values {
            self.push(*v);
        }
    }
}

/// Which factorisation the storage holds (the factors themselves are in the storage that
/// [`BlockLayout::factorise`] or [`BlockLayout::factorise_symmetric`] worked on).
#[derive(Debug, Clone)]
pub(crate) enum BlockFactor {
    /// Block LU of `J`, with the row permutations (forward, inverse) of the LU of each Schur
    /// complement.
    Lu {
        perms: Vec<(Vec<usize>, Vec<usize>)>,
    },
    /// Block `LDLᵀ` of `(J + Jᵀ)/2`.
    Ldlt,
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;
    use faer::linalg::solvers::{PartialPivLu, SolveCore};

    /// Blocks of the test matrices.
    const OFFSETS: [usize; 5] = [0, 3, 7, 9, 12];
    const N: usize = 12;

    fn block_of(g: usize) -> usize {
        OFFSETS.iter().rposition(|o| *o <= g).unwrap()
    }

    /// Every entry of the block-tridiagonal pattern, `copies` times in a row, with uniform
    /// values from `seed`.
    fn random_pattern(seed: u64, copies: usize) -> (Vec<(usize, usize)>, Vec<f64>) {
        let mut rnd = crate::testing::uniform(seed);
        let mut entries = Vec::new();
        let mut values = Vec::new();
        for r in 0..N {
            for c in 0..N {
                if block_of(r).abs_diff(block_of(c)) <= 1 {
                    for _ in 0..copies {
                        entries.push((r, c));
                        values.push(rnd());
                    }
                }
            }
        }
        (entries, values)
    }

    /// Largest difference between `x` and the dense LU solution of `dense y = b`.
    fn dense_error(dense: &Mat<f64>, b: &[f64], x: &[f64]) -> f64 {
        let mut y = Mat::<f64>::from_fn(N, 1, |i, _| b[i]);
        PartialPivLu::new(dense.as_ref()).solve_in_place_with_conj(Conj::No, y.as_mut());
        (0..N).map(|i| (x[i] - y[(i, 0)]).abs()).fold(0.0, f64::max)
    }

    /// The block Thomas solve agrees with a dense LU solve of the same (diagonally dominant,
    /// unsymmetric) block-tridiagonal matrix given as duplicated pattern entries.
    #[test]
    fn block_thomas_matches_dense_lu() {
        // two duplicates per entry, summed by the assembly
        let (entries, mut values) = random_pattern(12345, 2);
        let mut dense = Mat::<f64>::zeros(N, N);
        for (&(r, c), v) in entries.iter().zip(values.iter_mut()) {
            if r == c {
                *v += 4.0;
            }
            dense[(r, c)] += *v;
        }
        let layout = BlockLayout::new(OFFSETS.to_vec(), &entries).unwrap();
        let mut storage = Vec::new();
        layout.scatter(&mut storage).extend(&values);
        let factor = layout.factorise(&mut storage);
        let b: Vec<f64> = (0..N).map(|i| (i as f64).sin()).collect();
        let mut x = b.clone();
        layout.solve(&factor, &storage, &mut x);
        let err = dense_error(&dense, &b, &x);
        assert!(err < 1e-13, "block solve differs from dense LU by {err:e}");
        // an entry coupling blocks 0 and 2 is not block tridiagonal
        assert!(BlockLayout::new(OFFSETS.to_vec(), &[(0, 8)]).is_none());
    }

    /// The block LDLᵀ solve agrees with a dense LU solve of the symmetric part of the same
    /// unsymmetric block-tridiagonal matrix, indefinite included; a zero pivot (a block whose
    /// symmetric part needs pivoting) makes it give up.
    #[test]
    fn block_ldlt_solves_the_symmetric_part() {
        let (entries, values) = random_pattern(777, 1);
        let layout = BlockLayout::new(OFFSETS.to_vec(), &entries).unwrap();
        let b: Vec<f64> = (0..N).map(|i| (1.3 * i as f64).cos()).collect();
        // dominant diagonals, negative in blocks 1 and 3: indefinite
        for sign in [1.0, -1.0] {
            let mut vals = values.clone();
            let mut dense = Mat::<f64>::zeros(N, N);
            for (k, &(r, c)) in entries.iter().enumerate() {
                if r == c {
                    vals[k] += if sign < 0.0 && block_of(r) % 2 == 1 {
                        -6.0
                    } else {
                        6.0
                    };
                }
                dense[(r, c)] += 0.5 * vals[k];
                dense[(c, r)] += 0.5 * vals[k];
            }
            let mut storage = Vec::new();
            layout.scatter(&mut storage).extend(&vals);
            let factor = layout.factorise_symmetric(&mut storage).unwrap();
            let mut x = b.clone();
            layout.solve(&factor, &storage, &mut x);
            let err = dense_error(&dense, &b, &x);
            assert!(
                err < 1e-13,
                "block LDLᵀ differs from dense LU by {err:e} ({sign})"
            );
        }
        // a block [[0, 1], [1, 0]] in the symmetric part: no pivot-free LDLᵀ
        let mut vals = values.clone();
        for (k, &(r, c)) in entries.iter().enumerate() {
            vals[k] = match (r, c) {
                (7, 7) | (8, 8) => 0.0,
                (7, 8) | (8, 7) => 1.0,
                // uncoupled from block 1, so that the Schur complement is that block
                _ if block_of(r) == 1 && block_of(c) == 2
                    || block_of(r) == 2 && block_of(c) == 1 =>
                {
                    0.0
                }
                _ if r == c => vals[k] + 6.0,
                _ => vals[k],
            };
        }
        let mut storage = Vec::new();
        layout.scatter(&mut storage).extend(&vals);
        assert!(layout.factorise_symmetric(&mut storage).is_none());
    }
}
