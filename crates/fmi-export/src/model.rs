//! The safe trait a model implements to become an FMU.

use std::fmt;
use std::path::{Path, PathBuf};

use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::log::Logger;
use crate::types::fmi2Status;
use crate::variable::Variable;

/// Identity of a packaged model, written into its model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier`: the shared library's file name without extension.
    pub model_identifier: String,
    /// One-paragraph description.
    pub description: String,
    /// `DefaultExperiment`: start time \[s\].
    pub start_time: f64,
    /// `DefaultExperiment`: stop time \[s\].
    pub stop_time: f64,
    /// `DefaultExperiment`: communication step size \[s\].
    pub step_size: f64,
}

/// The FMU's `resources/` folder, as given by `fmuResourceLocation`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Resources {
    dir: Option<PathBuf>,
}

impl Resources {
    /// Resources in a directory (or none, when the FMU was instantiated without a location).
    pub fn new(dir: Option<PathBuf>) -> Self {
        Self { dir }
    }

    /// The resources directory, if one was given.
    pub fn dir(&self) -> Option<&Path> {
        self.dir.as_deref()
    }

    /// Reads and parses a TOML file of the resources folder into a configuration struct
    /// (use `#[serde(deny_unknown_fields)]` on it). A missing file is `Ok(None)`; a file that
    /// does not parse is an error naming the file and the offending key.
    pub fn read_toml<T: DeserializeOwned>(&self, file: &str) -> Result<Option<T>, ModelError> {
        let Some(dir) = &self.dir else {
            return Ok(None);
        };
        let path = dir.join(file);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => {
                return Err(ModelError::Config {
                    file: path,
                    message: e.to_string(),
                });
            }
        };
        toml::from_str(&text)
            .map(Some)
            .map_err(|e| ModelError::Config {
                file: path,
                message: e.to_string(),
            })
    }
}

impl Resources {
    /// Like [`Resources::read_toml`], but a missing file (or no resources folder) is an error
    /// that names the file the FMU's resources must contain.
    pub fn require_toml<T: DeserializeOwned>(&self, file: &str) -> Result<T, ModelError> {
        self.read_toml(file)?.ok_or_else(|| ModelError::Config {
            file: self
                .dir
                .as_ref()
                .map_or_else(|| file.into(), |d| d.join(file)),
            message: format!("missing: the FMU's resources folder must contain {file}"),
        })
    }
}

/// What a completed `do_step` reports.
#[derive(Debug, Clone, PartialEq)]
pub enum StepResult {
    /// The step reached `t + h`.
    Completed,
    /// The model reached its end (e.g. a stop condition) and wants the simulation to stop:
    /// `fmi2DoStep` returns `fmi2Discard` and `fmi2Terminated` reads true.
    Terminate {
        /// Why.
        reason: String,
    },
}

/// Errors a model reports; [`ModelError::status`] maps each to one `fmi2Status`.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The step could not be completed (e.g. the solver did not converge or stiffness limits
    /// were exceeded); the master may restore a state and retry with a smaller step.
    /// Maps to `fmi2Discard`.
    StepRejected {
        /// Time at which the problem occurred \[s\].
        time: f64,
        /// What went wrong, where.
        reason: String,
    },
    /// A resources file could not be read or parsed. Maps to `fmi2Error`.
    Config {
        /// The file.
        file: PathBuf,
        /// The parser's message (names the key and what was expected).
        message: String,
    },
    /// A value set by the environment is not acceptable. Maps to `fmi2Error`.
    InvalidValue {
        /// Variable name.
        variable: String,
        /// The value, as text.
        value: String,
        /// What was expected.
        expected: String,
    },
    /// The model's computation failed in a way a smaller step will not cure (NaN, blow-up).
    /// Maps to `fmi2Error`.
    Solver {
        /// Time \[s\].
        time: f64,
        /// Where and what.
        message: String,
    },
    /// The instance is unusable. Maps to `fmi2Fatal`.
    Fatal(String),
}

