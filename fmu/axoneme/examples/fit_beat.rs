//! Fit the dynein forces of eq. 12 to the observed beat (paper Section 3.4) with the cilium
//! beating in the resistive-force fluid of `Rft.fmu` (airway preset), and write what the
//! Axoneme FMU ships as its default forcing.
//!
//! `cargo run --release -p axoneme-fmu --example fit_beat -- [--out DIR] [--iterations N]
//! [--steps-per-beat N] [--knots K] [--per-pair-iterations N] [--resources DIR]`
//!
//! The reduced fit (one profile, one wavenumber; `metachron_axoneme::fit`) comes first; with
//! `--per-pair-iterations N > 0` a second fit from its result frees every pair's amplitude
//! and wavenumber (the paper's `a^(m)`, `k^(m)`; `BeatParameters::per_pair`).
//!
//! Defaults: `target/fit-beat`, 12 iterations, 40 steps per beat, 5 knots, no per-pair fit,
//! `fmu/axoneme/resources/single` (structure, beat frequency and Newton settings). Writes
//! `dynein.toml` (the `[dynein]` section of `config.toml`), `fit.csv` (observed and simulated
//! centreline at every sample time and station) and `beat_fit.png` (observed in grey,
//! simulated in red/blue), and prints the RMS centreline distance in % of L.

use axoneme_fmu::AxonemeFmu;
use metachron_axoneme::DyneinForcing;
use metachron_axoneme::fit::{self, BeatParameters, FitProgress, SimulatedCycle};
use metachron_axoneme::observed::ObservedBeat;
use metachron_fmi::{FmuModel, Resources};
use metachron_plot::{Frame, plot_comparison};
use rayon::prelude::*;
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

#[path = "../tests/support/fit_setup.rs"]
mod fit_setup;
use fit_setup::{Rft, cycle_setup};

struct Options {
    out: PathBuf,
    iterations: usize,
    steps_per_beat: usize,
    knots: usize,
    per_pair_iterations: usize,
    resources: PathBuf,
}

