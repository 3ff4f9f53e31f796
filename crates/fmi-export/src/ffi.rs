//! The C boundary: every `unsafe` of the export side lives in this module.
//!
//! Each `fmi2*` function of the standard has a generic counterpart here, which
//! 1. checks the component pointer (null, or not an instance of this FMU: `fmi2Error`),
//! 2. checks every array pointer against its length before building a slice,
//! 3. runs the safe [`Instance`] method inside `catch_unwind`, so that a panic becomes
//!    `fmi2Fatal` with a logged message instead of unwinding into the host.
//!
//! [`crate::export_fmu!`] expands into `#[no_mangle]` functions that call these.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::instance::{Instance, Snapshot};
use crate::log::{Logger, c_string};
use crate::model::{FmuModel, Resources};
use crate::types::*;

const COMPONENT_TAG: u64 = 0x6d65_7461_6368_726e; // "metachrn"
const STATE_TAG: u64 = 0x6d65_7461_7374_6174; // "metastat"

/// A number that differs between model types: with the tag it identifies the pointers of
/// this FMU. Every metachron FMU has the same two leading fields (`repr(C)`), so a host that
/// passes the instance or state of *another* metachron FMU (loaded in the same process) is
/// told so instead of the value being read as the wrong type.
fn type_key<M: FmuModel>() -> u64 {
    use std::hash::{Hash, Hasher};
    struct Fnv(u64);
    impl Hasher for Fnv {
        fn finish(&self) -> u64 {
            self.0
        }
        fn write(&mut self, bytes: &[u8]) {
            for b in bytes {
                self.0 = (self.0 ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    let mut h = Fnv(0xcbf2_9ce4_8422_2325);
    std::any::TypeId::of::<M>().hash(&mut h);
    std::any::type_name::<M>().hash(&mut h);
    h.finish()
}

/// What `fmi2Instantiate` returns: the instance plus the buffers the C API needs.
#[repr(C)]
struct Component<M: FmuModel> {
    tag: u64,
    kind: u64,
    instance: Instance<M>,
    /// Strings returned by the last `fmi2GetString` / `fmi2GetStringStatus`.
    strings: Vec<CString>,
}

/// What `fmi2GetFMUstate` returns.
#[repr(C)]
struct SavedState<M: FmuModel> {
    tag: u64,
    kind: u64,
    /// GUID of the instance that made it: a state of another packaging of the same binary
    /// (another configuration, another variable table) is refused.
    guid: String,
    snapshot: Snapshot<M>,
    /// Serialized form, computed by `fmi2SerializedFMUstateSize`.
    bytes: Option<Vec<u8>>,
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".to_owned())
}

/// Runs `f` on the component behind `c`, catching panics.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same `M` and not yet
/// freed. (A pointer to anything else is detected by its tag in the common case of a stale
/// or foreign pointer to readable memory, but cannot be detected in general.)
unsafe fn with_component<M: FmuModel>(
    c: fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Component<M>) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    let component = c.cast::<Component<M>>();
    // SAFETY: non-null, and by the contract above points to a live component of a
    // metachron FMU, whose two leading u64 fields are the same for every model (repr(C)).
    if unsafe { (*component).tag != COMPONENT_TAG || (*component).kind != type_key::<M>() } {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: as above; the environment does not call into one instance concurrently
    // (FMI 2.0 section 2.1.5).
    let result = catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *component })));
    match result {
        Ok(status) => status,
        Err(payload) => {
            let message = format!("internal error (panic): {}", panic_message(&*payload));
            // SAFETY: the component is still alive; the closure's borrow has ended.
            unsafe { (*component).instance.fatal(call, &message) }
        }
    }
}

/// A slice from a C array, or a message saying what is wrong with the arguments.
///
/// # Safety
/// When non-null, `ptr` must point to `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(format!("argument '{what}' is NULL but its length is {n}"));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("argument '{what}': length {n} is impossibly large"));
    }
    // SAFETY: checked non-null and length bound; validity is the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A mutable slice from a C array.
