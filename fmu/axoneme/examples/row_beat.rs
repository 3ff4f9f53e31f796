//! Wall time per beat of a row of axonemes through the FMU model (no C ABI), each cilium in a
//! resistive-force drag held at the start values of the FMU's `R` inputs (`R = ζ Δs I` per
//! station, `[inputs] drag_per_length` = ζ = 4πμ/(ln(2L/a) + 1/2), μ = 1e-3 Pa s), cilia
//! stepped in parallel by rayon.
//!
//! `RAYON_NUM_THREADS=2 cargo run --release -p axoneme-fmu --example row_beat -- [resources] [steps_per_beat] [steps]`
//! (defaults: `fmu/axoneme/resources/row8`, 50, 10).

use axoneme_fmu::AxonemeFmu;
use metachron_fmi::{FmuModel, Logger, Resources};
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources/row8"));
    let per_beat: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(50);
    let steps: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(10);
    let config =
        AxonemeFmu::load_config(&Resources::new(Some(dir))).map_err(|e| format!("{e:?}"))?;
    let logger = Logger::silent();
    let mut model = AxonemeFmu::instantiate(&config, &logger).map_err(|e| format!("{e:?}"))?;
    let start = Instant::now();
    model.setup_experiment(0.0, None, None);
    model
        .exit_initialization(&logger)
        .map_err(|e| format!("{e:?}"))?;
    println!(
        "{} cilia, initial equilibria: {:.2} s",
        config.row.count,
        start.elapsed().as_secs_f64()
    );
    let period = 2.0 * std::f64::consts::PI / config.dynein.angular_frequency;
    let h = period / per_beat as f64;
    let start = Instant::now();
    for k in 0..steps {
        model
            .do_step(k as f64 * h, h, &logger)
            .map_err(|e| format!("{e:?}"))?;
    }
    let wall = start.elapsed().as_secs_f64();
    let copy_start = Instant::now();
    let copy = model.clone();
    let copy_wall = copy_start.elapsed().as_secs_f64();
    drop(copy);
    println!("state copy (save + restore): {copy_wall:.2} s");
    println!(
        "{steps} steps ({per_beat} per beat) on {} threads: {wall:.2} s, {:.2} s per beat for the row",
        rayon::current_num_threads(),
        wall * per_beat as f64 / steps as f64
    );
    Ok(())
}
