//! The FMU state with phase adaptation on round-trips exactly: a copy through the saved form
//! (the serde form `fmi2SerializeFMUstate` writes) continues bit for bit like the original,
//! windowed work included; the phase moves, never faster than `phase_rate`.

use filament_fmu::FilamentFmu;
use metachron_fmi::{Causality, FmuModel, Logger, Resources};
use std::path::Path;

#[test]
fn adapting_state_round_trips_and_the_phase_rule_is_checked() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/single");
    let config = FilamentFmu::load_config(&Resources::new(Some(dir))).expect("config");
    let logger = Logger::silent();
    let variables = FilamentFmu::variables(&config);
    let vr = |name: &str| {
        variables
            .iter()
            .position(|v| v.name == name)
            .unwrap_or_else(|| panic!("{name}")) as u32
    };
    let mut model = FilamentFmu::instantiate(&config, &logger).expect("instantiates");
    model.setup_experiment(0.0, None, None);
    model.set_boolean(vr("phase_adaptation"), true).unwrap();
    model.set_real(vr("cilium[1].phi"), 0.5).unwrap();
    let rate = model.get_real(vr("phase_rate"));
    assert!((rate - 0.1 * std::f64::consts::TAU * 14.0).abs() < 1e-12);
    let e = model
        .set_string(vr("phase_rule"), "papr")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("phase_rule") && e.contains("papr") && e.contains("gradient"),
        "{e}"
    );
    assert!(model.set_real(vr("phase_rate"), -1.0).is_err());
    model.exit_initialization(&logger).expect("initialises");
    // an isotropic drag on every node, as a fluid would set it
    for (k, v) in variables.iter().enumerate() {
        let diag = v.name.ends_with(",1,1]") || v.name.ends_with(",2,2]");
        if v.name.contains(".R[") && diag {
            model.set_real(k as u32, 5e-10).unwrap();
        }
    }
    let h = 1.0 / (200.0 * 14.0);
    let mut t = 0.0;
    for _ in 0..10 {
        model.do_step(t, h, &logger).expect("step");
        t += h;
    }
    let bytes = postcard::to_allocvec(&model).expect("saves");
    let mut copy: FilamentFmu = postcard::from_bytes(&bytes).expect("restores");
    for _ in 0..10 {
        model.do_step(t, h, &logger).expect("step");
        copy.do_step(t, h, &logger).expect("step of the copy");
        t += h;
    }
    for (k, v) in variables.iter().enumerate() {
        if v.causality == Causality::Output {
            let (a, b) = (model.get_real(k as u32), copy.get_real(k as u32));
            assert_eq!(a.to_bits(), b.to_bits(), "{}: {a:e} vs {b:e}", v.name);
        }
    }
    // the phase φ = ω t − ψ has moved, at most at the rate bound
    let phi = std::f64::consts::TAU * 14.0 * t - model.get_real(vr("cilium[1].phase"));
    println!("phi 0.5 -> {phi} after {t} s (bound {})", 0.5 + rate * t);
    assert!(phi != 0.5 && (phi - 0.5).abs() <= rate * t * (1.0 + 1e-9));
}