///
/// # Safety
/// When non-null, `ptr` must point to `n` valid, writable elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(format!("argument '{what}' is NULL but its length is {n}"));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(format!("argument '{what}': length {n} is impossibly large"));
    }
    // SAFETY: as in `slice`.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A Rust string from a C string (`None` for NULL).
///
/// # Safety
/// When non-null, `s` must be NUL-terminated.
unsafe fn string(s: *const c_char) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated by contract.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Parses `fmuResourceLocation` (a `file:` URI) into a directory.
fn resource_dir(location: &str) -> Result<std::path::PathBuf, String> {
    let url = url::Url::parse(location)
        .map_err(|e| format!("fmuResourceLocation '{location}' is not a URI: {e}"))?;
    if url.scheme() != "file" {
        return Err(format!(
            "fmuResourceLocation '{location}' is not a file: URI; this FMU reads its resources \
             from the local file system"
        ));
    }
    url.to_file_path()
        .map_err(|()| format!("fmuResourceLocation '{location}' is not a local file path"))
}

/// `fmi2Instantiate`.
///
/// # Safety
/// String arguments must be NULL or NUL-terminated; `functions` must be NULL or point to a
/// valid `fmi2CallbackFunctions` whose logger stays valid for the instance's lifetime.
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, valid by contract.
        let callbacks = unsafe { *functions };
        // SAFETY: NUL-terminated by contract.
        let name = unsafe { string(instance_name) };
        let logger = Logger::new(
            callbacks,
            name.as_deref().unwrap_or(""),
            logging_on != fmi2False,
        );
        let fail = |message: &str| {
            logger.log(
                fmi2Status::fmi2Error,
                crate::log::LogCategory::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if name.as_deref().is_none_or(str::is_empty) {
            return fail("instanceName must be a non-empty string");
        }
        if fmu_type != fmi2Type::fmi2CoSimulation as c_int {
            return fail(&format!(
                "fmuType = {fmu_type}: this FMU supports only co-simulation \
                 (fmi2CoSimulation = 1)"
            ));
        }
        // SAFETY: NUL-terminated by contract.
        let Some(guid) = (unsafe { string(guid) }) else {
            return fail("fmuGUID is NULL");
        };
        // SAFETY: NUL-terminated by contract.
        let resources = match unsafe { string(resource_location) } {
            None => Resources::new(None),
            Some(location) => match resource_dir(&location) {
                Ok(dir) => Resources::new(Some(dir)),
                Err(message) => return fail(&message),
            },
        };
        match Instance::<M>::new(&resources, &guid, logger.clone()) {
            Ok(instance) => Box::into_raw(Box::new(Component {
                tag: COMPONENT_TAG,
                kind: type_key::<M>(),
                instance,
                strings: Vec::new(),
            }))
            .cast::<c_void>(),
            Err(e) => fail(&e.to_string()),
        }
    });
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` must be NULL or a live component of this FMU; it is invalid afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let component = c.cast::<Component<M>>();
    // SAFETY: by contract a live Component<M> created by Box::into_raw.
    unsafe {
        if (*component).tag != COMPONENT_TAG || (*component).kind != type_key::<M>() {
            return;
        }
        (*component).tag = 0;
        let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(component))));
    }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` a live component; `categories` NULL or `n` NUL-terminated strings.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const CALL: &str = "fmi2SetDebugLogging";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let names = match slice(categories, n, "categories") {
                Ok(s) => s,
                Err(m) => return comp.instance.fail(CALL, &m),
            };
            let mut list = Vec::with_capacity(n);
            for (i, &p) in names.iter().enumerate() {
                match string(p) {
                    Some(s) => list.push(s),
                    None => {
                        return comp
                            .instance
                            .fail(CALL, &format!("categories[{i}] is NULL"));
                    }
                }
            }
            comp.instance
                .set_debug_logging(logging_on != fmi2False, &list)
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, "fmi2SetupExperiment", |comp| {
            comp.instance.setup_experiment(
                (tolerance_defined != fmi2False).then_some(tolerance),
                start_time,
                (stop_time_defined != fmi2False).then_some(stop_time),
            )
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, "fmi2EnterInitializationMode", |comp| {
            comp.instance.enter_initialization_mode()
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, "fmi2ExitInitializationMode", |comp| {
            comp.instance.exit_initialization_mode()
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe { with_component::<M>(c, "fmi2Terminate", |comp| comp.instance.terminate()) }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe { with_component::<M>(c, "fmi2Reset", |comp| comp.instance.reset()) }
}

macro_rules! get_set {
    ($get:ident, $set:ident, $t:ty, $get_name:literal, $set_name:literal, $iget:ident, $iset:ident) => {
        #[doc = concat!("`", $get_name, "`.")]
        ///
        /// # Safety
        /// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements.
        pub unsafe fn $get<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            // SAFETY: contract of this function.
            unsafe {
                with_component::<M>(c, $get_name, |comp| {
                    let vrs = match slice(vr, nvr, "vr") {
                        Ok(s) => s,
                        Err(m) => return comp.instance.fail($get_name, &m),
                    };
                    let values = match slice_mut(value, nvr, "value") {
                        Ok(s) => s,
                        Err(m) => return comp.instance.fail($get_name, &m),
                    };
                    comp.instance.$iget(vrs, values)
                })
            }
        }

        #[doc = concat!("`", $set_name, "`.")]
        ///
        /// # Safety
        /// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements.
        pub unsafe fn $set<M: FmuModel>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            // SAFETY: contract of this function.
            unsafe {
                with_component::<M>(c, $set_name, |comp| {
                    let vrs = match slice(vr, nvr, "vr") {
                        Ok(s) => s,
                        Err(m) => return comp.instance.fail($set_name, &m),
                    };
                    let values = match slice(value, nvr, "value") {
                        Ok(s) => s,
                        Err(m) => return comp.instance.fail($set_name, &m),
                    };
                    comp.instance.$iset(vrs, values)
                })
            }
        }
    };
}

