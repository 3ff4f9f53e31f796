//! # metachron-stokeslet
//!
//! A fluid in which cilia feel each other: Stokes flow above the no-slip epithelium, with
//! every node of every cilium a regularized Stokeslet (Cortez 2001, 2005) and the wall
//! imposed exactly by the image system of Ainley, Durkin, Embid, Boindala & Cortez
//! (J. Comput. Phys. 227, 4600, 2008), whose singular limit is Blake's (1971). Optionally
//! periodic along the wall. `docs/stokeslet.md` describes the method, its validation and its
//! cost.
//!
//! Module order is dependency order:
//! - [`kernel`]: the free-space regularized Stokeslet and its wall image system;
//! - [`periodic`]: sums over periodic copies along y and z;
//! - [`mobility`]: the dense mobility matrix of a set of points, its Cholesky solve and two
//!   local resistances (a group's translation drag, the diagonal blocks of the resistance
//!   matrix);
//! - [`iterative`]: conjugate gradients on the same system for arrays of many cilia,
//!   preconditioned by each cilium's own block, and the resistance of a cilium alone;
//! - [`fluid`]: the cilia interface (`docs/interface.md`): F, Frest, R and flux_y of an
//!   array of cilia, with the checks of its inputs;
//! - [`error`]: the structured errors.
//!
//! Physics only: nothing here knows FMI (the adapter is `fmu/stokeslet`).
#![forbid(unsafe_code)]

pub mod error;
pub mod fluid;
pub mod iterative;
pub mod kernel;
pub mod mobility;
pub mod periodic;

pub use error::StokesletError;
pub use fluid::{CiliumLoads, ResistanceEstimate, StokesletConfig, StokesletFluid};
pub use iterative::{FarField, NotConverged, Solver};
pub use kernel::{Mat3, Vec3};
pub use mobility::{MobilitySolver, NotPositiveDefinite};
pub use periodic::Periodicity;
