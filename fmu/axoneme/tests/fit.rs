//! The default dynein forcing of the Axoneme FMU is the fit of `examples/fit_beat.rs`: with
//! the cilium in the resistive-force fluid of `Rft.fmu`, it reproduces the fit error written
//! in `resources/single/config.toml` and is closer to the observed beat than the straight
//! cilium.

use axoneme_fmu::AxonemeFmu;
use metachron_axoneme::DyneinForcing;
use metachron_axoneme::fit;
use metachron_axoneme::observed::ObservedBeat;
use metachron_fmi::{FmuModel, Resources};
use std::path::PathBuf;

#[path = "support/fit_setup.rs"]
mod fit_setup;
use fit_setup::{Rft, cycle_setup};

/// The number after `label` in the comment block of the configuration.
fn figure(text: &str, label: &str) -> f64 {
    let at = text
        .find(label)
        .unwrap_or_else(|| panic!("{label} not in config.toml"))
        + label.len();
    text[at..]
        .split_whitespace()
        .next()
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number after {label}"))
}

#[test]
fn shipped_forcing_reproduces_the_fit_error() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources/single");
    let text = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    let reported = figure(&text, "RMS centreline distance") / 100.0;
    let straight = figure(&text, "straight unforced cilium:") / 100.0;
    let steps = figure(&text, "--steps-per-beat") as usize;
    let psi = figure(&text, "observation phase origin psi =");
    let config = AxonemeFmu::load_config(&Resources::new(Some(dir))).unwrap();
    let setup = cycle_setup(&config, steps);
    let fluid = Rft::airway();
    let (l, omega) = (setup.config.geometry.length, setup.angular_frequency);
    let cycle = fit::simulate_cycle(&setup, &config.dynein, &fluid).unwrap();
    let rms = fit::rms_distance(&fit::residuals(&cycle, &ObservedBeat, l, omega, psi));
    let nodes = setup.config.elements_per_microtubule + 1;
    let unforced = fit::simulate_cycle(&setup, &DyneinForcing::off(nodes), &fluid).unwrap();
    let (_, rms_straight) = fit::best_phase_shift(&unforced, &ObservedBeat, l, omega, 72);
    eprintln!(
        "shipped forcing: RMS {:.4} % of L (reported {:.4} %), straight {:.4} % (reported {:.4} %)",
        100.0 * rms,
        100.0 * reported,
        100.0 * rms_straight,
        100.0 * straight
    );
    // the comment rounds to 1e-5 of L
    assert!(
        (rms - reported).abs() < 2e-5,
        "{rms} vs reported {reported}"
    );
    assert!((rms_straight - straight).abs() < 2e-5);
    assert!(
        rms < rms_straight - 0.02,
        "the fit is no better than no forcing"
    );
}

/// The start values of `R` are the slender-body drag of the examples, to the 5 digits written.
#[test]
fn input_start_drag_is_the_slender_body_drag() {
    for packaging in ["single", "row8"] {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("resources")
            .join(packaging);
        let config = AxonemeFmu::load_config(&Resources::new(Some(dir))).unwrap();
        let g = &config.axoneme.geometry;
        let zeta = metachron_axoneme::slender_body_drag(1e-3, g.length, 0.5 * g.cilium_diameter);
        let given = config.inputs.drag_per_length;
        assert!(
            (given - zeta).abs() < 1e-4 * zeta,
            "{packaging}: {given} vs {zeta}"
        );
    }
}
