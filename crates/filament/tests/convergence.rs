//! Temporal convergence: observed order of the filament integrator (variable-step BDF2) and of
//! the implicit-resistance coupling scheme, against a refined reference solution.

use metachron_filament::{
    BeatScenario, CoupledRow, CouplingScheme, Filament, FilamentConfig, FilamentState, Mat3,
    NodeLoads, ResistiveForceTheory, Vec3,
};

/// Filament alone with a fixed isotropic node resistance (normal RFT coefficient), driven by the
/// airway active moment from rest for `t_end`; returns node positions at `t_end`.
fn filament_alone(t_end: f64, steps: usize) -> Vec<Vec3> {
    run_filament_alone((0..steps).map(|_| t_end / steps as f64))
}

fn run_filament_alone(steps: impl Iterator<Item = f64>) -> Vec<Vec3> {
    let filament = Filament::new(FilamentConfig::airway()).unwrap();
    let zeta = ResistiveForceTheory::new(metachron_filament::RftConfig::airway())
        .unwrap()
        .zeta_normal();
    let resistance: Vec<Mat3> = filament
        .node_lengths()
        .iter()
        .map(|l| {
            let r = zeta * l;
            [[r, 0.0, 0.0], [0.0, r, 0.0], [0.0, 0.0, r]]
        })
        .collect();
    let force = vec![[0.0; 3]; filament.nodes()];
    let loads = NodeLoads {
        force: &force,
        resistance: Some(&resistance),
    };
    let mut state = FilamentState::new(&filament, [0.0; 3], 0.0, 0.0).unwrap();
    // Leave the impulsive start behind (its unresolved fast transients): one cycle with fine
    // steps, then start the study from a smooth, moving state. The history is dropped so every
    // run begins with the same backward Euler step.
    let warm = 1.0 / 14.0 / 4000.0;
    for _ in 0..4000 {
        filament.step(&mut state, warm, &loads).unwrap();
    }
    let mut state = state.without_history();
    for dt in steps {
        filament.step(&mut state, dt, &loads).unwrap();
    }
    state.positions().to_vec()
}

/// As [`filament_alone`] but with variable steps: `steps` steps whose sizes vary by a factor
/// up to 3 from one step to the next (pattern 1, 2, 0.7, 1.5, 0.5, repeated), scaled to end at
/// `t_end`. Tests the variable-step BDF2 coefficients an FMU needs for variable communication
/// steps.
fn filament_alone_variable(t_end: f64, steps: usize) -> Vec<Vec3> {
    let pattern = [1.0, 2.0, 0.7, 1.5, 0.5];
    let weights: Vec<f64> = (0..steps).map(|k| pattern[k % pattern.len()]).collect();
    let total: f64 = weights.iter().sum();
    run_filament_alone(weights.iter().map(|w| w * t_end / total))
}

/// Coupled with RFT through the implicit-resistance interface, R co-rotated or not; from a
/// smooth moving state (one finely resolved cycle after the start from rest) for `t_end`.
fn coupled(corotate: bool) -> impl Fn(f64, usize) -> Vec<Vec3> {
    move |t_end, steps| {
        let mut sc = BeatScenario::airway(1);
        sc.filament.integration.corotate_resistance = corotate;
        let filament = Filament::new(sc.filament).unwrap();
        let fluid = ResistiveForceTheory::new(sc.fluid).unwrap();
        let scheme = CouplingScheme::ImplicitResistance;
        let mut row = CoupledRow::new(filament.clone(), fluid.clone(), &sc.row, scheme).unwrap();
        for _ in 0..4000 {
            row.step(1.0 / 14.0 / 4000.0).unwrap();
        }
        let warm = row.cilia()[0].state.clone().without_history();
        let mut row = CoupledRow::from_states(filament, fluid, scheme, vec![warm]).unwrap();
        let dt = t_end / steps as f64;
        for _ in 0..steps {
            row.step(dt).unwrap();
        }
        row.cilia()[0].state.positions().to_vec()
    }
}

fn max_distance(a: &[Vec3], b: &[Vec3]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt())
        .fold(0.0, f64::max)
}

/// Errors at the given step counts against the reference, relative to L, and observed orders.
fn study(
    run: impl Fn(f64, usize) -> Vec<Vec3>,
    t_end: f64,
    steps: &[usize],
    reference: usize,
) -> Vec<f64> {
    let length = FilamentConfig::airway().filament.length;
    let r = run(t_end, reference);
    let errors: Vec<f64> = steps
        .iter()
        .map(|&n| max_distance(&run(t_end, n), &r) / length)
        .collect();
    let mut orders = Vec::new();
    for (w, n) in errors.windows(2).zip(steps.windows(2)) {
        let order = (w[0] / w[1]).ln() / (n[1] as f64 / n[0] as f64).ln();
        println!(
            "steps {:5} -> {:5}: error/L {:.3e} -> {:.3e}, observed order {order:.3}",
            n[0], n[1], w[0], w[1]
        );
        orders.push(order);
    }
    orders
}

#[test]
fn filament_integrator_is_second_order_in_time() {
    // Half a beat cycle at 14 Hz, from rest.
    let t_end = 0.5 / 14.0;
    let orders = study(filament_alone, t_end, &[50, 100, 200, 400], 12800);
    // Pre-asymptotic at 50 steps (order 2.17), approaching 2 from above.
    for order in &orders {
        assert!((order - 2.0).abs() < 0.2, "observed order {order}");
    }
    let finest = orders[orders.len() - 1];
    assert!(
        (finest - 2.0).abs() < 0.1,
        "observed order {finest} on the finest pair"
    );
}

#[test]
fn filament_integrator_is_second_order_with_variable_steps() {
    let t_end = 0.5 / 14.0;
    let length = FilamentConfig::airway().filament.length;
    let reference = filament_alone(t_end, 12800);
    let steps = [50, 100, 200, 400];
    let errors: Vec<f64> = steps
        .iter()
        .map(|&n| max_distance(&filament_alone_variable(t_end, n), &reference) / length)
        .collect();
    for (w, n) in errors.windows(2).zip(steps.windows(2)) {
        let order = (w[0] / w[1]).log2();
        println!(
            "variable steps {:4} -> {:4}: error/L {:.3e} -> {:.3e}, order {order:.3}",
            n[0], n[1], w[0], w[1]
        );
        assert!((order - 2.0).abs() < 0.2, "observed order {order}");
    }
}

#[test]
fn implicit_resistance_coupling_with_corotated_resistance_is_second_order() {
    // One beat cycle. Co-rotating R makes the RFT resistance exact at t^{n+1}, so the coupled
    // scheme is the monolithic BDF2 solve.
    let t_end = 1.0 / 14.0;
    let orders = study(coupled(true), t_end, &[100, 200, 400, 800], 25600);
    for order in &orders {
        assert!((order - 2.0).abs() < 0.2, "observed order {order}");
    }
    let finest = orders[orders.len() - 1];
    assert!(
        (finest - 2.0).abs() < 0.1,
        "observed order {finest} on the finest pair"
    );
}

#[test]
fn implicit_resistance_coupling_with_lagged_resistance_is_first_order() {
    // Without co-rotation the resistance lags one step behind the tangent: O(dt) force error.
    let t_end = 1.0 / 14.0;
    let orders = study(coupled(false), t_end, &[100, 200, 400, 800], 25600);
    for order in orders {
        assert!((order - 1.0).abs() < 0.15, "observed order {order}");
    }
}
