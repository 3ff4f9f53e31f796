//! The coupled system and the coupling algorithms.
//!
//! [`CoupledSystem`] owns the slaves and every buffer of the value exchange, allocated once:
//! Real outputs live in one `outputs` vector (a contiguous range per instance), connected
//! inputs in one `inputs` vector indexed by connection (a contiguous range per destination
//! instance), with the value references beside them. The step loop only copies between these
//! buffers and calls the slaves; it does not allocate.
//!
//! Algorithms implement [`CouplingAlgorithm`] on top of a few primitives:
//! [`CoupledSystem::advance`] (set inputs, step, read outputs of one instance),
//! [`CoupledSystem::exchange`] (the value exchange at a communication point, respecting direct
//! feedthrough), and [`CoupledSystem::save`] / [`CoupledSystem::restore`] (rollback through the
//! FMU state). [`Jacobi`] and [`GaussSeidel`] are explicit (one pass per step); [`Aitken`]
//! repeats the step from the saved state until the interface residual vanishes. An interface
//! quasi-Newton scheme (IQN-ILS) is one more implementation of the same trait: it differs from
//! [`Aitken`] only in how the next interface iterate is computed from the residual history.

use std::fmt;
use std::ops::Range;
use std::time::{Duration, Instant};

use crate::scenario::{AitkenSettings, SystemPlan, VarRef};
use crate::slave::{Causality, Slave, SlaveError, StepOutcome, VariableType};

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
    /// The strong coupling did not converge.
    #[error(
        "t = {time} s: {algorithm} did not converge in {iterations} iterations; largest scaled residual {residual:e} on input `{instance}.{variable}`"
    )]
    NotConverged {
        /// The algorithm.
        algorithm: &'static str,
        /// Start of the step \[s\].
        time: f64,
        /// Iterations done.
        iterations: u32,
        /// Residual / (abs + rel * |value|) of the worst input.
        residual: f64,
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
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    /// Accepted steps (a halved communication step counts each of its pieces).
    pub steps: u64,
    /// Steps rejected (discarded, then retried with a smaller step).
    pub rejected_steps: u64,
    /// Passes over the slaves: one per step for explicit schemes, one per iteration for strong
    /// coupling, rejected passes included.
    pub iterations: u64,
}

/// Charges wall time to buckets: one per instance (time inside its calls) and one for the
/// master. Each lap charges the time since the previous lap to one bucket.
#[derive(Debug, Clone)]
pub struct Stopwatch {
    last: Instant,
    buckets: Vec<Duration>,
}

impl Stopwatch {
    fn new(instances: usize) -> Self {
        Stopwatch {
            last: Instant::now(),
            buckets: vec![Duration::ZERO; instances + 1],
        }
    }

    #[inline]
    fn lap(&mut self, bucket: usize) -> Instant {
        let now = Instant::now();
        self.buckets[bucket] += now - self.last;
        self.last = now;
        now
    }

    /// Time charged to instance `i`.
    pub fn instance(&self, i: usize) -> Duration {
        self.buckets[i]
    }

    /// Time charged to the master.
    pub fn master(&self) -> Duration {
        self.buckets[self.buckets.len() - 1]
    }

    /// The instant of the last lap.
    pub fn last(&self) -> Instant {
        self.last
    }

    /// Restarts the lap without charging the time since the last one (after a pause).
    pub fn resume(&mut self) {
        self.last = Instant::now();
    }

    /// Clears all buckets and restarts.
    pub fn reset(&mut self) {
        self.buckets.iter_mut().for_each(|b| *b = Duration::ZERO);
        self.last = Instant::now();
    }
}

/// How [`CoupledSystem::advance`] sets the inputs of the instance before stepping it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Inputs {
    /// Leave them as they are.
    Keep,
    /// Copy the connected outputs into them, then set them.
    Gather,
    /// Set the current contents of the `inputs` buffer (an iterate of a strong coupling).
    Iterate,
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
}

/// The slaves and the preallocated exchange buffers.
pub struct CoupledSystem {
    names: Vec<String>,
    slaves: Vec<Box<dyn Slave>>,
    /// Real outputs of all instances, `out_range[i]` for instance `i`.
    out_vrs: Vec<u32>,
    out_var: Vec<usize>,
    outputs: Vec<f64>,
    out_range: Vec<Range<usize>>,
    /// Connections sorted by destination instance; `inputs[c]` is the value of connection `c`.
    conn_src: Vec<usize>,
    conn_vr: Vec<u32>,
    conn_to: Vec<VarRef>,
    inputs: Vec<f64>,
    /// Per instance: the connections set early (sources already read in exchange order) and
    /// late (sources read after it; no feedthrough from them).
    in_early: Vec<Range<usize>>,
    in_late: Vec<Range<usize>>,
    exchange_order: Vec<usize>,
    feedthrough: Vec<bool>,
    fresh: Vec<bool>,
    /// Recorded variables: output slots or extra reads.
    record_src: Vec<RecordSource>,
    extra_vrs: Vec<u32>,
    extra_values: Vec<f64>,
    extra_range: Vec<Range<usize>>,
    record_values: Vec<f64>,
    /// Rollback copies of the buffers.
    saved_outputs: Vec<f64>,
    saved_inputs: Vec<f64>,
    no_rollback: bool,
    clock: Stopwatch,
    counters: Counters,
    warnings: Vec<String>,
}

