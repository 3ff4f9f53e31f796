//! The driven airway beat in RFT drag: bounded, periodic at the forcing period, length
//! conserved, energy balanced, and the row of 8 cilia bit-identical to the same cilia run alone
//! (rayon changes nothing).

use metachron_filament::{
    BeatScenario, CoupledRow, Filament, FilamentState, ResistiveForceTheory, simulate_beat,
};

#[test]
fn driven_beat_is_bounded_periodic_and_conserves_length() {
    let mut scenario = BeatScenario::airway(1);
    scenario.cycles = 6;
    let steps = scenario.steps_per_cycle;
    let length = scenario.filament.filament.length;
    let record = simulate_beat(&scenario).unwrap();
    let c = &record.cilia[0];

    // Length: the rod is inextensible by construction (angles), so the discrete centreline
    // length stays L to round-off.
    println!("max relative length error {:.2e}", c.max_length_error);
    assert!(
        c.max_length_error < 1e-13,
        "length error {}",
        c.max_length_error
    );

    // Bounded: the tip stays above the wall, inside the reach of a cilium.
    for (n, tip) in c.tip.iter().enumerate() {
        assert!(
            tip[0] > 0.0 && tip[0] <= length && tip[1].abs() <= length,
            "tip {tip:?} at step {n}"
        );
    }

    // Periodic: after the start-up the tip path repeats from cycle to cycle, the difference
    // between successive cycles shrinking geometrically (measured 3.1e-5 L then 1.5e-6 L).
    let cycle = |k: usize| &c.tip[k * steps..(k + 1) * steps];
    let diff = |a: &[[f64; 3]], b: &[[f64; 3]]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt())
            .fold(0.0, f64::max)
            / length
    };
    let d34 = diff(cycle(3), cycle(4));
    let d45 = diff(cycle(4), cycle(5));
    println!("tip path change between cycles 4-5: {d34:.2e} L, 5-6: {d45:.2e} L");
    assert!(d45 < 1e-4, "not periodic: {d45}");
    assert!(d45 < d34, "not converging to a limit cycle: {d34} -> {d45}");

    // Energy: over a periodic cycle the active work is dissipated by the fluid.
    let last = c.active_power.len() - steps..c.active_power.len();
    let active: f64 = c.active_power[last.clone()].iter().sum();
    let fluid: f64 = c.fluid_power[last.clone()].iter().sum();
    let imbalance = (active + fluid).abs() / active;
    println!(
        "cycle-mean active {:.4e} W, fluid {:.4e} W, imbalance {imbalance:.2e}",
        active / steps as f64,
        fluid / steps as f64
    );
    assert!(active > 0.0);
    // Measured 2.3e-4 at 200 steps per cycle (BDF2 and coupling error, second order).
    assert!(imbalance < 1e-3, "power imbalance {imbalance}");

    // Effective stroke towards +y: positive mean flux along y.
    let flux: f64 = c.flux_y[last].iter().sum::<f64>() / steps as f64;
    assert!(flux > 0.0, "mean flux {flux}");
}

#[test]
fn row_of_eight_matches_single_cilia_with_the_same_phase() {
    let mut row = BeatScenario::airway(8);
    row.cycles = 1;
    let record = simulate_beat(&row).unwrap();
    assert_eq!(record.cilia.len(), 8);
    for m in [0usize, 3, 7] {
        let shifted = {
            let filament = Filament::new(row.filament.clone()).unwrap();
            let fluid = ResistiveForceTheory::new(row.fluid.clone()).unwrap();
            let base = [0.0, m as f64 * row.row.spacing, 0.0];
            let phase = m as f64 * row.row.phase_lag;
            let state = FilamentState::new(&filament, base, phase, 0.0).unwrap();
            let mut alone =
                CoupledRow::from_states(filament, fluid, row.coupling, vec![state]).unwrap();
            let dt = 1.0 / (row.filament.active.frequency * row.steps_per_cycle as f64);
            for _ in 0..row.steps_per_cycle {
                alone.step(dt).unwrap();
            }
            *alone.cilia()[0].state.positions().last().unwrap()
        };
        let tip = *record.cilia[m].tip.last().unwrap();
        assert_eq!(tip, shifted, "cilium {m}: row {tip:?} vs alone {shifted:?}");
    }
}

#[test]
fn a_failed_row_step_leaves_every_cilium_unchanged() {
    // Lagged explicit drag at a beat-resolving step fails within a few steps (docs/coupling.md);
    // the row must then be exactly as before the failed step.
    let mut sc = BeatScenario::airway(8);
    sc.coupling = metachron_filament::CouplingScheme::LaggedExplicit;
    let filament = Filament::new(sc.filament.clone()).unwrap();
    let fluid = ResistiveForceTheory::new(sc.fluid.clone()).unwrap();
    let mut row = CoupledRow::new(filament, fluid, &sc.row, sc.coupling).unwrap();
    let dt = 1.0 / (14.0 * 200.0);
    for n in 0..10 {
        let before = row.cilia().to_vec();
        match row.step(dt) {
            Ok(()) => continue,
            Err(e) => {
                println!("step {n} failed as expected: {e}");
                assert_eq!(row.cilia(), &before[..]);
                return;
            }
        }
    }
    panic!("lagged explicit drag at 200 steps per cycle did not fail");
}
