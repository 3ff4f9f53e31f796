//! Loading FMI 2.0 co-simulation FMUs through `fmi-rs`.
//!
//! [`FmuArchive::open`] extracts the archive itself, entry by entry, because an entry whose
//! name escapes the extraction folder (`../x`, `/etc/x`) must be refused, not silently
//! skipped. It then parses and validates `modelDescription.xml` (validation problems become
//! [`FmuArchive::warnings`] unless they make the FMU unusable) and checks that the platform
//! binary named by the co-simulation `modelIdentifier` is there.
//! [`FmuArchive::instantiate`] binds the binary with `fmi_rs::fmi2::FMU2<CS>` and returns an
//! [`FmuSlave`], the [`Slave`] the coupling algorithms drive.
//!
//! No `unsafe` is needed here: `fmi-rs` exposes the FMU state as an opaque pointer handed back
//! to the same instance; [`FmuSlave`] keeps it private, passes it only to the instance that
//! created it, and frees it before the instance is freed.

use std::collections::VecDeque;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::{Arc, Mutex};

use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2FMUstate, fmi2False, fmi2Status, fmi2StatusKind, fmi2True};
use fmi_rs::fmi2::{CS, FMU2, PLATFORM};
use fmi_rs::model_description::fmi2 as md;

use crate::slave::{
    Causality, Slave, SlaveDescription, SlaveError, StepOutcome, VariableInfo, VariableType,
};

/// Why an FMU cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file cannot be read.
    #[error("{}: cannot read the FMU: {source}", path.display())]
    Io {
        /// The FMU file.
        path: PathBuf,
        /// The cause.
        source: io::Error,
    },
    /// The file is not a readable ZIP archive.
    #[error("{}: not a valid FMU (ZIP archive): {message}", path.display())]
    Zip {
        /// The FMU file.
        path: PathBuf,
        /// The ZIP reader's message.
        message: String,
    },
    /// A ZIP entry would be written outside the extraction folder.
    #[error(
        "{}: ZIP entry `{entry}` escapes the extraction folder (absolute path or `..`); refusing to extract this FMU",
        path.display()
    )]
    EntryEscapes {
        /// The FMU file.
        path: PathBuf,
        /// The entry name, lossily decoded.
        entry: String,
    },
    /// `modelDescription.xml` is missing or cannot be parsed.
    #[error("{}: modelDescription.xml: {message}", path.display())]
    ModelDescription {
        /// The FMU file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// The FMU has no `<CoSimulation>` element.
    #[error("{}: the FMU does not support co-simulation (no <CoSimulation> element in modelDescription.xml)", path.display())]
    NotCoSimulation {
        /// The FMU file.
        path: PathBuf,
    },
    /// The platform binary named by the `modelIdentifier` is missing.
    #[error(
        "{}: missing binary `{expected}` for modelIdentifier `{model_identifier}`; binaries/{platform}/ holds {}",
        path.display(),
        if found.is_empty() { "nothing".to_owned() } else { found.join(", ") }
    )]
    MissingBinary {
        /// The FMU file.
        path: PathBuf,
        /// The modelIdentifier of `<CoSimulation>`.
        model_identifier: String,
        /// The expected entry, e.g. `binaries/linux64/Oscillator.so`.
        expected: String,
        /// The platform folder name.
        platform: &'static str,
        /// The files found in the platform folder.
        found: Vec<String>,
    },
    /// The binary rejected the GUID of `modelDescription.xml`.
    #[error(
        "{}: GUID mismatch: the binary rejected guid `{guid}` of modelDescription.xml (instance `{instance}`): {}",
        path.display(), messages.join(" | ")
    )]
    GuidMismatch {
        /// The FMU file.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// The GUID of the model description.
        guid: String,
        /// What the FMU logged.
        messages: Vec<String>,
    },
    /// The binary could not be loaded or instantiated.
    #[error("{}: cannot instantiate `{instance}`: {message}", path.display())]
    Instantiate {
        /// The FMU file.
        path: PathBuf,
        /// The instance name.
        instance: String,
        /// The cause, with what the FMU logged.
        message: String,
    },
}

/// An extracted FMU with its parsed model description.
#[derive(Debug)]
pub struct FmuArchive {
    path: PathBuf,
    dir: tempfile::TempDir,
    model_identifier: String,
    guid: String,
    description: SlaveDescription,
    can_serialize_state: bool,
    warnings: Vec<String>,
}

