//! # metachron-cilia-tests
//!
//! The physics of the cilia FMUs checked **through the master**: the packaged FMUs of
//! `target/fmu` (`Filament`, `FilamentPassive`, `FilamentRow8`, `Rft`, `RftRow8`, built by
//! `cargo xtask fmu`) coupled by the `metachron` library exactly as `metachron run` couples
//! them. The in-process counterparts of these checks live in `crates/filament/tests`; here the
//! FMI layer, the variable tables, the automatic wiring and the coupling algorithms are part of
//! what is tested.
//!
//! This library holds what the tests, the benchmark and the `coupling_table` example share:
//! where the FMUs are, the packaged physical parameters, a scenario builder for the structure
//! (instance `cilia`) and fluid (instance `fluid`) pair, and a run that returns the recorded
//! columns.
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};

use metachron::output::{CsvRecorder, Summary};
use metachron::{Scenario, Simulation};
use metachron_filament::{FilamentParams, ResistiveForceTheory, RftConfig};

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// `target/fmu/<name>.fmu` (or `$METACHRON_FMU_DIR/<name>.fmu`); panics with instructions when
/// it is missing.
pub fn fmu(name: &str) -> PathBuf {
    let dir = std::env::var_os("METACHRON_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("target/fmu"));
    let path = dir.join(format!("{name}.fmu"));
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with `cargo xtask fmu` in {} (or point \
         METACHRON_FMU_DIR at a folder holding {name}.fmu)",
        path.display(),
        repo_root().display()
    );
    path
}

/// The Python interpreter of `METACHRON_PYTHON`, checked to import `modules` (e.g. `fmpy`,
/// `pythonfmu`); panics with instructions when it is unset or lacks one of them (the checks
/// that need Python fail rather than skip).
pub fn python(modules: &[&str]) -> PathBuf {
    let hint = "set METACHRON_PYTHON to a Python with the pinned packages of \
                tests/fmpy/requirements.txt, e.g. `python3 -m venv .venv && .venv/bin/pip \
                install -r tests/fmpy/requirements.txt` in the repository root, then \
                `METACHRON_PYTHON=$PWD/.venv/bin/python cargo test -p metachron-cilia-tests` \
                (tests/run.sh does this)";
    let Some(python) = std::env::var_os("METACHRON_PYTHON").map(PathBuf::from) else {
        panic!("METACHRON_PYTHON is not set: {hint}");
    };
    for module in modules {
        let status = std::process::Command::new(&python)
            .args(["-c", &format!("import {module}")])
            .status()
            .unwrap_or_else(|e| {
                panic!(
                    "cannot run METACHRON_PYTHON={}: {e}; {hint}",
                    python.display()
                )
            });
        assert!(
            status.success(),
            "METACHRON_PYTHON={} cannot import {module}: {hint}",
            python.display()
        );
    }
    python
}

/// The physical parameters the FMUs were packaged with, read from their resource files
/// (`fmu/filament/resources/single/config.toml`, `fmu/rft/resources/single/config.toml`), so
/// that the analytic predictions use exactly the packaged values.
#[derive(Debug, Clone)]
pub struct Packaged {
    /// Filament geometry and material.
    pub filament: FilamentParams,
    /// Beat frequency of the active moment \[Hz\].
    pub frequency: f64,
    /// Base spacing of the row \[m\].
    pub spacing: f64,
    /// Phase lag between neighbours of the row \[rad\].
    pub phase_lag: f64,
    /// The drag law of the fluid FMU.
    pub rft: RftConfig,
}

fn table(path: &Path) -> toml::Table {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    text.parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn field<T: serde::de::DeserializeOwned>(t: &toml::Table, key: &str, file: &str) -> T {
    t.get(key)
        .unwrap_or_else(|| panic!("{file}: no `{key}`"))
        .clone()
        .try_into()
        .unwrap_or_else(|e| panic!("{file}: `{key}`: {e}"))
}

impl Packaged {
    /// Reads the resource files of the single-cilium packagings.
    pub fn read() -> Self {
        let root = repo_root();
        let s = "fmu/filament/resources/single/config.toml";
        let structure = table(&root.join(s));
        let active: toml::Table = field(&structure, "active", s);
        let row: toml::Table = field(&structure, "row", s);
        let f = "fmu/rft/resources/single/config.toml";
        let fluid = table(&root.join(f));
        Self {
            filament: field(&structure, "filament", s),
            frequency: field(&active, "frequency", s),
            spacing: field(&row, "spacing", s),
            phase_lag: field(&row, "phase_lag", s),
            rft: field(&fluid, "rft", f),
        }
    }

    /// Beat period 1/f \[s\].
    pub fn period(&self) -> f64 {
        1.0 / self.frequency
    }

    /// Normal drag coefficient zeta_n of the fluid FMU's drag law \[N s/m²\].
    pub fn zeta_normal(&self) -> f64 {
        ResistiveForceTheory::new(self.rft.clone())
            .expect("packaged RFT configuration")
            .zeta_normal()
    }

    /// Nodes per cilium.
    pub fn nodes(&self) -> usize {
        self.filament.segments + 1
    }
}

/// How the structure and the fluid are coupled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    /// `jacobi`.
    Jacobi,
    /// `gauss-seidel` in the order `["cilia", "fluid"]` (paper Section 4.4).
    GaussSeidel,
    /// `aitken`: strong coupling with rollback, Aitken relaxation.
    Aitken,
    /// `iqn-ils`: strong coupling with rollback, interface quasi-Newton.
    IqnIls,
}