#[derive(Debug, Clone, Copy)]
enum RecordSource {
    Output(usize),
    Extra(usize),
}

impl fmt::Debug for CoupledSystem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("CoupledSystem")
            .field("instances", &self.names)
            .field("connections", &self.conn_to.len())
            .field("exchange_order", &self.exchange_order)
            .finish_non_exhaustive()
    }
}

impl CoupledSystem {
    /// Builds the exchange plan for `slaves` (in the order of `plan.instances`).
    ///
    /// # Panics
    ///
    /// If the number of slaves differs from `plan.instances`, or the plan refers to variables
    /// the slaves do not have (a plan from [`Scenario::resolve`](crate::Scenario::resolve) on
    /// the same slaves' descriptions never does).
    pub fn new(slaves: Vec<Box<dyn Slave>>, plan: &SystemPlan) -> Self {
        let n = slaves.len();
        assert_eq!(n, plan.instances.len(), "one slave per planned instance");
        let mut out_vrs = Vec::new();
        let mut out_var = Vec::new();
        let mut out_range = Vec::with_capacity(n);
        let mut slot_of = std::collections::HashMap::new();
        for (i, s) in slaves.iter().enumerate() {
            let start = out_vrs.len();
            for (j, v) in s.description().variables.iter().enumerate() {
                if v.causality == Causality::Output && v.variable_type == VariableType::Real {
                    slot_of.insert(
                        VarRef {
                            instance: i,
                            variable: j,
                        },
                        out_vrs.len(),
                    );
                    out_vrs.push(v.value_reference);
                    out_var.push(j);
                }
            }
            out_range.push(start..out_vrs.len());
        }

        // Feedthrough graph between instances: i -> k when an output of i feeds an input of k
        // on which some output of k depends directly.
        let feeds = |c: &crate::scenario::Connection| {
            let d = slaves[c.to.instance].description();
            d.feedthrough
                .iter()
                .any(|(_, inputs)| inputs.contains(&c.to.variable))
        };
        let mut warnings = Vec::new();
        let exchange_order = topological_order(n, plan, &feeds, &mut warnings);
        let position: Vec<usize> = {
            let mut p = vec![0; n];
            for (k, &i) in exchange_order.iter().enumerate() {
                p[i] = k;
            }
            p
        };
        let feedthrough: Vec<bool> = (0..n)
            .map(|i| {
                plan.connections
                    .iter()
                    .any(|c| c.to.instance == i && feeds(c))
            })
            .collect();

        let mut conns: Vec<&crate::scenario::Connection> = plan.connections.iter().collect();
        let late =
            |c: &crate::scenario::Connection| position[c.from.instance] >= position[c.to.instance];
        conns.sort_by_key(|c| (c.to.instance, late(c)));
        let mut in_early = Vec::with_capacity(n);
        let mut in_late = Vec::with_capacity(n);
        for i in 0..n {
            let start = conns.partition_point(|c| c.to.instance < i);
            let end = conns.partition_point(|c| c.to.instance <= i);
            let split = start + conns[start..end].iter().take_while(|c| !late(c)).count();
            in_early.push(start..split);
            in_late.push(split..end);
        }
        let conn_src: Vec<usize> = conns.iter().map(|c| slot_of[&c.from]).collect();
        let conn_vr: Vec<u32> = conns
            .iter()
            .map(|c| slaves[c.to.instance].description().variables[c.to.variable].value_reference)
            .collect();
        let conn_to: Vec<VarRef> = conns.iter().map(|c| c.to).collect();

        let mut record_src = Vec::with_capacity(plan.recorded.len());
        let mut extra_vrs = Vec::new();
        let mut extra_range = Vec::with_capacity(n);
        let mut extra_index = std::collections::HashMap::new();
        for (i, slave) in slaves.iter().enumerate() {
            let start = extra_vrs.len();
            for r in plan.recorded.iter().filter(|r| r.instance == i) {
                if !slot_of.contains_key(r) && !extra_index.contains_key(r) {
                    extra_index.insert(*r, extra_vrs.len());
                    extra_vrs.push(slave.description().variables[r.variable].value_reference);
                }
            }
            extra_range.push(start..extra_vrs.len());
        }
        for r in &plan.recorded {
            record_src.push(match slot_of.get(r) {
                Some(&slot) => RecordSource::Output(slot),
                None => RecordSource::Extra(extra_index[r]),
            });
        }

        let outputs = vec![0.0; out_vrs.len()];
        let inputs = vec![0.0; conn_vr.len()];
        CoupledSystem {
            names: plan.instances.clone(),
            saved_outputs: outputs.clone(),
            saved_inputs: inputs.clone(),
            slaves,
            out_vrs,
            out_var,
            outputs,
            out_range,
            conn_src,
            conn_vr,
            conn_to,
            inputs,
            in_early,
            in_late,
            exchange_order,
            feedthrough,
            fresh: vec![false; n],
            extra_values: vec![0.0; extra_vrs.len()],
            record_values: vec![0.0; record_src.len()],
            record_src,
            extra_vrs,
            extra_range,
            no_rollback: true,
            clock: Stopwatch::new(n),
            counters: Counters::default(),
            warnings,
        }
    }

