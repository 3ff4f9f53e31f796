//! Upper-convected Maxwell stress of the mucus (Sections 3.1.6, 3.3.2 and 4.2).
//!
//! $$ \tau_t + (\vec v\cdot\nabla)\tau - (\nabla\vec v)^T\tau - \tau\nabla\vec v
//!    = \frac{1}{\lambda}\left(2\mu_p \mathbf D - \tau\right) $$
//!
//! The paper prints the right-hand side as $2\mu_p\mathbf D - \tau/\lambda$ with
//! $\mu_p = 10^{-3}$ Pa s; for that to be dimensionally consistent the factor of $\mathbf D$ must be
//! the elastic modulus $G = \mu_p/\lambda$, i.e. the standard UCM model with polymer viscosity
//! $\mu_p$, which is what is solved here (steady shear stress $\mu_p\dot\gamma$).
//!
//! Time integration: splitting into a source step `S` and an advection step `A`, applied as
//! `S(dt) A(dt)` and `A'(dt) S(dt)` on alternate calls of [`ViscoelasticStress::advance`]
//! (`A'` sweeps the directions in reverse order), so two consecutive steps form a symmetric,
//! second-order (Strang) composition with one source evaluation per step.
//! * `A`: advection $\tau_t + (\vec v\cdot\nabla)\tau = 0$ by LeVeque's wave-propagation method
//!   for the advective form (LeVeque 2002, Section 9.5), one dimension at a time with face
//!   velocities of the staggered grid as wave speeds, high-resolution corrections with a
//!   [`Limiter`]; the sweep order alternates between calls.
//! * `S`: the source $\tau' = L\tau + \tau L^T + (2\mu_p\mathbf D - \tau)/\lambda$ with the velocity
//!   gradient $L$ frozen: the relaxation towards $2\mu_p\mathbf D$ integrated exactly (stable for any
//!   $\Delta t/\lambda$) around an explicit midpoint step of the upper-convected terms (stable while
//!   $|L|\Delta t < 1$, which the CFL limit implies), itself Strang-split.

use crate::error::AslError;
use crate::field::{Field, SymmetricTensorField, VectorField};
use crate::grid::{CartesianGrid, Center};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::Mutex;

/// Parameters of the upper-convected Maxwell mucus (serde, unknown keys rejected).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaxwellParameters {
    /// Relaxation time $\lambda$ \[s\] (default: `3.0` s, 2% mucins, Section 3.1.6).
    pub relaxation_time: f64,
    /// Polymer viscosity $\mu_p$ \[Pa s\] (default: `1e-3` Pa s, Section 3.1.6).
    pub polymer_viscosity: f64,
}

impl Default for MaxwellParameters {
    fn default() -> Self {
        Self {
            relaxation_time: 3.0,
            polymer_viscosity: 1e-3,
        }
    }
}

impl MaxwellParameters {
    /// Elastic modulus $G = \mu_p/\lambda$ \[Pa\].
    pub fn modulus(&self) -> f64 {
        self.polymer_viscosity / self.relaxation_time
    }
}

/// Flux limiter of the high-resolution correction (LeVeque 2002, Section 6.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Limiter {
    /// No correction: first-order upwind.
    Upwind,
    /// minmod.
    Minmod,
    /// Roe's superbee.
    Superbee,
    /// van Leer.
    VanLeer,
    /// Monotonised central (default).
    #[default]
    MonotonizedCentral,
}

impl Limiter {
    /// The limited wave $\phi(\theta)\,W$ with $\theta = W_{\text{upwind}}/W$, in a
    /// division-free form (zero when the waves differ in sign).
    #[inline(always)]
    pub fn limited_wave(self, w: f64, upwind: f64) -> f64 {
        // Written as selects (plain `minpd`/`maxpd`, no NaN handling) so that the wave loops
        // vectorise; a NaN is caught by the check after the step.
        let same_sign = w * upwind > 0.0;
        let (a, b) = (w.abs(), upwind.abs());
        let magnitude = match self {
            Limiter::Upwind => 0.0,
            Limiter::Minmod => fmin(a, b),
            Limiter::Superbee => fmax(fmin(2.0 * a, b), fmin(a, 2.0 * b)),
            Limiter::VanLeer => 2.0 * a * b / fmax(a + b, f64::MIN_POSITIVE),
            Limiter::MonotonizedCentral => fmin(fmin(0.5 * (a + b), 2.0 * a), 2.0 * b),
        };
        if same_sign {
            magnitude.copysign(w)
        } else {
            0.0
        }
    }

    /// Limiter function $\phi(\theta)$.
    #[inline]
    pub fn phi(self, t: f64) -> f64 {
        match self {
            Limiter::Upwind => 0.0,
            Limiter::Minmod => t.clamp(0.0, 1.0),
            Limiter::Superbee => 0.0f64.max((2.0 * t).min(1.0)).max(t.min(2.0)),
            Limiter::VanLeer => (t + t.abs()) / (1.0 + t.abs()),
            Limiter::MonotonizedCentral => 0.0f64.max(((1.0 + t) / 2.0).min(2.0).min(2.0 * t)),
        }
    }
}

