//! Strong coupling: the step repeated from the saved FMU state until the held inputs are a
//! fixed point, for any [`Acceleration`].
//!
//! The held inputs $x$ over $[t, t+h]$ are iterated to the fixed point $x = G(x)$, where $G$
//! steps every slave from the saved state with inputs $x$ (one Jacobi sweep) and returns the
//! connected outputs at $t+h$ (after the feedthrough-respecting exchange). The first
//! iterate $x_0$ is the inputs of the exchange at $t$. After each sweep the step is accepted
//! when the largest scaled residual $\max_c |G(x_k)_c - x_k|_c / s_{q(c)}$ is within
//! `tolerance` ([`InterfaceScaling`]); otherwise the acceleration computes $x_{k+1}$ from
//! $x_k$ and $G(x_k)$, and the slaves are rolled back to $t$.
//!
//! The iteration stops the run with [`CouplingError::NotConverged`] after `max_iterations`
//! sweeps, and earlier with [`CouplingError::Stalled`] when the largest scaled residual has
//! not fallen below its smallest value of the step (by 0.1 % at least) for
//! `stall_iterations` sweeps in a row
//! (no progress: the accelerated iteration cannot reach the tolerance, e.g. because an FMU's
//! own solver tolerance is coarser, or the problem has no fixed point).

use std::fmt;

use super::scaling::{InterfaceScaling, UnknownQuantity};
use super::settings::Convergence;
use super::sweep::sweep;
use super::{
    AccelerationState, AlgorithmState, CoupledSystem, CouplingAlgorithm, CouplingError, Inputs,
    StepResult,
};

/// Progress is a new smallest largest scaled residual of the step, smaller by at least this
/// fraction (so that round-off does not count as progress).
const PROGRESS: f64 = 1e-3;

/// How a strong-coupling algorithm computes the next iterate from the ones so far.
pub trait Acceleration: fmt::Debug {
    /// The algorithm's name as in scenario files.
    fn name(&self) -> &'static str;

    /// A new communication step begins (its first iterate is about to be evaluated).
    fn begin_step(&mut self);

    /// The next iterate $x_{k+1}$ into `next`, from the iterate $x_k$ (`iterate`) and its
    /// image $G(x_k)$ (`image`); `scaling` weights the inputs (1 / scale of their quantity).
    fn next_iterate(
        &mut self,
        iterate: &[f64],
        image: &[f64],
        scaling: &InterfaceScaling,
        next: &mut [f64],
    );

    /// The step was accepted (`true`) or an FMU discarded it and it will be retried with a
    /// smaller step (`false`).
    fn end_step(&mut self, accepted: bool);

    /// What it carries from one step to the next (for a checkpoint).
    fn state(&self) -> AccelerationState;

    /// Continues from a [`state`](Self::state); an error says why it does not fit.
    fn set_state(&mut self, state: AccelerationState) -> Result<(), String>;
}

/// The fixed-point iteration of a step with rollback, accelerated by `A`.
#[derive(Debug, Clone)]
pub struct StrongCoupling<A> {
    acceleration: A,
    max_iterations: u32,
    tolerance: f64,
    stall_iterations: u32,
    scaling: InterfaceScaling,
    iterate: Vec<f64>,
    next: Vec<f64>,
}

impl<A: Acceleration> StrongCoupling<A> {
    /// Strong coupling of `sys`'s connected inputs with `acceleration` and `convergence`.
    pub fn new(
        acceleration: A,
        convergence: Convergence<'_>,
        sys: &CoupledSystem,
    ) -> Result<Self, UnknownQuantity> {
        let n = sys.inputs().len();
        Ok(StrongCoupling {
            acceleration,
            max_iterations: convergence.max_iterations,
            tolerance: convergence.tolerance,
            stall_iterations: convergence.stall_iterations,
            scaling: InterfaceScaling::new(sys, convergence.scaling)?,
            iterate: vec![0.0; n],
            next: vec![0.0; n],
        })
    }

    /// The acceleration (its state after the last step).
    pub fn acceleration(&self) -> &A {
        &self.acceleration
    }

    /// The scales of the coupled quantities.
    pub fn scaling(&self) -> &InterfaceScaling {
        &self.scaling
    }

    fn failure(
        &self,
        sys: &CoupledSystem,
        t: f64,
        iterations: u32,
        worst: (f64, usize),
        best: f64,
        since_best: u32,
    ) -> CouplingError {
        let (instance, variable) = sys.input_name(worst.1);
        let (instance, variable) = (instance.to_owned(), variable.to_owned());
        let algorithm = self.acceleration.name();
        if since_best >= self.stall_iterations {
            CouplingError::Stalled {
                algorithm,
                time: t,
                iterations,
                stalled: since_best,
                residual: worst.0,
                best,
                tolerance: self.tolerance,
                instance,
                variable,
            }
        } else {
            CouplingError::NotConverged {
                algorithm,
                time: t,
                iterations,
                residual: worst.0,
                tolerance: self.tolerance,
                instance,
                variable,
            }
        }
    }
}

impl<A: Acceleration> CouplingAlgorithm for StrongCoupling<A> {
    fn name(&self) -> &'static str {
        self.acceleration.name()
    }

    fn needs_rollback(&self) -> bool {
        true
    }

    fn step(
        &mut self,
        sys: &mut CoupledSystem,
        t: f64,
        h: f64,
    ) -> Result<StepResult, CouplingError> {
        let n = sys.len();
        self.acceleration.begin_step();
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        let mut worst = (f64::INFINITY, 0);
        for k in 0..self.max_iterations {
            let inputs = if k == 0 {
                self.iterate.copy_from_slice(sys.inputs());
                Inputs::Keep
            } else {
                sys.restore(t)?;
                sys.inputs_mut().copy_from_slice(&self.iterate);
                Inputs::Iterate
            };
            let result = sweep(sys, t, h, (0..n).map(|i| (i, inputs)))?;
            if let StepResult::Rejected { .. } = result {
                self.acceleration.end_step(false);
                return Ok(result);
            }
            let image = sys.inputs();
            self.scaling.observe(k == 0, &self.iterate, image);
            worst = self.scaling.worst(&self.iterate, image);
            if worst.0 <= self.tolerance {
                self.acceleration.end_step(true);
                return Ok(StepResult::Accepted);
            }
            if worst.0 < (1.0 - PROGRESS) * best {
                best = worst.0;
                since_best = 0;
            } else {
                best = best.min(worst.0);
                since_best += 1;
                if since_best >= self.stall_iterations {
                    return Err(self.failure(sys, t, k + 1, worst, best, since_best));
                }
            }
            self.acceleration
                .next_iterate(&self.iterate, image, &self.scaling, &mut self.next);
            std::mem::swap(&mut self.iterate, &mut self.next);
        }
        Err(self.failure(sys, t, self.max_iterations, worst, best, since_best))
    }

    fn state(&self) -> AlgorithmState {
        AlgorithmState::Strong {
            scales: self.scaling.scales().map(|(_, s)| s).collect(),
            acceleration: self.acceleration.state(),
        }
    }

    fn set_state(&mut self, state: AlgorithmState) -> Result<(), String> {
        match state {
            AlgorithmState::Strong {
                scales,
                acceleration,
            } => {
                self.scaling.set_scales(&scales)?;
                self.acceleration.set_state(acceleration)
            }
            AlgorithmState::Stateless => Err(format!(
                "{} needs the state of its acceleration, the checkpoint holds none",
                self.name()
            )),
        }
    }
}
