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
//! **Which faces are constrained.** A cell whose faces are all imposed lies inside the body
//! (a *hole cell*); an x wall face (`i = 0` or `i = nx`) counts as imposed whether it is listed
//! or not, since the no-penetration condition already fixes it, and it is never constrained. A
//! face between two hole cells is left free, since the body's interior flow does not reach the
//! liquid; every other imposed face is constrained.
//!
//! **Compatibility.** The projected velocity is discretely divergence-free, so the constrained
//! values must carry no net volume flux out of any set of cells that they enclose together with
//! the walls: the connected sets of hole cells, and any *pocket* of liquid cells that a
//! non-convex hole region leaves between its constrained faces (cells are connected through
//! every face that is neither constrained nor a wall). Values interpolated from a cilium grid
//! satisfy this only to the interpolation error, and without a correction the constrained
//! system has no solution (GMRES stalls at the size of the incompatibility). So the constrained
//! values are corrected by the smallest change, in the area-weighted norm, that gives every
//! enclosed set zero net flux: a set bounded by the liquid alone loses its mean outward flux
//! over its boundary faces, uniformly; nested sets (a pocket inside a hole set) share the
//! change through the graph Laplacian of the sets (the largest change is
//! [`HoleConstraints::flux_correction`]).
//!
//! Why the wall rule matters: a cilium grid clipped at the wall ends its radial lines on it, so
//! a background node on the wall lies on the grid's boundary and is cut as a hole or not by
//! round-off. Were the wall faces not counted as imposed, a wall cell whose other five faces
//! are holes would be no hole cell, its five faces would all be constrained with a net flux,
//! and the step's GMRES would stall (the prescribed beat at phase 0: relative residual 2.8e-4
//! after 200 iterations; `tests/holes.rs` has a body lying on the wall).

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
    /// Number of connected sets of hole cells.
    hole_sets: usize,
    /// Number of enclosed pockets of liquid cells.
    pockets: usize,
}

