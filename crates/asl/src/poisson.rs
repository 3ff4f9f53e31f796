//! Fast solver for x-line operators that are diagonal in the periodic directions.
//!
//! Section 4.1 of the paper: "the pressure correction is computed by an FFT-based fast Poisson
//! solver". On the background grid the discrete operators of the projection step have the form
//!
//! $$ l_i u_{i-1} + d_i u_i + r_i u_{i+1} - s_i (\delta_{yy} + \delta_{zz}) u_i = f_i , $$
//!
//! with coefficients that depend on the depth index `i` only (the viscosity jumps at the
//! interface, the spacing changes between the layers). A real FFT along z and a complex FFT along
//! y diagonalise $-(\delta_{yy} + \delta_{zz})$ with eigenvalues $\kappa_m \ge 0$; each Fourier
//! mode then needs one tridiagonal (Thomas) solve along x. The same machinery solves the Poisson
//! equation of the projection and the implicit Crank-Nicolson diffusion of each velocity
//! component, viscosity jump included.
//!
//! Parallelism: the transforms run with rayon over x-planes, the tridiagonal solves over chunks of
//! modes. All FFT plans, spectral buffers and per-thread scratch are made once in
//! [`SpectralLineSolver::new`]; a solve allocates nothing.

use crate::field::Field;
use crate::grid::{CartesianGrid, Center, Location};
use rayon::prelude::*;
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::{Arc, Mutex};

/// Modes per task of the tridiagonal phase (fits a chunk of 140 planes in L2 cache).
const MODE_CHUNK: usize = 64;

/// Coefficients of an x-line operator (see the module documentation): row `i` reads
/// `lower[i] u[i-1] + (diag[i] + shift[i] * kappa) u[i] + upper[i] u[i+1]` for a Fourier mode with
/// eigenvalue `kappa` of $-(\delta_{yy}+\delta_{zz})$.
#[derive(Debug, Clone, PartialEq)]
pub struct XLineOperator {
    /// Sub-diagonal (`lower[0]` unused).
    pub lower: Vec<f64>,
    /// Diagonal.
    pub diag: Vec<f64>,
    /// Super-diagonal (`upper[n-1]` unused).
    pub upper: Vec<f64>,
    /// Coefficient of $\kappa_m$ on the diagonal.
    pub shift: Vec<f64>,
    /// The mean mode ($\kappa = 0$) is singular (pure Neumann): pin its first entry to zero.
    pub pin_mean_mode: bool,
}

impl XLineOperator {
    /// Number of rows (x-planes of the field it acts on).
    pub fn len(&self) -> usize {
        self.diag.len()
    }
    /// True for an operator without rows.
    pub fn is_empty(&self) -> bool {
        self.diag.is_empty()
    }

    /// The cell-centred Laplacian $\nabla_h \cdot \nabla_h$ with homogeneous Neumann conditions at
    /// both x-boundaries (the Poisson operator of the projection, eq. 13).
    pub fn neumann_laplacian(grid: &CartesianGrid) -> Self {
        let nx = grid.nx();
        let mut op = Self {
            lower: vec![0.0; nx],
            diag: vec![0.0; nx],
            upper: vec![0.0; nx],
            shift: vec![-1.0; nx],
            pin_mean_mode: true,
        };
        for i in 0..nx {
            let h = grid.dx(i);
            if i > 0 {
                op.lower[i] = 1.0 / (grid.dx_centres(i) * h);
            }
            if i + 1 < nx {
                op.upper[i] = 1.0 / (grid.dx_centres(i + 1) * h);
            }
            op.diag[i] = -(op.lower[i] + op.upper[i]);
        }
        op
    }

    /// Applies the operator in physical space: `out = A u` (periodic differences in y, z).
    pub fn apply<L: Location>(&self, u: &Field<L>, dy: f64, dz: f64, out: &mut Field<L>) {
        let [np, ny, nz] = u.shape();
        assert_eq!(np, self.len(), "operator and field sizes differ");
        let (cy, cz) = (1.0 / (dy * dy), 1.0 / (dz * dz));
        out.data_mut()
            .par_chunks_mut(ny * nz)
            .enumerate()
            .for_each(|(i, o)| {
                let c = u.plane(i);
                let l = if i > 0 { self.lower[i] } else { 0.0 };
                let r = if i + 1 < np { self.upper[i] } else { 0.0 };
                let below = if i > 0 { u.plane(i - 1) } else { c };
                let above = if i + 1 < np { u.plane(i + 1) } else { c };
                for j in 0..ny {
                    let jm = if j == 0 { ny - 1 } else { j - 1 };
                    let jp = if j + 1 == ny { 0 } else { j + 1 };
                    pulp::Arch::new().dispatch(ApplyRow {
                        out: &mut o[j * nz..(j + 1) * nz],
                        rows: [
                            &c[j * nz..(j + 1) * nz],
                            &c[jm * nz..(jm + 1) * nz],
                            &c[jp * nz..(jp + 1) * nz],
                            &below[j * nz..(j + 1) * nz],
                            &above[j * nz..(j + 1) * nz],
                        ],
                        coefficients: [l, self.diag[i], r, self.shift[i], cy, cz],
                    });
                }
            });
    }
}