impl Algorithm {
    /// Every algorithm of the master.
    pub const ALL: [Algorithm; 4] = [
        Algorithm::Jacobi,
        Algorithm::GaussSeidel,
        Algorithm::Aitken,
        Algorithm::IqnIls,
    ];

    /// The name in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Jacobi => "jacobi",
            Algorithm::GaussSeidel => "gauss-seidel",
            Algorithm::Aitken => "aitken",
            Algorithm::IqnIls => "iqn-ils",
        }
    }
}

/// A scenario of one structural FMU (instance `cilia`) and optionally one fluid FMU (instance
/// `fluid`), automatically wired, as TOML text for [`Scenario::from_toml`].
#[derive(Debug, Clone)]
pub struct CiliaScenario {
    /// The structural FMU.
    pub structure: PathBuf,
    /// The fluid FMU, if any.
    pub fluid: Option<PathBuf>,
    /// Communication step \[s\].
    pub step: f64,
    /// Stop time \[s\] (start at 0).
    pub stop_time: f64,
    /// The coupling algorithm.
    pub algorithm: Algorithm,
    /// The fluid's `implicit_interface` parameter (false: the paper's explicit splitting).
    pub implicit_interface: bool,
    /// Wire the fluid's `F` to the structure's `Frest` explicitly and leave `R` unconnected
    /// (the paper's splitting for a fluid that offers only `F`), instead of the automatic
    /// same-name wiring.
    pub force_to_frest: bool,
    /// Extra lines of the `[coupling]` table, e.g. the tolerance of a strong coupling.
    pub coupling_extra: String,
    /// Parameter and input start values of the structure, by variable name.
    pub structure_parameters: Vec<(String, f64)>,
    /// Recorded variables (`instance.variable`); empty records every output.
    pub recorded: Vec<String>,
    /// Record every n-th communication point.
    pub every: u64,
}

impl CiliaScenario {
    /// `steps_per_cycle` communication steps per beat cycle for `cycles` cycles of the packaged
    /// beat, Gauss-Seidel with the implicit interface, recording `recorded`.
    pub fn beat(
        structure: PathBuf,
        fluid: PathBuf,
        steps_per_cycle: u64,
        cycles: u64,
        recorded: Vec<String>,
    ) -> Self {
        let period = Packaged::read().period();
        Self {
            structure,
            fluid: Some(fluid),
            step: period / steps_per_cycle as f64,
            stop_time: period * cycles as f64,
            algorithm: Algorithm::GaussSeidel,
            implicit_interface: true,
            force_to_frest: false,
            coupling_extra: String::new(),
            structure_parameters: Vec::new(),
            recorded,
            every: 1,
        }
    }

    /// The structure (`FilamentPassive`) alone, `cilium[1].theta0 = bend` \[rad\]: for
    /// cantilever and relaxation checks; add a fluid with [`CiliaScenario::fluid`].
    pub fn passive(bend: f64, step: f64, stop_time: f64, recorded: Vec<String>) -> Self {
        Self {
            structure: fmu("FilamentPassive"),
            fluid: None,
            step,
            stop_time,
            algorithm: Algorithm::GaussSeidel,
            implicit_interface: true,
            force_to_frest: false,
            coupling_extra: String::new(),
            structure_parameters: vec![("cilium[1].theta0".to_owned(), bend)],
            recorded,
            every: 1,
        }
    }

