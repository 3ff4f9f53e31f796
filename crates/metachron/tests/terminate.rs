//! An FMU that ends the simulation (`fmi2DoStep` answers `fmi2Discard` with `fmi2Terminated`
//! true, FMI 2.0 section 4.2.3) ends the run there, as fmpy's `simulate_fmu` ends it: a
//! normal end (`completed`, `ended_by`), not a failed step. Through the loader with the
//! project's `Counter` (it ends where its count would leave the Integer range, its
//! `fmi2LastSuccessfulTime` the start of that step), and through the coupled system with a
//! slave that reaches the end of its last step first (as the Stair model of the Modelica
//! Reference FMUs does when its counter reaches 10).

mod common;

use std::path::Path;

use metachron::coupling::settings::{AitkenSettings, IqnIlsSettings};
use metachron::coupling::{
    Aitken, CoupledSystem, CouplingAlgorithm, Ended, GaussSeidel, IqnIls, Jacobi, StrongCoupling,
};
use metachron::scenario::{Connection, SystemPlan, VarRef};
use metachron::slave::{
    Causality, Slave, SlaveDescription, SlaveError, StepOutcome, VariableInfo, VariableType,
};
use metachron::{RunOptions, Scenario, run_to_dir};

/// A Counter counting by 10^9 from 0 in steps of 0.1 s: 10^9 at 0.1 s, 2 x 10^9 at 0.2 s;
/// the step from 0.2 s would pass i32::MAX (2147483647) and ends the simulation.
fn counter_scenario(dir: &Path, coupling: &str, every: u32) -> std::path::PathBuf {
    let text = format!(
        r#"
stop_time = 1.0
step = 0.1
{coupling}

[[fmu]]
name = "counter"
path = "{counter}"
parameters = {{ increment = 1000000000, enabled = true }}

[output]
every = {every}
"#,
        counter = common::fmu("Counter").display(),
    );
    let path = dir.join(format!("counter-{every}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn rows(out: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(out.join("results.csv")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time,counter.count,counter.even,counter.phase,counter.x"
    );
    lines.map(str::to_owned).collect()
}

#[test]
fn counter_that_leaves_the_integer_range_ends_the_run_at_the_start_of_that_step() {
    let dir = tempfile::tempdir().unwrap();
    let row = |t: &str, count: i64| {
        format!(
            "{t},{count},{},{},{:?}",
            i32::from(count % 2 == 0),
            count % 3 + 1,
            count as f64
        )
    };
    let all = [
        row("0.0", 0),
        row("0.1", 1_000_000_000),
        row("0.2", 2_000_000_000),
    ];
    // (coupling table, output.every, expected rows): gauss-seidel keeps no state to restore,
    // so the end at 0.2 s gets a row only as a recorded point; with the state restored
    // (on_discard = "halve", strong coupling) the run records its end.
    let cases = [
        ("", 1, all.to_vec()),
        ("", 4, vec![all[0].clone()]),
        (
            "[coupling]\nalgorithm = \"gauss-seidel\"\non_discard = \"halve\"",
            4,
            vec![all[0].clone(), all[2].clone()],
        ),
        ("[coupling]\nalgorithm = \"jacobi\"", 1, all.to_vec()),
    ];
    for (k, (coupling, every, expected)) in cases.into_iter().enumerate() {
        let file = counter_scenario(dir.path(), coupling, every);
        let out = dir.path().join(format!("out-{k}"));
        let summary = run_to_dir(
            Scenario::from_file(&file).unwrap(),
            &out,
            &RunOptions::default(),
        )
        .unwrap_or_else(|e| panic!("case {k} ({coupling:?}, every {every}): {e}"));
        assert!(summary.completed, "case {k}: {:?}", summary.error);
        assert_eq!(summary.error, None, "case {k}");
        let ended = summary.ended_by.as_ref().expect("ended_by");
        assert_eq!(ended.instance, "counter", "case {k}");
        assert_eq!(ended.time, 0.2, "case {k}: ended at the start of the step");
        assert_eq!(summary.end_time, 0.2, "case {k}");
        assert_eq!(
            summary.steps, 2,
            "case {k}: the step that ended it is not counted"
        );
        assert_eq!(
            summary.rejected_steps, 0,
            "case {k}: an end is no rejected step"
        );
        assert_eq!(
            rows(&out),
            expected,
            "case {k} ({coupling:?}, every {every})"
        );
        assert_eq!(summary.rows, expected.len() as u64, "case {k}");
        let json = std::fs::read_to_string(out.join("summary.json")).unwrap();
        assert!(
            json.contains(
                "\"ended_by\": {\n    \"instance\": \"counter\",\n    \"time\": 0.2\n  }"
            ),
            "case {k}: {json}"
        );
    }
}

#[test]
fn a_run_to_the_stop_time_has_no_ended_by() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(counter_scenario(dir.path(), "", 1))
        .unwrap()
        .replace("increment = 1000000000", "increment = 3");
    let file = dir.path().join("counter-3.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let summary = run_to_dir(
        Scenario::from_file(&file).unwrap(),
        &out,
        &RunOptions::default(),
    )
    .unwrap();
    assert!(summary.completed);
    assert_eq!(summary.ended_by, None);
    assert_eq!(summary.end_time, 1.0);
    assert_eq!(rows(&out).last().unwrap(), "1.0,30,1,1,30.0");
    let json = std::fs::read_to_string(out.join("summary.json")).unwrap();
    assert!(json.contains("\"ended_by\": null"), "{json}");
}

