//! Small-deflection cantilever through the master: the `FilamentPassive` FMU alone (active
//! moment off), a constant tip load P normal to the clamped filament given as the start value
//! of its input `cilium[1].Frest[21,2]` (no connection feeds it, so it stays constant), relaxes
//! to the tip deflection P L^3 / (3 EI) of beam theory.

use metachron_cilia_tests::{Algorithm, CiliaScenario, Packaged, fmu};

#[test]
fn tip_deflection_through_the_master_matches_beam_theory_within_one_percent() {
    let p = Packaged::read();
    let (l, ei, n) = (
        p.filament.length,
        p.filament.bending_rigidity,
        p.filament.segments,
    );
    // Load for a tip deflection of 1e-4 L: the geometric nonlinearity is O(1e-8).
    let load = 1e-4 * 3.0 * ei / (l * l);
    let exact = load * l.powi(3) / (3.0 * ei);
    let tip = n + 1;
    let tip_y = format!("cilia.cilium[1].r[{tip},2]");
    // Steps of 1 s are far longer than every time scale of the filament (its inertial time is
    // 9 ns and it has no fluid here): implicit BDF2 damps the motion out within a few steps.
    let scenario = CiliaScenario {
        structure: fmu("FilamentPassive"),
        fluid: None,
        step: 1.0,
        stop_time: 40.0,
        algorithm: Algorithm::GaussSeidel,
        implicit_interface: true,
        force_to_frest: false,
        coupling_extra: String::new(),
        structure_parameters: vec![(format!("cilium[1].Frest[{tip},2]"), load)],
        recorded: vec![tip_y.clone(), format!("cilia.cilium[1].r[{tip},1]")],
        every: 1,
    };
    let run = scenario.run().completed();
    assert_eq!(run.summary.steps, 40);
    let y = run.series(&tip_y);
    let deflection = y[y.len() - 1];
    let change = (deflection - y[y.len() - 2]).abs();
    let err = (deflection - exact).abs() / exact;
    println!(
        "through the master, N_s = {n}: tip {deflection:.6e} m, P L^3/3EI = {exact:.6e} m, \
         relative error {err:.3e}, last change {change:.1e} m"
    );
    assert!(
        change < 1e-12 * exact,
        "not relaxed: last change {change:e} m"
    );
    assert!(err < 0.01, "relative error {err}");
    // The discretisation (Voronoi node lengths, N_s = 20) predicts 1 / (2 N_s^2) = 1.25e-3.
    let predicted = 1.0 / (2.0 * (n * n) as f64);
    assert!(
        (err - predicted).abs() < 1e-4,
        "relative error {err} is not the predicted discretisation error {predicted}"
    );
}
