//! Stability of the coupling schemes (the claims of docs/coupling.md): the paper's lagged
//! explicit splitting is stable only below about 4e-8 s; the implicit-resistance interface is
//! stable from 1e-9 s to beyond a beat cycle.

use metachron_filament::{
    CouplingScheme, FilamentConfig, RftConfig, StabilityVerdict, probe_stability,
};

fn verdict(scheme: CouplingScheme, corotate: bool, dt: f64) -> StabilityVerdict {
    let mut filament = FilamentConfig::airway();
    filament.integration.corotate_resistance = corotate;
    probe_stability(&filament, &RftConfig::airway(), scheme, dt, 2000).unwrap()
}

/// Communication step of 200 steps per 14 Hz beat cycle \[s\].
const BEAT_STEP: f64 = 1.0 / (14.0 * 200.0);

#[test]
fn lagged_explicit_drag_is_stable_only_for_tiny_steps() {
    let s = CouplingScheme::LaggedExplicit;
    assert!(
        verdict(s, false, 1e-8).is_stable(),
        "{:?}",
        verdict(s, false, 1e-8)
    );
    for dt in [1e-7, 1e-5, BEAT_STEP] {
        let v = verdict(s, false, dt);
        assert!(!v.is_stable(), "dt {dt}: {v:?}");
    }
}

#[test]
fn implicit_resistance_is_stable_from_tiny_steps_to_beyond_a_cycle() {
    for corotate in [false, true] {
        for dt in [1e-9, 1e-7, 1e-5, BEAT_STEP, 1e-2, 0.1] {
            let v = verdict(CouplingScheme::ImplicitResistance, corotate, dt);
            assert!(v.is_stable(), "corotate {corotate}, dt {dt}: {v:?}");
        }
    }
}