    /// The scenario text.
    pub fn to_toml(&self) -> String {
        let mut text = format!(
            "name = \"cilia\"\nstart_time = 0.0\nstop_time = {:?}\nstep = {:?}\nauto_connect = {}\n\n[coupling]\nalgorithm = \"{}\"\n",
            self.stop_time,
            self.step,
            !self.force_to_frest,
            self.algorithm.name()
        );
        if self.algorithm == Algorithm::GaussSeidel && self.fluid.is_some() {
            text += "order = [\"cilia\", \"fluid\"]\n";
        }
        text += &self.coupling_extra;
        text += &format!(
            "\n[[fmu]]\nname = \"cilia\"\npath = {:?}\n",
            self.structure.display().to_string()
        );
        if !self.structure_parameters.is_empty() {
            text += "[fmu.parameters]\n";
            for (name, value) in &self.structure_parameters {
                text += &format!("{name:?} = {value:?}\n");
            }
        }
        if let Some(fluid) = &self.fluid {
            text += &format!(
                "\n[[fmu]]\nname = \"fluid\"\npath = {:?}\nparameters = {{ implicit_interface = {} }}\n",
                fluid.display().to_string(),
                self.implicit_interface
            );
        }
        if self.force_to_frest {
            text += &self.explicit_connections();
        }
        text += &format!(
            "\n[output]\nevery = {}\nprogress_interval = 1e9\n",
            self.every
        );
        if !self.recorded.is_empty() {
            let list: Vec<String> = self.recorded.iter().map(|v| format!("{v:?}")).collect();
            text += &format!("variables = [{}]\n", list.join(", "));
        }
        text
    }

    /// Connections of cilium 1 of a one-cilium pair without automatic wiring: `r` and `v` to
    /// the fluid, the fluid's `F` to `Frest`, `R` left at its start value 0.
    fn explicit_connections(&self) -> String {
        let nodes = Packaged::read().nodes();
        let mut text = String::new();
        let mut connect = |from: String, to: String| {
            text += &format!("\n[[connection]]\nfrom = {from:?}\nto = {to:?}\n");
        };
        for j in 1..=nodes {
            for a in 1..=3 {
                for field in ["r", "v"] {
                    let name = format!("cilium[1].{field}[{j},{a}]");
                    connect(format!("cilia.{name}"), format!("fluid.{name}"));
                }
                connect(
                    format!("fluid.cilium[1].F[{j},{a}]"),
                    format!("cilia.cilium[1].Frest[{j},{a}]"),
                );
            }
        }
        text
    }

    /// Runs it (see [`run`]).
    pub fn run(&self) -> Run {
        let scenario =
            Scenario::from_toml(&self.to_toml(), Path::new("cilia.toml"), Path::new("/"))
                .expect("scenario");
        run(scenario)
    }
}

/// Names of the positions of all nodes of cilium `i` (1-based) of instance `cilia`, x and y.
pub fn positions(cilium: usize, nodes: usize) -> Vec<String> {
    (1..=nodes)
        .flat_map(|j| (1..=2).map(move |a| format!("cilia.cilium[{cilium}].r[{j},{a}]")))
        .collect()
}

/// Discrete bending energy of a centreline from its node positions (x, y pairs, base first):
/// sum over the nodes b of EI / (2 l_b) (theta_b - theta_{b-1})^2, clamp theta_{-1} = 0.
pub fn bending_energy(p: &Packaged, xy: &[f64]) -> f64 {
    let n = p.filament.segments;
    let h = p.filament.length / n as f64;
    let mut previous = 0.0;
    let mut energy = 0.0;
    for k in 0..n {
        let (dx, dy) = (xy[2 * k + 2] - xy[2 * k], xy[2 * k + 3] - xy[2 * k + 1]);
        let theta = dy.atan2(dx);
        let l = if k == 0 { h / 2.0 } else { h };
        energy += p.filament.bending_rigidity / (2.0 * l) * (theta - previous).powi(2);
        previous = theta;
    }
    energy
}

/// What a run recorded.
#[derive(Debug)]
pub struct Run {
    /// Column names after `time` (`instance.variable`).
    pub columns: Vec<String>,
    /// Rows: time, then the columns.
    pub rows: Vec<Vec<f64>>,
    /// The run's summary.
    pub summary: Summary,
    /// Why it stopped early, if it did.
    pub error: Option<String>,
}

impl Run {
    /// Panics with the error if the run did not reach its stop time.
    pub fn completed(self) -> Self {
        if let Some(e) = &self.error {
            panic!("the run failed: {e}");
        }
        self
    }

    /// Index of a column in a row (time is 0).
    pub fn column(&self, name: &str) -> usize {
        1 + self
            .columns
            .iter()
            .position(|c| c == name)
            .unwrap_or_else(|| panic!("no column {name} (recorded: {:?})", self.columns))
    }

    /// The recorded series of a column.
    pub fn series(&self, name: &str) -> Vec<f64> {
        let c = self.column(name);
        self.rows.iter().map(|r| r[c]).collect()
    }

    /// The times of the rows.
    pub fn times(&self) -> Vec<f64> {
        self.rows.iter().map(|r| r[0]).collect()
    }
}

