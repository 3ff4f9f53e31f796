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

use crate::field::Field;
use crate::grid::{CartesianGrid, Location};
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
