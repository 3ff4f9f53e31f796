//! One FMU instance: the FMI 2.0 co-simulation state machine around a model.
//!
//! Every method here is safe Rust; [`crate::ffi`] converts the C arguments and calls them.
//! Each method checks that the call is allowed in the current state (the table of FMI 2.0
//! section 4.2.4), logs a precise message and returns the status. Following the standard, a
//! call that returns `fmi2Error` leaves the instance in the *error* state, from which only
//! `fmi2GetXXX`, `fmi2SetFMUstate`, `fmi2Reset` and `fmi2FreeInstance` lead on; `fmi2Discard`
//! from `fmi2DoStep` leaves it in *step failed*.

use serde::{Deserialize, Serialize};

use crate::description::model_description;
use crate::log::{LogCategory, Logger};
use crate::model::{FmuModel, ModelError, Resources, StepResult};
use crate::types::fmi2Status;
use crate::variable::{Causality, SetPhase, Variable, VariableType};

/// States of the FMI 2.0 co-simulation state machine (no asynchronous steps, so no
/// *step in progress* or *step canceled*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MachineState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// After `fmi2EnterInitializationMode`.
    InitializationMode,
    /// At a communication point.
    StepComplete,
    /// After `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// After a call returned `fmi2Error`.
    Error,
    /// After a call returned `fmi2Fatal`.
    Fatal,
}

impl MachineState {
    fn bit(self) -> u8 {
        match self {
            Self::Instantiated => 1,
            Self::InitializationMode => 2,
            Self::StepComplete => 4,
            Self::StepFailed => 8,
            Self::Terminated => 16,
            Self::Error => 32,
            Self::Fatal => 64,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::Instantiated => "instantiated",
            Self::InitializationMode => "initialization mode",
            Self::StepComplete => "step complete",
            Self::StepFailed => "step failed",
            Self::Terminated => "terminated",
            Self::Error => "error",
            Self::Fatal => "fatal",
        }
    }
}

const I: u8 = 1;
const IM: u8 = 2;
const SC: u8 = 4;
const SF: u8 = 8;
const T: u8 = 16;
const E: u8 = 32;