    /// Number of instances.
    pub fn len(&self) -> usize {
        self.slaves.len()
    }

    /// Whether there are no instances.
    pub fn is_empty(&self) -> bool {
        self.slaves.is_empty()
    }

    /// Instance names.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The order in which [`exchange`](Self::exchange) visits the instances.
    pub fn exchange_order(&self) -> &[usize] {
        &self.exchange_order
    }

    /// Warnings found while planning (e.g. an algebraic loop).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Counters so far.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// Wall-time accounting so far.
    pub fn stopwatch(&self) -> &Stopwatch {
        &self.clock
    }

    /// The connected input values, one per connection.
    pub fn inputs(&self) -> &[f64] {
        &self.inputs
    }

    /// The connected input values, for an algorithm that sets an iterate
    /// (see [`Inputs::Iterate`]).
    pub fn inputs_mut(&mut self) -> &mut [f64] {
        &mut self.inputs
    }

    /// Instance and variable name of connection `c`'s input.
    pub fn input_name(&self, c: usize) -> (&str, &str) {
        let to = self.conn_to[c];
        (
            &self.names[to.instance],
            &self.slaves[to.instance].description().variables[to.variable].name,
        )
    }

    /// The value of a variable as last read: outputs from the output buffer.
    pub fn output(&self, var: VarRef) -> Option<f64> {
        let range = self.out_range[var.instance].clone();
        self.out_var[range.clone()]
            .iter()
            .position(|&v| v == var.variable)
            .map(|k| self.outputs[range.start + k])
    }

    /// Tells the slaves whether a rollback may follow a step (`noSetFMUStatePriorToCurrentPoint`
    /// is its negation).
    pub fn set_rollback_possible(&mut self, possible: bool) {
        self.no_rollback = !possible;
    }

    /// Checks that every slave can get and set its state.
    pub fn require_rollback(&self, reason: &'static str) -> Result<(), CouplingError> {
        match self
            .slaves
            .iter()
            .position(|s| !s.description().can_get_and_set_state)
        {
            Some(i) => Err(CouplingError::NoRollback {
                reason,
                instance: self.names[i].clone(),
            }),
            None => Ok(()),
        }
    }

    #[inline]
    fn master_bucket(&self) -> usize {
        self.slaves.len()
    }

    #[cold]
    fn slave_error(&self, time: f64, i: usize, source: SlaveError) -> CouplingError {
        CouplingError::Slave {
            time,
            instance: self.names[i].clone(),
            source,
        }
    }

    #[cold]
    fn not_finite(&self, time: f64, slot: usize) -> CouplingError {
        let i = self
            .out_range
            .iter()
            .position(|r| r.contains(&slot))
            .unwrap_or_default();
        CouplingError::NotFinite {
            time,
            instance: self.names[i].clone(),
            variable: self.slaves[i].description().variables[self.out_var[slot]]
                .name
                .clone(),
            value: self.outputs[slot],
        }
    }

    #[inline]
    fn gather(&mut self, range: Range<usize>) {
        for c in range {
            self.inputs[c] = self.outputs[self.conn_src[c]];
        }
    }

    #[inline]
    fn set_inputs(
        &mut self,
        i: usize,
        range: Range<usize>,
        time: f64,
    ) -> Result<(), CouplingError> {
        if range.is_empty() {
            return Ok(());
        }
        let (vrs, values) = (&self.conn_vr[range.clone()], &self.inputs[range]);
        self.slaves[i]
            .set_real(vrs, values)
            .map_err(|e| self.slave_error(time, i, e))
    }

    #[inline]
    fn get_outputs(&mut self, i: usize, time: f64) -> Result<(), CouplingError> {
        let range = self.out_range[i].clone();
        if range.is_empty() {
            return Ok(());
        }
        let (vrs, values) = (
            &self.out_vrs[range.clone()],
            &mut self.outputs[range.clone()],
        );
        if let Err(e) = self.slaves[i].get_real(vrs, values) {
            return Err(self.slave_error(time, i, e));
        }
        if let Some(k) = self.outputs[range.clone()]
            .iter()
            .position(|v| !v.is_finite())
        {
            return Err(self.not_finite(time, range.start + k));
        }
        self.fresh[i] = true;
        Ok(())
    }

    /// Sets the inputs of instance `i` as `inputs` says, steps it from `t` by `h` and, if
    /// `read` is true, reads its outputs. One timed block, charged to the instance.
    #[inline]
    pub fn advance(
        &mut self,
        i: usize,
        t: f64,
        h: f64,
        inputs: Inputs,
        read: bool,
    ) -> Result<StepOutcome, CouplingError> {
        let master = self.master_bucket();
        let all = self.in_early[i].start..self.in_late[i].end;
        if inputs == Inputs::Gather {
            self.gather(all.clone());
        }
        self.clock.lap(master);
        if inputs != Inputs::Keep {
            self.set_inputs(i, all, t)?;
        }
        self.fresh[i] = false;
        let outcome = self.slaves[i]
            .do_step(t, h, self.no_rollback)
            .map_err(|e| self.slave_error(t, i, e))?;
        if read && outcome == StepOutcome::Complete {
            self.get_outputs(i, t + h)?;
        }
        self.clock.lap(i);
        Ok(outcome)
    }

