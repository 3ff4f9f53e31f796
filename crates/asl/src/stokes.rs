//! Viscous momentum transport: the discrete $\nabla\cdot(\mu\nabla\,\cdot)$ operator per
//! velocity component, with the viscosity jump at the PCL/mucus interface, and its
//! Crank-Nicolson form (Section 4.1: "the diffusion equation is solved using a Crank-Nicolson
//! method"), solved by the FFT/tridiagonal solver of [`crate::poisson`].
//!
//! Interface (eq. 14 and the split of Section 4.2): the tangential momentum flux through the
//! interface face is the total traction $F$ of the PCL side. A share $\theta$ of it is carried by
//! the viscoelastic stress of the mucus, $1-\theta$ by the mucus viscous stress, so
//! $F = \mu_1 \partial_x u|_1 = \mu_s \partial_x u|_2 / (1 - \theta)$; the two one-sided
//! half-cell differences in series give the face conductance
//! $K = 1 / (h_1/(2\mu_1) + (1-\theta) h_2/(2\mu_s))$, which is exact for piecewise-linear
//! profiles. With $\theta = 0$ (Newtonian mucus) this is the usual harmonic mean.
//!
//! The per-component operators are the whole viscous stress where $\mu$ is uniform. At the
//! interface the transposed-gradient part of $\nabla\cdot(\mu(\nabla\vec v + \nabla\vec v^T))$
//! and the gauge commutator add the [`InterfaceCoupling`] operator $T'$, which couples the
//! components; [`crate::time_stepping`] solves it implicitly with the per-component solves as
//! preconditioner.

use crate::field::{Field, VectorField};
use crate::grid::{CartesianGrid, Center, Location};
use crate::poisson::XLineOperator;

/// Viscosity \[Pa s\] of the shear stress $\sigma_{xy}, \sigma_{xz}$ on interior x-face `f`: the
/// series combination of the two half cells, $h_c / (h_1/(2\mu_1) + (1-\theta)h_2/(2\mu_2))$ with
/// $h_c$ the distance between the centres and $\theta$ the polymer share on the interface face.
/// It equals $\mu$ inside a layer. With it the traction $\mu_e(\partial_x v_y + \partial_y v_x)$ is
/// continuous across the interface (eq. 14).
pub fn edge_viscosity(grid: &CartesianGrid, mu: &[f64], share: f64, f: usize) -> f64 {
    let theta = if f == grid.pcl_cells() { share } else { 0.0 };
    grid.dx_centres(f)
        / (grid.dx(f - 1) / (2.0 * mu[f - 1]) + (1.0 - theta) * grid.dx(f) / (2.0 * mu[f]))
}

/// Kind of condition on a tangential velocity component at an x-boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TangentialCondition {
    /// Prescribed value (no-slip wall, moving lid).
    Dirichlet,
    /// Prescribed momentum flux (surface shear stress, free slip).
    Neumann,
}

/// The viscous operator $L = \nabla\cdot(\mu\nabla\,\cdot)$ \[Pa s/m² = kg/(m³ s)\] of one velocity
/// component as an x-line operator with homogeneous boundary data, plus the coefficients that
/// multiply the boundary values.
#[derive(Debug, Clone, PartialEq)]
pub struct ViscousOperator {
    /// `L u = operator.apply(u)` (its `shift` is `-mu`).
    pub operator: XLineOperator,
    /// Rows fixed by a boundary condition (normal velocity at the x-boundaries).
    pub pinned: Vec<bool>,
    /// Factor of the bottom Dirichlet value in row 0 (zero for Neumann).
    pub bottom_coefficient: f64,
    /// Factor of the top Dirichlet value in the last row (zero for Neumann).
    pub top_coefficient: f64,
}

