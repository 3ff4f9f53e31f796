//! The fuzzer: random FMI 2.0 calls with random arguments against one FMU, each checked
//! against a reference model of the co-simulation state machine.
//!
//! The reference tracks, per instance, the state of FMI 2.0 section 4.2.4 (instantiated,
//! initialization mode, step complete, step failed, terminated, error), the FMU time, the
//! stop time and whether the model asked to terminate, and per FMU state handle and per
//! serialized state the same record at the moment it was taken. Each call is predicted as
//! - `Ok`: legal in the state, with valid arguments, and the outcome does not depend on the
//!   model (the FMU must answer OK or Warning);
//! - `Error`: illegal in the state, or invalid arguments (unknown or mistyped value
//!   reference, a variable not settable in this phase, NaN or out of its range, a NULL array
//!   of non-zero length, a state of another FMU, corrupted bytes, a step that does not start
//!   at the FMU time, ...): the FMU must answer `fmi2Error` *and* log a message with that
//!   status through the callback;
//! - `Judged`: legal, but the outcome is the model's (a step, the outputs after new inputs,
//!   the end of initialization): OK, Warning, `fmi2Discard` for a step (with a logged
//!   reason), or `fmi2Error` with a logged message.
//!
//! `fmi2Fatal` (what a caught panic becomes) is never expected, nor a status outside the
//! enumeration, nor a log message whose category is not declared or whose text is not a
//! plain printf format. The reference then follows the answer (an error enters the error
//! state, a discard the step-failed state), so that a call accepted in the wrong state is
//! caught at once.

use std::collections::VecDeque;
use std::ffi::{CStr, CString, c_char, c_int};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use metachron_fmi::types::{fmi2Component, fmi2FMUstate, fmi2String};

use crate::description::{Description, Kind, Phase};
use crate::host::{self, Api, Recorder};

/// One exported FMU and how to fuzz it.
#[derive(Debug, Clone, Copy)]
pub struct Target {
    /// The model identifier (and name of the checked-in model description).
    pub name: &'static str,
    /// The crate whose `cdylib` is the FMU binary.
    pub crate_name: &'static str,
    /// Its resources folder, relative to the workspace root.
    pub resources: &'static str,
    /// Another packaging of the same binary (resources folder, model identifier): its states
    /// must be refused.
    pub other: Option<(&'static str, &'static str)>,
    /// Scale of the weight of the calls that run the model's physics (legal steps, the end of
    /// initialization, outputs after new parameters, reset and instantiation): 1 for the
    /// test FMUs, smaller where one such call costs milliseconds.
    pub heavy: f64,
    /// Scale of the weight of the FMU-state calls (get, set, serialize, deserialize) and of
    /// the recovery from the error state by a saved state: 1 where copying the model is
    /// cheap, smaller where it copies megabytes.
    pub states: f64,
    /// Where an end of initialization, a step or a get of outputs that must be recomputed
    /// costs seconds: one end of initialization, at most this many legal steps per run
    /// (`METACHRON_FMI_FUZZ_STEPS` overrides it), none after a set call at the
    /// communication point, and no gets of stale outputs; after each heavy call the state is
    /// kept, so that the fuzzing goes on from it, and the calls at a communication point
    /// mostly draw valid arguments.
    pub heavy_budget: Option<u64>,
    /// Range of the step sizes of legal steps \[s\] (log-uniform).
    pub steps: (f64, f64),
    /// The outputs follow the inputs at once (direct feedthrough) and cost a solve: after a
    /// set of inputs at a communication point, or a model error, the next get or step
    /// recomputes them (a budgeted FMU then makes no get and no legal step).
    pub feedthrough: bool,
    /// A String parameter naming a folder that the FMU creates and writes into (the Asl's
    /// `snapshot_folder`): the run is sandboxed in a fresh temporary directory, and that
    /// parameter takes only paths inside it (`docs/fmus.md`, "The call fuzzer").
    pub folder: Option<&'static str>,
}

/// Every exported FMU (one packaging each; the other packaging supplies foreign states).
pub const TARGETS: [Target; 8] = [
    Target {
        name: "Oscillator",
        crate_name: "oscillator-fmu",
        resources: "examples/fmus/oscillator/resources",
        other: None,
        heavy: 1.0,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-6, 1.0),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Damper",
        crate_name: "damper-fmu",
        resources: "examples/fmus/damper/resources",
        other: None,
        heavy: 1.0,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-6, 1.0),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Counter",
        crate_name: "counter-fmu",
        resources: "examples/fmus/counter/resources",
        other: None,
        heavy: 1.0,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-6, 1.0),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Rft",
        crate_name: "rft-fmu",
        resources: "fmu/rft/resources/single",
        other: Some(("fmu/rft/resources/row8", "RftRow8")),
        heavy: 1.0,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-7, 1e-3),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Stokeslet",
        crate_name: "stokeslet-fmu",
        resources: "fmu/stokeslet/resources/single",
        other: Some(("fmu/stokeslet/resources/row8", "StokesletRow8")),
        heavy: 0.2,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-7, 1e-3),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Filament",
        crate_name: "filament-fmu",
        resources: "fmu/filament/resources/single",
        other: Some(("fmu/filament/resources/passive", "FilamentPassive")),
        heavy: 1.0,
        states: 1.0,
        heavy_budget: None,
        steps: (1e-8, 1e-5),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Axoneme",
        crate_name: "axoneme-fmu",
        resources: "fmu/axoneme/resources/single",
        other: Some(("fmu/axoneme/resources/row8", "AxonemeRow8")),
        heavy: 1.0,
        states: 0.01,
        heavy_budget: Some(20),
        steps: (1e-8, 1e-6),
        feedthrough: false,
        folder: None,
    },
    Target {
        name: "Asl",
        crate_name: "asl-fmu",
        resources: "fmu/asl/resources/single",
        other: None,
        heavy: 1.0,
        states: 1.0,
        heavy_budget: Some(3),
        steps: (1e-6, 1e-3),
        feedthrough: true,
        folder: Some("snapshot_folder"),
    },
];

/// The target of a model identifier.
pub fn target(name: &str) -> Option<&'static Target> {
    TARGETS.iter().find(|t| t.name.eq_ignore_ascii_case(name))
}

/// The workspace root (where `modelDescription/` and the resources are).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// What a run did.
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// FMI calls made.
    pub calls: u64,
    /// Wall time \[s\].
    pub seconds: f64,
    /// Calls predicted illegal or with invalid arguments (answered `fmi2Error` with a log).
    pub refused: u64,
    /// Legal calls answered OK or Warning.
    pub accepted: u64,
    /// Legal calls whose model answered `fmi2Discard`.
    pub discarded: u64,
    /// Legal calls whose model answered `fmi2Error` (with a log message).
    pub model_errors: u64,
    /// Legal steps completed.
    pub steps: u64,
    /// Instances created.
    pub instances: u64,
    /// Serialized states deserialized (good and corrupted).
    pub deserialized: u64,
    /// Calls made in each state of the reference (instantiated, initialization mode, step
    /// complete, step failed, terminated, error).
    pub by_state: [u64; 6],
    /// Per action of the fuzzer: name, times chosen, seconds spent.
    pub profile: Vec<(&'static str, u64, f64)>,
    /// Files the FMU wrote in the sandbox (see [`Target::folder`]).
    pub written: u64,
}

/// The fuzzer's actions (one or two FMI calls each), in the order of `Report::profile`.
pub const ACTIONS: [&str; 22] = [
    "get",
    "set",
    "setup experiment",
    "enter initialization",
    "setup experiment",
    "exit initialization",
    "terminate",
    "reset",
    "step",
    "get state",
    "set state",
    "free state",
    "serialize state",
    "deserialize state",
    "status",
    "unsupported",
    "debug logging",
    "bad instance",
    "bad instantiate",
    "platform, version",
    "cancel step",
    "new instance",
];

impl Report {
    /// Calls per second.
    pub fn rate(&self) -> f64 {
        self.calls as f64 / self.seconds.max(1e-9)
    }
}

/// The number of calls per FMU: `METACHRON_FMI_FUZZ_CALLS`, else `default`.
pub fn calls_from_env(default: u64) -> u64 {
    std::env::var("METACHRON_FMI_FUZZ_CALLS")
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
        .unwrap_or(default)
}

/// The seed: `METACHRON_FMI_FUZZ_SEED`, else a fixed one.
pub fn seed_from_env() -> u64 {
    std::env::var("METACHRON_FMI_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x5eed_f00d)
}

/// SplitMix64: small, fast, and the same sequence on every platform.
#[derive(Debug, Clone)]
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + self.unit() * (hi.ln() - lo.ln())).exp()
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// States of the FMI 2.0 co-simulation state machine (no asynchronous steps).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    I,
    Im,
    Sc,
    Sf,
    T,
    E,
}

/// The FMI functions, grouped by the states in which they may be called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum F {
    SetDebugLogging,
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DoStep,
    RealOrBooleanStatus,
}

/// The table of FMI 2.0 section 4.2.4 (co-simulation), written from the standard.
fn allowed(f: F, st: St) -> bool {
    use St::*;
    match f {
        F::SetDebugLogging | F::Reset | F::FmuState => true,
        F::SetupExperiment | F::EnterInit => st == I,
        F::ExitInit => st == Im,
        F::Terminate => matches!(st, Sc | Sf),
        F::Get => matches!(st, Im | Sc | Sf | T | E),
        F::Set => matches!(st, I | Im | Sc),
        F::DoStep => st == Sc,
        F::RealOrBooleanStatus => matches!(st, Sc | Sf | T),
    }
}

/// The reference's record of an instance (and of a saved state).
#[derive(Debug, Clone, Copy)]
struct Ref {
    st: St,
    /// The FMU time; unknown after a step answered `fmi2Error` (the model may or may not have
    /// advanced), which only a reset or a restored state ends.
    time: Option<f64>,
    stop: Option<f64>,
    /// `fmi2Terminated`; unknown after a discarded step (a rejection or the model's end).
    terminated: Option<bool>,
    /// Whether the model may recompute its outputs at the next get (heavy for the
    /// structural FMUs, which rebuild their equilibrium).
    stale: bool,
    /// A set call at this communication point (since the last step or restored state):
    /// a budgeted FMU takes no legal step then (with new inputs or tunable parameters one
    /// may take seconds to minutes).
    touched: bool,
}

