//! Structured errors of the filament and resistive-force models.
//!
//! Every variant names the quantity, and where it applies the simulated time and the node, so an
//! FMU adapter can turn it into one logged message (`fmi2Error` for bad input, `fmi2Discard` for a
//! step that could not be completed).

use thiserror::Error;

/// What went wrong in the filament structure model, the RFT fluid model or the in-process driver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FilamentError {
    /// A configuration parameter is out of its physical range.
    #[error("parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Field name as it appears in the configuration file.
        name: &'static str,
        /// The offending value (SI).
        value: f64,
        /// What was expected.
        reason: &'static str,
    },
    /// An input array has the wrong number of entries.
    #[error("`{quantity}` has {got} entries, expected {expected}")]
    WrongLength {
        /// Which input.
        quantity: &'static str,
        /// Expected number of entries (nodes).
        expected: usize,
        /// Number received.
        got: usize,
    },
    /// An input value is NaN or infinite.
    #[error("non-finite `{quantity}` at node {node} (0-based) at t = {time} s")]
    NonFiniteInput {
        /// Simulated time at the start of the step \[s\].
        time: f64,
        /// 0-based node index (base = 0).
        node: usize,
        /// Which input.
        quantity: &'static str,
    },
    /// The communication or integration step is not a positive finite number.
    #[error("step size {dt} s at t = {time} s is not positive and finite")]
    InvalidStep {
        /// Simulated time at the start of the step \[s\].
        time: f64,
        /// The step that was asked for \[s\].
        dt: f64,
    },
    /// Newton's method did not converge within the iteration limit.
    #[error(
        "Newton did not converge in {iterations} iterations on the step ending at t = {time} s \
         (last angle increment {increment} rad)"
    )]
    NewtonDidNotConverge {
        /// Simulated time at the end of the attempted step \[s\].
        time: f64,
        /// Iterations performed.
        iterations: usize,
        /// Max-norm of the last Newton increment \[rad\].
        increment: f64,
    },
    /// The Newton Jacobian is singular (zero pivot).
    #[error(
        "singular Newton Jacobian at segment {segment} (0-based) on the step ending at t = {time} s"
    )]
    SingularJacobian {
        /// Simulated time at the end of the attempted step \[s\].
        time: f64,
        /// 0-based segment (unknown) index of the zero pivot.
        segment: usize,
    },
    /// The solution left the physically meaningful range (blow-up).
    #[error(
        "`{quantity}` = {value} at node {node} (0-based) at t = {time} s exceeds its bound {bound}"
    )]
    BlowUp {
        /// Simulated time at the end of the step \[s\].
        time: f64,
        /// 0-based node index.
        node: usize,
        /// Which quantity.
        quantity: &'static str,
        /// Its value (SI).
        value: f64,
        /// The bound it exceeded (SI).
        bound: f64,
    },
}