get_set!(
    get_real,
    set_real,
    f64,
    "fmi2GetReal",
    "fmi2SetReal",
    get_real,
    set_real
);
get_set!(
    get_integer,
    set_integer,
    c_int,
    "fmi2GetInteger",
    "fmi2SetInteger",
    get_integer,
    set_integer
);

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn get_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const CALL: &str = "fmi2GetBoolean";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let (vrs, out) = match (slice(vr, nvr, "vr"), slice_mut(value, nvr, "value")) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(m), _) | (_, Err(m)) => return comp.instance.fail(CALL, &m),
            };
            let mut values = vec![false; nvr];
            let status = comp.instance.get_boolean(vrs, &mut values);
            for (o, v) in out.iter_mut().zip(values) {
                *o = if v { fmi2True } else { fmi2False };
            }
            status
        })
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn set_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const CALL: &str = "fmi2SetBoolean";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let (vrs, input) = match (slice(vr, nvr, "vr"), slice(value, nvr, "value")) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(m), _) | (_, Err(m)) => return comp.instance.fail(CALL, &m),
            };
            let values: Vec<bool> = input.iter().map(|&v| v != fmi2False).collect();
            comp.instance.set_boolean(vrs, &values)
        })
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next string call.
///
/// # Safety
/// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements.
pub unsafe fn get_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const CALL: &str = "fmi2GetString";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let (vrs, out) = match (slice(vr, nvr, "vr"), slice_mut(value, nvr, "value")) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(m), _) | (_, Err(m)) => return comp.instance.fail(CALL, &m),
            };
            let mut values = Vec::with_capacity(nvr);
            let status = comp.instance.get_string(vrs, &mut values);
            comp.strings = values.iter().map(|s| c_string(s)).collect();
            for (o, s) in out.iter_mut().zip(&comp.strings) {
                *o = s.as_ptr();
            }
            status
        })
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// `c` a live component; `vr` and `value` NULL or arrays of `nvr` elements, the strings
/// NUL-terminated.
pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const CALL: &str = "fmi2SetString";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let (vrs, input) = match (slice(vr, nvr, "vr"), slice(value, nvr, "value")) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(m), _) | (_, Err(m)) => return comp.instance.fail(CALL, &m),
            };
            let mut values = Vec::with_capacity(nvr);
            for (i, &p) in input.iter().enumerate() {
                match string(p) {
                    Some(s) => values.push(s),
                    None => return comp.instance.fail(CALL, &format!("value[{i}] is NULL")),
                }
            }
            comp.instance.set_string(vrs, &values)
        })
    }
}