impl ViscousOperator {
    /// Operator of a tangential component (y or z velocity, stored at cell-centre depths).
    /// `mu[i]` is the viscosity \[Pa s\] of cell `i`; `share` is the polymer share $\theta$ of the
    /// interface traction.
    pub fn tangential(
        grid: &CartesianGrid,
        mu: &[f64],
        share: f64,
        bottom: TangentialCondition,
        top: TangentialCondition,
    ) -> Self {
        let nx = grid.nx();
        let interface = grid.pcl_cells();
        // Face conductances K_f [Pa s / m], f = 0..=nx.
        let conductance = |f: usize| -> f64 {
            if f == 0 {
                return match bottom {
                    TangentialCondition::Dirichlet => 2.0 * mu[0] / grid.dx(0),
                    TangentialCondition::Neumann => 0.0,
                };
            }
            if f == nx {
                return match top {
                    TangentialCondition::Dirichlet => 2.0 * mu[nx - 1] / grid.dx(nx - 1),
                    TangentialCondition::Neumann => 0.0,
                };
            }
            let upper_resistance = if f == interface {
                (1.0 - share) * grid.dx(f) / (2.0 * mu[f])
            } else {
                grid.dx(f) / (2.0 * mu[f])
            };
            1.0 / (grid.dx(f - 1) / (2.0 * mu[f - 1]) + upper_resistance)
        };
        let mut op = XLineOperator {
            lower: vec![0.0; nx],
            diag: vec![0.0; nx],
            upper: vec![0.0; nx],
            shift: mu.iter().map(|m| -m).collect(),
            pin_mean_mode: false,
        };
        for i in 0..nx {
            let (kl, kr) = (conductance(i), conductance(i + 1));
            let h = grid.dx(i);
            if i > 0 {
                op.lower[i] = kl / h;
            }
            if i + 1 < nx {
                op.upper[i] = kr / h;
            }
            op.diag[i] = -(kl + kr) / h;
        }
        Self {
            operator: op,
            pinned: vec![false; nx],
            bottom_coefficient: conductance(0) / grid.dx(0),
            top_coefficient: conductance(nx) / grid.dx(nx - 1),
        }
    }

    /// Operator of the normal (x) component on x-faces `0..=nx`; the two boundary faces are
    /// pinned (no flow through the epithelium nor through the flat top surface). The y, z second
    /// differences use the [`edge_viscosity`] of the face.
    pub fn normal(grid: &CartesianGrid, mu: &[f64], share: f64) -> Self {
        let nx = grid.nx();
        let mut op = XLineOperator {
            lower: vec![0.0; nx + 1],
            diag: vec![0.0; nx + 1],
            upper: vec![0.0; nx + 1],
            shift: vec![0.0; nx + 1],
            pin_mean_mode: false,
        };
        let mut pinned = vec![false; nx + 1];
        pinned[0] = true;
        pinned[nx] = true;
        for f in 1..nx {
            let h = grid.dx_centres(f);
            op.lower[f] = mu[f - 1] / (grid.dx(f - 1) * h);
            op.upper[f] = mu[f] / (grid.dx(f) * h);
            op.diag[f] = -(op.lower[f] + op.upper[f]);
            op.shift[f] = -edge_viscosity(grid, mu, share, f);
        }
        Self {
            operator: op,
            pinned,
            bottom_coefficient: 0.0,
            top_coefficient: 0.0,
        }
    }

    /// `out = L u` with homogeneous boundary values (pinned rows give zero).
    pub fn apply<L: Location>(&self, grid: &CartesianGrid, u: &Field<L>, out: &mut Field<L>) {
        self.operator.apply(u, grid.dy(), grid.dz(), out);
    }

    /// The implicit Crank-Nicolson matrix $I - h L$ with $h = \Delta t / (2\rho)$; pinned rows
    /// become identity rows.
    pub fn crank_nicolson(&self, h: f64) -> XLineOperator {
        let o = &self.operator;
        let n = o.len();
        let mut cn = XLineOperator {
            lower: o.lower.iter().map(|v| -h * v).collect(),
            diag: o.diag.iter().map(|v| 1.0 - h * v).collect(),
            upper: o.upper.iter().map(|v| -h * v).collect(),
            shift: o.shift.iter().map(|v| -h * v).collect(),
            pin_mean_mode: false,
        };
        for i in 0..n {
            if self.pinned[i] {
                cn.lower[i] = 0.0;
                cn.upper[i] = 0.0;
                cn.shift[i] = 0.0;
                cn.diag[i] = 1.0;
            }
        }
        cn
    }
}

