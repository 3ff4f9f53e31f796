//! One beat of the full axoneme (n_B = 20, 220 beams) in a resistive-force fluid, driven by a
//! travelling dynein wave: wall time and Newton work of the implicit BDF2 integrator, and the
//! step count of the paper's explicit RK2(3) on a short window, extrapolated to a beat.
//!
//! `cargo run --release -p metachron-axoneme --example beat -- [steps_per_beat] [beats] [newton] [forcing]`
//! with `newton` = `step` (default: a step's first Jacobian is kept while it halves the
//! corrections), `full` (a fresh Jacobian every iteration) or `modified` (the
//! Jacobian is also kept across steps), and `forcing` a TOML file
//! whose `[dynein]` table replaces the travelling wave, e.g. the fitted beat of
//! `fmu/axoneme/resources/single/config.toml`.
//! Set `RAYON_NUM_THREADS=1` to time one core.

use metachron_axoneme::{
    Axoneme, AxonemeConfig, Bdf2, CentrelineLoad, DyneinForcing, NewtonParameters, Rk23,
    Rk23Parameters, slender_body_drag,
};
use std::f64::consts::PI;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map(|a| a.parse()).transpose()?.unwrap_or(200);
    let beats: f64 = args.next().map(|a| a.parse()).transpose()?.unwrap_or(1.0);
    let mode = args.next().unwrap_or_else(|| "step".into());
    let (reuse, newton) = match mode.as_str() {
        "step" => (false, NewtonParameters::default()),
        "full" => (
            false,
            NewtonParameters {
                jacobian_contraction: 0.0,
                ..NewtonParameters::default()
            },
        ),
        "modified" => (true, NewtonParameters::default()),
        other => return Err(format!("newton must be step, full or modified, not {other}").into()),
    };
    let forcing = args.next();
    let config = AxonemeConfig::paper();
    let mut ax = Axoneme::new(&config)?;
    // Resistive force theory drag per unit length, ζ = 4πμ/(ln(2L/a) + 1/2), μ = 1e-3 Pa s
    // (Section 3.1.5), lumped on the centreline stations and treated implicitly.
    let l = config.geometry.length;
    let n = ax.station_count();
    let zeta = slender_body_drag(1e-3, l, 0.5 * config.geometry.cilium_diameter);
    ax.set_centreline_loads(&CentrelineLoad::isotropic_drag(zeta, l, n))?;
    // A travelling wave, 15 Hz: every pair with its in-plane sliding weight, 6e-4 N/m, half a
    // wavelength per length (bending in the beat plane, tip angle about 0.4 rad); or the
    // `[dynein]` table of the file given.
    let dynein = match forcing {
        Some(path) => {
            let text = std::fs::read_to_string(&path).map_err(|e| format!("{path}: {e}"))?;
            let mut table: toml::Table =
                toml::from_str(&text).map_err(|e| format!("{path}: {e}"))?;
            let section = table
                .remove("dynein")
                .ok_or_else(|| format!("{path}: no [dynein] table"))?;
            let forcing: DyneinForcing = section
                .try_into()
                .map_err(|e| format!("{path}: [dynein]: {e}"))?;
            println!("forcing: [dynein] of {path}");
            forcing
        }
        None => metachron_axoneme::fit::in_plane_wave(&vec![6e-4; n], PI / l, 2.0 * PI * 15.0),
    };
    let f_beat = dynein.angular_frequency / (2.0 * PI);
    ax.set_dynein(&dynein)?;
    // Start from the equilibrium under the t = 0 forces (no impulsive onset of the motors).
    let start = Instant::now();
    let r = ax.solve_static(0.0, 4, &NewtonParameters::default())?;
    println!(
        "initial equilibrium: {} Newton iterations, {:.2} s",
        r.iterations,
        start.elapsed().as_secs_f64()
    );
    let period = 1.0 / f_beat;
    let total = (steps as f64 * beats).round() as usize;
    let dt = period / steps as f64;
    let mut bdf = Bdf2::new(newton)?.with_tangent_reuse(reuse);
    let start = Instant::now();
    let (mut its, mut facts) = (0, 0);
    let mut max_tip: f64 = 0.0;
    for k in 0..total {
        let r = ax.step(&mut bdf, k as f64 * dt, dt)?;
        its += r.iterations;
        facts += r.factorisations;
        max_tip = max_tip.max(ax.centreline()[n - 1].y.abs());
    }
    let wall = start.elapsed().as_secs_f64();
    println!(
        "BDF2 ({mode} Newton): {total} steps ({steps} per beat), {its} Newton iterations, {facts} factorisations, {wall:.2} s wall = {:.2} s per beat; max |tip y| = {:.3e} m",
        wall / beats,
        max_tip
    );
    let tip = ax.centreline()[n - 1];
    println!(
        "tip at t = {:.6e} s: ({:.9e}, {:.9e}) m",
        total as f64 * dt,
        tip.x,
        tip.y
    );
    // The explicit reference on a short window from the current state.
    let window = 2e-7;
    let mut rk = Rk23::new(Rk23Parameters::paper(1e-8, 1e-6, 1e-10))?;
    let t0 = total as f64 * dt;
    let start = Instant::now();
    rk.advance(ax.structure_mut(), t0, t0 + window)?;
    let wall = start.elapsed().as_secs_f64();
    println!(
        "RK2(3), rel. tol 1e-3: {} steps ({} rejected) in {window:e} s, {wall:.2} s wall; extrapolated {:.2e} steps and {:.2e} s wall per beat",
        rk.accepted,
        rk.rejected,
        rk.accepted as f64 * period / window,
        wall * period / window
    );
    Ok(())
}
