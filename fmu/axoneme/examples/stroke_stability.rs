//! Whether a dynein forcing beats as a stable cycle at the FMU's resolution: the axoneme of
//! `resources/single/config.toml` (n_B = 20, its Newton settings) in the resistive-force fluid
//! of `Rft.fmu` (airway preset), run from the static equilibrium at t = 0 ("rest") and with
//! `HOLD` times the fluid resistance over the first quarter beat ("held"), for `BEATS` beats at
//! `STEPS` steps per beat. Prints the tip distance between the two runs at the end of the
//! perturbation and its largest value over every later beat, in units of L, and the Newton
//! work and wall time of each run.
//!
//! `cargo run --release -p axoneme-fmu --example stroke_stability -- [FORCING] [STEPS] [BEATS] [HOLD]`
//!
//! `FORCING` is a TOML file whose `[dynein]` table is used (default, or `-`: the
//! configuration's own), e.g. `fmu/axoneme/fits/stroke-dynein.toml`; defaults 80 steps, 3 beats, hold 10.
//! A run that fails is reported with the step and the error, and the example then fails.

use axoneme_fmu::AxonemeFmu;
use metachron_axoneme::fit::CentrelineFluid;
use metachron_axoneme::{Axoneme, Bdf2, CentrelineLoad, DyneinForcing};
use metachron_fmi::{FmuModel, Resources};
use nalgebra::Vector3;
use std::f64::consts::PI;
use std::path::PathBuf;
use std::time::Instant;

// only the fluid of the shared fit setup
#[allow(dead_code)]
#[path = "../tests/support/fit_setup.rs"]
mod fit_setup;
use fit_setup::Rft;

type Error = Box<dyn std::error::Error>;

fn main() -> Result<(), Error> {
    let mut args = std::env::args().skip(1);
    let forcing_path = args.next().filter(|a| a != "-");
    let steps: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(80);
    let beats: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(3);
    let hold: f64 = args.next().map(|a| a.parse()).transpose()?.unwrap_or(10.0);
    let resources = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/single"));
    let config = AxonemeFmu::load_config(&Resources::new(Some(resources.clone())))
        .map_err(|e| format!("{}: {e:?}", resources.display()))?;
    let forcing: DyneinForcing = match &forcing_path {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            let mut table: toml::Table =
                toml::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
            table
                .remove("dynein")
                .ok_or_else(|| format!("{path}: no [dynein] table"))?
                .try_into()
                .map_err(|e| format!("{path}: [dynein]: {e}"))?
        }
        None => config.dynein.clone(),
    };
    println!(
        "forcing: [dynein] of {}",
        forcing_path
            .as_deref()
            .unwrap_or("resources/single/config.toml")
    );
    let fluid = Rft::airway();
    let period = 2.0 * PI / forcing.angular_frequency;
    let dt = period / steps as f64;
    let run = |factor: f64| -> (Vec<Vector3<f64>>, Result<(), Error>) {
        let mut tips = Vec::with_capacity(beats * steps);
        let start = Instant::now();
        let (mut its, mut facts) = (0, 0);
        let result = (|| -> Result<(), Error> {
            let mut ax = Axoneme::new(&config.axoneme)?;
            ax.set_dynein(&forcing)?;
            let mut loads = vec![CentrelineLoad::zero(); ax.station_count()];
            let mut apply = |ax: &mut Axoneme, t: f64, factor: f64| -> Result<(), Error> {
                fluid.loads(t, &ax.centreline(), &ax.centreline_velocity(), &mut loads)?;
                for l in &mut loads {
                    l.resistance *= factor;
                }
                ax.set_centreline_loads(&loads)?;
                Ok(())
            };
            apply(&mut ax, 0.0, 1.0)?;
            ax.solve_static(
                0.0,
                config.integration.initial_load_steps,
                &config.integration.newton,
            )?;
            let mut bdf = Bdf2::new(config.integration.newton)?;
            for k in 0..beats * steps {
                let t = k as f64 * dt;
                apply(&mut ax, t, if k < steps / 4 { factor } else { 1.0 })?;
                let r = ax
                    .step(&mut bdf, t, dt)
                    .map_err(|e| format!("step {k} from t = {t:.6e} s: {e}"))?;
                its += r.iterations;
                facts += r.factorisations;
                tips.push(*ax.centreline().last().ok_or("no centreline")?);
            }
            Ok(())
        })();
        println!(
            "  {} steps, {its} Newton iterations ({facts} factorisations), {:.1} s wall{}",
            tips.len(),
            start.elapsed().as_secs_f64(),
            match &result {
                Ok(()) => String::new(),
                Err(e) => format!(": FAILED: {e}"),
            }
        );
        (tips, result)
    };
    println!("rest (resistance x 1):");
    let (rest, r1) = run(1.0);
    println!("held (resistance x {hold} over the first quarter beat):");
    let (held, r2) = run(hold);
    r1?;
    r2?;
    let l = config.axoneme.geometry.length;
    let diff = |k: usize| (rest[k] - held[k]).norm() / l;
    println!(
        "tip distance rest - held: {:.3e} L at the end of the perturbation",
        diff(steps / 4 - 1)
    );
    for b in 0..beats {
        let worst = (b * steps..(b + 1) * steps).map(diff).fold(0.0, f64::max);
        println!(
            "  beat {}: at most {worst:.3e} L, at its end {:.3e} L",
            b + 1,
            diff((b + 1) * steps - 1)
        );
    }
    Ok(())
}
