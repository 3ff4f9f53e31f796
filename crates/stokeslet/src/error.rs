//! Errors of the Stokeslet fluid: structured, naming the cilium, node and position (1-based
//! cilia and nodes in messages, like the FMU variable names; 0-based in the fields).

use crate::kernel::Vec3;

/// Everything that can go wrong in [`crate::StokesletFluid`] or [`crate::MobilitySolver`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StokesletError {
    /// A configuration value is out of its range.
    #[error("invalid parameter {name} = {value:e}: {reason}")]
    InvalidParameter {
        /// The key.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What was expected.
        reason: &'static str,
    },
    /// An input slice has the wrong length.
    #[error("{quantity}: expected {expected} entries, got {got}")]
    WrongLength {
        /// Which input.
        quantity: &'static str,
        /// Expected length.
        expected: usize,
        /// Actual length.
        got: usize,
    },
    /// A position or velocity is NaN or infinite.
    #[error("{quantity} of cilium {}, node {} is not finite: {value:?}", cilium + 1, node + 1)]
    NonFinite {
        /// Which input.
        quantity: &'static str,
        /// Cilium, 0-based.
        cilium: usize,
        /// Node, 0-based.
        node: usize,
        /// The value.
        value: Vec3,
    },
    /// A node is below the wall (x < 0), where the image system has no meaning.
    #[error(
        "node {} of cilium {} is below the wall: x = {:e} m at {position:?} m",
        node + 1, cilium + 1, position[0]
    )]
    BelowWall {
        /// Cilium, 0-based.
        cilium: usize,
        /// Node, 0-based.
        node: usize,
        /// Its position \[m\].
        position: Vec3,
    },
    /// Nodes of two different cilia (or of a cilium and a periodic image of a cilium) are
    /// closer than the regularization length: their blobs overlap and the cilia have, in
    /// effect, collided.
    #[error(
        "node {} of cilium {} at {position_a:?} m and node {} of cilium {} at {position_b:?} m \
         are {distance:e} m apart{}, closer than the regularization length {regularization:e} m",
        node_a + 1, cilium_a + 1, node_b + 1, cilium_b + 1,
        if *periodic_image { " (periodic image)" } else { "" }
    )]
    TooClose {
        /// First cilium, 0-based.
        cilium_a: usize,
        /// Its node, 0-based.
        node_a: usize,
        /// Its position \[m\].
        position_a: Vec3,
        /// Second cilium, 0-based.
        cilium_b: usize,
        /// Its node, 0-based.
        node_b: usize,
        /// Its position \[m\] (of the nearest periodic image when `periodic_image`).
        position_b: Vec3,
        /// Their distance \[m\].
        distance: f64,
        /// Whether the second node is a periodic image.
        periodic_image: bool,
        /// The regularization length epsilon \[m\].
        regularization: f64,
    },
    /// The mobility matrix is not positive definite (e.g. two nodes of one cilium coincide).
    #[error(
        "the mobility matrix is not positive definite at node {} of cilium {} (two nodes \
         coincide, or the nodes are far closer than the regularization length)",
        node + 1, cilium + 1
    )]
    NotPositiveDefinite {
        /// Cilium, 0-based.
        cilium: usize,
        /// Node, 0-based.
        node: usize,
    },
    /// The conjugate-gradient solve did not reach its tolerance
    /// ([`crate::Solver::ConjugateGradients`]).
    #[error(
        "the mobility solve did not converge: {0}; raise `max_iterations` or `tolerance` in \
         [stokeslet.solver.conjugate-gradients], or use solver = \"cholesky\""
    )]
    NotConverged(#[from] crate::iterative::NotConverged),
}
