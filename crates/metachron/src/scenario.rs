//! Scenario files (TOML): which FMUs, their parameters, the connections, the time grid, the
//! coupling algorithm and the recorded outputs. `docs/scenario.md` documents every key.
//!
//! Parsing happens in two stages. [`Scenario::from_file`] checks everything that needs no FMU
//! (syntax, unknown keys, types, time grid, instance names, FMU files present);
//! [`Scenario::resolve`] checks names against the FMUs' variable tables and produces a
//! [`SystemPlan`]. Errors name the file, the key, the variable and what was expected.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};
use std::fmt;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::coupling::settings::GaussSeidelSettings;
pub use crate::coupling::settings::{CouplingSettings, OnDiscard};
use crate::names::suggestion;
use crate::slave::{Causality, SlaveDescription, VariableType};

/// The embedded default scenario of `metachron run` without a scenario file: one cilium
/// (`target/fmu/Filament.fmu`) beating in resistive-force fluid (`target/fmu/Rft.fmu`) for 10
/// cycles, paths relative to the working directory.
/// To change the default run, change this file.
pub const DEFAULT_SCENARIO: &str = include_str!("default_scenario.toml");

/// The cilia of an FMU's side of the cilia interface (`docs/interface.md`): for each cilium
/// index `i` of its variables `cilium[i].r[j,k]`, the number of nodes (the largest `j`).
fn cilia_shape(d: &SlaveDescription) -> BTreeMap<u32, u32> {
    let mut shape = BTreeMap::new();
    for v in &d.variables {
        let Some((cilium, node)) = cilium_node(&v.name) else {
            continue;
        };
        let nodes = shape.entry(cilium).or_insert(0);
        *nodes = node.max(*nodes);
    }
    shape
}

/// `(i, j)` of a name `cilium[i].r[j,k]`.
fn cilium_node(name: &str) -> Option<(u32, u32)> {
    let rest = name.strip_prefix("cilium[")?;
    let (cilium, rest) = rest.split_once("].r[")?;
    let (node, _) = rest.split_once(',')?;
    Some((cilium.parse().ok()?, node.parse().ok()?))
}

/// "8 cilia of 21 nodes", or the nodes of each cilium where they differ.
fn describe_shape(shape: &BTreeMap<u32, u32>) -> String {
    let count = shape.len();
    let cilia = if count == 1 { "cilium" } else { "cilia" };
    let mut nodes: Vec<u32> = shape.values().copied().collect();
    nodes.dedup();
    match nodes.as_slice() {
        [n] if shape.keys().copied().eq(1..=count as u32) => {
            format!("{count} {cilia} of {n} nodes")
        }
        _ => {
            let each: Vec<String> = shape
                .iter()
                .map(|(i, n)| format!("cilium[{i}]: {n}"))
                .collect();
            format!("{count} {cilia} with nodes {}", each.join(", "))
        }
    }
}

/// A problem with a scenario.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file cannot be read.
    #[error("{}: cannot read the scenario: {source}", file.display())]
    Io {
        /// The scenario file.
        file: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// TOML syntax, an unknown key or a value of the wrong type.
    #[error("{}: {message}", file.display())]
    Syntax {
        /// The scenario file.
        file: PathBuf,
        /// The TOML reader's message (line, column, key, expected).
        message: String,
    },
    /// A value outside what is accepted.
    #[error("{}: key `{key}`: expected {expected}, found {found}", file.display())]
    Value {
        /// The scenario file.
        file: PathBuf,
        /// The key, e.g. `step`.
        key: String,
        /// What is accepted.
        expected: String,
        /// What was given.
        found: String,
    },
    /// An FMU file does not exist.
    #[error("{}: key `{key}`: FMU file not found: {}{hint}", file.display(), path.display())]
    MissingFmu {
        /// The scenario file.
        file: PathBuf,
        /// The key, e.g. `fmu[0].path`.
        key: String,
        /// The resolved path.
        path: PathBuf,
        /// How to get it.
        hint: String,
    },
    /// A name that is not an FMU instance of the scenario.
    #[error("{}: key `{key}`: no FMU instance named `{name}`{}", file.display(), suggestion(name, known, "instances"))]
    UnknownInstance {
        /// The scenario file.
        file: PathBuf,
        /// The key.
        key: String,
        /// The name given.
        name: String,
        /// The instances of the scenario.
        known: Vec<String>,
    },
    /// A variable that the instance does not have (with that role).
    #[error(transparent)]
    UnknownVariable(Box<UnknownVariable>),
    /// An `[output] variables` pattern that matches no variable of its instance.
    #[error(transparent)]
    UnmatchedPattern(Box<UnmatchedPattern>),
    /// An FMU that cannot be used.
    #[error("{}: key `{key}`: {source}", file.display())]
    Load {
        /// The scenario file.
        file: PathBuf,
        /// The key, e.g. `fmu[1].path`.
        key: String,
        /// The loader's error.
        source: Box<crate::loader::LoadError>,
    },
}