impl Ref {
    fn new() -> Self {
        Self {
            st: St::I,
            time: Some(0.0),
            stop: None,
            terminated: Some(false),
            stale: true,
            touched: false,
        }
    }
}

/// What the reference predicts for a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Expect {
    Ok,
    Error,
    /// The model decides; `fmi2Discard` allowed when `discard`.
    Judged {
        discard: bool,
    },
}

/// The answer, checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Answer {
    Ok,
    Discard,
    Error,
}

struct Inst {
    c: fmi2Component,
    rec: Box<Recorder>,
    r: Ref,
}

struct Handle {
    ptr: fmi2FMUstate,
    snap: Ref,
    /// Never freed or overwritten: a state of a budgeted FMU after a heavy call (the first
    /// communication point, each legal step), which the fuzzing returns to.
    kept: bool,
}

struct Bytes {
    data: Vec<u8>,
    snap: Ref,
}

/// An instance of another packaging or another FMU, with a state and its serialized form.
struct Foreign {
    api: &'static Api,
    c: fmi2Component,
    _rec: Box<Recorder>,
    state: fmi2FMUstate,
    bytes: Vec<u8>,
    guid: CString,
}

const LOG_CATEGORIES: [&CStr; 6] = [
    c"logEvents",
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
    c"logCalls",
];

/// Instantiates with valid arguments and takes a state and its serialized form (used for the
/// foreign instances, outside the fuzzed sequence).
fn foreign(api: &'static Api, resources: &Path, guid: &str) -> Result<Foreign, String> {
    let rec = Box::new(Recorder::default());
    let functions = host::callbacks(&rec);
    let uri = file_uri(resources)?;
    let guid = CString::new(guid).map_err(|e| e.to_string())?;
    // SAFETY: valid arguments; the recorder outlives the instance (freed in `Drop`).
    let c = unsafe {
        (api.instantiate)(
            c"foreign".as_ptr(),
            1,
            guid.as_ptr(),
            uri.as_ptr(),
            &functions,
            0,
            0,
        )
    };
    if c.is_null() {
        return Err(format!(
            "{}: fmi2Instantiate failed: {}",
            api.path.display(),
            rec.last_message()
        ));
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: a live instance, valid out-pointers, a buffer of the reported size.
    let bytes = unsafe {
        if (api.get_fmu_state)(c, &mut state) != 0
            || (api.serialized_fmu_state_size)(c, state, &mut size) != 0
        {
            return Err(format!("foreign state: {}", rec.last_message()));
        }
        let mut bytes = vec![0u8; size];
        if (api.serialize_fmu_state)(c, state, bytes.as_mut_ptr().cast(), size) != 0 {
            return Err(format!("foreign state: {}", rec.last_message()));
        }
        bytes
    };
    Ok(Foreign {
        api,
        c,
        _rec: rec,
        state,
        bytes,
        guid,
    })
}

impl Drop for Foreign {
    fn drop(&mut self) {
        // SAFETY: the instance and its state are live and freed once.
        unsafe {
            (self.api.free_fmu_state)(self.c, &mut self.state);
            (self.api.free_instance)(self.c);
        }
    }
}

fn file_uri(dir: &Path) -> Result<CString, String> {
    let dir = dir
        .canonicalize()
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    CString::new(format!("file://{}", dir.display())).map_err(|e| e.to_string())
}

fn read_description(name: &str) -> Result<Description, String> {
    let path = workspace_root().join(format!("modelDescription/{name}.xml"));
    let xml = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Description::parse(&xml).map_err(|e| format!("{}: {e}", path.display()))
}

/// A hang guard: aborts the process when no call completed for `limit`.
struct Watchdog {
    done: Arc<AtomicBool>,
}

impl Watchdog {
    fn start(name: &'static str, progress: Arc<AtomicU64>, limit: Duration) -> Self {
        let done = Arc::new(AtomicBool::new(false));
        let flag = done.clone();
        std::thread::spawn(move || {
            let mut last = progress.load(Ordering::Relaxed);
            let mut since = Instant::now();
            while !flag.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(100));
                let now = progress.load(Ordering::Relaxed);
                if now != last {
                    last = now;
                    since = Instant::now();
                } else if since.elapsed() > limit {
                    eprintln!("fmi-fuzz {name}: call {now} has not returned after {limit:?}: hang");
                    std::process::abort();
                }
            }
        });
        Self { done }
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.done.store(true, Ordering::Relaxed);
    }
}

/// What a step with a value of the folder parameter does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FolderOutcome {
    /// Nothing to write (the empty string: no snapshots).
    Off,
    /// Creates the folder and writes into it.
    Writes,
    /// Cannot create the folder: the step must fail with a logged error, writing nothing.
    Fails,
}

/// The values of a folder parameter and what a first step with each does.
type FolderValues = Vec<(Vec<u8>, FolderOutcome)>;

/// The working directory is the process's: one sandboxed run at a time.
static WORKING_DIRECTORY: Mutex<()> = Mutex::new(());

/// The sandbox of an FMU that writes files ([`Target::folder`]): a fresh temporary
/// directory that is the process's working directory while the FMU is fuzzed (relative
/// folders land in it; the other FMUs, fuzzed beside it in the test, use absolute paths
/// only), with a regular file `file` in it. The folder parameter takes only values inside
/// it ([`Sandbox::values`]), so that nothing is written outside; after the run the listing
/// of the directory the run started in must be unchanged.
struct Sandbox {
    dir: PathBuf,
    cwd: PathBuf,
    before: Vec<(std::ffi::OsString, bool, u64)>,
    _lock: MutexGuard<'static, ()>,
}

/// Name, folder or not, and size of each entry of a directory, sorted.
fn listing(dir: &Path) -> Result<Vec<(std::ffi::OsString, bool, u64)>, String> {
    let error = |e: std::io::Error| format!("{}: {e}", dir.display());
    let mut entries = Vec::new();
    for entry in std::fs::read_dir(dir).map_err(error)? {
        let entry = entry.map_err(error)?;
        let meta = std::fs::symlink_metadata(entry.path()).map_err(error)?;
        let size = if meta.is_dir() { 0 } else { meta.len() };
        entries.push((entry.file_name(), meta.is_dir(), size));
    }
    entries.sort();
    Ok(entries)
}

/// Regular files under a directory, recursively.
fn files_under(dir: &Path) -> u64 {
    std::fs::read_dir(dir).map_or(0, |entries| {
        entries
            .flatten()
            .map(|e| match std::fs::symlink_metadata(e.path()) {
                Ok(m) if m.is_dir() => files_under(&e.path()),
                Ok(m) if m.is_file() => 1,
                _ => 0,
            })
            .sum()
    })
}

impl Sandbox {
    fn enter(name: &str) -> Result<Self, String> {
        let lock = WORKING_DIRECTORY
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let cwd = std::env::current_dir().map_err(|e| format!("working directory: {e}"))?;
        let before = listing(&cwd)?;
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        let dir = std::env::temp_dir().join(format!(
            "metachron-fmi-fuzz-{name}-{}-{nanos}",
            std::process::id()
        ));
        let error = |e: std::io::Error| format!("sandbox {}: {e}", dir.display());
        std::fs::create_dir(&dir).map_err(error)?;
        let dir = dir.canonicalize().map_err(error)?;
        std::fs::write(dir.join("file"), b"a file, not a folder\n").map_err(error)?;
        std::env::set_current_dir(&dir).map_err(error)?;
        Ok(Self {
            dir,
            cwd,
            before,
            _lock: lock,
        })
    }

    /// The values of the folder parameter: inside the sandbox, relative and absolute, with
    /// bytes that are not UTF-8, and hostile ones that cannot be made (the folder or its
    /// parent a file, a name of 10,000 bytes, printf conversions in the message). Not
    /// among them: absolute paths outside the sandbox and `..` that leaves it (the FMU
    /// would rightly write there).
    fn values(&self) -> Result<FolderValues, String> {
        use FolderOutcome::*;
        let dir = self
            .dir
            .to_str()
            .ok_or_else(|| format!("sandbox {} is not UTF-8", self.dir.display()))?;
        Ok(vec![
            (Vec::new(), Off),
            (b"snapshots".to_vec(), Writes),
            (format!("{dir}/absolute/snapshots").into_bytes(), Writes),
            (b"snap\xff\xfe\x80".to_vec(), Writes),
            (b"file".to_vec(), Fails),
            (format!("{dir}/file/snapshots").into_bytes(), Fails),
            (format!("{dir}/file/100% %s %n").into_bytes(), Fails),
            (vec![b'x'; 10_000], Fails),
        ])
    }

    /// Back to the working directory the run started in; the files written in the sandbox,
    /// or what changed outside it.
    fn leave(self) -> Result<u64, String> {
        std::env::set_current_dir(&self.cwd)
            .map_err(|e| format!("back to {}: {e}", self.cwd.display()))?;
        let after = listing(&self.cwd)?;
        if after != self.before {
            let added: Vec<_> = after.iter().filter(|e| !self.before.contains(e)).collect();
            let removed: Vec<_> = self.before.iter().filter(|e| !after.contains(e)).collect();
            return Err(format!(
                "the working directory {} changed during the sandboxed run: new or changed \
                 {added:?}, gone {removed:?}",
                self.cwd.display()
            ));
        }
        let file = std::fs::read(self.dir.join("file")).unwrap_or_default();
        if file != b"a file, not a folder\n" {
            return Err(format!("{}/file was changed", self.dir.display()));
        }
        let written = files_under(&self.dir) - 1;
        let _ = std::fs::remove_dir_all(&self.dir);
        Ok(written)
    }
}

/// The fuzzer of one FMU.
struct Fuzzer {
    target: &'static Target,
    api: &'static Api,
    d: Description,
    rng: Rng,
    uri: CString,
    other_uri: Option<CString>,
    guid: CString,
    insts: [Option<Inst>; 2],
    handles: Vec<Handle>,
    bytes: Vec<Bytes>,
    other_config: Option<Foreign>,
    other_fmu: Foreign,
    by_kind: [Vec<u32>; 4],
    report: Report,
    progress: Arc<AtomicU64>,
    recent: VecDeque<String>,
    trace: bool,
    recovering: bool,
    /// Print the messages of the model's errors (`METACHRON_FMI_FUZZ_SHOW_MODEL`).
    show_model: bool,
    /// Heavy calls left (see [`Target::heavy_budget`]).
    heavy_left: u64,
    /// Ends of initialization left (none after the first where a budget is set).
    init_left: u64,
    /// Save the state at the next iteration (after a heavy call).
    capture: bool,
    /// The value reference of [`Target::folder`] and the values it takes.
    folder: Option<(u32, FolderValues)>,
    /// This call draws valid arguments (at a communication point of a budgeted FMU, where
    /// every way back costs a restored state: see `fuzz`).
    careful: bool,
}