/// Checks an `fmi2FMUstate` handle against the instance's GUID.
///
/// # Safety
/// `state` must be NULL or a live handle returned by [`get_fmu_state`] or
/// [`deserialize_fmu_state`] of a metachron FMU.
unsafe fn saved<'a, M: FmuModel>(
    state: fmi2FMUstate,
    guid: &str,
) -> Result<&'a mut SavedState<M>, String> {
    if state.is_null() {
        return Err("FMUstate is NULL".to_owned());
    }
    let saved = state.cast::<SavedState<M>>();
    // SAFETY: non-null; by contract a live state of a metachron FMU, whose two leading u64
    // fields are the same for every model (repr(C)); the rest is read only when they say
    // it is a SavedState<M>.
    unsafe {
        if (*saved).tag != STATE_TAG {
            return Err("FMUstate is not a state of a metachron FMU (or was freed)".to_owned());
        }
        if (*saved).kind != type_key::<M>() {
            return Err(
                "FMUstate is a state of another FMU (another model loaded in this process)"
                    .to_owned(),
            );
        }
        if (*saved).guid != guid {
            return Err(format!(
                "FMUstate was taken from an FMU with GUID {}, not this one's {guid} (another \
                 packaging of the same binary)",
                (*saved).guid
            ));
        }
        Ok(&mut *saved)
    }
}

fn new_state<M: FmuModel>(snapshot: Snapshot<M>, guid: &str) -> fmi2FMUstate {
    Box::into_raw(Box::new(SavedState {
        tag: STATE_TAG,
        kind: type_key::<M>(),
        guid: guid.to_owned(),
        snapshot,
        bytes: None,
    }))
    .cast()
}

