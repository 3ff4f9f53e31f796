//! The assembled structure: nodes, degrees of freedom, elements, lumped masses, loads, and the
//! sparse assembly of the internal force and tangent (eq. 17 without the time derivative).
//!
//! Nodes are either *frame* nodes (beam nodes: position and cross-section triad, 6 DOFs, eq. 5)
//! or *point* nodes (membrane and central-sheath nodes: position, 3 DOFs). The public API is SI;
//! internally everything is stored in the units of [`crate::units`].

use crate::block::{BlockFactor, BlockLayout, BlockScatter};
use crate::element::beam::Beam;
use crate::element::dynein::DyneinPair;
use crate::element::planar_beam::PlanarBeam;
use crate::element::sliding::{SlidingLink, SlidingMatrix};
use crate::element::spring::Spring;
use crate::element::tie::{Tie, TieMatrix};
use crate::element::{Anchor, LocalMatrix, anchor_weights};
use crate::error::{AxonemeError, Result, non_negative, positive};
use crate::rotation::exp;
use crate::section::{BeamSection, ShearCorrection};
use crate::units;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Argsort, Pair, SparseColMat, SymbolicSparseColMat};
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

/// Kind of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeKind {
    /// Position and rotation (6 DOFs): beam nodes.
    Frame,
    /// Position only (3 DOFs): membrane and sheath nodes.
    Point,
}

/// External action on one node for the coming solve or step, SI.
///
/// The applied force is `force - resistance · (v - reference_velocity)`, with `v` the node's
/// velocity at the *new* time level, so that a fluid force linearised as
/// `F = Fₙ + R (vₙ - v)` is treated implicitly by the dynamic integrators (`Fₙ` the force
/// evaluated at velocity `vₙ`). Static solves ignore the resistance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodalLoad {
    /// Applied force (N).
    pub force: Vector3<f64>,
    /// Applied moment, frame nodes only (N·m).
    pub moment: Vector3<f64>,
    /// Linear resistance matrix `R` (N·s/m), symmetric positive semi-definite.
    pub resistance: Matrix3<f64>,
    /// Velocity at which `force` was evaluated (m/s).
    pub reference_velocity: Vector3<f64>,
}

impl NodalLoad {
    /// No load.
    pub fn zero() -> Self {
        NodalLoad {
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
            resistance: Matrix3::zeros(),
            reference_velocity: Vector3::zeros(),
        }
    }

    /// A pure force (N).
    pub fn from_force(force: Vector3<f64>) -> Self {
        NodalLoad {
            force,
            ..Self::zero()
        }
    }

    fn to_internal(self) -> Self {
        NodalLoad {
            force: self.force / units::FORCE,
            moment: self.moment / units::MOMENT,
            resistance: self.resistance / units::RESISTANCE,
            reference_velocity: self.reference_velocity / units::VELOCITY,
        }
    }

    fn is_finite(&self) -> bool {
        self.force.iter().all(|v| v.is_finite())
            && self.moment.iter().all(|v| v.is_finite())
            && self.resistance.iter().all(|v| v.is_finite())
            && self.reference_velocity.iter().all(|v| v.is_finite())
    }
}

/// Drive law of one dynein station, internal units: force
/// `amplitude · cos(wavenumber · s - ω t + phase) · tributary_length` (eq. 12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StationDrive {
    pub amplitude: f64,
    pub wavenumber: f64,
    pub phase: f64,
}

/// Sparse pattern and cached symbolic LU of the tangent.
struct SparseSystem {
    symbolic: SymbolicSparseColMat<usize>,
    argsort: Argsort<usize>,
    lu: Option<SymbolicLu<usize>>,
    /// Block-tridiagonal layout when the nodes are grouped in stations (see
    /// [`Structure::set_node_stations`]); then used instead of the sparse LU.
    blocks: Option<BlockLayout>,
    /// Scratch storage of the dense blocks.
    block_storage: Vec<f64>,
    /// `(t, c_mass, c_res)` of the tangent `assemble` put into the blocks (to assemble it
    /// again when a symmetric factorisation gives up and has spoilt them).
    assembled: Option<(f64, f64, f64)>,
    /// Last numeric factorisation and the (mass, resistance) coefficients it was built with.
    factor: Option<(Factor, f64, f64)>,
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
}

/// A kept factorisation of the tangent.
#[derive(Debug)]
enum Factor {
    Sparse(Box<Lu<usize, f64>>),
    Blocks(BlockFactor),
}

impl std::fmt::Debug for SparseSystem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseSystem")
            .field("nnz", &self.argsort_len())
            .finish()
    }
}

impl SparseSystem {
    fn argsort_len(&self) -> usize {
        self.symbolic.compute_nnz()
    }
}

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

/// Elements of one family that act on the same nodes (e.g. the four links of one station pair
/// inside a beam element): evaluated one by one, summed, and assembled once with the group's
/// slots, where a node whose weight is zero in every member has no slots.
#[derive(Debug, Clone)]
struct Group<const N: usize> {
    members: Vec<usize>,
    slots: [Option<usize>; N],
}

