//! Logging through the environment's `fmi2CallbackLogger`.

use std::ffi::CString;

use crate::types::{fmi2CallbackFunctions, fmi2Status};

/// The log categories every metachron FMU declares in its model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    /// Informational messages of the model (initialization, step statistics).
    Events,
    /// Messages logged with `fmi2Warning`: always logged.
    Warning,
    /// Messages logged with `fmi2Discard` (rejected steps, with the reason): always logged.
    Discard,
    /// Messages logged with `fmi2Error` (illegal calls, bad values): always logged.
    Error,
    /// Messages logged with `fmi2Fatal` (panics): always logged.
    Fatal,
    /// Every FMI call, with its arguments.
    Calls,
}

impl LogCategory {
    /// All categories, in model-description order.
    pub const ALL: [LogCategory; 6] = [
        Self::Events,
        Self::Warning,
        Self::Discard,
        Self::Error,
        Self::Fatal,
        Self::Calls,
    ];

    /// The category name as declared in `LogCategories`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Events => "logEvents",
            Self::Warning => "logStatusWarning",
            Self::Discard => "logStatusDiscard",
            Self::Error => "logStatusError",
            Self::Fatal => "logStatusFatal",
            Self::Calls => "logCalls",
        }
    }

    /// The description written into the model description.
    pub fn description(self) -> &'static str {
        match self {
            Self::Events => "Informational messages of the model",
            Self::Warning => "Messages with status fmi2Warning (always logged)",
            Self::Discard => "Messages with status fmi2Discard, rejected steps (always logged)",
            Self::Error => "Messages with status fmi2Error (always logged)",
            Self::Fatal => "Messages with status fmi2Fatal (always logged)",
            Self::Calls => "Every FMI function call",
        }
    }

    fn index(self) -> usize {
        Self::ALL.iter().position(|c| *c == self).unwrap_or(0)
    }
}

/// Sends messages to the environment's logger, filtered by the enabled categories.
#[derive(Debug, Clone)]
pub struct Logger {
    callbacks: Option<fmi2CallbackFunctions>,
    instance_name: CString,
    logging_on: bool,
    enabled: [bool; LogCategory::ALL.len()],
}

impl Logger {
    /// A logger that discards everything (used when describing a model, and in tests).
    pub fn silent() -> Self {
        Self {
            callbacks: None,
            instance_name: CString::default(),
            logging_on: false,
            enabled: [false; LogCategory::ALL.len()],
        }
    }

    /// A logger calling the environment's callback.
    pub(crate) fn new(
        callbacks: fmi2CallbackFunctions,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        Self {
            callbacks: Some(callbacks),
            instance_name: c_string(instance_name),
            logging_on,
            enabled: [true; LogCategory::ALL.len()],
        }
    }

    /// `fmi2SetDebugLogging`: switch debug logging, and with a non-empty list only the named
    /// categories. Returns the names that are not categories of this FMU.
    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Vec<String> {
        self.logging_on = on;
        if categories.is_empty() {
            self.enabled = [on; LogCategory::ALL.len()];
            return Vec::new();
        }
        let mut unknown = Vec::new();
        for name in categories {
            match LogCategory::ALL.iter().find(|c| c.name() == name) {
                Some(c) => self.enabled[c.index()] = on,
                None => unknown.push(name.clone()),
            }
        }
        unknown
    }

    /// Whether messages of a category would reach the environment.
    pub fn enabled(&self, category: LogCategory) -> bool {
        matches!(
            category,
            LogCategory::Warning | LogCategory::Discard | LogCategory::Error | LogCategory::Fatal
        ) || (self.logging_on && self.enabled[category.index()])
    }

    /// Logs an informational message of the model (category `logEvents`).
    pub fn info(&self, message: &str) {
        self.log(fmi2Status::fmi2OK, LogCategory::Events, message);
    }

    /// Logs a warning (category `logStatusWarning`).
    pub fn warning(&self, message: &str) {
        self.log(fmi2Status::fmi2Warning, LogCategory::Warning, message);
    }

    /// Logs a message with a status and category, if the category is enabled.
    pub fn log(&self, status: fmi2Status, category: LogCategory, message: &str) {
        if !self.enabled(category) {
            return;
        }
        let Some(callbacks) = &self.callbacks else {
            return;
        };
        let Some(logger) = callbacks.logger else {
            return;
        };
        // The message is a printf format string for C loggers: escape '%'.
        let message = c_string(&message.replace('%', "%%"));
        let category = c_string(category.name());
        // SAFETY: the environment guarantees that the logger it passed to fmi2Instantiate
        // stays valid for the instance's lifetime; all strings are NUL-terminated and live
        // until the call returns.
        unsafe {
            logger(
                callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// A C string from Rust text, with interior NUL bytes replaced.
pub(crate) fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}
