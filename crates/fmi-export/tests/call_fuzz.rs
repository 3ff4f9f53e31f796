//! Regression cases of what the FMI call fuzzer (`tests/fmi-fuzz`, `docs/fmus.md`) found in
//! the export layer, each through the generic C functions of [`metachron_fmi::ffi`] as the
//! exported symbols call them:
//! - an instance or state of *another* metachron FMU loaded in the same process was read as
//!   this FMU's (every FMU had the same tags): now refused;
//! - a state of another packaging of the same binary (another configuration, another
//!   variable table and GUID) was restored (a later get could index past the model's
//!   arrays): now refused;
//! - corrupted serialized states (a flipped bit in a number, bytes appended) were restored:
//!   now a checksum refuses them;
//! - a step whose end time overflows to infinity was accepted and left the FMU at t = inf.
#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

use metachron_fmi::ffi;
use metachron_fmi::types::*;
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use serde::{Deserialize, Serialize};

/// `count` inputs `u[i]` and outputs `y[i] = u[i]`; the configuration (`count`, default 1)
/// comes from `resources/config.toml`, so two resources folders are two packagings.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Echo {
    u: Vec<f64>,
}

#[derive(Debug, Clone, Deserialize)]
struct EchoConfig {
    count: usize,
}

impl FmuModel for Echo {
    type Config = usize;
    fn load_config(resources: &Resources) -> Result<usize, ModelError> {
        Ok(resources
            .read_toml::<EchoConfig>("config.toml")?
            .map_or(1, |c| c.count))
    }
    fn info(count: &usize) -> ModelInfo {
        ModelInfo {
            model_name: format!("Echo{count}"),
            model_identifier: "Echo".into(),
            description: "test model".into(),
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        }
    }
    fn variables(count: &usize) -> Vec<Variable> {
        let mut v: Vec<Variable> = (0..*count)
            .map(|i| Variable::real_input(format!("u[{i}]"), "input", None, 0.0))
            .collect();
        v.extend((0..*count).map(|i| Variable::real_output(format!("y[{i}]"), "output", None)));
        v
    }
    fn instantiate(count: &usize, _: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            u: vec![0.0; *count],
        })
    }
    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &Logger) -> Result<StepResult, ModelError> {
        Ok(StepResult::Completed)
    }
    fn get_real(&self, vr: u32) -> f64 {
        self.u[vr as usize % self.u.len()]
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.u[vr as usize] = value;
        Ok(())
    }
}

/// Another model type with the same shape: a different FMU.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Other {
    x: f64,
}

impl FmuModel for Other {
    type Config = ();
    fn load_config(_: &Resources) -> Result<(), ModelError> {
        Ok(())
    }
    fn info(_: &()) -> ModelInfo {
        ModelInfo {
            model_name: "Other".into(),
            model_identifier: "Other".into(),
            description: "another test model".into(),
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        }
    }
    fn variables(_: &()) -> Vec<Variable> {
        vec![Variable::real_input("x", "input", None, 0.0)]
    }
    fn instantiate(_: &(), _: &Logger) -> Result<Self, ModelError> {
        Ok(Self { x: 1.0 })
    }
    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &Logger) -> Result<StepResult, ModelError> {
        Ok(StepResult::Completed)
    }
    fn get_real(&self, _: u32) -> f64 {
        self.x
    }
    fn set_real(&mut self, _: u32, value: f64) -> Result<(), ModelError> {
        self.x = value;
        Ok(())
    }
}

type Messages = Mutex<Vec<(fmi2Status, String)>>;

unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    message: fmi2String,
) {
    let messages = unsafe { &*(env as *const Messages) };
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    messages.lock().unwrap().push((status, text));
}

/// One instance with its message log.
struct Host {
    messages: Box<Messages>,
    c: fmi2Component,
}

