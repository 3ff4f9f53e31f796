//! # metachron-filament
//!
//! Reduced cilium models of metachron, plain Rust with no FMI knowledge (the FMU adapters wrap
//! them): an elastic filament structure and a resistive-force-theory (RFT) fluid, plus the
//! in-process coupled driver used by tests, examples and benchmarks. The cilia interface they
//! implement (coordinates, node order, variable names, the implicit resistance) is specified in
//! `docs/interface.md`; the coupling study in `docs/coupling.md`.
//!
//! All public quantities are SI `f64`. The structure integrates in segment angles, which are
//! dimensionless, so no internal unit scaling is needed.
//!
//! Module order is dependency order: [`error`] -> [`config`] -> `linalg` -> [`filament`]
//! (structure) -> [`rft`] (fluid) -> [`phase`] (the isolated power, for phase adaptation) ->
//! [`coupling`] (driver).
#![forbid(unsafe_code)]

pub mod config;
pub mod coupling;
pub mod error;
pub mod filament;
mod linalg;
pub mod phase;
pub mod rft;

pub use config::{ActiveMoment, FilamentConfig, FilamentParams, IntegrationParameters};
pub use coupling::{
    BeatRecord, BeatScenario, CiliaRow, CiliumRecord, CoupledCilium, CoupledRow, CouplingScheme,
    StabilityVerdict, probe_stability, simulate_beat,
};
pub use error::FilamentError;
pub use filament::{Filament, FilamentState, Mat3, NodeLoads, StepReport, Vec3};
pub use phase::IsolatedPower;
pub use rft::{DragCoefficients, FluidLoads, ResistiveForceTheory, RftConfig};
