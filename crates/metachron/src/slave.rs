//! The co-simulation slave as the master sees it: a variable table, value access, stepping and
//! state save/restore.
//!
//! The coupling algorithms of [`crate::coupling`] only talk to this trait, so they can be tested
//! with in-process mock slaves as well as with FMUs loaded by [`crate::loader`].

use std::fmt;

/// Causality of a variable (FMI 2.0, section 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the environment before initialization (`parameter`).
    Parameter,
    /// Computed from parameters (`calculatedParameter`).
    CalculatedParameter,
    /// Set by the environment at communication points (`input`).
    Input,
    /// Read by the environment at communication points (`output`).
    Output,
    /// Internal value, readable for diagnostics (`local`).
    Local,
    /// The independent variable, time (`independent`).
    Independent,
}

impl Causality {
    /// The attribute value used in `modelDescription.xml`.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl fmt::Display for Causality {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableType {
    /// `fmi2Real`, an `f64`.
    Real,
    /// `fmi2Integer`, an `i32`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
    /// An enumeration, exchanged as `fmi2Integer`.
    Enumeration,
}

impl fmt::Display for VariableType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            VariableType::Real => "Real",
            VariableType::Integer => "Integer",
            VariableType::Boolean => "Boolean",
            VariableType::String => "String",
            VariableType::Enumeration => "Enumeration",
        })
    }
}

/// One scalar variable of a slave.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableInfo {
    /// Name, e.g. `x` or `cilium[2].r[5,1]`.
    pub name: String,
    /// Value reference used in get/set calls.
    pub value_reference: u32,
    /// Causality.
    pub causality: Causality,
    /// Base type.
    pub variable_type: VariableType,
    /// Start value as written in the model description, if any.
    pub start: Option<String>,
    /// Unit, if declared.
    pub unit: Option<String>,
}

/// What the master needs to know about a slave before instantiating the coupling.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SlaveDescription {
    /// Model name, for messages.
    pub model_name: String,
    /// All scalar variables.
    pub variables: Vec<VariableInfo>,
    /// Direct feedthrough: for each output (index into `variables`), the inputs (indices into
    /// `variables`) it depends on within one communication point.
    pub feedthrough: Vec<(usize, Vec<usize>)>,
    /// `canGetAndSetFMUstate`: [`Slave::save_state`] / [`Slave::restore_state`] work.
    pub can_get_and_set_state: bool,
}

impl SlaveDescription {
    /// Index and description of the variable with this name.
    pub fn variable(&self, name: &str) -> Option<(usize, &VariableInfo)> {
        self.variables
            .iter()
            .enumerate()
            .find(|(_, v)| v.name == name)
    }

    /// Names of the variables with one of these causalities.
    pub fn names_with(&self, causalities: &[Causality]) -> Vec<&str> {
        self.variables
            .iter()
            .filter(|v| causalities.contains(&v.causality))
            .map(|v| v.name.as_str())
            .collect()
    }

    /// Whether output `output` depends directly on input `input` (both indices into
    /// `variables`). An output without a feedthrough entry depends on no input.
    pub fn depends_on(&self, output: usize, input: usize) -> bool {
        self.feedthrough
            .iter()
            .any(|(o, inputs)| *o == output && inputs.contains(&input))
    }
}

/// Outcome of a step that did not fail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The slave reached the end of the communication step.
    Complete,
    /// The slave could not complete the step (`fmi2Discard`); it stopped at
    /// `last_successful_time` if it says so. The master must roll back or stop.
    Discarded {
        /// `fmi2LastSuccessfulTime` \[s\], when the slave answers it.
        last_successful_time: Option<f64>,
    },
    /// The slave asks to end the simulation (`fmi2Discard` with `fmi2Terminated` true): the
    /// model reached its end at `last_successful_time` (the end of the step, or before it).
    /// The master ends the run there; the slave takes no further step.
    Terminated {
        /// `fmi2LastSuccessfulTime` \[s\], when the slave answers it.
        last_successful_time: Option<f64>,
    },
}

/// A failed call into a slave.
#[derive(Debug, thiserror::Error)]
pub enum SlaveError {
    /// The call returned an error status.
    #[error("{call} returned {status}{}", format_messages(messages))]
    Call {
        /// The FMI function, e.g. `fmi2DoStep`.
        call: &'static str,
        /// The status, e.g. `fmi2Error`.
        status: String,
        /// Messages the slave logged since the previous call.
        messages: Vec<String>,
    },
    /// The slave does not offer this capability.
    #[error("{0} is not supported by this slave")]
    Unsupported(&'static str),
}

fn format_messages(messages: &[String]) -> String {
    if messages.is_empty() {
        String::new()
    } else {
        format!("; the FMU logged: {}", messages.join(" | "))
    }
}

/// A co-simulation slave.
///
/// The calling sequence is FMI 2.0's: [`setup`](Slave::setup) (setup experiment and enter
/// initialization mode), values may then be set and outputs read,
/// [`exit_initialization`](Slave::exit_initialization), then [`do_step`](Slave::do_step) with
/// value exchange between steps, and finally [`terminate`](Slave::terminate).
pub trait Slave {
    /// The variable table and capabilities.
    fn description(&self) -> &SlaveDescription;
    /// Sets up the experiment on `[start_time, stop_time]` \[s\] and enters initialization mode.
    fn setup(&mut self, start_time: f64, stop_time: f64) -> Result<(), SlaveError>;
    /// Leaves initialization mode.
    fn exit_initialization(&mut self) -> Result<(), SlaveError>;
    /// Sets Real values.
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), SlaveError>;
    /// Reads Real values.
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), SlaveError>;
    /// Reads Integer (and Enumeration) values. The default: unsupported (a slave without
    /// such variables).
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), SlaveError> {
        let _ = (vrs, values);
        Err(SlaveError::Unsupported("fmi2GetInteger"))
    }
    /// Reads Boolean values. The default: unsupported (a slave without such variables).
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), SlaveError> {
        let _ = (vrs, values);
        Err(SlaveError::Unsupported("fmi2GetBoolean"))
    }
    /// Sets Integer (and Enumeration) values.
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), SlaveError>;
    /// Sets Boolean values.
    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), SlaveError>;
    /// Sets String values.
    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), SlaveError>;
    /// Advances from `t` by `h` \[s\] with the inputs held constant. `no_rollback` promises that
    /// the master will not restore a state from before `t`.
    fn do_step(&mut self, t: f64, h: f64, no_rollback: bool) -> Result<StepOutcome, SlaveError>;
    /// Saves the complete state into the slave's single rollback slot (overwriting it).
    fn save_state(&mut self) -> Result<(), SlaveError>;
    /// Restores the state saved last by [`save_state`](Slave::save_state).
    fn restore_state(&mut self) -> Result<(), SlaveError>;
    /// The complete current state as bytes, for a checkpoint (`fmi2GetFMUstate` into the
    /// rollback slot, overwriting it, then `fmi2SerializeFMUstate`). The default: unsupported.
    fn serialize_state(&mut self) -> Result<Vec<u8>, SlaveError> {
        Err(SlaveError::Unsupported("fmi2SerializeFMUstate"))
    }
    /// Continues from bytes of [`serialize_state`](Slave::serialize_state)
    /// (`fmi2DeSerializeFMUstate` into the rollback slot, then `fmi2SetFMUstate`). The
    /// default: unsupported.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), SlaveError> {
        let _ = bytes;
        Err(SlaveError::Unsupported("fmi2DeSerializeFMUstate"))
    }
    /// Ends the simulation.
    fn terminate(&mut self) -> Result<(), SlaveError>;
}
