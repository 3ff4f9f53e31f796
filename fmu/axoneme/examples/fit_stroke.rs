//! Fit the stroke forcing (`metachron_axoneme::stroke`: a bend force with a time mean and
//! harmonics 1..H, carried by motors that only push) to the observed beat, with the cilium
//! beating in the resistive-force fluid of `Rft.fmu` (airway preset).
//!
//! `cargo run --release -p axoneme-fmu --example fit_stroke -- [--out DIR] [--iterations N]
//! [--steps-per-beat N] [--knots K] [--harmonics H] [--activity switching|signed] [--psi RAD]
//! [--scale A] [--start continuation|quasi-static]
//! [--resources DIR]`
//!
//! The start (`--start`) is by default the continuation of the eq. 12 fit that
//! `resources/single/config.toml` ships (its first harmonic, with its phase origin ψ; the
//! time mean and the higher harmonics zero), or quasi-static (`fit::quasi_static_stroke`):
//! the bend force whose local tangent angle, at the sliding-filament gain measured on the
//! static structure (`fit::bend_gain`), is the observed one, projected on K knots and
//! harmonics 0..H (ψ then the observed phase of the straightest shape). Levenberg-Marquardt then
//! fits the K (1 + 2H) knot values (from the start times `--scale A`, default 1), the
//! observation's phase origin ψ held (`--psi` overrides it). `--values` replaces the start's
//! knot values (the list that every iteration prints), to continue a fit.
//!
//! Defaults: `target/fit-stroke`, 8 iterations, 80 steps per beat, 5 knots, 3 harmonics,
//! switching, continuation, `fmu/axoneme/resources/single`. Writes `dynein.toml` (the `[dynein]` section),
//! `fit.csv` (observed and simulated centreline at 20 phases and 21 stations),
//! `beat_fit.png`, and prints the RMS centreline distance, the tip path's asymmetry against
//! the observed one, and the force budget.

use axoneme_fmu::AxonemeFmu;
use metachron_axoneme::fit::{
    self, FitParameters, FitProgress, SimulatedCycle, StrokeMetrics, StrokeParameters,
};
use metachron_axoneme::observed::ObservedBeat;
use metachron_axoneme::stroke::pair_force;
use metachron_axoneme::{DyneinForcing, PairActivity};
use metachron_fmi::{FmuModel, Resources};
use metachron_plot::{Frame, plot_comparison};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

#[path = "../tests/support/fit_setup.rs"]
mod fit_setup;
use fit_setup::{Rft, cycle_setup};

/// Motor force per length the paper's motor count supports (Section 3.1.3): about 4000
/// dyneins of up to 6 pN over 9 doublets of 7 µm.
const MOTOR_BUDGET: f64 = 4000.0 * 6e-12 / (9.0 * 7e-6);

struct Options {
    out: PathBuf,
    iterations: usize,
    steps_per_beat: usize,
    knots: usize,
    harmonics: usize,
    activity: PairActivity,
    psi: Option<f64>,
    scale: f64,
    continuation: bool,
    values: Option<Vec<f64>>,
    resources: PathBuf,
}

