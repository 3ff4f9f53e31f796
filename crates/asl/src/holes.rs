//! Velocities imposed on background faces as constraints of the step (the overset holes of
//! Section 4.3, step 3).
//!
//! The paper writes the cilium solution into the background nodes inside a cilium grid and then
//! advances the background from them. Used as initial values of a Crank-Nicolson step followed
//! by a projection, those values do not survive the step: at the paper's time step
//! ($\nu\Delta t/h^2 \approx 4000$) Crank-Nicolson amplifies the imposed mode by about $-1$ and
//! the projection mixes it into its neighbours (`crates/overset/examples/hole_retention.rs`
//! measures $-0.51$ of the imposed value left). So by default ([`HoleTreatment::Constraint`]) the
//! imposed values are the velocity $\vec v^{n+1}$ at the end of the step: the step adds the
//! unknown increments $\vec f$ on the constrained faces to the right-hand side of the implicit
//! viscous solve and finds them, by GMRES, such that the projected velocity takes the imposed
//! values there (a capacitance-matrix method; [`crate::time_stepping`] has the system).
//! The increment is a force: $\rho\vec f/\Delta t$ per unit volume is the force density that
//! the body exerts on the liquid ([`crate::Simulation::hole_force`]).
//!
//! **Which faces are constrained.** A cell whose six faces are all imposed lies inside the body
//! (a *hole cell*); a face between two hole cells is left free, since the body's interior flow
//! does not reach the liquid; every other imposed face is constrained. Wall faces of the x
//! family (`i = 0` and `i = nx`) are never constrained: the no-penetration condition already
//! holds there.
//!
//! **Compatibility.** The projected velocity is discretely divergence-free, so the imposed
//! values must carry no net volume flux out of each connected set of hole cells (its boundary
//! faces are all constrained). Values interpolated from a cilium grid satisfy this only to the
//! interpolation error, so the mean outward flux of each set is removed from the normal values
//! on its boundary (the largest such correction is [`HoleConstraints::flux_correction`]);
//! without it the constraint has no solution.

use crate::error::AslError;
use crate::grid::CartesianGrid;
use crate::model::{Component, ImposedVelocity};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// How [`crate::AslModel::set_imposed_velocities`] values enter the step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HoleTreatment {
    /// The values are constraints on $\vec v^{n+1}$, held exactly by the implicit solve
    /// (default; see the module documentation).
    #[default]
    Constraint,
    /// The paper's Section 4.3 step 3 as written: the values are written into $\vec v^n$ before
    /// the step and the background is advanced from them (they do not hold at the end of it).
    InitialValue,
}

/// The constrained faces of one step: flat indices into each component's array and the values
/// they must take \[m/s\], after the compatibility correction.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HoleConstraints {
    /// Flat index (into `VectorField::x/y/z` data) of each constrained face, per component.
    pub(crate) faces: [Vec<usize>; 3],
    /// The value each face must take \[m/s\].
    pub(crate) values: [Vec<f64>; 3],
    /// Largest correction of an imposed normal value for compatibility \[m/s\].
    flux_correction: f64,
    /// Number of hole cells.
    hole_cells: usize,
}

