//! Assembly of the internal force, the external (applied and drag) force and the tangent
//! `K + c_mass M + c_res R`: every element is visited with its global slots, and the tangent
//! goes into the sparse pattern or straight into the dense blocks of the block-tridiagonal
//! layout (`crate::block`).

use super::Structure;
use super::dofs::Group;
use crate::block::{BlockLayout, BlockScatter};
use crate::element::LocalMatrix;
use crate::element::sliding::SlidingMatrix;
use crate::element::tie::TieMatrix;
use crate::error::{AxonemeError, Result};
use faer::sparse::{Argsort, Pair, SymbolicSparseColMat};
use nalgebra::{SMatrix, SVector};

/// Results of one assembly, internal units, in DOF space.
#[derive(Debug, Default, Clone)]
pub(crate) struct Assembly {
    /// Internal force `f_int(q)` (pN, pN·µm).
    pub internal: Vec<f64>,
    /// External force at the current configuration and velocity (pN, pN·µm).
    pub external: Vec<f64>,
    /// Tangent values in pattern order (empty unless requested).
    pub values: Vec<f64>,
}

/// Where `assemble` puts the tangent entries (in pattern order).
enum TangentSink<'a> {
    Values(&'a mut Vec<f64>),
    Blocks(BlockScatter<'a>),
}

impl TangentSink<'_> {
    #[inline]
    fn push(&mut self, v: f64) {
        match self {
            TangentSink::Values(values) => values.push(v),
            TangentSink::Blocks(blocks) => blocks.push(v),
        }
    }

    /// The tangent `k` (column-major) of an element with global slots `slots`: its entries
    /// between free slots, row by row (the pattern order).
    #[inline]
    fn push_element(&mut self, slots: &[Option<usize>], k: &[f64]) {
        match self {
            TangentSink::Values(values) => {
                let n = slots.len();
                for (a, ga) in slots.iter().enumerate() {
                    if ga.is_some() {
                        for (b, gb) in slots.iter().enumerate() {
                            if gb.is_some() {
                                values.push(k[a + n * b]);
                            }
                        }
                    }
                }
            }
            TangentSink::Blocks(blocks) => blocks.push_element(slots, k),
        }
    }
}

/// Sparse pattern of the tangent and, with a block layout, the dense blocks it is assembled
/// into (the block factorisations of `factor` work in place in them).
pub(super) struct TangentSystem {
    pub(super) symbolic: SymbolicSparseColMat<usize>,
    pub(super) argsort: Argsort<usize>,
    /// Block-tridiagonal layout when the nodes are grouped in stations (see
    /// [`Structure::set_node_stations`]); then used instead of the sparse LU.
    pub(super) blocks: Option<BlockLayout>,
    /// Scratch storage of the dense blocks.
    pub(super) block_storage: Vec<f64>,
    /// `(t, c_mass, c_res)` of the tangent `assemble` put into the blocks (to assemble it
    /// again when a symmetric factorisation gives up and has spoilt them).
    pub(super) assembled: Option<(f64, f64, f64)>,
    /// How many tangents `assemble` has put into the blocks: a block factorisation made in
    /// them is spoilt by the next.
    pub(super) block_assemblies: u64,
}

impl std::fmt::Debug for TangentSystem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TangentSystem")
            .field("nnz", &self.symbolic.compute_nnz())
            .finish()
    }
}

/// Evaluate the members of group `g` with `eval` (force, and tangent into the matrix given),
/// sum them (the first straight into `acc`) and visit the sum once.
fn assemble_group<const N: usize>(
    g: &Group<N>,
    tangent: bool,
    k: &mut SMatrix<f64, N, N>,
    acc: &mut SMatrix<f64, N, N>,
    visit: &mut impl FnMut(&[Option<usize>], &[f64], Option<&[f64]>),
    eval: impl Fn(usize, Option<&mut SMatrix<f64, N, N>>) -> SVector<f64, N>,
) {
    let Some((first, rest)) = g.members.split_first() else {
        return;
    };
    let mut f = eval(*first, tangent.then_some(&mut *acc));
    for &i in rest {
        f += eval(i, tangent.then_some(&mut *k));
        if tangent {
            *acc += &*k;
        }
    }
    visit(&g.slots, f.as_slice(), tangent.then_some(acc.as_slice()));
}

