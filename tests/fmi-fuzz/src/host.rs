//! The host side: an FMU's shared library loaded with `dlopen` (libloading), its FMI 2.0
//! functions looked up by name, and a logger callback that records what the FMU logs.
//!
//! The function types return `c_int` rather than `fmi2Status`, so that a status outside the
//! enumeration is reported by the fuzzer instead of being undefined behaviour on this side.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use metachron_fmi::types::{
    fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate,
    fmi2Real, fmi2StatusKind, fmi2String, fmi2ValueReference,
};

type C = fmi2Component;
type Vr = fmi2ValueReference;
type S = c_int;

/// The FMI 2.0 common and co-simulation functions of one loaded library.
#[allow(missing_docs, clippy::type_complexity)]
#[derive(Debug)]
pub struct Api {
    /// The library file.
    pub path: PathBuf,
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> S,
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        c_int,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> C,
    pub free_instance: unsafe extern "C" fn(C),
    pub setup_experiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> S,
    pub enter_initialization_mode: unsafe extern "C" fn(C) -> S,
    pub exit_initialization_mode: unsafe extern "C" fn(C) -> S,
    pub terminate: unsafe extern "C" fn(C) -> S,
    pub reset: unsafe extern "C" fn(C) -> S,
    pub get_real: unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2Real) -> S,
    pub get_integer: unsafe extern "C" fn(C, *const Vr, usize, *mut c_int) -> S,
    pub get_boolean: unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2Boolean) -> S,
    pub get_string: unsafe extern "C" fn(C, *const Vr, usize, *mut fmi2String) -> S,
    pub set_real: unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Real) -> S,
    pub set_integer: unsafe extern "C" fn(C, *const Vr, usize, *const c_int) -> S,
    pub set_boolean: unsafe extern "C" fn(C, *const Vr, usize, *const fmi2Boolean) -> S,
    pub set_string: unsafe extern "C" fn(C, *const Vr, usize, *const fmi2String) -> S,
    pub get_fmu_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> S,
    pub set_fmu_state: unsafe extern "C" fn(C, fmi2FMUstate) -> S,
    pub free_fmu_state: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> S,
    pub serialized_fmu_state_size: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> S,
    pub serialize_fmu_state: unsafe extern "C" fn(C, fmi2FMUstate, *mut c_char, usize) -> S,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(C, *const c_char, usize, *mut fmi2FMUstate) -> S,
    pub get_directional_derivative:
        unsafe extern "C" fn(C, *const Vr, usize, *const Vr, usize, *const f64, *mut f64) -> S,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *const f64) -> S,
    pub get_real_output_derivatives:
        unsafe extern "C" fn(C, *const Vr, usize, *const c_int, *mut f64) -> S,
    pub do_step: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> S,
    pub cancel_step: unsafe extern "C" fn(C) -> S,
    pub get_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut c_int) -> S,
    pub get_real_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> S,
    pub get_integer_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut c_int) -> S,
    pub get_boolean_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> S,
    pub get_string_status: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> S,
}

/// Where the shared libraries are: `METACHRON_FMI_FUZZ_LIBDIR`, else the `deps/` folder of
/// the running binary's profile (cargo puts the `cdylib`s of this crate's dependencies there,
/// built with it; `target/<profile>/` itself may hold older copies).
pub fn library_path(crate_name: &str) -> Result<PathBuf, String> {
    let file = format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        crate_name.replace('-', "_"),
        std::env::consts::DLL_SUFFIX
    );
    let mut dirs = Vec::new();
    if let Some(dir) = std::env::var_os("METACHRON_FMI_FUZZ_LIBDIR") {
        dirs.push(PathBuf::from(dir));
    }
    if let Ok(exe) = std::env::current_exe()
        && let Some(dir) = exe.parent()
    {
        if dir.ends_with("deps") {
            dirs.push(dir.to_path_buf());
        } else {
            dirs.push(dir.join("deps"));
        }
    }
    dirs.iter()
        .map(|d| d.join(&file))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            format!(
                "{file} not found in {dirs:?}: build it first (cargo build --release -p \
                 metachron-fmi-fuzz builds every FMU library the fuzzer loads)"
            )
        })
}

