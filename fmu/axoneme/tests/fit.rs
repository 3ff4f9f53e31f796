//! The default dynein forcing of the Axoneme FMU is the fit of `examples/fit_beat.rs`: with
//! the cilium in the resistive-force fluid of `Rft.fmu`, it reproduces the fit error written
//! in `resources/single/config.toml` and is closer to the observed beat than the straight
//! cilium.

use axoneme_fmu::AxonemeFmu;
use metachron_axoneme::fit::{self, CentrelineFluid, CycleSetup};
use metachron_axoneme::observed::ObservedBeat;
use metachron_axoneme::{CentrelineLoad, DyneinForcing};
use metachron_filament::rft::{FluidLoads, ResistiveForceTheory, RftConfig};
use metachron_fmi::{FmuModel, Resources};
use nalgebra::{Matrix3, Vector3};
use std::path::PathBuf;

struct Rft(ResistiveForceTheory);

impl CentrelineFluid for Rft {
    fn loads(
        &self,
        time: f64,
        positions: &[Vector3<f64>],
        velocities: &[Vector3<f64>],
        out: &mut [CentrelineLoad],
    ) -> Result<(), String> {
        let p: Vec<[f64; 3]> = positions.iter().map(|v| [v.x, v.y, v.z]).collect();
        let v: Vec<[f64; 3]> = velocities.iter().map(|v| [v.x, v.y, v.z]).collect();
        let mut loads = FluidLoads::zeros(p.len());
        self.0
            .evaluate(time, &p, &v, &mut loads)
            .map_err(|e| e.to_string())?;
        for (o, (f, r)) in out
            .iter_mut()
            .zip(loads.force_at_rest.iter().zip(&loads.resistance))
        {
            *o = CentrelineLoad {
                force: Vector3::from(*f),
                resistance: Matrix3::from_fn(|a, b| r[a][b]),
                reference_velocity: Vector3::zeros(),
            };
        }
        Ok(())
    }
}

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
    let setup = CycleSetup {
        config: config.axoneme,
        angular_frequency: config.dynein.angular_frequency,
        steps_per_beat: steps,
        transient_beats: 1,
        samples: 20,
        newton: config.integration.newton,
    };
    let fluid = Rft(ResistiveForceTheory::new(RftConfig::airway()).unwrap());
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
