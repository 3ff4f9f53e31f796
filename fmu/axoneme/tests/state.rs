//! The FMU state round-trips exactly: a copy taken after two steps (through the saved form,
//! as `fmi2GetFMUstate` / `fmi2SetFMUstate` do) continues bit for bit like the original, with
//! phase adaptation on.

use axoneme_fmu::AxonemeFmu;
use metachron_fmi::{FmuModel, Logger, Resources};
use std::path::Path;

#[test]
fn state_copy_continues_bit_for_bit() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/single");
    let config = AxonemeFmu::load_config(&Resources::new(Some(dir))).expect("config");
    let logger = Logger::silent();
    let variables = AxonemeFmu::variables(&config);
    let mut model = AxonemeFmu::instantiate(&config, &logger).expect("instantiates");
    model.set_boolean(0, true).expect("phase adaptation on");
    model.setup_experiment(0.0, None, None);
    model
        .exit_initialization(&logger)
        .expect("initial equilibrium");
    let h = 1.0 / (200.0 * 14.0);
    // a uniform resistance on every node, as the fluid sets it
    let zeta = 2.0e-9; // N s/m per node
    for (vr, v) in variables.iter().enumerate() {
        if v.name.contains(".R[") {
            let diag =
                v.name.ends_with(",1,1]") || v.name.ends_with(",2,2]") || v.name.ends_with(",3,3]");
            if diag {
                model.set_real(vr as u32, zeta).expect("R");
            }
        }
    }
    let mut t = 0.0;
    for _ in 0..2 {
        model.do_step(t, h, &logger).expect("step");
        t += h;
    }
    let mut copy = model.clone();
    for _ in 0..2 {
        model.do_step(t, h, &logger).expect("step");
        copy.do_step(t, h, &logger).expect("step of the copy");
        t += h;
    }
    let mut compared = 0;
    for (vr, v) in variables.iter().enumerate() {
        if v.causality == metachron_fmi::Causality::Output {
            let (a, b) = (model.get_real(vr as u32), copy.get_real(vr as u32));
            assert!(a.is_finite(), "{} = {a}", v.name);
            assert_eq!(a.to_bits(), b.to_bits(), "{}: {a:e} vs {b:e}", v.name);
            compared += 1;
        }
    }
    assert_eq!(compared, 2 * 63 + 2, "r, v, phase and power compared");
    let power = variables
        .iter()
        .position(|v| v.name == "cilium[1].power")
        .expect("power");
    assert!(
        model.get_real(power as u32) != 0.0,
        "the dynein forces do work"
    );
}