/// Loads a library once per process and keeps it loaded (an FMU library with worker threads
/// must not be unloaded while they run).
pub fn load(path: &Path) -> Result<&'static Api, String> {
    static LOADED: OnceLock<Mutex<Vec<&'static Api>>> = OnceLock::new();
    let mut loaded = LOADED
        .get_or_init(|| Mutex::new(Vec::new()))
        .lock()
        .map_err(|e| e.to_string())?;
    if let Some(api) = loaded.iter().find(|a| a.path == path) {
        return Ok(api);
    }
    // SAFETY: loading an FMU library runs its initialisers, which the FMI standard expects
    // a host to do; the library stays loaded for the rest of the process.
    let library = unsafe { libloading::Library::new(path) }
        .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: the symbol has the FMI 2.0 signature of the field it is stored in.
            *unsafe { library.get(concat!($name, "\0").as_bytes()) }
                .map_err(|e| format!("{}: missing {}: {e}", path.display(), $name))?
        };
    }
    let api = Api {
        path: path.to_path_buf(),
        get_types_platform: sym!("fmi2GetTypesPlatform"),
        get_version: sym!("fmi2GetVersion"),
        set_debug_logging: sym!("fmi2SetDebugLogging"),
        instantiate: sym!("fmi2Instantiate"),
        free_instance: sym!("fmi2FreeInstance"),
        setup_experiment: sym!("fmi2SetupExperiment"),
        enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
        exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
        terminate: sym!("fmi2Terminate"),
        reset: sym!("fmi2Reset"),
        get_real: sym!("fmi2GetReal"),
        get_integer: sym!("fmi2GetInteger"),
        get_boolean: sym!("fmi2GetBoolean"),
        get_string: sym!("fmi2GetString"),
        set_real: sym!("fmi2SetReal"),
        set_integer: sym!("fmi2SetInteger"),
        set_boolean: sym!("fmi2SetBoolean"),
        set_string: sym!("fmi2SetString"),
        get_fmu_state: sym!("fmi2GetFMUstate"),
        set_fmu_state: sym!("fmi2SetFMUstate"),
        free_fmu_state: sym!("fmi2FreeFMUstate"),
        serialized_fmu_state_size: sym!("fmi2SerializedFMUstateSize"),
        serialize_fmu_state: sym!("fmi2SerializeFMUstate"),
        deserialize_fmu_state: sym!("fmi2DeSerializeFMUstate"),
        get_directional_derivative: sym!("fmi2GetDirectionalDerivative"),
        set_real_input_derivatives: sym!("fmi2SetRealInputDerivatives"),
        get_real_output_derivatives: sym!("fmi2GetRealOutputDerivatives"),
        do_step: sym!("fmi2DoStep"),
        cancel_step: sym!("fmi2CancelStep"),
        get_status: sym!("fmi2GetStatus"),
        get_real_status: sym!("fmi2GetRealStatus"),
        get_integer_status: sym!("fmi2GetIntegerStatus"),
        get_boolean_status: sym!("fmi2GetBooleanStatus"),
        get_string_status: sym!("fmi2GetStringStatus"),
    };
    std::mem::forget(library);
    let api: &'static Api = Box::leak(Box::new(api));
    loaded.push(api);
    Ok(api)
}

/// What an instance's logger received. Shared with the FMU's worker threads, hence atomics.
#[derive(Debug, Default)]
pub struct Recorder {
    /// Messages by status (OK, Warning, Discard, Error, Fatal, Pending, anything else).
    pub by_status: [AtomicUsize; 7],
    /// Messages that violate the logger contract: a NULL or unknown category, a NULL
    /// message, a '%' that is not part of "%%" (the message is a printf format string).
    pub malformed: AtomicUsize,
    /// The last message, `category: text`.
    pub last: Mutex<String>,
    /// The last malformed message.
    pub last_malformed: Mutex<String>,
}

