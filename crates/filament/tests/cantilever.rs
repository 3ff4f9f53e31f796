//! Small-deflection cantilever: a tip load P normal to the clamped filament deflects the tip by
//! P L^3 / (3 EI). Filament alone (no fluid); the static state is reached by implicit steps far
//! longer than every inertial time scale, which BDF2 damps out.

use metachron_filament::{Filament, FilamentConfig, FilamentState, NodeLoads};

/// Tip deflection of the relaxed filament with `segments` segments under tip load `p` \[N\].
fn tip_deflection(segments: usize, p: f64) -> (f64, f64) {
    let mut cfg = FilamentConfig::airway();
    cfg.filament.segments = segments;
    cfg.active.amplitude = vec![0.0, 0.0];
    cfg.active.mean = vec![0.0, 0.0];
    let filament = Filament::new(cfg).unwrap();
    let mut state = FilamentState::new(&filament, [0.0, 0.0, 0.0], 0.0, 0.0).unwrap();
    let mut force = vec![[0.0; 3]; filament.nodes()];
    force[segments] = [0.0, p, 0.0];
    let loads = NodeLoads {
        force: &force,
        resistance: None,
    };
    let mut last = f64::NAN;
    let mut change = f64::NAN;
    for _ in 0..40 {
        filament.step(&mut state, 1.0, &loads).unwrap();
        let tip = state.positions()[segments][1];
        change = (tip - last).abs();
        last = tip;
    }
    (last, change)
}

#[test]
fn tip_deflection_matches_beam_theory_within_one_percent() {
    let cfg = FilamentConfig::airway();
    let (l, ei) = (cfg.filament.length, cfg.filament.bending_rigidity);
    // Load for a tip deflection of 1e-4 L: geometric nonlinearity is O(1e-8).
    let p = 1e-4 * 3.0 * ei / (l * l);
    let exact = p * l.powi(3) / (3.0 * ei);
    let (tip, change) = tip_deflection(20, p);
    let err = (tip - exact).abs() / exact;
    println!("N_s = 20: tip {tip:.6e} m, exact {exact:.6e} m, relative error {err:.3e}");
    assert!(
        change < 1e-12 * exact,
        "not relaxed: last change {change:e}"
    );
    assert!(err < 0.01, "relative error {err}");
    // The discretisation predicts 1/(2 N^2) = 1.25e-3 for N = 20.
    assert!(
        (err - 1.25e-3).abs() < 1e-4,
        "relative error {err} not the predicted 1.25e-3"
    );
}

#[test]
fn tip_deflection_converges_at_second_order_in_segments() {
    let cfg = FilamentConfig::airway();
    let (l, ei) = (cfg.filament.length, cfg.filament.bending_rigidity);
    let p = 1e-4 * 3.0 * ei / (l * l);
    let exact = p * l.powi(3) / (3.0 * ei);
    let errs: Vec<f64> = [10, 20, 40]
        .iter()
        .map(|&n| (tip_deflection(n, p).0 - exact).abs() / exact)
        .collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!(
            "errors {:.3e} -> {:.3e}: observed order {order:.3}",
            w[0], w[1]
        );
        assert!((order - 2.0).abs() < 0.1, "observed order {order}");
    }
}