/// Runs a scenario in process, recording into a temporary `results.csv`, and reads it back.
pub fn run(scenario: Scenario) -> Run {
    let mut simulation = Simulation::new(scenario).expect("the scenario loads");
    let dir = tempfile::tempdir().expect("temporary folder");
    let csv = dir.path().join("results.csv");
    let columns = simulation.columns();
    let mut recorder = CsvRecorder::create(&csv, &columns).expect("results.csv");
    let (summary, error) = simulation.run(Some(&mut recorder), false);
    drop(recorder);
    let (header, rows) = read_csv(&csv);
    assert_eq!(header[1..], columns[..], "results.csv header");
    Run {
        columns,
        rows,
        summary,
        error: error.map(|e| e.to_string()),
    }
}

/// The same scenario file coupled by fmpy's FMU2Slave (`examples/fmpy/couple.py`, Gauss-Seidel
/// like `metachron`) with the interpreter `python`, read back with the columns of `ours`
/// (asserted equal) and its summary.
pub fn couple_with_fmpy(python: &Path, file: &Path, ours: &Run) -> Run {
    let root = repo_root();
    let dir = tempfile::tempdir().expect("temporary folder");
    let csv = dir.path().join("fmpy.csv");
    let output = std::process::Command::new(python)
        .arg(root.join("examples/fmpy/couple.py"))
        .arg(file)
        .arg("--out")
        .arg(&csv)
        .current_dir(&root)
        .output()
        .expect("python runs");
    assert!(
        output.status.success(),
        "couple.py failed:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    let (header, rows) = read_csv(&csv);
    assert_eq!(header[1..], ours.columns[..], "same columns");
    Run {
        columns: header[1..].to_vec(),
        rows,
        summary: ours.summary.clone(),
        error: None,
    }
}

/// Reads a results CSV (quoted fields allowed in the header): header and rows.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut lines = text.lines();
    let header = split_csv(lines.next().expect("a header line"));
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| {
                    v.parse()
                        .unwrap_or_else(|e| panic!("{}: {v:?}: {e}", path.display()))
                })
                .collect()
        })
        .collect();
    (header, rows)
}

/// Splits a CSV line into fields, honouring double quotes.
fn split_csv(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => fields.push(std::mem::take(&mut field)),
            c => field.push(c),
        }
    }
    fields.push(field);
    fields
}

/// Largest distance between the nodes of two recorded centrelines (x, y pairs of the same
/// length), over all rows whose times match: the error measure of the coupling study.
pub fn max_distance(a: &Run, b: &Run, names: &[String]) -> f64 {
    let (ca, cb): (Vec<usize>, Vec<usize>) =
        names.iter().map(|n| (a.column(n), b.column(n))).unzip();
    let mut worst = 0.0_f64;
    let mut matched = 0;
    for ra in &a.rows {
        let Some(rb) = b
            .rows
            .iter()
            .find(|rb| (rb[0] - ra[0]).abs() <= 1e-9 * ra[0].abs().max(1e-300))
        else {
            continue;
        };
        matched += 1;
        for k in (0..names.len()).step_by(2) {
            let dx = ra[ca[k]] - rb[cb[k]];
            let dy = ra[ca[k + 1]] - rb[cb[k + 1]];
            worst = worst.max(dx.hypot(dy));
        }
    }
    assert!(matched > 0, "no common times between the runs");
    worst
}

/// Largest relative difference between the same columns of two runs with the same time grid:
/// |a - b| / max(|a|, |b|), with 0 where both are 0.
pub fn max_relative_difference(a: &Run, b: &Run, names: &[String]) -> f64 {
    assert_eq!(a.rows.len(), b.rows.len(), "same number of rows");
    let mut worst = 0.0_f64;
    for name in names {
        let (ca, cb) = (a.column(name), b.column(name));
        for (ra, rb) in a.rows.iter().zip(&b.rows) {
            assert_eq!(ra[0], rb[0], "same time grid");
            let (x, y) = (ra[ca], rb[cb]);
            let scale = x.abs().max(y.abs());
            if scale > 0.0 {
                worst = worst.max((x - y).abs() / scale);
            }
        }
    }
    worst
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_with_quotes_and_commas_split_correctly() {
        assert_eq!(
            split_csv("time,\"cilia.cilium[1].r[2,1]\",\"a\"\"b\""),
            ["time", "cilia.cilium[1].r[2,1]", "a\"b"]
        );
    }

    #[test]
    fn packaged_parameters_are_the_airway_presets() {
        let p = Packaged::read();
        assert_eq!(p.filament, FilamentParams::airway());
        assert_eq!(p.rft, RftConfig::airway());
        assert_eq!(p.frequency, 14.0);
    }
}