#[derive(Debug, Clone, Default)]
struct ElementGroups {
    springs: Vec<Group<12>>,
    ties: Vec<Group<18>>,
    sliding: Vec<Group<24>>,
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

/// Group element indices by their node lists, in order of first appearance; `slots` gives the
/// DOFs of a node list with the nodes whose weight is zero in every member dropped.
fn group_by_nodes<const N: usize>(
    count: usize,
    nodes: impl Fn(usize) -> [usize; 4],
    weights: impl Fn(usize) -> [f64; 4],
    slots: impl Fn([usize; 4], [bool; 4]) -> [Option<usize>; N],
) -> Vec<Group<N>> {
    let mut index = std::collections::HashMap::new();
    let mut members: Vec<Vec<usize>> = Vec::new();
    for i in 0..count {
        let g = *index.entry(nodes(i)).or_insert_with(|| {
            members.push(Vec::new());
            members.len() - 1
        });
        members[g].push(i);
    }
    members
        .into_iter()
        .map(|m| {
            let used: [bool; 4] = std::array::from_fn(|p| m.iter().any(|&i| weights(i)[p] != 0.0));
            Group {
                slots: slots(nodes(m[0]), used),
                members: m,
            }
        })
        .collect()
}

/// An assembled finite element structure (beams, springs, dynein pairs) with its state.
#[derive(Debug)]
pub struct Structure {
    kind: Vec<NodeKind>,
    pub(crate) x: Vec<Vector3<f64>>,
    pub(crate) r: Vec<Rotation3<f64>>,
    pub(crate) x_ref: Vec<Vector3<f64>>,
    pub(crate) r_ref: Vec<Rotation3<f64>>,
    pub(crate) vel: Vec<Vector3<f64>>,
    pub(crate) omega: Vec<Vector3<f64>>,
    mass: Vec<f64>,
    inertia: Vec<f64>,
    fixed: Vec<[bool; 6]>,
    dof: Vec<[Option<usize>; 6]>,
    ndof: usize,
    springs: Vec<Spring>,
    ties: Vec<Tie>,
    sliding: Vec<SlidingLink>,
    beams: Vec<Beam>,
    planar_beams: Vec<PlanarBeam>,
    dyneins: Vec<DyneinPair>,
    /// For each sliding link, the dynein station with the same anchors (evaluated together).
    link_motor: Vec<Option<usize>>,
    /// Whether each dynein station is evaluated with its sliding link (`link_motor`).
    motor_paired: Vec<bool>,
    pub(crate) drive: Vec<StationDrive>,
    pub(crate) drive_frequency: f64,
    loads: Vec<NodalLoad>,
    /// Station of each node, if grouped (block-tridiagonal tangent).
    stations: Option<Vec<usize>>,
    /// Springs, ties and sliding links grouped by their nodes (built with the DOFs).
    groups: ElementGroups,
    sparse: Option<SparseSystem>,
    /// How Newton corrections move each node (empty: added as they are).
    parents: Vec<Option<Parent>>,
    /// Positions before a correction (scratch of [`Structure::apply_correction`]).
    x_before: Vec<Vector3<f64>>,
}

/// How a Newton correction moves a node relative to the node it hangs on (see
/// [`Structure::set_correction_parents`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parent {
    /// The neighbour towards the clamped base on the same filament: the chord from it takes
    /// the direction the correction gives it, and changes its length only by the correction's
    /// component along it (no stretch of second order in the chord's rotation).
    Chain(usize),
    /// A frame node whose cross-section carries this node: the offset from it turns with the
    /// frame's rotation increment, and the rest of the correction is added.
    Carrier(usize),
}

impl Default for Structure {
    fn default() -> Self {
        Self::new()
    }
}

impl Structure {
    /// An empty structure.
    pub fn new() -> Self {
        Structure {
            kind: Vec::new(),
            x: Vec::new(),
            r: Vec::new(),
            x_ref: Vec::new(),
            r_ref: Vec::new(),
            vel: Vec::new(),
            omega: Vec::new(),
            mass: Vec::new(),
            inertia: Vec::new(),
            fixed: Vec::new(),
            dof: Vec::new(),
            ndof: 0,
            springs: Vec::new(),
            ties: Vec::new(),
            sliding: Vec::new(),
            beams: Vec::new(),
            planar_beams: Vec::new(),
            dyneins: Vec::new(),
            link_motor: Vec::new(),
            motor_paired: Vec::new(),
            drive: Vec::new(),
            drive_frequency: 0.0,
            loads: Vec::new(),
            stations: None,
            groups: ElementGroups::default(),
            sparse: None,
            parents: Vec::new(),
            x_before: Vec::new(),
        }
    }

    fn add_node(
        &mut self,
        kind: NodeKind,
        position: Vector3<f64>,
        rotation: Rotation3<f64>,
    ) -> Result<usize> {
        if !position.iter().all(|v| v.is_finite()) {
            return Err(AxonemeError::InvalidParameter {
                name: "position",
                value: f64::NAN,
                reason: "must be finite",
            });
        }
        let p = position / units::LENGTH;
        self.kind.push(kind);
        self.x.push(p);
        self.x_ref.push(p);
        self.r.push(rotation);
        self.r_ref.push(rotation);
        self.vel.push(Vector3::zeros());
        self.omega.push(Vector3::zeros());
        self.mass.push(0.0);
        self.inertia.push(0.0);
        let mut fixed = [false; 6];
        if kind == NodeKind::Point {
            fixed[3..].fill(true);
        }
        self.fixed.push(fixed);
        self.loads.push(NodalLoad::zero());
        self.invalidate();
        Ok(self.kind.len() - 1)
    }

    /// Add a frame node at `position` (m) with cross-section triad `rotation` (columns: the
    /// section's tangent, normal, binormal in space). Returns its index.
    pub fn add_frame_node(
        &mut self,
        position: Vector3<f64>,
        rotation: Rotation3<f64>,
    ) -> Result<usize> {
        self.add_node(NodeKind::Frame, position, rotation)
    }

    /// Add a point node at `position` (m). Returns its index.
    pub fn add_point_node(&mut self, position: Vector3<f64>) -> Result<usize> {
        self.add_node(NodeKind::Point, position, Rotation3::identity())
    }

    fn check_node(&self, node: usize) -> Result<()> {
        if node < self.kind.len() {
            Ok(())
        } else {
            Err(AxonemeError::IndexOutOfRange {
                what: "node",
                index: node,
                count: self.kind.len(),
            })
        }
    }

    /// Clamp a node: all its DOFs fixed at their current values.
    pub fn clamp(&mut self, node: usize) -> Result<()> {
        self.check_node(node)?;
        self.fixed[node] = [true; 6];
        self.invalidate();
        Ok(())
    }

