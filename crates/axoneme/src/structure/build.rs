//! Building a [`Structure`]: nodes, masses, fixed DOFs, elements (springs, ties, sliding links,
//! beams, dynein stations), loads, and the grouping of the nodes in stations that makes the
//! tangent block tridiagonal.

use super::{NodeKind, Structure};
use crate::element::Anchor;
use crate::element::beam::Beam;
use crate::element::dynein::DyneinPair;
use crate::element::planar_beam::PlanarBeam;
use crate::element::sliding::SlidingLink;
use crate::element::spring::Spring;
use crate::element::tie::Tie;
use crate::error::{AxonemeError, Result, non_negative, positive};
use crate::section::{BeamSection, ShearCorrection};
use crate::units;
use nalgebra::{Matrix3, Rotation3, Vector3};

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

/// The stroke forcing of every dynein station ([`crate::stroke`]), internal units: the
/// station's force is `pair_force(activity, pair, scale · f(s, ω t - phase)) ·
/// tributary_length`, with `f`'s coefficients `[c₀, c₁, s₁, ...]` (force per length) at
/// `coefficients[station * width..][..width]`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct StrokeDrive {
    pub activity: crate::config::PairActivity,
    pub width: usize,
    pub coefficients: Vec<f64>,
    pub phase: f64,
    /// Load factor of the static start (1 otherwise).
    pub scale: f64,
}

impl StrokeDrive {
    /// The coefficients of station `m`.
    pub fn station(&self, m: usize) -> &[f64] {
        &self.coefficients[m * self.width..(m + 1) * self.width]
    }
}

impl Structure {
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
        self.forget_tangent();
        Ok(())
    }
}
