//! Finite elements of the axoneme: axial springs (eq. 4), the planar total-Lagrangian
//! Timoshenko beam of Appendix A, its consistent 3D extension, and the dynein motor (eq. 12),
//! the force conjugate to the sliding of the nexin link.
//!
//! Every element works on at most 12 local degrees of freedom and returns its internal force
//! vector and tangent (Jacobian, eq. 8) in internal units (see [`crate::units`]).

pub mod beam;
pub mod dynein;
pub mod planar_beam;
pub mod sliding;
pub mod spring;
pub mod tie;

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Local internal force vector (up to 12 entries).
pub type LocalVector = SVector<f64, 12>;
/// Local tangent matrix (up to 12 × 12).
pub type LocalMatrix = SMatrix<f64, 12, 12>;

/// A point interpolated linearly between two nodes, `x = w0 x[n0] + w1 x[n1]` (the C⁰
/// interpolation of the beam, Section 3.2.3). A link attached at arc length `s` inside a beam
/// element uses the element's end nodes with weights `(1 - ξ, ξ)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// The two nodes (may coincide).
    pub nodes: [usize; 2],
    /// Interpolation weights, summing to one.
    pub weights: [f64; 2],
}

impl Anchor {
    /// An anchor sitting exactly on one node.
    pub fn at(node: usize) -> Self {
        Anchor {
            nodes: [node, node],
            weights: [1.0, 0.0],
        }
    }

    /// An anchor at fraction `xi` in `[0, 1]` of the way from `n0` to `n1`.
    pub fn between(n0: usize, n1: usize, xi: f64) -> Self {
        Anchor {
            nodes: [n0, n1],
            weights: [1.0 - xi, xi],
        }
    }
}

/// The four nodes of an element between two anchors: `a`'s two, then `b`'s.
pub(crate) fn anchor_nodes(a: &Anchor, b: &Anchor) -> [usize; 4] {
    [a.nodes[0], a.nodes[1], b.nodes[0], b.nodes[1]]
}

/// The interpolation weights of [`anchor_nodes`], in the same order.
pub(crate) fn anchor_weights(a: &Anchor, b: &Anchor) -> [f64; 4] {
    [a.weights[0], a.weights[1], b.weights[0], b.weights[1]]
}

/// Unit vector of `d` and the derivative of that unit vector, `(I - t tᵀ)/|d|`.
pub(crate) fn unit_and_projector(d: Vector3<f64>) -> (Vector3<f64>, Matrix3<f64>) {
    let l = d.norm();
    let t = d / l;
    (t, (Matrix3::identity() - t * t.transpose()) / l)
}