    /// Fix individual DOFs of a node: `mask[c]` for `x, y, z, φx, φy, φz`.
    pub fn fix_dofs(&mut self, node: usize, mask: [bool; 6]) -> Result<()> {
        self.check_node(node)?;
        for (f, m) in self.fixed[node].iter_mut().zip(mask) {
            *f |= m;
        }
        self.invalidate();
        Ok(())
    }

    /// Set a node's lumped mass (kg) and isotropic rotational inertia (kg·m², frame nodes).
    pub fn set_mass(&mut self, node: usize, mass: f64, rotational_inertia: f64) -> Result<()> {
        self.check_node(node)?;
        non_negative("mass", mass)?;
        non_negative("rotational_inertia", rotational_inertia)?;
        self.mass[node] = mass / units::MASS;
        self.inertia[node] = rotational_inertia / units::ROTATIONAL_INERTIA;
        Ok(())
    }

    /// Add a spring of stiffness `k` (N/m) between two anchors, stress free in the current
    /// configuration. Returns its index.
    pub fn add_spring(&mut self, a: Anchor, b: Anchor, k: f64) -> Result<usize> {
        non_negative("spring_stiffness", k)?;
        for n in a.nodes.iter().chain(b.nodes.iter()) {
            self.check_node(*n)?;
        }
        let mut s = Spring {
            a,
            b,
            stiffness: k / units::STIFFNESS,
            rest_length: 0.0,
        };
        s.rest_length = s.chord(&self.x).norm();
        self.springs.push(s);
        self.invalidate();
        Ok(self.springs.len() - 1)
    }

    /// Add a tie of stiffness `k` (N/m) from the cross-section of the microtubule element whose
    /// end (frame) nodes carry anchor `a` to anchor `b` on point nodes, stress free now (see
    /// [`crate::element::tie::Tie`]). Returns its index.
    pub fn add_tie(&mut self, a: Anchor, b: Anchor, k: f64) -> Result<usize> {
        non_negative("tie_stiffness", k)?;
        for n in a.nodes.iter().chain(b.nodes.iter()) {
            self.check_node(*n)?;
        }
        let kinds_ok = a.nodes.iter().all(|n| self.kind[*n] == NodeKind::Frame)
            && b.nodes.iter().all(|n| self.kind[*n] == NodeKind::Point);
        if !kinds_ok {
            return Err(AxonemeError::InvalidParameter {
                name: "tie anchor",
                value: f64::NAN,
                reason: "a tie joins frame nodes (first anchor) to point nodes (second anchor)",
            });
        }
        let tie = Tie::new(a, b, k / units::STIFFNESS, &self.x, &self.r);
        self.ties.push(tie);
        self.invalidate();
        Ok(self.ties.len() - 1)
    }

    /// The ties.
    pub fn ties(&self) -> &[Tie] {
        &self.ties
    }

    /// Gap `q - p - a` of tie `i` (m): the membrane end's displacement from the point the
    /// microtubule section carries.
    pub fn tie_gap(&self, i: usize) -> Vector3<f64> {
        self.ties[i].gap(&self.x, &self.r) * units::LENGTH
    }

    /// Add a sliding link of sliding stiffness `k` (N/m) between two anchors whose nodes are the
    /// ends of the filament elements carrying them (see
    /// [`crate::element::sliding::SlidingLink`]); stress free now. Returns its index.
    pub fn add_sliding_link(&mut self, a: Anchor, b: Anchor, k: f64) -> Result<usize> {
        non_negative("sliding_stiffness", k)?;
        for n in a.nodes.iter().chain(b.nodes.iter()) {
            self.check_node(*n)?;
        }
        if a.nodes[0] == a.nodes[1] || b.nodes[0] == b.nodes[1] {
            return Err(AxonemeError::InvalidParameter {
                name: "sliding link anchor",
                value: f64::NAN,
                reason: "anchor nodes must be the two distinct ends of an element",
            });
        }
        for n in a.nodes.iter().chain(b.nodes.iter()) {
            if self.kind[*n] != NodeKind::Frame {
                return Err(AxonemeError::InvalidParameter {
                    name: "sliding link anchor",
                    value: f64::NAN,
                    reason: "sliding links need frame nodes",
                });
            }
        }
        let mut l = SlidingLink {
            a,
            b,
            stiffness: k / units::STIFFNESS,
            reference: 0.0,
        };
        l.reference = l.sliding(&self.x, &self.r);
        self.sliding.push(l);
        self.link_motor.push(None);
        self.invalidate();
        Ok(self.sliding.len() - 1)
    }

    /// Sliding of link `i` from its reference (m).
    pub fn sliding(&self, i: usize) -> f64 {
        self.sliding[i].sliding(&self.x, &self.r) * units::LENGTH
    }

    fn check_beam_nodes(&self, i: usize, j: usize) -> Result<f64> {
        self.check_node(i)?;
        self.check_node(j)?;
        if self.kind[i] != NodeKind::Frame || self.kind[j] != NodeKind::Frame {
            return Err(AxonemeError::InvalidParameter {
                name: "beam node",
                value: f64::NAN,
                reason: "beam elements need frame nodes",
            });
        }
        let l = (self.x[j] - self.x[i]).norm() * units::LENGTH;
        positive("beam length", l)
    }

    /// Add a 3D TL Timoshenko beam between frame nodes `i` and `j`. Returns its index.
    pub fn add_beam(
        &mut self,
        i: usize,
        j: usize,
        section: &BeamSection,
        correction: ShearCorrection,
    ) -> Result<usize> {
        section.validate()?;
        let l = self.check_beam_nodes(i, j)?;
        let b = Beam::new([i, j], &self.x, &self.r, section.rigidities(l, correction));
        self.beams.push(b);
        self.invalidate();
        Ok(self.beams.len() - 1)
    }

