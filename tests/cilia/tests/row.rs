//! The row of 8 through the master: `FilamentRow8` (rayon over the cilia inside each step)
//! coupled to `RftRow8` beats cilium by cilium exactly like 8 single runs of `Filament` + `Rft`
//! with the same base position and phase (`cilium[1].base[2]`, `cilium[1].phi` set to those of
//! row member m). RFT has no cilium-cilium interaction, so the parallel row must reproduce
//! every single run bit for bit.

use metachron_cilia_tests::{CiliaScenario, Packaged, Run, fmu};

const STEPS_PER_CYCLE: u64 = 200;
const CYCLES: u64 = 2;
const EVERY: u64 = 5;

/// The structure outputs of cilium `i` (1-based) of instance `cilia`.
fn outputs(i: usize, nodes: usize) -> Vec<String> {
    let mut names = Vec::new();
    for field in ["r", "v"] {
        for j in 1..=nodes {
            for a in 1..=3 {
                names.push(format!("cilia.cilium[{i}].{field}[{j},{a}]"));
            }
        }
    }
    names.push(format!("cilia.cilium[{i}].phase"));
    names.push(format!("cilia.cilium[{i}].power"));
    names
}

fn run(structure: &str, fluid: &str, cilia: usize, parameters: Vec<(String, f64)>) -> Run {
    let nodes = Packaged::read().nodes();
    let mut s = CiliaScenario::beat(
        fmu(structure),
        fmu(fluid),
        STEPS_PER_CYCLE,
        CYCLES,
        (1..=cilia).flat_map(|i| outputs(i, nodes)).collect(),
    );
    s.every = EVERY;
    s.structure_parameters = parameters;
    s.run().completed()
}

#[test]
fn row_of_eight_equals_eight_single_runs_cilium_by_cilium() {
    let p = Packaged::read();
    let nodes = p.nodes();
    let row = run("FilamentRow8", "RftRow8", 8, Vec::new());
    assert_eq!(
        row.rows.len() as u64,
        STEPS_PER_CYCLE * CYCLES / EVERY + 1,
        "rows"
    );
    let mut tips = Vec::new();
    for m in 0..8 {
        let single = run(
            "Filament",
            "Rft",
            1,
            vec![
                ("cilium[1].base[2]".to_owned(), m as f64 * p.spacing),
                ("cilium[1].phi".to_owned(), m as f64 * p.phase_lag),
            ],
        );
        assert_eq!(single.rows.len(), row.rows.len());
        let mut compared = 0;
        for (a, b) in outputs(m + 1, nodes).iter().zip(outputs(1, nodes)) {
            let (ca, cb) = (row.column(a), single.column(&b));
            for (ra, rb) in row.rows.iter().zip(&single.rows) {
                assert_eq!(ra[0], rb[0], "same time grid");
                assert!(
                    ra[ca].to_bits() == rb[cb].to_bits(),
                    "cilium {}: {a} = {:e} in the row, {:e} in the single run at t = {} s",
                    m + 1,
                    ra[ca],
                    rb[cb],
                    ra[0]
                );
                compared += 1;
            }
        }
        assert_eq!(compared, (6 * nodes + 2) * row.rows.len());
        // The row really beats: each cilium's tip sweeps along y, with its own phase.
        let tip_y = row.series(&format!("cilia.cilium[{}].r[{nodes},2]", m + 1));
        let base_y = m as f64 * p.spacing;
        let sweep = tip_y.iter().cloned().fold(f64::MIN, f64::max)
            - tip_y.iter().cloned().fold(f64::MAX, f64::min);
        assert!(
            sweep > 0.5 * p.filament.length,
            "cilium {}: tip sweep {sweep:e} m",
            m + 1
        );
        tips.push(tip_y[tip_y.len() - 1] - base_y);
    }
    // Phase lags differ, so the tips (relative to their bases) differ at the end.
    for w in tips.windows(2) {
        assert!(
            (w[0] - w[1]).abs() > 1e-3 * p.filament.length,
            "tips {tips:?}"
        );
    }
    println!("row of 8 equals 8 single runs bit for bit; final tip y - base y [m]: {tips:?}");
}