fn options() -> Result<Options, String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut o = Options {
        out: root.join("../../target/fit-beat"),
        iterations: 12,
        steps_per_beat: 40,
        knots: 5,
        per_pair_iterations: 0,
        resources: root.join("resources/single"),
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        let count = |v: &str| {
            v.parse::<usize>()
                .map_err(|_| format!("{flag} expects a positive integer, got {v:?}"))
        };
        match flag.as_str() {
            "--out" => o.out = value.into(),
            "--iterations" => o.iterations = count(&value)?,
            "--steps-per-beat" => o.steps_per_beat = count(&value)?,
            "--knots" => o.knots = count(&value)?,
            "--per-pair-iterations" => o.per_pair_iterations = count(&value)?,
            "--resources" => o.resources = value.into(),
            _ => {
                return Err(format!(
                    "unknown option {flag}; options: --out DIR --iterations N --steps-per-beat N --knots K --per-pair-iterations N --resources DIR"
                ));
            }
        }
    }
    if o.knots < 2 {
        return Err("--knots must be at least 2".into());
    }
    Ok(o)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let o = options()?;
    let config = AxonemeFmu::load_config(&Resources::new(Some(o.resources.clone())))
        .map_err(|e| format!("{}: {e:?}", o.resources.display()))?;
    let setup = cycle_setup(&config, o.steps_per_beat);
    let length = setup.config.geometry.length;
    let omega = setup.angular_frequency;
    let nodes = setup.config.elements_per_microtubule + 1;
    let fluid = Rft::airway();
    std::fs::create_dir_all(&o.out)?;
    let start = Instant::now();

    // Initial guess: uniform P at three amplitudes (a tangent angle of about 743 rad per N/m
    // of P in the sliding-filament regime; uniform P beyond about 1.2e-3 N/m has no static
    // equilibrium) and three wavenumbers, best phase origin each (the sign of P is a half-cycle
    // shift of the phase).
    let mut guesses = Vec::new();
    for k in [0.0, 0.5, 1.0] {
        for amplitude in [3e-4, 6e-4, 9e-4] {
            guesses.push(BeatParameters::reduced(
                vec![amplitude; o.knots],
                2.0 * PI * k / length,
                0.0,
            ));
        }
    }
    println!(
        "scanning {} initial guesses ({} steps per beat, 2 beats each)",
        guesses.len(),
        o.steps_per_beat
    );
    let scored: Vec<(BeatParameters, f64)> = guesses
        .into_par_iter()
        .filter_map(|mut p| {
            let forcing = p.forcing(nodes, length, omega).ok()?;
            let cycle = fit::simulate_cycle(&setup, &forcing, &fluid);
            let (psi, rms) = match &cycle {
                Ok(c) => fit::best_phase_shift(c, &ObservedBeat, length, omega, 72),
                Err(e) => {
                    println!(
                        "  guess k L/2pi = {:.1}, P = {:.1e} N/m: {e}",
                        p.wavenumber * length / (2.0 * PI),
                        p.knots[0]
                    );
                    return None;
                }
            };
            println!(
                "  guess k L/2pi = {:.1}, P = {:+.1e} N/m: RMS {:.2} % of L",
                p.wavenumber * length / (2.0 * PI),
                p.knots[0],
                100.0 * rms
            );
            p.phase_shift = psi;
            Some((p, rms))
        })
        .collect();
    let (initial, _) = scored
        .into_iter()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or("every initial guess failed")?;

    let mut report_progress = |p: &FitProgress| {
        println!(
            "iteration {:2}: RMS {:.3} % of L, lambda {:.1e}, {} simulations, {:.0} s; k L/2pi = {:.3}, psi = {:.3}, P = {:?} N/m",
            p.iteration,
            100.0 * p.rms,
            p.damping,
            p.simulations,
            start.elapsed().as_secs_f64(),
            p.parameters.wavenumber * length / (2.0 * PI),
            p.parameters.phase_shift,
            p.parameters
                .knots
                .iter()
                .map(|v| format!("{v:.3e}"))
                .collect::<Vec<_>>()
        );
    };
    let report = fit::fit(
        &setup,
        &ObservedBeat,
        &initial,
        &fluid,
        o.iterations,
        1e-3,
        &mut report_progress,
    )?;
    println!(
        "reduced fit: RMS centreline distance {:.3} % of L after {} iterations, {} simulations ({} failed), {:.0} s; stopped: {:?}",
        100.0 * report.rms,
        report.iterations,
        report.simulations,
        report.failed_simulations,
        start.elapsed().as_secs_f64(),
        report.stop
    );
    let reduced = report.clone();
    let report = if o.per_pair_iterations > 0 {
        let mut per_pair_progress = |p: &FitProgress| {
            println!(
                "per-pair iteration {:2}: RMS {:.3} % of L, lambda {:.1e}, {} simulations, {:.0} s; b_m = {:?}, k^(m) L/2pi = {:?}, psi = {:.3}",
                p.iteration,
                100.0 * p.rms,
                p.damping,
                p.simulations,
                start.elapsed().as_secs_f64(),
                p.parameters
                    .pair_amplitudes
                    .iter()
                    .map(|v| format!("{v:.3}"))
                    .collect::<Vec<_>>(),
                p.parameters
                    .pair_wavenumbers
                    .iter()
                    .map(|k| format!("{:.3}", k * length / (2.0 * PI)))
                    .collect::<Vec<_>>(),
                p.parameters.phase_shift,
            );
        };
        let refined = fit::fit(
            &setup,
            &ObservedBeat,
            &reduced.parameters.per_pair(),
            &fluid,
            o.per_pair_iterations,
            1e-3,
            &mut per_pair_progress,
        )?;
        println!(
            "per-pair fit: RMS centreline distance {:.3} % of L after {} iterations, {} simulations ({} failed); stopped: {:?}",
            100.0 * refined.rms,
            refined.iterations,
            refined.simulations,
            refined.failed_simulations,
            refined.stop
        );
        refined
    } else {
        report
    };
    let p = &report.parameters;
    let forcing = p.forcing(nodes, length, omega)?;
    let wall = start.elapsed().as_secs_f64();
    let unforced = fit::simulate_cycle(&setup, &DyneinForcing::off(nodes), &fluid)?;
    let (_, rms_straight) = fit::best_phase_shift(&unforced, &ObservedBeat, length, omega, 72);
    let bound = ObservedBeat.linear_response_bound(setup.samples, nodes - 1);
    println!(
        "reference: the straight, unforced cilium is {:.3} % of L away; a response linear in eq. 12 cannot get below {:.3} % of L",
        100.0 * rms_straight,
        100.0 * bound
    );

    write_dynein(
        &o,
        &forcing,
        p,
        (&report, &reduced),
        (rms_straight, bound),
        wall,
    )?;
    write_csv(&o, &report.cycle, length, omega, p.phase_shift)?;
    write_png(&o, &report.cycle, length, omega, p.phase_shift, report.rms)?;
    println!(
        "wrote {}/{{dynein.toml,fit.csv,beat_fit.png}}",
        o.out.display()
    );
    Ok(())
}