/// Fuzzes `target` with `calls` calls from `seed`; an error describes the first failure.
pub fn run(target: &'static Target, calls: u64, seed: u64) -> Result<Report, String> {
    let d = read_description(target.name)?;
    let api = host::load(&host::library_path(target.crate_name)?)?;
    let root = workspace_root();
    let (other_config, other_uri) = match target.other {
        Some((resources, name)) => {
            let od = read_description(name)?;
            (
                Some(foreign(api, &root.join(resources), &od.guid)?),
                Some(file_uri(&root.join(resources))?),
            )
        }
        None => (None, None),
    };
    let other = if target.name == "Counter" {
        &TARGETS[0]
    } else {
        &TARGETS[2]
    };
    let other_fmu = foreign(
        host::load(&host::library_path(other.crate_name)?)?,
        &root.join(other.resources),
        &read_description(other.name)?.guid,
    )?;
    let mut by_kind: [Vec<u32>; 4] = Default::default();
    for v in &d.vars {
        by_kind[Kind::ALL.iter().position(|k| *k == v.kind).unwrap_or(0)].push(v.vr);
    }
    let progress = Arc::new(AtomicU64::new(0));
    let hang = std::env::var("METACHRON_FMI_FUZZ_HANG_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(120);
    let _watchdog = Watchdog::start(target.name, progress.clone(), Duration::from_secs(hang));
    let sandbox = match target.folder {
        Some(_) => Some(Sandbox::enter(target.name)?),
        None => None,
    };
    let folder = match (target.folder, &sandbox) {
        (Some(name), Some(sandbox)) => {
            let vr = d
                .vars
                .iter()
                .find(|v| v.name == name && v.kind == Kind::String)
                .ok_or_else(|| format!("{}: no String variable {name}", target.name))?
                .vr;
            Some((vr, sandbox.values()?))
        }
        _ => None,
    };
    let mut seed_mix = Rng(seed);
    for b in target.name.bytes() {
        seed_mix.0 ^= u64::from(b);
        seed_mix.next();
    }
    let mut f = Fuzzer {
        target,
        api,
        uri: file_uri(&root.join(target.resources))?,
        guid: CString::new(d.guid.clone()).map_err(|e| e.to_string())?,
        d,
        rng: seed_mix,
        other_uri,
        insts: [None, None],
        handles: Vec::new(),
        bytes: Vec::new(),
        other_config,
        other_fmu,
        by_kind,
        report: Report {
            profile: ACTIONS.iter().map(|a| (*a, 0, 0.0)).collect(),
            ..Report::default()
        },
        progress,
        recent: VecDeque::new(),
        trace: std::env::var_os("METACHRON_FMI_FUZZ_TRACE").is_some(),
        recovering: false,
        show_model: std::env::var_os("METACHRON_FMI_FUZZ_SHOW_MODEL").is_some(),
        heavy_left: std::env::var("METACHRON_FMI_FUZZ_STEPS")
            .ok()
            .and_then(|s| s.parse().ok())
            .or(target.heavy_budget)
            .unwrap_or(u64::MAX),
        capture: false,
        init_left: u64::MAX,
        folder,
        careful: false,
    };
    // SAFETY: the fuzzer passes only honest buffers and live (or NULL) pointers.
    let start = Instant::now();
    let result = unsafe { f.fuzz(calls) };
    f.report.seconds = start.elapsed().as_secs_f64();
    // SAFETY: as above.
    unsafe { f.cleanup() };
    let result = match sandbox.map(Sandbox::leave) {
        Some(Ok(written)) => {
            f.report.written = written;
            result
        }
        Some(Err(e)) => result.and(Err(e)),
        None => result,
    };
    result.map_err(|e| {
        let recent: Vec<&String> = f.recent.iter().collect();
        format!(
            "{} (seed {seed}, call {}): {e}\nlast calls, oldest first:\n  {}",
            target.name,
            f.report.calls,
            recent
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join("\n  ")
        )
    })?;
    Ok(f.report)
}

/// Values of a kind for one set call, with whether each is valid for its variable.
enum Values {
    Real(Vec<f64>),
    Integer(Vec<c_int>),
    Boolean(Vec<c_int>),
    String(Vec<Option<CString>>),
}

impl Fuzzer {
    fn note(&mut self, text: impl FnOnce() -> String) {
        self.report.calls += 1;
        self.progress.store(self.report.calls, Ordering::Relaxed);
        if self.trace {
            eprintln!("{}", text());
        }
        if self.recent.len() == 24 {
            self.recent.pop_front();
        }
        // A cheap record of the call; the full text only when tracing.
        if self.trace || self.recent.len() < 24 {
            self.recent.push_back(String::new());
        }
    }

    /// Checks an answer of instance `slot` against the prediction and updates the reference.
    fn check(
        &mut self,
        slot: usize,
        call: &str,
        expect: Expect,
        status: c_int,
        before: (usize, usize),
    ) -> Result<Answer, String> {
        let inst = self.insts[slot].as_mut().ok_or("no instance")?;
        let rec = &inst.rec;
        let state = inst.r.st;
        self.report.by_state[state as usize] += 1;
        if let Some(last) = self.recent.back_mut() {
            *last = format!("{call} in {state:?} -> {status} (expected {expect:?})");
        }
        if rec.malformed.load(Ordering::Relaxed) > 0 {
            return Err(format!(
                "{call}: malformed log message {:?}",
                rec.last_malformed
                    .lock()
                    .map(|s| s.clone())
                    .unwrap_or_default()
            ));
        }
        let logged_error = rec.errors() > before.0;
        let logged_discard = rec.discards() > before.1;
        let answer = match (status, expect) {
            (0 | 1, Expect::Ok | Expect::Judged { .. }) => Answer::Ok,
            (2, Expect::Judged { discard: true }) if logged_discard => Answer::Discard,
            (3, Expect::Error | Expect::Judged { .. }) if logged_error => Answer::Error,
            _ => {
                let why = match status {
                    3 if !logged_error => "fmi2Error without a log message".to_owned(),
                    2 if !logged_discard => "fmi2Discard without a log message".to_owned(),
                    4 => "fmi2Fatal (a panic or an unusable instance)".to_owned(),
                    s @ (0..=3) => format!("status {s}"),
                    s => format!("status {s}, not an fmi2Status of this call"),
                };
                return Err(format!(
                    "{call} in state {state:?}: expected {expect:?}, got {why}; last log \
                     message: {}",
                    rec.last_message()
                ));
            }
        };
        match (answer, expect) {
            (Answer::Ok, _) => self.report.accepted += 1,
            (Answer::Discard, _) => {
                self.report.discarded += 1;
                inst.r.st = St::Sf;
            }
            (Answer::Error, Expect::Error) => {
                self.report.refused += 1;
                inst.r.st = St::E;
            }
            (Answer::Error, _) => {
                if self.show_model {
                    eprintln!("model error: {call} in {state:?}: {}", rec.last_message());
                }
                self.report.model_errors += 1;
                inst.r.st = St::E;
                inst.r.stale |= self.target.feedthrough;
            }
        }
        Ok(answer)
    }

    fn counts(&self, slot: usize) -> (usize, usize) {
        self.insts[slot]
            .as_ref()
            .map_or((0, 0), |i| (i.rec.errors(), i.rec.discards()))
    }

    fn live_slot(&mut self) -> Option<usize> {
        let live: Vec<usize> = (0..2).filter(|&i| self.insts[i].is_some()).collect();
        match live.len() {
            0 => None,
            1 => Some(live[0]),
            _ => Some(if self.rng.chance(0.8) { 0 } else { 1 }),
        }
    }

    unsafe fn fuzz(&mut self, calls: u64) -> Result<(), String> {
        // SAFETY: (for the whole function) see `run`.
        unsafe {
            let folders = self.folder.as_ref().map_or(0, |f| f.1.len());
            let budgeted = self.target.heavy_budget.is_some();
            for k in (0..folders).filter(|&k| !(budgeted && k == 1)) {
                // a step with each value of the folder parameter, from the start values
                // (the second, below, for a budgeted FMU)
                self.folder_init(1, k)?;
                self.folder_step(1, k)?;
            }
            self.free_instance(1);
            if budgeted {
                // the one end of initialization of a budgeted FMU, from its start values,
                // and the state at the first communication point that the fuzzing returns to
                if folders > 1 {
                    // with snapshots into the sandbox; then a step that writes them
                    self.folder_init(0, 1)?;
                    self.get_state(0, true)?;
                    self.folder_step(0, 1)?;
                    self.capture = true;
                } else {
                    self.instantiate(0, true)?;
                    self.simple(0, "fmi2EnterInitializationMode")?;
                    self.simple(0, "fmi2ExitInitializationMode")?;
                    self.get_state(0, true)?;
                }
                self.init_left = 0;
            }
            while self.report.calls < calls {
                self.careful = false;
                let Some(slot) = self.live_slot() else {
                    self.instantiate(0, true)?;
                    continue;
                };
                let r = self.insts[slot]
                    .as_ref()
                    .map(|i| i.r)
                    .ok_or("no instance")?;
                // leave the error and terminated states by a saved state or a reset
                if matches!(r.st, St::E | St::T) && self.rng.chance(0.5 * self.target.states) {
                    let good = self
                        .handles
                        .iter()
                        .any(|h| !matches!(h.snap.st, St::E | St::T));
                    if good && self.rng.chance(0.8) {
                        self.recovering = true;
                        self.set_state(slot, true)?;
                    } else {
                        self.reset(slot)?;
                    }
                    continue;
                }
                if self.capture {
                    self.capture = false;
                    self.get_state(slot, true)?;
                    continue;
                }
                let budget_left = self.heavy_left > 0;
                let heavy = if budget_left { self.target.heavy } else { 0.0 };
                let states = self.target.states;
                // with a budget, the budget is for steps and ends of initialization
                let budgeted = self.target.heavy_budget.is_some();
                let get_weight = if r.stale && allowed(F::Get, r.st) {
                    if budgeted { 0.0 } else { 8.0 * heavy }
                } else {
                    8.0
                };
                // At a communication point of a budgeted FMU, most calls draw valid
                // arguments and the calls that are refused there are left out: the error
                // state is left only by a restored state, so that each serves many calls.
                self.careful = budgeted && r.st == St::Sc && self.rng.chance(0.8);
                let refused_here = if self.careful { 0.0 } else { 1.0 };
                let weights = [
                    (get_weight, 0),
                    (8.0, 1),
                    (1.5 * refused_here, 2),
                    (
                        (0.8 + if r.st == St::I { 2.0 } else { 0.0 }) * refused_here,
                        3,
                    ),
                    (
                        (0.8 + if r.st == St::I { 2.0 } else { 0.0 }) * refused_here,
                        4,
                    ),
                    (
                        if r.st == St::Im {
                            3.0 * heavy
                        } else {
                            0.8 * refused_here
                        },
                        5,
                    ),
                    (if self.careful { 0.1 } else { 0.6 }, 6),
                    (0.3 * heavy * states, 7),
                    (
                        match r.st {
                            St::Sc if self.careful && (!budget_left || r.touched) => 0.0,
                            St::Sc => 3.0,
                            _ => 1.0,
                        },
                        8,
                    ),
                    (2.5 * states, 9),
                    (2.0 * states, 10),
                    (1.5, 11),
                    (1.0 * states, 12),
                    (1.0 * states, 13),
                    (1.5, 14),
                    (1.0 * refused_here, 15),
                    (0.6, 16),
                    (0.8, 17),
                    (0.01 * states.sqrt(), 18),
                    (0.5, 19),
                    (0.3 * refused_here, 20),
                    (0.005 * heavy.sqrt(), 21),
                ];
                let total: f64 = weights.iter().map(|w| w.0).sum();
                let mut x = self.rng.unit() * total;
                let mut action = 0;
                for (w, a) in weights {
                    if x < w {
                        action = a;
                        break;
                    }
                    x -= w;
                }
                let started = Instant::now();
                if action == 5 && r.st == St::Im && self.target.heavy_budget.is_some() {
                    if self.init_left == 0 {
                        continue;
                    }
                    self.init_left -= 1;
                    self.capture = true;
                }
                match action {
                    0 => self.get(slot)?,
                    1 => self.set(slot)?,
                    2 => self.setup_experiment(slot)?,
                    3 => self.simple(slot, "fmi2EnterInitializationMode")?,
                    4 => self.setup_experiment(slot)?,
                    5 => self.simple(slot, "fmi2ExitInitializationMode")?,
                    6 => self.simple(slot, "fmi2Terminate")?,
                    7 => self.reset(slot)?,
                    8 => self.do_step(slot)?,
                    9 => self.get_state(slot, false)?,
                    10 => {
                        let own = self.rng.chance(0.7);
                        self.set_state(slot, own)?;
                    }
                    11 => self.free_state(slot)?,
                    12 => self.serialize(slot)?,
                    13 => self.deserialize(slot)?,
                    14 => self.status(slot)?,
                    15 => self.unsupported(slot)?,
                    16 => self.debug_logging(slot)?,
                    17 => self.bad_component()?,
                    18 => self.instantiate(slot, false)?,
                    19 => self.platform()?,
                    20 => self.simple(slot, "fmi2CancelStep")?,
                    _ => {
                        self.free_instance(slot);
                        self.instantiate(slot, true)?;
                    }
                }
                if started.elapsed().as_secs_f64() > 0.005
                    && std::env::var_os("FUZZ_SLOW").is_some()
                {
                    eprintln!(
                        "slow {:.3} {} {:?} {:?}",
                        started.elapsed().as_secs_f64(),
                        ACTIONS[action],
                        r.st,
                        self.recent.back()
                    );
                }
                self.report.profile[action].1 += 1;
                self.report.profile[action].2 += started.elapsed().as_secs_f64();
            }
            Ok(())
        }
    }

    /// A new instance with the `k`-th value of the folder parameter, initialized from its
    /// start values (cheap: the cilia rest).
    unsafe fn folder_init(&mut self, slot: usize, k: usize) -> Result<(), String> {
        let (vr, value) = match &self.folder {
            Some((vr, values)) => (*vr, values[k].0.clone()),
            None => return Err("no folder parameter".into()),
        };
        // SAFETY: (for the whole function) see `run`.
        unsafe {
            self.instantiate(slot, true)?;
            let c = self.insts[slot].as_ref().ok_or("no instance")?.c;
            let value = CString::new(value).map_err(|e| e.to_string())?;
            let (vrs, values) = ([vr], [value.as_ptr()]);
            let before = self.counts(slot);
            self.note(|| format!("fmi2SetString({slot}, folder {k})"));
            let status = (self.api.set_string)(c, vrs.as_ptr(), 1, values.as_ptr());
            self.check(slot, "fmi2SetString", Expect::Ok, status, before)?;
            self.simple(slot, "fmi2EnterInitializationMode")?;
            self.simple(slot, "fmi2ExitInitializationMode")?;
        }
        match self.insts[slot].as_ref().map(|i| i.r.st) {
            Some(St::Sc) => Ok(()),
            st => Err(format!(
                "folder {k}: the end of initialization from the start values failed ({st:?})"
            )),
        }
    }

    /// The first step with the `k`-th value of the folder parameter: it writes the
    /// snapshot into the sandbox, or fails with a logged error.
    unsafe fn folder_step(&mut self, slot: usize, k: usize) -> Result<(), String> {
        let (value, outcome) = match &self.folder {
            Some((_, values)) => values[k].clone(),
            None => return Err("no folder parameter".into()),
        };
        let c = self.insts[slot].as_ref().ok_or("no instance")?.c;
        let folder = PathBuf::from(String::from_utf8_lossy(&value).into_owned());
        let files_before = files_under(&folder);
        let expect = ok_if(outcome != FolderOutcome::Fails);
        let before = self.counts(slot);
        let (time, h) = (self.insts[slot].as_ref().and_then(|i| i.r.time), 1e-4);
        self.note(|| format!("fmi2DoStep({slot}, folder {k}, {outcome:?})"));
        // SAFETY: a live instance.
        let status = unsafe { (self.api.do_step)(c, time.unwrap_or(0.0), h, 1) };
        if self.check(slot, "fmi2DoStep", expect, status, before)? == Answer::Ok {
            let inst = self.insts[slot].as_mut().ok_or("no instance")?;
            inst.r.time = time.map(|t| t + h);
            inst.r.stale = false;
            self.report.steps += 1;
        }
        let written = files_under(&folder) - files_before.min(files_under(&folder));
        match outcome {
            FolderOutcome::Writes if written == 0 => Err(format!(
                "folder {k}: a step with snapshots on wrote nothing into {}",
                folder.display()
            )),
            FolderOutcome::Off | FolderOutcome::Fails if written > 0 => Err(format!(
                "folder {k} ({outcome:?}): the step wrote {written} files"
            )),
            _ => Ok(()),
        }
    }

    unsafe fn cleanup(&mut self) {
        // SAFETY: every handle is live and freed once, through a live instance of its FMU.
        unsafe {
            if self.insts.iter().all(Option::is_none) {
                let _ = self.instantiate(0, true);
            }
            if let Some(inst) = self.insts.iter().flatten().next() {
                for mut h in std::mem::take(&mut self.handles) {
                    (self.api.free_fmu_state)(inst.c, &mut h.ptr);
                }
            }
            for slot in 0..2 {
                self.free_instance(slot);
            }
        }
    }

    fn free_instance(&mut self, slot: usize) {
        if let Some(inst) = self.insts[slot].take() {
            self.note(|| format!("fmi2FreeInstance({slot})"));
            // SAFETY: a live instance, freed once; its recorder is dropped after.
            unsafe { (self.api.free_instance)(inst.c) };
        }
    }

    fn platform(&mut self) -> Result<(), String> {
        self.note(|| "fmi2GetTypesPlatform, fmi2GetVersion".into());
        // SAFETY: no arguments; the strings are static in the library.
        let (p, v) = unsafe {
            (
                CStr::from_ptr((self.api.get_types_platform)()),
                CStr::from_ptr((self.api.get_version)()),
            )
        };
        if (p.to_bytes(), v.to_bytes()) != (&b"default"[..], &b"2.0"[..]) {
            return Err(format!("fmi2GetTypesPlatform {p:?}, fmi2GetVersion {v:?}"));
        }
        self.report.accepted += 1;
        Ok(())
    }

    /// `fmi2Instantiate`, with valid arguments (`good`) or with one of them wrong.
    unsafe fn instantiate(&mut self, slot: usize, good: bool) -> Result<(), String> {
        let rec = Box::new(Recorder::default());
        let functions = host::callbacks(&rec);
        let wrong_guid = c"{00000000-0000-0000-0000-000000000000}";
        let variant = if good { 0 } else { 1 + self.rng.below(10) };
        let mut name: *const c_char = c"fuzzed".as_ptr();
        let mut fmu_type = 1;
        let mut guid = self.guid.as_ptr();
        let mut uri = self.uri.as_ptr();
        let mut fns: *const _ = &functions;
        match variant {
            0 => {}
            1 => name = std::ptr::null(),
            2 => name = c"".as_ptr(),
            3 => fmu_type = *self.rng.pick(&[0, 2, -1, 7]),
            4 => guid = std::ptr::null(),
            5 => guid = wrong_guid.as_ptr(),
            6 => uri = std::ptr::null(),
            7 => {
                uri = *self.rng.pick(&[
                    c"not a uri".as_ptr(),
                    c"http://example.invalid/resources".as_ptr(),
                    c"file:///nonexistent/metachron/resources".as_ptr(),
                    c"".as_ptr(),
                ])
            }
            8 => match &self.other_uri {
                Some(other) => uri = other.as_ptr(),
                None => guid = wrong_guid.as_ptr(),
            },
            9 => fns = std::ptr::null(),
            _ => guid = self.other_fmu.guid.as_ptr(),
        }
        let (visible, logging) = (self.rng.below(2) as c_int, self.rng.below(2) as c_int);
        self.note(|| format!("fmi2Instantiate(variant {variant})"));
        // SAFETY: every pointer is NULL or a live NUL-terminated string / callback struct.
        let c = unsafe { (self.api.instantiate)(name, fmu_type, guid, uri, fns, visible, logging) };
        if let Some(last) = self.recent.back_mut() {
            *last = format!("fmi2Instantiate variant {variant} -> {c:?}");
        }
        if good {
            if c.is_null() {
                return Err(format!(
                    "fmi2Instantiate with valid arguments returned NULL: {}",
                    rec.last_message()
                ));
            }
            self.free_instance(slot);
            self.insts[slot] = Some(Inst {
                c,
                rec,
                r: Ref::new(),
            });
            self.report.instances += 1;
            return Ok(());
        }
        if !c.is_null() {
            // SAFETY: the instance just created.
            unsafe { (self.api.free_instance)(c) };
            return Err(format!(
                "fmi2Instantiate accepted invalid arguments (variant {variant})"
            ));
        }
        // without callbacks there is no logger to tell
        if variant != 9 && rec.errors() == 0 {
            return Err(format!(
                "fmi2Instantiate refused variant {variant} without a log message"
            ));
        }
        if rec.malformed.load(Ordering::Relaxed) > 0 {
            return Err("fmi2Instantiate: malformed log message".into());
        }
        self.report.refused += 1;
        Ok(())
    }

    /// The one-argument calls: enter/exit initialization, terminate, cancel step.
    unsafe fn simple(&mut self, slot: usize, call: &'static str) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let (func, expect, next) = match call {
            "fmi2EnterInitializationMode" => (
                self.api.enter_initialization_mode,
                ok_if(allowed(F::EnterInit, r.st)),
                St::Im,
            ),
            "fmi2ExitInitializationMode" => (
                self.api.exit_initialization_mode,
                if allowed(F::ExitInit, r.st) {
                    Expect::Judged { discard: false }
                } else {
                    Expect::Error
                },
                St::Sc,
            ),
            "fmi2Terminate" => (
                self.api.terminate,
                ok_if(allowed(F::Terminate, r.st)),
                St::T,
            ),
            _ => (self.api.cancel_step, Expect::Error, St::E),
        };
        let before = self.counts(slot);
        self.note(|| format!("{call}({slot})"));
        // SAFETY: a live instance.
        let status = unsafe { func(c) };
        if self.check(slot, call, expect, status, before)? == Answer::Ok {
            let inst = self.insts[slot].as_mut().ok_or("no instance")?;
            inst.r.st = next;
            if next == St::Sc {
                inst.r.stale = false;
            }
        }
        Ok(())
    }

    unsafe fn reset(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let before = self.counts(slot);
        let (c, st) = (inst.c, inst.r.st);
        self.note(|| format!("fmi2Reset({slot})"));
        // SAFETY: a live instance.
        let status = unsafe { (self.api.reset)(c) };
        let expect = ok_if(allowed(F::Reset, st));
        if self.check(slot, "fmi2Reset", expect, status, before)? == Answer::Ok {
            self.insts[slot].as_mut().ok_or("no instance")?.r = Ref::new();
        }
        Ok(())
    }

    fn random_real(&mut self) -> f64 {
        match self.rng.below(12) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => *self.rng.pick(&[1e300, -1e300, f64::MAX, f64::MIN]),
            4 => *self.rng.pick(&[0.0, -0.0, f64::MIN_POSITIVE, 5e-324]),
            _ => {
                let sign = if self.rng.chance(0.5) { 1.0 } else { -1.0 };
                sign * self.rng.log_uniform(1e-12, 1e3)
            }
        }
    }

    unsafe fn setup_experiment(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let tolerance_defined = self.rng.below(2) as c_int;
        let tolerance = self.random_real();
        let start = if self.rng.chance(0.7) {
            *self.rng.pick(&[0.0, 0.0, 1.0, -2.5, 1e-3])
        } else {
            self.random_real()
        };
        let stop_defined = self.rng.chance(0.5);
        let stop = match self.rng.below(6) {
            0 => self.random_real(),
            1 => start - 1.0,
            _ => start + self.rng.log_uniform(1e-4, 10.0),
        };
        let valid = start.is_finite() && (!stop_defined || (stop.is_finite() && stop >= start));
        let expect = ok_if(allowed(F::SetupExperiment, r.st) && valid);
        let before = self.counts(slot);
        self.note(|| format!("fmi2SetupExperiment({slot}, {start}, {stop_defined} {stop})"));
        // SAFETY: a live instance.
        let status = unsafe {
            (self.api.setup_experiment)(
                c,
                tolerance_defined,
                tolerance,
                start,
                c_int::from(stop_defined),
                stop,
            )
        };
        if self.check(slot, "fmi2SetupExperiment", expect, status, before)? == Answer::Ok {
            let inst = self.insts[slot].as_mut().ok_or("no instance")?;
            inst.r.time = Some(start);
            inst.r.stop = stop_defined.then_some(stop);
            inst.r.stale = true;
        }
        Ok(())
    }

    /// A list of value references for a get or set of `kind`, with whether all are valid
    /// (and, for a set, settable in `phase`).
    fn value_references(&mut self, kind: usize, phase: Option<Phase>) -> (Vec<u32>, bool) {
        let n_vars = self.d.vars.len() as u32;
        if self.careful {
            let own: Vec<u32> = self.by_kind[kind]
                .iter()
                .copied()
                .filter(|&vr| phase.is_none_or(|p| self.d.vars[vr as usize].settable(p)))
                .collect();
            if !own.is_empty() {
                let n = 1 + self.rng.below(8);
                return (
                    (0..n).map(|_| own[self.rng.below(own.len())]).collect(),
                    true,
                );
            }
        }
        let own = &self.by_kind[kind];
        let n = match self.rng.below(100) {
            0..=9 => 0,
            10..=54 => 1,
            55..=89 => 2 + self.rng.below(7),
            90..=92 => own.len().max(1),
            93..=98 => 2 + self.rng.below(30),
            99 if self.rng.chance(0.9) => own.len().max(1),
            _ => 1_000 + self.rng.below(4_000),
        };
        let mut vrs = Vec::with_capacity(n);
        let mut valid = true;
        for _ in 0..n {
            let roll = self.rng.below(1000);
            let vr = if own.is_empty() || roll >= 990 || (n > 64 && roll >= 999) {
                // another type's, or out of range
                match self.rng.below(4) {
                    0 if n_vars > 0 => self.rng.below(n_vars as usize) as u32,
                    1 => n_vars + self.rng.below(4) as u32,
                    2 => *self.rng.pick(&[u32::MAX, 1 << 31, u32::MAX - 1]),
                    _ => self.rng.next() as u32,
                }
            } else {
                own[self.rng.below(own.len())]
            };
            let ok =
                self.d.vars.get(vr as usize).is_some_and(|v| {
                    v.kind == Kind::ALL[kind] && phase.is_none_or(|p| v.settable(p))
                });
            valid &= ok;
            vrs.push(vr);
        }
        (vrs, valid)
    }

    unsafe fn get(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let kind = *self.rng.pick(&[0, 0, 0, 1, 2, 3]);
        let (vrs, mut valid) = self.value_references(kind, None);
        let n = vrs.len();
        // NULL arrays of non-zero length; a NULL array of length usize::MAX must not be read
        let nulls = if n > 0 && !self.careful {
            self.rng.below(60)
        } else {
            9
        };
        let (vr_ptr, len) = match nulls {
            0 => (
                std::ptr::null(),
                if self.rng.chance(0.3) { usize::MAX } else { n },
            ),
            _ => (vrs.as_ptr(), n),
        };
        let null_values = nulls == 1;
        if nulls <= 1 && len > 0 {
            valid = false;
        }
        let expect = if !allowed(F::Get, r.st) || !valid {
            Expect::Error
        } else {
            Expect::Judged { discard: false }
        };
        let mut reals = vec![f64::NAN; if len == n { n } else { 0 }];
        let mut ints: Vec<c_int> = vec![-7; reals.len()];
        let mut strings: Vec<fmi2String> = vec![std::ptr::null(); reals.len()];
        let call = [
            "fmi2GetReal",
            "fmi2GetInteger",
            "fmi2GetBoolean",
            "fmi2GetString",
        ][kind];
        let before = self.counts(slot);
        self.note(|| format!("{call}({slot}, {n} vrs {vrs:?}, nulls {nulls})"));
        // SAFETY: the arrays are NULL or hold `len` elements.
        let status = unsafe {
            let out = |p: *mut f64| {
                if null_values || len != n {
                    std::ptr::null_mut()
                } else {
                    p
                }
            };
            match kind {
                0 => (self.api.get_real)(c, vr_ptr, len, out(reals.as_mut_ptr())),
                1 | 2 => {
                    let p = if null_values || len != n {
                        std::ptr::null_mut()
                    } else {
                        ints.as_mut_ptr()
                    };
                    if kind == 1 {
                        (self.api.get_integer)(c, vr_ptr, len, p)
                    } else {
                        (self.api.get_boolean)(c, vr_ptr, len, p)
                    }
                }
                _ => {
                    let p = if null_values || len != n {
                        std::ptr::null_mut()
                    } else {
                        strings.as_mut_ptr()
                    };
                    (self.api.get_string)(c, vr_ptr, len, p)
                }
            }
        };
        if self.check(slot, call, expect, status, before)? == Answer::Ok {
            let inst = self.insts[slot].as_mut().ok_or("no instance")?;
            inst.r.stale = false;
            if kind == 2 && ints.iter().any(|&b| b != 0 && b != 1) {
                return Err(format!("fmi2GetBoolean returned {ints:?}, not 0 or 1"));
            }
            if kind == 3 {
                for (i, &s) in strings.iter().enumerate() {
                    if s.is_null() {
                        return Err(format!("fmi2GetString returned NULL for vr {}", vrs[i]));
                    }
                    // SAFETY: the FMU returns NUL-terminated strings valid until the next call.
                    let _ = unsafe { CStr::from_ptr(s) }.to_bytes().len();
                }
            }
        }
        Ok(())
    }

    fn value_for(&mut self, i: usize) -> (f64, bool) {
        let v = &self.d.vars[i];
        let (min, max) = (v.min, v.max);
        let start = v
            .start
            .as_deref()
            .and_then(|s| s.parse().ok())
            .unwrap_or(0.0);
        let roll = if self.careful {
            3 + self.rng.below(7)
        } else {
            self.rng.below(10)
        };
        let x = match roll {
            0 => self.random_real(),
            1 => min.map_or(-1.0, |m| m - 1.0),
            2 => max.map_or(1e6, |m| m + 1.0),
            3 | 4 => start,
            _ => match (min, max) {
                (Some(lo), Some(hi)) => lo + self.rng.unit() * (hi - lo),
                (Some(lo), None) => lo + self.rng.log_uniform(1e-9, 1e2),
                _ => {
                    start * (1.0 + 0.01 * (self.rng.unit() - 0.5)) + 1e-8 * (self.rng.unit() - 0.5)
                }
            },
        };
        let valid = x.is_finite() && min.is_none_or(|m| x >= m) && max.is_none_or(|m| x <= m);
        (x, valid)
    }

    fn values(&mut self, kind: usize, vrs: &[u32]) -> (Values, bool) {
        let vars: Vec<Option<usize>> = vrs
            .iter()
            .map(|&vr| ((vr as usize) < self.d.vars.len()).then_some(vr as usize))
            .collect();
        let mut valid = true;
        let values = match kind {
            0 => Values::Real(
                vars.iter()
                    .map(|v| {
                        let (x, ok) = match v {
                            Some(i) => self.value_for(*i),
                            None => (self.random_real(), true),
                        };
                        valid &= ok;
                        x
                    })
                    .collect(),
            ),
            1 => Values::Integer(
                vars.iter()
                    .map(|v| {
                        let x: i64 = match self.rng.below(8) {
                            0 => i64::from(*self.rng.pick(&[i32::MIN, i32::MAX, -1, 0])),
                            _ => match v.and_then(|i| self.d.vars[i].min.zip(self.d.vars[i].max)) {
                                Some((lo, hi)) => {
                                    lo as i64 + self.rng.below((hi - lo) as usize + 1) as i64
                                }
                                None => self.rng.below(21) as i64 - 10,
                            },
                        };
                        if let Some(i) = v {
                            let v = &self.d.vars[*i];
                            valid &= v.min.is_none_or(|m| x as f64 >= m)
                                && v.max.is_none_or(|m| x as f64 <= m);
                        }
                        x as c_int
                    })
                    .collect(),
            ),
            2 => Values::Boolean(
                vrs.iter()
                    .map(|_| *self.rng.pick(&[0, 1, 1, 0, 2, -1]))
                    .collect(),
            ),
            _ => Values::String(
                vrs.iter()
                    .map(|&vr| {
                        if let Some((folder, values)) = &self.folder
                            && vr == *folder
                        {
                            // only inside the sandbox (see `Sandbox::values`)
                            let k = self.rng.below(values.len() + 1);
                            return values
                                .get(k)
                                .map(|v| CString::new(v.0.clone()).unwrap_or_default());
                        }
                        let long = if vrs.len() > 64 { 0 } else { 10_000 };
                        let text: Vec<u8> = match self.rng.below(8) {
                            0 => return None,
                            1 => b"paper".to_vec(),
                            2 => b"gradient".to_vec(),
                            3 => Vec::new(),
                            4 => b"100% %s %n %d".to_vec(),
                            5 => vec![b'x'; long],
                            _ => (0..self.rng.below(40))
                                .map(|_| 1 + self.rng.below(255) as u8)
                                .collect(),
                        };
                        Some(CString::new(text).unwrap_or_default())
                    })
                    .collect(),
            ),
        };
        (values, valid)
    }

    unsafe fn set(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let phase = match r.st {
            St::I => Phase::Instantiated,
            St::Im => Phase::Initialization,
            _ => Phase::Stepping,
        };
        let mut kind = *self.rng.pick(&[0, 0, 0, 1, 2, 3]);
        if self.careful {
            let settable: Vec<usize> = (0..4)
                .filter(|&k| {
                    self.by_kind[k]
                        .iter()
                        .any(|&vr| self.d.vars[vr as usize].settable(phase))
                })
                .collect();
            if !settable.is_empty() {
                kind = settable[self.rng.below(settable.len())];
            }
        }
        let (vrs, vrs_valid) = self.value_references(kind, Some(phase));
        let (values, values_valid) = self.values(kind, &vrs);
        let n = vrs.len();
        let nulls = if n > 0 && !self.careful {
            self.rng.below(60)
        } else {
            9
        };
        let strings_null = matches!(&values, Values::String(s) if s.iter().any(Option::is_none));
        let valid = vrs_valid && values_valid && nulls > 1 && !strings_null;
        let expect = if !allowed(F::Set, r.st) || !valid {
            Expect::Error
        } else if kind == 3 {
            // the model decides which strings it takes
            Expect::Judged { discard: false }
        } else {
            Expect::Ok
        };
        let vr_ptr = if nulls == 0 {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let call = [
            "fmi2SetReal",
            "fmi2SetInteger",
            "fmi2SetBoolean",
            "fmi2SetString",
        ][kind];
        let before = self.counts(slot);
        self.note(|| format!("{call}({slot}, vrs {vrs:?}, nulls {nulls})"));
        let string_ptrs: Vec<fmi2String> = match &values {
            Values::String(s) => s
                .iter()
                .map(|s| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()))
                .collect(),
            _ => Vec::new(),
        };
        // SAFETY: the arrays are NULL or hold `n` elements; the strings live until after the
        // call.
        let status = unsafe {
            let p = |q: *const u8| if nulls == 1 { std::ptr::null() } else { q };
            match &values {
                Values::Real(x) => (self.api.set_real)(c, vr_ptr, n, p(x.as_ptr().cast()).cast()),
                Values::Integer(x) => {
                    (self.api.set_integer)(c, vr_ptr, n, p(x.as_ptr().cast()).cast())
                }
                Values::Boolean(x) => {
                    (self.api.set_boolean)(c, vr_ptr, n, p(x.as_ptr().cast()).cast())
                }
                Values::String(_) => {
                    (self.api.set_string)(c, vr_ptr, n, p(string_ptrs.as_ptr().cast()).cast())
                }
            }
        };
        self.check(slot, call, expect, status, before)?;
        // a refused batch may have set its first values: stale whatever the answer
        let inst = self.insts[slot].as_mut().ok_or("no instance")?;
        if matches!(r.st, St::I | St::Im) || (r.st == St::Sc && self.target.feedthrough) {
            inst.r.stale = true;
        }
        inst.r.touched |= r.st == St::Sc;
        Ok(())
    }

    unsafe fn do_step(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let time = r.time.unwrap_or(0.0);
        let (lo, hi) = self.target.steps;
        let mut h = self.rng.log_uniform(lo, hi);
        let mut t = time;
        let mut valid = true;
        // a legal step runs the model: scale its weight by the cost (and, with a budget,
        // count it below)
        let budgeted = self.target.heavy_budget.is_some();
        let bad = r.st == St::Sc
            && (!self.rng.chance(self.target.heavy.sqrt())
                || (budgeted && (self.heavy_left == 0 || r.touched)));
        let case = if bad {
            *self.rng.pick(&[0, 1, 2, 3, 5, 6])
        } else {
            self.rng.below(14)
        };
        match case {
            0 => {
                h = *self
                    .rng
                    .pick(&[0.0, -0.0, -1e-3, f64::NAN, f64::INFINITY, -1e300]);
                valid = false;
            }
            1 => {
                let delta = 1e-3 + 1e-6 * time.abs().max(h);
                t = time + if self.rng.chance(0.5) { delta } else { -delta };
                valid = false;
            }
            2 => {
                t = *self.rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
                valid = false;
            }
            3 => match r.stop {
                Some(stop) if stop.is_finite() => {
                    // clearly past it, beyond the FMU's relative tolerance and rounding
                    h = (stop - time) * 1.001 + 1.0 + 1e-3 * stop.abs();
                    valid = false;
                }
                _ => {
                    h = -h;
                    valid = false;
                }
            },
            4 => {
                h = *self.rng.pick(&[1e300, f64::MAX, 1e6]);
                if let Some(stop) = r.stop {
                    // the FMU allows the stop time to be passed by 1e-9 of the step or time
                    let tolerance = 1e-9 * time.abs().max(h).max(f64::MIN_POSITIVE);
                    valid = time + h <= stop + tolerance;
                }
            }
            5 => {
                t = time + f64::NAN;
                valid = false;
            }
            6 => {
                h = -h;
                valid = false;
            }
            _ => {
                if let Some(stop) = r.stop {
                    if stop - time > 0.0 {
                        h = h.min((stop - time) * 0.5);
                        valid = h > 0.0 && time + h <= stop;
                    } else {
                        // at the stop time: clearly past it
                        h = h.max(1e-3 + 1e-6 * stop.abs());
                        valid = false;
                    }
                }
            }
        }
        let legal = allowed(F::DoStep, r.st) && r.time.is_some() && (time + h).is_finite();
        let mut expect = if legal && valid && h > 0.0 {
            Expect::Judged { discard: true }
        } else {
            Expect::Error
        };
        if budgeted && expect != Expect::Error {
            if self.heavy_left == 0 || r.touched {
                // the budget is spent: the same step, backwards
                h = -h;
                expect = Expect::Error;
            } else {
                self.heavy_left -= 1;
                self.capture = true;
            }
        }
        let before = self.counts(slot);
        self.note(|| {
            format!("fmi2DoStep({slot}, t = {t:e}, h = {h:e}) at {time:e}, case {case}, {r:?}")
        });
        let no_prior = self.rng.below(2) as c_int;
        // SAFETY: a live instance.
        let status = unsafe { (self.api.do_step)(c, t, h, no_prior) };
        let answer = self.check(slot, "fmi2DoStep", expect, status, before)?;
        let inst = self.insts[slot].as_mut().ok_or("no instance")?;
        match (answer, expect) {
            (Answer::Ok, _) => {
                inst.r.time = Some(t + h);
                // the step's end checks the outputs: they are current
                inst.r.stale = false;
                inst.r.touched = false;
                self.report.steps += 1;
            }
            (Answer::Discard, _) => inst.r.terminated = None,
            (Answer::Error, Expect::Judged { .. }) => inst.r.time = None,
            _ => {}
        }
        Ok(())
    }

    unsafe fn status(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let mut kind: c_int = match self.rng.below(8) {
            0 => *self.rng.pick(&[-1, 4, 1000, c_int::MIN]),
            k => (k % 4) as c_int,
        };
        let null = !self.careful && self.rng.chance(0.05);
        let which = if self.careful {
            kind = 2 + self.rng.below(2) as c_int;
            (kind - 2) as usize
        } else {
            self.rng.below(5)
        };
        let (call, right_kind) = match which {
            0 => ("fmi2GetRealStatus", 2),
            1 => ("fmi2GetBooleanStatus", 3),
            2 => ("fmi2GetStatus", -100),
            3 => ("fmi2GetIntegerStatus", -100),
            _ => ("fmi2GetStringStatus", -100),
        };
        let legal = allowed(F::RealOrBooleanStatus, r.st) && kind == right_kind && !null;
        let expect = ok_if(legal);
        let mut real = f64::NAN;
        let mut int: c_int = -7;
        let mut string: fmi2String = std::ptr::null();
        let before = self.counts(slot);
        self.note(|| format!("{call}({slot}, kind {kind}, null {null})"));
        // SAFETY: the out-pointers are NULL or point to a writable value.
        let status = unsafe {
            let p = |q: *mut c_int| if null { std::ptr::null_mut() } else { q };
            match which {
                0 => (self.api.get_real_status)(
                    c,
                    kind,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        &mut real
                    },
                ),
                1 => (self.api.get_boolean_status)(c, kind, p(&mut int)),
                2 => (self.api.get_status)(c, kind, p(&mut int)),
                3 => (self.api.get_integer_status)(c, kind, p(&mut int)),
                _ => (self.api.get_string_status)(
                    c,
                    kind,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        &mut string
                    },
                ),
            }
        };
        if self.check(slot, call, expect, status, before)? == Answer::Ok {
            if which == 0 && r.time.is_some_and(|t| t.to_bits() != real.to_bits()) {
                return Err(format!(
                    "fmi2GetRealStatus(fmi2LastSuccessfulTime) = {real:e}, the reference time \
                     is {:e}",
                    r.time.unwrap_or(f64::NAN)
                ));
            }
            if which == 1 {
                let expected = r.terminated.map(c_int::from);
                if expected.is_some_and(|e| e != int) || !(int == 0 || int == 1) {
                    return Err(format!(
                        "fmi2GetBooleanStatus(fmi2Terminated) = {int}, expected {expected:?}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// The functions the FMUs declare unsupported: always `fmi2Error` with a message.
    unsafe fn unsupported(&mut self, slot: usize) -> Result<(), String> {
        let c = self.insts[slot].as_ref().ok_or("no instance")?.c;
        let n = self.rng.below(4);
        let vrs: Vec<u32> = (0..n).map(|_| self.rng.next() as u32 % 8).collect();
        let orders: Vec<c_int> = (0..n).map(|_| 1).collect();
        let values = vec![0.5; n];
        let mut out = vec![0.0; n];
        let which = self.rng.below(3);
        let call = [
            "fmi2GetDirectionalDerivative",
            "fmi2SetRealInputDerivatives",
            "fmi2GetRealOutputDerivatives",
        ][which];
        let before = self.counts(slot);
        self.note(|| format!("{call}({slot}, n {n})"));
        // SAFETY: all arrays hold `n` elements.
        let status = unsafe {
            match which {
                0 => (self.api.get_directional_derivative)(
                    c,
                    vrs.as_ptr(),
                    n,
                    vrs.as_ptr(),
                    n,
                    values.as_ptr(),
                    out.as_mut_ptr(),
                ),
                1 => (self.api.set_real_input_derivatives)(
                    c,
                    vrs.as_ptr(),
                    n,
                    orders.as_ptr(),
                    values.as_ptr(),
                ),
                _ => (self.api.get_real_output_derivatives)(
                    c,
                    vrs.as_ptr(),
                    n,
                    orders.as_ptr(),
                    out.as_mut_ptr(),
                ),
            }
        };
        self.check(slot, call, Expect::Error, status, before)?;
        Ok(())
    }

    unsafe fn debug_logging(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, st) = (inst.c, inst.r.st);
        let on = self.rng.below(2) as c_int;
        let mut list: Vec<*const c_char> = Vec::new();
        let mut valid = true;
        for _ in 0..self.rng.below(4) {
            match self.rng.below(10) {
                0 => {
                    list.push(std::ptr::null());
                    valid = false;
                }
                1 => {
                    list.push(c"logNothing".as_ptr());
                    valid = false;
                }
                _ => list.push(self.rng.pick(&LOG_CATEGORIES).as_ptr()),
            }
        }
        let null_list = !list.is_empty() && self.rng.chance(0.05);
        valid &= !null_list && allowed(F::SetDebugLogging, st);
        let before = self.counts(slot);
        self.note(|| {
            format!(
                "fmi2SetDebugLogging({slot}, {on}, {} categories)",
                list.len()
            )
        });
        let ptr = if null_list {
            std::ptr::null()
        } else {
            list.as_ptr()
        };
        // SAFETY: the list is NULL or holds `len` NULL or NUL-terminated strings.
        let status = unsafe { (self.api.set_debug_logging)(c, on, list.len(), ptr) };
        self.check(slot, "fmi2SetDebugLogging", ok_if(valid), status, before)?;
        Ok(())
    }

    /// Any function with a NULL instance, or with an instance of another FMU: `fmi2Error`,
    /// nothing logged (there is no logger), the other instance untouched.
    unsafe fn bad_component(&mut self) -> Result<(), String> {
        let null = self.rng.chance(0.5);
        let c: fmi2Component = if null {
            std::ptr::null_mut()
        } else {
            self.other_fmu.c
        };
        let which = self.rng.below(12);
        let vr = [0u32];
        let mut x = [0.0f64];
        let mut i = [0 as c_int];
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0usize;
        self.note(|| format!("bad component {which} (null {null})"));
        // SAFETY: the component is NULL or a live instance of another FMU; the other
        // pointers are valid.
        let status = unsafe {
            match which {
                0 => (self.api.get_real)(c, vr.as_ptr(), 1, x.as_mut_ptr()),
                1 => (self.api.set_real)(c, vr.as_ptr(), 1, x.as_ptr()),
                2 => (self.api.get_integer)(c, vr.as_ptr(), 1, i.as_mut_ptr()),
                3 => (self.api.do_step)(c, 0.0, 1e-3, 0),
                4 => (self.api.get_fmu_state)(c, &mut s),
                5 => (self.api.set_fmu_state)(c, self.other_fmu.state),
                6 => (self.api.serialized_fmu_state_size)(c, self.other_fmu.state, &mut size),
                7 => (self.api.reset)(c),
                8 => (self.api.terminate)(c),
                9 => (self.api.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
                10 => (self.api.set_debug_logging)(c, 1, 0, std::ptr::null()),
                _ => {
                    (self.api.free_instance)(c);
                    3
                }
            }
        };
        if status != 3 {
            return Err(format!(
                "call {which} with a {} instance returned {status}, not fmi2Error",
                if null { "NULL" } else { "foreign" }
            ));
        }
        if !s.is_null() {
            return Err("fmi2GetFMUstate with a bad instance returned a state".into());
        }
        self.report.refused += 1;
        Ok(())
    }

    /// An own handle, or (`own` false) a NULL, foreign-packaging or foreign-FMU handle.
    fn some_state(&mut self, own: bool) -> (fmi2FMUstate, Option<usize>) {
        if own && self.recovering {
            self.recovering = false;
            let mut good: Vec<usize> = (0..self.handles.len())
                .filter(|&k| !matches!(self.handles[k].snap.st, St::E | St::T))
                .collect();
            // a budgeted FMU reaches a communication point only so: mostly back to one
            if self.target.heavy_budget.is_some() && self.rng.chance(0.8) {
                let at_point: Vec<usize> = good
                    .iter()
                    .copied()
                    .filter(|&k| self.handles[k].snap.st == St::Sc)
                    .collect();
                if !at_point.is_empty() {
                    good = at_point;
                }
            }
            if !good.is_empty() {
                let k = good[self.rng.below(good.len())];
                return (self.handles[k].ptr, Some(k));
            }
        }
        if own && !self.handles.is_empty() {
            let k = self.rng.below(self.handles.len());
            return (self.handles[k].ptr, Some(k));
        }
        match self.rng.below(3) {
            0 => (std::ptr::null_mut(), None),
            1 => match &self.other_config {
                Some(o) => (o.state, None),
                None => (self.other_fmu.state, None),
            },
            _ => (self.other_fmu.state, None),
        }
    }

    /// An own handle that may be freed or overwritten: not a kept one ([`Handle::kept`]).
    fn replaceable_state(&mut self) -> (fmi2FMUstate, Option<usize>) {
        let free: Vec<usize> = (0..self.handles.len())
            .filter(|&k| !self.handles[k].kept)
            .collect();
        if free.is_empty() {
            return (std::ptr::null_mut(), None);
        }
        let k = free[self.rng.below(free.len())];
        (self.handles[k].ptr, Some(k))
    }

    unsafe fn get_state(&mut self, slot: usize, fresh: bool) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, r) = (inst.c, inst.r);
        let variant = match self.rng.below(20) {
            _ if fresh => 3,
            0 => 0,                                 // NULL argument
            1 | 2 => 1,                             // *state foreign
            3..=7 if !self.handles.is_empty() => 2, // overwrite
            _ if self.handles.len() >= 8 => 2,
            _ => 3, // new
        };
        let mut target: fmi2FMUstate = std::ptr::null_mut();
        let mut index = None;
        match variant {
            1 => target = self.some_state(false).0,
            2 => (target, index) = self.replaceable_state(),
            _ => {}
        }
        let valid =
            allowed(F::FmuState, r.st) && (variant >= 2 || (variant == 1 && target.is_null()));
        let expect = ok_if(valid);
        let before = self.counts(slot);
        self.note(|| format!("fmi2GetFMUstate({slot}, variant {variant})"));
        let ptr: *mut fmi2FMUstate = if variant == 0 {
            std::ptr::null_mut()
        } else {
            &mut target
        };
        // SAFETY: NULL or a pointer to NULL or a live handle.
        let status = unsafe { (self.api.get_fmu_state)(c, ptr) };
        let answer = self.check(slot, "fmi2GetFMUstate", expect, status, before)?;
        if answer == Answer::Ok {
            match index {
                Some(k) => {
                    if self.handles[k].ptr != target {
                        return Err("fmi2GetFMUstate replaced the handle it was to update".into());
                    }
                    self.handles[k].snap = r;
                }
                None => {
                    if target.is_null() {
                        return Err("fmi2GetFMUstate returned OK and a NULL state".into());
                    }
                    self.handles.push(Handle {
                        ptr: target,
                        snap: r,
                        kept: fresh && self.target.heavy_budget.is_some(),
                    });
                }
            }
        }
        Ok(())
    }

    unsafe fn set_state(&mut self, slot: usize, own: bool) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, st) = (inst.c, inst.r.st);
        let (state, index) = self.some_state(own);
        let expect = ok_if(index.is_some() && allowed(F::FmuState, st));
        let before = self.counts(slot);
        self.note(|| format!("fmi2SetFMUstate({slot}, {index:?})"));
        // SAFETY: NULL or a live handle (of this FMU or another).
        let status = unsafe { (self.api.set_fmu_state)(c, state) };
        if self.check(slot, "fmi2SetFMUstate", expect, status, before)? == Answer::Ok
            && let Some(k) = index
        {
            let snap = self.handles[k].snap;
            self.insts[slot].as_mut().ok_or("no instance")?.r = snap;
        }
        Ok(())
    }

    unsafe fn free_state(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, st) = (inst.c, inst.r.st);
        let variant = self.rng.below(10);
        let (mut state, index) = match variant {
            0 => (std::ptr::null_mut(), None),
            1 | 2 => self.some_state(false),
            _ if self.handles.len() > 3 => self.replaceable_state(),
            _ => (std::ptr::null_mut(), None),
        };
        let null_arg = variant == 0 && self.rng.chance(0.5);
        let expect = ok_if(index.is_some() || state.is_null());
        let expect = if allowed(F::FmuState, st) {
            expect
        } else {
            Expect::Error
        };
        let before = self.counts(slot);
        self.note(|| format!("fmi2FreeFMUstate({slot}, {index:?}, null {null_arg})"));
        let ptr: *mut fmi2FMUstate = if null_arg {
            std::ptr::null_mut()
        } else {
            &mut state
        };
        // SAFETY: NULL, or a pointer to NULL or a live handle.
        let status = unsafe { (self.api.free_fmu_state)(c, ptr) };
        if self.check(slot, "fmi2FreeFMUstate", expect, status, before)? == Answer::Ok
            && let Some(k) = index
        {
            if !state.is_null() {
                return Err("fmi2FreeFMUstate did not set the handle to NULL".into());
            }
            self.handles.swap_remove(k);
        }
        Ok(())
    }

    /// `fmi2SerializedFMUstateSize` then `fmi2SerializeFMUstate`, with valid or wrong sizes
    /// and handles.
    unsafe fn serialize(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, st) = (inst.c, inst.r.st);
        let own = self.rng.chance(0.85);
        let (state, index) = self.some_state(own);
        let null_size = self.rng.chance(0.03);
        let mut size = 0usize;
        let before = self.counts(slot);
        self.note(|| format!("fmi2SerializedFMUstateSize({slot}, {index:?})"));
        // SAFETY: NULL or a live handle; `size` NULL or writable.
        let status = unsafe {
            (self.api.serialized_fmu_state_size)(
                c,
                state,
                if null_size {
                    std::ptr::null_mut()
                } else {
                    &mut size
                },
            )
        };
        let expect = ok_if(index.is_some() && !null_size && allowed(F::FmuState, st));
        if self.check(slot, "fmi2SerializedFMUstateSize", expect, status, before)? != Answer::Ok {
            return Ok(());
        }
        let Some(k) = index else { return Ok(()) };
        if size == 0 {
            return Err("fmi2SerializedFMUstateSize = 0".into());
        }
        let claimed = match self.rng.below(12) {
            0 => size - 1,
            1 => size + 1,
            2 => 0,
            _ => size,
        };
        let null_buffer = self.rng.chance(0.03);
        let mut buffer = vec![0u8; claimed.max(size)];
        let expect = ok_if(claimed == size && !null_buffer);
        let before = self.counts(slot);
        self.note(|| format!("fmi2SerializeFMUstate({slot}, {k}, {claimed} of {size})"));
        // SAFETY: a live handle; the buffer is NULL or holds at least `claimed` bytes.
        let status = unsafe {
            (self.api.serialize_fmu_state)(
                c,
                state,
                if null_buffer {
                    std::ptr::null_mut()
                } else {
                    buffer.as_mut_ptr().cast()
                },
                claimed,
            )
        };
        if self.check(slot, "fmi2SerializeFMUstate", expect, status, before)? == Answer::Ok {
            buffer.truncate(size);
            if self.bytes.len() >= 6 {
                let drop = self.rng.below(self.bytes.len());
                self.bytes.swap_remove(drop);
            }
            self.bytes.push(Bytes {
                data: buffer,
                snap: self.handles[k].snap,
            });
        }
        Ok(())
    }

    fn corrupt(&mut self, data: &[u8]) -> Vec<u8> {
        let mut bytes = data.to_vec();
        loop {
            match self.rng.below(6) {
                0 | 1 => {
                    for _ in 0..1 + self.rng.below(8) {
                        let i = self.rng.below(bytes.len().max(1));
                        if let Some(b) = bytes.get_mut(i) {
                            *b ^= 1 << self.rng.below(8);
                        }
                    }
                }
                2 => bytes.truncate(self.rng.below(bytes.len().max(1))),
                3 => bytes.extend((0..1 + self.rng.below(16)).map(|_| self.rng.next() as u8)),
                4 => {
                    let n = self.rng.below(2 * bytes.len().max(8));
                    bytes = (0..n).map(|_| self.rng.next() as u8).collect();
                }
                _ => {
                    let i = self.rng.below(bytes.len().max(1));
                    if i < bytes.len() {
                        bytes[i] = self.rng.next() as u8;
                    }
                }
            }
            if bytes != data {
                return bytes;
            }
        }
    }

    unsafe fn deserialize(&mut self, slot: usize) -> Result<(), String> {
        let inst = self.insts[slot].as_ref().ok_or("no instance")?;
        let (c, st) = (inst.c, inst.r.st);
        let source = self.rng.below(10);
        let (data, snap): (Vec<u8>, Option<Ref>) = match source {
            0..=4 if !self.bytes.is_empty() => {
                let k = self.rng.below(self.bytes.len());
                (self.bytes[k].data.clone(), Some(self.bytes[k].snap))
            }
            5..=7 if !self.bytes.is_empty() => {
                let k = self.rng.below(self.bytes.len());
                let data = self.bytes[k].data.clone();
                (self.corrupt(&data), None)
            }
            8 => match &self.other_config {
                Some(o) => (o.bytes.clone(), None),
                None => (self.other_fmu.bytes.clone(), None),
            },
            _ => (self.other_fmu.bytes.clone(), None),
        };
        let null_bytes = !data.is_empty() && self.rng.chance(0.03);
        let null_state = self.rng.chance(0.03);
        let into = if !self.handles.is_empty() && self.rng.chance(0.2) {
            self.replaceable_state().1
        } else {
            None
        };
        let mut state: fmi2FMUstate = into.map_or(std::ptr::null_mut(), |k| self.handles[k].ptr);
        let valid = snap.is_some() && !null_bytes && !null_state && allowed(F::FmuState, st);
        let before = self.counts(slot);
        self.note(|| {
            format!(
                "fmi2DeSerializeFMUstate({slot}, {} bytes, source {source})",
                data.len()
            )
        });
        // SAFETY: the bytes are NULL or `len` readable bytes; the state pointer is NULL or
        // points to NULL or a live handle.
        let status = unsafe {
            (self.api.deserialize_fmu_state)(
                c,
                if null_bytes {
                    std::ptr::null()
                } else {
                    data.as_ptr().cast()
                },
                data.len(),
                if null_state {
                    std::ptr::null_mut()
                } else {
                    &mut state
                },
            )
        };
        self.report.deserialized += 1;
        if self.check(
            slot,
            "fmi2DeSerializeFMUstate",
            ok_if(valid),
            status,
            before,
        )? == Answer::Ok
        {
            let snap = snap.ok_or("accepted without a source")?;
            match into {
                Some(k) => {
                    if state != self.handles[k].ptr {
                        return Err("fmi2DeSerializeFMUstate replaced the handle".into());
                    }
                    self.handles[k].snap = snap;
                }
                None => {
                    if state.is_null() {
                        return Err("fmi2DeSerializeFMUstate returned OK and NULL".into());
                    }
                    if self.handles.len() >= 10 {
                        // keep the pool small: free the new one at once
                        let before = self.counts(slot);
                        self.note(|| "fmi2FreeFMUstate(new)".into());
                        // SAFETY: the handle just created.
                        let status = unsafe { (self.api.free_fmu_state)(c, &mut state) };
                        self.check(slot, "fmi2FreeFMUstate", Expect::Ok, status, before)?;
                    } else {
                        self.handles.push(Handle {
                            ptr: state,
                            snap,
                            kept: false,
                        });
                    }
                }
            }
        }
        Ok(())
    }
}

