//! The assembled structure: nodes, degrees of freedom, elements, lumped masses, loads, and the
//! sparse assembly of the internal force and tangent (eq. 17 without the time derivative).
//!
//! Nodes are either *frame* nodes (beam nodes: position and cross-section triad, 6 DOFs, eq. 5)
//! or *point* nodes (membrane and central-sheath nodes: position, 3 DOFs). The public API is SI;
//! internally everything is stored in the units of [`crate::units`].
//!
//! One job per file, in dependency order:
//! * this file: the [`Structure`] type, its state (positions, triads, velocities) and what is
//!   read off it (elements, tensions, strain energy, state snapshots);
//! * `build`: adding nodes, elements, masses, fixed DOFs, loads, dynein stations and the
//!   grouping of the nodes in stations;
//! * `dofs`: the numbering of the free degrees of freedom, the global slots of every element
//!   (and of the element groups assembled as one), and DOF-space views of the state;
//! * `assembly`: the internal and external forces and the tangent, in the sparse pattern or
//!   straight into the dense blocks of a block-tridiagonal layout;
//! * `factor`: the factorisation cache, the kept factorisation of the tangent (block `LDLᵀ`,
//!   block LU or sparse LU) and solves with it;
//! * `correction`: Newton corrections applied to the state, linearly or along the correction
//!   tree.

mod build;

mod dofs;

mod assembly;

mod factor;

mod correction;

pub(crate) use assembly::Assembly;
pub use build::NodalLoad;
pub(crate) use build::{StationDrive, StrokeDrive};
pub use correction::Parent;

use crate::element::beam::Beam;
use crate::element::dynein::DyneinPair;
use crate::element::planar_beam::PlanarBeam;
use crate::element::sliding::SlidingLink;
use crate::element::spring::Spring;
use crate::element::tie::Tie;
use crate::error::{AxonemeError, Result};
use crate::units;
use nalgebra::{Matrix3, Rotation3, Vector3};

/// Kind of a node.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeKind {
    /// Position and rotation (6 DOFs): beam nodes.
    Frame,
    /// Position only (3 DOFs): membrane and sheath nodes.
    Point,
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
    /// The stroke forcing beside eq. 12, if any.
    pub(crate) stroke: Option<StrokeDrive>,
    loads: Vec<NodalLoad>,
    /// Station of each node, if grouped (block-tridiagonal tangent).
    stations: Option<Vec<usize>>,
    /// Springs, ties and sliding links grouped by their nodes (built with the DOFs).
    groups: dofs::ElementGroups,
    /// Sparse pattern and storage of the tangent (built at the first tangent assembly).
    tangent: Option<assembly::TangentSystem>,
    /// The kept factorisation of the tangent.
    factor: factor::FactorCache,
    /// How Newton corrections move each node (empty: added as they are).
    parents: Vec<Option<Parent>>,
    /// Positions before a correction (scratch of [`Structure::apply_correction`]).
    x_before: Vec<Vector3<f64>>,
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
            stroke: None,
            loads: Vec::new(),
            stations: None,
            groups: dofs::ElementGroups::default(),
            tangent: None,
            factor: factor::FactorCache::default(),
            parents: Vec::new(),
            x_before: Vec::new(),
        }
    }

    /// Forget the tangent's pattern and factorisation (the elements or the stations changed).
    fn forget_tangent(&mut self) {
        self.tangent = None;
        self.factor = factor::FactorCache::default();
    }

    fn invalidate(&mut self) {
        self.forget_tangent();
        self.ndof = 0;
        self.dof.clear();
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

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.kind.len()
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

    /// The ties.
    pub fn ties(&self) -> &[Tie] {
        &self.ties
    }

    /// Gap `q - p - a` of tie `i` (m): the membrane end's displacement from the point the
    /// microtubule section carries.
    pub fn tie_gap(&self, i: usize) -> Vector3<f64> {
        self.ties[i].gap(&self.x, &self.r) * units::LENGTH
    }

    /// Sliding of link `i` from its reference (m).
    pub fn sliding(&self, i: usize) -> f64 {
        self.sliding[i].sliding(&self.x, &self.r) * units::LENGTH
    }

    /// The 3D beams (internal units).
    pub fn beams(&self) -> &[Beam] {
        &self.beams
    }

    /// The planar beams (internal units).
    pub fn planar_beams(&self) -> &[PlanarBeam] {
        &self.planar_beams
    }

    pub(crate) fn dyneins(&self) -> &[DyneinPair] {
        &self.dyneins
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

    /// Kinetic energy of the lumped masses and rotational inertias (J).
    pub fn kinetic_energy(&self) -> f64 {
        let e: f64 = (0..self.kind.len())
            .map(|n| {
                0.5 * (self.mass[n] * self.vel[n].norm_squared()
                    + self.inertia[n] * self.omega[n].norm_squared())
            })
            .sum();
        e * units::MASS * units::VELOCITY * units::VELOCITY
    }

    /// Power of the nodal loads at the current velocities (W):
    /// `Σ (force - R (v - reference_velocity)) · v + moment · ω` over the nodes ([`NodalLoad`]).
    /// With a pure drag (`force = 0`, `reference_velocity = 0`) it is `-Σ vᵀ R v`, minus the
    /// power given to the fluid.
    pub fn load_power(&self) -> f64 {
        let p: f64 = self
            .loads
            .iter()
            .zip(self.vel.iter().zip(&self.omega))
            .map(|(l, (v, w))| {
                (l.force - l.resistance * (v - l.reference_velocity)).dot(v) + l.moment.dot(w)
            })
            .sum();
        p * units::FORCE * units::VELOCITY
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

    /// Snapshot of the configuration (positions, rotations).
    pub(crate) fn configuration(&self) -> (Vec<Vector3<f64>>, Vec<Rotation3<f64>>) {
        (self.x.clone(), self.r.clone())
    }

    /// Restore a configuration snapshot.
    pub(crate) fn restore(&mut self, cfg: &(Vec<Vector3<f64>>, Vec<Rotation3<f64>>)) {
        self.x.clone_from(&cfg.0);
        self.r.clone_from(&cfg.1);
    }
}