impl Structure {
    /// Visit every element with its global slots, force and column-major tangent (the order
    /// defines the sparse pattern).
    fn for_each_element(
        &self,
        t: f64,
        tangent: bool,
        mut visit: impl FnMut(&[Option<usize>], &[f64], Option<&[f64]>),
    ) {
        let mut k = LocalMatrix::zeros();
        let mut k24 = SlidingMatrix::zeros();
        let mut k18 = TieMatrix::zeros();
        let mut acc = LocalMatrix::zeros();
        let mut acc18 = TieMatrix::zeros();
        let mut acc24 = SlidingMatrix::zeros();
        for g in &self.groups.springs {
            assemble_group(g, tangent, &mut k, &mut acc, &mut visit, |i, k| {
                self.springs[i].evaluate(&self.x, k)
            });
        }
        for g in &self.groups.ties {
            assemble_group(g, tangent, &mut k18, &mut acc18, &mut visit, |i, k| {
                self.ties[i].evaluate(&self.x, &self.r, k)
            });
        }
        for g in &self.groups.sliding {
            assemble_group(g, tangent, &mut k24, &mut acc24, &mut visit, |i, k| {
                let l = &self.sliding[i];
                match self.link_motor[i] {
                    Some(m) => {
                        let force = self.dynein_force(m, t);
                        let stiffness = l.stiffness;
                        l.generalized(
                            &self.x,
                            &self.r,
                            |delta| (stiffness * delta - force, stiffness),
                            k,
                        )
                    }
                    None => l.evaluate(&self.x, &self.r, k),
                }
            });
        }
        for b in &self.beams {
            let f = b.evaluate(&self.x, &self.r, tangent.then_some(&mut k));
            let slots = self.slots_frame(b.nodes);
            visit(&slots, f.as_slice(), tangent.then_some(k.as_slice()));
        }
        for b in &self.planar_beams {
            k.fill(0.0);
            let f = b.evaluate(&self.x, &self.r, tangent.then_some(&mut k));
            let slots = self.slots_frame(b.nodes);
            visit(&slots, f.as_slice(), tangent.then_some(k.as_slice()));
        }
        for (m, d) in self.dyneins.iter().enumerate() {
            if self.motor_paired[m] {
                continue;
            }
            let force = self.dynein_force(m, t);
            let f = d.evaluate(&self.x, &self.r, force, tangent.then_some(&mut k24));
            let slots = self.slots_frame4(d.nodes(), [true; 4]);
            visit(&slots, f.as_slice(), tangent.then_some(k24.as_slice()));
        }
    }

    /// Force of dynein station `m` at time `t` (internal units): eq. 12 plus the stroke
    /// forcing.
    pub(crate) fn dynein_force(&self, m: usize, t: f64) -> f64 {
        let (d, drive) = (&self.dyneins[m], &self.drive[m]);
        let mut per_length = drive.amplitude
            * (drive.wavenumber * d.arc_length - self.drive_frequency * t + drive.phase).cos();
        if let Some(st) = &self.stroke {
            let f = crate::stroke::bend(st.station(m), self.drive_frequency * t - st.phase);
            per_length += crate::stroke::pair_force(st.activity, d.pair, st.scale * f);
        }
        per_length * d.tributary_length
    }