/// `fmi2GetFMUstate`: a new state when `*state` is NULL, else overwrites `*state`.
///
/// # Safety
/// `c` a live component; `state` NULL or a valid pointer to NULL or a live handle.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const CALL: &str = "fmi2GetFMUstate";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if state.is_null() {
                return comp.instance.fail(CALL, "argument 'FMUstate' is NULL");
            }
            let snapshot = match comp.instance.snapshot() {
                Ok(s) => s,
                Err(status) => return status,
            };
            if (*state).is_null() {
                *state = new_state(snapshot, comp.instance.guid());
            } else {
                match saved::<M>(*state, comp.instance.guid()) {
                    Ok(s) => {
                        s.snapshot = snapshot;
                        s.bytes = None;
                    }
                    Err(m) => return comp.instance.fail(CALL, &m),
                }
            }
            fmi2Status::fmi2OK
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `c` a live component; `state` NULL or a live handle.
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const CALL: &str = "fmi2SetFMUstate";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            match saved::<M>(state, comp.instance.guid()) {
                Ok(s) => comp.instance.restore(&s.snapshot),
                Err(m) => comp.instance.fail(CALL, &m),
            }
        })
    }
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL.
///
/// # Safety
/// `c` a live component; `state` NULL or a valid pointer to NULL or a live handle.
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const CALL: &str = "fmi2FreeFMUstate";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if let Err(status) = comp.instance.guard(crate::instance::Call::State(CALL)) {
                return status;
            }
            if state.is_null() || (*state).is_null() {
                return fmi2Status::fmi2OK;
            }
            match saved::<M>(*state, comp.instance.guid()) {
                Ok(s) => {
                    s.tag = 0;
                    drop(Box::from_raw(s as *mut SavedState<M>));
                    *state = std::ptr::null_mut();
                    fmi2Status::fmi2OK
                }
                Err(m) => comp.instance.fail(CALL, &m),
            }
        })
    }
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` a live component; `state` a live handle; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const CALL: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if size.is_null() {
                return comp.instance.fail(CALL, "argument 'size' is NULL");
            }
            let s = match saved::<M>(state, comp.instance.guid()) {
                Ok(s) => s,
                Err(m) => return comp.instance.fail(CALL, &m),
            };
            match comp.instance.serialize(&s.snapshot) {
                Ok(bytes) => {
                    *size = bytes.len();
                    s.bytes = Some(bytes);
                    fmi2Status::fmi2OK
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2SerializeFMUstate`: `size` must be the size reported by
/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` a live component; `state` a live handle; `bytes` NULL or `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const CALL: &str = "fmi2SerializeFMUstate";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            let s = match saved::<M>(state, comp.instance.guid()) {
                Ok(s) => s,
                Err(m) => return comp.instance.fail(CALL, &m),
            };
            let data = match s.bytes.take() {
                Some(b) => b,
                None => match comp.instance.serialize(&s.snapshot) {
                    Ok(b) => b,
                    Err(status) => return status,
                },
            };
            if size != data.len() {
                let message = format!(
                    "size = {size} bytes, but the serialized state has {} bytes (as \
                     fmi2SerializedFMUstateSize reports)",
                    data.len()
                );
                s.bytes = Some(data);
                return comp.instance.fail(CALL, &message);
            }
            let out = match slice_mut(bytes.cast::<u8>(), size, "serializedState") {
                Ok(o) => o,
                Err(m) => return comp.instance.fail(CALL, &m),
            };
            out.copy_from_slice(&data);
            s.bytes = Some(data);
            fmi2Status::fmi2OK
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `c` a live component; `bytes` NULL or `size` readable bytes; `state` NULL or a valid
/// pointer to NULL or a live handle.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const CALL: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if state.is_null() {
                return comp.instance.fail(CALL, "argument 'FMUstate' is NULL");
            }
            let data = match slice(bytes.cast::<u8>(), size, "serializedState") {
                Ok(d) => d,
                Err(m) => return comp.instance.fail(CALL, &m),
            };
            let snapshot = match comp.instance.deserialize(data) {
                Ok(s) => s,
                Err(status) => return status,
            };
            if (*state).is_null() {
                *state = new_state(snapshot, comp.instance.guid());
            } else {
                match saved::<M>(*state, comp.instance.guid()) {
                    Ok(s) => {
                        s.snapshot = snapshot;
                        s.bytes = None;
                    }
                    Err(m) => return comp.instance.fail(CALL, &m),
                }
            }
            fmi2Status::fmi2OK
        })
    }
}