    /// The exchange at communication point `t`: in exchange order (sources before the
    /// instances with direct feedthrough from them), set each instance's inputs from the
    /// outputs read so far and read its outputs if they may have changed; then set the inputs
    /// fed by instances later in the order. Afterwards every input equals its source output.
    pub fn exchange(&mut self, t: f64) -> Result<(), CouplingError> {
        let master = self.master_bucket();
        for k in 0..self.exchange_order.len() {
            let i = self.exchange_order[k];
            let early = self.in_early[i].clone();
            self.gather(early.clone());
            self.clock.lap(master);
            self.set_inputs(i, early, t)?;
            if self.feedthrough[i] || !self.fresh[i] {
                self.get_outputs(i, t)?;
            }
            self.clock.lap(i);
        }
        for k in 0..self.exchange_order.len() {
            let i = self.exchange_order[k];
            let late = self.in_late[i].clone();
            if late.is_empty() {
                continue;
            }
            self.gather(late.clone());
            self.clock.lap(master);
            self.set_inputs(i, late, t)?;
            self.clock.lap(i);
        }
        Ok(())
    }

    /// Saves every slave's state and the exchange buffers at `t`.
    pub fn save(&mut self, t: f64) -> Result<(), CouplingError> {
        self.saved_outputs.copy_from_slice(&self.outputs);
        self.saved_inputs.copy_from_slice(&self.inputs);
        let master = self.master_bucket();
        self.clock.lap(master);
        for i in 0..self.slaves.len() {
            self.slaves[i]
                .save_state()
                .map_err(|e| self.slave_error(t, i, e))?;
            self.clock.lap(i);
        }
        Ok(())
    }

    /// Restores what [`save`](Self::save) saved at `t`.
    pub fn restore(&mut self, t: f64) -> Result<(), CouplingError> {
        self.outputs.copy_from_slice(&self.saved_outputs);
        self.inputs.copy_from_slice(&self.saved_inputs);
        let master = self.master_bucket();
        self.clock.lap(master);
        for i in 0..self.slaves.len() {
            self.slaves[i]
                .restore_state()
                .map_err(|e| self.slave_error(t, i, e))?;
            self.fresh[i] = true;
            self.clock.lap(i);
        }
        Ok(())
    }

    /// Sets up all slaves on `[start, stop]`, applies the start values, leaves initialization
    /// mode and does the initial exchange at `start` (so that direct-feedthrough outputs, e.g.
    /// a damper force `-c v0`, are consistent before the first step).
    pub fn initialize(
        &mut self,
        start: f64,
        stop: f64,
        plan: &SystemPlan,
    ) -> Result<(), CouplingError> {
        use crate::scenario::StartValue;
        self.clock.reset();
        for i in 0..self.slaves.len() {
            self.slaves[i]
                .setup(start, stop)
                .map_err(|e| self.slave_error(start, i, e))?;
        }
        for (var, value) in &plan.start_values {
            let i = var.instance;
            let vr = [self.slaves[i].description().variables[var.variable].value_reference];
            let result = match value {
                StartValue::Real(v) => self.slaves[i].set_real(&vr, &[*v]),
                StartValue::Integer(v) => self.slaves[i].set_integer(&vr, &[*v]),
                StartValue::Boolean(v) => self.slaves[i].set_boolean(&vr, &[*v]),
                StartValue::String(v) => self.slaves[i].set_string(&vr, &[v.as_str()]),
            };
            result.map_err(|e| self.slave_error(start, i, e))?;
        }
        for i in 0..self.slaves.len() {
            self.slaves[i]
                .exit_initialization()
                .map_err(|e| self.slave_error(start, i, e))?;
            self.fresh[i] = false;
        }
        self.exchange(start)?;
        self.clock.reset();
        Ok(())
    }

    /// Reads the recorded variables at `t` (extra reads for those that are not outputs) and
    /// returns them in column order.
    pub fn recorded(&mut self, t: f64) -> Result<&[f64], CouplingError> {
        let master = self.master_bucket();
        for i in 0..self.slaves.len() {
            let range = self.extra_range[i].clone();
            if range.is_empty() {
                continue;
            }
            self.clock.lap(master);
            let (vrs, values) = (
                &self.extra_vrs[range.clone()],
                &mut self.extra_values[range],
            );
            if let Err(e) = self.slaves[i].get_real(vrs, values) {
                return Err(self.slave_error(t, i, e));
            }
            self.clock.lap(i);
        }
        for (k, src) in self.record_src.iter().enumerate() {
            self.record_values[k] = match *src {
                RecordSource::Output(slot) => self.outputs[slot],
                RecordSource::Extra(e) => self.extra_values[e],
            };
        }
        Ok(&self.record_values)
    }