    /// Build the sparse pattern of the tangent (and its block layout, where the nodes are
    /// grouped in stations).
    fn build_tangent_system(&mut self) -> Result<()> {
        self.ensure_dofs();
        let mut idx: Vec<Pair<usize, usize>> = Vec::new();
        self.for_each_element(0.0, false, |slots, _, _| {
            for r in slots.iter().flatten() {
                for c in slots.iter().flatten() {
                    idx.push(Pair::new(*r, *c));
                }
            }
        });
        for d in &self.dof {
            for blk in [0..3, 3..6] {
                for r in d[blk.clone()].iter().flatten() {
                    for c in d[blk.clone()].iter().flatten() {
                        idx.push(Pair::new(*r, *c));
                    }
                }
            }
        }
        let blocks = self
            .stations
            .as_ref()
            .filter(|s| s.len() == self.kind.len())
            .and_then(|stations| {
                let mut offsets = vec![0];
                let mut last = None;
                for (node, d) in self.dof.iter().enumerate() {
                    for g in d.iter().flatten() {
                        if last.is_some_and(|b| b != stations[node]) {
                            offsets.push(*g);
                        }
                        last = Some(stations[node]);
                    }
                }
                offsets.push(self.ndof);
                let entries: Vec<(usize, usize)> = idx.iter().map(|p| (p.row, p.col)).collect();
                BlockLayout::new(offsets, &entries)
            });
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(
            self.ndof, self.ndof, &idx,
        )
        .map_err(|e| AxonemeError::SingularTangent {
            time: 0.0,
            reason: format!("{e:?}"),
        })?;
        self.tangent = Some(TangentSystem {
            symbolic,
            argsort,
            blocks,
            block_storage: Vec::new(),
            assembled: None,
            block_assemblies: 0,
        });
        Ok(())
    }

