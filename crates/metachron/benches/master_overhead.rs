//! Master overhead per communication step.
//!
//! `mock`: two in-process slaves whose calls do nothing (an oscillator-shaped slave with input
//! `F` and outputs `x`, `v`, and a damper-shaped one with input `v` and feedthrough output
//! `F`), coupled by Gauss-Seidel and Jacobi: the time per step is the master's own cost
//! (exchange plan, buffers, stopwatch laps, dynamic dispatch). `fmu`: the real Oscillator and
//! Damper FMUs from `target/fmu` (skipped with a note when they are not built): the time per
//! step including the FMU calls, with the master's share from the run's own accounting.
//!
//! `cargo bench -p metachron --bench master_overhead`

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use metachron::coupling::{CoupledSystem, CouplingAlgorithm, GaussSeidel, Jacobi};
use metachron::scenario::{Connection, SystemPlan, VarRef};
use metachron::slave::{
    Causality, Slave, SlaveDescription, SlaveError, StepOutcome, VariableInfo, VariableType,
};
use metachron::{Scenario, Simulation};

#[derive(Debug)]
struct Trivial {
    d: SlaveDescription,
}

impl Trivial {
    fn new(vars: &[(&str, Causality)], feedthrough: Vec<(usize, Vec<usize>)>) -> Self {
        let variables = vars
            .iter()
            .enumerate()
            .map(|(i, (name, causality))| VariableInfo {
                name: (*name).to_owned(),
                value_reference: i as u32,
                causality: *causality,
                variable_type: VariableType::Real,
                start: None,
                unit: None,
            })
            .collect();
        Trivial {
            d: SlaveDescription {
                model_name: "Trivial".into(),
                variables,
                feedthrough,
                can_get_and_set_state: true,
            },
        }
    }
}

impl Slave for Trivial {
    fn description(&self) -> &SlaveDescription {
        &self.d
    }
    fn setup(&mut self, _: f64, _: f64) -> Result<(), SlaveError> {
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
    fn set_real(&mut self, _: &[u32], values: &[f64]) -> Result<(), SlaveError> {
        black_box(values);
        Ok(())
    }
    fn get_real(&mut self, _: &[u32], values: &mut [f64]) -> Result<(), SlaveError> {
        values.iter_mut().for_each(|v| *v = 1.0);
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
        black_box((t, h));
        Ok(StepOutcome::Complete)
    }
    fn save_state(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
    fn restore_state(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), SlaveError> {
        Ok(())
    }
}

fn mock_system() -> (CoupledSystem, SystemPlan) {
    use Causality::{Input, Output};
    let osc = Trivial::new(
        &[("F", Input), ("x", Output), ("v", Output)],
        vec![(1, vec![]), (2, vec![])],
    );
    let damper = Trivial::new(&[("v", Input), ("F", Output)], vec![(1, vec![0])]);
    let r = |instance, variable| VarRef { instance, variable };
    let plan = SystemPlan {
        instances: vec!["oscillator".into(), "damper".into()],
        connections: vec![
            Connection {
                from: r(1, 1),
                to: r(0, 0),
                automatic: true,
            },
            Connection {
                from: r(0, 2),
                to: r(1, 0),
                automatic: true,
            },
        ],
        start_values: vec![],
        recorded: vec![],
    };
    let mut sys = CoupledSystem::new(vec![Box::new(osc), Box::new(damper)], &plan);
    sys.initialize(0.0, 1e9, &plan).expect("initialize");
    (sys, plan)
}

fn bench_mock(c: &mut Criterion) {
    let mut group = c.benchmark_group("master_step_mock");
    let algorithms: Vec<(&str, Box<dyn CouplingAlgorithm>)> = vec![
        ("gauss-seidel", Box::new(GaussSeidel::new(vec![0, 1]))),
        ("jacobi", Box::new(Jacobi)),
    ];
    for (name, mut alg) in algorithms {
        let (mut sys, _) = mock_system();
        let h = 1e-3;
        let mut t = 0.0;
        group.bench_function(name, |b| {
            b.iter(|| {
                sys.advance_interval(alg.as_mut(), t, t + h, None)
                    .expect("step");
                t += h;
            })
        });
    }
    group.finish();
}

fn bench_fmu(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    if !root.join("target/fmu/Oscillator.fmu").is_file() {
        eprintln!("master_step_fmu: target/fmu/*.fmu missing; run `cargo xtask fmu` to include it");
        return;
    }
    let text = "stop_time = 1e9\nstep = 1e-3\n[coupling]\nalgorithm = \"gauss-seidel\"\n\
                [[fmu]]\nname = \"oscillator\"\npath = \"target/fmu/Oscillator.fmu\"\n\
                [[fmu]]\nname = \"damper\"\npath = \"target/fmu/Damper.fmu\"\n";
    let scenario = Scenario::from_toml(text, Path::new("bench.toml"), &root).expect("scenario");
    let mut sim = Simulation::new(scenario).expect("loads");
    let mut group = c.benchmark_group("master_step_fmu");
    group.bench_function("gauss-seidel", |b| {
        b.iter_custom(|iters| sim.time_steps(iters).expect("steps"))
    });
    group.finish();
    let (master, total, steps) = sim.overhead();
    eprintln!(
        "master_step_fmu/gauss-seidel: {steps} steps, {:.1} ns per step in total, {:.1} ns per step in the master (outside FMU calls)",
        total / steps as f64 * 1e9,
        master / steps as f64 * 1e9
    );
}

criterion_group!(benches, bench_mock, bench_fmu);
criterion_main!(benches);