/// The interface part of the full viscous stress $\nabla\cdot(\mu(\nabla\vec v + \nabla\vec v^T))$
/// that the per-component operators [`ViscousOperator`] leave out.
///
/// On the MAC grid, with $\sigma_{xx} = 2\mu_i\delta_x v_x$ in the cells, $\sigma_{xy} =
/// \mu_e(\delta_x v_y + \delta_y v_x)$ on the x-face edges ($\mu_e$ the [`edge_viscosity`], the
/// interface share $\theta$ included) and so on, the discrete stress divergence is
/// $V\vec v = L\vec v + T'\vec v + G(\mu D\vec v)$, where $L$ is the per-component operator and
/// the last term vanishes on the divergence-free $\vec v$ of the projection. Where $\mu$ is uniform
/// the difference operators commute and $T' = 0$; it lives on the interface x-face plane
/// ($T'_x$) and on the two cell planes next to it ($T'_y$, $T'_z$):
///
/// $$ T'_x = \tfrac{1}{h_c}\big[(\mu_e-\mu_2)(\delta_y v_y+\delta_z v_z)_2
///          - (\mu_e-\mu_1)(\delta_y v_y+\delta_z v_z)_1\big],\quad
///    T'_{y,1} = \tfrac{\mu_e-\mu_1}{h_1}\,\delta_y v_x,\quad
///    T'_{y,2} = -\tfrac{\mu_e-\mu_2}{h_2}\,\delta_y v_x , $$
///
/// (1 the PCL cell below, 2 the mucus cell above the interface, $h_c$ the distance of their
/// centres), and likewise for z. With it the interface traction is
/// $\mu_e(\delta_x v_y + \delta_y v_x)$ on both sides (eq. 14). Applied to a gradient it gives the
/// gauge commutator $L G\phi - G(\mu\nabla_h^2\phi) = T'G\phi$.
///
/// The operator maps the *interface band* (the five planes `[x(I), y(I-1), y(I), z(I-1),
/// z(I)]`, I the interface index, each `ny * nz` long) to itself.
#[derive(Debug, Clone, PartialEq)]
pub struct InterfaceCoupling {
    interface: usize,
    plane: usize,
    ny: usize,
    nz: usize,
    dy: f64,
    dz: f64,
    /// $(\mu_e - \mu_1)$ and $(\mu_e - \mu_2)$ \[Pa s\].
    excess: [f64; 2],
    /// $1/h_c$, $1/h_1$, $1/h_2$ \[1/m\].
    inverse_spacing: [f64; 3],
}

impl InterfaceCoupling {
    /// The coupling of `grid` with cell viscosities `mu` and interface share `share`; `None`
    /// without an interface or where it vanishes (equal viscosities, no share).
    pub fn new(grid: &CartesianGrid, mu: &[f64], share: f64) -> Option<Self> {
        let i = grid.pcl_cells();
        if i == 0 || grid.mucus_cells() == 0 {
            return None;
        }
        let mu_e = edge_viscosity(grid, mu, share, i);
        let excess = [mu_e - mu[i - 1], mu_e - mu[i]];
        if excess.iter().all(|e| e.abs() <= 1e-14 * mu_e) {
            return None;
        }
        Some(Self {
            interface: i,
            plane: grid.ny() * grid.nz(),
            ny: grid.ny(),
            nz: grid.nz(),
            dy: grid.dy(),
            dz: grid.dz(),
            excess,
            inverse_spacing: [
                1.0 / grid.dx_centres(i),
                1.0 / grid.dx(i - 1),
                1.0 / grid.dx(i),
            ],
        })
    }

    /// Length of a band vector (five planes).
    pub fn band_len(&self) -> usize {
        5 * self.plane
    }

    /// Largest row sum of $|T'|$ \[Pa s/m²\] (a scale for residuals).
    pub fn norm_bound(&self) -> f64 {
        let [ic, i1, i2] = self.inverse_spacing;
        let [e1, e2] = self.excess.map(f64::abs);
        let d = 2.0 / self.dy + 2.0 / self.dz;
        (ic * (e1 + e2) * d).max((e1 * i1).max(e2 * i2) * 2.0 / self.dy.min(self.dz))
    }

    /// Copies the band planes of `v` into `band`.
    pub fn gather(&self, v: &VectorField, band: &mut [f64]) {
        let (i, p) = (self.interface, self.plane);
        band[..p].copy_from_slice(v.x.plane(i));
        band[p..2 * p].copy_from_slice(v.y.plane(i - 1));
        band[2 * p..3 * p].copy_from_slice(v.y.plane(i));
        band[3 * p..4 * p].copy_from_slice(v.z.plane(i - 1));
        band[4 * p..].copy_from_slice(v.z.plane(i));
    }