/// One row (fixed x-plane and y-index) of [`XLineOperator::apply`], as a pulp operation so that
/// the loop along z is compiled for the instruction set found at run time.
struct ApplyRow<'a> {
    out: &'a mut [f64],
    /// Rows `(j)`, `(j-1)`, `(j+1)` of the plane and row `j` of the planes below and above.
    rows: [&'a [f64]; 5],
    /// `lower, diag, upper, shift, 1/dy^2, 1/dz^2`.
    coefficients: [f64; 6],
}

impl pulp::WithSimd for ApplyRow<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let [c, ym, yp, xm, xp] = self.rows;
        let [l, d, r, s, cy, cz] = self.coefficients;
        let nz = self.out.len();
        let point = |k: usize, km: usize, kp: usize| {
            let lap_yz = cy * (ym[k] - 2.0 * c[k] + yp[k]) + cz * (c[km] - 2.0 * c[k] + c[kp]);
            d * c[k] - s * lap_yz + l * xm[k] + r * xp[k]
        };
        if nz < 3 {
            for k in 0..nz {
                self.out[k] = point(k, (k + nz - 1) % nz, (k + 1) % nz);
            }
            return;
        }
        self.out[0] = point(0, nz - 1, 1);
        for k in 1..nz - 1 {
            self.out[k] = point(k, k - 1, k + 1);
        }
        self.out[nz - 1] = point(nz - 1, nz - 2, 0);
    }
}

/// Per-thread work space of the plane transforms.
struct PlaneScratch {
    row: Vec<f64>,
    plane: Vec<Complex<f64>>,
    transposed: Vec<Complex<f64>>,
    fft: Vec<Complex<f64>>,
}

/// FFT (y, z) + tridiagonal (x) solver for [`XLineOperator`]s on one grid.
pub struct SpectralLineSolver {
    ny: usize,
    nz: usize,
    nzc: usize,
    max_planes: usize,
    r2c: Arc<dyn RealToComplex<f64>>,
    c2r: Arc<dyn ComplexToReal<f64>>,
    fft_y: Arc<dyn Fft<f64>>,
    ifft_y: Arc<dyn Fft<f64>>,
    /// Eigenvalue of $-(\delta_{yy}+\delta_{zz})$ of mode `m = kc * ny + j`.
    kappa: Vec<f64>,
    /// Plane-major spectrum `[i][m]`.
    spectral: Vec<Complex<f64>>,
    /// Chunk-major spectrum `[chunk][i][m in chunk]` (solution of the tridiagonal phase).
    chunked: Vec<Complex<f64>>,
    /// Modified super-diagonal of the Thomas algorithm, chunk-major.
    cprime: Vec<f64>,
    pool: Vec<Mutex<PlaneScratch>>,
}

impl std::fmt::Debug for SpectralLineSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpectralLineSolver")
            .field("ny", &self.ny)
            .field("nz", &self.nz)
            .field("max_planes", &self.max_planes)
            .finish_non_exhaustive()
    }
}