fn options() -> Result<Options, String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut o = Options {
        out: root.join("../../target/fit-stroke"),
        iterations: 8,
        steps_per_beat: 80,
        knots: 5,
        harmonics: 3,
        activity: PairActivity::Switching,
        psi: None,
        scale: 1.0,
        continuation: true,
        values: None,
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
            "--harmonics" => o.harmonics = count(&value)?,
            "--activity" => {
                o.activity = match value.as_str() {
                    "switching" => PairActivity::Switching,
                    "signed" => PairActivity::Signed,
                    _ => {
                        return Err(format!(
                            "--activity expects switching or signed, got {value:?}"
                        ));
                    }
                }
            }
            "--psi" => {
                o.psi = Some(
                    value
                        .parse()
                        .map_err(|_| format!("--psi expects a number (rad), got {value:?}"))?,
                )
            }
            "--scale" => {
                o.scale = value
                    .parse()
                    .map_err(|_| format!("--scale expects a number, got {value:?}"))?
            }
            "--start" => {
                o.continuation = match value.as_str() {
                    "continuation" => true,
                    "quasi-static" => false,
                    _ => {
                        return Err(format!(
                            "--start expects continuation or quasi-static, got {value:?}"
                        ));
                    }
                }
            }
            "--values" => {
                o.values = Some(
                    value
                        .trim_matches(['[', ']'])
                        .split(',')
                        .map(|v| v.trim().parse::<f64>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| {
                            format!("--values expects a list of numbers, got {value:?}")
                        })?,
                )
            }
            "--resources" => o.resources = value.into(),
            _ => {
                return Err(format!(
                    "unknown option {flag}; options: --out DIR --iterations N --steps-per-beat N --knots K --harmonics H --activity switching|signed --psi RAD --scale A --start continuation|quasi-static --values LIST --resources DIR"
                ));
            }
        }
    }
    if o.knots < 2 {
        return Err("--knots must be at least 2".into());
    }
    Ok(o)
}

/// Whether the beat is a stable cycle: the tip of a run from the static equilibrium at t = 0
/// against one whose fluid resistance is `hold` times larger over the first quarter beat
/// (which holds the cilium back), over three beats. Returns the difference at the end of
/// the perturbation and the largest difference over beats 2 and 3, in units of L.
fn stability(
    setup: &fit::CycleSetup,
    forcing: &DyneinForcing,
    fluid: &Rft,
    hold: f64,
) -> Result<(f64, Vec<f64>), Box<dyn std::error::Error>> {
    use metachron_axoneme::fit::CentrelineFluid;
    use metachron_axoneme::{Axoneme, Bdf2, CentrelineLoad};
    let steps = setup.steps_per_beat;
    let dt = setup.period() / steps as f64;
    let run = |hold: f64| -> Result<Vec<nalgebra::Vector3<f64>>, Box<dyn std::error::Error>> {
        let mut ax = Axoneme::new(&setup.config)?;
        ax.set_dynein(forcing)?;
        let mut loads = vec![CentrelineLoad::zero(); ax.station_count()];
        let mut apply =
            |ax: &mut Axoneme, t: f64, factor: f64| -> Result<(), Box<dyn std::error::Error>> {
                fluid.loads(t, &ax.centreline(), &ax.centreline_velocity(), &mut loads)?;
                for l in &mut loads {
                    l.resistance *= factor;
                }
                ax.set_centreline_loads(&loads)?;
                Ok(())
            };
        apply(&mut ax, 0.0, 1.0)?;
        ax.solve_static(0.0, 4, &setup.newton)?;
        let mut bdf = Bdf2::new(setup.newton)?;
        let mut tips = Vec::with_capacity(3 * steps);
        for k in 0..3 * steps {
            let t = k as f64 * dt;
            apply(&mut ax, t, if k < steps / 4 { hold } else { 1.0 })?;
            ax.step(&mut bdf, t, dt)?;
            tips.push(*ax.centreline().last().ok_or("no centreline")?);
        }
        Ok(tips)
    };
    let (rest, held) = (run(1.0)?, run(hold)?);
    let l = setup.config.geometry.length;
    let diff = |k: usize| (rest[k] - held[k]).norm() / l;
    let beats = (1..3)
        .map(|b| (b * steps..(b + 1) * steps).map(diff).fold(0.0, f64::max))
        .collect();
    Ok((diff(steps / 4 - 1), beats))
}

