//! The load rule (`phase_rule = "load"`, `docs/phase.md`) through the FMU: the row of 8 in
//! the resistive-force fluid, where no cilium feels another, keeps every phase difference
//! and beats at ω; the result does not depend on the thread count; the state (the isolated
//! cilium's power profile included) round-trips bit for bit; bad names are refused.

use filament_fmu::FilamentFmu;
use metachron_filament::{FluidLoads, ResistiveForceTheory, RftConfig};
use metachron_fmi::{Causality, FmuModel, Logger, Resources};
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::path::Path;

const NODES: usize = 21;
const CILIA: usize = 8;
const STEPS: usize = 200;
const FREQUENCY: f64 = 14.0;

/// The row FMU with the load rule at `rate = 0.5 ω`, initialised, with its value references.
fn row() -> (FilamentFmu, HashMap<String, u32>, Vec<(u32, Causality)>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/row8");
    let config = FilamentFmu::load_config(&Resources::new(Some(dir))).expect("config");
    let logger = Logger::silent();
    let variables = FilamentFmu::variables(&config);
    let vr: HashMap<String, u32> = variables
        .iter()
        .enumerate()
        .map(|(k, v)| (v.name.clone(), k as u32))
        .collect();
    let outputs = variables
        .iter()
        .enumerate()
        .map(|(k, v)| (k as u32, v.causality))
        .collect();
    let mut model = FilamentFmu::instantiate(&config, &logger).expect("instantiates");
    model.setup_experiment(0.0, None, None);
    model.set_boolean(vr["phase_adaptation"], true).unwrap();
    let e = model
        .set_string(vr["phase_rule"], "lod")
        .unwrap_err()
        .to_string();
    assert!(e.contains("lod") && e.contains("\"load\""), "{e}");
    model.set_string(vr["phase_rule"], "load").unwrap();
    assert_eq!(model.get_string(vr["phase_rule"]), "load");
    model
        .set_real(vr["phase_rate"], 0.5 * TAU * FREQUENCY)
        .unwrap();
    model.exit_initialization(&logger).expect("initialises");
    (model, vr, outputs)
}

/// `steps` Gauss-Seidel steps of the FMU with the resistive-force fluid, from `step0`; the
/// phase offsets φ = ω t − ψ of every cilium after each step.
fn run(
    model: &mut FilamentFmu,
    vr: &HashMap<String, u32>,
    step0: usize,
    steps: usize,
) -> Vec<[f64; CILIA]> {
    let fluid = ResistiveForceTheory::new(RftConfig::airway()).unwrap();
    let logger = Logger::silent();
    let h = 1.0 / (STEPS as f64 * FREQUENCY);
    let mut loads = FluidLoads::zeros(NODES);
    let mut out = Vec::new();
    for n in step0..step0 + steps {
        let t = n as f64 * h;
        for i in 1..=CILIA {
            let get = |field: &str, j: usize, k: usize| {
                model.get_real(vr[&format!("cilium[{i}].{field}[{j},{k}]")])
            };
            let r: Vec<[f64; 3]> = (1..=NODES)
                .map(|j| [get("r", j, 1), get("r", j, 2), get("r", j, 3)])
                .collect();
            let v: Vec<[f64; 3]> = (1..=NODES)
                .map(|j| [get("v", j, 1), get("v", j, 2), get("v", j, 3)])
                .collect();
            fluid.evaluate(t, &r, &v, &mut loads).unwrap();
            for j in 1..=NODES {
                for a in 1..=3 {
                    let f = loads.force_at_rest[j - 1][a - 1];
                    model
                        .set_real(vr[&format!("cilium[{i}].Frest[{j},{a}]")], f)
                        .unwrap();
                    for b in 1..=3 {
                        let value = loads.resistance[j - 1][a - 1][b - 1];
                        model
                            .set_real(vr[&format!("cilium[{i}].R[{j},{a},{b}]")], value)
                            .unwrap();
                    }
                }
            }
        }
        model.do_step(t, h, &logger).expect("step");
        let t = t + h;
        out.push(std::array::from_fn(|i| {
            TAU * FREQUENCY * t - model.get_real(vr[&format!("cilium[{}].phase", i + 1)])
        }));
    }
    out
}

/// The mean over each cycle of the phase offsets.
fn cycle_means(phis: &[[f64; CILIA]]) -> Vec<[f64; CILIA]> {
    phis.chunks_exact(STEPS)
        .map(|c| std::array::from_fn(|i| c.iter().map(|p| p[i]).sum::<f64>() / STEPS as f64))
        .collect()
}

#[test]
fn the_row_in_rft_keeps_its_phases_under_the_load_rule() {
    let (mut model, vr, _) = row();
    let phis = run(&mut model, &vr, 0, 5 * STEPS);
    let means = cycle_means(&phis);
    // the start from rest moves the phases in the second cycle (the rule waits one); from the
    // third on each cilium beats as the isolated reference (to the filament's own decay from
    // the start, a factor of about 50 per cycle): φ stays, at ω
    let mut largest: f64 = 0.0;
    #[allow(clippy::needless_range_loop)] // i is the cilium, in every row of means
    for i in 0..CILIA {
        let start = i as f64 * std::f64::consts::FRAC_PI_4;
        let cycle: Vec<String> = means.iter().map(|m| format!("{:.6}", m[i])).collect();
        println!(
            "cilium {}: phi {start:.4} at the start, cycle means {}",
            i + 1,
            cycle.join(" ")
        );
        largest = largest.max((means[4][i] - means[3][i]).abs());
        assert!((means[0][i] - start).abs() < 1e-12);
    }
    println!("largest change of a cycle-mean phase, cycle 4 to 5: {largest:.2e} rad");
    assert!(largest < 1e-5);
}

#[test]
fn the_load_rule_is_independent_of_the_thread_count_and_its_state_round_trips() {
    let outputs = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let (mut model, vr, vars) = row();
            run(&mut model, &vr, 0, STEPS + STEPS / 2);
            (model, vr, vars)
        })
    };
    let (mut one, vr, vars) = outputs(1);
    let (three, ..) = outputs(3);
    for &(k, causality) in &vars {
        if causality == Causality::Output {
            assert_eq!(
                one.get_real(k).to_bits(),
                three.get_real(k).to_bits(),
                "vr {k}"
            );
        }
    }
    // the saved form (as fmi2SerializeFMUstate writes it) continues bit for bit
    let bytes = postcard::to_allocvec(&one).expect("saves");
    let mut copy: FilamentFmu = postcard::from_bytes(&bytes).expect("restores");
    let a = run(&mut one, &vr, STEPS + STEPS / 2, STEPS / 2);
    let b = run(&mut copy, &vr, STEPS + STEPS / 2, STEPS / 2);
    assert_eq!(a, b);
    for &(k, causality) in &vars {
        if causality == Causality::Output {
            assert_eq!(
                one.get_real(k).to_bits(),
                copy.get_real(k).to_bits(),
                "vr {k}"
            );
        }
    }
    // and the phases did move after the first cycle (the rule acted on the start transient)
    let moved = (0..CILIA).any(|i| (a[0][i] - i as f64 * std::f64::consts::FRAC_PI_4).abs() > 1e-6);
    assert!(moved);
}
