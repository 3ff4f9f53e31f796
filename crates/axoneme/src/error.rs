//! Structured errors of the axoneme model: bad input is reported, never panicked on.

/// Every way building or advancing the structural model can fail.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AxonemeError {
    /// A configuration value is outside its admissible range.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the offending field.
        name: &'static str,
        /// The rejected value (SI).
        value: f64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// An input array has the wrong length.
    #[error("`{name}` has length {actual}, expected {expected}")]
    LengthMismatch {
        /// Name of the offending input.
        name: &'static str,
        /// Length that was expected.
        expected: usize,
        /// Length that was given.
        actual: usize,
    },
    /// A node or element index does not exist in the structure.
    #[error("index {index} out of range for {what} (count {count})")]
    IndexOutOfRange {
        /// Kind of object indexed.
        what: &'static str,
        /// The index given.
        index: usize,
        /// How many objects exist.
        count: usize,
    },
    /// Newton's method did not converge.
    #[error(
        "Newton diverged at t = {time:e} s after {iteration} iterations, residual {residual:e} N"
    )]
    NewtonDiverged {
        /// Simulation time of the failed solve (s).
        time: f64,
        /// Iterations carried out.
        iteration: usize,
        /// Largest nodal force residual at the last iteration (N).
        residual: f64,
    },
    /// The static equilibrium could not be reached: Newton failed at a load factor even after
    /// bisecting the load increment (typically the structure buckles under the forces).
    #[error(
        "no static equilibrium at t = {time:e} s: Newton diverged at load factor {load_factor} \
         of the loads and dynein forces (after {iteration} iterations, residual {residual:e} N); \
         the structure may buckle under these forces: lower the dynein amplitude or the loads"
    )]
    StaticDiverged {
        /// Time at which the dynein forces were frozen (s).
        time: f64,
        /// Fraction λ of the full loads that could not be reached.
        load_factor: f64,
        /// Iterations carried out in the last attempt.
        iteration: usize,
        /// Largest nodal force residual at the last iteration (N).
        residual: f64,
    },
    /// The state became non-finite (NaN or infinite).
    #[error("non-finite state at t = {time:e} s")]
    NonFinite {
        /// Simulation time (s).
        time: f64,
    },
    /// The factorisation of the tangent failed (structurally or numerically singular).
    #[error("singular tangent matrix ({reason}) at t = {time:e} s")]
    SingularTangent {
        /// Simulation time (s).
        time: f64,
        /// Message of the linear solver.
        reason: String,
    },
    /// The adaptive integrator's step fell below its minimum.
    #[error("step size {step:e} s below minimum at t = {time:e} s")]
    StepTooSmall {
        /// Simulation time (s).
        time: f64,
        /// The rejected step (s).
        step: f64,
    },
    /// The fluid model that supplies the centreline loads failed.
    #[error("fluid model failed at t = {time:e} s: {message}")]
    Fluid {
        /// Simulation time (s).
        time: f64,
        /// The fluid model's message.
        message: String,
    },
    /// The explicit integrator needs positive mass on every degree of freedom.
    #[error("degree of freedom {dof} has zero mass; explicit integration impossible")]
    MasslessDof {
        /// Index of the degree of freedom.
        dof: usize,
    },
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, AxonemeError>;

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AxonemeError::InvalidParameter {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Check that `value` is finite and non-negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(AxonemeError::InvalidParameter {
            name,
            value,
            reason: "must be finite and >= 0",
        })
    }
}
