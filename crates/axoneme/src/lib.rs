//! Structural model of one 9+2 cilium axoneme (Sections 2, 3.1-3.2, 3.4, 4.4, 5 and Appendix A
//! of the paper): eleven microtubules as large-deflection total-Lagrangian Timoshenko beams,
//! cross-linked by nexin links, radial spokes and membrane links (axial springs, eq. 4),
//! enclosed in an elastic membrane and central sheath, driven by dynein force pairs (eq. 12),
//! with static Newton, implicit BDF2 and the paper's adaptive RK2(3) solvers for eq. 17.
//!
//! The crate knows nothing of FMI. Its public interface is SI; internally the solvers work in
//! micrometres, piconewtons and milliseconds (converted in [`units`] only).
//!
//! Module order is dependency order: units → rotations → elements → sections → structure →
//! solvers → axoneme geometry and forcing.
#![forbid(unsafe_code)]

pub mod axoneme;
pub mod config;
pub mod element;
pub mod error;
pub mod phase;
pub mod rotation;
pub mod section;
pub mod solver;
pub mod spline;
pub mod structure;
pub mod units;

pub use axoneme::{Axoneme, CentrelineLoad};
pub use config::{AxonemeConfig, DyneinForcing, DyneinWave};
pub use error::{AxonemeError, Result};
pub use solver::{Bdf2, NewtonParameters, Rk23, Rk23Parameters, SolveReport};
pub use structure::{NodalLoad, Structure};
