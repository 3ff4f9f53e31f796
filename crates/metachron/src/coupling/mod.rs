//! The coupled system and the coupling algorithms.
//!
//! [`CoupledSystem`] (`system.rs`) owns the slaves and every buffer of the value exchange,
//! allocated once, with a few primitives: [`CoupledSystem::advance`] (set inputs, step, read
//! outputs of one instance), [`CoupledSystem::exchange`] (the value exchange at a
//! communication point, respecting direct feedthrough), and [`CoupledSystem::save`] /
//! [`CoupledSystem::restore`] (rollback through the FMU state).
//!
//! Every algorithm advances the slaves by the one sweep of `sweep.rs` (each instance in turn,
//! then the exchange at the end of the step). The explicit schemes are one sweep per step:
//! [`Jacobi`] (`jacobi.rs`) and [`GaussSeidel`] (`gauss_seidel.rs`). The strong-coupling
//! schemes repeat the sweep from the saved state, with the held inputs as the iterate of a
//! fixed-point problem, in the one iteration loop of `strong.rs` (convergence by the scaled
//! residual of `scaling.rs`, stall detection, rollback); they differ only in the
//! [`Acceleration`] that computes the next iterate from the residual history: [`Aitken`]
//! (`aitken.rs`, dynamic relaxation) and [`IqnIls`] (`iqn_ils.rs`, interface quasi-Newton
//! with a least-squares model of the inverse Jacobian). The `[coupling]` settings of every
//! algorithm are in [`settings`].

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::slave::SlaveError;

mod aitken;
mod gauss_seidel;
mod iqn_ils;
mod jacobi;
mod scaling;
pub mod settings;
mod strong;
mod sweep;
mod system;

pub use aitken::Aitken;
pub use gauss_seidel::GaussSeidel;
pub use iqn_ils::IqnIls;
pub use jacobi::Jacobi;
pub use scaling::{InterfaceScaling, UnknownQuantity};
pub use strong::{Acceleration, StrongCoupling};
pub use system::{CoupledSystem, Ended, Inputs, Kind, Stopwatch, SystemState};

/// Why the coupled simulation stopped.
#[derive(Debug, thiserror::Error)]
pub enum CouplingError {
    /// A slave call failed.
    #[error("t = {time} s: instance `{instance}`: {source}")]
    Slave {
        /// Time of the failing call \[s\].
        time: f64,
        /// The instance.
        instance: String,
        /// The failure.
        source: SlaveError,
    },
    /// An exchanged value is NaN or infinite.
    #[error(
        "t = {time} s: `{instance}.{variable}` is {value}; stopping (rows up to the previous communication point are kept)"
    )]
    NotFinite {
        /// Communication point \[s\].
        time: f64,
        /// The instance.
        instance: String,
        /// The output.
        variable: String,
        /// The value.
        value: f64,
    },
    /// A slave discarded a step and the scenario says stop.
    #[error(
        "t = {time} s: instance `{instance}` discarded the step of {step} s (fmi2Discard){}; set coupling.on_discard = \"halve\" to retry with smaller steps",
        last_successful_time.map(|t| format!(", last successful time {t} s")).unwrap_or_default()
    )]
    Discarded {
        /// Start of the step \[s\].
        time: f64,
        /// The instance.
        instance: String,
        /// The step size \[s\].
        step: f64,
        /// `fmi2LastSuccessfulTime`, if given.
        last_successful_time: Option<f64>,
    },
    /// Halving reached `coupling.min_step` without success.
    #[error(
        "t = {time} s: instance `{instance}` still discards steps of {step} s, below coupling.min_step = {min_step} s"
    )]
    StepTooSmall {
        /// Start of the step \[s\].
        time: f64,
        /// The instance that discarded last.
        instance: String,
        /// The last step tried \[s\].
        step: f64,
        /// The lower bound \[s\].
        min_step: f64,
    },
    /// The strong coupling did not converge within `max_iterations`.
    #[error(
        "t = {time} s: {algorithm} did not converge in {iterations} iterations: largest scaled residual {residual:e} (tolerance {tolerance:e}) on input `{instance}.{variable}`; raise coupling.max_iterations or coupling.tolerance"
    )]
    NotConverged {
        /// The algorithm.
        algorithm: &'static str,
        /// Start of the step \[s\].
        time: f64,
        /// Iterations done.
        iterations: u32,
        /// |residual| / scale of the worst input at the last iteration.
        residual: f64,
        /// `coupling.tolerance`.
        tolerance: f64,
        /// The instance of the worst input.
        instance: String,
        /// The worst input.
        variable: String,
    },
    /// The strong coupling stopped making progress.
    #[error(
        "t = {time} s: {algorithm} stalled: no progress in the last {stalled} of {iterations} iterations; largest scaled residual {residual:e}, smallest of the step {best:e} (tolerance {tolerance:e}) on input `{instance}.{variable}`; the step cannot converge to coupling.tolerance (check the FMUs' own tolerances, or loosen it)"
    )]
    Stalled {
        /// The algorithm.
        algorithm: &'static str,
        /// Start of the step \[s\].
        time: f64,
        /// Iterations done.
        iterations: u32,
        /// Iterations without progress (`coupling.stall_iterations`).
        stalled: u32,
        /// |residual| / scale of the worst input at the last iteration.
        residual: f64,
        /// The smallest largest scaled residual of the step.
        best: f64,
        /// `coupling.tolerance`.
        tolerance: f64,
        /// The instance of the worst input.
        instance: String,
        /// The worst input.
        variable: String,
    },
    /// Rollback is needed but an FMU cannot get and set its state.
    #[error(
        "{reason} needs rollback through the FMU state, but instance `{instance}` has canGetAndSetFMUstate = false"
    )]
    NoRollback {
        /// What needs it.
        reason: &'static str,
        /// The instance.
        instance: String,
    },
}