    /// Terminates every slave.
    pub fn terminate(&mut self, t: f64) -> Result<(), CouplingError> {
        for i in 0..self.slaves.len() {
            self.slaves[i]
                .terminate()
                .map_err(|e| self.slave_error(t, i, e))?;
        }
        Ok(())
    }

    /// Resumes the wall-time accounting after a pause (nothing charged for the pause).
    pub fn resume_clock(&mut self) {
        self.clock.resume();
    }

    /// Charges the time since the last lap to the master (call at the end of a step loop).
    pub fn charge_master(&mut self) -> Instant {
        let master = self.master_bucket();
        self.clock.lap(master)
    }

    /// Advances the system from communication point `t0` to `t1` with `algorithm`, retrying
    /// discarded steps with halved steps down to `min_step` when `halve` is set.
    pub fn advance_interval(
        &mut self,
        algorithm: &mut dyn CouplingAlgorithm,
        t0: f64,
        t1: f64,
        halve: Option<f64>,
    ) -> Result<(), CouplingError> {
        let save = halve.is_some() || algorithm.needs_rollback();
        let mut t = t0;
        let mut h = t1 - t0;
        loop {
            let last = t + h >= t1 - 1e-9 * h;
            if last {
                h = t1 - t;
            }
            if save {
                self.save(t)?;
            }
            match algorithm.step(self, t, h)? {
                StepResult::Accepted => {
                    self.counters.steps += 1;
                    if last {
                        return Ok(());
                    }
                    t += h;
                }
                StepResult::Rejected {
                    instance,
                    last_successful_time,
                } => {
                    let Some(min_step) = halve else {
                        return Err(CouplingError::Discarded {
                            time: t,
                            instance: self.names[instance].clone(),
                            step: h,
                            last_successful_time,
                        });
                    };
                    self.restore(t)?;
                    self.counters.rejected_steps += 1;
                    h *= 0.5;
                    if h < min_step {
                        return Err(CouplingError::StepTooSmall {
                            time: t,
                            instance: self.names[instance].clone(),
                            step: h,
                            min_step,
                        });
                    }
                }
            }
        }
    }
}

/// Instances in an order where every instance comes after the sources of the inputs it has
/// direct feedthrough from (Kahn's algorithm, ties broken by instance index). A cycle (an
/// algebraic loop) is broken at its lowest instance, with a warning: that input then lags.
fn topological_order(
    n: usize,
    plan: &SystemPlan,
    feeds: &dyn Fn(&crate::scenario::Connection) -> bool,
    warnings: &mut Vec<String>,
) -> Vec<usize> {
    let edges: Vec<(usize, usize)> = plan
        .connections
        .iter()
        .filter(|c| c.from.instance != c.to.instance && feeds(c))
        .map(|c| (c.from.instance, c.to.instance))
        .collect();
    let mut placed = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let ready = (0..n).find(|&k| {
            !placed[k]
                && edges
                    .iter()
                    .all(|&(from, to)| to != k || placed[from] || from == k)
        });
        let k = match ready {
            Some(k) => k,
            None => {
                let k = (0..n).find(|&k| !placed[k]).unwrap_or_default();
                warnings.push(format!(
                    "algebraic loop through instance `{}` (direct feedthrough in a cycle): its inputs from the loop lag by one exchange",
                    plan.instances[k]
                ));
                k
            }
        };
        placed[k] = true;
        order.push(k);
    }
    order
}

/// Jacobi: every instance steps from `t` with the inputs of the exchange at `t`.
#[derive(Debug, Default, Clone, Copy)]
pub struct Jacobi;

