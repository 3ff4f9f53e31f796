//! One airway cilium beating in resistive-force drag, coupled in process through the
//! implicit-resistance interface: prints the tip excursion, the power balance and the flux.
//!
//! `cargo run --release -p metachron-filament --example airway_beat`

use metachron_filament::{BeatScenario, simulate_beat};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scenario = BeatScenario::airway(1);
    let length = scenario.filament.filament.length;
    let steps = scenario.steps_per_cycle;
    let record = simulate_beat(&scenario)?;
    let c = &record.cilia[0];
    // The last cycle: tip range and cycle means.
    let last = c.tip.len() - steps..c.tip.len();
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for tip in &c.tip[last.clone()] {
        xmin = xmin.min(tip[0]);
        xmax = xmax.max(tip[0]);
        ymin = ymin.min(tip[1]);
        ymax = ymax.max(tip[1]);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!("{} cycles, {} steps per cycle", scenario.cycles, steps);
    println!(
        "tip height x/L in [{:.3}, {:.3}]",
        xmin / length,
        xmax / length
    );
    println!(
        "tip sweep  y/L in [{:.3}, {:.3}] ({:.3} L)",
        ymin / length,
        ymax / length,
        (ymax - ymin) / length
    );
    println!(
        "mean active power {:.4e} W",
        mean(&c.active_power[last.clone()])
    );
    println!(
        "mean fluid power  {:.4e} W",
        mean(&c.fluid_power[last.clone()])
    );
    println!(
        "mean flux along y {:.4e} m^3/s",
        mean(&c.flux_y[last.clone()])
    );
    println!("max relative length error {:.2e}", c.max_length_error);
    Ok(())
}