/// Counters of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    /// Accepted steps (a halved communication step counts each of its pieces).
    pub steps: u64,
    /// Steps rejected (discarded, then retried with a smaller step).
    pub rejected_steps: u64,
    /// Passes over the slaves: one per step for explicit schemes, one per iteration for strong
    /// coupling, rejected passes included.
    pub iterations: u64,
}

/// Result of one attempt to advance the whole system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepResult {
    /// The system is at `t + h`, exchange done.
    Accepted,
    /// An instance discarded the step; the system must be restored before anything else.
    Rejected {
        /// The instance.
        instance: usize,
        /// Its `fmi2LastSuccessfulTime`, if given.
        last_successful_time: Option<f64>,
    },
}
/// A coupling algorithm: advances a [`CoupledSystem`] over one step.
pub trait CouplingAlgorithm: fmt::Debug {
    /// Name as in scenario files.
    fn name(&self) -> &'static str;
    /// Whether [`step`](CouplingAlgorithm::step) restores the saved state itself (strong
    /// coupling); the driver then saves the state before each step.
    fn needs_rollback(&self) -> bool;
    /// Advances from `t` by `h` and does the exchange at `t + h`. Before the call, the inputs
    /// are consistent with the outputs at `t`; if [`needs_rollback`](Self::needs_rollback),
    /// the state at `t` has been saved.
    fn step(
        &mut self,
        sys: &mut CoupledSystem,
        t: f64,
        h: f64,
    ) -> Result<StepResult, CouplingError>;
    /// What the algorithm carries from one communication step to the next (for a
    /// checkpoint). The default: nothing.
    fn state(&self) -> AlgorithmState {
        AlgorithmState::Stateless
    }
    /// Continues from a [`state`](Self::state) of the same algorithm on the same system; an
    /// error says why the state does not fit.
    fn set_state(&mut self, state: AlgorithmState) -> Result<(), String> {
        match state {
            AlgorithmState::Stateless => Ok(()),
            other => Err(format!(
                "{} keeps no state between steps, the checkpoint holds {other:?}",
                self.name()
            )),
        }
    }
}

/// What a coupling algorithm carries from one communication step to the next: with the FMU
/// states and the exchange buffers, what a checkpoint needs so that a resumed run continues
/// bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum AlgorithmState {
    /// Nothing (Jacobi, Gauss-Seidel).
    Stateless,
    /// A strong coupling: the scale of each coupled quantity (automatic scales grow over the
    /// run) and the state of the acceleration.
    Strong {
        /// [`InterfaceScaling`]'s scale per quantity.
        scales: Vec<f64>,
        /// The acceleration's state.
        acceleration: AccelerationState,
    },
}

/// The state an [`Acceleration`] carries between steps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum AccelerationState {
    /// Aitken: the relaxation factor of the last iteration (it restarts at every step).
    Aitken {
        /// $\omega$.
        omega: f64,
    },
    /// IQN-ILS: the step counter and the columns kept from past steps.
    IqnIls {
        /// The number of the current step (window).
        window: u64,
        /// Columns dropped by the filter so far.
        filtered: u64,
        /// Per column, newest first: its window, $\Delta r$ and $\Delta \tilde x$.
        columns: Vec<(u64, Vec<f64>, Vec<f64>)>,
    },
}

#[cfg(test)]
mod tests;