    /// Add a planar (Appendix A) beam in the x-y plane between frame nodes `i` and `j`; it uses
    /// their x, y and z-rotation DOFs only. Returns its index.
    pub fn add_planar_beam(
        &mut self,
        i: usize,
        j: usize,
        section: &BeamSection,
        correction: ShearCorrection,
    ) -> Result<usize> {
        section.validate()?;
        let l = self.check_beam_nodes(i, j)?;
        let b = PlanarBeam::new([i, j], &self.x, &self.r, section.rigidities(l, correction));
        self.planar_beams.push(b);
        self.invalidate();
        Ok(self.planar_beams.len() - 1)
    }

    pub(crate) fn add_dynein(&mut self, pair: DyneinPair) -> usize {
        // a sliding link on the same anchors measures the same δ: evaluate both at once
        let link = (0..self.sliding.len()).rev().find(|&j| {
            self.link_motor[j].is_none()
                && self.sliding[j].a == pair.a
                && self.sliding[j].b == pair.b
        });
        if let Some(j) = link {
            self.link_motor[j] = Some(self.dyneins.len());
        }
        self.motor_paired.push(link.is_some());
        self.dyneins.push(pair);
        self.drive.push(StationDrive {
            amplitude: 0.0,
            wavenumber: 0.0,
            phase: 0.0,
        });
        self.invalidate();
        self.dyneins.len() - 1
    }

    pub(crate) fn dyneins(&self) -> &[DyneinPair] {
        &self.dyneins
    }

    /// Set the load on one node for the next solves/steps (SI; see [`NodalLoad`]).
    pub fn set_load(&mut self, node: usize, load: NodalLoad) -> Result<()> {
        self.check_node(node)?;
        if !load.is_finite() {
            return Err(AxonemeError::InvalidParameter {
                name: "load",
                value: f64::NAN,
                reason: "must be finite",
            });
        }
        self.loads[node] = load.to_internal();
        Ok(())
    }

    /// Remove all loads.
    pub fn clear_loads(&mut self) {
        self.loads.fill(NodalLoad::zero());
    }

    /// Group the nodes in stations (`stations[node]`, non-decreasing in node order) such that
    /// every element couples only nodes of the same or neighbouring stations: the tangent is
    /// then block tridiagonal and factorised by the dense block Thomas algorithm
    /// (`crate::block`) instead of the general sparse LU. A grouping that the elements violate
    /// falls back to the sparse LU, and so does a structure whose node count has changed since.
    pub fn set_node_stations(&mut self, stations: Vec<usize>) -> Result<()> {
        if stations.len() != self.kind.len() || stations.windows(2).any(|w| w[1] < w[0]) {
            return Err(AxonemeError::InvalidParameter {
                name: "stations",
                value: stations.len() as f64,
                reason: "one station per node, non-decreasing in node order",
            });
        }
        self.stations = Some(stations);
        self.sparse = None;
        Ok(())
    }

    fn invalidate(&mut self) {
        self.sparse = None;
        self.ndof = 0;
        self.dof.clear();
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.kind.len()
    }

    /// Number of free degrees of freedom.
    pub fn dof_count(&mut self) -> usize {
        self.ensure_dofs();
        self.ndof
    }

    /// Node position (m).
    pub fn position(&self, node: usize) -> Vector3<f64> {
        self.x[node] * units::LENGTH
    }

    /// Node reference position (m).
    pub fn reference_position(&self, node: usize) -> Vector3<f64> {
        self.x_ref[node] * units::LENGTH
    }

    /// Node triad.
    pub fn rotation(&self, node: usize) -> Rotation3<f64> {
        self.r[node]
    }

    /// Node velocity (m/s).
    pub fn velocity(&self, node: usize) -> Vector3<f64> {
        self.vel[node] * units::VELOCITY
    }

    /// Node angular velocity (rad/s).
    pub fn angular_velocity(&self, node: usize) -> Vector3<f64> {
        self.omega[node] * units::ANGULAR_VELOCITY
    }

    /// Overwrite a node's configuration (m, triad) — e.g. to impose a rigid motion in a test.
    pub fn set_configuration(
        &mut self,
        node: usize,
        position: Vector3<f64>,
        rotation: Rotation3<f64>,
    ) -> Result<()> {
        self.check_node(node)?;
        self.x[node] = position / units::LENGTH;
        self.r[node] = rotation;
        Ok(())
    }

    /// The springs (internal units).
    pub fn springs(&self) -> &[Spring] {
        &self.springs
    }

    /// Tension of spring `i` (N).
    pub fn spring_tension(&self, i: usize) -> f64 {
        self.springs[i].tension(&self.x) * units::FORCE
    }

    /// The 3D beams (internal units).
    pub fn beams(&self) -> &[Beam] {
        &self.beams
    }

    /// The planar beams (internal units).
    pub fn planar_beams(&self) -> &[PlanarBeam] {
        &self.planar_beams
    }

    /// Strain energy of beams, springs, ties and sliding links (J).
    pub fn strain_energy(&self) -> f64 {
        let mut e = 0.0;
        for s in &self.springs {
            let d = s.chord(&self.x).norm() - s.rest_length;
            e += 0.5 * s.stiffness * d * d;
        }
        for t in &self.ties {
            e += 0.5 * t.stiffness * t.gap(&self.x, &self.r).norm_squared();
        }
        for l in &self.sliding {
            let d = l.sliding(&self.x, &self.r);
            e += 0.5 * l.stiffness * d * d;
        }
        for b in &self.beams {
            let [i, j] = b.nodes;
            let st = b.state(&self.x[i], &self.r[i], &self.x[j], &self.r[j]);
            e += 0.5
                * b.length
                * (st.force.dot(&st.force_strain) + st.moment.dot(&st.moment_strain));
        }
        for b in &self.planar_beams {
            let st = b.strains(&self.x, &self.r);
            let [n, v, m] = b.resultants(&st);
            e += 0.5 * b.length * (n * st.axial + v * st.shear + m * st.curvature);
        }
        e * units::FORCE * units::LENGTH
    }

