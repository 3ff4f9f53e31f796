//! The exported C functions, called directly as an FMI host would: legal sequences, every
//! kind of bad call (each must return an error status *and* log a message), state round trips
//! and discarded steps.
#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use metachron_fmi::types::*;
use metachron_fmi::{FmuModel, Logger, ModelError, ModelInfo, Resources, StepResult, Variable};
use serde::{Deserialize, Serialize};

/// Test model: `y' = -a y + u`, integrated exactly with `u` held; rejects steps longer than
/// `h_max`; asks to terminate at `t_end`; panics when `u` is set to 13 (a deliberate bug).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Decay {
    a: f64,
    y0: f64,
    h_max: f64,
    t_end: f64,
    n: i32,
    flag: bool,
    label: String,
    u: f64,
    y: f64,
}

impl FmuModel for Decay {
    type Config = ();
    fn load_config(_: &Resources) -> Result<(), ModelError> {
        Ok(())
    }
    fn info(_: &()) -> ModelInfo {
        ModelInfo {
            model_name: "Decay".into(),
            model_identifier: "Decay".into(),
            description: "test model".into(),
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 0.1,
        }
    }
    fn variables(_: &()) -> Vec<Variable> {
        vec![
            Variable::real_parameter("a", "rate", Some("1/s"), 2.0).min(0.0),
            Variable::real_parameter("y0", "initial value", None, 1.0),
            Variable::real_parameter("h_max", "largest step", Some("s"), 0.5).tunable(),
            Variable::real_parameter("t_end", "termination time", Some("s"), 100.0),
            Variable::integer_parameter("n", "an integer", 3)
                .min(1.0)
                .max(10.0),
            Variable::boolean_parameter("flag", "a boolean", false),
            Variable::string_parameter("label", "a string", "hello"),
            Variable::real_input("u", "source", None, 0.0),
            Variable::real_output("y", "value", None),
        ]
    }
    fn instantiate(_: &(), _: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            a: 2.0,
            y0: 1.0,
            h_max: 0.5,
            t_end: 100.0,
            n: 3,
            flag: false,
            label: "hello".into(),
            u: 0.0,
            y: 1.0,
        })
    }
    fn exit_initialization(&mut self, _: &Logger) -> Result<(), ModelError> {
        self.y = self.y0;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _: &Logger) -> Result<StepResult, ModelError> {
        if h > self.h_max {
            return Err(ModelError::StepRejected {
                time: t,
                reason: format!("step {h} s exceeds h_max = {} s", self.h_max),
            });
        }
        if t >= self.t_end {
            return Ok(StepResult::Terminate {
                reason: "t_end reached".into(),
            });
        }
        let e = (-self.a * h).exp();
        let eq = if self.a > 0.0 { self.u / self.a } else { 0.0 };
        self.y = eq + (self.y - eq) * e;
        Ok(StepResult::Completed)
    }
    fn get_real(&self, vr: u32) -> f64 {
        [
            self.a, self.y0, self.h_max, self.t_end, 0.0, 0.0, 0.0, self.u, self.y,
        ][vr as usize]
    }
    fn set_real(&mut self, vr: u32, v: f64) -> Result<(), ModelError> {
        if vr == 7 && v == 13.0 {
            panic!("deliberate bug for the test");
        }
        match vr {
            0 => self.a = v,
            1 => self.y0 = v,
            2 => self.h_max = v,
            3 => self.t_end = v,
            7 => self.u = v,
            _ => {}
        }
        Ok(())
    }
    fn get_integer(&self, _: u32) -> i32 {
        self.n
    }
    fn set_integer(&mut self, _: u32, v: i32) -> Result<(), ModelError> {
        self.n = v;
        Ok(())
    }
    fn get_boolean(&self, _: u32) -> bool {
        self.flag
    }
    fn set_boolean(&mut self, _: u32, v: bool) -> Result<(), ModelError> {
        self.flag = v;
        Ok(())
    }
    fn get_string(&self, _: u32) -> String {
        self.label.clone()
    }
    fn set_string(&mut self, _: u32, v: &str) -> Result<(), ModelError> {
        self.label = v.to_owned();
        Ok(())
    }
}

metachron_fmi::export_fmu!(Decay);

const A: u32 = 0;
const H_MAX: u32 = 2;
const T_END: u32 = 3;
const N: u32 = 4;
const FLAG: u32 = 5;
const LABEL: u32 = 6;
const U: u32 = 7;
const Y: u32 = 8;

type Messages = Mutex<Vec<(fmi2Status, String, String)>>;

