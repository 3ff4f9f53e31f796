//! A cilium in the resolved periciliary liquid through the master: `Filament` + `Asl`
//! (`examples/scenarios/cilium-asl.toml`, three communication steps, Gauss-Seidel). fmpy's
//! FMU2Slave couples the same FMUs in the same order on the same time grid
//! (`examples/fmpy/couple.py`) and must agree with `metachron` to a relative 1e-9 on every
//! recorded output; and the liquid's force on the moving cilium opposes its motion
//! (negative power into the cilium), as any viscous liquid must.
//!
//! Needs `METACHRON_PYTHON` (as `tests/fmpy.rs`). Ignored in the test command for its cost:
//! `cargo xtask fmu && METACHRON_PYTHON=$PWD/.venv/bin/python cargo test --release -p
//! metachron-cilia-tests --test asl -- --ignored --nocapture` took 1141 s on a loaded 2-core
//! machine (546 s in metachron, the rest in fmpy), with 32, 53 and 50 Schwarz iterations in
//! the three steps; fmpy and metachron agreed bit for bit.

use metachron::Scenario;
use metachron_cilia_tests::{
    couple_with_fmpy, fmu, max_relative_difference, python, repo_root, run,
};

#[test]
#[ignore = "about 10 minutes per run of the three steps on 2 cores: run with --ignored"]
fn filament_in_the_resolved_liquid_agrees_with_fmpy_to_1e_9() {
    let python = python(&["fmpy"]);
    fmu("Filament");
    fmu("Asl");
    let root = repo_root();
    let file = root.join("examples/scenarios/cilium-asl.toml");
    let t0 = std::time::Instant::now();
    let ours = run(Scenario::from_file(&file).expect("scenario")).completed();
    let ours_s = t0.elapsed().as_secs_f64();
    let theirs = couple_with_fmpy(&python, &file, &ours);
    assert_eq!(theirs.rows.len(), 4, "rows: t = 0 and 3 steps");
    let worst = max_relative_difference(&ours, &theirs, &ours.columns);
    let power = ours.series("fluid.power");
    let iterations = ours.series("fluid.schwarz_iterations");
    println!(
        "metachron {ours_s:.1} s for 3 steps; fmpy vs metachron: {} rows x {} columns, largest \
         relative difference {worst:e}; power into the liquid {power:?} W, Schwarz iterations \
         {iterations:?}",
        ours.rows.len(),
        ours.columns.len()
    );
    assert!(worst <= 1e-9, "largest relative difference {worst:e}");
    assert!(
        power[1..].iter().all(|&p| p > 0.0),
        "the moving cilium does work on the liquid: {power:?}"
    );
}