impl ModelError {
    /// The status this error is reported with.
    pub fn status(&self) -> fmi2Status {
        match self {
            Self::StepRejected { .. } => fmi2Status::fmi2Discard,
            Self::Config { .. } | Self::InvalidValue { .. } | Self::Solver { .. } => {
                fmi2Status::fmi2Error
            }
            Self::Fatal(_) => fmi2Status::fmi2Fatal,
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::StepRejected { time, reason } => {
                write!(f, "step rejected at t = {time:e} s: {reason}")
            }
            Self::Config { file, message } => {
                write!(f, "configuration file {}: {message}", file.display())
            }
            Self::InvalidValue {
                variable,
                value,
                expected,
            } => write!(
                f,
                "variable '{variable}': value {value} is invalid, expected {expected}"
            ),
            Self::Solver { time, message } => {
                write!(f, "solver failed at t = {time:e} s: {message}")
            }
            Self::Fatal(message) => write!(f, "fatal: {message}"),
        }
    }
}

impl std::error::Error for ModelError {}

/// A model that can be exported as an FMI 2.0 co-simulation FMU with [`crate::export_fmu!`].
///
/// The model value *is* its FMU state: `fmi2GetFMUstate` clones it and
/// `fmi2SerializeFMUstate` serializes it, so restoring a state and stepping again is
/// bit-identical by construction. Keep every quantity that influences future steps inside it.
///
/// Value references are positions in the table returned by [`FmuModel::variables`]. The
/// export layer checks every value reference, phase and value (range, NaN) against that table
/// before calling `get_*`/`set_*`, so implementations only map a valid reference to a field.
pub trait FmuModel: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// Packaging configuration read from the resources folder (sizes, defaults); it fixes the
    /// variable table, so the same configuration must produce the same table.
    type Config: Clone + fmt::Debug;

    /// Reads the configuration from the resources folder.
    fn load_config(resources: &Resources) -> Result<Self::Config, ModelError>;

    /// Name, identifier and default experiment for this configuration.
    fn info(config: &Self::Config) -> ModelInfo;

    /// The variable table for this configuration.
    fn variables(config: &Self::Config) -> Vec<Variable>;

    /// A new instance with every variable at its start value.
    fn instantiate(config: &Self::Config, logger: &Logger) -> Result<Self, ModelError>;

    /// Called by `fmi2SetupExperiment` with the start time \[s\], stop time and tolerance.
    fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
        tolerance: Option<f64>,
    ) {
        let _ = (start_time, stop_time, tolerance);
    }

    /// Computes calculated variables from the parameters at the end of initialization.
    fn exit_initialization(&mut self, logger: &Logger) -> Result<(), ModelError>;

    /// Advances the model from `time` to `time + step` \[s\] with the inputs as set.
    fn do_step(&mut self, time: f64, step: f64, logger: &Logger) -> Result<StepResult, ModelError>;

    /// Brings outputs up to date with the inputs set since the last call, before any
    /// `get_*` (models with direct feedthrough compute their outputs here, once per batch of
    /// reads, rather than in every `get_real`). The default does nothing.
    fn prepare_outputs(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Reads a real variable.
    fn get_real(&self, vr: u32) -> f64;

    /// Sets a real variable (already checked against the table).
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;

    /// Reads an integer variable (models with integer variables override this).
    fn get_integer(&self, vr: u32) -> i32 {
        let _ = vr;
        0
    }

    /// Sets an integer variable.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        let _ = (vr, value);
        Ok(())
    }

    /// Reads a boolean variable.
    fn get_boolean(&self, vr: u32) -> bool {
        let _ = vr;
        false
    }

    /// Sets a boolean variable.
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        let _ = (vr, value);
        Ok(())
    }

    /// Reads a string variable.
    fn get_string(&self, vr: u32) -> String {
        let _ = vr;
        String::new()
    }

    /// Sets a string variable.
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError> {
        let _ = (vr, value);
        Ok(())
    }
}