/// A logger with the FMI signature minus the C varargs. Hosts such as fmpy pass callbacks of
/// exactly this shape; on the supported ABIs the extra variadic part is simply not read.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let messages = unsafe { &*(env as *const Messages) };
    let text = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    messages
        .lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

/// A host: callbacks with a message log, and one instance.
struct Host {
    messages: Box<Messages>,
    functions: Box<fmi2CallbackFunctions>,
    c: fmi2Component,
}

fn callbacks(messages: &Messages) -> fmi2CallbackFunctions {
    type Plain = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    // SAFETY: see `record`.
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
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: messages as *const Messages as *mut c_void,
    }
}

fn guid() -> CString {
    CString::new(metachron_fmi::model_description::<Decay>(&()).unwrap().guid).unwrap()
}

impl Host {
    fn try_new(guid: &CStr, fmu_type: c_int) -> Host {
        let messages = Box::new(Mutex::new(Vec::new()));
        let functions = Box::new(callbacks(&messages));
        let c = unsafe {
            fmi2Instantiate(
                c"decay".as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &*functions,
                fmi2False,
                fmi2False,
            )
        };
        Host {
            messages,
            functions,
            c,
        }
    }

    fn new() -> Host {
        let host = Host::try_new(&guid(), fmi2Type::fmi2CoSimulation as c_int);
        assert!(!host.c.is_null(), "{:?}", host.log());
        host
    }

    /// Instantiated, initialized and at t = 0.
    fn running() -> Host {
        let h = Host::new();
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2Status::fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Status::fmi2OK);
        }
        h
    }

    fn log(&self) -> Vec<(fmi2Status, String, String)> {
        self.messages.lock().unwrap().clone()
    }

    /// The last message, which must exist and have this status.
    fn last(&self, status: fmi2Status) -> String {
        let log = self.log();
        let (s, category, message) = log.last().expect("a message must be logged").clone();
        assert_eq!(s, status, "{message}");
        assert!(category.starts_with("logStatus"), "{category}");
        message
    }

    fn get(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) },
            fmi2Status::fmi2OK
        );
        v
    }

    fn set(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
        let _ = &self.functions;
    }
}

#[test]
fn exports_report_version_and_platform() {
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }, c"2.0");
    assert_eq!(
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) },
        c"default"
    );
}

#[test]
fn a_legal_run_integrates_exactly() {
    let h = Host::running();
    assert_eq!(h.set(U, 1.0), fmi2Status::fmi2OK);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(h.step(t, 0.1), fmi2Status::fmi2OK);
        t += 0.1;
    }
    // y' = -2 y + 1, y(0) = 1: y = 1/2 + (1/2) exp(-2 t)
    let exact = 0.5 + 0.5 * (-2.0f64).exp();
    assert!((h.get(Y) - exact).abs() < 1e-14, "{} vs {exact}", h.get(Y));
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2Status::fmi2OK);
}

#[test]
fn calls_in_the_wrong_state_are_errors() {
    let h = Host::new();
    assert_eq!(h.step(0.0, 0.1), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("fmi2DoStep: illegal call sequence")
    );
    // After an error only reset (or free) helps; reset brings back a usable instance.
    assert_eq!(
        unsafe { fmi2EnterInitializationMode(h.c) },
        fmi2Status::fmi2Error
    );
    assert!(h.last(fmi2Status::fmi2Error).contains("state 'error'"));
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2Status::fmi2OK);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(h.c) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("not allowed in state 'instantiated'")
    );

    let h = Host::running();
    assert_eq!(
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("fmi2SetupExperiment")
    );
}

#[test]
fn unknown_value_references_and_wrong_types_are_errors() {
    let h = Host::running();
    let (vr, mut v) = (99u32, 0.0);
    assert_eq!(
        unsafe { fmi2GetReal(h.c, &vr, 1, &mut v) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("unknown value reference 99")
    );

    let h = Host::running();
    let mut i: c_int = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(h.c, &Y, 1, &mut i) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("'y', a Real variable, not Integer")
    );
}