/// Functions the FMU declares unsupported in its model description: `fmi2Error` with the
/// reason logged.
///
/// # Safety
/// `c` a live component.
pub unsafe fn unsupported<M: FmuModel>(c: fmi2Component, call: &str, reason: &str) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe { with_component::<M>(c, call, |comp| comp.instance.fail(call, reason)) }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` a live component.
pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    current_communication_point: f64,
    communication_step_size: f64,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, "fmi2DoStep", |comp| {
            comp.instance
                .do_step(current_communication_point, communication_step_size)
        })
    }
}

/// `fmi2GetRealStatus`: answers `fmi2LastSuccessfulTime`.
///
/// # Safety
/// `c` a live component; `value` NULL or writable.
pub unsafe fn get_real_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut f64,
) -> fmi2Status {
    const CALL: &str = "fmi2GetRealStatus";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if value.is_null() {
                return comp.instance.fail(CALL, "argument 'value' is NULL");
            }
            if kind != fmi2LastSuccessfulTime {
                return comp.instance.fail(
                    CALL,
                    &format!("status kind {kind} is not answered; only fmi2LastSuccessfulTime (2)"),
                );
            }
            match comp.instance.last_successful_time() {
                Ok(t) => {
                    *value = t;
                    fmi2Status::fmi2OK
                }
                Err(status) => status,
            }
        })
    }
}

/// `fmi2GetBooleanStatus`: answers `fmi2Terminated`.
///
/// # Safety
/// `c` a live component; `value` NULL or writable.
pub unsafe fn get_boolean_status<M: FmuModel>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const CALL: &str = "fmi2GetBooleanStatus";
    // SAFETY: contract of this function.
    unsafe {
        with_component::<M>(c, CALL, |comp| {
            if value.is_null() {
                return comp.instance.fail(CALL, "argument 'value' is NULL");
            }
            if kind != fmi2Terminated {
                return comp.instance.fail(
                    CALL,
                    &format!("status kind {kind} is not answered; only fmi2Terminated (3)"),
                );
            }
            match comp.instance.terminated() {
                Ok(t) => {
                    *value = if t { fmi2True } else { fmi2False };
                    fmi2Status::fmi2OK
                }
                Err(status) => status,
            }
        })
    }
}

/// Reason logged for the asynchronous-step status queries.
pub const NOT_ASYNC: &str =
    "steps are never asynchronous in this FMU (no fmi2Pending), so there is no such status";

/// Expands into the 34 C functions of the FMI 2.0 common and co-simulation API for a model
/// type implementing [`crate::FmuModel`]. Use it once, at the root of a `cdylib` crate.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __metachron_fmi_exports {
            use super::*;
            use ::std::ffi::{c_char, c_int};
            use $crate::ffi;
            use $crate::types::*;
            type M = $model;

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                ffi::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                ffi::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { ffi::set_debug_logging::<M>(c, on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: c_int,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    ffi::instantiate::<M>(
                        name, fmu_type, guid, resources, functions, visible, logging_on,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { ffi::free_instance::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    ffi::setup_experiment::<M>(
                        c,
                        tolerance_defined,
                        tolerance,
                        start,
                        stop_defined,
                        stop,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { ffi::enter_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { ffi::exit_initialization_mode::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { ffi::terminate::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { ffi::reset::<M>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { ffi::get_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { ffi::get_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { ffi::get_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { ffi::get_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { ffi::set_real::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { ffi::set_integer::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { ffi::set_boolean::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { ffi::set_string::<M>(c, vr, nvr, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { ffi::get_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { ffi::set_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { ffi::free_fmu_state::<M>(c, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { ffi::serialized_fmu_state_size::<M>(c, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { ffi::serialize_fmu_state::<M>(c, state, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { ffi::deserialize_fmu_state::<M>(c, bytes, size, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    ffi::unsupported::<M>(
                        c,
                        "fmi2GetDirectionalDerivative",
                        "not provided (providesDirectionalDerivative = false)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    ffi::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        "inputs are not interpolated (canInterpolateInputs = false)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _nvr: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    ffi::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        "no output derivatives (maxOutputDerivativeOrder = 0)",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { ffi::do_step::<M>(c, t, h, no_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { ffi::unsupported::<M>(c, "fmi2CancelStep", ffi::NOT_ASYNC) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { ffi::unsupported::<M>(c, "fmi2GetStatus", ffi::NOT_ASYNC) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { ffi::get_real_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { ffi::unsupported::<M>(c, "fmi2GetIntegerStatus", ffi::NOT_ASYNC) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { ffi::get_boolean_status::<M>(c, kind, value) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { ffi::unsupported::<M>(c, "fmi2GetStringStatus", ffi::NOT_ASYNC) }
            }
        }
        pub use __metachron_fmi_exports::*;
    };
}
