//! Master overhead per communication step.
//!
//! `mock`: two in-process slaves whose calls do nothing (an oscillator-shaped slave with input
//! `F` and outputs `x`, `v`, and a damper-shaped one with input `v` and feedthrough output
//! `F`), coupled by Gauss-Seidel and Jacobi: the time per step is the master's own cost
//! (exchange plan, buffers, stopwatch laps, dynamic dispatch). `fmu`: the real Oscillator and
//! Damper FMUs from `target/fmu` (skipped with a note when they are not built): the time per
//! step including the FMU calls, with the master's share from the run's own accounting.
//!
//! `cilia_setup`: resolving a scenario (auto_connect) and building the exchange plan for a
//! structure and a fluid with the variables of the cilia interface (`docs/interface.md`: 21
//! nodes, each fluid output depending on its node's `r` and `v`) for 8, 64 and 256 cilia, and
//! one Gauss-Seidel step of the master on them: both must grow linearly with the cilia (10^5
//! variables a side and 97,000 connections at 256).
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

/// The structure and the fluid of `n` cilia of 21 nodes on the cilia interface, by name.
fn cilia_slaves(n: usize) -> (Trivial, Trivial) {
    use Causality::{Input, Output};
    let nodes = 21;
    let node_fields = |i: usize, fields: &[(&str, usize, Causality)]| {
        let mut v = Vec::new();
        for &(field, size, causality) in fields {
            for j in 1..=nodes {
                for a in 1..=size {
                    let index = if size == 9 {
                        format!("{j},{},{}", (a - 1) / 3 + 1, (a - 1) % 3 + 1)
                    } else {
                        format!("{j},{a}")
                    };
                    v.push((format!("cilium[{i}].{field}[{index}]"), causality));
                }
            }
        }
        v
    };
    let mut structure = Vec::new();
    let mut fluid = Vec::new();
    for i in 1..=n {
        structure.extend(node_fields(
            i,
            &[
                ("r", 3, Output),
                ("v", 3, Output),
                ("Frest", 3, Input),
                ("R", 9, Input),
            ],
        ));
        fluid.extend(node_fields(
            i,
            &[
                ("r", 3, Input),
                ("v", 3, Input),
                ("Frest", 3, Output),
                ("R", 9, Output),
                ("F", 3, Output),
            ],
        ));
    }
    fn table(vars: &[(String, Causality)]) -> Vec<(&str, Causality)> {
        vars.iter().map(|(n, c)| (n.as_str(), *c)).collect()
    }
    let structure_outputs = (0..structure.len())
        .filter(|&k| structure[k].1 == Output)
        .map(|k| (k, vec![]))
        .collect();
    // each fluid output of a node depends on that node's r and v: the cilium block is
    // r (63), v (63), Frest (63), R (189), F (63); node j's r and v are 3 each
    let block = 21 * 21;
    let fluid_outputs = (0..fluid.len())
        .filter(|&k| fluid[k].1 == Output)
        .map(|k| {
            let (cilium, within) = (k / block, k % block);
            let node = match within - 126 {
                w if w < 63 => w / 3,
                w if w < 252 => (w - 63) / 9,
                w => (w - 252) / 3,
            };
            let base = cilium * block;
            let deps = (0..3)
                .map(|a| base + 3 * node + a)
                .chain((0..3).map(|a| base + 63 + 3 * node + a))
                .collect();
            (k, deps)
        })
        .collect();
    (
        Trivial::new(&table(&structure), structure_outputs),
        Trivial::new(&table(&fluid), fluid_outputs),
    )
}

fn bench_cilia_setup(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // resolve reads no FMU: any existing file stands for the archives
    let text = "stop_time = 1.0\nstep = 1e-3\n[coupling]\nalgorithm = \"gauss-seidel\"\n\
                order = [\"cilia\", \"fluid\"]\n[[fmu]]\nname = \"cilia\"\npath = \"Cargo.toml\"\n\
                [[fmu]]\nname = \"fluid\"\npath = \"Cargo.toml\"\n";
    let scenario = Scenario::from_toml(text, Path::new("bench.toml"), root).expect("scenario");
    let mut group = c.benchmark_group("cilia_setup");
    group.sample_size(10);
    for n in [8, 64, 256] {
        let (s, f) = cilia_slaves(n);
        let descriptions = [&s.d, &f.d];
        let plan = scenario.resolve(&descriptions).expect("resolves");
        assert_eq!(
            plan.connections.len(),
            n * 21 * 18,
            "every interface input connected"
        );
        group.bench_function(format!("resolve/{n}"), |b| {
            b.iter(|| black_box(scenario.resolve(&descriptions).expect("resolves")))
        });
        group.bench_function(format!("exchange_plan/{n}"), |b| {
            b.iter(|| {
                let (s, f) = cilia_slaves(n);
                black_box(CoupledSystem::new(vec![Box::new(s), Box::new(f)], &plan))
            })
        });
        let mut sys = CoupledSystem::new(vec![Box::new(s), Box::new(f)], &plan);
        sys.initialize(0.0, 1e9, &plan).expect("initialize");
        let mut alg = GaussSeidel::new(vec![0, 1]);
        let (h, mut t) = (1e-3, 0.0);
        group.bench_function(format!("step/{n}"), |b| {
            b.iter(|| {
                sys.advance_interval(&mut alg, t, t + h, None)
                    .expect("step");
                t += h;
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_mock, bench_fmu, bench_cilia_setup);
criterion_main!(benches);