impl HoleConstraints {
    /// Sorts the imposed faces of `imposed` into constrained and free ones, and corrects the
    /// constrained normal values so that every set of cells they enclose (with the walls) has
    /// zero net flux (module documentation).
    ///
    /// # Errors
    /// [`AslError::InvalidParameter`] (name `imposed_velocity`) for a face outside the grid, a
    /// face listed twice or a non-finite value.
    pub fn new(grid: &CartesianGrid, imposed: &[ImposedVelocity]) -> Result<Self, AslError> {
        let layout = Layout::of(grid);
        let len = layout.faces();
        let mut value: [HashMap<usize, f64>; 3] = Default::default();
        for iv in imposed {
            let [i, j, k] = iv.index;
            let d = component_index(iv.component);
            let ok = match iv.component {
                Component::X => i <= layout.nx && j < layout.ny && k < layout.nz,
                _ => i < layout.nx && j < layout.ny && k < layout.nz,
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
            if value[d].insert(layout.cell(i, j, k), iv.value).is_some() {
                return Err(reject("listed twice".into()));
            }
        }
        // Hole cells: every face imposed or an x wall face (whose normal velocity is zero by
        // the boundary condition, whether or not it was listed). Every hole cell has its lower
        // y-face imposed.
        let mut hole = vec![false; layout.cells()];
        for &c in value[1].keys() {
            hole[c] = layout
                .faces_of(c)
                .iter()
                .all(|&(d, f)| layout.wall(d, f) || value[d].contains_key(&f));
        }
        let hole_cells = hole.iter().filter(|&&h| h).count();
        // A face is free when both its cells are hole cells; x wall faces are never constrained.
        let mut constrained: [HashMap<usize, f64>; 3] = Default::default();
        let mut is_constrained: [Vec<bool>; 3] = len.map(|n| vec![false; n]);
        for d in 0..3 {
            for (&f, &v) in &value[d] {
                if layout.wall(d, f) {
                    continue;
                }
                let [a, b] = layout.adjacent(d, f).map(|c| c.expect("not a wall face"));
                if !(hole[a] && hole[b]) {
                    constrained[d].insert(f, v);
                    is_constrained[d][f] = true;
                }
            }
        }
        // In index order, so that the sums below do not depend on the hash order.
        let mut constrained: [Vec<(usize, f64)>; 3] = constrained.map(|c| {
            let mut list: Vec<(usize, f64)> = c.into_iter().collect();
            list.sort_unstable_by_key(|e| e.0);
            list
        });
        let mut out = Self {
            hole_cells,
            ..Self::default()
        };
        if constrained.iter().any(|c| !c.is_empty()) {
            let mut sets = EnclosedSets::new(&layout, &is_constrained, &hole);
            out.flux_correction = sets.make_compatible(&layout, grid, &mut constrained);
            out.hole_sets = sets.hole_sets;
            out.pockets = sets.pockets;
        }
        for (d, list) in constrained.iter().enumerate() {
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

    /// Number of hole cells (cells whose faces are all imposed, x wall faces aside).
    pub fn hole_cells(&self) -> usize {
        self.hole_cells
    }

    /// Number of connected sets of hole cells.
    pub fn hole_sets(&self) -> usize {
        self.hole_sets
    }

    /// Number of pockets: connected sets of liquid cells (not hole cells) that the constrained
    /// faces and the walls enclose, apart from the liquid itself.
    pub fn pockets(&self) -> usize {
        self.pockets
    }

    /// Largest change \[m/s\] made to an imposed normal velocity so that each enclosed set of
    /// cells has zero net flux (a measure of how far the imposed field is from discretely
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

/// Index arithmetic of the staggered grid: cells and faces by flat index (`i * ny * nz + j * nz
/// + k`, x-faces with `i` up to `nx`), periodic in y and z.
struct Layout {
    nx: usize,
    ny: usize,
    nz: usize,
    plane: usize,
}

impl Layout {
    fn of(grid: &CartesianGrid) -> Self {
        let (nx, ny, nz) = (grid.nx(), grid.ny(), grid.nz());
        Self {
            nx,
            ny,
            nz,
            plane: ny * nz,
        }
    }

    fn cells(&self) -> usize {
        self.nx * self.plane
    }

    /// Faces per family.
    fn faces(&self) -> [usize; 3] {
        let n = self.cells();
        [n + self.plane, n, n]
    }

    fn cell(&self, i: usize, j: usize, k: usize) -> usize {
        i * self.plane + j * self.nz + k
    }

    fn unravel(&self, c: usize) -> (usize, usize, usize) {
        (c / self.plane, (c % self.plane) / self.nz, c % self.nz)
    }

    /// The six faces `(family, flat index)` of cell `c`: lower and upper along x, y, z.
    fn faces_of(&self, c: usize) -> [(usize, usize); 6] {
        let (i, j, k) = self.unravel(c);
        let (jp, kp) = ((j + 1) % self.ny, (k + 1) % self.nz);
        [
            (0, c),
            (0, c + self.plane),
            (1, c),
            (1, self.cell(i, jp, k)),
            (2, c),
            (2, self.cell(i, j, kp)),
        ]
    }

    /// Whether face `f` of family `d` is on the epithelium or the top of the grid.
    fn wall(&self, d: usize, f: usize) -> bool {
        d == 0 && (f / self.plane == 0 || f / self.plane == self.nx)
    }

    /// The two cells of face `f` of family `d`, on its lower and upper side; none beyond an x
    /// wall.
    fn adjacent(&self, d: usize, f: usize) -> [Option<usize>; 2] {
        let (i, j, k) = self.unravel(f);
        match d {
            0 => [
                (i > 0).then(|| self.cell(i - 1, j, k)),
                (i < self.nx).then(|| self.cell(i, j, k)),
            ],
            1 => [Some(self.cell(i, (j + self.ny - 1) % self.ny, k)), Some(f)],
            _ => [Some(self.cell(i, j, (k + self.nz - 1) % self.nz)), Some(f)],
        }
    }

    /// Area \[m²\] of face `f` of family `d`.
    fn area(&self, grid: &CartesianGrid, d: usize, f: usize) -> f64 {
        match d {
            0 => grid.dy() * grid.dz(),
            1 => grid.dx(f / self.plane) * grid.dz(),
            _ => grid.dx(f / self.plane) * grid.dy(),
        }
    }
}

/// The connected sets of cells that the constrained faces and the x walls separate: cells are
/// joined through every other face. One of them is the liquid; the others are the sets of hole
/// cells and any pockets of liquid cells enclosed by constrained faces (and the walls), which
/// a non-convex hole region can leave.
struct EnclosedSets {
    /// Set of each cell.
    label: Vec<u32>,
    /// Cells in each set.
    size: Vec<usize>,
    /// Whether each set is made of hole cells.
    of_holes: Vec<bool>,
    hole_sets: usize,
    /// Enclosed liquid sets that touch a constrained face (set by `make_compatible`).
    pockets: usize,
}

impl EnclosedSets {
    fn new(layout: &Layout, constrained: &[Vec<bool>; 3], hole: &[bool]) -> Self {
        let mut label = vec![u32::MAX; layout.cells()];
        let (mut size, mut of_holes) = (Vec::new(), Vec::new());
        let mut stack = Vec::new();
        for seed in 0..layout.cells() {
            if label[seed] != u32::MAX {
                continue;
            }
            let id = size.len() as u32;
            label[seed] = id;
            stack.push(seed);
            let mut n = 0;
            while let Some(c) = stack.pop() {
                n += 1;
                for (d, f) in layout.faces_of(c) {
                    if constrained[d][f] || layout.wall(d, f) {
                        continue;
                    }
                    for o in layout.adjacent(d, f).into_iter().flatten() {
                        if label[o] == u32::MAX {
                            label[o] = id;
                            stack.push(o);
                        }
                    }
                }
            }
            size.push(n);
            // A face between a hole cell and another cell is imposed and not free, hence
            // constrained: a set is all hole cells or none.
            of_holes.push(hole[seed]);
        }
        let hole_sets = of_holes.iter().filter(|&&h| h).count();
        Self {
            label,
            size,
            of_holes,
            hole_sets,
            pockets: 0,
        }
    }

    /// Corrects the constrained values `constrained` so that the net outward flux of every set
    /// is zero, by the smallest change in the area-weighted norm: the values of a face between
    /// sets `a` (its lower side) and `b` change by `lambda_a - lambda_b`, where `lambda` solves
    /// the graph Laplacian of the sets, `L lambda = -q` (`q` the net outward fluxes, `L` the
    /// face areas between sets), with `lambda = 0` on the largest liquid set of each connected
    /// piece. A set bounded only by one other set takes minus its mean outward flux over its
    /// boundary, uniformly. Returns the largest change \[m/s\].
    fn make_compatible(
        &mut self,
        layout: &Layout,
        grid: &CartesianGrid,
        constrained: &mut [Vec<(usize, f64)>; 3],
    ) -> f64 {
        let n = self.size.len();
        let mut q = vec![0.0; n];
        let mut weight: HashMap<(usize, usize), f64> = HashMap::new();
        let label = &self.label;
        let between = |d: usize, f: usize| -> Option<(usize, usize)> {
            let [a, b] = layout
                .adjacent(d, f)
                .map(|c| label[c.expect("not a wall face")] as usize);
            (a != b).then_some((a, b))
        };
        for (d, faces) in constrained.iter().enumerate() {
            for &(f, v) in faces {
                if let Some((a, b)) = between(d, f) {
                    let area = layout.area(grid, d, f);
                    q[a] += v * area;
                    q[b] -= v * area;
                    *weight.entry((a.min(b), a.max(b))).or_default() += area;
                }
            }
        }
        // Adjacency of the sets, and their connected pieces (union-find).
        let mut neighbours: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
        let mut root: Vec<usize> = (0..n).collect();
        fn find(root: &mut [usize], mut a: usize) -> usize {
            while root[a] != a {
                root[a] = root[root[a]];
                a = root[a];
            }
            a
        }
        let mut edges: Vec<((usize, usize), f64)> = weight.into_iter().collect();
        edges.sort_unstable_by_key(|e| e.0);
        for &((a, b), w) in &edges {
            neighbours[a].push((b, w));
            neighbours[b].push((a, w));
            let (ra, rb) = (find(&mut root, a), find(&mut root, b));
            root[ra] = rb;
        }
        // In each piece the largest liquid set (or, without one, the largest set) is held.
        let mut ground: HashMap<usize, usize> = HashMap::new();
        for s in 0..n {
            let r = find(&mut root, s);
            let better =
                |t: usize| (!self.of_holes[t], self.size[t]) > (!self.of_holes[s], self.size[s]);
            match ground.get(&r) {
                Some(&t) if better(t) => {}
                _ => {
                    ground.insert(r, s);
                }
            }
        }
        let held: Vec<bool> = (0..n).map(|s| ground[&find(&mut root, s)] == s).collect();
        let pockets = (0..n)
            .filter(|&s| !held[s] && !self.of_holes[s] && !neighbours[s].is_empty())
            .count();
        let rhs: Vec<f64> = (0..n).map(|s| if held[s] { 0.0 } else { -q[s] }).collect();
        let lambda = graph_laplacian_solve(&neighbours, &held, &rhs);
        let mut largest: f64 = 0.0;
        for (d, faces) in constrained.iter_mut().enumerate() {
            for (f, v) in faces.iter_mut() {
                if let Some((a, b)) = between(d, *f) {
                    let change = lambda[a] - lambda[b];
                    *v += change;
                    largest = largest.max(change.abs());
                }
            }
        }
        self.pockets = pockets;
        largest
    }
}

/// Solves `L x = rhs` for the weighted graph Laplacian `L` of `neighbours` with `x = 0` on the
/// `held` vertices (one per connected piece), by conjugate gradients with the diagonal as
/// preconditioner (the matrix is symmetric positive definite on the free vertices), to
/// round-off.
fn graph_laplacian_solve(neighbours: &[Vec<(usize, f64)>], held: &[bool], rhs: &[f64]) -> Vec<f64> {
    let n = rhs.len();
    let diagonal: Vec<f64> = neighbours
        .iter()
        .map(|e| e.iter().map(|(_, w)| w).sum::<f64>())
        .collect();
    let apply = |x: &[f64], out: &mut [f64]| {
        for s in 0..n {
            out[s] = if held[s] {
                0.0
            } else {
                diagonal[s] * x[s]
                    - neighbours[s]
                        .iter()
                        .map(|&(t, w)| if held[t] { 0.0 } else { w * x[t] })
                        .sum::<f64>()
            };
        }
    };
    let precondition = |r: &[f64], z: &mut [f64]| {
        for s in 0..n {
            z[s] = if held[s] || diagonal[s] == 0.0 {
                0.0
            } else {
                r[s] / diagonal[s]
            };
        }
    };
    let mut x = vec![0.0; n];
    let mut r = rhs.to_vec();
    let b_norm = r.iter().map(|v| v * v).sum::<f64>().sqrt();
    if b_norm == 0.0 {
        return x;
    }
    let (mut z, mut ap) = (vec![0.0; n], vec![0.0; n]);
    precondition(&r, &mut z);
    let mut p = z.clone();
    let mut rz: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
    for _ in 0..(2 * n + 10) {
        apply(&p, &mut ap);
        let pap: f64 = p.iter().zip(&ap).map(|(a, b)| a * b).sum();
        if pap <= 0.0 {
            break;
        }
        let alpha = rz / pap;
        x.iter_mut().zip(&p).for_each(|(x, p)| *x += alpha * p);
        r.iter_mut().zip(&ap).for_each(|(r, a)| *r -= alpha * a);
        if r.iter().map(|v| v * v).sum::<f64>().sqrt() <= 1e-15 * b_norm {
            break;
        }
        precondition(&r, &mut z);
        let rz_new: f64 = r.iter().zip(&z).map(|(a, b)| a * b).sum();
        let beta = rz_new / rz;
        rz = rz_new;
        p.iter_mut().zip(&z).for_each(|(p, z)| *p = z + beta * *p);
    }
    x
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