/// A variable that an instance does not have (with the role the key needs).
#[derive(Debug, thiserror::Error)]
#[error(
    "{}: key `{key}`: instance `{instance}` ({model}) has no {expected} named `{variable}`{}",
    file.display(), suggestion(variable, known, expected_plural)
)]
pub struct UnknownVariable {
    /// The scenario file.
    pub file: PathBuf,
    /// The key.
    pub key: String,
    /// The instance.
    pub instance: String,
    /// The instance's model name.
    pub model: String,
    /// The variable name given.
    pub variable: String,
    /// The role expected, e.g. `parameter`.
    pub expected: &'static str,
    /// The same, plural, for the list of candidates.
    pub expected_plural: &'static str,
    /// The variables of that role.
    pub known: Vec<String>,
}

/// An `[output] variables` pattern (`cilium[*].phase`) that matches no variable (but Strings)
/// of its instance.
#[derive(Debug, thiserror::Error)]
#[error(
    "{}: key `{key}`: instance `{instance}` ({model}) has no variable (but Strings) matching `{pattern}`, `*` standing for one index{}",
    file.display(), suggestion(pattern, forms, "name forms")
)]
pub struct UnmatchedPattern {
    /// The scenario file.
    pub file: PathBuf,
    /// The key, e.g. `output.variables[2]`.
    pub key: String,
    /// The instance.
    pub instance: String,
    /// The instance's model name.
    pub model: String,
    /// The pattern given, without the instance.
    pub pattern: String,
    /// The instance's variable names (but Strings) with every index written `*`, each once,
    /// sorted: what a pattern may match.
    pub forms: Vec<String>,
}

/// Whether `name` is a pattern of `[output] variables`: it has a `*`.
fn is_pattern(name: &str) -> bool {
    name.contains('*')
}

/// Whether every `*` of `name` is a whole index inside `[...]`: after `[` or `,`, before `,`
/// or `]`.
fn well_formed_pattern(name: &str) -> bool {
    let bytes = name.as_bytes();
    bytes.iter().enumerate().all(|(i, &b)| {
        b != b'*'
            || (i > 0
                && matches!(bytes[i - 1], b'[' | b',')
                && matches!(bytes.get(i + 1), Some(b',' | b']')))
    })
}

/// The indices that the `*`s of a pattern, split at its `*`s into `parts`, stand for in
/// `name`, or `None` when `name` does not match. A `*` stands for one unsigned decimal index;
/// since a `*` is always followed by `,` or `]`, its digits end unambiguously.
fn pattern_indices(parts: &[&str], name: &str) -> Option<Vec<u64>> {
    let (first, rest) = parts.split_first()?;
    let mut tail = name.strip_prefix(first)?;
    let mut indices = Vec::with_capacity(rest.len());
    for part in rest {
        let digits = tail.bytes().take_while(u8::is_ascii_digit).count();
        if digits == 0 {
            return None;
        }
        indices.push(tail[..digits].parse().ok()?);
        tail = tail[digits..].strip_prefix(part)?;
    }
    tail.is_empty().then_some(indices)
}