impl Host {
    /// An instance of `M` for a resources folder (none: the default configuration), in
    /// initialization mode.
    fn new<M: FmuModel>(resources: Option<&std::path::Path>) -> Self {
        let messages: Box<Messages> = Box::default();
        type Plain = unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
        );
        // SAFETY: hosts such as fmpy pass loggers of this shape; the variadic part is unread.
        let logger = unsafe {
            std::mem::transmute::<
                Plain,
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(record)
        };
        let functions = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*messages as *const Messages as *mut c_void,
        };
        let guid = metachron_fmi::describe::<M>(resources).unwrap().guid;
        let guid = CString::new(guid).unwrap();
        let uri = resources.map(|d| CString::new(format!("file://{}", d.display())).unwrap());
        let c = unsafe {
            ffi::instantiate::<M>(
                c"test".as_ptr(),
                1,
                guid.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &functions,
                0,
                0,
            )
        };
        assert!(!c.is_null(), "{:?}", messages.lock().unwrap());
        unsafe {
            assert_eq!(ffi::enter_initialization_mode::<M>(c), fmi2Status::fmi2OK);
        }
        Self { messages, c }
    }

    fn last_error(&self) -> String {
        let messages = self.messages.lock().unwrap();
        messages
            .iter()
            .rev()
            .find(|(s, _)| *s == fmi2Status::fmi2Error)
            .map(|(_, m)| m.clone())
            .unwrap_or_default()
    }
}

/// A resources folder with `config.toml` giving `count`.
fn resources(count: usize) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "metachron-fmi-call-fuzz-{}-{count}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("config.toml"), format!("count = {count}\n")).unwrap();
    dir
}

fn get_state<M: FmuModel>(h: &Host) -> fmi2FMUstate {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { ffi::get_fmu_state::<M>(h.c, &mut state) },
        fmi2Status::fmi2OK
    );
    state
}

fn serialized<M: FmuModel>(h: &Host, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    unsafe {
        assert_eq!(
            ffi::serialized_fmu_state_size::<M>(h.c, state, &mut size),
            fmi2Status::fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            ffi::serialize_fmu_state::<M>(h.c, state, bytes.as_mut_ptr().cast(), size),
            fmi2Status::fmi2OK
        );
        bytes
    }
}