fn ok_if(legal: bool) -> Expect {
    if legal { Expect::Ok } else { Expect::Error }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows of the table of FMI 2.0 section 4.2.4 (co-simulation) as the reference has them.
    #[test]
    fn the_reference_table_is_the_standards() {
        use St::*;
        let all = [I, Im, Sc, Sf, T, E];
        let rows: [(F, &[St]); 11] = [
            (F::SetDebugLogging, &all),
            (F::SetupExperiment, &[I]),
            (F::EnterInit, &[I]),
            (F::ExitInit, &[Im]),
            (F::Terminate, &[Sc, Sf]),
            (F::Reset, &all),
            (F::Get, &[Im, Sc, Sf, T, E]),
            (F::Set, &[I, Im, Sc]),
            (F::FmuState, &all),
            (F::DoStep, &[Sc]),
            (F::RealOrBooleanStatus, &[Sc, Sf, T]),
        ];
        for (f, states) in rows {
            for st in all {
                assert_eq!(allowed(f, st), states.contains(&st), "{f:?} in {st:?}");
            }
        }
    }

    #[test]
    fn the_sequence_is_deterministic() {
        let (mut a, mut b) = (Rng(7), Rng(7));
        assert!((0..1000).all(|_| a.next() == b.next()));
        assert_ne!(Rng(7).next(), Rng(8).next());
    }
}