#[test]
fn null_pointers_are_errors() {
    assert_eq!(
        unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 0) },
        fmi2Status::fmi2Error
    );
    let h = Host::running();
    assert_eq!(
        unsafe { fmi2GetReal(h.c, &Y, 1, std::ptr::null_mut()) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("argument 'value' is NULL but its length is 1")
    );

    let h = Host::running();
    assert_eq!(
        unsafe { fmi2SetReal(h.c, std::ptr::null(), 2, [1.0, 2.0].as_ptr()) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("argument 'vr' is NULL")
    );

    let h = Host::running();
    assert_eq!(
        unsafe { fmi2GetFMUstate(h.c, std::ptr::null_mut()) },
        fmi2Status::fmi2Error
    );
    assert!(h.last(fmi2Status::fmi2Error).contains("'FMUstate' is NULL"));

    let h = Host::running();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, std::ptr::null()) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("'categories' is NULL")
    );

    // Zero-length arrays may be NULL.
    let h = Host::running();
    assert_eq!(
        unsafe { fmi2GetReal(h.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        fmi2Status::fmi2OK
    );
}

#[test]
fn wrong_array_lengths_are_errors() {
    let h = Host::running();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2GetFMUstate(h.c, &mut state) },
        fmi2Status::fmi2OK
    );
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(h.c, state, &mut size) },
        fmi2Status::fmi2OK
    );
    let mut buffer = vec![0 as c_char; size + 8];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(h.c, state, buffer.as_mut_ptr(), size - 1) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains(&format!("size = {} bytes", size - 1))
    );
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };

    // A truncated buffer does not deserialize into a state.
    let h = Host::running();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        fmi2GetFMUstate(h.c, &mut state);
        fmi2SerializedFMUstateSize(h.c, state, &mut size);
        fmi2SerializeFMUstate(h.c, state, buffer.as_mut_ptr(), size);
    }
    let mut copy: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(h.c, buffer.as_ptr(), size / 2, &mut copy) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("is corrupted: its checksum does not match")
    );
    assert!(copy.is_null());
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };

    let h = Host::running();
    let cats = [c"logNoSuchThing".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(h.c, 1, 1, cats.as_ptr()) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("unknown log categories [\"logNoSuchThing\"]")
    );
}

#[test]
fn forbidden_values_are_errors() {
    let h = Host::running();
    assert_eq!(h.set(U, f64::NAN), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("'u' (value reference 7): NaN is invalid, expected a finite number")
    );

    let h = Host::new();
    assert_eq!(h.set(A, -1.0), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("expected a value in [0e0, inf]")
    );

    let h = Host::new();
    let v: c_int = 11;
    assert_eq!(
        unsafe { fmi2SetInteger(h.c, &N, 1, &v) },
        fmi2Status::fmi2Error
    );
    assert!(h.last(fmi2Status::fmi2Error).contains("'n': 11 is outside"));
}

#[test]
fn variables_are_settable_only_when_the_standard_allows() {
    let h = Host::running();
    assert_eq!(h.set(Y, 1.0), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("'y' (causality Output")
    );

    let h = Host::running();
    assert_eq!(
        h.set(A, 1.0),
        fmi2Status::fmi2Error,
        "a fixed parameter after initialization"
    );
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("cannot be set in state 'step complete'")
    );

    let h = Host::running();
    assert_eq!(h.set(H_MAX, 1.0), fmi2Status::fmi2OK, "a tunable parameter");
    assert_eq!(h.set(U, 1.0), fmi2Status::fmi2OK, "an input");
}

#[test]
fn integer_boolean_and_string_values_round_trip() {
    let h = Host::new();
    let (n, flag) = (7 as c_int, fmi2True);
    let label = c"world";
    unsafe {
        assert_eq!(fmi2SetInteger(h.c, &N, 1, &n), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetBoolean(h.c, &FLAG, 1, &flag), fmi2Status::fmi2OK);
        assert_eq!(
            fmi2SetString(h.c, &LABEL, 1, &label.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2Status::fmi2OK);
        let (mut n, mut flag, mut s) = (0 as c_int, fmi2False, std::ptr::null());
        assert_eq!(fmi2GetInteger(h.c, &N, 1, &mut n), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetBoolean(h.c, &FLAG, 1, &mut flag), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetString(h.c, &LABEL, 1, &mut s), fmi2Status::fmi2OK);
        assert_eq!((n, flag, CStr::from_ptr(s)), (7, fmi2True, c"world"));
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_or_type() {
    let h = Host::try_new(c"{00000000-0000-0000-0000-000000000000}", 1);
    assert!(h.c.is_null());
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("does not match this FMU's GUID")
    );
    let h = Host::try_new(&guid(), 0);
    assert!(h.c.is_null());
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("supports only co-simulation")
    );
}

#[test]
fn a_panic_becomes_fatal_and_is_logged() {
    let h = Host::running();
    assert_eq!(h.set(U, 13.0), fmi2Status::fmi2Fatal);
    assert!(
        h.last(fmi2Status::fmi2Fatal)
            .contains("internal error (panic): deliberate bug")
    );
    assert_eq!(h.step(0.0, 0.1), fmi2Status::fmi2Fatal);
}

/// Steps `n` times from `t` with a varying step size and returns the outputs after each step.
fn trajectory(h: &Host, mut t: f64, n: usize) -> Vec<u64> {
    (0..n)
        .map(|i| {
            assert_eq!(h.set(U, (i as f64).sin()), fmi2Status::fmi2OK);
            let dt = 0.05 + 0.01 * (i % 3) as f64;
            assert_eq!(h.step(t, dt), fmi2Status::fmi2OK);
            t += dt;
            h.get(Y).to_bits()
        })
        .collect()
}

#[test]
fn state_round_trip_is_bit_identical() {
    let h = Host::running();
    let t0 = {
        let _ = trajectory(&h, 0.0, 5);
        0.05 + 0.06 + 0.07 + 0.05 + 0.06
    };
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2GetFMUstate(h.c, &mut state) },
        fmi2Status::fmi2OK
    );
    let first = trajectory(&h, t0, 20);
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2Status::fmi2OK);
    let again = trajectory(&h, t0, 20);
    assert_eq!(first, again);

    // Through serialization, into another instance.
    let mut size = 0usize;
    unsafe {
        assert_eq!(
            fmi2SerializedFMUstateSize(h.c, state, &mut size),
            fmi2Status::fmi2OK
        )
    };
    let mut bytes = vec![0 as c_char; size];
    unsafe {
        assert_eq!(
            fmi2SerializeFMUstate(h.c, state, bytes.as_mut_ptr(), size),
            fmi2Status::fmi2OK
        )
    };
    let other = Host::running();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(other.c, restored), fmi2Status::fmi2OK);
    }
    assert_eq!(trajectory(&other, t0, 20), first);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(h.c, &mut state), fmi2Status::fmi2OK);
        assert!(state.is_null());
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