/// `name` with every whole index inside `[...]` written `*`: `cilium[3].r[2,1]` gives
/// `cilium[*].r[*,*]`.
fn name_form(name: &str) -> String {
    let bytes = name.as_bytes();
    let mut form = String::with_capacity(name.len());
    let mut i = 0;
    while i < bytes.len() {
        let digits = bytes[i..].iter().take_while(|b| b.is_ascii_digit()).count();
        if digits > 0
            && i > 0
            && matches!(bytes[i - 1], b'[' | b',')
            && matches!(bytes.get(i + digits), Some(b',' | b']'))
        {
            form.push('*');
            i += digits;
        } else {
            let c = name[i..].chars().next().unwrap_or_default();
            form.push(c);
            i += c.len_utf8().max(1);
        }
    }
    form
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioToml {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    start_time: f64,
    stop_time: f64,
    step: f64,
    #[serde(default = "yes")]
    auto_connect: bool,
    #[serde(default)]
    coupling: CouplingSettings,
    #[serde(rename = "fmu")]
    fmus: Vec<FmuToml>,
    #[serde(default, rename = "connection")]
    connections: Vec<ConnectionToml>,
    #[serde(default)]
    output: OutputToml,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct FmuToml {
    name: String,
    path: PathBuf,
    #[serde(default)]
    parameters: BTreeMap<String, toml::Value>,
    #[serde(default)]
    logging: bool,
    #[serde(default)]
    random_phases: Option<RandomPhases>,
}

/// `random_phases = { seed = N }` of an `[[fmu]]` entry: every parameter `cilium[i].phi` of
/// the instance not given in `parameters` starts at [`random_phase`]`(seed, i)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomPhases {
    /// Seed of the generator.
    pub seed: u64,
}

/// The random initial phase of cilium `cilium` (1-based, as in its name) for `seed`, uniform
/// in [0, 2π) \[rad\]: SplitMix64 (Steele, Lea & Flood 2014) of `seed` advanced `cilium`
/// times, its top 53 bits as a fraction of 2π. Each cilium's phase depends on the seed and its
/// index only, not on how many cilia the FMU has.
pub fn random_phase(seed: u64, cilium: u64) -> f64 {
    let mut z = seed.wrapping_add(cilium.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 * std::f64::consts::TAU
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConnectionToml {
    from: String,
    to: String,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct OutputToml {
    #[serde(default)]
    variables: Option<Vec<String>>,
    #[serde(default)]
    every: Option<u64>,
    #[serde(default)]
    progress_interval: Option<f64>,
}

/// The `[coupling]` table after checks.
#[derive(Debug, Clone, PartialEq)]
pub struct CouplingConfig {
    /// The algorithm and its settings (default: `gauss-seidel` in the `[[fmu]]` order).
    pub settings: CouplingSettings,
    /// Gauss-Seidel order as indices of `fmu` entries (default: their order in the file).
    pub order: Vec<usize>,
    /// Reaction to `fmi2Discard`.
    pub on_discard: OnDiscard,
    /// Smallest step the halving may reach \[s\] (default: `step / 1024`).
    pub min_step: f64,
}

/// One `[[fmu]]` entry.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuEntry {
    /// Instance name (unique, no `.`).
    pub name: String,
    /// The FMU file, resolved against the scenario's folder.
    pub path: PathBuf,
    /// Parameter (and input start) values by variable name.
    pub parameters: BTreeMap<String, toml::Value>,
    /// `loggingOn` for the instance.
    pub logging: bool,
    /// Random initial phases `cilium[i].phi` from a seed (those not in `parameters`).
    pub random_phases: Option<RandomPhases>,
}

/// An `inst.var` reference as written in the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QualifiedName {
    /// Index of the instance among the `fmu` entries.
    pub instance: usize,
    /// The variable name (may contain dots, e.g. `cilium[1].r[2,1]`).
    pub variable: String,
}

/// One `[[connection]]` entry.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ConnectionEntry {
    /// The output.
    pub from: QualifiedName,
    /// The input.
    pub to: QualifiedName,
}

/// The `[output]` table after checks.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputConfig {
    /// Recorded variables, as written: names, or patterns with `*` for whole indices
    /// (`cilium[*].r[*,1]`), expanded by [`Scenario::resolve`]; `None` records every output
    /// (not String) of every instance.
    pub variables: Option<Vec<QualifiedName>>,
    /// Record every n-th communication point (default: 1).
    pub every: u64,
    /// Seconds of wall time between progress lines on stderr (default: 1).
    pub progress_interval: f64,
}

/// A checked scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Where it came from (for messages).
    pub file: PathBuf,
    /// Name, for the SSP and the summary (default: the file stem).
    pub name: String,
    /// Start time \[s\] (default: 0).
    pub start_time: f64,
    /// Stop time \[s\].
    pub stop_time: f64,
    /// Communication step \[s\].
    pub step: f64,
    /// Wire same-name outputs to inputs automatically (default: true).
    pub auto_connect: bool,
    /// The coupling algorithm and its settings.
    pub coupling: CouplingConfig,
    /// The FMU instances.
    pub fmus: Vec<FmuEntry>,
    /// The explicit connections.
    pub connections: Vec<ConnectionEntry>,
    /// What is recorded.
    pub output: OutputConfig,
}

/// A value for a parameter or input start value, checked against the variable's type.
#[derive(Debug, Clone, PartialEq)]
pub enum StartValue {
    /// For a Real variable.
    Real(f64),
    /// For an Integer or Enumeration variable.
    Integer(i32),
    /// For a Boolean variable.
    Boolean(bool),
    /// For a String variable.
    String(String),
}

impl fmt::Display for StartValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StartValue::Real(v) => write!(f, "{v:?}"),
            StartValue::Integer(v) => write!(f, "{v}"),
            StartValue::Boolean(v) => write!(f, "{v}"),
            StartValue::String(v) => write!(f, "{v}"),
        }
    }
}

/// A variable of an instance: indices into the instance list and its variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct VarRef {
    /// Instance index.
    pub instance: usize,
    /// Variable index in the instance's [`SlaveDescription::variables`].
    pub variable: usize,
}

/// A resolved connection from an output to an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Connection {
    /// The output.
    pub from: VarRef,
    /// The input.
    pub to: VarRef,
    /// Added by `auto_connect`.
    pub automatic: bool,
}