impl HoleConstraints {
    /// Sorts the imposed faces of `imposed` into constrained and free ones, and corrects the
    /// constrained normal values of each connected set of hole cells to zero net flux.
    ///
    /// # Errors
    /// [`AslError::InvalidParameter`] (name `imposed_velocity`) for a face outside the grid, a
    /// face listed twice or a non-finite value.
    pub fn new(grid: &CartesianGrid, imposed: &[ImposedVelocity]) -> Result<Self, AslError> {
        let (nx, ny, nz) = (grid.nx(), grid.ny(), grid.nz());
        let plane = ny * nz;
        let len = [(nx + 1) * plane, nx * plane, nx * plane];
        let mut value: [HashMap<usize, f64>; 3] = Default::default();
        for iv in imposed {
            let [i, j, k] = iv.index;
            let d = component_index(iv.component);
            let ok = match iv.component {
                Component::X => i <= nx && j < ny && k < nz,
                _ => i < nx && j < ny && k < nz,
            };
            let reject = |reason: String| AslError::InvalidParameter {
                name: "imposed_velocity",
                reason: format!("face {:?} of {:?}: {reason}", iv.index, iv.component),
            };
            if !ok {
                return Err(reject("outside the grid".into()));
            }
            if !iv.value.is_finite() {
                return Err(reject(format!("value {} is not finite", iv.value)));
            }
            if value[d].insert(i * plane + j * nz + k, iv.value).is_some() {
                return Err(reject("listed twice".into()));
            }
        }
        // Cells with all six faces imposed.
        let cell = |i: usize, j: usize, k: usize| i * plane + j * nz + k;
        let faces_of = |i: usize, j: usize, k: usize| -> [(usize, usize); 6] {
            let (jp, kp) = ((j + 1) % ny, (k + 1) % nz);
            [
                (0, i * plane + j * nz + k),
                (0, (i + 1) * plane + j * nz + k),
                (1, cell(i, j, k)),
                (1, cell(i, jp, k)),
                (2, cell(i, j, k)),
                (2, cell(i, j, kp)),
            ]
        };
        let mut hole = vec![false; nx * plane];
        let mut candidates: Vec<usize> = value[1].keys().copied().collect();
        candidates.sort_unstable();
        for &c in &candidates {
            let (i, j, k) = (c / plane, (c % plane) / nz, c % nz);
            hole[c] = faces_of(i, j, k)
                .iter()
                .all(|(d, f)| value[*d].contains_key(f));
        }
        // A face is free when both its cells are hole cells; x wall faces are never constrained.
        let adjacent = |d: usize, f: usize| -> [Option<usize>; 2] {
            let (i, j, k) = (f / plane, (f % plane) / nz, f % nz);
            match d {
                0 => [
                    (i > 0).then(|| cell(i - 1, j, k)),
                    (i < nx).then(|| cell(i, j, k)),
                ],
                1 => [Some(cell(i, (j + ny - 1) % ny, k)), Some(cell(i, j, k))],
                _ => [Some(cell(i, j, (k + nz - 1) % nz)), Some(cell(i, j, k))],
            }
        };
        let mut constrained: [HashMap<usize, f64>; 3] = Default::default();
        for d in 0..3 {
            for (&f, &v) in &value[d] {
                if d == 0 && (f / plane == 0 || f / plane == nx) {
                    continue;
                }
                let both_holes = adjacent(d, f).iter().all(|c| c.is_some_and(|c| hole[c]));
                if !both_holes {
                    constrained[d].insert(f, v);
                }
            }
        }
        // Connected sets of hole cells (six-neighbour, periodic in y and z) and their fluxes.
        let area = |d: usize, f: usize| match d {
            0 => grid.dy() * grid.dz(),
            1 => grid.dx(f / plane) * grid.dz(),
            _ => grid.dx(f / plane) * grid.dy(),
        };
        let mut label = vec![usize::MAX; nx * plane];
        let mut flux_correction: f64 = 0.0;
        let mut hole_cells = 0;
        let mut stack = Vec::new();
        let mut boundary: Vec<(usize, usize, f64)> = Vec::new();
        for &seed in &candidates {
            if !hole[seed] || label[seed] != usize::MAX {
                continue;
            }
            label[seed] = seed;
            stack.push(seed);
            boundary.clear();
            while let Some(c) = stack.pop() {
                hole_cells += 1;
                let (i, j, k) = (c / plane, (c % plane) / nz, c % nz);
                for (n, (d, f)) in faces_of(i, j, k).into_iter().enumerate() {
                    // Outward normal sign: the lower face of each pair points to -axis.
                    let sign = if n % 2 == 0 { -1.0 } else { 1.0 };
                    let other = adjacent(d, f).into_iter().flatten().find(|&o| o != c);
                    match other {
                        Some(o) if hole[o] => {
                            if label[o] == usize::MAX {
                                label[o] = seed;
                                stack.push(o);
                            }
                        }
                        _ => {
                            if constrained[d].contains_key(&f) {
                                boundary.push((d, f, sign));
                            }
                        }
                    }
                }
            }
            let (q, a) = boundary.iter().fold((0.0, 0.0), |(q, a), &(d, f, s)| {
                (q + s * constrained[d][&f] * area(d, f), a + area(d, f))
            });
            if a > 0.0 {
                let mean = q / a;
                flux_correction = flux_correction.max(mean.abs());
                for &(d, f, s) in &boundary {
                    *constrained[d].get_mut(&f).expect("boundary face") -= s * mean;
                }
            }
        }
        let mut out = Self {
            flux_correction,
            hole_cells,
            ..Self::default()
        };
        for d in 0..3 {
            let mut list: Vec<(usize, f64)> = constrained[d].drain().collect();
            list.sort_unstable_by_key(|e| e.0);
            debug_assert!(list.iter().all(|e| e.0 < len[d]));
            out.faces[d] = list.iter().map(|e| e.0).collect();
            out.values[d] = list.iter().map(|e| e.1).collect();
        }
        Ok(out)
    }