impl FmuArchive {
    /// Extracts and checks the FMU at `path`.
    pub fn open(path: &Path) -> Result<Self, LoadError> {
        let dir = tempfile::Builder::new()
            .prefix("metachron-fmu-")
            .tempdir()
            .map_err(|source| LoadError::Io {
                path: path.to_owned(),
                source,
            })?;
        extract(path, dir.path())?;

        let md_path = dir.path().join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(LoadError::ModelDescription {
                path: path.to_owned(),
                message: "no modelDescription.xml at the root of the archive".to_owned(),
            });
        }
        let model =
            md::ModelDescription::from_path(&md_path).map_err(|e| LoadError::ModelDescription {
                path: path.to_owned(),
                message: e.to_string(),
            })?;
        let warnings = {
            // `validate` checks structured names with fmi-rs's flex/bison parser, which keeps
            // its state in C globals: concurrent calls corrupt memory. One at a time.
            static VALIDATION: Mutex<()> = Mutex::new(());
            let _one_at_a_time = VALIDATION.lock().unwrap_or_else(|e| e.into_inner());
            model
                .validate()
                .into_iter()
                .map(|problem| problem.message)
                .collect()
        };
        let Some(cs) = &model.coSimulation else {
            return Err(LoadError::NotCoSimulation {
                path: path.to_owned(),
            });
        };
        let model_identifier = cs.modelIdentifier.clone();
        let binary = format!(
            "binaries/{PLATFORM}/{model_identifier}{}",
            fmi_rs::SHARED_LIBRARY_EXTENSION
        );
        let binary_ok = !model_identifier.is_empty()
            && !model_identifier.contains(['/', '\\'])
            && model_identifier != ".."
            && dir.path().join(&binary).is_file();
        if !binary_ok {
            let mut found: Vec<String> = fs::read_dir(dir.path().join("binaries").join(PLATFORM))
                .map(|entries| {
                    entries
                        .filter_map(Result::ok)
                        .map(|e| e.file_name().to_string_lossy().into_owned())
                        .collect()
                })
                .unwrap_or_default();
            found.sort();
            return Err(LoadError::MissingBinary {
                path: path.to_owned(),
                model_identifier,
                expected: binary,
                platform: PLATFORM,
                found,
            });
        }
        let description = describe(&model);
        Ok(FmuArchive {
            path: path.to_owned(),
            dir,
            model_identifier,
            guid: model.guid.clone(),
            description,
            can_serialize_state: cs.canGetAndSetFMUstate && cs.canSerializeFMUstate,
            warnings,
        })
    }

    /// The FMU file this archive was extracted from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The co-simulation modelIdentifier.
    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    /// The GUID of the model description.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The variable table and capabilities.
    pub fn description(&self) -> &SlaveDescription {
        &self.description
    }

    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`: the state can go into a checkpoint.
    pub fn can_serialize_state(&self) -> bool {
        self.can_serialize_state
    }

    /// The extracted platform binary (`binaries/<platform>/<modelIdentifier>.<ext>`).
    pub fn binary_path(&self) -> PathBuf {
        self.dir.path().join(format!(
            "binaries/{PLATFORM}/{}{}",
            self.model_identifier,
            fmi_rs::SHARED_LIBRARY_EXTENSION
        ))
    }

    /// Problems `fmi-rs` found validating the model description (not fatal).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Binds the binary and instantiates it as co-simulation slave `instance`.
    /// `logging` is passed as `loggingOn`.
    pub fn instantiate(
        self: &Rc<Self>,
        instance: &str,
        logging: bool,
    ) -> Result<FmuSlave, LoadError> {
        let log = Arc::new(MessageLog::new(instance));
        let fmu = FMU2::<CS>::new(
            self.dir.path(),
            &self.model_identifier,
            instance,
            &self.guid,
            false,
            logging,
            false,
            log.clone(),
            true,
        );
        match fmu {
            Ok(fmu) => Ok(FmuSlave {
                fmu,
                state: std::ptr::null_mut(),
                log,
                description: self.description.clone(),
                can_serialize_state: self.can_serialize_state,
                booleans: Vec::new(),
                _archive: Rc::clone(self),
            }),
            Err(error) => {
                let messages = log.drain();
                if messages
                    .iter()
                    .any(|m| m.to_ascii_lowercase().contains("guid"))
                {
                    Err(LoadError::GuidMismatch {
                        path: self.path.clone(),
                        instance: instance.to_owned(),
                        guid: self.guid.clone(),
                        messages,
                    })
                } else {
                    let cause = error_chain(&error);
                    let mut message = format!("fmi2Instantiate failed ({cause})");
                    if cause.contains("undefined symbol: _Py")
                        || cause.contains("undefined symbol: Py")
                    {
                        message.push_str(
                            "; the binary expects the Python C API in the host process (an FMU \
                             packaged by pythonfmu): run metachron with \
                             LD_PRELOAD=/path/to/libpython3.X.so of the Python that built it",
                        );
                    }
                    if !messages.is_empty() {
                        message.push_str("; the FMU logged: ");
                        message.push_str(&messages.join(" | "));
                    }
                    Err(LoadError::Instantiate {
                        path: self.path.clone(),
                        instance: instance.to_owned(),
                        message,
                    })
                }
            }
        }
    }
}

/// An error with all its causes (fmi-rs reports a failed `dlopen` as the outer error and the
/// loader's own message, e.g. an undefined symbol, as its source).
fn error_chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        text.push_str(": ");
        text.push_str(&cause.to_string());
        source = cause.source();
    }
    text
}

/// Extracts `fmu` into `dir`, refusing entries that escape it.
fn extract(fmu: &Path, dir: &Path) -> Result<(), LoadError> {
    let io_err = |source| LoadError::Io {
        path: fmu.to_owned(),
        source,
    };
    let zip_err = |e: zip::result::ZipError| LoadError::Zip {
        path: fmu.to_owned(),
        message: e.to_string(),
    };
    let file = fs::File::open(fmu).map_err(io_err)?;
    let mut archive = zip::ZipArchive::new(file).map_err(zip_err)?;
    for index in 0..archive.len() {
        let mut entry = archive.by_index(index).map_err(zip_err)?;
        let name = String::from_utf8_lossy(entry.name_raw()).into_owned();
        let Some(relative) = enclosed(&name) else {
            return Err(LoadError::EntryEscapes {
                path: fmu.to_owned(),
                entry: name,
            });
        };
        let target = dir.join(relative);
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io_err)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(io_err)?;
        }
        let mut out = fs::File::create(&target).map_err(io_err)?;
        io::copy(&mut entry, &mut out).map_err(io_err)?;
    }
    Ok(())
}

/// The relative path of a ZIP entry, or `None` when it would leave the extraction folder:
/// absolute (`/x`, `\\x`, `C:x`), with a NUL, or with more `..` than folders before them.
fn enclosed(name: &str) -> Option<PathBuf> {
    let bytes = name.as_bytes();
    if name.contains('\0')
        || bytes.first().is_some_and(|b| *b == b'/' || *b == b'\\')
        || (bytes.len() >= 2 && bytes[1] == b':')
    {
        return None;
    }
    let mut parts: Vec<&str> = Vec::new();
    for part in name.split(['/', '\\']) {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            part => parts.push(part),
        }
    }
    (!parts.is_empty()).then(|| parts.iter().collect())
}

/// Converts the `fmi-rs` model description into the master's view.
fn describe(model: &md::ModelDescription) -> SlaveDescription {
    let variables: Vec<VariableInfo> = model
        .modelVariables
        .iter()
        .map(|v| VariableInfo {
            name: v.name.clone(),
            value_reference: v.valueReference,
            causality: match v.causality {
                md::Causality::Parameter => Causality::Parameter,
                md::Causality::CalculatedParameter => Causality::CalculatedParameter,
                md::Causality::Input => Causality::Input,
                md::Causality::Output => Causality::Output,
                md::Causality::Local => Causality::Local,
                md::Causality::Independent => Causality::Independent,
            },
            variable_type: match v.variableType {
                md::VariableType::Real { .. } => VariableType::Real,
                md::VariableType::Integer { .. } => VariableType::Integer,
                md::VariableType::Boolean { .. } => VariableType::Boolean,
                md::VariableType::String { .. } => VariableType::String,
                md::VariableType::Enumeration { .. } => VariableType::Enumeration,
            },
            start: v.variableType.start().clone(),
            unit: model.get_unit(v).map(str::to_owned),
        })
        .collect();
    let inputs: Vec<usize> = variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| i)
        .collect();
    // ModelStructure/Outputs: 1-based indices; a missing `dependencies` attribute means
    // "depends on all knowns" (FMI 2.0, section 2.2.8), i.e. on every input.
    let feedthrough = model
        .outputs
        .iter()
        .filter_map(|unknown| {
            let output = (unknown.index as usize).checked_sub(1)?;
            let depends = match &unknown.dependencies {
                None => inputs.clone(),
                Some(deps) => deps
                    .iter()
                    .filter_map(|d| (*d as usize).checked_sub(1))
                    .filter(|d| inputs.contains(d))
                    .collect(),
            };
            Some((output, depends))
        })
        .collect();
    SlaveDescription {
        model_name: model.modelName.clone(),
        variables,
        feedthrough,
        can_get_and_set_state: model
            .coSimulation
            .as_ref()
            .is_some_and(|cs| cs.canGetAndSetFMUstate),
    }
}

/// Collects what an FMU logs: informational messages and warnings go to stderr at once; the
/// last messages are kept to explain a failing call.
#[derive(Debug)]
struct MessageLog {
    instance: String,
    recent: Mutex<VecDeque<String>>,
}

impl MessageLog {
    const KEEP: usize = 32;

    fn new(instance: &str) -> Self {
        MessageLog {
            instance: instance.to_owned(),
            recent: Mutex::new(VecDeque::new()),
        }
    }

    fn drain(&self) -> Vec<String> {
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        recent.drain(..).collect()
    }
}

impl Logger for MessageLog {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}

    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        let message = message.trim_end();
        if matches!(status, fmi2Status::Ok | fmi2Status::Warning) {
            eprintln!("[{}] {status:?} [{category}] {message}", self.instance);
        }
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        if recent.len() == Self::KEEP {
            recent.pop_front();
        }
        recent.push_back(format!("{status:?} [{category}] {message}"));
    }
}

/// An instantiated FMI 2.0 co-simulation FMU.
pub struct FmuSlave {
    fmu: Arc<FMU2<CS>>,
    /// The rollback slot: null, or a state created by `fmu` (freed in `Drop`, before `fmu`).
    state: fmi2FMUstate,
    log: Arc<MessageLog>,
    description: SlaveDescription,
    can_serialize_state: bool,
    /// `fmi2Boolean` values of the last Boolean get or set (kept for its allocation).
    booleans: Vec<i32>,
    /// Keeps the extracted binary and resources alive as long as the instance.
    _archive: Rc<FmuArchive>,
}

impl std::fmt::Debug for FmuSlave {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FmuSlave")
            .field("instance", &self.log.instance)
            .field("model", &self.description.model_name)
            .finish_non_exhaustive()
    }
}

impl FmuSlave {
    #[inline]
    fn check(&self, call: &'static str, status: fmi2Status) -> Result<(), SlaveError> {
        match status {
            fmi2Status::Ok | fmi2Status::Warning => Ok(()),
            status => Err(self.failure(call, status)),
        }
    }

    #[cold]
    fn failure(&self, call: &'static str, status: fmi2Status) -> SlaveError {
        SlaveError::Call {
            call,
            status: format!("{status:?}"),
            messages: self.log.drain(),
        }
    }
}

impl Slave for FmuSlave {
    fn description(&self) -> &SlaveDescription {
        &self.description
    }

    fn setup(&mut self, start_time: f64, stop_time: f64) -> Result<(), SlaveError> {
        let status = self.fmu.setupExperiment(None, start_time, Some(stop_time));
        self.check("fmi2SetupExperiment", status)?;
        let status = self.fmu.enterInitializationMode();
        self.check("fmi2EnterInitializationMode", status)
    }

    fn exit_initialization(&mut self) -> Result<(), SlaveError> {
        let status = self.fmu.exitInitializationMode();
        self.check("fmi2ExitInitializationMode", status)
    }

    #[inline]
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        let status = self.fmu.setReal(vrs, values);
        self.check("fmi2SetReal", status)
    }

    #[inline]
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        let status = self.fmu.getReal(vrs, values);
        self.check("fmi2GetReal", status)
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), SlaveError> {
        let status = self.fmu.getInteger(vrs, values);
        self.check("fmi2GetInteger", status)
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), SlaveError> {
        self.booleans.clear();
        self.booleans.resize(values.len(), fmi2False);
        let status = self.fmu.getBoolean(vrs, &mut self.booleans);
        self.check("fmi2GetBoolean", status)?;
        for (v, &b) in values.iter_mut().zip(&self.booleans) {
            *v = b != fmi2False;
        }
        Ok(())
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), SlaveError> {
        let status = self.fmu.setInteger(vrs, values);
        self.check("fmi2SetInteger", status)
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), SlaveError> {
        self.booleans.clear();
        self.booleans
            .extend(values.iter().map(|&b| if b { fmi2True } else { fmi2False }));
        let status = self.fmu.setBoolean(vrs, &self.booleans);
        self.check("fmi2SetBoolean", status)
    }

    fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), SlaveError> {
        let status = self.fmu.setString(vrs, values);
        self.check("fmi2SetString", status)
    }

    #[inline]
    fn do_step(&mut self, t: f64, h: f64, no_rollback: bool) -> Result<StepOutcome, SlaveError> {
        let flag = if no_rollback { fmi2True } else { fmi2False };
        match self.fmu.doStep(t, h, flag) {
            fmi2Status::Ok | fmi2Status::Warning => Ok(StepOutcome::Complete),
            fmi2Status::Discard => {
                // Say why at once: the master may halve the step and succeed, or stop with an
                // error that names only the step.
                for message in self.log.drain() {
                    eprintln!(
                        "[{}] step of {h} s at t = {t} s discarded: {message}",
                        self.log.instance
                    );
                }
                let mut last = f64::NAN;
                let status = self
                    .fmu
                    .getRealStatus(&fmi2StatusKind::LastSuccessfulTime, &mut last);
                let last_successful_time =
                    matches!(status, fmi2Status::Ok | fmi2Status::Warning).then_some(last);
                Ok(StepOutcome::Discarded {
                    last_successful_time,
                })
            }
            status => Err(self.failure("fmi2DoStep", status)),
        }
    }

    fn save_state(&mut self) -> Result<(), SlaveError> {
        if !self.description.can_get_and_set_state {
            return Err(SlaveError::Unsupported(
                "fmi2GetFMUstate (canGetAndSetFMUstate is false)",
            ));
        }
        // With a non-null slot the FMU overwrites that state in place (FMI 2.0, 2.1.8).
        let status = self.fmu.getFMUstate(&mut self.state);
        self.check("fmi2GetFMUstate", status)
    }

    fn restore_state(&mut self) -> Result<(), SlaveError> {
        if self.state.is_null() {
            return Err(SlaveError::Unsupported(
                "fmi2SetFMUstate before any saved state",
            ));
        }
        let status = self.fmu.setFMUstate(self.state);
        self.check("fmi2SetFMUstate", status)
    }

    fn serialize_state(&mut self) -> Result<Vec<u8>, SlaveError> {
        if !self.can_serialize_state {
            return Err(SlaveError::Unsupported(
                "fmi2SerializeFMUstate (canSerializeFMUstate is false)",
            ));
        }
        let status = self.fmu.getFMUstate(&mut self.state);
        self.check("fmi2GetFMUstate", status)?;
        let mut size = 0;
        let status = self.fmu.serializedFMUstateSize(self.state, &mut size);
        self.check("fmi2SerializedFMUstateSize", status)?;
        let mut bytes = vec![0; size];
        let status = self.fmu.serializeFMUstate(self.state, &mut bytes);
        self.check("fmi2SerializeFMUstate", status)?;
        Ok(bytes)
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), SlaveError> {
        if !self.can_serialize_state {
            return Err(SlaveError::Unsupported(
                "fmi2DeSerializeFMUstate (canSerializeFMUstate is false)",
            ));
        }
        let status = self.fmu.deSerializeFMUstate(bytes, &mut self.state);
        self.check("fmi2DeSerializeFMUstate", status)?;
        let status = self.fmu.setFMUstate(self.state);
        self.check("fmi2SetFMUstate", status)
    }

    fn terminate(&mut self) -> Result<(), SlaveError> {
        let status = self.fmu.terminate();
        self.check("fmi2Terminate", status)
    }
}

impl Drop for FmuSlave {
    fn drop(&mut self) {
        if !self.state.is_null() {
            // The status is of no use while dropping; the instance is freed next.
            let _ = self.fmu.freeFMUstate(&mut self.state);
        }
    }
}