impl SpectralLineSolver {
    /// Plans the FFTs and allocates all buffers for fields of up to `max_planes` x-planes of
    /// `ny x nz` entries with periodic spacings `dy`, `dz` \[m\].
    pub fn new(max_planes: usize, ny: usize, nz: usize, dy: f64, dz: f64) -> Self {
        let nzc = nz / 2 + 1;
        let nm = ny * nzc;
        let mut rp = RealFftPlanner::<f64>::new();
        let r2c = rp.plan_fft_forward(nz);
        let c2r = rp.plan_fft_inverse(nz);
        let mut cp = FftPlanner::<f64>::new();
        let fft_y = cp.plan_fft_forward(ny);
        let ifft_y = cp.plan_fft_inverse(ny);
        let kappa = (0..nm)
            .map(|m| {
                let (kc, j) = (m / ny, m % ny);
                let ey = 2.0 - 2.0 * (2.0 * std::f64::consts::PI * j as f64 / ny as f64).cos();
                let ez = 2.0 - 2.0 * (2.0 * std::f64::consts::PI * kc as f64 / nz as f64).cos();
                ey / (dy * dy) + ez / (dz * dz)
            })
            .collect();
        let fft_len = fft_y
            .get_inplace_scratch_len()
            .max(ifft_y.get_inplace_scratch_len())
            .max(r2c.get_scratch_len())
            .max(c2r.get_scratch_len())
            .max(1);
        let threads = rayon::current_num_threads().max(1);
        let pool = (0..threads)
            .map(|_| {
                Mutex::new(PlaneScratch {
                    row: vec![0.0; nz],
                    plane: vec![Complex::default(); nm],
                    transposed: vec![Complex::default(); nm],
                    fft: vec![Complex::default(); fft_len],
                })
            })
            .collect();
        Self {
            ny,
            nz,
            nzc,
            max_planes,
            r2c,
            c2r,
            fft_y,
            ifft_y,
            kappa,
            spectral: vec![Complex::default(); max_planes * nm],
            chunked: vec![Complex::default(); max_planes * nm],
            cprime: vec![0.0; max_planes * nm],
            pool,
        }
    }

    /// Solver sized for every field of `grid` (x-faces included).
    pub fn for_grid(grid: &CartesianGrid) -> Self {
        Self::new(grid.nx() + 1, grid.ny(), grid.nz(), grid.dy(), grid.dz())
    }

    /// Number of Fourier modes per x-plane.
    pub fn modes(&self) -> usize {
        self.ny * self.nzc
    }

    /// Bytes held by the solver's buffers (spectra, Thomas coefficients, scratch).
    pub fn memory_bytes(&self) -> usize {
        let c = std::mem::size_of::<Complex<f64>>();
        let per_thread = self.nz * 8 + 2 * self.modes() * c;
        self.spectral.len() * c
            + self.chunked.len() * c
            + self.cprime.len() * 8
            + self.pool.len() * per_thread
    }