#[test]
fn a_state_of_another_packaging_is_refused() {
    let dir = resources(3);
    let one = Host::new::<Echo>(None);
    let three = Host::new::<Echo>(Some(&dir));
    let foreign = get_state::<Echo>(&three);
    let own = get_state::<Echo>(&one);
    unsafe {
        // restoring it would give the one-cilium table a model of three (or the reverse)
        assert_eq!(
            ffi::set_fmu_state::<Echo>(one.c, foreign),
            fmi2Status::fmi2Error
        );
        assert!(
            one.last_error()
                .contains("another packaging of the same binary"),
            "{}",
            one.last_error()
        );
        let mut size = 0;
        for status in [
            ffi::serialized_fmu_state_size::<Echo>(one.c, foreign, &mut size),
            ffi::free_fmu_state::<Echo>(one.c, &mut { foreign }),
            ffi::get_fmu_state::<Echo>(one.c, &mut { foreign }),
        ] {
            assert_eq!(status, fmi2Status::fmi2Error);
        }
        // its own instance still restores and frees it; the other still works with its own
        assert_eq!(ffi::reset::<Echo>(three.c), fmi2Status::fmi2OK);
        assert_eq!(
            ffi::set_fmu_state::<Echo>(three.c, foreign),
            fmi2Status::fmi2OK
        );
        assert_eq!(ffi::reset::<Echo>(one.c), fmi2Status::fmi2OK);
        assert_eq!(ffi::set_fmu_state::<Echo>(one.c, own), fmi2Status::fmi2OK);
        // serialized, it is refused by its GUID (as before)
        let bytes = serialized::<Echo>(&three, foreign);
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            ffi::deserialize_fmu_state::<Echo>(
                one.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut copy
            ),
            fmi2Status::fmi2Error
        );
        assert!(copy.is_null());
        assert_eq!(
            ffi::free_fmu_state::<Echo>(three.c, &mut { foreign }),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            ffi::free_fmu_state::<Echo>(one.c, &mut { own }),
            fmi2Status::fmi2OK
        );
        ffi::free_instance::<Echo>(one.c);
        ffi::free_instance::<Echo>(three.c);
    }
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn instances_and_states_of_another_fmu_are_refused() {
    let echo = Host::new::<Echo>(None);
    let other = Host::new::<Other>(None);
    let other_state = get_state::<Other>(&other);
    let vr = [0u32];
    let mut x = [0.0];
    unsafe {
        // the other FMU's instance given to this FMU's functions: an error, nothing touched
        assert_eq!(
            ffi::get_real::<Echo>(other.c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            ffi::set_real::<Echo>(other.c, vr.as_ptr(), 1, [5.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        assert_eq!(ffi::reset::<Echo>(other.c), fmi2Status::fmi2Error);
        ffi::free_instance::<Echo>(other.c); // ignored: not this FMU's
        // the other FMU's state given to this FMU
        assert_eq!(
            ffi::set_fmu_state::<Echo>(echo.c, other_state),
            fmi2Status::fmi2Error
        );
        assert!(
            echo.last_error().contains("a state of another FMU"),
            "{}",
            echo.last_error()
        );
        assert_eq!(
            ffi::free_fmu_state::<Echo>(echo.c, &mut { other_state }),
            fmi2Status::fmi2Error
        );
        // the other instance and its state are intact
        assert_eq!(
            ffi::get_real::<Other>(other.c, vr.as_ptr(), 1, x.as_mut_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(x[0], 1.0);
        assert_eq!(
            ffi::set_fmu_state::<Other>(other.c, other_state),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            ffi::free_fmu_state::<Other>(other.c, &mut { other_state }),
            fmi2Status::fmi2OK
        );
        ffi::free_instance::<Other>(other.c);
        ffi::free_instance::<Echo>(echo.c);
    }
}

#[test]
fn corrupted_serialized_states_are_refused() {
    let h = Host::new::<Echo>(Some(&resources(2)));
    let vrs = [0u32, 1];
    unsafe {
        assert_eq!(
            ffi::set_real::<Echo>(h.c, vrs.as_ptr(), 2, [0.25, -3.5].as_ptr()),
            fmi2Status::fmi2OK
        );
    }
    let state = get_state::<Echo>(&h);
    let bytes = serialized::<Echo>(&h, state);
    let deserialize = |data: &[u8]| {
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        let status = unsafe {
            ffi::deserialize_fmu_state::<Echo>(
                h.c,
                data.as_ptr().cast::<c_char>(),
                data.len(),
                &mut copy,
            )
        };
        (status, copy)
    };
    // every single-bit flip (before: a flip in a number's bits, or in the machine state's
    // tag, restored a different state), every truncation, appended bytes
    let mut corrupted = Vec::new();
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut b = bytes.clone();
            b[i] ^= 1 << bit;
            corrupted.push(b);
        }
        corrupted.push(bytes[..i].to_vec());
    }
    for extra in [&[0u8][..], &[0, 0, 0, 0, 0, 0, 0, 0], b"garbage"] {
        corrupted.push([&bytes[..], extra].concat());
    }
    for b in &corrupted {
        let (status, copy) = deserialize(b);
        assert_eq!(status, fmi2Status::fmi2Error, "accepted {b:?}");
        assert!(copy.is_null());
    }
    assert!(
        h.last_error().contains("corrupted") || h.last_error().contains("not a serialized"),
        "{}",
        h.last_error()
    );
    // the intact bytes still restore the state, and serialize back to the same bytes
    let (status, mut copy) = deserialize(&bytes);
    assert_eq!(status, fmi2Status::fmi2OK, "{}", h.last_error());
    assert_eq!(serialized::<Echo>(&h, copy), bytes);
    unsafe {
        assert_eq!(ffi::set_fmu_state::<Echo>(h.c, copy), fmi2Status::fmi2OK);
        let mut y = [0.0; 2];
        assert_eq!(
            ffi::get_real::<Echo>(h.c, [2u32, 3].as_ptr(), 2, y.as_mut_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(y, [0.25, -3.5]);
        ffi::free_fmu_state::<Echo>(h.c, &mut copy);
        ffi::free_fmu_state::<Echo>(h.c, &mut { state });
        ffi::free_instance::<Echo>(h.c);
    }
}

#[test]
fn a_step_to_an_infinite_time_is_refused() {
    let h = Host::new::<Other>(None);
    unsafe {
        assert_eq!(ffi::reset::<Other>(h.c), fmi2Status::fmi2OK);
        assert_eq!(
            ffi::setup_experiment::<Other>(h.c, 0, 0.0, f64::MAX, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            ffi::enter_initialization_mode::<Other>(h.c),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            ffi::exit_initialization_mode::<Other>(h.c),
            fmi2Status::fmi2OK
        );
        // f64::MAX + 1e300 rounds to infinity (before: accepted, the FMU time became inf)
        assert_eq!(
            ffi::do_step::<Other>(h.c, f64::MAX, 1e300, 0),
            fmi2Status::fmi2Error
        );
        assert!(
            h.last_error().contains("ends at an infinite time"),
            "{}",
            h.last_error()
        );
        let mut t = 0.0;
        assert_eq!(
            ffi::get_real_status::<Other>(h.c, fmi2LastSuccessfulTime, &mut t),
            fmi2Status::fmi2Error
        );
        ffi::free_instance::<Other>(h.c);
    }
}
