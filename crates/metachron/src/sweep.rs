//! `metachron sweep`: one scenario run over a list of values of one FMU parameter, the runs in
//! parallel, each analysed as `metachron analyze` does, with a table and plots of the
//! analysis figures against the value (`docs/scenario.md`, "Sweeps").

use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::scenario::{Scenario, ScenarioError};
use crate::simulation::{RunError, RunOptions, run_to_dir};

/// What is swept: `instance.parameter` over `values`.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The FMU instance (its `name` in the scenario).
    pub instance: String,
    /// The parameter or input of that instance, as in its `parameters` table.
    pub parameter: String,
    /// The values, in order.
    pub values: Vec<toml::Value>,
}

impl Sweep {
    /// `"INSTANCE.PARAMETER"` (instance names have no `.`) and a comma-separated list of
    /// values, each a TOML number, Boolean or string (`0.5`, `3`, `true`, `"load"`).
    pub fn parse(key: &str, values: &str) -> Result<Self, String> {
        let (instance, parameter) = key.split_once('.').ok_or_else(|| {
            format!("--parameter `{key}`: expected INSTANCE.PARAMETER, e.g. `cilia.phase_rate`")
        })?;
        let values = values
            .split(',')
            .map(|v| {
                let v = v.trim();
                toml::from_str::<toml::Table>(&format!("v = {v}"))
                    .ok()
                    .and_then(|mut t| t.remove("v"))
                    .ok_or_else(|| {
                        format!(
                            "--values: `{v}` is not a TOML value (a number, true/false, or a \
                             string in double quotes)"
                        )
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        if values.is_empty() || instance.is_empty() || parameter.is_empty() {
            return Err(format!(
                "--parameter `{key}`: expected INSTANCE.PARAMETER and values"
            ));
        }
        Ok(Self {
            instance: instance.to_owned(),
            parameter: parameter.to_owned(),
            values,
        })
    }

    /// The folder of the run of value `k` inside the sweep's folder.
    pub fn run_folder(&self, out: &Path, k: usize) -> PathBuf {
        out.join(format!("{:02}-{}", k + 1, label(&self.values[k])))
    }
}

/// A value as a folder-name-safe label.
fn label(value: &toml::Value) -> String {
    let text = match value {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    text.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "+-.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// One run of a sweep.
#[derive(Debug)]
pub struct SweepRun {
    /// The value.
    pub value: toml::Value,
    /// Its output folder.
    pub out: PathBuf,
    /// Wall time of its coupled loop \[s\], when it ran to its end.
    pub loop_seconds: Option<f64>,
    /// Its analysis, where its results hold cilia.
    pub analysis: Option<metachron_analysis::Analysis>,
    /// Why it failed or was not analysed.
    pub error: Option<String>,
}

/// Runs `scenario` (read from `file`) once per value of `sweep`, `jobs` at a time, into
/// `out/NN-VALUE/`; analyses each run whose results hold cilia; writes `out/sweep.csv` and a
/// plot `out/sweep-FIGURE.png` of each analysis figure against the value.
///
/// # Errors
/// A scenario whose instance does not exist is refused before anything runs; a run that
/// fails is reported in its row (`error`), the others go on.
pub fn run_sweep(
    scenario: &Scenario,
    sweep: &Sweep,
    out: &Path,
    jobs: usize,
    options: &RunOptions,
) -> Result<Vec<SweepRun>, RunError> {
    let Some(instance) = scenario.fmus.iter().position(|f| f.name == sweep.instance) else {
        let names: Vec<&str> = scenario.fmus.iter().map(|f| f.name.as_str()).collect();
        return Err(RunError::Scenario(ScenarioError::Value {
            file: scenario.file.clone(),
            key: "--parameter".to_owned(),
            expected: format!("INSTANCE.PARAMETER with one of the instances {names:?}"),
            found: format!("`{}.{}`", sweep.instance, sweep.parameter),
        }));
    };
    std::fs::create_dir_all(out).map_err(|source| RunError::Output {
        path: out.to_owned(),
        source,
    })?;
    let next = AtomicUsize::new(0);
    let runs: Mutex<Vec<Option<SweepRun>>> =
        Mutex::new((0..sweep.values.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, sweep.values.len()) {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(value) = sweep.values.get(k) else {
                        break;
                    };
                    let run = one_run(scenario, instance, sweep, k, out, options);
                    if options.progress {
                        eprintln!(
                            "metachron sweep: {}.{} = {value}: {}",
                            sweep.instance,
                            sweep.parameter,
                            run.error.as_deref().unwrap_or("done")
                        );
                    }
                    runs.lock().expect("no run panics holding the lock")[k] = Some(run);
                }
            });
        }
    });
    let runs: Vec<SweepRun> = runs
        .into_inner()
        .expect("no run panics holding the lock")
        .into_iter()
        .map(|r| r.expect("every value ran"))
        .collect();
    write_table(sweep, &runs, out)?;
    plot(sweep, &runs, out);
    Ok(runs)
}

fn one_run(
    scenario: &Scenario,
    instance: usize,
    sweep: &Sweep,
    k: usize,
    out: &Path,
    options: &RunOptions,
) -> SweepRun {
    let mut scenario = scenario.clone();
    let value = sweep.values[k].clone();
    scenario.fmus[instance]
        .parameters
        .insert(sweep.parameter.clone(), value.clone());
    let dir = sweep.run_folder(out, k);
    let quiet = RunOptions {
        progress: false,
        ..options.clone()
    };
    let mut run = SweepRun {
        value,
        out: dir.clone(),
        loop_seconds: None,
        analysis: None,
        error: None,
    };
    match run_to_dir(scenario, &dir, &quiet) {
        Ok(summary) => {
            run.loop_seconds = Some(summary.loop_seconds);
            match metachron_analysis::write_outputs(&dir.join("results.csv"), &dir) {
                Ok(a) => run.analysis = Some(a),
                Err(e) => run.error = Some(format!("not analysed: {e}")),
            }
        }
        Err(e) => run.error = Some(e.to_string()),
    }
    run
}

/// The figures of the table and the plots: name, unit, value.
type Figure = (
    &'static str,
    &'static str,
    fn(&metachron_analysis::Analysis) -> Option<f64>,
);

const FIGURES: [Figure; 7] = [
    ("frequency", "Hz", |a| Some(a.frequency)),
    ("kuramoto", "-", |a| Some(a.kuramoto)),
    ("phase_locking", "-", |a| a.phase_locking),
    ("cycles_to_synchronise", "cycles", |a| {
        a.cycles_to_synchronise
    }),
    ("wavelength_spacings", "spacings", |a| {
        a.wave.wavelength_spacings
    }),
    ("flux_per_cycle", "m3", |a| {
        a.flux.as_ref().map(|f| f.per_cycle)
    }),
    ("work_per_cycle", "J", |a| {
        a.power.as_ref().map(|p| p.per_cycle)
    }),
];

fn write_table(sweep: &Sweep, runs: &[SweepRun], out: &Path) -> Result<(), RunError> {
    let mut text = format!("{}.{},loop_seconds", sweep.instance, sweep.parameter);
    for (name, _, _) in FIGURES {
        text.push(',');
        text.push_str(name);
    }
    text.push_str(",direction,error\n");
    let number = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x:e}"));
    for r in runs {
        text.push_str(&label_csv(&r.value));
        text.push(',');
        text.push_str(&number(r.loop_seconds));
        for (_, _, get) in FIGURES {
            text.push(',');
            text.push_str(&number(r.analysis.as_ref().and_then(get)));
        }
        let direction = r
            .analysis
            .as_ref()
            .map_or(String::new(), |a| format!("{:?}", a.wave.direction));
        let error = r.error.as_deref().unwrap_or("").replace('"', "'");
        text.push_str(&format!(",{direction},\"{error}\"\n"));
    }
    let path = out.join("sweep.csv");
    std::fs::write(&path, text).map_err(|source| RunError::Output { path, source })
}

fn label_csv(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => format!("\"{}\"", s.replace('"', "'")),
        other => other.to_string(),
    }
}

/// `out/sweep-FIGURE.png` for each figure that has a value in at least two runs, when the
/// swept values are numbers. A plot is a convenience: a failure is printed, not returned.
fn plot(sweep: &Sweep, runs: &[SweepRun], out: &Path) {
    let x = |v: &toml::Value| v.as_float().or_else(|| v.as_integer().map(|i| i as f64));
    for (name, unit, get) in FIGURES {
        let points: Vec<(f64, f64)> = runs
            .iter()
            .filter_map(|r| Some((x(&r.value)?, r.analysis.as_ref().and_then(get)?)))
            .collect();
        if points.len() < 2 {
            continue;
        }
        let file = out.join(format!("sweep-{name}.png"));
        let key = format!("{}.{}", sweep.instance, sweep.parameter);
        if let Err(e) = metachron_plot::plot_curves(
            &[(name.to_owned(), points)],
            &format!("{name} against {key}"),
            &key,
            &format!("{name} [{unit}]"),
            &file,
        ) {
            eprintln!("metachron sweep: no plot of {name}: {e}");
        }
    }
}
