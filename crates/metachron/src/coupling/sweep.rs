//! The one pass over the slaves that every algorithm is made of.

use super::{CoupledSystem, CouplingError, Inputs, StepResult};
use crate::slave::StepOutcome;

/// Steps each instance of `passes` from `t` by `h`, in that order, setting its inputs as its
/// [`Inputs`] says and reading its outputs; then does the exchange at `t + h`. Counts one
/// iteration. An instance that discards the step ends the sweep at once with
/// [`StepResult::Rejected`] (no exchange; the caller restores the saved state). An instance
/// that ends the simulation sets [`CoupledSystem::ended`] for this sweep.
///
/// - Jacobi: every instance with [`Inputs::Keep`] (the inputs of the exchange at `t`);
/// - Gauss-Seidel: the first instance of the order with [`Inputs::Keep`], the others with
///   [`Inputs::Gather`] (the outputs of those stepped before them);
/// - a strong-coupling iteration: every instance with [`Inputs::Iterate`] (the iterate in the
///   input buffer), or [`Inputs::Keep`] for the first iteration of a step.
pub(super) fn sweep(
    sys: &mut CoupledSystem,
    t: f64,
    h: f64,
    passes: impl IntoIterator<Item = (usize, Inputs)>,
) -> Result<StepResult, CouplingError> {
    sys.count_iteration();
    sys.clear_ended();
    for (i, inputs) in passes {
        if let StepOutcome::Discarded {
            last_successful_time,
        } = sys.advance(i, t, h, inputs, true)?
        {
            return Ok(StepResult::Rejected {
                instance: i,
                last_successful_time,
            });
        }
    }
    sys.exchange(t + h)?;
    Ok(StepResult::Accepted)
}