    pub(crate) fn ensure_dofs(&mut self) {
        if !self.dof.is_empty() || self.kind.is_empty() {
            return;
        }
        let mut n = 0;
        for f in &self.fixed {
            let mut d = [None; 6];
            for c in 0..6 {
                if !f[c] {
                    d[c] = Some(n);
                    n += 1;
                }
            }
            self.dof.push(d);
        }
        self.ndof = n;
        self.groups = ElementGroups {
            springs: group_by_nodes(
                self.springs.len(),
                |i| self.springs[i].nodes(),
                |i| anchor_weights(&self.springs[i].a, &self.springs[i].b),
                |nodes, used| self.slots_translational(nodes, used),
            ),
            ties: group_by_nodes(
                self.ties.len(),
                |i| self.ties[i].nodes(),
                |i| anchor_weights(&self.ties[i].a, &self.ties[i].b),
                |nodes, used| self.slots_tie(nodes, used),
            ),
            sliding: group_by_nodes(
                self.sliding.len(),
                |i| self.sliding[i].nodes(),
                |i| anchor_weights(&self.sliding[i].a, &self.sliding[i].b),
                |nodes, used| self.slots_frame4(nodes, used),
            ),
        };
    }

    /// Global DOFs of an element's 12 local slots.
    fn slots_translational(&self, nodes: [usize; 4], used: [bool; 4]) -> [Option<usize>; 12] {
        let mut s = [None; 12];
        for (p, n) in nodes.iter().enumerate().filter(|(p, _)| used[*p]) {
            for c in 0..3 {
                s[3 * p + c] = self.dof[*n][c];
            }
        }
        s
    }

    fn slots_frame(&self, nodes: [usize; 2]) -> [Option<usize>; 12] {
        let mut s = [None; 12];
        for (p, n) in nodes.iter().enumerate() {
            for c in 0..6 {
                s[6 * p + c] = self.dof[*n][c];
            }
        }
        s
    }

    fn slots_tie(&self, nodes: [usize; 4], used: [bool; 4]) -> [Option<usize>; 18] {
        let mut s = [None; 18];
        for (p, n) in nodes.iter().enumerate().filter(|(p, _)| used[*p]) {
            let (start, count) = if p < 2 {
                (6 * p, 6)
            } else {
                (12 + 3 * (p - 2), 3)
            };
            s[start..start + count].copy_from_slice(&self.dof[*n][..count]);
        }
        s
    }