/// The scenario resolved against the slaves' variable tables.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemPlan {
    /// Instance names.
    pub instances: Vec<String>,
    /// Connections, explicit ones first.
    pub connections: Vec<Connection>,
    /// Parameter and input start values.
    pub start_values: Vec<(VarRef, StartValue)>,
    /// Recorded variables, in column order.
    pub recorded: Vec<VarRef>,
}

impl Scenario {
    /// Reads and checks a scenario file; relative FMU paths are resolved against its folder.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
            file: path.to_owned(),
            source,
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::from_toml(&text, path, base)
    }

    /// The embedded default scenario, FMU paths resolved against `base` (the working directory
    /// for `metachron run`).
    pub fn default_scenario(base: &Path) -> Result<Self, ScenarioError> {
        Self::from_toml(
            DEFAULT_SCENARIO,
            Path::new("<embedded default scenario>"),
            base,
        )
    }

    /// Parses and checks scenario text; `file` names it in messages, relative paths are
    /// resolved against `base`.
    pub fn from_toml(text: &str, file: &Path, base: &Path) -> Result<Self, ScenarioError> {
        let raw: ScenarioToml = toml::from_str(text).map_err(|e| ScenarioError::Syntax {
            file: file.to_owned(),
            message: e.to_string().trim_end().to_owned(),
        })?;
        let value_error = |key: &str, expected: &str, found: String| ScenarioError::Value {
            file: file.to_owned(),
            key: key.to_owned(),
            expected: expected.to_owned(),
            found,
        };
        let finite = |key: &str, v: f64| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(value_error(
                    key,
                    "a finite number of seconds",
                    format!("{v}"),
                ))
            }
        };
        let start_time = finite("start_time", raw.start_time)?;
        let stop_time = finite("stop_time", raw.stop_time)?;
        if stop_time <= start_time {
            return Err(value_error(
                "stop_time",
                &format!("a time after start_time = {start_time} s"),
                format!("{stop_time}"),
            ));
        }
        let step = finite("step", raw.step)?;
        if step <= 0.0 {
            return Err(value_error(
                "step",
                "a positive communication step [s]",
                format!("{step}"),
            ));
        }

        if raw.fmus.is_empty() {
            return Err(value_error(
                "fmu",
                "at least one [[fmu]] entry",
                "none".to_owned(),
            ));
        }
        let mut fmus = Vec::with_capacity(raw.fmus.len());
        for (i, fmu) in raw.fmus.into_iter().enumerate() {
            let key = format!("fmu[{i}].name");
            if fmu.name.is_empty()
                || fmu.name.contains('.')
                || fmu.name.contains(char::is_whitespace)
            {
                return Err(value_error(
                    &key,
                    "a non-empty instance name without `.` or spaces",
                    format!("{:?}", fmu.name),
                ));
            }
            if fmus.iter().any(|f: &FmuEntry| f.name == fmu.name) {
                return Err(value_error(
                    &key,
                    "a unique instance name",
                    format!("a second `{}`", fmu.name),
                ));
            }
            let path = base.join(&fmu.path);
            if !path.is_file() {
                let hint = if path.components().any(|c| c.as_os_str() == "fmu")
                    && path.components().any(|c| c.as_os_str() == "target")
                {
                    "; build the project's FMUs with `cargo xtask fmu` in the repository root"
                        .to_owned()
                } else {
                    format!(" (relative paths are resolved against {})", base.display())
                };
                return Err(ScenarioError::MissingFmu {
                    file: file.to_owned(),
                    key: format!("fmu[{i}].path"),
                    path,
                    hint,
                });
            }
            fmus.push(FmuEntry {
                name: fmu.name,
                path,
                parameters: fmu.parameters,
                logging: fmu.logging,
                random_phases: fmu.random_phases,
            });
        }
        let names: Vec<String> = fmus.iter().map(|f| f.name.clone()).collect();
        let instance = |key: &str, name: &str| {
            names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| ScenarioError::UnknownInstance {
                    file: file.to_owned(),
                    key: key.to_owned(),
                    name: name.to_owned(),
                    known: names.clone(),
                })
        };
        let qualified = |key: &str, text: &str| -> Result<QualifiedName, ScenarioError> {
            let Some((inst, var)) = text.split_once('.') else {
                return Err(value_error(key, "`instance.variable`", format!("{text:?}")));
            };
            if var.is_empty() {
                return Err(value_error(key, "`instance.variable`", format!("{text:?}")));
            }
            Ok(QualifiedName {
                instance: instance(key, inst)?,
                variable: var.to_owned(),
            })
        };

        let mut connections = Vec::with_capacity(raw.connections.len());
        for (i, c) in raw.connections.iter().enumerate() {
            connections.push(ConnectionEntry {
                from: qualified(&format!("connection[{i}].from"), &c.from)?,
                to: qualified(&format!("connection[{i}].to"), &c.to)?,
            });
        }

        let c = raw.coupling;
        if let Err((key, expected, found)) = c.check() {
            return Err(value_error(&format!("coupling.{key}"), &expected, found));
        }
        let order = match &c {
            CouplingSettings::GaussSeidel(GaussSeidelSettings {
                order: Some(order), ..
            }) => {
                let mut indices = Vec::with_capacity(order.len());
                for (i, name) in order.iter().enumerate() {
                    let index = instance(&format!("coupling.order[{i}]"), name)?;
                    if indices.contains(&index) {
                        return Err(value_error(
                            &format!("coupling.order[{i}]"),
                            "each instance once",
                            format!("`{name}` twice"),
                        ));
                    }
                    indices.push(index);
                }
                if let Some(missing) = (0..fmus.len()).find(|i| !indices.contains(i)) {
                    return Err(value_error(
                        "coupling.order",
                        "every instance once",
                        format!("a list without `{}`", names[missing]),
                    ));
                }
                indices
            }
            _ => (0..fmus.len()).collect(),
        };
        let positive = |key: &str, v: Option<f64>, default: f64| match v {
            None => Ok(default),
            Some(v) if v.is_finite() && v > 0.0 => Ok(v),
            Some(v) => Err(value_error(key, "a positive number", format!("{v}"))),
        };
        let on_discard = c.on_discard();
        let min_step = c.min_step().unwrap_or(step / 1024.0);

        let o = raw.output;
        let variables = match o.variables {
            None => None,
            Some(list) => Some(
                list.iter()
                    .enumerate()
                    .map(|(i, v)| {
                        let key = format!("output.variables[{i}]");
                        let q = qualified(&key, v)?;
                        if !well_formed_pattern(&q.variable) {
                            return Err(value_error(
                                &key,
                                "a name whose `*`s are whole indices inside `[...]`, e.g. `cilia.cilium[*].r[*,1]`",
                                format!("{v:?}"),
                            ));
                        }
                        Ok(q)
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        let every = match o.every {
            None => 1,
            Some(0) => return Err(value_error("output.every", "at least 1", "0".to_owned())),
            Some(n) => n,
        };
        let progress_interval = positive("output.progress_interval", o.progress_interval, 1.0)?;

        let name = raw.name.unwrap_or_else(|| {
            file.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.starts_with('<'))
                .unwrap_or_else(|| "default".to_owned())
        });
        Ok(Scenario {
            file: file.to_owned(),
            name,
            start_time,
            stop_time,
            step,
            auto_connect: raw.auto_connect,
            coupling: CouplingConfig {
                settings: c,
                order,
                on_discard,
                min_step,
            },
            fmus,
            connections,
            output: OutputConfig {
                variables,
                every,
                progress_interval,
            },
        })
    }

    /// Number of communication steps and the grid `t_n = start_time + n * step`; the last
    /// step is shortened to end at `stop_time` unless the span is a whole number of steps
    /// (to a relative 1e-9). A step longer than the span is one step, to `stop_time`.
    pub fn communication_points(&self) -> u64 {
        let n = (self.stop_time - self.start_time) / self.step;
        let rounded = n.round();
        if rounded >= 1.0 && (n - rounded).abs() <= 1e-9 * rounded {
            rounded as u64
        } else {
            n.ceil().max(1.0) as u64
        }
    }

    /// The time of communication point `n` (`n <= communication_points()`).
    pub fn time_at(&self, n: u64) -> f64 {
        if n >= self.communication_points() {
            self.stop_time
        } else {
            self.start_time + n as f64 * self.step
        }
    }

    /// Replaces `{out}` in every String parameter value by the run's output folder `out`
    /// (e.g. `snapshot_folder = "{out}/vtk"` of the ASL fluid FMU writes its snapshots beside
    /// `results.csv`).
    pub fn set_output_folder(&mut self, out: &Path) {
        let out = out.display().to_string();
        for fmu in &mut self.fmus {
            for value in fmu.parameters.values_mut() {
                if let toml::Value::String(s) = value
                    && s.contains("{out}")
                {
                    *s = s.replace("{out}", &out);
                }
            }
        }
    }

    /// Two instances that `auto_connect` joined through the cilia interface must have the same
    /// cilia with the same nodes: otherwise the cilia or nodes that one has and the other lacks
    /// would be left silently unconnected (a row of 8 structures on a one-cilium fluid, say).
    /// Explicit `[[connection]]`s may join parts of the interfaces on purpose and are not checked.
    fn check_cilia_shapes(
        &self,
        descriptions: &[&SlaveDescription],
        connections: &[Connection],
    ) -> Result<(), ScenarioError> {
        let mut pairs: Vec<(usize, usize)> = connections
            .iter()
            .filter(|c| {
                c.automatic
                    && descriptions[c.from.instance].variables[c.from.variable]
                        .name
                        .starts_with("cilium[")
            })
            .map(|c| {
                let (a, b) = (c.from.instance, c.to.instance);
                (a.min(b), a.max(b))
            })
            .collect();
        pairs.sort_unstable();
        pairs.dedup();
        for (a, b) in pairs {
            let (shape_a, shape_b) = (cilia_shape(descriptions[a]), cilia_shape(descriptions[b]));
            if shape_a == shape_b {
                continue;
            }
            let who = |i: usize, shape: &BTreeMap<u32, u32>| {
                format!(
                    "`{}` ({}) with {}",
                    self.fmus[i].name,
                    descriptions[i].model_name,
                    describe_shape(shape)
                )
            };
            return Err(ScenarioError::Value {
                file: self.file.clone(),
                key: format!("fmu[{b}].path"),
                expected: format!(
                    "an FMU with the cilia of {}, since auto_connect wires the cilia interface by name \
                     and would leave the rest unconnected (use the packaging for that many cilia \
                     and nodes, or [[connection]]s for the part you mean)",
                    who(a, &shape_a)
                ),
                found: who(b, &shape_b),
            });
        }
        Ok(())
    }

    /// The variables that a run of consecutive `[output] variables` patterns (`patterns`, the
    /// first at `output.variables[first]`) match, in column order: by the indices the `*`s
    /// stand for (the first `*`'s, then the second's, ...; numerically, a pattern with fewer
    /// `*`s before one with more), then by the pattern's place in the list. So
    /// `cilium[*].phase`, `cilium[*].r[*,1]`, `cilium[*].r[*,2]` give cilium 1's phase,
    /// `r[1,1]`, `r[1,2]`, `r[2,1]`, ..., then cilium 2's. A pattern matches the variables of
    /// any causality but Strings; one that matches none is an error.
    fn expand_patterns(
        &self,
        descriptions: &[&SlaveDescription],
        first: usize,
        patterns: &[QualifiedName],
    ) -> Result<Vec<VarRef>, ScenarioError> {
        let mut columns: Vec<(Vec<u64>, usize, VarRef)> = Vec::new();
        for (p, q) in patterns.iter().enumerate() {
            let d = descriptions[q.instance];
            let parts: Vec<&str> = q.variable.split('*').collect();
            let before = columns.len();
            for (j, v) in d.variables.iter().enumerate() {
                if v.variable_type == VariableType::String {
                    continue;
                }
                if let Some(indices) = pattern_indices(&parts, &v.name) {
                    let r = VarRef {
                        instance: q.instance,
                        variable: j,
                    };
                    columns.push((indices, p, r));
                }
            }
            if columns.len() == before {
                let forms: BTreeSet<String> = d
                    .variables
                    .iter()
                    .filter(|v| v.variable_type != VariableType::String)
                    .map(|v| name_form(&v.name))
                    .collect();
                return Err(ScenarioError::UnmatchedPattern(Box::new(
                    UnmatchedPattern {
                        file: self.file.clone(),
                        key: format!("output.variables[{}]", first + p),
                        instance: self.fmus[q.instance].name.clone(),
                        model: d.model_name.clone(),
                        pattern: q.variable.clone(),
                        forms: forms.into_iter().collect(),
                    },
                )));
            }
        }
        // Stable: equal keys (one pattern, one name twice in a table) keep the table's order.
        columns.sort_by(|a, b| (&a.0, a.1).cmp(&(&b.0, b.1)));
        Ok(columns.into_iter().map(|(_, _, r)| r).collect())
    }

    /// Checks names against the slaves' variable tables (one description per `fmu` entry, in
    /// order) and resolves connections (explicit, then automatic), start values and the
    /// recorded variables.
    pub fn resolve(&self, descriptions: &[&SlaveDescription]) -> Result<SystemPlan, ScenarioError> {
        let file = &self.file;
        // Names to variables, once per instance: a scenario may name thousands of variables
        // of an FMU with 10^5 of them (`[output] variables` of a large array).
        let by_name: Vec<HashMap<&str, usize>> = descriptions
            .iter()
            .map(|d| {
                let mut m = HashMap::with_capacity(d.variables.len());
                for (j, v) in d.variables.iter().enumerate() {
                    m.entry(v.name.as_str()).or_insert(j);
                }
                m
            })
            .collect();
        let variable = |instance: usize, name: &str| {
            by_name[instance]
                .get(name)
                .map(|&j| (j, &descriptions[instance].variables[j]))
        };
        let unknown = |key: String,
                       instance: usize,
                       variable: &str,
                       expected,
                       expected_plural,
                       causalities: &[Causality]| {
            let d = descriptions[instance];
            ScenarioError::UnknownVariable(Box::new(UnknownVariable {
                file: file.clone(),
                key,
                instance: self.fmus[instance].name.clone(),
                model: d.model_name.clone(),
                variable: variable.to_owned(),
                expected,
                expected_plural,
                known: d
                    .names_with(causalities)
                    .into_iter()
                    .map(str::to_owned)
                    .collect(),
            }))
        };
        let value_error = |key: String, expected: String, found: String| ScenarioError::Value {
            file: file.clone(),
            key,
            expected,
            found,
        };
        let find =
            |key: &str, q: &QualifiedName, causality: Causality| -> Result<VarRef, ScenarioError> {
                let (expected, plural) = match causality {
                    Causality::Output => ("output", "outputs"),
                    _ => ("input", "inputs"),
                };
                match variable(q.instance, &q.variable) {
                    Some((index, v)) if v.causality == causality => {
                        if v.variable_type == VariableType::String {
                            return Err(value_error(
                                key.to_owned(),
                                "a variable that is not a String".to_owned(),
                                format!(
                                    "{} `{}.{}`",
                                    v.variable_type, self.fmus[q.instance].name, v.name
                                ),
                            ));
                        }
                        Ok(VarRef {
                            instance: q.instance,
                            variable: index,
                        })
                    }
                    _ => Err(unknown(
                        key.to_owned(),
                        q.instance,
                        &q.variable,
                        expected,
                        plural,
                        &[causality],
                    )),
                }
            };

        let mut connections: Vec<Connection> = Vec::new();
        for (i, c) in self.connections.iter().enumerate() {
            let from = find(&format!("connection[{i}].from"), &c.from, Causality::Output)?;
            let to = find(&format!("connection[{i}].to"), &c.to, Causality::Input)?;
            let type_of = |r: VarRef| descriptions[r.instance].variables[r.variable].variable_type;
            if type_of(from) != type_of(to) {
                return Err(value_error(
                    format!("connection[{i}].to"),
                    format!(
                        "an input of the type of `{}.{}` ({})",
                        self.fmus[from.instance].name,
                        c.from.variable,
                        type_of(from)
                    ),
                    format!(
                        "{} `{}.{}`",
                        type_of(to),
                        self.fmus[to.instance].name,
                        c.to.variable
                    ),
                ));
            }
            if let Some(j) = connections.iter().position(|k| k.to == to) {
                return Err(value_error(
                    format!("connection[{i}].to"),
                    "each input fed by one connection".to_owned(),
                    format!(
                        "`{}.{}` already fed by connection[{j}]",
                        self.fmus[to.instance].name, c.to.variable
                    ),
                ));
            }
            connections.push(Connection {
                from,
                to,
                automatic: false,
            });
        }
        if self.auto_connect {
            // the inputs the explicit connections feed (the automatic ones feed each input once)
            let explicit: HashSet<VarRef> = connections.iter().map(|c| c.to).collect();
            let mut outputs: HashMap<&str, Vec<VarRef>> = HashMap::new();
            for (i, d) in descriptions.iter().enumerate() {
                for (j, v) in d.variables.iter().enumerate() {
                    if v.causality == Causality::Output && v.variable_type != VariableType::String {
                        outputs.entry(v.name.as_str()).or_default().push(VarRef {
                            instance: i,
                            variable: j,
                        });
                    }
                }
            }
            for (i, d) in descriptions.iter().enumerate() {
                for (j, v) in d.variables.iter().enumerate() {
                    let to = VarRef {
                        instance: i,
                        variable: j,
                    };
                    if v.causality != Causality::Input
                        || v.variable_type == VariableType::String
                        || explicit.contains(&to)
                    {
                        continue;
                    }
                    let same_type = |s: &VarRef| {
                        descriptions[s.instance].variables[s.variable].variable_type
                            == v.variable_type
                    };
                    let sources: Vec<VarRef> = outputs
                        .get(v.name.as_str())
                        .map(|s| {
                            s.iter()
                                .copied()
                                .filter(|s| s.instance != i && same_type(s))
                                .collect()
                        })
                        .unwrap_or_default();
                    match sources.as_slice() {
                        [] => {}
                        [from] => connections.push(Connection {
                            from: *from,
                            to,
                            automatic: true,
                        }),
                        several => {
                            let names: Vec<String> = several
                                .iter()
                                .map(|s| format!("`{}.{}`", self.fmus[s.instance].name, v.name))
                                .collect();
                            return Err(value_error(
                                "auto_connect".to_owned(),
                                format!(
                                    "one output named `{}` for input `{}.{}`, or an explicit [[connection]] to it",
                                    v.name, self.fmus[i].name, v.name
                                ),
                                names.join(", "),
                            ));
                        }
                    }
                }
            }
        }

        self.check_cilia_shapes(descriptions, &connections)?;

        let mut start_values = Vec::new();
        for (i, fmu) in self.fmus.iter().enumerate() {
            let d = descriptions[i];
            for (name, value) in &fmu.parameters {
                let key = format!("fmu[{i}].parameters.{name}");
                let settable = [Causality::Parameter, Causality::Input];
                let Some((index, v)) =
                    variable(i, name).filter(|(_, v)| settable.contains(&v.causality))
                else {
                    return Err(unknown(
                        key,
                        i,
                        name,
                        "parameter or input",
                        "parameters and inputs",
                        &settable,
                    ));
                };
                let found = || format!("{} `{value}`", value.type_str());
                let start = match (v.variable_type, value) {
                    (VariableType::Real, toml::Value::Float(x)) => StartValue::Real(*x),
                    (VariableType::Real, toml::Value::Integer(x)) => StartValue::Real(*x as f64),
                    (
                        VariableType::Integer | VariableType::Enumeration,
                        toml::Value::Integer(x),
                    ) => StartValue::Integer(i32::try_from(*x).map_err(|_| {
                        value_error(key.clone(), "a 32-bit integer".to_owned(), found())
                    })?),
                    (VariableType::Boolean, toml::Value::Boolean(b)) => StartValue::Boolean(*b),
                    (VariableType::String, toml::Value::String(s)) => StartValue::String(s.clone()),
                    (t, _) => {
                        let expected = match t {
                            VariableType::Real => "a number (Real)",
                            VariableType::Integer | VariableType::Enumeration => "an integer",
                            VariableType::Boolean => "true or false (Boolean)",
                            VariableType::String => "a string",
                        };
                        return Err(value_error(
                            key,
                            format!("{expected} for `{}.{name}`", fmu.name),
                            found(),
                        ));
                    }
                };
                start_values.push((
                    VarRef {
                        instance: i,
                        variable: index,
                    },
                    start,
                ));
            }
            if let Some(random) = fmu.random_phases {
                let phases: Vec<(usize, u64)> = d
                    .variables
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| {
                        v.causality == Causality::Parameter
                            && v.variable_type == VariableType::Real
                            && !fmu.parameters.contains_key(&v.name)
                    })
                    .filter_map(|(index, v)| {
                        let cilium = v.name.strip_prefix("cilium[")?.strip_suffix("].phi")?;
                        Some((index, cilium.parse().ok()?))
                    })
                    .collect();
                if phases.is_empty() && !d.variables.iter().any(|v| v.name.ends_with("].phi")) {
                    return Err(value_error(
                        format!("fmu[{i}].random_phases"),
                        "an FMU with Real parameters `cilium[i].phi`".to_owned(),
                        format!("instance `{}` ({}) has none", fmu.name, d.model_name),
                    ));
                }
                for (index, cilium) in phases {
                    start_values.push((
                        VarRef {
                            instance: i,
                            variable: index,
                        },
                        StartValue::Real(random_phase(random.seed, cilium)),
                    ));
                }
            }
        }

        let recorded = match &self.output.variables {
            None => descriptions
                .iter()
                .enumerate()
                .flat_map(|(i, d)| {
                    d.variables
                        .iter()
                        .enumerate()
                        .filter(|(_, v)| {
                            v.causality == Causality::Output
                                && v.variable_type != VariableType::String
                        })
                        .map(move |(j, _)| VarRef {
                            instance: i,
                            variable: j,
                        })
                })
                .collect(),
            Some(list) => {
                // Each variable once, at its first place; consecutive patterns are expanded
                // together (see `expand_patterns`).
                let mut recorded = Vec::with_capacity(list.len());
                let mut seen: HashSet<VarRef> = HashSet::with_capacity(list.len());
                let mut k = 0;
                while k < list.len() {
                    let q = &list[k];
                    if is_pattern(&q.variable) {
                        let end = k + list[k..]
                            .iter()
                            .take_while(|q| is_pattern(&q.variable))
                            .count();
                        for r in self.expand_patterns(descriptions, k, &list[k..end])? {
                            if seen.insert(r) {
                                recorded.push(r);
                            }
                        }
                        k = end;
                        continue;
                    }
                    let key = format!("output.variables[{k}]");
                    k += 1;
                    let Some((index, v)) = variable(q.instance, &q.variable) else {
                        let all = [
                            Causality::Output,
                            Causality::Input,
                            Causality::Parameter,
                            Causality::CalculatedParameter,
                            Causality::Local,
                        ];
                        return Err(unknown(
                            key,
                            q.instance,
                            &q.variable,
                            "variable",
                            "variables",
                            &all,
                        ));
                    };
                    if v.variable_type == VariableType::String {
                        return Err(value_error(
                            key,
                            "a variable that is not a String".to_owned(),
                            format!(
                                "{} `{}.{}`",
                                v.variable_type, self.fmus[q.instance].name, v.name
                            ),
                        ));
                    }
                    let r = VarRef {
                        instance: q.instance,
                        variable: index,
                    };
                    if seen.insert(r) {
                        recorded.push(r);
                    }
                }
                recorded
            }
        };

        Ok(SystemPlan {
            instances: self.fmus.iter().map(|f| f.name.clone()).collect(),
            connections,
            start_values,
            recorded,
        })
    }
}