    /// Assemble internal and external forces (and the tangent
    /// `K + c_mass M + c_res R` when `tangent`) at time `t` (internal units).
    pub(crate) fn assemble(
        &mut self,
        t: f64,
        tangent: bool,
        c_mass: f64,
        c_res: f64,
        out: &mut Assembly,
    ) -> Result<()> {
        self.ensure_dofs();
        if tangent && self.tangent.is_none() {
            self.build_tangent_system()?;
        }
        let n = self.ndof;
        out.internal.clear();
        out.internal.resize(n, 0.0);
        out.external.clear();
        out.external.resize(n, 0.0);
        out.values.clear();
        // with a block layout the tangent goes straight into the dense blocks, which held the
        // kept factorisation (it is gone with them)
        let mut storage = match self.tangent.as_mut() {
            Some(sys) if tangent && sys.blocks.is_some() => {
                sys.block_assemblies += 1;
                sys.assembled = Some((t, c_mass, c_res));
                Some(std::mem::take(&mut sys.block_storage))
            }
            _ => None,
        };
        let mut sink = match (
            &mut storage,
            self.tangent.as_ref().and_then(|s| s.blocks.as_ref()),
        ) {
            (Some(storage), Some(layout)) => TangentSink::Blocks(layout.scatter(storage)),
            _ => TangentSink::Values(&mut out.values),
        };
        {
            let internal = &mut out.internal;
            self.for_each_element(t, tangent, |slots, f, k| {
                for (a, ga) in slots.iter().enumerate() {
                    if let Some(ga) = ga {
                        internal[*ga] += f[a];
                    }
                }
                if let Some(k) = k {
                    sink.push_element(slots, k);
                }
            });
        }
        for (node, d) in self.dof.iter().enumerate() {
            let load = &self.loads[node];
            let drag = load.resistance * (self.vel[node] - load.reference_velocity);
            for c in 0..3 {
                if let Some(g) = d[c] {
                    out.external[g] += load.force[c] - drag[c];
                }
                if let Some(g) = d[c + 3] {
                    out.external[g] += load.moment[c];
                }
            }
            if tangent {
                for (blk, base) in [(0..3, 0), (3..6, 3)] {
                    for r in blk.clone() {
                        if d[r].is_none() {
                            continue;
                        }
                        for c in blk.clone() {
                            if d[c].is_none() {
                                continue;
                            }
                            let mut v = 0.0;
                            if base == 0 {
                                v += c_res * load.resistance[(r, c)];
                                if r == c {
                                    v += c_mass * self.mass[node];
                                }
                            } else if r == c {
                                v += c_mass * self.inertia[node];
                            }
                            sink.push(v);
                        }
                    }
                }
            }
        }
        if let (Some(storage), Some(sys)) = (storage, self.tangent.as_mut()) {
            sys.block_storage = storage;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tangent_tests {
    use super::Structure;
    use crate::{Axoneme, AxonemeConfig, CentrelineLoad, NewtonParameters};
    use std::f64::consts::PI;

    /// The assembled tangent (elements, drag and mass terms) is the Jacobian of the assembled
    /// residual, checked by central differences along random directions at a bent, beating
    /// state of the full axoneme.
    #[test]
    fn assembled_tangent_is_the_jacobian_of_the_residual() {
        let config = AxonemeConfig::paper();
        let mut ax = Axoneme::new(&config).unwrap();
        let n = ax.station_count();
        let l = config.geometry.length;
        ax.set_centreline_loads(&CentrelineLoad::isotropic_drag(2.4e-3, l, n))
            .unwrap();
        ax.set_dynein(&crate::fit::in_plane_wave(
            &vec![6e-4; n],
            PI / l,
            2.0 * PI * 15.0,
        ))
        .unwrap();
        ax.solve_static(0.02, 4, &NewtonParameters::default())
            .unwrap();
        let s = ax.structure_mut();
        s.ensure_dofs();
        let t = 0.02 / crate::units::TIME;
        let ndof = s.dof_count();
        let rot = s.rotational_mask();
        // element tangent as a product J v
        let jv = |s: &Structure, v: &[f64]| -> Vec<f64> {
            let mut out = vec![0.0; v.len()];
            s.for_each_element(t, true, |slots, _f, k| {
                let k = k.unwrap();
                let m = slots.len();
                for (a, ga) in slots.iter().enumerate() {
                    let Some(ga) = ga else { continue };
                    for (b, gb) in slots.iter().enumerate() {
                        if let Some(gb) = gb {
                            out[*ga] += k[a + m * b] * v[*gb];
                        }
                    }
                }
            });
            out
        };
        let internal = |s: &Structure| -> Vec<f64> {
            let mut out = vec![0.0; ndof];
            s.for_each_element(t, false, |slots, f, _| {
                for (a, ga) in slots.iter().enumerate() {
                    if let Some(ga) = ga {
                        out[*ga] += f[a];
                    }
                }
            });
            out
        };
        let base = s.configuration();
        let mut rnd = crate::testing::uniform(7);
        let mut worst: f64 = 0.0;
        for _ in 0..4 {
            // translations of order 1e-3 µm, rotations of order 1e-3 rad
            let v: Vec<f64> = rot.iter().map(|_| rnd() * 1e-3).collect();
            let k = jv(s, &v);
            let eps = 1e-4;
            let scaled: Vec<f64> = v.iter().map(|x| x * eps).collect();
            s.apply_increment(&scaled);
            let fp = internal(s);
            s.restore(&base);
            let neg: Vec<f64> = scaled.iter().map(|x| -x).collect();
            s.apply_increment(&neg);
            let fm = internal(s);
            s.restore(&base);
            let scale = k.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let mut err: f64 = 0.0;
            let mut at = 0;
            for g in 0..ndof {
                let fd = (fp[g] - fm[g]) / (2.0 * eps);
                if (fd - k[g]).abs() > err {
                    err = (fd - k[g]).abs();
                    at = g;
                }
            }
            println!(
                "J v: max {scale:e}, largest difference {err:e} at dof {at} (rot {})",
                rot[at]
            );
            worst = worst.max(err / scale);
        }
        assert!(
            worst < 1e-6,
            "tangent differs from the Jacobian by {worst:e} (relative)"
        );
    }
}