    fn slots_frame4(&self, nodes: [usize; 4], used: [bool; 4]) -> [Option<usize>; 24] {
        let mut s = [None; 24];
        for (p, n) in nodes.iter().enumerate().filter(|(p, _)| used[*p]) {
            for c in 0..6 {
                s[6 * p + c] = self.dof[*n][c];
            }
        }
        s
    }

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
                        let force = self.dynein_force(&self.dyneins[m], &self.drive[m], t);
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
        for ((d, drive), _) in self
            .dyneins
            .iter()
            .zip(&self.drive)
            .zip(&self.motor_paired)
            .filter(|(_, p)| !**p)
        {
            let force = self.dynein_force(d, drive, t);
            let f = d.evaluate(&self.x, &self.r, force, tangent.then_some(&mut k24));
            let slots = self.slots_frame4(d.nodes(), [true; 4]);
            visit(&slots, f.as_slice(), tangent.then_some(k24.as_slice()));
        }
    }

    /// Dynein station force at time `t` (internal units).
    pub(crate) fn dynein_force(&self, d: &DyneinPair, drive: &StationDrive, t: f64) -> f64 {
        drive.amplitude
            * (drive.wavenumber * d.arc_length - self.drive_frequency * t + drive.phase).cos()
            * d.tributary_length
    }

    fn build_sparse(&mut self) -> Result<()> {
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
        self.sparse = Some(SparseSystem {
            symbolic,
            argsort,
            lu: None,
            blocks,
            block_storage: Vec::new(),
            assembled: None,
            factor: None,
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
        if tangent && self.sparse.is_none() {
            self.build_sparse()?;
        }
        let n = self.ndof;
        out.internal.clear();
        out.internal.resize(n, 0.0);
        out.external.clear();
        out.external.resize(n, 0.0);
        out.values.clear();
        // with a block layout the tangent goes straight into the dense blocks, which held the
        // kept factorisation (it is gone with them)
        let mut storage = match self.sparse.as_mut() {
            Some(sys) if tangent && sys.blocks.is_some() => {
                if matches!(sys.factor, Some((Factor::Blocks(_), _, _))) {
                    sys.factor = None;
                }
                sys.assembled = Some((t, c_mass, c_res));
                Some(std::mem::take(&mut sys.block_storage))
            }
            _ => None,
        };
        let mut sink = match (
            &mut storage,
            self.sparse.as_ref().and_then(|s| s.blocks.as_ref()),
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
                    let n = slots.len();
                    for (a, ga) in slots.iter().enumerate() {
                        if ga.is_some() {
                            for (b, gb) in slots.iter().enumerate() {
                                if gb.is_some() {
                                    sink.push(k[a + n * b]);
                                }
                            }
                        }
                    }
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
        if let (Some(storage), Some(sys)) = (storage, self.sparse.as_mut()) {
            sys.block_storage = storage;
        }
        Ok(())
    }

    /// Factorise `J` (given by `values` in pattern order, assembled with coefficients
    /// `(c_mass, c_res)`), keep the factorisation and solve `J δ = rhs` in place.
    pub(crate) fn solve(
        &mut self,
        values: &[f64],
        rhs: &mut [f64],
        time: f64,
        symmetric: bool,
    ) -> Result<()> {
        self.factorise(values, (0.0, 0.0), time, symmetric)?;
        self.solve_with_factor(rhs, time)
    }

    /// Factorise and keep `J` assembled with coefficients `coeffs = (c_mass, c_res)`. With
    /// `symmetric` and a block layout its symmetric part `(J + Jᵀ)/2` is factorised instead,
    /// by block `LDLᵀ` (see [`crate::NewtonParameters::symmetric_tangent`]); where that gives
    /// up, `J` is assembled again and factorised by block LU.
    pub(crate) fn factorise(
        &mut self,
        values: &[f64],
        coeffs: (f64, f64),
        time: f64,
        symmetric: bool,
    ) -> Result<()> {
        let sys = self.sparse.as_mut().ok_or(AxonemeError::SingularTangent {
            time,
            reason: "tangent not assembled".into(),
        })?;
        let singular = |e: String| AxonemeError::SingularTangent { time, reason: e };
        sys.factor = None;
        if let Some(layout) = &sys.blocks {
            // an empty `values`: `assemble` has put the tangent into the blocks already
            if !values.is_empty() {
                layout.scatter(&mut sys.block_storage).extend(values);
            }
            if symmetric {
                if let Some(f) = layout.factorise_symmetric(&mut sys.block_storage) {
                    sys.factor = Some((Factor::Blocks(f), coeffs.0, coeffs.1));
                    return Ok(());
                }
                // the blocks are spoilt: J into them again
                match (values.is_empty(), sys.assembled) {
                    (false, _) => layout.scatter(&mut sys.block_storage).extend(values),
                    (true, Some((t, c_mass, c_res))) => {
                        self.assemble(t, true, c_mass, c_res, &mut Assembly::default())?;
                    }
                    (true, None) => {
                        return Err(singular("tangent not assembled".into()));
                    }
                }
            }
            let sys = self.sparse.as_mut().ok_or(AxonemeError::SingularTangent {
                time,
                reason: "tangent not assembled".into(),
            })?;
            let Some(layout) = &sys.blocks else {
                return Err(singular("no block layout".into()));
            };
            let f = layout.factorise(&mut sys.block_storage);

            sys.factor = Some((Factor::Blocks(f), coeffs.0, coeffs.1));
            return Ok(());
        }
        let mat = SparseColMat::new_from_argsort(sys.symbolic.clone(), &sys.argsort, values)
            .map_err(|e| singular(format!("{e:?}")))?;
        if sys.lu.is_none() {
            sys.lu =
                Some(SymbolicLu::try_new(mat.symbolic()).map_err(|e| singular(format!("{e:?}")))?);
        }
        let sym = sys
            .lu
            .clone()
            .ok_or_else(|| singular("no symbolic LU".into()))?;
        let lu =
            Lu::try_new_with_symbolic(sym, mat.as_ref()).map_err(|e| singular(format!("{e:?}")))?;
        sys.factor = Some((Factor::Sparse(Box::new(lu)), coeffs.0, coeffs.1));
        Ok(())
    }

    /// Coefficients `(c_mass, c_res)` of the kept factorisation, if any.
    pub(crate) fn factor_coefficients(&self) -> Option<(f64, f64)> {
        self.sparse
            .as_ref()
            .and_then(|s| s.factor.as_ref())
            .map(|(_, a, b)| (*a, *b))
    }

    /// Solve with the kept factorisation.
    pub(crate) fn solve_with_factor(&self, rhs: &mut [f64], time: f64) -> Result<()> {
        let singular = |e: String| AxonemeError::SingularTangent { time, reason: e };
        let sys = self
            .sparse
            .as_ref()
            .ok_or_else(|| singular("no factorisation".into()))?;
        let (factor, _, _) = sys
            .factor
            .as_ref()
            .ok_or_else(|| singular("no factorisation".into()))?;
        match (factor, &sys.blocks) {
            (Factor::Blocks(f), Some(layout)) => layout.solve(f, &sys.block_storage, rhs),
            (Factor::Sparse(lu), _) => {
                let n = rhs.len();
                let mut b = faer::MatMut::from_column_major_slice_mut(rhs, n, 1);
                use faer::linalg::solvers::SolveCore;
                lu.solve_in_place_with_conj(faer::Conj::No, b.as_mut());
            }
            (Factor::Blocks(_), None) => {
                return Err(singular("block factor without layout".into()));
            }
        }
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(singular("non-finite solution".into()))
        }
    }

    /// Add a DOF-space increment: translations added, rotations `R <- exp(δφ) R`.
    /// How Newton corrections move the nodes (`parents[node]`, a parent's index below the
    /// node's). A correction is linear in the DOFs, so a filament that turns by θ in one
    /// correction is stretched by θ²/2 of its length when its nodes move along the straight
    /// lines the correction gives them. The stiff axial and tie springs then meet a spurious
    /// load of second order, and the next iteration has to undo it. With parents the
    /// correction is applied along the tree instead: [`Parent::Chain`] keeps the chord to the
    /// parent free of that stretch, [`Parent::Carrier`] turns a carried offset with its frame.
    /// Both agree with the linear update to first order, so Newton stays quadratic and the
    /// converged state is the same; on the axoneme's previous fitted beat they save 7 % of the
    /// full-Newton iterations and 14 % of those with the Jacobian kept within a step
    /// (`docs/axoneme.md`, "Speed of one beat"). Nodes with a fixed translational
    /// DOF, and nodes without a parent, take the correction as it is.
    pub fn set_correction_parents(&mut self, parents: Vec<Option<Parent>>) -> Result<()> {
        if parents.len() != self.kind.len() {
            return Err(AxonemeError::InvalidParameter {
                name: "parents",
                value: parents.len() as f64,
                reason: "needs one entry per node",
            });
        }
        for (node, p) in parents.iter().enumerate() {
            let bad = |reason| AxonemeError::InvalidParameter {
                name: "parents",
                value: node as f64,
                reason,
            };
            match *p {
                Some(Parent::Chain(q)) | Some(Parent::Carrier(q)) if q >= node => {
                    return Err(bad("the parent of a node must have a lower index"));
                }
                Some(Parent::Carrier(q)) if self.kind[q] != NodeKind::Frame => {
                    return Err(bad("a carrier must be a frame node"));
                }
                _ => {}
            }
        }
        self.parents = parents;
        Ok(())
    }

    /// Translation and rotation parts of a DOF-space vector at `node` (zero where fixed).
    fn node_part(&self, node: usize, delta: &[f64]) -> (Vector3<f64>, Vector3<f64>) {
        let d = &self.dof[node];
        let part = |c: usize| d[c].map_or(0.0, |g| delta[g]);
        (
            Vector3::new(part(0), part(1), part(2)),
            Vector3::new(part(3), part(4), part(5)),
        )
    }

    /// Apply a Newton correction along the correction tree of
    /// [`Structure::set_correction_parents`] (without one, as [`Structure::apply_increment`]).
    pub(crate) fn apply_correction(&mut self, delta: &[f64]) {
        if self.parents.is_empty() {
            return self.apply_increment(delta);
        }
        self.x_before.clone_from(&self.x);
        for node in 0..self.x.len() {
            let (t, w) = self.node_part(node, delta);
            let free = self.dof[node][..3].iter().all(Option::is_some);
            let moved = match self.parents.get(node).copied().flatten() {
                Some(Parent::Chain(p)) if free => {
                    let (tp, _) = self.node_part(p, delta);
                    let d = self.x_before[node] - self.x_before[p];
                    let u = d + (t - tp);
                    let (len, ulen) = (d.norm(), u.norm());
                    (len > 0.0 && ulen > 0.0)
                        .then(|| self.x[p] + u * ((len + d.dot(&(t - tp)) / len) / ulen))
                }
                Some(Parent::Carrier(p)) if free => {
                    let (tp, wp) = self.node_part(p, delta);
                    let d = self.x_before[node] - self.x_before[p];
                    Some(self.x[p] + exp(&wp) * d + (t - tp) - wp.cross(&d))
                }
                _ => None,
            };
            self.x[node] = moved.unwrap_or(self.x[node] + t);
            if self.kind[node] == NodeKind::Frame && w != Vector3::zeros() {
                self.r[node] = exp(&w) * self.r[node];
            }
        }
    }

    pub(crate) fn apply_increment(&mut self, delta: &[f64]) {
        for (node, d) in self.dof.iter().enumerate() {
            let mut w = Vector3::zeros();
            for c in 0..3 {
                if let Some(g) = d[c] {
                    self.x[node][c] += delta[g];
                }
                if let Some(g) = d[c + 3] {
                    w[c] = delta[g];
                }
            }
            if self.kind[node] == NodeKind::Frame && w != Vector3::zeros() {
                self.r[node] = exp(&w) * self.r[node];
            }
        }
    }

    /// Velocities (translational, angular) gathered in DOF space (internal units).
    pub(crate) fn gather_velocity(&self) -> Vec<f64> {
        let mut v = vec![0.0; self.ndof];
        for (node, d) in self.dof.iter().enumerate() {
            for c in 0..3 {
                if let Some(g) = d[c] {
                    v[g] = self.vel[node][c];
                }
                if let Some(g) = d[c + 3] {
                    v[g] = self.omega[node][c];
                }
            }
        }
        v
    }

    /// Scatter DOF-space velocities to the nodes (fixed DOFs get zero).
    pub(crate) fn scatter_velocity(&mut self, v: &[f64]) {
        for (node, d) in self.dof.iter().enumerate() {
            for c in 0..3 {
                self.vel[node][c] = d[c].map_or(0.0, |g| v[g]);
                self.omega[node][c] = d[c + 3].map_or(0.0, |g| v[g]);
            }
        }
    }

    /// Node positions, rotations (column-major), velocities and angular velocities in the
    /// internal units of [`crate::units`] (a unit conversion would not round-trip exactly).
    #[allow(clippy::type_complexity)]
    pub(crate) fn raw_state(&self) -> (Vec<[f64; 3]>, Vec<[f64; 9]>, Vec<[f64; 3]>, Vec<[f64; 3]>) {
        let v3 =
            |v: &Vec<Vector3<f64>>| -> Vec<[f64; 3]> { v.iter().map(|a| (*a).into()).collect() };
        let rot = self
            .r
            .iter()
            .map(|r| {
                let mut m = [0.0; 9];
                m.copy_from_slice(r.matrix().as_slice());
                m
            })
            .collect();
        (v3(&self.x), rot, v3(&self.vel), v3(&self.omega))
    }

    /// Restore a state of [`Structure::raw_state`] (same node count).
    pub(crate) fn set_raw_state(
        &mut self,
        x: &[[f64; 3]],
        r: &[[f64; 9]],
        v: &[[f64; 3]],
        w: &[[f64; 3]],
    ) -> Result<()> {
        let n = self.kind.len();
        for (name, len) in [
            ("positions", x.len()),
            ("rotations", r.len()),
            ("velocities", v.len()),
            ("angular velocities", w.len()),
        ] {
            if len != n {
                return Err(AxonemeError::LengthMismatch {
                    name,
                    expected: n,
                    actual: len,
                });
            }
        }
        for k in 0..n {
            self.x[k] = Vector3::from(x[k]);
            self.r[k] = Rotation3::from_matrix_unchecked(Matrix3::from_column_slice(&r[k]));
            self.vel[k] = Vector3::from(v[k]);
            self.omega[k] = Vector3::from(w[k]);
        }
        Ok(())
    }

    /// Lumped mass per DOF (internal units).
    pub(crate) fn dof_mass(&self) -> Vec<f64> {
        let mut m = vec![0.0; self.ndof];
        for (node, d) in self.dof.iter().enumerate() {
            for c in 0..3 {
                if let Some(g) = d[c] {
                    m[g] = self.mass[node];
                }
                if let Some(g) = d[c + 3] {
                    m[g] = self.inertia[node];
                }
            }
        }
        m
    }

    /// Whether DOF `g` is rotational.
    pub(crate) fn rotational_mask(&self) -> Vec<bool> {
        let mut m = vec![false; self.ndof];
        for d in &self.dof {
            for g in d[3..].iter().flatten() {
                m[*g] = true;
            }
        }
        m
    }

    /// Snapshot of the configuration (positions, rotations).
    pub(crate) fn configuration(&self) -> (Vec<Vector3<f64>>, Vec<Rotation3<f64>>) {
        (self.x.clone(), self.r.clone())
    }

    /// Restore a configuration snapshot.
    pub(crate) fn restore(&mut self, cfg: &(Vec<Vector3<f64>>, Vec<Rotation3<f64>>)) {
        self.x.clone_from(&cfg.0);
        self.r.clone_from(&cfg.1);
    }

    /// DOF-space difference `q - q_base`: translations subtracted, rotations `log(R R_baseᵀ)`.
    pub(crate) fn difference(&self, base: &(Vec<Vector3<f64>>, Vec<Rotation3<f64>>)) -> Vec<f64> {
        let mut out = vec![0.0; self.ndof];
        for (node, d) in self.dof.iter().enumerate() {
            let dx = self.x[node] - base.0[node];
            let dphi = if self.kind[node] == NodeKind::Frame {
                crate::rotation::log(&(self.r[node] * base.1[node].inverse()))
            } else {
                Vector3::zeros()
            };
            for c in 0..3 {
                if let Some(g) = d[c] {
                    out[g] = dx[c];
                }
                if let Some(g) = d[c + 3] {
                    out[g] = dphi[c];
                }
            }
        }
        out
    }

    /// Largest force and moment entries of a DOF-space residual, SI (N, N·m).
    pub(crate) fn residual_norms(&self, r: &[f64], rot: &[bool]) -> (f64, f64) {
        let mut f: f64 = 0.0;
        let mut m: f64 = 0.0;
        for (v, is_rot) in r.iter().zip(rot) {
            if *is_rot {
                m = m.max(v.abs());
            } else {
                f = f.max(v.abs());
            }
        }
        (f * units::FORCE, m * units::MOMENT)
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

#[cfg(test)]
mod correction_tests {
    use super::{Parent, Structure};
    use crate::rotation::exp;
    use nalgebra::{Rotation3, Vector3};

    /// A clamped chain of three frame nodes along x (0.1 µm apart) and a point node carried
    /// 30 nm off the last one; the DOF vector of a linearised rigid rotation by `theta` about
    /// the base, z axis.
    fn chain(parents: bool) -> (Structure, impl Fn(f64) -> Vec<f64>) {
        let mut s = Structure::new();
        let ids: Vec<usize> = (0..3)
            .map(|i| {
                s.add_frame_node(
                    Vector3::new(1e-7 * i as f64, 0.0, 0.0),
                    Rotation3::identity(),
                )
                .unwrap()
            })
            .collect();
        s.add_point_node(Vector3::new(2e-7, 3e-8, 0.0)).unwrap();
        s.clamp(ids[0]).unwrap();
        if parents {
            s.set_correction_parents(vec![
                None,
                Some(Parent::Chain(ids[0])),
                Some(Parent::Chain(ids[1])),
                Some(Parent::Carrier(ids[2])),
            ])
            .unwrap();
        }
        s.ensure_dofs();
        let x: Vec<Vector3<f64>> = (0..4)
            .map(|i| s.position(i) / crate::units::LENGTH)
            .collect();
        let dof = s.dof.clone();
        let n = s.dof_count();
        let rigid = move |theta: f64| {
            let w = Vector3::new(0.0, 0.0, theta);
            let mut v = vec![0.0; n];
            for (node, d) in dof.iter().enumerate() {
                let t = w.cross(&x[node]);
                for c in 0..3 {
                    if let Some(g) = d[c] {
                        v[g] = t[c];
                    }
                    if let Some(g) = d[c + 3] {
                        v[g] = w[c];
                    }
                }
            }
            v
        };
        (s, rigid)
    }

    /// Along the tree a linearised rotation turns the chord and the carried offset without
    /// stretching them (the linear update stretches them by θ²/2); the two updates differ at
    /// second order only, and not at all for the frame rotations.
    #[test]
    fn corrections_along_the_tree_do_not_stretch_a_turning_filament() {
        let chord = |s: &Structure, a: usize, b: usize| (s.position(b) - s.position(a)).norm();
        let mut gaps = Vec::new();
        for theta in [0.04, 0.02] {
            let (mut tree, rigid) = chain(true);
            let (mut linear, _) = chain(false);
            let delta = rigid(theta);
            tree.apply_correction(&delta);
            linear.apply_correction(&delta);
            for (a, b) in [(0, 1), (1, 2), (2, 3)] {
                let stretch = chord(&tree, a, b) / chord(&chain(false).0, a, b) - 1.0;
                assert!(
                    stretch.abs() < 1e-14,
                    "tree stretches {a}-{b} by {stretch:e}"
                );
                let lin = chord(&linear, a, b) / chord(&chain(false).0, a, b) - 1.0;
                assert!(
                    (lin / (0.5 * theta * theta) - 1.0).abs() < 1e-2,
                    "linear stretch {lin:e}"
                );
            }
            // the carried offset turns with the frame: exactly exp(θ) of the old one
            let offset = tree.position(3) - tree.position(2);
            let turned = exp(&Vector3::new(0.0, 0.0, theta)) * Vector3::new(0.0, 3e-8, 0.0);
            assert!((offset - turned).norm() < 1e-22, "offset {offset:?}");
            assert_eq!(tree.rotation(2), linear.rotation(2));
            gaps.push(
                (0..4)
                    .map(|i| (tree.position(i) - linear.position(i)).norm())
                    .fold(0.0, f64::max),
            );
        }
        // second order: halving θ quarters the difference
        let ratio = gaps[0] / gaps[1];
        assert!((ratio - 4.0).abs() < 0.05, "difference ratio {ratio}");
    }
}
