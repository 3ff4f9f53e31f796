//! Discrete operators of the staggered (MAC) finite-volume scheme on the Cartesian grid.
//!
//! Velocity components live on the faces normal to them, scalars at cell centres. The
//! divergence maps faces to centres, the gradient centres to faces; `D G` is exactly the
//! operator [`crate::poisson::XLineOperator::neumann_laplacian`] inverts, so a projected
//! velocity is divergence-free to round-off.

use crate::field::{Field, VectorField};
use crate::grid::{CartesianGrid, Center};
use rayon::prelude::*;

#[inline]
fn wrap_prev(j: usize, n: usize) -> usize {
    if j == 0 { n - 1 } else { j - 1 }
}
#[inline]
fn wrap_next(j: usize, n: usize) -> usize {
    if j + 1 == n { 0 } else { j + 1 }
}

/// Cell-centred divergence of a face field: `out = D v` \[1/s for a velocity\].
pub fn divergence(grid: &CartesianGrid, v: &VectorField, out: &mut Field<Center>) {
    let (ny, nz) = (grid.ny(), grid.nz());
    let (idy, idz) = (1.0 / grid.dy(), 1.0 / grid.dz());
    out.data_mut()
        .par_chunks_mut(ny * nz)
        .enumerate()
        .for_each(|(i, o)| {
            let idx = 1.0 / grid.dx(i);
            let (x0, x1) = (v.x.plane(i), v.x.plane(i + 1));
            let (vy, vz) = (v.y.plane(i), v.z.plane(i));
            for j in 0..ny {
                let jp = wrap_next(j, ny);
                for k in 0..nz {
                    let kp = wrap_next(k, nz);
                    let n = j * nz + k;
                    o[n] = (x1[n] - x0[n]) * idx
                        + (vy[jp * nz + k] - vy[n]) * idy
                        + (vz[j * nz + kp] - vz[n]) * idz;
                }
            }
        });
}

/// Face gradient of a cell-centred scalar with zero normal derivative on the x-boundaries:
/// `out = G phi`. Boundary x-faces get zero.
pub fn gradient(grid: &CartesianGrid, phi: &Field<Center>, out: &mut VectorField) {
    let (nx, ny, nz) = (grid.nx(), grid.ny(), grid.nz());
    out.x
        .data_mut()
        .par_chunks_mut(ny * nz)
        .enumerate()
        .for_each(|(i, o)| {
            if i == 0 || i == nx {
                o.fill(0.0);
            } else {
                let ih = 1.0 / grid.dx_centres(i);
                for ((o, a), b) in o.iter_mut().zip(phi.plane(i)).zip(phi.plane(i - 1)) {
                    *o = (a - b) * ih;
                }
            }
        });
    let (idy, idz) = (1.0 / grid.dy(), 1.0 / grid.dz());
    out.y
        .data_mut()
        .par_chunks_mut(ny * nz)
        .zip(out.z.data_mut().par_chunks_mut(ny * nz))
        .enumerate()
        .for_each(|(i, (oy, oz))| {
            let p = phi.plane(i);
            for j in 0..ny {
                let jm = wrap_prev(j, ny);
                for k in 0..nz {
                    let km = wrap_prev(k, nz);
                    let n = j * nz + k;
                    oy[n] = (p[n] - p[jm * nz + k]) * idy;
                    oz[n] = (p[n] - p[j * nz + km]) * idz;
                }
            }
        });
}

/// Velocity interpolated to cell centres (face averages) \[m/s\], `[vx, vy, vz]` of cell `[i, j, k]`.
pub fn centre_velocity(v: &VectorField, i: usize, j: usize, k: usize) -> [f64; 3] {
    let [_, ny, nz] = v.y.shape();
    [
        0.5 * (v.x.get(i, j, k) + v.x.get(i + 1, j, k)),
        0.5 * (v.y.get(i, j, k) + v.y.get(i, wrap_next(j, ny), k)),
        0.5 * (v.z.get(i, j, k) + v.z.get(i, j, wrap_next(k, nz))),
    ]
}