    /// Solves `op u = rhs` exactly (to round-off) for `u`.
    ///
    /// # Panics
    /// If the field shape does not match the operator or the solver (a programming error).
    pub fn solve<L: Location>(&mut self, op: &XLineOperator, rhs: &Field<L>, out: &mut Field<L>) {
        let [np, ny, nz] = rhs.shape();
        assert!(
            np == op.len() && np <= self.max_planes && ny == self.ny && nz == self.nz,
            "field {:?} does not fit the solver ({} planes of {}x{})",
            rhs.shape(),
            self.max_planes,
            self.ny,
            self.nz
        );
        assert_eq!(out.shape(), rhs.shape(), "output shape differs");
        let nm = self.modes();
        let nzc = self.nzc;
        let pool = &self.pool;
        let scratch = || {
            let t = rayon::current_thread_index().unwrap_or(0) % pool.len();
            pool[t].lock().unwrap_or_else(|e| e.into_inner())
        };

        // Phase 1: forward transform of every x-plane (real FFT along z, complex along y).
        let (r2c, fft_y) = (&self.r2c, &self.fft_y);
        self.spectral[..np * nm]
            .par_chunks_mut(nm)
            .zip(rhs.data().par_chunks(ny * nz))
            .for_each(|(spec, src)| {
                let mut guard = scratch();
                let PlaneScratch {
                    row, plane, fft, ..
                } = &mut *guard;
                for j in 0..ny {
                    row.copy_from_slice(&src[j * nz..(j + 1) * nz]);
                    r2c.process_with_scratch(row, &mut plane[j * nzc..(j + 1) * nzc], fft)
                        .expect("real FFT lengths are fixed at plan time");
                }
                for j in 0..ny {
                    for kc in 0..nzc {
                        spec[kc * ny + j] = plane[j * nzc + kc];
                    }
                }
                fft_y.process_with_scratch(spec, fft);
            });

        // Phase 2: one Thomas solve along x per mode, chunks of modes in parallel.
        let spectral = &self.spectral;
        let kappa = &self.kappa;
        let chunk_stride = MODE_CHUNK * np;
        self.chunked[..np * nm]
            .par_chunks_mut(chunk_stride)
            .zip(self.cprime[..np * nm].par_chunks_mut(chunk_stride))
            .enumerate()
            .for_each(|(c, (x, cp))| {
                let m0 = c * MODE_CHUNK;
                let len = x.len() / np;
                let kap = &kappa[m0..m0 + len];
                for i in 0..np {
                    let src = &spectral[i * nm + m0..i * nm + m0 + len];
                    let (l, d, u, s) = (op.lower[i], op.diag[i], op.upper[i], op.shift[i]);
                    if i == 0 {
                        for e in 0..len {
                            let inv = 1.0 / (d + s * kap[e]);
                            cp[e] = u * inv;
                            x[e] = src[e] * inv;
                        }
                        if op.pin_mean_mode && m0 == 0 {
                            cp[0] = 0.0;
                            x[0] = Complex::default();
                        }
                    } else {
                        let (prev, cur) = x[(i - 1) * len..(i + 1) * len].split_at_mut(len);
                        let (cprev, ccur) = cp[(i - 1) * len..(i + 1) * len].split_at_mut(len);
                        for e in 0..len {
                            let inv = 1.0 / (d + s * kap[e] - l * cprev[e]);
                            ccur[e] = u * inv;
                            cur[e] = (src[e] - prev[e] * l) * inv;
                        }
                    }
                }
                for i in (0..np - 1).rev() {
                    let (cur, next) = x[i * len..(i + 2) * len].split_at_mut(len);
                    let c = &cp[i * len..(i + 1) * len];
                    for e in 0..len {
                        cur[e] -= next[e] * c[e];
                    }
                }
            });

        // Phase 3: inverse transform of every x-plane.
        let (c2r, ifft_y) = (&self.c2r, &self.ifft_y);
        let chunked = &self.chunked;
        let norm = 1.0 / (ny * nz) as f64;
        let even = nz % 2 == 0;
        out.data_mut()
            .par_chunks_mut(ny * nz)
            .enumerate()
            .for_each(|(i, dst)| {
                let mut guard = scratch();
                let PlaneScratch {
                    row,
                    plane,
                    transposed,
                    fft,
                } = &mut *guard;
                let mut m0 = 0;
                while m0 < nm {
                    let len = MODE_CHUNK.min(nm - m0);
                    let base = m0 * np + i * len;
                    plane[m0..m0 + len].copy_from_slice(&chunked[base..base + len]);
                    m0 += len;
                }
                ifft_y.process_with_scratch(plane, fft);
                for kc in 0..nzc {
                    for j in 0..ny {
                        transposed[j * nzc + kc] = plane[kc * ny + j];
                    }
                }
                for j in 0..ny {
                    let spec = &mut transposed[j * nzc..(j + 1) * nzc];
                    spec[0].im = 0.0;
                    if even {
                        spec[nzc - 1].im = 0.0;
                    }
                    c2r.process_with_scratch(spec, row, fft)
                        .expect("real FFT lengths are fixed at plan time");
                    for (d, r) in dst[j * nz..(j + 1) * nz].iter_mut().zip(row.iter()) {
                        *d = r * norm;
                    }
                }
            });
    }
}

/// The pressure-correction solver of the projection (Section 4.1):
/// $\nabla_h \cdot \nabla_h \phi = f$ with $\partial\phi/\partial x = 0$ at x = 0 and at the top,
/// periodic in y and z. The solution has zero value in the first entry of the mean mode; `f` must
/// have zero volume-weighted mean (true for a divergence with no net boundary flux).
#[derive(Debug)]
pub struct PoissonSolver {
    spectral: SpectralLineSolver,
    laplacian: XLineOperator,
}

impl PoissonSolver {
    /// Plans the solver for `grid`.
    pub fn new(grid: &CartesianGrid) -> Self {
        Self {
            spectral: SpectralLineSolver::for_grid(grid),
            laplacian: XLineOperator::neumann_laplacian(grid),
        }
    }
    /// Solves $\nabla_h^2 \phi = f$.
    pub fn solve(&mut self, rhs: &Field<Center>, phi: &mut Field<Center>) {
        self.spectral.solve(&self.laplacian, rhs, phi);
    }
    /// The discrete Laplacian.
    pub fn laplacian(&self) -> &XLineOperator {
        &self.laplacian
    }
    /// The underlying FFT/tridiagonal solver (shared with the implicit diffusion).
    pub fn spectral_mut(&mut self) -> &mut SpectralLineSolver {
        &mut self.spectral
    }
    /// Bytes of work space.
    pub fn memory_bytes(&self) -> usize {
        self.spectral.memory_bytes()
    }
}
