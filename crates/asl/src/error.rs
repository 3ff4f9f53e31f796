//! Structured errors of the solver: every failure names the time, the cell and the variable.

use thiserror::Error;

/// What went wrong in a run of the airway-surface-liquid solver.
///
/// A run never panics on a bad state: a non-finite value, a Courant number above the limit or a
/// conformation tensor that lost positive-definiteness stops the step and is returned as one of
/// these variants, with the simulated time `time` \[s\], the cell index `cell = [i, j, k]`
/// (`i` along the depth x, `j` along y, `k` along z, on the array of the named variable) and the
/// name of the variable.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AslError {
    /// A parameter is outside its admissible range.
    #[error("invalid parameter `{name}`: {reason}")]
    InvalidParameter {
        /// Name of the parameter (as in the serde configuration).
        name: &'static str,
        /// Why it was rejected.
        reason: String,
    },
    /// A NaN or an infinity appeared.
    #[error("non-finite value of `{variable}` at t = {time:e} s in cell {cell:?}")]
    NonFinite {
        /// Simulated time \[s\].
        time: f64,
        /// Index `[i, j, k]` of the offending entry in the variable's array.
        cell: [usize; 3],
        /// Variable name (`"velocity_x"`, `"gauge_potential"`, `"stress_xy"`, ...).
        variable: &'static str,
    },
    /// The advective Courant number exceeded the configured limit.
    #[error(
        "CFL violation of `{variable}` at t = {time:e} s in cell {cell:?}: Courant number {courant:.3} > {limit:.3}"
    )]
    CflViolation {
        /// Simulated time \[s\].
        time: f64,
        /// Index `[i, j, k]` of the face with the largest Courant number.
        cell: [usize; 3],
        /// Velocity component.
        variable: &'static str,
        /// Observed Courant number |u| dt / h.
        courant: f64,
        /// Configured limit.
        limit: f64,
    },
    /// The conformation tensor `c = I + tau / G` of the Maxwell fluid is no longer positive definite.
    #[error(
        "conformation tensor lost positive-definiteness at t = {time:e} s in mucus cell {cell:?} (leading minor {minor} = {value:e})"
    )]
    LossOfPositiveDefiniteness {
        /// Simulated time \[s\].
        time: f64,
        /// Index `[i, j, k]` on the global grid.
        cell: [usize; 3],
        /// Which leading principal minor failed (1, 2 or 3).
        minor: usize,
        /// Its value (dimensionless).
        value: f64,
    },
    /// The iterative solve of the interface terms of the viscous stress did not converge.
    #[error(
        "{solver} did not converge at t = {time:e} s: relative residual {residual:e} after {iterations} iterations"
    )]
    NotConverged {
        /// Simulated time \[s\] at the end of the failed step.
        time: f64,
        /// Which solve.
        solver: &'static str,
        /// Iterations spent.
        iterations: usize,
        /// Final residual relative to the tolerance scale.
        residual: f64,
    },
    /// A field or probe could not be written.
    #[error("output error on `{path}`: {message}")]
    Output {
        /// File that was being written.
        path: String,
        /// The I/O error message.
        message: String,
    },
}