#[test]
fn a_rejected_step_is_a_discard_and_can_be_retried_from_a_state() {
    let h = Host::running();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe { fmi2GetFMUstate(h.c, &mut state) };
    assert_eq!(h.step(0.0, 0.1), fmi2Status::fmi2OK);
    assert_eq!(h.step(0.1, 1.0), fmi2Status::fmi2Discard);
    assert!(
        h.log()
            .last()
            .unwrap()
            .2
            .contains("step rejected at t = 1e-1 s: step 1 s exceeds h_max")
    );
    let (mut last, mut terminated) = (f64::NAN, fmi2True);
    unsafe {
        assert_eq!(
            fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut last),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut terminated),
            fmi2Status::fmi2OK
        );
    }
    assert_eq!((last, terminated), (0.1, fmi2False));
    assert_eq!(
        h.step(0.1, 0.1),
        fmi2Status::fmi2Error,
        "no step after a discard"
    );
    // Roll back and go on with smaller steps.
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2Status::fmi2OK);
    assert_eq!(h.step(0.0, 0.5), fmi2Status::fmi2OK);
    unsafe { fmi2FreeFMUstate(h.c, &mut state) };
}

#[test]
fn the_model_can_ask_to_terminate() {
    // t_end is fixed: set it before initialization in a fresh instance.
    let h2 = Host::new();
    assert_eq!(h2.set(T_END, 0.2), fmi2Status::fmi2OK);
    unsafe {
        fmi2EnterInitializationMode(h2.c);
        fmi2ExitInitializationMode(h2.c);
    }
    assert_eq!(h2.step(0.0, 0.1), fmi2Status::fmi2OK);
    assert_eq!(h2.step(0.1, 0.1), fmi2Status::fmi2OK);
    assert_eq!(h2.step(0.2, 0.1), fmi2Status::fmi2Discard);
    let mut terminated = fmi2False;
    unsafe { fmi2GetBooleanStatus(h2.c, fmi2Terminated, &mut terminated) };
    assert_eq!(terminated, fmi2True);
    assert_eq!(unsafe { fmi2Terminate(h2.c) }, fmi2Status::fmi2OK);
}

#[test]
fn steps_must_start_at_the_fmu_time_and_be_positive() {
    let h = Host::running();
    assert_eq!(h.step(0.5, 0.1), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("does not match the FMU time")
    );
    let h = Host::running();
    assert_eq!(h.step(0.0, 0.0), fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("must be a positive finite number")
    );
}

#[test]
fn unsupported_functions_are_errors_with_a_reason() {
    let h = Host::running();
    let mut v = 0.0;
    let status = unsafe { fmi2GetDirectionalDerivative(h.c, &Y, 1, &U, 1, &1.0, &mut v) };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(
        h.last(fmi2Status::fmi2Error)
            .contains("providesDirectionalDerivative = false")
    );
    let h = Host::running();
    assert_eq!(unsafe { fmi2CancelStep(h.c) }, fmi2Status::fmi2Error);
    assert!(h.last(fmi2Status::fmi2Error).contains("never asynchronous"));
}