/// Convective acceleration $(\vec v \cdot \nabla)\vec v$ \[m/s²\] in advective form with
/// centred differences, evaluated where `active(face_depth_index)` holds and zero elsewhere
/// (the paper keeps the term in the mucus only, Section 3.3.2). One-sided differences along x at
/// the top and bottom rows; the normal velocity vanishes there, so the scheme stays second order.
///
/// `active_x(i)` selects x-face planes, `active_c(i)` cell-centre planes.
pub fn convective_term(
    grid: &CartesianGrid,
    v: &VectorField,
    active_x: impl Fn(usize) -> bool + Sync,
    active_c: impl Fn(usize) -> bool + Sync,
    out: &mut VectorField,
) {
    let (nx, ny, nz) = (grid.nx(), grid.ny(), grid.nz());
    let (dy, dz) = (grid.dy(), grid.dz());
    // x-momentum at x-faces.
    out.x
        .data_mut()
        .par_chunks_mut(ny * nz)
        .enumerate()
        .for_each(|(i, o)| {
            if i == 0 || i == nx || !active_x(i) {
                o.fill(0.0);
                return;
            }
            let (u0, um, up) = (v.x.plane(i), v.x.plane(i - 1), v.x.plane(i + 1));
            let hx = grid.x_face(i + 1) - grid.x_face(i - 1);
            let (ya, yb) = (v.y.plane(i - 1), v.y.plane(i));
            let (za, zb) = (v.z.plane(i - 1), v.z.plane(i));
            for j in 0..ny {
                let (jm, jp) = (wrap_prev(j, ny), wrap_next(j, ny));
                for k in 0..nz {
                    let (km, kp) = (wrap_prev(k, nz), wrap_next(k, nz));
                    let n = j * nz + k;
                    let vy = 0.25 * (ya[n] + ya[jp * nz + k] + yb[n] + yb[jp * nz + k]);
                    let vz = 0.25 * (za[n] + za[j * nz + kp] + zb[n] + zb[j * nz + kp]);
                    o[n] = u0[n] * (up[n] - um[n]) / hx
                        + vy * (u0[jp * nz + k] - u0[jm * nz + k]) / (2.0 * dy)
                        + vz * (u0[j * nz + kp] - u0[j * nz + km]) / (2.0 * dz);
                }
            }
        });
    // Tangential components at cell-centre depths.
    let tangential = |o: &mut [f64], i: usize, comp: usize| {
        if !active_c(i) {
            o.fill(0.0);
            return;
        }
        let fp = |i: usize| -> &[f64] {
            if comp == 1 {
                v.y.plane(i)
            } else {
                v.z.plane(i)
            }
        };
        let q0 = fp(i);
        let (qm, hm) = if i > 0 {
            (fp(i - 1), grid.x_centre(i) - grid.x_centre(i - 1))
        } else {
            (q0, 0.0)
        };
        let (qp, hp) = if i + 1 < nx {
            (fp(i + 1), grid.x_centre(i + 1) - grid.x_centre(i))
        } else {
            (q0, 0.0)
        };
        let hx = hm + hp;
        let (x0, x1) = (v.x.plane(i), v.x.plane(i + 1));
        let g0 = if comp == 1 {
            v.z.plane(i)
        } else {
            v.y.plane(i)
        };
        for j in 0..ny {
            let (jm, jp) = (wrap_prev(j, ny), wrap_next(j, ny));
            for k in 0..nz {
                let (km, kp) = (wrap_prev(k, nz), wrap_next(k, nz));
                let n = j * nz + k;
                // Neighbours of the face in its own staggered direction and across.
                let (n_own_m, n_own_p, n_cross_m, n_cross_p, dn_own, dn_cross) = if comp == 1 {
                    (jm * nz + k, jp * nz + k, j * nz + km, j * nz + kp, dy, dz)
                } else {
                    (j * nz + km, j * nz + kp, jm * nz + k, jp * nz + k, dz, dy)
                };
                // x-velocity at this face: average of the 4 x-faces around it.
                let ux = 0.25 * (x0[n] + x1[n] + x0[n_own_m] + x1[n_own_m]);
                // Cross-tangential velocity: average of 4 faces around it.
                let w = if comp == 1 {
                    0.25 * (g0[n] + g0[j * nz + kp] + g0[jm * nz + k] + g0[jm * nz + kp])
                } else {
                    0.25 * (g0[n] + g0[jp * nz + k] + g0[j * nz + km] + g0[jp * nz + km])
                };
                let dqdx = if hx > 0.0 { (qp[n] - qm[n]) / hx } else { 0.0 };
                o[n] = ux * dqdx
                    + q0[n] * (q0[n_own_p] - q0[n_own_m]) / (2.0 * dn_own)
                    + w * (q0[n_cross_p] - q0[n_cross_m]) / (2.0 * dn_cross);
            }
        }
    };
    out.y
        .data_mut()
        .par_chunks_mut(ny * nz)
        .enumerate()
        .for_each(|(i, o)| tangential(o, i, 1));
    out.z
        .data_mut()
        .par_chunks_mut(ny * nz)
        .enumerate()
        .for_each(|(i, o)| tangential(o, i, 2));
}