impl Recorder {
    /// Number of messages logged with a status of `fmi2Error` or worse.
    pub fn errors(&self) -> usize {
        self.by_status[3].load(Ordering::Relaxed) + self.by_status[4].load(Ordering::Relaxed)
    }

    /// Number of messages logged with `fmi2Discard`.
    pub fn discards(&self) -> usize {
        self.by_status[2].load(Ordering::Relaxed)
    }

    /// Number of messages of any status.
    pub fn total(&self) -> usize {
        self.by_status
            .iter()
            .map(|c| c.load(Ordering::Relaxed))
            .sum()
    }

    /// The last message logged.
    pub fn last_message(&self) -> String {
        self.last.lock().map(|s| s.clone()).unwrap_or_default()
    }
}

const CATEGORIES: [&[u8]; 6] = [
    b"logEvents",
    b"logStatusWarning",
    b"logStatusDiscard",
    b"logStatusError",
    b"logStatusFatal",
    b"logCalls",
];

/// Whether a printf format string has no conversion other than "%%".
fn plain_format(text: &[u8]) -> bool {
    let mut i = 0;
    while i < text.len() {
        if text[i] == b'%' {
            if text.get(i + 1) != Some(&b'%') {
                return false;
            }
            i += 2;
        } else {
            i += 1;
        }
    }
    true
}

/// The logger: the FMI signature minus the C varargs (what hosts such as fmpy pass; on the
/// supported ABIs the variadic part is simply not read).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: c_int,
    category: fmi2String,
    message: fmi2String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: the environment pointer is the Recorder of this instance (see `callbacks`),
    // alive until the instance is freed.
    let recorder = unsafe { &*(env as *const Recorder) };
    let slot = usize::try_from(status).map_or(6, |s| s.min(6));
    recorder.by_status[slot].fetch_add(1, Ordering::Relaxed);
    // SAFETY: non-null pointers from the FMU are NUL-terminated strings (checked by valgrind).
    let category = (!category.is_null()).then(|| unsafe { CStr::from_ptr(category) }.to_bytes());
    // SAFETY: as above.
    let message = (!message.is_null()).then(|| unsafe { CStr::from_ptr(message) }.to_bytes());
    let text = format!(
        "{}: {}",
        category.map_or("<NULL>".into(), String::from_utf8_lossy),
        message.map_or("<NULL>".into(), String::from_utf8_lossy)
    );
    let well_formed = category.is_some_and(|c| CATEGORIES.contains(&c))
        && message.is_some_and(|m| !m.is_empty() && plain_format(m));
    if !well_formed {
        recorder.malformed.fetch_add(1, Ordering::Relaxed);
        if let Ok(mut last) = recorder.last_malformed.lock() {
            last.clone_from(&text);
        }
    }
    if let Ok(mut last) = recorder.last.lock() {
        *last = text;
    }
}

/// Callback functions whose logger records into `recorder`.
pub fn callbacks(recorder: &Recorder) -> fmi2CallbackFunctions {
    type Plain =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, c_int, fmi2String, fmi2String);
    // SAFETY: see `record`; `c_int` and the `repr(C)` status enumeration have the same ABI.
    let logger = unsafe {
        std::mem::transmute::<
            Plain,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                metachron_fmi::types::fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: recorder as *const Recorder as *mut c_void,
    }
}

#[cfg(test)]
mod tests {
    use super::plain_format;

    #[test]
    fn printf_conversions_are_found() {
        assert!(plain_format(b"100%% done"));
        assert!(plain_format(b"no percent"));
        assert!(!plain_format(b"100% done"));
        assert!(!plain_format(b"%s"));
        assert!(!plain_format(b"trailing %"));
        assert!(!plain_format(b"%%%d"));
    }
}
