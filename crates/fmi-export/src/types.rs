//! The C types of the FMI 2.0 API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_void};

/// `fmi2Component`: the instance pointer handed to the environment.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the environment's opaque pointer, passed back to callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = u32;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (an `int`: `fmi2True` = 1, `fmi2False` = 0).
pub type fmi2Boolean = c_int;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status`, ordered from best to worst so that `max` gives the worst status.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Something is not right, but the computation can continue.
    fmi2Warning = 1,
    /// The step could not be completed (co-simulation only); the master may retry.
    fmi2Discard = 2,
    /// The call failed; the instance may be reset or freed.
    fmi2Error = 3,
    /// The instance is unusable.
    fmi2Fatal = 4,
    /// An asynchronous step is still running (never returned here).
    fmi2Pending = 5,
}

/// `fmi2Type`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi2Type {
    /// Model exchange (not supported by metachron FMUs).
    fmi2ModelExchange = 0,
    /// Co-simulation.
    fmi2CoSimulation = 1,
}

/// `fmi2StatusKind`, the argument of the `fmi2Get*Status` queries.
pub type fmi2StatusKind = c_int;
/// `fmi2DoStepStatus`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: `printf`-like, the message is a format string (C variadic).
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger; may be null, in which case nothing is logged.
    pub logger: fmi2CallbackLogger,
    /// Unused: metachron FMUs declare `canNotUseMemoryManagementFunctions`.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Unused.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Unused: steps are never asynchronous.
    pub stepFinished: fmi2StepFinished,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