/// Minimum without NaN propagation rules (compiles to one `minpd`).
#[inline(always)]
fn fmin(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}
/// Maximum without NaN propagation rules (compiles to one `maxpd`).
#[inline(always)]
fn fmax(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// Closure of the stress at the PCL/mucus interface (Section 4.2): the extra stress carries the
/// share `share` of the tangential traction, $\tau\cdot\mathbf t = \theta\,\sigma_1\cdot\mathbf t$, and no
/// normal stress, $\tau_{xx} = 0$. The traction is the full one,
/// $\sigma_1\cdot\mathbf t = \mu_1(\partial_x v_t + \partial_t v_x)
/// = (\Delta v_t + h_c\,\partial_t v_x)/(R_1 + R_2)$ with the two resistances below.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterfaceClosure {
    /// Polymer share $\theta$ of the tangential traction (paper: 1/2).
    pub share: f64,
    /// $h_1/(2\mu_1)$ of the last PCL cell \[m/(Pa s)\].
    pub resistance_pcl: f64,
    /// $(1-\theta)h_2/(2\mu_s)$ of the first mucus cell \[m/(Pa s)\].
    pub resistance_mucus: f64,
}

/// One wave-propagation update of a line of cells (advective form):
/// `q` holds the rows `m-2 ..= m+2`, `s_l`/`s_r` the speeds at the faces `m-1/2`, `m+1/2`.
#[allow(clippy::too_many_arguments)]
#[inline]
fn wave_kernel(
    q: [&[f64]; 5],
    s_l: &[f64],
    s_r: &[f64],
    nu_cell: f64,
    nu_l: f64,
    nu_r: f64,
    limiter: Limiter,
    out: &mut [f64],
) {
    pulp::Arch::new().dispatch(WaveOp {
        q,
        s_l,
        s_r,
        nu: [nu_cell, nu_l, nu_r],
        limiter,
        out,
    });
}

/// The arguments of [`wave_kernel`] as a pulp operation: `with_simd` is inlined into a function
/// compiled for the best instruction set found at run time (AVX2/FMA, AVX-512), so the wave loop
/// vectorises beyond the x86-64 baseline.
struct WaveOp<'a> {
    q: [&'a [f64]; 5],
    s_l: &'a [f64],
    s_r: &'a [f64],
    nu: [f64; 3],
    limiter: Limiter,
    out: &'a mut [f64],
}

impl pulp::WithSimd for WaveOp<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let Self {
            q,
            s_l,
            s_r,
            nu,
            limiter,
            out,
        } = self;
        // One monomorphised loop per limiter.
        match limiter {
            Limiter::Upwind => wave_line(q, s_l, s_r, nu, out, |_, _| 0.0),
            Limiter::Minmod => wave_line(q, s_l, s_r, nu, out, |w, u| {
                Limiter::Minmod.limited_wave(w, u)
            }),
            Limiter::Superbee => wave_line(q, s_l, s_r, nu, out, |w, u| {
                Limiter::Superbee.limited_wave(w, u)
            }),
            Limiter::VanLeer => wave_line(q, s_l, s_r, nu, out, |w, u| {
                Limiter::VanLeer.limited_wave(w, u)
            }),
            Limiter::MonotonizedCentral => wave_line(q, s_l, s_r, nu, out, |w, u| {
                Limiter::MonotonizedCentral.limited_wave(w, u)
            }),
        }
    }
}

/// [`wave_kernel`] for one limiter, given as the limited wave $\phi(\theta) W$ as a function
/// of the wave $W$ and the upwind wave (division-free form of LeVeque's limiters).
#[inline(always)]
fn wave_line(
    q: [&[f64]; 5],
    s_l: &[f64],
    s_r: &[f64],
    [nu_cell, nu_l, nu_r]: [f64; 3],
    out: &mut [f64],
    limited: impl Fn(f64, f64) -> f64,
) {
    let n = out.len();
    let (q0s, q1s, q2s, q3s, q4s) = (&q[0][..n], &q[1][..n], &q[2][..n], &q[3][..n], &q[4][..n]);
    let (s_l, s_r) = (&s_l[..n], &s_r[..n]);
    let corr = |s: f64, w: f64, w_up: f64, nu: f64| -> f64 {
        let a = s.abs();
        0.5 * a * (1.0 - nu * a) * limited(w, w_up)
    };
    for e in 0..n {
        let (qmm, qm, q0, qp, qpp) = (q0s[e], q1s[e], q2s[e], q3s[e], q4s[e]);
        let (wl, wr) = (q0 - qm, qp - q0);
        let (sl, sr) = (s_l[e], s_r[e]);
        let fluct = fmax(sl, 0.0) * wl + fmin(sr, 0.0) * wr;
        let fl = corr(sl, wl, if sl >= 0.0 { qm - qmm } else { wr }, nu_l);
        let fr = corr(sr, wr, if sr >= 0.0 { wl } else { qpp - qp }, nu_r);
        out[e] = q0 - nu_cell * (fluct + fr - fl);
    }
}

