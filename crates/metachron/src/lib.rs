//! `metachron`: the co-simulation master of metachron.
//!
//! It loads FMI 2.0 co-simulation FMUs ([`loader`], through `fmi-rs`), reads a scenario
//! ([`scenario`], TOML; keys in `docs/scenario.md`), couples the slaves ([`coupling`]: Jacobi,
//! Gauss-Seidel in a chosen order, strong coupling with rollback through the FMU state by
//! Aitken relaxation or IQN-ILS) and writes `results.csv`, `summary.json` ([`output`]) and an SSP archive of the
//! system ([`ssp`]); [`checkpoint`] writes and reads the checkpoints a run can resume from.
//! [`simulation`] ties these together for the `metachron run` and `metachron resume`
//! commands.
//!
//! Module order is dependency order: the slave abstraction, the FMU loader that implements
//! it, the scenario that names slaves and variables (its `[coupling]` table is
//! [`coupling::settings`], which depends on nothing), the coupled system with its algorithms,
//! the outputs, the run.
#![forbid(unsafe_code)]

pub mod slave;

pub mod loader;

mod names;
pub mod scenario;

pub mod coupling;

pub mod output;
pub mod ssp;

pub mod checkpoint;

pub mod simulation;

pub mod sweep;

pub use coupling::{
    Aitken, CoupledSystem, CouplingAlgorithm, CouplingError, GaussSeidel, IqnIls, Jacobi,
    StrongCoupling,
};
pub use scenario::{Scenario, ScenarioError};
pub use simulation::{RunError, RunOptions, Simulation, resume_dir, run_to_dir};
pub use slave::{Slave, SlaveDescription, SlaveError};