    /// Adds `alpha * band` into the band planes of `v`.
    pub fn scatter_add(&self, alpha: f64, band: &[f64], v: &mut VectorField) {
        let (i, p) = (self.interface, self.plane);
        let add = |dst: &mut [f64], src: &[f64]| {
            dst.iter_mut().zip(src).for_each(|(d, s)| *d += alpha * s);
        };
        add(v.x.plane_mut(i), &band[..p]);
        add(v.y.plane_mut(i - 1), &band[p..2 * p]);
        add(v.y.plane_mut(i), &band[2 * p..3 * p]);
        add(v.z.plane_mut(i - 1), &band[3 * p..4 * p]);
        add(v.z.plane_mut(i), &band[4 * p..]);
    }

    /// Overwrites the band planes of `v` with `band`.
    pub fn scatter(&self, band: &[f64], v: &mut VectorField) {
        let (i, p) = (self.interface, self.plane);
        v.x.plane_mut(i).copy_from_slice(&band[..p]);
        v.y.plane_mut(i - 1).copy_from_slice(&band[p..2 * p]);
        v.y.plane_mut(i).copy_from_slice(&band[2 * p..3 * p]);
        v.z.plane_mut(i - 1).copy_from_slice(&band[3 * p..4 * p]);
        v.z.plane_mut(i).copy_from_slice(&band[4 * p..]);
    }

    /// `band += alpha * G phi` on the band (face gradient of a cell-centred scalar).
    pub fn add_gradient(&self, alpha: f64, phi: &Field<Center>, band: &mut [f64]) {
        let (i, p, ny, nz) = (self.interface, self.plane, self.ny, self.nz);
        let (below, above) = (phi.plane(i - 1), phi.plane(i));
        let ic = alpha * self.inverse_spacing[0];
        band[..p]
            .iter_mut()
            .zip(above.iter().zip(below))
            .for_each(|(b, (a, c))| *b += ic * (a - c));
        let (ay, az) = (alpha / self.dy, alpha / self.dz);
        for (slot, src) in [(1, below), (2, above)] {
            for j in 0..ny {
                let jm = if j == 0 { ny - 1 } else { j - 1 };
                for k in 0..nz {
                    let km = if k == 0 { nz - 1 } else { k - 1 };
                    let n = j * nz + k;
                    band[slot * p + n] += ay * (src[n] - src[jm * nz + k]);
                    band[(slot + 2) * p + n] += az * (src[n] - src[j * nz + km]);
                }
            }
        }
    }

    /// `out = alpha * T' u` for a band vector `u`.
    pub fn apply(&self, alpha: f64, u: &[f64], out: &mut [f64]) {
        let (p, ny, nz) = (self.plane, self.ny, self.nz);
        let (idy, idz) = (1.0 / self.dy, 1.0 / self.dz);
        let [ic, i1, i2] = self.inverse_spacing;
        let [e1, e2] = self.excess;
        let (ux, uy1, uy2, uz1, uz2) = (
            &u[..p],
            &u[p..2 * p],
            &u[2 * p..3 * p],
            &u[3 * p..4 * p],
            &u[4 * p..],
        );
        let (cx2, cx1) = (alpha * ic * e2, alpha * ic * e1);
        let (cy1, cy2) = (alpha * e1 * i1, -alpha * e2 * i2);
        for j in 0..ny {
            let jp = if j + 1 == ny { 0 } else { j + 1 };
            let jm = if j == 0 { ny - 1 } else { j - 1 };
            for k in 0..nz {
                let kp = if k + 1 == nz { 0 } else { k + 1 };
                let km = if k == 0 { nz - 1 } else { k - 1 };
                let n = j * nz + k;
                // Tangential divergence of the cells on either side (cell-centred).
                let div = |vy: &[f64], vz: &[f64]| {
                    (vy[jp * nz + k] - vy[n]) * idy + (vz[j * nz + kp] - vz[n]) * idz
                };
                out[n] = cx2 * div(uy2, uz2) - cx1 * div(uy1, uz1);
                // Tangential derivatives of v_x on the interface face, at the y- and z-faces.
                let dyx = (ux[n] - ux[jm * nz + k]) * idy;
                let dzx = (ux[n] - ux[j * nz + km]) * idz;
                out[p + n] = cy1 * dyx;
                out[2 * p + n] = cy2 * dyx;
                out[3 * p + n] = cy1 * dzx;
                out[4 * p + n] = cy2 * dzx;
            }
        }
    }
}