/// The viscoelastic extra stress on the mucus cells and its integrator.
#[derive(Debug)]
pub struct ViscoelasticStress {
    params: MaxwellParameters,
    limiter: Limiter,
    offset: usize,
    stress: SymmetricTensorField,
    scratch: Field<Center>,
    ghost: Vec<f64>,
    zeros: Vec<f64>,
    pads: Vec<Mutex<(Vec<f64>, Vec<f64>)>>,
    interface: Option<InterfaceClosure>,
    reverse_sweeps: bool,
}

/// Velocity gradient $L_{ab} = \partial_b v_a$ \[1/s\] at the centre of cell `[i, j, k]`.
///
/// x-derivatives of the tangential components use cells `first_cell..nx` only (one-sided next
/// to that bound): across the PCL/mucus interface the slope jumps with the viscosity ratio.
pub fn velocity_gradient(
    grid: &CartesianGrid,
    v: &VectorField,
    [i, j, k]: [usize; 3],
    first_cell: usize,
) -> [[f64; 3]; 3] {
    GradientStencil::new(grid, v, i, first_cell).at(j, k)
}

/// The slices of one x-plane that the centred velocity gradient reads (no index arithmetic
/// beyond neighbour selection in the hot loop).
struct GradientStencil<'a> {
    ux: [&'a [f64]; 2],
    uy: [&'a [f64]; 3],
    uz: [&'a [f64]; 3],
    ny: usize,
    nz: usize,
    idx: f64,
    ihx: f64,
    idy: f64,
    idz: f64,
}

impl<'a> GradientStencil<'a> {
    fn new(grid: &CartesianGrid, v: &'a VectorField, i: usize, first_cell: usize) -> Self {
        let nx = grid.nx();
        let im = i.saturating_sub(1).max(first_cell.min(i));
        let ip = (i + 1).min(nx - 1);
        let hx = grid.x_centre(ip) - grid.x_centre(im);
        Self {
            ux: [v.x.plane(i), v.x.plane(i + 1)],
            uy: [v.y.plane(im), v.y.plane(i), v.y.plane(ip)],
            uz: [v.z.plane(im), v.z.plane(i), v.z.plane(ip)],
            ny: grid.ny(),
            nz: grid.nz(),
            idx: 1.0 / grid.dx(i),
            ihx: if hx > 0.0 { 1.0 / hx } else { 0.0 },
            idy: 1.0 / grid.dy(),
            idz: 1.0 / grid.dz(),
        }
    }

    #[inline(always)]
    fn at(&self, j: usize, k: usize) -> [[f64; 3]; 3] {
        let (ny, nz) = (self.ny, self.nz);
        let jm = if j == 0 { ny - 1 } else { j - 1 };
        let jp = if j + 1 == ny { 0 } else { j + 1 };
        let km = if k == 0 { nz - 1 } else { k - 1 };
        let kp = if k + 1 == nz { 0 } else { k + 1 };
        let n = j * nz + k;
        let [x0, x1] = self.ux;
        let cx = |m: usize| 0.5 * (x0[m] + x1[m]);
        let cy = |p: &[f64], j: usize, k: usize| {
            0.5 * (p[j * nz + k] + p[if j + 1 == ny { k } else { (j + 1) * nz + k }])
        };
        let cz = |p: &[f64], j: usize, k: usize| {
            0.5 * (p[j * nz + k] + p[j * nz + if k + 1 == nz { 0 } else { k + 1 }])
        };
        let (y0, z0) = (self.uy[1], self.uz[1]);
        let (hy, hz) = (0.5 * self.idy, 0.5 * self.idz);
        [
            [
                (x1[n] - x0[n]) * self.idx,
                (cx(jp * nz + k) - cx(jm * nz + k)) * hy,
                (cx(j * nz + kp) - cx(j * nz + km)) * hz,
            ],
            [
                (cy(self.uy[2], j, k) - cy(self.uy[0], j, k)) * self.ihx,
                (y0[jp * nz + k] - y0[n]) * self.idy,
                (cy(y0, j, kp) - cy(y0, j, km)) * hz,
            ],
            [
                (cz(self.uz[2], j, k) - cz(self.uz[0], j, k)) * self.ihx,
                (cz(z0, jp, k) - cz(z0, jm, k)) * hy,
                (z0[j * nz + kp] - z0[n]) * self.idz,
            ],
        ]
    }
}

/// The source step of one x-plane of mucus cells as a pulp operation (compiled for the
/// instruction set found at run time, like [`WaveOp`]).
struct SourcePlane<'a, 'b> {
    stencil: GradientStencil<'a>,
    tau: [&'b mut [f64]; 6],
    mu_p: f64,
    decay: f64,
    h: f64,
}

impl pulp::WithSimd for SourcePlane<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let Self {
            stencil,
            tau: [a, b, c, d, e, f],
            mu_p,
            decay,
            h,
        } = self;
        let (ny, nz) = (stencil.ny, stencil.nz);
        for j in 0..ny {
            for k in 0..nz {
                let n = j * nz + k;
                let l = stencil.at(j, k);
                let t = source_step([a[n], b[n], c[n], d[n], e[n], f[n]], &l, mu_p, decay, h);
                a[n] = t[0];
                b[n] = t[1];
                c[n] = t[2];
                d[n] = t[3];
                e[n] = t[4];
                f[n] = t[5];
            }
        }
    }
}

/// Runs `point(k, k - 1, k + 1)` over a periodic row of length `nz`, with the wrap-around only
/// at the two ends so that the interior loop vectorises.
#[inline(always)]
fn periodic_row(nz: usize, mut point: impl FnMut(usize, usize, usize)) {
    if nz < 3 {
        for k in 0..nz {
            point(k, (k + nz - 1) % nz, (k + 1) % nz);
        }
        return;
    }
    point(0, nz - 1, 1);
    for k in 1..nz - 1 {
        point(k, k - 1, k + 1);
    }
    point(nz - 1, nz - 2, 0);
}

/// One row of the x-component of [`ViscoelasticStress::add_divergence`] (pulp operation).
struct DivergenceXRow<'a, 'o> {
    out: &'o mut [f64],
    /// `tau_xx` of the cells below / above the face.
    xx: [&'a [f64]; 2],
    /// `tau_xy` below at rows j-1, j+1, above at rows j-1, j+1.
    xy: [&'a [f64]; 4],
    /// `tau_xz` below / above, row j.
    xz: [&'a [f64]; 2],
    /// `factor / h_c`, `factor / (4 dy)`, `factor / (4 dz)`.
    scale: [f64; 3],
}

impl pulp::WithSimd for DivergenceXRow<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let Self {
            out,
            xx: [a0, a1],
            xy: [b0m, b0p, b1m, b1p],
            xz: [c0, c1],
            scale: [sx, sy, sz],
        } = self;
        periodic_row(out.len(), |k, km, kp| {
            out[k] += (a1[k] - a0[k]) * sx
                + (b0p[k] - b0m[k] + b1p[k] - b1m[k]) * sy
                + (c0[kp] - c0[km] + c1[kp] - c1[km]) * sz;
        });
    }
}

/// One row of the y- and z-components of [`ViscoelasticStress::add_divergence`] (pulp operation).
struct DivergenceYzRow<'a, 'o> {
    out_y: &'o mut [f64],
    out_z: &'o mut [f64],
    /// `tau_xy` of the planes below, at and above, rows j and j-1.
    xy: [[&'a [f64]; 2]; 3],
    /// `tau_xz` of the planes below, at and above, row j.
    xz: [&'a [f64]; 3],
    /// `tau_yy` rows j, j-1.
    yy: [&'a [f64]; 2],
    /// `tau_yz` rows j, j-1, j+1.
    yz: [&'a [f64]; 3],
    /// `tau_zz` row j.
    zz: &'a [f64],
    /// Edge weights of the lower face (below, at) and upper face (at, above).
    weights: [f64; 4],
    /// `factor / dx`, `factor / dy`, `factor / dz`.
    scale: [f64; 3],
}

impl pulp::WithSimd for DivergenceYzRow<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let Self {
            out_y,
            out_z,
            xy: [[y0, y0m], [y1, y1m], [y2, y2m]],
            xz: [z0, z1, z2],
            yy: [t3, t3m],
            yz: [t4, t4m, t4p],
            zz: t5,
            weights: [lo0, lo1, up0, up1],
            scale: [sx, sy, sz],
        } = self;
        let nz = out_y.len();
        periodic_row(nz, |k, km, kp| {
            let exy = up0 * (y1[k] + y1m[k]) + up1 * (y2[k] + y2m[k])
                - lo0 * (y0[k] + y0m[k])
                - lo1 * (y1[k] + y1m[k]);
            let exz = up0 * (z1[k] + z1[km]) + up1 * (z2[k] + z2[km])
                - lo0 * (z0[k] + z0[km])
                - lo1 * (z1[k] + z1[km]);
            out_y[k] += exy * sx
                + (t3[k] - t3m[k]) * sy
                + 0.25 * (t4[kp] + t4m[kp] - t4[km] - t4m[km]) * sz;
            out_z[k] += exz * sx
                + 0.25 * (t4p[k] + t4p[km] - t4m[k] - t4m[km]) * sy
                + (t5[k] - t5[km]) * sz;
        });
    }
}

/// Symmetric 3x3 from the six stored components.
#[inline(always)]
fn unpack(t: [f64; 6]) -> [[f64; 3]; 3] {
    [[t[0], t[1], t[2]], [t[1], t[3], t[4]], [t[2], t[4], t[5]]]
}
#[inline(always)]
fn pack(m: [[f64; 3]; 3]) -> [f64; 6] {
    [m[0][0], m[0][1], m[0][2], m[1][1], m[1][2], m[2][2]]
}
/// $L\tau + \tau L^T$ (upper-convected terms).
#[inline(always)]
fn upper_convected(l: &[[f64; 3]; 3], t: [f64; 6]) -> [f64; 6] {
    let t = unpack(t);
    let mut lt = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            lt[a][b] = (0..3).map(|c| l[a][c] * t[c][b]).sum();
        }
    }
    let mut r = [[0.0; 3]; 3];
    for a in 0..3 {
        for b in 0..3 {
            r[a][b] = lt[a][b] + lt[b][a];
        }
    }
    pack(r)
}

/// One source step of length `h` for one cell (see the module documentation).
#[inline(always)]
fn source_step(tau: [f64; 6], l: &[[f64; 3]; 3], mu_p: f64, e: f64, h: f64) -> [f64; 6] {
    let d = pack(std::array::from_fn(|a| {
        std::array::from_fn(|b| 0.5 * (l[a][b] + l[b][a]))
    }));
    let target: [f64; 6] = std::array::from_fn(|c| 2.0 * mu_p * d[c]);
    let relax =
        |t: [f64; 6]| -> [f64; 6] { std::array::from_fn(|c| target[c] + (t[c] - target[c]) * e) };
    let t = relax(tau);
    let k1 = upper_convected(l, t);
    let mid: [f64; 6] = std::array::from_fn(|c| t[c] + 0.5 * h * k1[c]);
    let k2 = upper_convected(l, mid);
    relax(std::array::from_fn(|c| t[c] + h * k2[c]))
}

impl ViscoelasticStress {
    /// Zero stress on the mucus cells of `grid`. `interface` closes the stress at the PCL side
    /// (ignored when the grid has no PCL).
    pub fn new(
        grid: &CartesianGrid,
        params: MaxwellParameters,
        limiter: Limiter,
        interface: Option<InterfaceClosure>,
    ) -> Result<Self, AslError> {
        if !(params.relaxation_time > 0.0 && params.relaxation_time.is_finite()) {
            return Err(AslError::InvalidParameter {
                name: "relaxation_time",
                reason: "must be positive and finite".into(),
            });
        }
        if !(params.polymer_viscosity > 0.0 && params.polymer_viscosity.is_finite()) {
            return Err(AslError::InvalidParameter {
                name: "polymer_viscosity",
                reason: "must be positive and finite".into(),
            });
        }
        let shape = grid.mucus_extent();
        let threads = rayon::current_num_threads().max(1);
        Ok(Self {
            params,
            limiter,
            offset: grid.pcl_cells(),
            stress: SymmetricTensorField::with_shape(shape),
            scratch: Field::with_shape(shape),
            ghost: vec![0.0; grid.ny() * grid.nz()],
            zeros: vec![0.0; grid.ny() * grid.nz()],
            pads: (0..threads)
                .map(|_| Mutex::new((vec![0.0; grid.nz() + 4], vec![0.0; grid.nz() + 1])))
                .collect(),
            interface: if grid.pcl_cells() > 0 {
                interface
            } else {
                None
            },
            reverse_sweeps: false,
        })
    }

    /// Model parameters.
    pub fn parameters(&self) -> &MaxwellParameters {
        &self.params
    }
    /// The stress \[Pa\] on the mucus cells; mucus cell `i` is grid cell `pcl_cells + i`.
    pub fn stress(&self) -> &SymmetricTensorField {
        &self.stress
    }
    /// Mutable access (initial conditions).
    pub fn stress_mut(&mut self) -> &mut SymmetricTensorField {
        &mut self.stress
    }
    /// Whether the next step sweeps the dimensions in reverse order (Strang alternation; part
    /// of the state).
    pub(crate) fn reverse_sweeps(&self) -> bool {
        self.reverse_sweeps
    }
    pub(crate) fn set_reverse_sweeps(&mut self, v: bool) {
        self.reverse_sweeps = v;
    }
    /// Index along x of the first mucus cell on the full grid.
    pub fn offset(&self) -> usize {
        self.offset
    }
    /// Stress tensor `[xx, xy, xz, yy, yz, zz]` \[Pa\] at grid cell `[i, j, k]` (zero in the PCL).
    pub fn at(&self, i: usize, j: usize, k: usize) -> [f64; 6] {
        if i < self.offset {
            return [0.0; 6];
        }
        std::array::from_fn(|c| self.stress.components[c].get(i - self.offset, j, k))
    }
    /// Bytes held by the stress and its scratch.
    pub fn memory_bytes(&self) -> usize {
        let n = self.scratch.data().len();
        7 * n * 8 + self.ghost.len() * 8
    }

    /// Advances the stress by `dt` \[s\] in the velocity field `v` (the time-centred velocity of
    /// the step); `time` \[s\] is the time at the end of the step, used in error reports.
    pub fn advance(
        &mut self,
        grid: &CartesianGrid,
        v: &VectorField,
        dt: f64,
        time: f64,
    ) -> Result<(), AslError> {
        // S(dt) A(dt) on even calls, A'(dt) S(dt) with reversed sweeps on odd calls: the pair
        // is symmetric (Strang) at the cost of one source step per call.
        let reverse = self.reverse_sweeps;
        if !reverse {
            self.source(grid, v, dt);
        }
        let order: [usize; 3] = if reverse { [2, 1, 0] } else { [0, 1, 2] };
        for dir in order {
            for c in 0..6 {
                match dir {
                    0 => self.sweep_x(grid, v, c, dt),
                    1 => self.sweep_y(grid, v, c, dt),
                    _ => self.sweep_z(grid, v, c, dt),
                }
                std::mem::swap(&mut self.stress.components[c], &mut self.scratch);
            }
        }
        if reverse {
            self.source(grid, v, dt);
        }
        self.reverse_sweeps = !reverse;
        self.check(time)
    }

    fn source(&mut self, grid: &CartesianGrid, v: &VectorField, h: f64) {
        let (ny, nz) = (grid.ny(), grid.nz());
        let pl = ny * nz;
        let (mu_p, lambda) = (self.params.polymer_viscosity, self.params.relaxation_time);
        // Relaxation factor of the two half-steps around the upper-convected step.
        let decay = (-0.5 * h / lambda).exp();
        let off = self.offset;
        let [c0, c1, c2, c3, c4, c5] = &mut self.stress.components;
        c0.data_mut()
            .par_chunks_mut(pl)
            .zip(c1.data_mut().par_chunks_mut(pl))
            .zip(c2.data_mut().par_chunks_mut(pl))
            .zip(c3.data_mut().par_chunks_mut(pl))
            .zip(c4.data_mut().par_chunks_mut(pl))
            .zip(c5.data_mut().par_chunks_mut(pl))
            .enumerate()
            .for_each(|(il, (((((a, b), c), d), e), f))| {
                pulp::Arch::new().dispatch(SourcePlane {
                    stencil: GradientStencil::new(grid, v, il + off, off),
                    tau: [a, b, c, d, e, f],
                    mu_p,
                    decay,
                    h,
                });
            });
    }

    /// Ghost plane below the first mucus cell for component `c`.
    fn fill_ghost(&mut self, grid: &CartesianGrid, v: &VectorField, c: usize) {
        let q0 = self.stress.components[c].plane(0);
        let (ny, nz) = (grid.ny(), grid.nz());
        match (self.interface, c) {
            (Some(_), 0) => self.ghost.fill(0.0),
            (Some(ic), 1 | 2) => {
                let (p, m) = (self.offset - 1, self.offset);
                let hc = grid.dx_centres(m);
                for j in 0..ny {
                    let (jm, jp) = ((j + ny - 1) % ny, (j + 1) % ny);
                    for k in 0..nz {
                        let (km, kp) = ((k + nz - 1) % nz, (k + 1) % nz);
                        // Tangential velocities of the two cells next to the interface and the
                        // tangential derivative of v_x on the interface face (cell-centred).
                        let (up, um, dvx) = if c == 1 {
                            (
                                0.5 * (v.y.get(p, j, k) + v.y.get(p, jp, k)),
                                0.5 * (v.y.get(m, j, k) + v.y.get(m, jp, k)),
                                (v.x.get(m, jp, k) - v.x.get(m, jm, k)) / (2.0 * grid.dy()),
                            )
                        } else {
                            (
                                0.5 * (v.z.get(p, j, k) + v.z.get(p, j, kp)),
                                0.5 * (v.z.get(m, j, k) + v.z.get(m, j, kp)),
                                (v.x.get(m, j, kp) - v.x.get(m, j, km)) / (2.0 * grid.dz()),
                            )
                        };
                        // Full PCL traction mu_1 (dv_t/dx + dv_x/dt) of the series resistances.
                        let traction =
                            (um - up + hc * dvx) / (ic.resistance_pcl + ic.resistance_mucus);
                        self.ghost[j * nz + k] = ic.share * traction;
                    }
                }
            }
            _ => self.ghost.copy_from_slice(q0),
        }
    }

    fn sweep_x(&mut self, grid: &CartesianGrid, v: &VectorField, c: usize, dt: f64) {
        self.fill_ghost(grid, v, c);
        let q = &self.stress.components[c];
        let ghost = &self.ghost;
        let nm = q.shape()[0];
        let off = self.offset;
        let nx = grid.nx();
        let limiter = self.limiter;
        let row = |r: isize| -> &[f64] {
            if r < 0 {
                ghost
            } else {
                q.plane((r as usize).min(nm - 1))
            }
        };
        let dxc = |f: usize| {
            if f == 0 || f >= nx {
                grid.dx(f.min(nx - 1))
            } else {
                grid.dx_centres(f)
            }
        };
        self.scratch
            .data_mut()
            .par_chunks_mut(grid.ny() * grid.nz())
            .enumerate()
            .for_each(|(il, out)| {
                let m = il as isize;
                let i = il + off;
                wave_kernel(
                    [row(m - 2), row(m - 1), row(m), row(m + 1), row(m + 2)],
                    v.x.plane(i),
                    v.x.plane(i + 1),
                    dt / grid.dx(i),
                    dt / dxc(i),
                    dt / dxc(i + 1),
                    limiter,
                    out,
                );
            });
    }

    fn sweep_y(&mut self, grid: &CartesianGrid, v: &VectorField, c: usize, dt: f64) {
        let q = &self.stress.components[c];
        let (ny, nz) = (grid.ny(), grid.nz());
        let off = self.offset;
        let nu = dt / grid.dy();
        let limiter = self.limiter;
        self.scratch
            .data_mut()
            .par_chunks_mut(ny * nz)
            .enumerate()
            .for_each(|(il, out)| {
                let p = q.plane(il);
                let s = v.y.plane(il + off);
                let r = |j: usize| &p[j * nz..(j + 1) * nz];
                for j in 0..ny {
                    let jj = |d: usize| (j + ny * 2 + d - 2) % ny;
                    wave_kernel(
                        [r(jj(0)), r(jj(1)), r(j), r(jj(3)), r(jj(4))],
                        &s[j * nz..(j + 1) * nz],
                        &s[jj(3) * nz..(jj(3) + 1) * nz],
                        nu,
                        nu,
                        nu,
                        limiter,
                        &mut out[j * nz..(j + 1) * nz],
                    );
                }
            });
    }

    fn sweep_z(&mut self, grid: &CartesianGrid, v: &VectorField, c: usize, dt: f64) {
        let q = &self.stress.components[c];
        let (ny, nz) = (grid.ny(), grid.nz());
        let off = self.offset;
        let nu = dt / grid.dz();
        let limiter = self.limiter;
        let pads = &self.pads;
        self.scratch
            .data_mut()
            .par_chunks_mut(ny * nz)
            .enumerate()
            .for_each(|(il, out)| {
                let t = rayon::current_thread_index().unwrap_or(0) % pads.len();
                let mut guard = pads[t].lock().unwrap_or_else(|e| e.into_inner());
                let (qp, sp) = &mut *guard;
                let p = q.plane(il);
                let s = v.z.plane(il + off);
                for j in 0..ny {
                    let row = &p[j * nz..(j + 1) * nz];
                    // Periodic padding: two ghosts each side for the cells, one for the faces.
                    qp[2..nz + 2].copy_from_slice(row);
                    for g in 0..2 {
                        qp[1 - g] = row[(nz - 1 - g % nz) % nz];
                        qp[nz + 2 + g] = row[g % nz];
                    }
                    sp[..nz].copy_from_slice(&s[j * nz..(j + 1) * nz]);
                    sp[nz] = s[j * nz];
                    wave_kernel(
                        [
                            &qp[0..nz],
                            &qp[1..nz + 1],
                            &qp[2..nz + 2],
                            &qp[3..nz + 3],
                            &qp[4..nz + 4],
                        ],
                        &sp[0..nz],
                        &sp[1..nz + 1],
                        nu,
                        nu,
                        nu,
                        limiter,
                        &mut out[j * nz..(j + 1) * nz],
                    );
                }
            });
    }

    /// Non-finite values and positive-definiteness of the conformation $c = I + \tau/G$
    /// (leading principal minors), in one pass over x-planes.
    // The six components are read at the same index `n`.
    #[allow(clippy::needless_range_loop)]
    fn check(&self, time: f64) -> Result<(), AslError> {
        const NAMES: [&str; 6] = [
            "stress_xx",
            "stress_xy",
            "stress_xz",
            "stress_yy",
            "stress_yz",
            "stress_zz",
        ];
        let ig = 1.0 / self.params.modulus();
        let comps = &self.stress.components;
        let pl = comps[0].plane_len();
        let nm = comps[0].shape()[0];
        let failure = (0..nm).into_par_iter().find_map_first(|il| {
            let p: [&[f64]; 6] = std::array::from_fn(|c| comps[c].plane(il));
            for n in 0..pl {
                for c in 0..6 {
                    if !p[c][n].is_finite() {
                        return Some((il * pl + n, Err(NAMES[c])));
                    }
                }
                let (a, b, cc) = (1.0 + p[0][n] * ig, 1.0 + p[3][n] * ig, 1.0 + p[5][n] * ig);
                let (d, e, f) = (p[1][n] * ig, p[2][n] * ig, p[4][n] * ig);
                let m1 = a;
                let m2 = a * b - d * d;
                let m3 = a * (b * cc - f * f) - d * (d * cc - f * e) + e * (d * f - b * e);
                for (k, m) in [m1, m2, m3].into_iter().enumerate() {
                    if m <= 0.0 {
                        return Some((il * pl + n, Ok((k + 1, m))));
                    }
                }
            }
            None
        });
        match failure {
            None => Ok(()),
            Some((n, what)) => {
                let mut cell = comps[0].unravel(n);
                cell[0] += self.offset;
                Err(match what {
                    Err(variable) => AslError::NonFinite {
                        time,
                        cell,
                        variable,
                    },
                    Ok((minor, value)) => AslError::LossOfPositiveDefiniteness {
                        time,
                        cell,
                        minor,
                        value,
                    },
                })
            }
        }
    }

    /// Adds `factor` times the face divergence of the stress, $\nabla_h\cdot\tau$ \[Pa/m\], to `out`.
    ///
    /// Shear components on the edges of x-faces are averages of the four cells around them.
    /// They are left out on the interface face, and on the top face when `top_included` is false
    /// (traction-driven top): there the total traction is carried by the implicit viscous flux
    /// (see [`crate::stokes`]).
    pub fn add_divergence<'a>(
        &'a self,
        grid: &CartesianGrid,
        factor: f64,
        top_included: bool,
        out: &mut VectorField,
    ) {
        let (nx, ny, nz) = (grid.nx(), grid.ny(), grid.nz());
        let off = self.offset;
        let (idy, idz) = (1.0 / grid.dy(), 1.0 / grid.dz());
        let zeros = &self.zeros;
        let comps = &self.stress.components;
        let plane = |c: usize, i: usize| -> &'a [f64] {
            if i < off || i >= nx {
                zeros
            } else {
                comps[c].plane(i - off)
            }
        };
        let wrap = |j: usize, n: usize| {
            (
                if j == 0 { n - 1 } else { j - 1 },
                if j + 1 == n { 0 } else { j + 1 },
            )
        };
        // Weights of the cells below / above x-face f in its shear edges.
        let weights = |f: usize| -> (f64, f64) {
            if f == off && off > 0 {
                (0.0, 0.0)
            } else if f == nx {
                if top_included { (0.5, 0.0) } else { (0.0, 0.0) }
            } else if f == 0 {
                (0.0, 0.5)
            } else {
                (0.25, 0.25)
            }
        };
        out.x
            .data_mut()
            .par_chunks_mut(ny * nz)
            .enumerate()
            .for_each(|(f, o)| {
                if f == 0 || f >= nx || f < off {
                    return;
                }
                let ih = 1.0 / grid.dx_centres(f);
                let (a0, a1) = (plane(0, f - 1), plane(0, f));
                let (b0, b1) = (plane(1, f - 1), plane(1, f));
                let (c0, c1) = (plane(2, f - 1), plane(2, f));
                let r = |p: &'a [f64], j: usize| -> &'a [f64] { &p[j * nz..(j + 1) * nz] };
                for j in 0..ny {
                    let (jm, jp) = wrap(j, ny);
                    pulp::Arch::new().dispatch(DivergenceXRow {
                        out: &mut o[j * nz..(j + 1) * nz],
                        xx: [r(a0, j), r(a1, j)],
                        xy: [r(b0, jm), r(b0, jp), r(b1, jm), r(b1, jp)],
                        xz: [r(c0, j), r(c1, j)],
                        scale: [factor * ih, 0.25 * factor * idy, 0.25 * factor * idz],
                    });
                }
            });
        out.y
            .data_mut()
            .par_chunks_mut(ny * nz)
            .zip(out.z.data_mut().par_chunks_mut(ny * nz))
            .enumerate()
            .for_each(|(i, (oy, oz))| {
                if i < off {
                    return;
                }
                let idx = 1.0 / grid.dx(i);
                let (lo, up) = (weights(i), weights(i + 1));
                let below = i.checked_sub(1).map_or(nx, |b| b);
                let xy = [plane(1, below), plane(1, i), plane(1, i + 1)];
                let xz = [plane(2, below), plane(2, i), plane(2, i + 1)];
                let (t3, t4, t5) = (plane(3, i), plane(4, i), plane(5, i));
                let r = |p: &'a [f64], j: usize| -> &'a [f64] { &p[j * nz..(j + 1) * nz] };
                for j in 0..ny {
                    let (jm, jp) = wrap(j, ny);
                    pulp::Arch::new().dispatch(DivergenceYzRow {
                        out_y: &mut oy[j * nz..(j + 1) * nz],
                        out_z: &mut oz[j * nz..(j + 1) * nz],
                        xy: [
                            [r(xy[0], j), r(xy[0], jm)],
                            [r(xy[1], j), r(xy[1], jm)],
                            [r(xy[2], j), r(xy[2], jm)],
                        ],
                        xz: [r(xz[0], j), r(xz[1], j), r(xz[2], j)],
                        yy: [r(t3, j), r(t3, jm)],
                        yz: [r(t4, j), r(t4, jm), r(t4, jp)],
                        zz: r(t5, j),
                        weights: [lo.0, lo.1, up.0, up.1],
                        scale: [factor * idx, factor * idy, factor * idz],
                    });
                }
            });
    }
}

#[cfg(test)]
mod tests {
    use super::Limiter;

    #[test]
    fn division_free_limiters_match_phi_of_theta() {
        let all = [
            Limiter::Upwind,
            Limiter::Minmod,
            Limiter::Superbee,
            Limiter::VanLeer,
            Limiter::MonotonizedCentral,
        ];
        let values = [-3.0, -1.0, -0.25, 0.1, 0.5, 1.0, 1.5, 2.0, 4.0];
        for l in all {
            for &w in &values {
                for &u in &values {
                    let a = l.limited_wave(w, u);
                    let b = l.phi(u / w) * w;
                    assert!(
                        (a - b).abs() <= 1e-14 * (1.0 + b.abs()),
                        "{l:?} {w} {u}: {a} {b}"
                    );
                }
            }
        }
    }
}