/// The eq. 12 forcing `shipped` (the reduced fit: `p^(m) = (w_m + b_m) P(s)`, one
/// wavenumber per pair) as stroke parameters: with pair 2's profile and wavenumber,
/// `P cos(ks - τ) = P cos(ks) cos τ + P sin(ks) sin τ`, the first harmonic's profiles
/// projected on `knots` knots (least squares on the beam nodes), the time mean and the
/// higher harmonics zero.
fn continuation(
    shipped: &DyneinForcing,
    knots: usize,
    harmonics: usize,
    activity: PairActivity,
    psi: f64,
    length: f64,
) -> Result<StrokeParameters, Box<dyn std::error::Error>> {
    let pair = 2;
    let wave = shipped.waves.get(pair).ok_or("no eq. 12 wave of pair 2")?;
    let w = metachron_axoneme::stroke::in_plane_weight(pair);
    let nodes = wave.amplitude.len();
    let s = |j: usize| length * j as f64 / (nodes - 1) as f64;
    let c1: Vec<f64> = (0..nodes)
        .map(|j| wave.amplitude[j] / w * (wave.wavenumber * s(j)).cos())
        .collect();
    let s1: Vec<f64> = (0..nodes)
        .map(|j| wave.amplitude[j] / w * (wave.wavenumber * s(j)).sin())
        .collect();
    // least squares of the cardinal splines on the knots at the nodes
    let knot_s: Vec<f64> = (0..knots)
        .map(|i| length * i as f64 / (knots - 1) as f64)
        .collect();
    let mut basis = nalgebra::DMatrix::<f64>::zeros(nodes, knots);
    for i in 0..knots {
        let mut e = vec![0.0; knots];
        e[i] = 1.0;
        let sp = metachron_axoneme::spline::CubicSpline::natural(&knot_s, &e)
            .ok_or("no spline through the knots")?;
        for j in 0..nodes {
            basis[(j, i)] = sp.eval(s(j));
        }
    }
    let normal = (basis.transpose() * &basis)
        .cholesky()
        .ok_or("more knots than nodes")?;
    let project = |v: &[f64]| -> Vec<f64> {
        let rhs = basis.transpose() * nalgebra::DVector::from_column_slice(v);
        normal.solve(&rhs).iter().copied().collect()
    };
    let mut values = vec![0.0; knots];
    values.extend(project(&c1));
    values.extend(project(&s1));
    values.resize(knots * (1 + 2 * harmonics), 0.0);
    Ok(StrokeParameters {
        activity,
        harmonics,
        values,
        phase_shift: psi,
    })
}

/// The number after `label` in `text`.
fn figure(text: &str, label: &str) -> Option<f64> {
    let at = text.find(label)? + label.len();
    text[at..]
        .split_whitespace()
        .next()
        .and_then(|w| w.trim_end_matches([',', '.', ';']).parse().ok())
}