impl CouplingAlgorithm for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn needs_rollback(&self) -> bool {
        false
    }

    fn step(
        &mut self,
        sys: &mut CoupledSystem,
        t: f64,
        h: f64,
    ) -> Result<StepResult, CouplingError> {
        sys.counters.iterations += 1;
        for i in 0..sys.len() {
            if let StepOutcome::Discarded {
                last_successful_time,
            } = sys.advance(i, t, h, Inputs::Keep, true)?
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
}

/// Gauss-Seidel: instances step one after another in `order`; each first takes the outputs
/// of those stepped before it (the paper's Section 4.4: structure with the fluid forces of
/// `t^n`, then fluid with the new positions and velocities).
#[derive(Debug, Clone)]
pub struct GaussSeidel {
    order: Vec<usize>,
}

impl GaussSeidel {
    /// Gauss-Seidel in this order of instance indices.
    pub fn new(order: Vec<usize>) -> Self {
        GaussSeidel { order }
    }
}

impl CouplingAlgorithm for GaussSeidel {
    fn name(&self) -> &'static str {
        "gauss-seidel"
    }

    fn needs_rollback(&self) -> bool {
        false
    }

    fn step(
        &mut self,
        sys: &mut CoupledSystem,
        t: f64,
        h: f64,
    ) -> Result<StepResult, CouplingError> {
        sys.counters.iterations += 1;
        for k in 0..self.order.len() {
            let i = self.order[k];
            let inputs = if k == 0 { Inputs::Keep } else { Inputs::Gather };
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
}

/// Strong coupling with Aitken's dynamic relaxation (Küttler & Wall 2008).
///
/// The held inputs $u$ over $[t, t+h]$ are iterated to the fixed point $u = G(u)$, where
/// $G$ steps every slave from the saved state with inputs $u$ (Jacobi) and returns the
/// connected outputs at $t+h$ (after the feedthrough-respecting exchange). With
/// $r_k = G(u_k) - u_k$: $u_{k+1} = u_k + \omega_k r_k$,
/// $\omega_k = -\omega_{k-1}\, r_{k-1}^\top (r_k - r_{k-1}) / \lVert r_k - r_{k-1}\rVert^2$,
/// $\omega_0$ = `initial_relaxation`, $|\omega_k| \le$ `max_relaxation`. The step is accepted
/// when every $|r_{k,c}| \le$ `abs_tolerance` + `rel_tolerance` $|G(u_k)_c|$.
#[derive(Debug, Clone)]
pub struct Aitken {
    settings: AitkenSettings,
    iterate: Vec<f64>,
    residual: Vec<f64>,
    previous: Vec<f64>,
}

impl Aitken {
    /// Aitken strong coupling for a system with `inputs` connections.
    pub fn new(settings: AitkenSettings, inputs: usize) -> Self {
        Aitken {
            settings,
            iterate: vec![0.0; inputs],
            residual: vec![0.0; inputs],
            previous: vec![0.0; inputs],
        }
    }
}

impl CouplingAlgorithm for Aitken {
    fn name(&self) -> &'static str {
        "aitken"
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
        let s = self.settings;
        let mut omega = s.initial_relaxation;
        let mut worst = (f64::INFINITY, 0);
        for k in 0..s.max_iterations {
            sys.counters.iterations += 1;
            let inputs = if k == 0 {
                Inputs::Keep
            } else {
                sys.restore(t)?;
                sys.inputs.copy_from_slice(&self.iterate);
                Inputs::Iterate
            };
            self.iterate.copy_from_slice(&sys.inputs);
            for i in 0..sys.len() {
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
            worst = (0.0, 0);
            for c in 0..self.residual.len() {
                let r = sys.inputs[c] - self.iterate[c];
                self.residual[c] = r;
                let scaled = r.abs() / (s.abs_tolerance + s.rel_tolerance * sys.inputs[c].abs());
                if scaled > worst.0 {
                    worst = (scaled, c);
                }
            }
            if worst.0 <= 1.0 {
                return Ok(StepResult::Accepted);
            }
            if k > 0 {
                let (mut num, mut den) = (0.0, 0.0);
                for c in 0..self.residual.len() {
                    let d = self.residual[c] - self.previous[c];
                    num += self.previous[c] * d;
                    den += d * d;
                }
                if den > 0.0 {
                    omega = (-omega * num / den).clamp(-s.max_relaxation, s.max_relaxation);
                }
            }
            for c in 0..self.iterate.len() {
                self.iterate[c] += omega * self.residual[c];
            }
            std::mem::swap(&mut self.previous, &mut self.residual);
        }
        let (instance, variable) = sys.input_name(worst.1);
        Err(CouplingError::NotConverged {
            algorithm: "aitken",
            time: t,
            iterations: s.max_iterations,
            residual: worst.0,
            instance: instance.to_owned(),
            variable: variable.to_owned(),
        })
    }
}

#[cfg(test)]
mod tests {
    //! The algorithms on in-process slaves: an exact mass-spring oscillator with a held force
    //! input and a memoryless damper `F = -c v` with direct feedthrough.
    use super::*;
    use crate::scenario::{Connection, StartValue};
    use crate::slave::{SlaveDescription, VariableInfo};

    fn var(name: &str, vr: u32, causality: Causality) -> VariableInfo {
        VariableInfo {
            name: name.to_owned(),
            value_reference: vr,
            causality,
            variable_type: VariableType::Real,
            start: None,
            unit: None,
        }
    }

    /// m x'' = -k x + F, integrated exactly with F held; discards steps longer than
    /// `max_step`; outputs NaN from `nan_after` on.
    #[derive(Debug)]
    struct Oscillator {
        d: SlaveDescription,
        p: [f64; 6], // m, k, x, v, F, (unused)
        saved: Option<[f64; 6]>,
        max_step: f64,
        nan_after: f64,
        t: f64,
    }

    impl Oscillator {
        fn new(x0: f64, v0: f64) -> Self {
            Oscillator {
                d: SlaveDescription {
                    model_name: "MockOscillator".into(),
                    variables: vec![
                        var("m", 0, Causality::Parameter),
                        var("k", 1, Causality::Parameter),
                        var("x", 2, Causality::Output),
                        var("v", 3, Causality::Output),
                        var("F", 4, Causality::Input),
                    ],
                    feedthrough: vec![(2, vec![]), (3, vec![])],
                    can_get_and_set_state: true,
                },
                p: [1.0, 4.0, x0, v0, 0.0, 0.0],
                saved: None,
                max_step: f64::INFINITY,
                nan_after: f64::INFINITY,
                t: 0.0,
            }
        }
    }

    impl Slave for Oscillator {
        fn description(&self) -> &SlaveDescription {
            &self.d
        }
        fn setup(&mut self, start: f64, _stop: f64) -> Result<(), SlaveError> {
            self.t = start;
            Ok(())
        }
        fn exit_initialization(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
        fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), SlaveError> {
            for (vr, v) in vrs.iter().zip(values) {
                self.p[*vr as usize] = *v;
            }
            Ok(())
        }
        fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
            for (vr, v) in vrs.iter().zip(values) {
                *v = if self.t > self.nan_after {
                    f64::NAN
                } else {
                    self.p[*vr as usize]
                };
            }
            Ok(())
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_integer"))
        }
        fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_boolean"))
        }
        fn set_string(&mut self, _: &[u32], _: &[&str]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_string"))
        }
        fn do_step(&mut self, _t: f64, h: f64, _: bool) -> Result<StepOutcome, SlaveError> {
            if h > self.max_step {
                return Ok(StepOutcome::Discarded {
                    last_successful_time: Some(self.t),
                });
            }
            let [m, k, x, v, f, _] = self.p;
            let w = (k / m).sqrt();
            let (s, c) = (w * h).sin_cos();
            let xe = f / k;
            self.p[2] = xe + (x - xe) * c + v / w * s;
            self.p[3] = -(x - xe) * w * s + v * c;
            self.t += h;
            Ok(StepOutcome::Complete)
        }
        fn save_state(&mut self) -> Result<(), SlaveError> {
            self.p[5] = self.t;
            self.saved = Some(self.p);
            Ok(())
        }
        fn restore_state(&mut self) -> Result<(), SlaveError> {
            let saved = self
                .saved
                .ok_or(SlaveError::Unsupported("restore without save"))?;
            self.p = saved;
            self.t = saved[5];
            Ok(())
        }
        fn terminate(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
    }

    /// F = -c v, direct feedthrough.
    #[derive(Debug)]
    struct Damper {
        d: SlaveDescription,
        c: f64,
        v: f64,
    }

    impl Damper {
        fn new(c: f64) -> Self {
            Damper {
                d: SlaveDescription {
                    model_name: "MockDamper".into(),
                    variables: vec![
                        var("v", 0, Causality::Input),
                        var("F", 1, Causality::Output),
                    ],
                    feedthrough: vec![(1, vec![0])],
                    can_get_and_set_state: true,
                },
                c,
                v: 0.0,
            }
        }
    }

    impl Slave for Damper {
        fn description(&self) -> &SlaveDescription {
            &self.d
        }
        fn setup(&mut self, _: f64, _: f64) -> Result<(), SlaveError> {
            Ok(())
        }
        fn exit_initialization(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
        fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), SlaveError> {
            for (vr, v) in vrs.iter().zip(values) {
                assert_eq!(*vr, 0);
                self.v = *v;
            }
            Ok(())
        }
        fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
            for (vr, v) in vrs.iter().zip(values) {
                *v = if *vr == 1 { -self.c * self.v } else { self.v };
            }
            Ok(())
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_integer"))
        }
        fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_boolean"))
        }
        fn set_string(&mut self, _: &[u32], _: &[&str]) -> Result<(), SlaveError> {
            Err(SlaveError::Unsupported("set_string"))
        }
        fn do_step(&mut self, _: f64, _: f64, _: bool) -> Result<StepOutcome, SlaveError> {
            Ok(StepOutcome::Complete)
        }
        fn save_state(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
        fn restore_state(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
        fn terminate(&mut self) -> Result<(), SlaveError> {
            Ok(())
        }
    }

    const OSC_X: VarRef = VarRef {
        instance: 0,
        variable: 2,
    };
    const OSC_V: VarRef = VarRef {
        instance: 0,
        variable: 3,
    };
    const OSC_F: VarRef = VarRef {
        instance: 0,
        variable: 4,
    };
    const DAMPER_V: VarRef = VarRef {
        instance: 1,
        variable: 0,
    };
    const DAMPER_F: VarRef = VarRef {
        instance: 1,
        variable: 1,
    };

    fn plan() -> SystemPlan {
        SystemPlan {
            instances: vec!["oscillator".into(), "damper".into()],
            connections: vec![
                Connection {
                    from: DAMPER_F,
                    to: OSC_F,
                    automatic: false,
                },
                Connection {
                    from: OSC_V,
                    to: DAMPER_V,
                    automatic: true,
                },
            ],
            start_values: vec![(
                VarRef {
                    instance: 0,
                    variable: 1,
                },
                StartValue::Real(4.0),
            )],
            recorded: vec![OSC_X, OSC_V, DAMPER_F],
        }
    }

    fn system(osc: Oscillator, c: f64) -> CoupledSystem {
        CoupledSystem::new(vec![Box::new(osc), Box::new(Damper::new(c))], &plan())
    }

    /// Closed form of m x'' + c x' + k x = 0 (m = 1, k = 4, underdamped).
    fn exact_x(t: f64, c: f64, x0: f64, v0: f64) -> f64 {
        let a = c / 2.0;
        let w = (4.0 - a * a).sqrt();
        (-a * t).exp() * (x0 * (w * t).cos() + (v0 + a * x0) / w * (w * t).sin())
    }

    fn run(
        alg: &mut dyn CouplingAlgorithm,
        h: f64,
        stop: f64,
        halve: Option<f64>,
        osc: Oscillator,
    ) -> Result<(CoupledSystem, f64), CouplingError> {
        let mut sys = system(osc, 0.5);
        sys.set_rollback_possible(true);
        sys.initialize(0.0, stop, &plan())?;
        let n = (stop / h).round() as u64;
        let mut err = 0.0_f64;
        for k in 0..n {
            sys.advance_interval(alg, k as f64 * h, (k + 1) as f64 * h, halve)?;
            let t = (k + 1) as f64 * h;
            err = err.max((sys.output(OSC_X).unwrap() - exact_x(t, 0.5, 1.0, 0.0)).abs());
        }
        Ok((sys, err))
    }

    #[test]
    fn exchange_order_puts_sources_before_feedthrough() {
        let sys = system(Oscillator::new(1.0, 0.0), 0.5);
        assert_eq!(sys.exchange_order(), &[0, 1]);
        assert!(sys.warnings().is_empty());
    }

    #[test]
    fn initial_exchange_respects_feedthrough() {
        let mut sys = system(Oscillator::new(1.0, 2.0), 0.5);
        sys.initialize(0.0, 1.0, &plan()).unwrap();
        assert_eq!(sys.output(DAMPER_F), Some(-1.0), "F(0) = -c v0");
        assert_eq!(sys.inputs(), &[-1.0, 2.0]);
    }

    #[test]
    fn explicit_schemes_are_first_order() {
        for alg in [
            &mut Jacobi as &mut dyn CouplingAlgorithm,
            &mut GaussSeidel::new(vec![0, 1]),
            &mut GaussSeidel::new(vec![1, 0]),
        ] {
            let (_, e1) = run(alg, 0.01, 5.0, None, Oscillator::new(1.0, 0.0)).unwrap();
            let (_, e2) = run(alg, 0.005, 5.0, None, Oscillator::new(1.0, 0.0)).unwrap();
            let order = (e1 / e2).log2();
            assert!(
                (0.95..1.05).contains(&order),
                "{}: order {order}",
                alg.name()
            );
        }
    }

    #[test]
    fn aitken_converges_each_step_and_is_first_order() {
        let mut alg = Aitken::new(AitkenSettings::default(), 2);
        let (sys, e1) = run(&mut alg, 0.01, 5.0, None, Oscillator::new(1.0, 0.0)).unwrap();
        let (_, e2) = run(&mut alg, 0.005, 5.0, None, Oscillator::new(1.0, 0.0)).unwrap();
        let order = (e1 / e2).log2();
        assert!((0.95..1.05).contains(&order), "order {order}");
        let c = sys.counters();
        assert_eq!(c.steps, 500);
        assert!(c.iterations > 2 * c.steps, "{c:?}");
        // Converged: the held force equals -c v at the end of each step.
        assert!((sys.inputs()[0] + 0.5 * sys.output(OSC_V).unwrap()).abs() < 1e-9);
    }

    #[test]
    fn discarded_steps_are_halved_or_stop() {
        let mut osc = Oscillator::new(1.0, 0.0);
        osc.max_step = 0.003;
        let (sys, _) = run(
            &mut GaussSeidel::new(vec![0, 1]),
            0.01,
            0.1,
            Some(1e-5),
            osc,
        )
        .unwrap();
        let c = sys.counters();
        assert_eq!(c.rejected_steps, 20, "two halvings per step: {c:?}");
        assert_eq!(c.steps, 40, "four quarter steps per communication step");
        // Same result as a run with the quarter step.
        let (reference, _) = run(
            &mut GaussSeidel::new(vec![0, 1]),
            0.0025,
            0.1,
            None,
            Oscillator::new(1.0, 0.0),
        )
        .unwrap();
        let (a, b) = (sys.output(OSC_X).unwrap(), reference.output(OSC_X).unwrap());
        assert!((a - b).abs() < 1e-14, "{a} vs {b}");

        let mut osc = Oscillator::new(1.0, 0.0);
        osc.max_step = 0.003;
        let error = run(&mut Jacobi, 0.01, 0.1, None, osc)
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("t = 0 s: instance `oscillator` discarded the step of 0.01 s"),
            "{error}"
        );
        assert!(error.contains("on_discard = \"halve\""), "{error}");

        let mut osc = Oscillator::new(1.0, 0.0);
        osc.max_step = 1e-6;
        let error = run(&mut Jacobi, 0.01, 0.1, Some(1e-4), osc)
            .unwrap_err()
            .to_string();
        assert!(error.contains("below coupling.min_step"), "{error}");
    }

    #[test]
    fn nan_stops_naming_time_instance_variable() {
        let mut osc = Oscillator::new(1.0, 0.0);
        osc.nan_after = 0.25;
        let error = run(&mut GaussSeidel::new(vec![0, 1]), 0.1, 1.0, None, osc).unwrap_err();
        let text = error.to_string();
        assert!(
            text.starts_with("t = 0.30000000000000004 s: `oscillator.x` is NaN"),
            "{text}"
        );
    }
}