/// The states in which each FMI function may be called (FMI 2.0 section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2Get{Real,Integer,Boolean,String}`.
    Get(&'static str),
    /// `fmi2Set{Real,Integer,Boolean,String}`.
    Set(&'static str),
    /// The FMU-state functions.
    State(&'static str),
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2Get*Status`.
    Status(&'static str),
}

impl Call {
    /// The FMI function name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SetDebugLogging => "fmi2SetDebugLogging",
            Self::SetupExperiment => "fmi2SetupExperiment",
            Self::EnterInitializationMode => "fmi2EnterInitializationMode",
            Self::ExitInitializationMode => "fmi2ExitInitializationMode",
            Self::Terminate => "fmi2Terminate",
            Self::Reset => "fmi2Reset",
            Self::DoStep => "fmi2DoStep",
            Self::Get(n) | Self::Set(n) | Self::State(n) | Self::Status(n) => n,
        }
    }

    fn allowed(self) -> u8 {
        match self {
            Self::SetDebugLogging | Self::Reset | Self::State(_) => I | IM | SC | SF | T | E,
            Self::SetupExperiment | Self::EnterInitializationMode => I,
            Self::ExitInitializationMode => IM,
            Self::Terminate => SC | SF,
            Self::Get(_) => IM | SC | SF | T | E,
            Self::Set(_) => I | IM | SC,
            Self::DoStep => SC,
            Self::Status(_) => SC | SF | T,
        }
    }
}

/// The first bytes of a serialized FMU state (format version 1).
pub const STATE_MAGIC: &[u8; 8] = b"MCFMUST1";

/// FNV-1a over the bytes, then the length mixed in: the checksum of a serialized state. A
/// change of any single byte always changes it (each step of FNV-1a is a bijection of the
/// running value); other corruptions are missed with probability about 2^-64.
pub fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h = (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
    }
    h ^= bytes.len() as u64;
    h = (h ^ (h >> 33)).wrapping_mul(0xff51_afd7_ed55_8ccd);
    h ^ (h >> 33)
}

/// Everything that an FMU state saves: the model and the instance's own bookkeeping.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "M: FmuModel")]
pub struct Snapshot<M: FmuModel> {
    model: M,
    state: MachineState,
    time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminated: bool,
}

impl<M: FmuModel> Snapshot<M> {
    /// What a state read from bytes must satisfy besides its checksum (a state written by
    /// this build always does): not the fatal state, finite times.
    fn check(&self) -> Result<(), String> {
        if self.state == MachineState::Fatal {
            return Err("it is in the fatal state".to_owned());
        }
        if !(self.time.is_finite() && self.last_successful_time.is_finite()) {
            return Err(format!(
                "time {} s, last successful time {} s: not finite",
                self.time, self.last_successful_time
            ));
        }
        if let Some(stop) = self.stop_time
            && !stop.is_finite()
        {
            return Err(format!("stop time {stop} s is not finite"));
        }
        Ok(())
    }
}

/// An FMU instance.
#[derive(Debug)]
pub struct Instance<M: FmuModel> {
    config: M::Config,
    variables: Vec<Variable>,
    guid: String,
    /// The environment's logger.
    pub logger: Logger,
    state: MachineState,
    model: M,
    time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    terminated: bool,
}

/// Why an instance could not be created.
#[derive(Debug, Clone, PartialEq)]
pub enum InstantiateError {
    /// The configuration could not be read.
    Model(ModelError),
    /// The configuration gives an invalid variable table.
    Table(String),
    /// The GUID passed by the environment is not this FMU's.
    GuidMismatch {
        /// GUID given by the environment.
        given: String,
        /// GUID of this FMU for its resources.
        expected: String,
    },
}

impl std::fmt::Display for InstantiateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Model(e) => write!(f, "{e}"),
            Self::Table(e) => write!(f, "invalid variable table: {e}"),
            Self::GuidMismatch { given, expected } => write!(
                f,
                "GUID {given} does not match this FMU's GUID {expected} for its resources; the \
                 modelDescription.xml and the binary or resources come from different builds"
            ),
        }
    }
}

impl<M: FmuModel> Instance<M> {
    /// Instantiates the model from its resources, checking the GUID.
    pub fn new(
        resources: &Resources,
        guid: &str,
        logger: Logger,
    ) -> Result<Self, InstantiateError> {
        let config = M::load_config(resources).map_err(InstantiateError::Model)?;
        let description = model_description::<M>(&config).map_err(InstantiateError::Table)?;
        if description.guid != guid {
            return Err(InstantiateError::GuidMismatch {
                given: guid.to_owned(),
                expected: description.guid,
            });
        }
        let model = M::instantiate(&config, &logger).map_err(InstantiateError::Model)?;
        Ok(Self {
            variables: M::variables(&config),
            config,
            guid: description.guid,
            logger,
            state: MachineState::Instantiated,
            model,
            time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            terminated: false,
        })
    }

    /// The current state.
    pub fn state(&self) -> MachineState {
        self.state
    }

    /// The model (read-only).
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The GUID of this instance's model description.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// Logs an error and enters the error state.
    pub fn fail(&mut self, call: &str, message: &str) -> fmi2Status {
        self.logger.log(
            fmi2Status::fmi2Error,
            LogCategory::Error,
            &format!("{call}: {message}"),
        );
        self.state = MachineState::Error;
        fmi2Status::fmi2Error
    }

    /// Logs a fatal error (a panic) and enters the fatal state.
    pub fn fatal(&mut self, call: &str, message: &str) -> fmi2Status {
        self.logger.log(
            fmi2Status::fmi2Fatal,
            LogCategory::Fatal,
            &format!("{call}: {message}"),
        );
        self.state = MachineState::Fatal;
        fmi2Status::fmi2Fatal
    }

    /// Checks that `call` is allowed now; logs and enters the error state otherwise.
    pub fn guard(&mut self, call: Call) -> Result<(), fmi2Status> {
        if self.state == MachineState::Fatal {
            self.logger.log(
                fmi2Status::fmi2Fatal,
                LogCategory::Fatal,
                &format!("{}: the instance is in the fatal state", call.name()),
            );
            return Err(fmi2Status::fmi2Fatal);
        }
        if call.allowed() & self.state.bit() == 0 {
            let state = self.state.name();
            return Err(self.fail(
                call.name(),
                &format!("illegal call sequence: not allowed in state '{state}'"),
            ));
        }
        if self.logger.enabled(LogCategory::Calls) {
            self.logger.log(
                fmi2Status::fmi2OK,
                LogCategory::Calls,
                &format!("{} (state '{}')", call.name(), self.state.name()),
            );
        }
        Ok(())
    }

    fn report(&mut self, call: &str, error: &ModelError) -> fmi2Status {
        let status = error.status();
        let message = format!("{call}: {error}");
        match status {
            fmi2Status::fmi2Discard => {
                self.logger.log(status, LogCategory::Discard, &message);
                self.state = MachineState::StepFailed;
            }
            fmi2Status::fmi2Fatal => {
                self.logger.log(status, LogCategory::Fatal, &message);
                self.state = MachineState::Fatal;
            }
            _ => {
                self.logger.log(status, LogCategory::Error, &message);
                self.state = MachineState::Error;
            }
        }
        status
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        if let Err(s) = self.guard(Call::SetDebugLogging) {
            return s;
        }
        let unknown = self.logger.set_debug_logging(on, categories);
        if unknown.is_empty() {
            fmi2Status::fmi2OK
        } else {
            let known: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
            self.fail(
                "fmi2SetDebugLogging",
                &format!("unknown log categories {unknown:?}; this FMU declares {known:?}"),
            )
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> fmi2Status {
        if let Err(s) = self.guard(Call::SetupExperiment) {
            return s;
        }
        if !start_time.is_finite() {
            return self.fail(
                "fmi2SetupExperiment",
                &format!("startTime = {start_time} is not a finite number"),
            );
        }
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return self.fail(
                "fmi2SetupExperiment",
                &format!("stopTime = {stop} must be finite and >= startTime = {start_time}"),
            );
        }
        self.time = start_time;
        self.last_successful_time = start_time;
        self.stop_time = stop_time;
        self.model
            .setup_experiment(start_time, stop_time, tolerance);
        fmi2Status::fmi2OK
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.guard(Call::EnterInitializationMode) {
            return s;
        }
        self.state = MachineState::InitializationMode;
        fmi2Status::fmi2OK
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.guard(Call::ExitInitializationMode) {
            return s;
        }
        match self.model.exit_initialization(&self.logger) {
            Ok(()) => {
                self.state = MachineState::StepComplete;
                self.check_outputs("fmi2ExitInitializationMode")
            }
            Err(e) => self.report("fmi2ExitInitializationMode", &e),
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.guard(Call::Terminate) {
            return s;
        }
        self.state = MachineState::Terminated;
        fmi2Status::fmi2OK
    }

    /// `fmi2Reset`: back to the state right after instantiation.
    pub fn reset(&mut self) -> fmi2Status {
        if let Err(s) = self.guard(Call::Reset) {
            return s;
        }
        match M::instantiate(&self.config, &self.logger) {
            Ok(model) => {
                self.model = model;
                self.state = MachineState::Instantiated;
                self.time = 0.0;
                self.stop_time = None;
                self.last_successful_time = 0.0;
                self.terminated = false;
                fmi2Status::fmi2OK
            }
            Err(e) => self.report("fmi2Reset", &e),
        }
    }

    fn lookup(
        &mut self,
        call: &'static str,
        vr: u32,
        type_name: &str,
    ) -> Result<usize, fmi2Status> {
        let n = self.variables.len();
        match self.variables.get(vr as usize) {
            Some(v) if v.kind.name() == type_name => Ok(vr as usize),
            Some(v) => {
                let message = format!(
                    "value reference {vr} is '{}', a {} variable, not {type_name}",
                    v.name,
                    v.kind.name()
                );
                Err(self.fail(call, &message))
            }
            None => Err(self.fail(
                call,
                &format!(
                    "unknown value reference {vr}: this FMU has value references 0 to {}",
                    n.saturating_sub(1)
                ),
            )),
        }
    }

    fn set_phase(&self) -> SetPhase {
        match self.state {
            MachineState::Instantiated => SetPhase::Instantiated,
            MachineState::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        }
    }

    fn check_settable(&mut self, call: &'static str, index: usize) -> Result<(), fmi2Status> {
        let phase = self.set_phase();
        let v = &self.variables[index];
        if v.settable_in(phase) {
            return Ok(());
        }
        let message = format!(
            "variable '{}' (causality {:?}, variability {:?}) cannot be set in state '{}'",
            v.name,
            v.causality,
            v.variability,
            self.state.name()
        );
        Err(self.fail(call, &message))
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> fmi2Status {
        const CALL: &str = "fmi2GetReal";
        if let Err(s) = self.guard(Call::Get(CALL)) {
            return s;
        }
        if let Err(e) = self.model.prepare_outputs() {
            return self.report(CALL, &e);
        }
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(s) = self.lookup(CALL, *vr, "Real") {
                return s;
            }
            *value = self.model.get_real(*vr);
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2SetReal`: checks phase, NaN and range before handing the value to the model.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        const CALL: &str = "fmi2SetReal";
        if let Err(s) = self.guard(Call::Set(CALL)) {
            return s;
        }
        for (vr, value) in vrs.iter().zip(values) {
            let index = match self.lookup(CALL, *vr, "Real") {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, index) {
                return s;
            }
            let v = &self.variables[index];
            if let VariableType::Real {
                min,
                max,
                allow_non_finite,
                ..
            } = v.kind
            {
                let bad = if !value.is_finite() && !allow_non_finite {
                    Some("a finite number".to_owned())
                } else if min.is_some_and(|m| *value < m) || max.is_some_and(|m| *value > m) {
                    Some(format!(
                        "a value in [{}, {}]",
                        min.map_or("-inf".into(), |m| format!("{m:e}")),
                        max.map_or("inf".into(), |m| format!("{m:e}"))
                    ))
                } else {
                    None
                };
                if let Some(expected) = bad {
                    let message = format!(
                        "variable '{}' (value reference {vr}): {value} is invalid, expected {expected}",
                        v.name
                    );
                    return self.fail(CALL, &message);
                }
            }
            if let Err(e) = self.model.set_real(*vr, *value) {
                return self.report(CALL, &e);
            }
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> fmi2Status {
        const CALL: &str = "fmi2GetInteger";
        if let Err(s) = self.guard(Call::Get(CALL)) {
            return s;
        }
        if let Err(e) = self.model.prepare_outputs() {
            return self.report(CALL, &e);
        }
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(s) = self.lookup(CALL, *vr, "Integer") {
                return s;
            }
            *value = self.model.get_integer(*vr);
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        const CALL: &str = "fmi2SetInteger";
        if let Err(s) = self.guard(Call::Set(CALL)) {
            return s;
        }
        for (vr, value) in vrs.iter().zip(values) {
            let index = match self.lookup(CALL, *vr, "Integer") {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, index) {
                return s;
            }
            if let VariableType::Integer { min, max } = self.variables[index].kind
                && (min.is_some_and(|m| *value < m) || max.is_some_and(|m| *value > m))
            {
                let message = format!(
                    "variable '{}': {value} is outside [{min:?}, {max:?}]",
                    self.variables[index].name
                );
                return self.fail(CALL, &message);
            }
            if let Err(e) = self.model.set_integer(*vr, *value) {
                return self.report(CALL, &e);
            }
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> fmi2Status {
        const CALL: &str = "fmi2GetBoolean";
        if let Err(s) = self.guard(Call::Get(CALL)) {
            return s;
        }
        if let Err(e) = self.model.prepare_outputs() {
            return self.report(CALL, &e);
        }
        for (vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(s) = self.lookup(CALL, *vr, "Boolean") {
                return s;
            }
            *value = self.model.get_boolean(*vr);
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status {
        const CALL: &str = "fmi2SetBoolean";
        if let Err(s) = self.guard(Call::Set(CALL)) {
            return s;
        }
        for (vr, value) in vrs.iter().zip(values) {
            let index = match self.lookup(CALL, *vr, "Boolean") {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, index) {
                return s;
            }
            if let Err(e) = self.model.set_boolean(*vr, *value) {
                return self.report(CALL, &e);
            }
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2GetString`: the strings are returned to the caller, who keeps them until the
    /// next call (see [`crate::ffi`]).
    pub fn get_string(&mut self, vrs: &[u32], values: &mut Vec<String>) -> fmi2Status {
        const CALL: &str = "fmi2GetString";
        if let Err(s) = self.guard(Call::Get(CALL)) {
            return s;
        }
        if let Err(e) = self.model.prepare_outputs() {
            return self.report(CALL, &e);
        }
        values.clear();
        for vr in vrs {
            if let Err(s) = self.lookup(CALL, *vr, "String") {
                return s;
            }
            values.push(self.model.get_string(*vr));
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> fmi2Status {
        const CALL: &str = "fmi2SetString";
        if let Err(s) = self.guard(Call::Set(CALL)) {
            return s;
        }
        for (vr, value) in vrs.iter().zip(values) {
            let index = match self.lookup(CALL, *vr, "String") {
                Ok(i) => i,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(CALL, index) {
                return s;
            }
            if let Err(e) = self.model.set_string(*vr, value) {
                return self.report(CALL, &e);
            }
        }
        fmi2Status::fmi2OK
    }

    /// Checks every real output for NaN or infinity: a blown-up model stops with the time and
    /// the variable named.
    fn check_outputs(&mut self, call: &'static str) -> fmi2Status {
        if let Err(e) = self.model.prepare_outputs() {
            return self.report(call, &e);
        }
        let bad = self.variables.iter().enumerate().find(|(vr, v)| {
            v.causality == Causality::Output
                && matches!(v.kind, VariableType::Real { .. })
                && !self.model.get_real(*vr as u32).is_finite()
        });
        if let Some((vr, v)) = bad {
            let message = format!(
                "output '{}' is {} at t = {:e} s: the model blew up",
                v.name,
                self.model.get_real(vr as u32),
                self.time
            );
            return self.fail(call, &message);
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        const CALL: &str = "fmi2DoStep";
        if let Err(s) = self.guard(Call::DoStep) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(
                CALL,
                &format!("communicationStepSize = {h} must be a positive finite number"),
            );
        }
        let tolerance = 1e-9 * self.time.abs().max(h).max(f64::MIN_POSITIVE);
        if !t.is_finite() || (t - self.time).abs() > tolerance {
            let message = format!(
                "currentCommunicationPoint = {t:e} s does not match the FMU time {:e} s",
                self.time
            );
            return self.fail(CALL, &message);
        }
        if !(t + h).is_finite() {
            return self.fail(
                CALL,
                &format!("the step from {t:e} s by {h:e} s ends at an infinite time"),
            );
        }
        if let Some(stop) = self.stop_time
            && t + h > stop + tolerance
        {
            return self.fail(
                CALL,
                &format!("the step to {:e} s passes the stopTime {stop:e} s", t + h),
            );
        }
        match self.model.do_step(self.time, h, &self.logger) {
            Ok(StepResult::Completed) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                self.check_outputs(CALL)
            }
            Ok(StepResult::Terminate { reason }) => {
                self.terminated = true;
                self.state = MachineState::StepFailed;
                self.logger.log(
                    fmi2Status::fmi2Discard,
                    LogCategory::Discard,
                    &format!("{CALL}: the model requests termination at t = {t:e} s: {reason}"),
                );
                fmi2Status::fmi2Discard
            }
            Err(e) => {
                self.last_successful_time = self.time;
                self.report(CALL, &e)
            }
        }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Result<f64, fmi2Status> {
        self.guard(Call::Status("fmi2GetRealStatus"))?;
        Ok(self.last_successful_time)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&mut self) -> Result<bool, fmi2Status> {
        self.guard(Call::Status("fmi2GetBooleanStatus"))?;
        Ok(self.terminated)
    }

    /// `fmi2GetFMUstate`: a copy of everything that determines the future of the instance.
    pub fn snapshot(&mut self) -> Result<Snapshot<M>, fmi2Status> {
        self.guard(Call::State("fmi2GetFMUstate"))?;
        Ok(Snapshot {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> fmi2Status {
        if let Err(s) = self.guard(Call::State("fmi2SetFMUstate")) {
            return s;
        }
        self.model.clone_from(&snapshot.model);
        self.state = snapshot.state;
        self.time = snapshot.time;
        self.stop_time = snapshot.stop_time;
        self.last_successful_time = snapshot.last_successful_time;
        self.terminated = snapshot.terminated;
        fmi2Status::fmi2OK
    }

    /// `fmi2SerializeFMUstate`: [`STATE_MAGIC`], the GUID and the snapshot in postcard
    /// format, and a 64-bit checksum of the whole ([`checksum`]), so that a corrupted state
    /// (a flipped bit, a truncated or extended file) is refused rather than restored.
    pub fn serialize(&mut self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, fmi2Status> {
        const CALL: &str = "fmi2SerializeFMUstate";
        self.guard(Call::State(CALL))?;
        let bytes = STATE_MAGIC.to_vec();
        match postcard::to_extend(&(&self.guid, snapshot), bytes) {
            Ok(mut bytes) => {
                let sum = checksum(&bytes);
                bytes.extend_from_slice(&sum.to_le_bytes());
                Ok(bytes)
            }
            Err(e) => Err(self.fail(CALL, &format!("cannot serialize the state: {e}"))),
        }
    }

    /// `fmi2DeSerializeFMUstate`: refuses bytes that are not a state of this build, or
    /// whose checksum, GUID or content is wrong.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot<M>, fmi2Status> {
        const CALL: &str = "fmi2DeSerializeFMUstate";
        self.guard(Call::State(CALL))?;
        let n = bytes.len();
        if n < STATE_MAGIC.len() + 8 || !bytes.starts_with(STATE_MAGIC) {
            return Err(self.fail(
                CALL,
                &format!(
                    "{n} bytes are not a serialized state of a metachron FMU (they do not \
                     start with {:?})",
                    String::from_utf8_lossy(STATE_MAGIC)
                ),
            ));
        }
        let (body, sum) = bytes.split_at(n - 8);
        let stored = u64::from_le_bytes(sum.try_into().unwrap_or_default());
        if checksum(body) != stored {
            return Err(self.fail(
                CALL,
                &format!(
                    "the serialized state ({n} bytes) is corrupted: its checksum does not match \
                     (truncated, extended or altered)"
                ),
            ));
        }
        let payload = &body[STATE_MAGIC.len()..];
        match postcard::take_from_bytes::<(String, Snapshot<M>)>(payload) {
            Ok((_, rest)) if !rest.is_empty() => Err(self.fail(
                CALL,
                &format!(
                    "the serialized state has {} bytes after its end",
                    rest.len()
                ),
            )),
            Ok(((guid, snapshot), _)) if guid == self.guid => match snapshot.check() {
                Ok(()) => Ok(snapshot),
                Err(m) => Err(self.fail(CALL, &format!("the serialized state is invalid: {m}"))),
            },
            Ok(((guid, _), _)) => Err(self.fail(
                CALL,
                &format!(
                    "the state was serialized by an FMU with GUID {guid}, not {}",
                    self.guid
                ),
            )),
            Err(e) => Err(self.fail(
                CALL,
                &format!(
                    "{} bytes are not a serialized state of this FMU: {e}",
                    bytes.len()
                ),
            )),
        }
    }
}