/// The observed phase (of `scan` equal ones) whose shape has the smallest largest tangent
/// angle from the wall normal.
fn straightest_phase(scan: usize) -> f64 {
    let largest = |phase: f64| {
        ObservedBeat
            .shape(phase, 20)
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).atan2(w[1].1 - w[0].1).abs())
            .fold(0.0, f64::max)
    };
    (0..scan)
        .map(|l| 2.0 * PI * l as f64 / scan as f64)
        .min_by(|a, b| largest(*a).total_cmp(&largest(*b)))
        .unwrap_or(0.0)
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
    // the simulation starts from the static equilibrium at t = 0: by default at the observed
    // phase of the straightest shape (the least largest tangent angle), where the forces are
    // smallest
    let shipped = std::fs::read_to_string(o.resources.join("config.toml"))?;
    let psi = match (o.psi, o.continuation) {
        (Some(p), _) => p,
        (None, true) => figure(&shipped, "observation phase origin psi =")
            .ok_or("no `observation phase origin psi =` in config.toml")?,
        (None, false) => straightest_phase(360),
    };

    let gain = fit::bend_gain(&setup, 2e-4)?;
    println!(
        "sliding-filament gain: {gain:.1} rad per N/m of bend force (static, uniform 2e-4 N/m)"
    );
    let mut initial = if o.continuation {
        continuation(
            &config.dynein,
            o.knots,
            o.harmonics,
            o.activity,
            psi,
            length,
        )?
    } else {
        fit::quasi_static_stroke(
            &ObservedBeat,
            nodes - 1,
            setup.samples,
            o.knots,
            o.harmonics,
            o.activity,
            psi,
            gain,
        )?
    };
    if let Some(v) = &o.values {
        if v.len() != initial.values.len() {
            return Err(format!(
                "--values has {} numbers, the start {}",
                v.len(),
                initial.values.len()
            )
            .into());
        }
        initial.values.clone_from(v);
    }
    for v in &mut initial.values {
        *v *= o.scale;
    }
    println!(
        "{} start: {} unknowns ({} knots x {} profiles), psi = {psi:.4} rad held, peak |f| {:.3e} N/m",
        if o.continuation {
            "continuation"
        } else {
            "quasi-static"
        },
        initial.values.len(),
        o.knots,
        1 + 2 * o.harmonics,
        initial.peak_bend(72)
    );
    let mut report_progress = |p: &FitProgress<StrokeParameters>| {
        println!(
            "iteration {:2}: RMS {:.3} % of L, lambda {:.1e}, {} simulations, {:.0} s; peak |f| {:.3e} N/m; values {:?}",
            p.iteration,
            100.0 * p.rms,
            p.damping,
            p.simulations,
            start.elapsed().as_secs_f64(),
            p.parameters.peak_bend(72),
            p.parameters.values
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
    let wall = start.elapsed().as_secs_f64();
    println!(
        "stroke fit: RMS centreline distance {:.3} % of L after {} iterations, {} simulations ({} failed), {wall:.0} s; stopped: {:?}",
        100.0 * report.rms,
        report.iterations,
        report.simulations,
        report.failed_simulations,
        report.stop
    );
    let p = &report.parameters;
    let forcing = p.forcing(nodes, length, omega)?;

    // asymmetry, from 80 samples of the beat after the transient
    let fine = fit::CycleSetup {
        samples: o.steps_per_beat,
        ..setup.clone()
    };
    let cycle = fit::simulate_cycle(&fine, &forcing, &fluid)?;
    let sim = StrokeMetrics::of_cycle(&cycle, length);
    // the observed phases of the same sample times
    let obs_tips: Vec<(f64, f64)> = cycle
        .times
        .iter()
        .map(|t| ObservedBeat.shape(omega * t + psi, 20)[20])
        .collect();
    let obs = StrokeMetrics::of(&obs_tips);
    println!(
        "tip path, observed vs simulated: area {:+.4} vs {:+.4} L^2 (negative: clockwise, the observed sense), effective stroke {:.3} vs {:.3} of the cycle, highest tip in the recovery {:.3} vs {:.3} L, in the effective stroke {:.3} vs {:.3} L, sweep {:.3} vs {:.3} L",
        obs.area,
        sim.area,
        obs.effective_fraction,
        sim.effective_fraction,
        obs.recovery_height,
        sim.recovery_height,
        obs.effective_height,
        sim.effective_height,
        obs.sweep,
        sim.sweep
    );

    // force budget: the largest pair force per length over the stations and 80 phases
    let st = forcing.stroke.as_ref().ok_or("no stroke forcing")?;
    let mut peak: f64 = 0.0;
    let mut peak_bend: f64 = 0.0;
    for l in 0..80 {
        let tau = 2.0 * PI * l as f64 / 80.0;
        for j in 0..nodes {
            let mut c = vec![st.mean[j]];
            for (cn, sn) in st.cosine.iter().zip(&st.sine) {
                c.extend([cn[j], sn[j]]);
            }
            let f = metachron_axoneme::stroke::bend(&c, tau);
            peak_bend = peak_bend.max(f.abs());
            for m in 0..9 {
                peak = peak.max(pair_force(st.activity, m, f).abs());
            }
        }
    }
    println!(
        "force budget: largest pair force {peak:.3e} N/m (bend force {peak_bend:.3e} N/m) against {MOTOR_BUDGET:.3e} N/m that 4000 dyneins of 6 pN over 9 doublets of 7 um support: {:.2} times",
        peak / MOTOR_BUDGET
    );
    match stability(&setup, &forcing, &fluid, 10.0) {
        Ok((first, beats)) => println!(
            "stability: tip from rest vs after 10 times the drag over the first quarter beat: {first:.3e} L at the end of the perturbation, at most {} L over beats 2, 3",
            beats
                .iter()
                .map(|d| format!("{d:.3e}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Err(e) => println!("stability: the perturbed run fails: {e}"),
    }
    let unforced = fit::simulate_cycle(&setup, &DyneinForcing::off(nodes), &fluid)?;
    let (_, rms_straight) = fit::best_phase_shift(&unforced, &ObservedBeat, length, omega, 72);

    write_dynein(
        &o,
        &forcing,
        p,
        &report,
        rms_straight,
        wall,
        (&obs, &sim),
        peak,
    )?;
    write_csv(&o, &report.cycle, length, omega, psi)?;
    write_png(&o, &report.cycle, length, omega, psi, report.rms)?;
    println!(
        "wrote {}/{{dynein.toml,fit.csv,beat_fit.png}}",
        o.out.display()
    );
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn write_dynein(
    o: &Options,
    forcing: &DyneinForcing,
    p: &StrokeParameters,
    report: &fit::FitReport<StrokeParameters>,
    rms_straight: f64,
    wall: f64,
    (obs, sim): (&StrokeMetrics, &StrokeMetrics),
    peak: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut t = String::new();
    let activity = match p.activity {
        PairActivity::Switching => "switching",
        PairActivity::Signed => "signed",
    };
    writeln!(
        t,
        "# Dynein forcing fitted to the observed beat (Fulford & Blake 1986, renormalised to"
    )?;
    writeln!(
        t,
        "# constant length) by `cargo run --release -p axoneme-fmu --example fit_stroke -- --iterations {} --steps-per-beat {} --knots {} --harmonics {} --activity {activity} --scale {} --start {}`",
        o.iterations,
        o.steps_per_beat,
        o.knots,
        o.harmonics,
        o.scale,
        if o.continuation {
            "continuation"
        } else {
            "quasi-static"
        }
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
        report.iterations,
        report.simulations,
        report.failed_simulations
    )?;
    writeln!(
        t,
        "# stopped: {:?} (metachron_axoneme::fit::FitStop). Stroke forcing (metachron_axoneme::stroke),",
        report.stop
    )?;
    writeln!(
        t,
        "# eq. 12 off; observation phase origin psi = {:.6} rad. Tip path observed vs simulated:",
        p.phase_shift
    )?;
    writeln!(
        t,
        "# area {:+.4} vs {:+.4} L^2, effective stroke {:.3} vs {:.3} of the cycle, highest tip in the",
        obs.area, sim.area, obs.effective_fraction, sim.effective_fraction
    )?;
    writeln!(
        t,
        "# recovery {:.3} vs {:.3} L; largest pair force {peak:.3e} N/m.",
        obs.recovery_height, sim.recovery_height
    )?;
    writeln!(
        t,
        "# Knot values (StrokeParameters::values, N/m): {:?}",
        p.values
    )?;
    writeln!(t, "[dynein]")?;
    writeln!(
        t,
        "angular_frequency = {:?}   # rad/s",
        forcing.angular_frequency
    )?;
    for (m, w) in forcing.waves.iter().enumerate() {
        writeln!(t, "\n[[dynein.waves]]          # pair {m}: eq. 12 off")?;
        writeln!(t, "amplitude = {:?}", w.amplitude)?;
        writeln!(t, "wavenumber = {:?}   # rad/m", w.wavenumber)?;
        writeln!(t, "phase = {:?}", w.phase)?;
    }
    let st = forcing.stroke.as_ref().ok_or("no stroke forcing")?;
    writeln!(t, "\n[dynein.stroke]           # metachron_axoneme::stroke")?;
    writeln!(t, "activity = \"{activity}\"")?;
    writeln!(t, "mean = {:?}", st.mean)?;
    writeln!(t, "cosine = {:?}", st.cosine)?;
    writeln!(t, "sine = {:?}", st.sine)?;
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
            "observed beat (grey) and stroke-forced axoneme (red: effective, blue: recovery), RMS {:.1} % of L",
            100.0 * rms
        ),
        &o.out.join("beat_fit.png"),
    )?;
    Ok(())
}