fn write_dynein(
    o: &Options,
    forcing: &DyneinForcing,
    p: &BeatParameters,
    (report, reduced): (&fit::FitReport, &fit::FitReport),
    (rms_straight, bound): (f64, f64),
    wall: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut t = String::new();
    writeln!(
        t,
        "# Dynein forcing fitted to the observed beat (Fulford & Blake 1986, renormalised to"
    )?;
    writeln!(
        t,
        "# constant length) by `cargo run --release -p axoneme-fmu --example fit_beat -- --iterations {} --steps-per-beat {} --knots {} --per-pair-iterations {}`",
        o.iterations, o.steps_per_beat, o.knots, o.per_pair_iterations
    )?;
    writeln!(
        t,
        "# in the resistive-force fluid of Rft.fmu: RMS centreline distance {:.3} % of L",
        100.0 * report.rms
    )?;
    writeln!(
        t,
        "# (straight unforced cilium: {:.3} % of L); {} iterations, {} simulations ({} failed), {wall:.0} s;",
        100.0 * rms_straight,
        report.iterations + reduced.iterations * usize::from(p.is_per_pair()),
        report.simulations + reduced.simulations * usize::from(p.is_per_pair()),
        report.failed_simulations + reduced.failed_simulations * usize::from(p.is_per_pair())
    )?;
    writeln!(
        t,
        "# stopped: {:?} (metachron_axoneme::fit::FitStop). A response linear in eq. 12 (no time",
        report.stop
    )?;
    writeln!(
        t,
        "# mean, one harmonic) cannot get below {:.3} % of L (ObservedBeat::linear_response_bound).",
        100.0 * bound
    )?;
    writeln!(
        t,
        "# Reduced parameters (metachron_axoneme::fit::BeatParameters): P(s) knots {:?} N/m,",
        p.knots
    )?;
    if p.is_per_pair() {
        writeln!(
            t,
            "# per pair (the reduced fit before: RMS {:.3} % of L): a^(m) = (sin(2 pi (m + 1/2) / 9) + b_m) P(s),",
            100.0 * reduced.rms
        )?;
        writeln!(t, "# b_m = {:?},", p.pair_amplitudes)?;
        writeln!(
            t,
            "# k^(m) = {:?} rad/m, observation phase origin psi = {:.6} rad.",
            p.pair_wavenumbers, p.phase_shift
        )?;
    } else {
        writeln!(
            t,
            "# k = {:e} rad/m, observation phase origin psi = {:.6} rad; p^(m) = sin(2 pi (m + 1/2) / 9) P(s).",
            p.wavenumber, p.phase_shift
        )?;
    }
    writeln!(t, "[dynein]")?;
    writeln!(
        t,
        "angular_frequency = {:?}   # rad/s",
        forcing.angular_frequency
    )?;
    for (m, w) in forcing.waves.iter().enumerate() {
        writeln!(t, "\n[[dynein.waves]]          # pair {m}")?;
        writeln!(t, "amplitude = {:?}", w.amplitude)?;
        writeln!(t, "wavenumber = {:?}   # rad/m", w.wavenumber)?;
        writeln!(t, "phase = {:?}", w.phase)?;
    }
    std::fs::write(o.out.join("dynein.toml"), t)?;
    Ok(())
}

fn write_csv(
    o: &Options,
    cycle: &SimulatedCycle,
    length: f64,
    omega: f64,
    psi: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut t = String::from(
        "time_s,observed_phase_rad,station,arc_length_m,observed_x_m,observed_y_m,simulated_x_m,simulated_y_m,simulated_z_m\n",
    );
    for (time, shape) in cycle.times.iter().zip(&cycle.shapes) {
        let phase = omega * time + psi;
        let observed = ObservedBeat.shape(phase, shape.len() - 1);
        for (j, (p, (x, h))) in shape.iter().zip(&observed).enumerate() {
            let s = length * j as f64 / (shape.len() - 1) as f64;
            writeln!(
                t,
                "{time:e},{:.6},{j},{s:e},{:e},{:e},{:e},{:e},{:e}",
                phase.rem_euclid(2.0 * PI),
                h * length,
                x * length,
                p.x,
                p.y,
                p.z
            )?;
        }
    }
    std::fs::write(o.out.join("fit.csv"), t)?;
    Ok(())
}

fn write_png(
    o: &Options,
    cycle: &SimulatedCycle,
    length: f64,
    omega: f64,
    psi: f64,
    rms: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let n = cycle.shapes.len();
    let tip_y = |l: usize| cycle.shapes[l % n].last().map_or(0.0, |p| p.y);
    let simulated: Vec<Frame> = (0..n)
        .map(|l| Frame {
            time: cycle.times[l],
            points: cycle.shapes[l].iter().map(|p| (p.y, p.x)).collect(),
            power_stroke: tip_y(l + 1) > tip_y(l),
        })
        .collect();
    let observed: Vec<Frame> = cycle
        .times
        .iter()
        .map(|t| Frame {
            time: *t,
            points: ObservedBeat
                .shape(omega * t + psi, 40)
                .iter()
                .map(|(x, h)| (x * length, h * length))
                .collect(),
            power_stroke: false,
        })
        .collect();
    plot_comparison(
        &observed,
        &simulated,
        &format!(
            "observed beat (grey) and fitted axoneme (red: power, blue: recovery), RMS {:.1} % of L",
            100.0 * rms
        ),
        &o.out.join("beat_fit.png"),
    )?;
    Ok(())
}