/// A slave with one Real output `x` (the number of steps taken) and one Real input `u`, that
/// ends the simulation in its step number `end_at` (from 1): at the end of that step when
/// `reaches_end`, otherwise at its start; or, when `discards`, discards that step.
#[derive(Debug)]
struct Ending {
    d: SlaveDescription,
    steps: u32,
    saved: u32,
    end_at: u32,
    reaches_end: bool,
    discards: bool,
}

impl Ending {
    fn new(end_at: u32, reaches_end: bool) -> Self {
        let var = |name: &str, value_reference, causality| VariableInfo {
            name: name.to_owned(),
            value_reference,
            causality,
            variable_type: VariableType::Real,
            start: None,
            unit: None,
        };
        Ending {
            d: SlaveDescription {
                model_name: "Ending".into(),
                variables: vec![
                    var("u", 0, Causality::Input),
                    var("x", 1, Causality::Output),
                ],
                feedthrough: vec![(1, vec![])],
                can_get_and_set_state: true,
            },
            steps: 0,
            saved: 0,
            end_at,
            reaches_end,
            discards: false,
        }
    }

    fn discarding(at: u32) -> Self {
        Ending {
            discards: true,
            ..Ending::new(at, false)
        }
    }
}

impl Slave for Ending {
    fn description(&self) -> &SlaveDescription {
        &self.d
    }
    fn setup(&mut self, _: f64, _: f64) -> Result<(), SlaveError> {
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
    fn set_real(&mut self, _: &[u32], _: &[f64]) -> Result<(), SlaveError> {
        Ok(())
    }
    fn get_real(&mut self, _: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        values.fill(f64::from(self.steps));
        Ok(())
    }
    fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<(), SlaveError> {
        Ok(())
    }
    fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<(), SlaveError> {
        Ok(())
    }
    fn set_string(&mut self, _: &[u32], _: &[&str]) -> Result<(), SlaveError> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _: bool) -> Result<StepOutcome, SlaveError> {
        if self.steps + 1 == self.end_at {
            if self.discards {
                return Ok(StepOutcome::Discarded {
                    last_successful_time: Some(t),
                });
            }
            if self.reaches_end {
                self.steps += 1;
            }
            return Ok(StepOutcome::Terminated {
                last_successful_time: Some(if self.reaches_end { t + h } else { t }),
            });
        }
        self.steps += 1;
        Ok(StepOutcome::Complete)
    }
    fn save_state(&mut self) -> Result<(), SlaveError> {
        self.saved = self.steps;
        Ok(())
    }
    fn restore_state(&mut self) -> Result<(), SlaveError> {
        self.steps = self.saved;
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
}

/// Two instances, `a` (ends in its third step) feeding `b` (never ends) and back.
fn system(reaches_end: bool) -> (CoupledSystem, SystemPlan) {
    system_of(Ending::new(3, reaches_end), Ending::new(u32::MAX, false))
}

fn system_of(a: Ending, b: Ending) -> (CoupledSystem, SystemPlan) {
    let r = |instance, variable| VarRef { instance, variable };
    let plan = SystemPlan {
        instances: vec!["a".into(), "b".into()],
        connections: vec![
            Connection {
                from: r(0, 1),
                to: r(1, 0),
                automatic: false,
            },
            Connection {
                from: r(1, 1),
                to: r(0, 0),
                automatic: false,
            },
        ],
        start_values: vec![],
        recorded: vec![r(0, 1), r(1, 1)],
    };
    let slaves: Vec<Box<dyn Slave>> = vec![Box::new(a), Box::new(b)];
    let mut sys = CoupledSystem::new(slaves, &plan);
    sys.initialize(0.0, 1.0, &plan).unwrap();
    (sys, plan)
}

fn aitken() -> Box<dyn CouplingAlgorithm> {
    let settings = AitkenSettings::default();
    let (sys, _) = system(true);
    Box::new(StrongCoupling::new(Aitken::new(&settings, 2), settings.convergence(), &sys).unwrap())
}

fn iqn_ils() -> Box<dyn CouplingAlgorithm> {
    let settings = IqnIlsSettings::default();
    let (sys, _) = system(true);
    Box::new(StrongCoupling::new(IqnIls::new(&settings, 2), settings.convergence(), &sys).unwrap())
}

#[test]
fn a_slave_that_reaches_the_end_of_its_last_step_keeps_the_step_under_every_algorithm() {
    let algorithms: Vec<fn() -> Box<dyn CouplingAlgorithm>> = vec![
        || Box::new(Jacobi),
        || Box::new(GaussSeidel::new(vec![0, 1])),
        || Box::new(GaussSeidel::new(vec![1, 0])),
        aitken,
        iqn_ils,
    ];
    for make in algorithms {
        for halve in [None, Some(1e-3)] {
            let mut algorithm = make();
            let name = algorithm.name();
            let (mut sys, _) = system(true);
            let h = 0.1;
            for k in 0..2 {
                let t = f64::from(k) * h;
                sys.advance_interval(algorithm.as_mut(), t, t + h, halve)
                    .unwrap();
                assert_eq!(sys.ended(), None, "{name}, halve {halve:?}: step {k}");
            }
            // The third step: a reaches 0.3 s and ends the simulation there; b steps too,
            // the exchange is done, and the outputs are those at 0.3 s.
            sys.advance_interval(algorithm.as_mut(), 2.0 * h, 3.0 * h, halve)
                .unwrap();
            let end = sys.ended().expect("ended");
            assert_eq!(
                end,
                Ended {
                    instance: 0,
                    time: 2.0 * h + h,
                    consistent: true
                },
                "{name}, halve {halve:?}"
            );
            assert_eq!(sys.counters().steps, 3, "{name}, halve {halve:?}");
            assert_eq!(sys.counters().rejected_steps, 0, "{name}, halve {halve:?}");
            assert_eq!(
                sys.recorded(3.0 * h).unwrap(),
                &[3.0, 3.0],
                "{name}, halve {halve:?}"
            );
        }
    }
}

#[test]
fn a_slave_that_ends_before_the_end_of_its_step_ends_the_run_at_its_start() {
    // with the state saved (strong coupling, or halving) the system is back at 0.2 s;
    // without, the instances stepped before the end are past it (no row can be recorded)
    let cases: Vec<(Box<dyn CouplingAlgorithm>, Option<f64>, bool)> = vec![
        (Box::new(GaussSeidel::new(vec![1, 0])), None, false),
        (Box::new(GaussSeidel::new(vec![1, 0])), Some(1e-3), true),
        (aitken(), None, true),
        (iqn_ils(), None, true),
    ];
    for (mut algorithm, halve, consistent) in cases {
        let name = algorithm.name();
        let (mut sys, _) = system(false);
        let h = 0.1;
        for k in 0..2 {
            let t = f64::from(k) * h;
            sys.advance_interval(algorithm.as_mut(), t, t + h, halve)
                .unwrap();
        }
        sys.advance_interval(algorithm.as_mut(), 2.0 * h, 3.0 * h, halve)
            .unwrap_or_else(|e| panic!("{name}, halve {halve:?}: an end is no error: {e}"));
        let end = sys.ended().expect("ended");
        assert_eq!(
            end,
            Ended {
                instance: 0,
                time: 2.0 * h,
                consistent
            },
            "{name}, halve {halve:?}"
        );
        assert_eq!(sys.counters().steps, 2, "{name}, halve {halve:?}");
        assert_eq!(
            sys.counters().rejected_steps,
            0,
            "{name}, halve {halve:?}: no halving after an end"
        );
        if consistent {
            assert_eq!(sys.recorded(2.0 * h).unwrap(), &[2.0, 2.0], "{name}");
        }
    }
}

#[test]
fn an_end_in_a_step_that_another_slave_discards_ends_the_run_at_its_start() {
    // a reaches the end of its third step and ends the simulation; b, stepped after it,
    // discards that step: the step is not kept, the run ends at 0.2 s, restored, unhalved
    let (mut sys, _) = system_of(Ending::new(3, true), Ending::discarding(3));
    let mut algorithm = GaussSeidel::new(vec![0, 1]);
    let h = 0.1;
    for k in 0..3 {
        let t = f64::from(k) * h;
        sys.advance_interval(&mut algorithm, t, t + h, Some(1e-3))
            .unwrap();
    }
    assert_eq!(
        sys.ended(),
        Some(Ended {
            instance: 0,
            time: 2.0 * h,
            consistent: true
        })
    );
    assert_eq!(sys.counters().steps, 2);
    assert_eq!(sys.counters().rejected_steps, 0);
    assert_eq!(sys.recorded(2.0 * h).unwrap(), &[2.0, 2.0]);
}