    /// Number of constrained faces.
    pub fn len(&self) -> usize {
        self.faces.iter().map(Vec::len).sum()
    }

    /// Whether no face is constrained.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of hole cells (cells with all six faces imposed).
    pub fn hole_cells(&self) -> usize {
        self.hole_cells
    }

    /// Largest change \[m/s\] made to an imposed normal velocity so that each set of hole cells
    /// has zero net flux (a measure of how far the imposed field is from discretely
    /// divergence-free).
    pub fn flux_correction(&self) -> f64 {
        self.flux_correction
    }

    /// The constrained faces of each component (flat indices) and their values \[m/s\].
    pub fn faces(&self, component: Component) -> (&[usize], &[f64]) {
        let d = component_index(component);
        (&self.faces[d], &self.values[d])
    }
}

fn component_index(c: Component) -> usize {
    match c {
        Component::X => 0,
        Component::Y => 1,
        Component::Z => 2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::GridParameters;

    fn grid() -> CartesianGrid {
        CartesianGrid::new(&GridParameters {
            pcl_thickness: 2e-6,
            mucus_thickness: 0.0,
            pcl_cells: 8,
            mucus_cells: 0,
            ny: 8,
            nz: 8,
            length_y: 2e-6,
            length_z: 2e-6,
        })
        .unwrap()
    }

    /// All faces of the cells of a 2 x 2 x 2 block, each with `value(component, face position)`.
    fn block(g: &CartesianGrid, value: impl Fn(usize, [f64; 3]) -> f64) -> Vec<ImposedVelocity> {
        let mut seen = std::collections::HashSet::new();
        let mut out = Vec::new();
        for i in 3..5 {
            for j in 3..5 {
                for k in 3..5 {
                    for f in ImposedVelocity::cell(g, [i, j, k], [0.0; 3]) {
                        if seen.insert((component_index(f.component), f.index)) {
                            let [a, b, c] = f.index;
                            let (d, x) = match f.component {
                                Component::X => (0, g.position::<crate::XFace>(a, b, c)),
                                Component::Y => (1, g.position::<crate::YFace>(a, b, c)),
                                Component::Z => (2, g.position::<crate::ZFace>(a, b, c)),
                            };
                            out.push(ImposedVelocity {
                                value: value(d, x),
                                ..f
                            });
                        }
                    }
                }
            }
        }
        out
    }

    #[test]
    fn faces_between_hole_cells_are_free_and_the_rest_constrained() {
        let g = grid();
        let imposed = block(&g, |_, _| 1.0);
        // 2 x 2 x 2 cells: 3 x 2 x 2 faces per family, 4 of them between two hole cells.
        assert_eq!(imposed.len(), 36);
        let h = HoleConstraints::new(&g, &imposed).unwrap();
        assert_eq!(h.hole_cells(), 8);
        assert_eq!(h.len(), 36 - 3 * 4);
        assert!(h.flux_correction() < 1e-15, "uniform flow has no net flux");
    }

    #[test]
    fn net_flux_is_removed_from_the_boundary_normals() {
        let g = grid();
        // v_x = 1e-3 + x / 1 s: through the block (x from 0.75 to 1.25 um) the outflow is
        // (0.5 um / 1 s) times the x-face area, spread over all 24 boundary faces of equal area.
        let imposed = block(&g, |d, x| if d == 0 { 1e-3 + x[0] } else { 0.0 });
        let h = HoleConstraints::new(&g, &imposed).unwrap();
        let expected = 0.5e-6 * 4.0 / 24.0;
        assert!(
            (h.flux_correction() - expected).abs() < 1e-12 * expected,
            "{:e} vs {expected:e}",
            h.flux_correction()
        );
        let plane = g.ny() * g.nz();
        let mut flux = 0.0;
        for d in 0..3 {
            for (&f, &v) in h.faces[d].iter().zip(&h.values[d]) {
                let (i, j, k) = (f / plane, (f % plane) / g.nz(), f % g.nz());
                let lower = [i, j, k][d] == 3;
                flux += if lower { -v } else { v };
            }
        }
        assert!(flux.abs() < 1e-15, "net flux after correction {flux:e}");
    }

    #[test]
    fn wall_faces_are_never_constrained() {
        let g = grid();
        let wall: Vec<ImposedVelocity> = ImposedVelocity::cell(&g, [0, 2, 2], [0.0, 1.0, 0.0])
            .into_iter()
            .collect();
        let h = HoleConstraints::new(&g, &wall).unwrap();
        assert_eq!(h.faces(Component::X).0.len(), 1, "only the upper x-face");
        assert_eq!(h.hole_cells(), 1);
    }
}
